// Simple polygons in the floor plane: area, orientation, containment, distance to the boundary
// and the simplicity check, written once for kbuild, generate and the tools.
//
// Polygons are kb::Polygon2: vertices in order, not closed (the last point is not repeated),
// edge i running from point i to point i + 1 and the last edge back to point 0. Everything is
// the direct O(n) (or O(n^2) for simplicity) formula in doubles: room outlines and support
// surfaces have a few dozen vertices at most. The convex hull, which needs exact predicates,
// stays in kbuild's CGAL wrapper (kbuild/polygon_hull.h).
//
// Boundary rule: contains() is closed. A point on the boundary, or within `tolerance` of it
// (default kBoundaryTolerance), is inside; callers that want a margin compare
// boundaryDistance() with it.
#pragma once

#include <optional>
#include <string>

#include "kb/geometry.h"

namespace kb {

/// How close to the boundary a point must be to count as on it. [Units: m]
inline constexpr double kBoundaryTolerance = 1e-9;

/// Shoelace signed area: positive when the polygon is counter-clockwise seen from +Z, negative
/// when clockwise; 0 for fewer than three vertices. The sum runs over the edges in order, so
/// the result is the same to the bit for the same vertex list. [Units: square of the input's]
double signedArea(const Polygon2& polygon);

/// The area enclosed, whatever the orientation: |signedArea|. [Units: square of the input's]
double polygonArea(const Polygon2& polygon);

enum class Orientation { CounterClockwise, Clockwise, Degenerate };

/// CounterClockwise or Clockwise by the sign of signedArea; Degenerate when it is 0.
Orientation orientation(const Polygon2& polygon);

/// Reverses the vertex order when the polygon is clockwise, so that it is counter-clockwise
/// seen from +Z (the kb::Polygon2 convention). Returns true when it reversed. A polygon with
/// zero area is left as it is.
bool makeCounterClockwise(Polygon2& polygon);

/// Closed point-in-polygon (see the boundary rule above): true when p lies inside the polygon
/// by the even-odd rule or within `tolerance` of its boundary. Either orientation; false for
/// fewer than three vertices. [Units: tolerance in the input's]
bool contains(const Polygon2& polygon, Vec2 p, double tolerance = kBoundaryTolerance);

/// Distance from p to the nearest edge (0 on the boundary), wherever p is; infinity for an
/// empty polygon. [Units: input's]
double boundaryDistance(const Polygon2& polygon, Vec2 p);

/// Distance from p to the closed segment ab (to a when a == b). [Units: input's]
double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b);

/// True when the closed segments ab and cd share a point (touching counts).
bool segmentsTouch(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

/// Why a polygon is not simple. Indices name points (RepeatedPoint: points first and second)
/// or edges (EdgesTouch: edges first and second).
struct PolygonProblem {
  enum class Kind { TooFewPoints, NotFinite, RepeatedPoint, EdgesTouch, NoArea } kind;
  int first = -1, second = -1;
};

/// The first reason the polygon is not a simple polygon with an area, or nothing when it is.
/// The checks, in order: at least 3 points; finite coordinates; no edge shorter than
/// `min_edge` (two consecutive points the same); no two edges that are not neighbours share a
/// point (closed test: touching counts; neighbours share their common vertex only); |area| at
/// least `min_area`. Either orientation. [Units: min_edge in the input's, min_area its square]
std::optional<PolygonProblem> simplicityProblem(const Polygon2& polygon, double min_edge = 1e-6,
                                                double min_area = 1e-6);

/// The problem in words, naming the points or edges: "points 1 and 2 are the same point",
/// "edges 1 and 3 cross; the outline must be a simple polygon", "encloses no area".
std::string describe(const PolygonProblem& problem);

}  // namespace kb
