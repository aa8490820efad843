// UTF-8 validation at the boundary: every string that comes from outside (command-line
// arguments, lines read from a terminal, a script or a pipe, file names that end up in JSON
// or in the KB) is checked once where it enters, so that nothing inside has to cope with
// invalid bytes (the JSON writer, for one, throws on them).
//
// The check is the strict one of RFC 3629: no overlong forms, no surrogates, nothing above
// U+10FFFF. NUL bytes are accepted (they are valid UTF-8); callers that cannot hold them
// check for them themselves.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "kb/result.h"

namespace kb {

/// The 0-based offset of the first byte that does not start or continue a valid UTF-8
/// sequence, or nullopt when all of `text` is valid UTF-8.
std::optional<size_t> firstInvalidUtf8(std::string_view text);

/// ok() when `text` is valid UTF-8; else an Error such as
/// "the command is not valid UTF-8: byte 24 (0xE9) ...; use UTF-8 text", where `what` names
/// the string for a person ("the command", "argument 3", "file name 'x'"). Byte positions in
/// messages are 1-based.
Status checkUtf8(std::string_view text, const std::string& what);

/// Checks argv[1..argc-1]; the error names the argument ("argument 2 ('caf\uFFFD')") and the
/// byte. For tools, before they parse their flags.
Status checkArgumentsUtf8(int argc, const char* const* argv);

/// `text` with every invalid byte replaced by U+FFFD, for messages that must show a string
/// that failed the check.
std::string printableUtf8(std::string_view text);

}  // namespace kb
