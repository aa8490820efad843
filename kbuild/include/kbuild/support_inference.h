// Support inference: what holds each object of a corpus scene up, found from geometry where
// the corpus does not say (Sweet Home 3D homes, ProcTHOR's top-level objects, SSG objects
// whose parent was skipped).
//
// Rules, in order, for each object whose support is Unknown (others are left untouched):
//  1. Object: its bottom is within the vertical tolerance of the top of another object's box,
//     or of that object's drop-on-top surface where one is given, and the centre of its
//     footprint lies inside that object's footprint. The supporter's bottom must be strictly
//     lower and its box not flat (height > 5 mm), which keeps the relation acyclic. Among
//     several candidates the nearest surface wins, then the smaller footprint.
//  2. Floor: its bottom is within the floor tolerance of z = 0.
//  3. Wall: its footprint is within the wall tolerance of an edge of the room polygon or of
//     an extra wall segment; attachment is the side of the object facing that wall (Back for
//     a picture hung the canonical way).
//  4. Ceiling: the room height is known and its top is within the vertical tolerance of it.
//  5. Otherwise it stays Unknown.
// Objects found by rules 1-4 get support_derived = true.
#pragma once

#include <vector>

#include "kbuild/corpus.h"
#include "kbuild/corpus_geometry.h"

namespace kbuild {

struct SupportInferenceOptions {
  /// Bottom against a supporting surface or the ceiling against a top. [Units: m] [Limit: >= 0]
  double vertical_tolerance_m = 0.03;
  /// Bottom against the floor (z = 0). [Units: m] [Limit: >= 0]
  double floor_tolerance_m = 0.03;
  /// Footprint against a wall line. Room outlines are often drawn a little off the wall
  /// faces, hence the larger default. [Units: m] [Limit: >= 0]
  double wall_tolerance_m = 0.05;
  /// Per object (same indices as scene.objects): height of its drop-on-top surface above its
  /// own bottom (a mattress below the bed frame's top, a sofa seat). Missing entries, NaN or
  /// values outside (0, size_m.z] mean "the top of the box only". [Units: m]
  std::vector<double> drop_on_top_m;
  /// Wall lines besides the room polygon's edges (wall faces of a Sweet Home 3D plan). [m]
  std::vector<Segment2> extra_walls;
};

/// Fills support, support_parent, attachment and support_derived of every object of `scene`
/// whose support is Unknown, by the rules above with `tolerance_m` for every tolerance except
/// the wall one (which stays max(tolerance_m, 0.05 m)). Frame: the corpus model's (metres,
/// +Z up, floor at z = 0).
void inferSupport(CorpusScene& scene, double tolerance_m = 0.03);

/// The same with every tolerance, drop-on-top heights and extra walls given.
void inferSupport(CorpusScene& scene, const SupportInferenceOptions& options);

}  // namespace kbuild
