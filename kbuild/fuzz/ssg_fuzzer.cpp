// libFuzzer target for the Stanford scene graph reader: any bytes as an .ssg file, read at a
// fixed unit. Checks that reading never crashes or hangs, that an error has a message, and that
// every object read has finite numbers. Built by scripts/fuzz.sh.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "kbuild/ssg_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  kbuild::ImportIssues issues;
  auto scene = kbuild::readSsgScene(text, "fuzz.ssg", 0.0173, issues);
  if (!scene) {
    if (scene.error().message.empty()) std::abort();
    return 0;
  }
  for (const kbuild::CorpusObject& o : scene->objects) {
    if (!std::isfinite(o.position_m.x) || !std::isfinite(o.position_m.y) ||
        !std::isfinite(o.position_m.z))
      std::abort();
  }
  return 0;
}
