// The 2D convex hull for the geometry analysers (polygon area and the other plain polygon
// routines are kb/polygon.h's: a shoelace sum needs no CGAL).
//
// It sits behind this header so that CGAL, which compiles slowly, is included by one
// translation unit only (polygon_hull_cgal.cpp). Exact predicates make the hull robust to
// the many collinear and duplicate points that grid cell corners produce.
#pragma once

#include <vector>

#include "kb/geometry.h"

namespace kbuild {

/// The convex hull of points, counter-clockwise seen from +Z, without collinear or repeated
/// vertices. Fewer than three distinct non-collinear points give a degenerate hull: the
/// distinct extreme points (0, 1 or 2 of them). Non-finite points are ignored. [Units: any]
kb::Polygon2 convexHull(const std::vector<kb::Vec2>& points);

}  // namespace kbuild
