// libFuzzer target for the Sweet Home 3D home reader: any bytes as the Home.xml of a .sh3d
// archive (the zip layer is libzip's). Checks that reading never crashes or hangs and that an
// error has a message. Built by scripts/fuzz.sh.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "kbuild/sh3d_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view xml(reinterpret_cast<const char*>(data), size);
  kbuild::ImportIssues issues;
  auto scenes = kbuild::readSh3dHomeXml(xml, "fuzz/Home.sh3d", issues);
  if (!scenes && scenes.error().message.empty()) std::abort();
  return 0;
}
