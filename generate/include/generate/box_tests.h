// Box-level tests the layout sampler and the editor use on every candidate placement: cheap
// separating-axis overlap of shrunk boxes, the free space under a raised surface, and the
// share of a footprint outside a support outline.
//
// These are heuristics for proposing placements, not the evaluator's collision test (that is
// the mesh test of plausibility.h, which has no "fits beneath" exemption).
#pragma once

#include <optional>

#include "generate/scene_geometry.h"
#include "kb/oriented_box.h"

namespace generate {

/// How far apart placements keep boxes: each shrunk by this before the test, so two boxes may
/// overlap by twice it, which stays within the evaluator's 0.01 m penetration tolerance. [m]
inline constexpr double kPlacementShrink_m = 0.004;
/// The boxes of a and b, each shrunk by `shrink_m` on every side (0.01 for the box overlap
/// figure of metrics.md), interpenetrate. Ignores support.
bool boxesCollide(const kb::OrientedBox& a, const kb::OrientedBox& b, double shrink_m = 0.01);
/// True when a's top is at least 0.03 below `lowest_raised_m` above b's bottom: a may stand
/// under b's raised surface if b's geometry leaves room (the mesh test decides that).
bool fitsBeneath(const kb::OrientedBox& a, const kb::OrientedBox& b, double lowest_raised_m);
/// The lowest support surface of b more than 0.3 m above its bottom, as a height above its
/// bottom, or none.
std::optional<double> lowestRaisedSurface(const BoxObject& b);
/// Share of a's footprint outside `support` (a counter-clockwise polygon), by a 10 x 10 grid.
double footprintShareOutside(const kb::OrientedBox& a, const kb::Polygon2& support);

}  // namespace generate
