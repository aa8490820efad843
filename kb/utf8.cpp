// The UTF-8 check of kb/utf8.h: a byte-wise decoder of RFC 3629's well-formed sequences
// (Unicode 15, table 3-7), no allocation on the valid path.
#include "kb/utf8.h"

#include <cstdio>

namespace kb {

namespace {

// Length of the well-formed sequence starting at text[i], or 0 when there is none.
size_t sequenceLength(std::string_view text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return 1;
  size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // the allowed range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    length = 2;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    length = 3;
    if (b0 == 0xE0) low = 0xA0;   // no overlong forms
    if (b0 == 0xED) high = 0x9F;  // no surrogates
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    length = 4;
    if (b0 == 0xF0) low = 0x90;   // no overlong forms
    if (b0 == 0xF4) high = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (size_t k = 2; k < length; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return length;
}

}  // namespace

std::optional<size_t> firstInvalidUtf8(std::string_view text) {
  for (size_t i = 0; i < text.size();) {
    const size_t n = sequenceLength(text, i);
    if (n == 0) return i;
    i += n;
  }
  return std::nullopt;
}

Status checkUtf8(std::string_view text, const std::string& what) {
  const std::optional<size_t> bad = firstInvalidUtf8(text);
  if (!bad) return ok();
  char hex[8];
  std::snprintf(hex, sizeof hex, "0x%02X", static_cast<unsigned char>(text[*bad]));
  return fail(what + " is not valid UTF-8: byte " + std::to_string(*bad + 1) + " (" + hex +
              ") of \"" + printableUtf8(text) + "\" starts no UTF-8 character; use UTF-8 text");
}

Status checkArgumentsUtf8(int argc, const char* const* argv) {
  for (int i = 1; i < argc; ++i) {
    if (Status s = checkUtf8(argv[i], "argument " + std::to_string(i)); !s) return s;
  }
  return ok();
}

std::string printableUtf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size();) {
    const size_t n = sequenceLength(text, i);
    if (n == 0) {
      out += "\xEF\xBF\xBD";  // U+FFFD
      ++i;
    } else {
      out.append(text.substr(i, n));
      i += n;
    }
  }
  return out;
}

}  // namespace kb
