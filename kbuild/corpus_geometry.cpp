// Floor-plane geometry for the corpus readers: oriented footprints and segment distances, in
// plain doubles.
//
// Inputs are small (room polygons of a few dozen vertices, scenes of at most a few hundred
// objects), so every routine is the direct O(n) formula with no acceleration structure.
#include "kbuild/corpus_geometry.h"

#include <algorithm>
#include <cmath>

#include "kb/polygon.h"

namespace kbuild {

namespace {

kb::Vec2 minus(kb::Vec2 a, kb::Vec2 b) { return {a.x - b.x, a.y - b.y}; }
double cross2(kb::Vec2 a, kb::Vec2 b) { return a.x * b.y - a.y * b.x; }

/// Sign of the turn a -> b -> c: >0 counter-clockwise.
double orient(kb::Vec2 a, kb::Vec2 b, kb::Vec2 c) { return cross2(minus(b, a), minus(c, a)); }

bool segmentsCross(const Segment2& s, const Segment2& t) {
  const double d1 = orient(s.a, s.b, t.a), d2 = orient(s.a, s.b, t.b);
  const double d3 = orient(t.a, t.b, s.a), d4 = orient(t.a, t.b, s.b);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

}  // namespace

double pointSegmentDistance(kb::Vec2 p, const Segment2& s) {
  return kb::pointSegmentDistance(p, s.a, s.b);
}

double segmentDistance(const Segment2& s, const Segment2& t) {
  if (segmentsCross(s, t)) return 0;
  return std::min({pointSegmentDistance(s.a, t), pointSegmentDistance(s.b, t),
                   pointSegmentDistance(t.a, s), pointSegmentDistance(t.b, s)});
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
