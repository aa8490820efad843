// The limits on how many objects a text may ask for. A description or command that asks for
// more objects than a room can hold ("There are 1000000 chairs.") would otherwise make the
// layout run for minutes; one that asks for none or a negative number ("-3 chairs") would be
// read as something else. Both are refused with the words and the limit (docs/parser.md).
//
// The check runs where a parse is turned into objects (generateScene, Editor::apply), apart
// from the parser, and reads both the parse (counts per category) and the text (signs and
// digit strings the tokenizer drops or cannot hold).
#pragma once

#include <string>

#include "generate/parsed_text.h"
#include "kb/result.h"

namespace generate {

/// At most this many objects of one category from one text.
inline constexpr int kMaxObjectsPerCategory = 100;
/// At most this many objects in one scene: the text's own plus those already in the scene.
inline constexpr int kMaxObjectsPerScene = 300;

/// Checks the counts `text` asks for, as `parsed` read them. `objects_in_scene` is the number
/// of objects the scene already holds (0 for a new scene). Errors, naming the words: a
/// negative number ("-3 chairs"), a count of zero, a number too long to be a count, more than
/// kMaxObjectsPerCategory of one category, more than kMaxObjectsPerScene in the scene.
kb::Status checkCounts(const ParsedText& parsed, const std::string& text, int objects_in_scene = 0);

}  // namespace generate
