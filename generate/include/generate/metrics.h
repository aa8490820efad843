// Judging a scene against its description (../shared/design/metrics.md): the physical
// plausibility rates over all instances, and the per-case figures against a gold annotation
// (object recall, count, attribute and relation accuracy, absent accuracy) with the list of
// what was not met, in words.
//
// Each figure is kept as met / total so that an evaluation can average over cases that have
// that kind of annotation only (a case without attributes says nothing about attributes).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "generate/scene.h"
#include "generate/scene_geometry.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

/// A share: met of total; rate() is 0 when there is nothing to count (check total first).
struct Figure {
  int met = 0;
  int total = 0;
  double rate() const { return total > 0 ? static_cast<double>(met) / total : 0.0; }
};

/// Tolerances of the plausibility rates. [m]
struct PlausibilityTolerances {
  static constexpr double kPenetration = 0.01;  ///< boxes shrunk by this on each side
  static constexpr double kSupportGap = 0.01;
  static constexpr double kRoomSlack = 0.01;
  static constexpr double kOverhangShare = 0.10;
};

/// Physical plausibility over all instances. Each `*_ids` lists the offending instances.
struct Plausibility {
  Figure collision;    ///< instances interpenetrating another / all instances
  Figure unsupported;  ///< instances above every support / all instances
  Figure out_of_room;  ///< instances leaving the room box / all instances
  Figure overhang;     ///< supported instances overhanging their surface / supported instances
  std::vector<std::string> colliding_ids, unsupported_ids, out_of_room_ids, overhanging_ids;
};

/// The boxes of a and b, each shrunk by 0.01 on every side, interpenetrate. Ignores support.
bool boxesCollide(const kb::OrientedBox& a, const kb::OrientedBox& b);
/// True when a stands in the free space under b's raised surface (a bin under a desk, a chair
/// tucked under a table): a's top is at least 0.03 below `lowest_raised_m`, the height above
/// b's bottom of b's lowest support surface higher than 0.3 m (its top when b has none).
/// Box tests cannot see that space; the collision rate and the layout both allow it.
bool fitsBeneath(const kb::OrientedBox& a, const kb::OrientedBox& b, double lowest_raised_m);
/// The lowest support surface of b more than 0.3 m above its bottom, as a height above its
/// bottom, or none.
std::optional<double> lowestRaisedSurface(const BoxObject& b);

/// Share of a's footprint outside `support` (a counter-clockwise polygon), by a 10 x 10 grid.
double footprintShareOutside(const kb::OrientedBox& a, const kb::Polygon2& support);

/// The rates of metrics.md over a scene's geometry. A pair of instances where one supports the
/// other (directly or through a chain) is never a collision. Supports: the floor, a support
/// surface or the top of an object whose footprint holds the instance's footprint centre, a
/// wall for instances with parent "wall" whose back is on a wall, the ceiling for parent
/// "ceiling". The overhang of an instance is judged against its parent's surface (its
/// support_surface, else the one at its bottom's height, else the parent's footprint), or the
/// room polygon for floor instances; wall and ceiling instances are not counted.
Plausibility plausibility(const SceneGeometry& geometry);

// --- Gold cases -------------------------------------------------------------------------------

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
};

struct GoldCase {
  std::string id;
  std::string text;
  std::string scene_type;
  std::vector<std::string> commands;
  std::vector<GoldObject> objects;
  std::vector<GoldRelation> relations;
  std::vector<std::string> absent;
};

/// Parses one JSON Lines case. `where` names it in messages ("dev.jsonl:7"). Errors: malformed
/// JSON, a missing id or objects, a count neither an integer >= 0 nor ">=N", a relation naming
/// no gold object, an unknown relation name, an attribute other than color, material, size.
kb::Result<GoldCase> parseGoldCase(std::string_view line, const std::string& where);
/// Every non-empty line of a JSON Lines file. Errors: unreadable file, or the first bad case.
kb::Result<std::vector<GoldCase>> readGoldCases(const std::string& path);

struct CaseFigures {
  Figure object_recall;
  Figure count_accuracy;
  Figure attribute_accuracy;
  Figure relation_satisfaction;
  Figure absent_accuracy;
  Plausibility plausibility;
  /// What was not met, in words ("no instance of lamp", "on(cake, table) does not hold").
  std::vector<std::string> failed;
};

/// Judges a scene against a gold case. Categories match through the KB's taxonomy (an instance
/// matches a gold category when its category is that category or lies below it; synonyms
/// resolve; names the taxonomy does not know match only themselves). Counts use a greedy
/// assignment, most specific gold category first; attributes and relations are checked over
/// all matching instances. Colour and material come from the instance's model record; big and
/// small from the KB's size prior of the gold category (p60 and p40 of the largest extent).
/// Errors: a KB read failure.
kb::Result<CaseFigures> evaluateCase(const GoldCase& gold, const Scene& scene,
                                     const kb::KnowledgeBase& kb);

}  // namespace generate
