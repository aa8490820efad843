// Gold annotations of ../shared/design/metrics.md: one case a JSON line, with the objects a
// scene must hold (category, count, attributes), the relations between them (optionally
// distributive: "two desks, each with a monitor"), edit commands to apply first, and the
// categories that must be gone afterwards.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "kb/result.h"

namespace generate {

struct GoldObject {
  std::string name;  ///< How relations refer to it.
  std::string category;
  int count = 1;  ///< Exactly this many, or at least this many when at_least.
  bool at_least = false;
  std::map<std::string, std::string> attributes;  ///< color, material, size ("big"/"small")
};

struct GoldRelation {
  std::string rel;  ///< A metrics.md relation name.
  std::string a;    ///< Gold object name.
  std::string b;    ///< Gold object name; empty for against_wall and on_wall.
  /// "each": every instance of `each_of` ("a" or "b") takes part, each with its own partner.
  bool each = false;
  std::string each_of = "a";
};

struct GoldCase {
  std::string id;
  std::string text;
  std::string scene_type;
  std::string file;  ///< The gold file it came from (for per-file tables).
  std::vector<std::string> commands;
  std::vector<GoldObject> objects;
  std::vector<GoldRelation> relations;
  std::vector<std::string> absent;
};

/// Parses one JSON Lines case. `where` names it in messages ("dev.jsonl:7"). Errors: malformed
/// JSON, a missing id or objects, a count neither an integer >= 0 nor ">=N", a relation naming
/// no gold object, an unknown relation name or quantifier, an attribute other than color,
/// material, size.
kb::Result<GoldCase> parseGoldCase(std::string_view line, const std::string& where);
/// Every non-empty line of a JSON Lines file, each with `file` set to the path. Errors:
/// unreadable file, or the first bad case (file:line and why), or a repeated id.
kb::Result<std::vector<GoldCase>> readGoldCases(const std::string& path);

}  // namespace generate
