// Writing a ParsedText for people and programs: JSON (schema/template.schema.json) and a
// short human-readable form for `generate parse`.
//
// nlohmann_json stays inside parse_output.cpp; the API trades in strings.
#pragma once

#include <string>

#include "generate/parsed_text.h"

namespace generate {

/// The result as JSON text conforming to schema/template.schema.json: {"template": {...},
/// "operations": [...], "unused": [...], "notes": [...]}. `indent` < 0 writes one line.
std::string toJson(const ParsedText& parsed, int indent = 2);

/// Lines a person reads: scene type, objects, relations, operations, unused words.
std::string toText(const ParsedText& parsed);

/// A compact canonical summary used by the regression set: objects as "N category
/// {attributes}", relations as "rel(a, b)" with objects named by category (with "#2" for a
/// second object of the same category), operations as "kind targets [constraints] params".
/// One line per entry; deterministic.
std::string summarize(const ParsedText& parsed);

}  // namespace generate
