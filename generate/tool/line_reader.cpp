// The terminal prompt (line_reader.h): libedit through readline(), with our own getc that
// decodes UTF-8 so that libedit never sees a byte sequence it cannot decode.
#include "line_reader.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <iostream>

#ifdef SCENESEER_HAVE_READLINE
#include <editline/readline.h>
#endif

namespace {

#ifdef SCENESEER_HAVE_READLINE
// State of the decoder across calls: one pushed-back byte, the position in the current line
// and the first invalid byte seen in it.
int g_pushed = -1;
long g_position = 0;
long g_bad = -1;
unsigned char g_bad_value = 0;

int nextByte() {
  if (g_pushed >= 0) {
    const int b = g_pushed;
    g_pushed = -1;
    return b;
  }
  unsigned char c = 0;
  for (;;) {
    const ssize_t n = ::read(STDIN_FILENO, &c, 1);
    if (n == 1) break;
    if (n < 0 && errno == EINTR) continue;
    return -1;
  }
  return c;
}

void noteBad(int byte, long at) {
  if (g_bad < 0) {
    g_bad = at;
    g_bad_value = static_cast<unsigned char>(byte);
  }
}

// One character for libedit: a code point decoded from UTF-8, U+FFFD for a bad byte.
int decodedGetc(FILE*) {
  const int b0 = nextByte();
  if (b0 < 0) return -1;
  const long at = g_position++;
  if (b0 == '\n' || b0 == '\r') g_position = 0;
  if (b0 < 0x80) return b0;
  int length = 0, low = 0x80, high = 0xBF, cp = 0;
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    length = 2;
    cp = b0 & 0x1F;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    length = 3;
    cp = b0 & 0x0F;
    if (b0 == 0xE0) low = 0xA0;
    if (b0 == 0xED) high = 0x9F;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    length = 4;
    cp = b0 & 0x07;
    if (b0 == 0xF0) low = 0x90;
    if (b0 == 0xF4) high = 0x8F;
  } else {
    noteBad(b0, at);
    return 0xFFFD;
  }
  for (int k = 1; k < length; ++k) {
    const int b = nextByte();
    if (b < 0 || b < (k == 1 ? low : 0x80) || b > (k == 1 ? high : 0xBF)) {
      if (b >= 0) g_pushed = b;  // read again as the start of the next character
      noteBad(b0, at);
      return 0xFFFD;
    }
    ++g_position;
    cp = (cp << 6) | (b & 0x3F);
  }
  return cp;
}
#endif

}  // namespace

bool lineEditing() {
#ifdef SCENESEER_HAVE_READLINE
  return true;
#else
  return false;
#endif
}

std::optional<PromptLine> readPromptLine(const char* prompt) {
#ifdef SCENESEER_HAVE_READLINE
  rl_getc_function = decodedGetc;
  g_position = 0;
  g_bad = -1;
  char* raw = readline(prompt);
  if (!raw) return std::nullopt;
  PromptLine line{raw, g_bad, g_bad_value};
  std::free(raw);
  if (!line.text.empty() && line.bad_byte < 0) add_history(line.text.c_str());
  return line;
#else
  std::printf("%s", prompt);
  std::fflush(stdout);
  PromptLine line;
  if (!std::getline(std::cin, line.text)) return std::nullopt;
  return line;
#endif
}
