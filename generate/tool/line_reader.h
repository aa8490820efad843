// The prompt of `generate edit` on a terminal: libedit's line editing and history when the
// build found it (its readline-compatible interface), else plain lines.
//
// libedit decodes the terminal's bytes itself and aborts on some byte sequences that are not
// UTF-8, so the reader feeds it decoded characters instead: invalid bytes reach it as U+FFFD
// and the line comes back with the position of the first bad byte, to be refused there.
#pragma once

#include <optional>
#include <string>

struct PromptLine {
  std::string text;
  /// 0-based position in the line of the first byte that started no UTF-8 character, or -1.
  long bad_byte = -1;
  unsigned char bad_value = 0;  ///< That byte.
};

/// True when the build has line editing.
bool lineEditing();

/// Prints `prompt`, reads one line from the terminal (stdin) with line editing when there is
/// some, and adds it to the history when it is valid. nullopt at end of input.
std::optional<PromptLine> readPromptLine(const char* prompt);
