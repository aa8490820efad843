// Plane geometry shared by the corpus readers and the support inference: the oriented
// footprint of a corpus object and segment distances (polygon area, orientation and
// containment are kb/polygon.h's).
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
