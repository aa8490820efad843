// libFuzzer target for generate's scene file reader (sceneFromJson, what `generate edit` opens):
// any bytes as a scene file. Checks that reading never crashes or hangs, that an error has a
// message, and that a scene read writes and reads back to the same text. Built by
// scripts/fuzz.sh.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "generate/scene_json.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto scene = generate::sceneFromJson(text, "fuzz.json");
  if (!scene) {
    if (scene.error().message.empty()) std::abort();
    return 0;
  }
  const std::string written = generate::sceneToJson(*scene);
  auto again = generate::sceneFromJson(written, "rewritten.json");
  if (!again || generate::sceneToJson(*again) != written) std::abort();
  return 0;
}
