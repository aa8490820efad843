// The polygon routines of polygon.h: shoelace area, crossing-number containment with a closed
// boundary, segment distances and the quadratic all-pairs simplicity test.
#include "kb/polygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kb {

namespace {

/// Sign of the turn a -> b -> c: > 0 counter-clockwise.
double orient(Vec2 a, Vec2 b, Vec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

}  // namespace

double signedArea(const Polygon2& polygon) {
  if (polygon.size() < 3) return 0;
  double twice = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return twice / 2;
}

double polygonArea(const Polygon2& polygon) { return std::abs(signedArea(polygon)); }

Orientation orientation(const Polygon2& polygon) {
  const double area = signedArea(polygon);
  if (area > 0) return Orientation::CounterClockwise;
  if (area < 0) return Orientation::Clockwise;
  return Orientation::Degenerate;
}

double pointSegmentDistance(Vec2 p, Vec2 a, Vec2 b) {
  const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / len2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y);
}

bool makeCounterClockwise(Polygon2& polygon) {
  if (orientation(polygon) != Orientation::Clockwise) return false;
  std::reverse(polygon.begin(), polygon.end());
  return true;
}

double boundaryDistance(const Polygon2& polygon, Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < polygon.size(); ++i) {
    best = std::min(best, pointSegmentDistance(p, polygon[i], polygon[(i + 1) % polygon.size()]));
  }
  return best;
}

bool contains(const Polygon2& polygon, Vec2 p, double tolerance) {
  if (polygon.size() < 3) return false;
  if (boundaryDistance(polygon, p) <= tolerance) return true;
  bool inside = false;
  for (size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Vec2 a = polygon[i], b = polygon[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

bool segmentsTouch(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a),
               o4 = orient(c, d, b);
  auto within = [](Vec2 p, Vec2 q, Vec2 r) {  // r on the line pq: inside its box?
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
    return true;
  }
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) ||
         (o3 == 0 && within(c, d, a)) || (o4 == 0 && within(c, d, b));
}

std::optional<PolygonProblem> simplicityProblem(const Polygon2& polygon, double min_edge,
                                                double min_area) {
  using Kind = PolygonProblem::Kind;
  const size_t n = polygon.size();
  if (n < 3) return PolygonProblem{Kind::TooFewPoints};
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(polygon[i].x) || !std::isfinite(polygon[i].y)) {
      return PolygonProblem{Kind::NotFinite, static_cast<int>(i)};
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const Vec2 a = polygon[i], b = polygon[(i + 1) % n];
    if (std::hypot(b.x - a.x, b.y - a.y) < min_edge) {
      return PolygonProblem{Kind::RepeatedPoint, static_cast<int>(i),
                            static_cast<int>((i + 1) % n)};
    }
  }
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (segmentsTouch(polygon[i], polygon[(i + 1) % n], polygon[j], polygon[(j + 1) % n])) {
        return PolygonProblem{Kind::EdgesTouch, static_cast<int>(i), static_cast<int>(j)};
      }
    }
  }
  if (polygonArea(polygon) < min_area) return PolygonProblem{Kind::NoArea};
  return std::nullopt;
}

std::string describe(const PolygonProblem& problem) {
  const std::string first = std::to_string(problem.first), second = std::to_string(problem.second);
  switch (problem.kind) {
    case PolygonProblem::Kind::TooFewPoints:
      return "has fewer than 3 points";
    case PolygonProblem::Kind::NotFinite:
      return "point " + first + " is not finite";
    case PolygonProblem::Kind::RepeatedPoint:
      return "points " + first + " and " + second + " are the same point";
    case PolygonProblem::Kind::EdgesTouch:
      return "edges " + first + " and " + second + " cross; the outline must be a simple polygon";
    case PolygonProblem::Kind::NoArea:
      return "encloses no area";
  }
  return "is not a simple polygon";
}

}  // namespace kb
