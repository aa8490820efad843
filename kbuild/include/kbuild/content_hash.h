// A 64-bit FNV-1a content hash, printed as 16 hex digits: what the import compares to decide
// whether a model's analysed results can be reused. Not cryptographic; inputs are trusted
// files, and the cost of a collision is a stale analysis, not a security hole.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>

namespace kbuild {

class ContentHash {
 public:
  /// Adds bytes; a length prefix keeps ("ab","c") and ("a","bc") apart.
  ContentHash& add(std::string_view bytes);
  ContentHash& add(uint64_t value);
  ContentHash& add(double value);
  std::string hex() const;

 private:
  void mix(const unsigned char* data, size_t size);
  uint64_t state_ = 1469598103934665603ull;
};

}  // namespace kbuild
