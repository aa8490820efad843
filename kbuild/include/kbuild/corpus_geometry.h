// Plane geometry shared by the corpus readers and the support inference: point in polygon,
// polygon orientation, the oriented footprint of a corpus object and segment distances.
//
// Everything here works in the floor plane (world XY, metres) of the corpus model; heights
// are the callers' business. The functions are small and header-declared only so that the
// three readers and support_inference.cpp share one implementation; they need nothing but the
// standard library (polygon_hull.h has CGAL-backed helpers, which the readers do not need).
#pragma once

#include <array>

#include "kb/geometry.h"
#include "kb/oriented_box.h"
#include "kbuild/corpus.h"

namespace kbuild {

/// A line segment in the floor plane. [Units: m]
struct Segment2 {
  kb::Vec2 a, b;
};

/// Shoelace signed area: positive when the polygon is counter-clockwise seen from +Z; 0 for
/// fewer than three vertices. [Units: square of the input's]
double shoelaceArea(const kb::Polygon2& polygon);

/// Reverses the polygon in place when it is clockwise, so that it is counter-clockwise seen
/// from +Z (the kb::Polygon2 convention). Polygons with zero area are left as they are.
void orientCounterClockwise(kb::Polygon2& polygon);

/// True when p lies inside the simple polygon or on its boundary (within 1e-9). Either
/// orientation; false for fewer than three vertices.
bool pointInPolygon(const kb::Polygon2& polygon, kb::Vec2 p);

/// Distance from p to the nearest edge of the polygon (0 on the boundary); infinity for an
/// empty polygon. [Units: input's]
double distanceToPolygonBoundary(const kb::Polygon2& polygon, kb::Vec2 p);

/// Distance from p to segment s. [Units: input's]
double pointSegmentDistance(kb::Vec2 p, const Segment2& s);

/// Shortest distance between two segments; 0 when they cross or touch. [Units: input's]
double segmentDistance(const Segment2& s, const Segment2& t);

/// The four corners of an object's footprint (its box seen from above), counter-clockwise,
/// starting at the front-left corner: position_m rotated by yaw_rad, size_m.x by size_m.y.
std::array<kb::Vec2, 4> footprintCorners(const CorpusObject& object);

/// p expressed in the object's own horizontal frame (origin at the footprint centre, +X to
/// the object's right, +Y towards its back). [Units: m]
kb::Vec2 toObjectFrame(const CorpusObject& object, kb::Vec2 p);

/// Angle wrapped into (-pi, pi]: the one shared definition lives in kb.
using kb::wrapAngle;

}  // namespace kbuild
