// libFuzzer target for kbuild's reader of the project's scene JSON (the corpus side; generate's
// reader of the same format has its own target, generate/fuzz/scene_file_fuzzer.cpp). Checks
// that reading never crashes or hangs and that an error has a message. Built by
// scripts/fuzz.sh.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "kbuild/scene_json_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  kbuild::ImportIssues issues;
  auto scene = kbuild::readSceneJson(text, "fuzz.json", issues);
  if (!scene && scene.error().message.empty()) std::abort();
  return 0;
}
