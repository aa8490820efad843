// Planar polygon helpers for the geometry analysers: the 2D convex hull and polygon area.
//
// They sit behind this header so that CGAL, which compiles slowly, is included by one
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

/// Area enclosed by a simple polygon, whatever its orientation (the absolute shoelace sum);
/// 0 for fewer than three vertices. [Units: square of the input's]
double polygonArea(const kb::Polygon2& polygon);

/// Signed area: positive when polygon is counter-clockwise seen from +Z.
double signedPolygonArea(const kb::Polygon2& polygon);

}  // namespace kbuild
