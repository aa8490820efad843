// Shape rules: a broad category made specific by size and by where the thing hangs.
//
// Catalog names and corpus labels often give only the broad word ("Lamp", "Stove",
// "Carpet"), while what a scene needs is the specific kind: a lamp 1.6 m tall is a floor
// lamp, a lamp hanging 2 m up a ceiling lamp, a 5 cm "stove" a hob. The rules are data
// (data/category_shapes.tsv): per broad category, an ordered list of (specific category,
// conditions); the first row whose conditions hold wins. The same rules are applied to
// models at import and to corpus objects when priors are mined, so both speak of the same
// categories.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kb/geometry.h"
#include "kb/result.h"
#include "kb/taxonomy.h"

namespace kbuild {

/// What the rules may look at. Lengths in metres.
struct ShapeFacts {
  kb::Vec3 size_m;       ///< Extent along X, Y, Z (Z up).
  double bottom_m = 0;   ///< Height of the bottom above the floor.
  bool on_wall = false;  ///< Hangs on a wall.
  bool on_ceiling = false;  ///< Hangs from the ceiling.
  /// The room it is for: a corpus scene's type, or a catalog's own category ("kitchen").
  std::string scene_type;
};

class ShapeRules {
 public:
  /// Parses the TSV text (format in data/category_shapes.tsv). Errors name `source:line`:
  /// a wrong number of columns, an unknown condition or a bad number.
  static kb::Result<ShapeRules> parse(const std::string& text, const std::string& source);
  static kb::Result<ShapeRules> load(const std::string& tsv_path);

  /// Every category a rule names must be in the taxonomy, and each specific category a
  /// descendant of its broad one or a sibling (a 5 cm "stove" is a hob, which is no stove).
  /// The error lists every bad row.
  kb::Status check(const kb::Taxonomy& taxonomy) const;

  /// The rules whose categories the taxonomy has (a KB built from a small taxonomy of its
  /// own uses the rules that apply to it).
  ShapeRules restrictedTo(const kb::Taxonomy& taxonomy) const;

  /// The specific category for a thing mapped to exactly `category` (not a descendant), or
  /// nullopt when no rule of that category holds (or there are none).
  std::optional<std::string> refine(const std::string& category, const ShapeFacts& facts) const;

  bool empty() const { return rules_.empty(); }

 private:
  struct Condition {
    enum class Kind { Height, Largest, Bottom, Wall, Ceiling, Scene } kind = Kind::Height;
    bool at_least = true;  ///< >= X when true, < X when false
    double value = 0;
    std::string scene_type;  ///< for Scene
  };
  struct Rule {
    std::string category, specific;
    std::vector<Condition> conditions;
    int line = 0;
  };
  static bool holds(const Condition& c, const ShapeFacts& facts);
  std::vector<Rule> rules_;
  std::string source_;
};

}  // namespace kbuild
