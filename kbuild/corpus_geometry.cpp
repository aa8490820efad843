// Floor-plane geometry for the corpus readers: shoelace area, crossing-number point in
// polygon, oriented footprints and segment distances, in plain doubles.
//
// Inputs are small (room polygons of a few dozen vertices, scenes of at most a few hundred
// objects), so every routine is the direct O(n) formula with no acceleration structure.
#include "kbuild/corpus_geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kbuild {

namespace {

kb::Vec2 minus(kb::Vec2 a, kb::Vec2 b) { return {a.x - b.x, a.y - b.y}; }
double dot2(kb::Vec2 a, kb::Vec2 b) { return a.x * b.x + a.y * b.y; }
double cross2(kb::Vec2 a, kb::Vec2 b) { return a.x * b.y - a.y * b.x; }

/// Sign of the turn a -> b -> c: >0 counter-clockwise.
double orient(kb::Vec2 a, kb::Vec2 b, kb::Vec2 c) { return cross2(minus(b, a), minus(c, a)); }

bool segmentsCross(const Segment2& s, const Segment2& t) {
  const double d1 = orient(s.a, s.b, t.a), d2 = orient(s.a, s.b, t.b);
  const double d3 = orient(t.a, t.b, s.a), d4 = orient(t.a, t.b, s.b);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

}  // namespace

double shoelaceArea(const kb::Polygon2& polygon) {
  if (polygon.size() < 3) return 0;
  double twice = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const kb::Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return twice / 2;
}

void orientCounterClockwise(kb::Polygon2& polygon) {
  if (shoelaceArea(polygon) < 0) std::reverse(polygon.begin(), polygon.end());
}

double pointSegmentDistance(kb::Vec2 p, const Segment2& s) {
  const kb::Vec2 d = minus(s.b, s.a);
  const double len2 = dot2(d, d);
  double t = len2 > 0 ? dot2(minus(p, s.a), d) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  const kb::Vec2 q{s.a.x + t * d.x, s.a.y + t * d.y};
  return std::hypot(p.x - q.x, p.y - q.y);
}

double segmentDistance(const Segment2& s, const Segment2& t) {
  if (segmentsCross(s, t)) return 0;
  return std::min({pointSegmentDistance(s.a, t), pointSegmentDistance(s.b, t),
                   pointSegmentDistance(t.a, s), pointSegmentDistance(t.b, s)});
}

double distanceToPolygonBoundary(const kb::Polygon2& polygon, kb::Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < polygon.size(); ++i) {
    best = std::min(best, pointSegmentDistance(p, {polygon[i], polygon[(i + 1) % polygon.size()]}));
  }
  return best;
}

bool pointInPolygon(const kb::Polygon2& polygon, kb::Vec2 p) {
  if (polygon.size() < 3) return false;
  if (distanceToPolygonBoundary(polygon, p) <= 1e-9) return true;
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const kb::Vec2 a = polygon[i], b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

std::array<kb::Vec2, 4> footprintCorners(const CorpusObject& object) {
  const double c = std::cos(object.yaw_rad), s = std::sin(object.yaw_rad);
  const double hx = object.size_m.x / 2, hy = object.size_m.y / 2;
  const kb::Vec2 local[4] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  std::array<kb::Vec2, 4> out;
  for (int i = 0; i < 4; ++i) {
    out[i] = {object.position_m.x + c * local[i].x - s * local[i].y,
              object.position_m.y + s * local[i].x + c * local[i].y};
  }
  return out;
}

kb::Vec2 toObjectFrame(const CorpusObject& object, kb::Vec2 p) {
  const double c = std::cos(object.yaw_rad), s = std::sin(object.yaw_rad);
  const double dx = p.x - object.position_m.x, dy = p.y - object.position_m.y;
  return {c * dx + s * dy, -s * dx + c * dy};
}

}  // namespace kbuild
