// kbuild's CGAL wrapper: the convex hull, the only kbuild file that includes
// CGAL. Uses the exact-predicates, inexact-constructions kernel: hull orientation tests are
// exact, coordinates are doubles, and no CGAL type escapes this file.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <cmath>
#include <iterator>

#include "kbuild/polygon_hull.h"

namespace kbuild {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_2;
}  // namespace

kb::Polygon2 convexHull(const std::vector<kb::Vec2>& points) {
  std::vector<Point> input;
  input.reserve(points.size());
  for (const kb::Vec2& p : points) {
    if (std::isfinite(p.x) && std::isfinite(p.y)) input.emplace_back(p.x, p.y);
  }
  std::vector<Point> hull;
  // CGAL's default hull (Akl-Toussaint) returns the extreme points counter-clockwise.
  CGAL::convex_hull_2(input.begin(), input.end(), std::back_inserter(hull));
  kb::Polygon2 polygon;
  polygon.reserve(hull.size());
  for (const Point& p : hull) polygon.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
  return polygon;
}

}  // namespace kbuild
