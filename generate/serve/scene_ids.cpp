// newSceneId(): four 32-bit draws of std::random_device (libstdc++ reads getrandom() or
// /dev/urandom on Linux, never a seeded engine).
#include "generate/serve/scene_ids.h"

#include <random>

namespace generate::serve {

std::string newSceneId() {
  static const char kHex[] = "0123456789abcdef";
  std::random_device device;
  std::string id;
  for (int i = 0; i < 4; ++i) {
    uint32_t v = device();
    for (int k = 0; k < 8; ++k, v >>= 4) id += kHex[v & 0xF];
  }
  return id;
}

bool isSceneId(std::string_view id) {
  if (id.size() != 32) return false;
  for (char c : id) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

}  // namespace generate::serve
