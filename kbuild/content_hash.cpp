// FNV-1a, 64 bit.
#include "kbuild/content_hash.h"

#include <cstdio>
#include <cstring>

namespace kbuild {

void ContentHash::mix(const unsigned char* data, size_t size) {
  for (size_t i = 0; i < size; ++i) {
    state_ ^= data[i];
    state_ *= 1099511628211ull;
  }
}

ContentHash& ContentHash::add(std::string_view bytes) {
  add(static_cast<uint64_t>(bytes.size()));
  mix(reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size());
  return *this;
}

ContentHash& ContentHash::add(uint64_t value) {
  unsigned char bytes[8];
  for (int i = 0; i < 8; ++i) bytes[i] = static_cast<unsigned char>(value >> (8 * i));
  mix(bytes, 8);
  return *this;
}

ContentHash& ContentHash::add(double value) {
  uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return add(bits);
}

std::string ContentHash::hex() const {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(state_));
  return text;
}

}  // namespace kbuild
