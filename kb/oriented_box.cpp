// Footprint geometry of oriented boxes: convex quadrilaterals, so overlap is a separating-
// axis test and the gap is the smallest corner-to-edge distance.
#include "kb/oriented_box.h"

#include <algorithm>
#include <cmath>

namespace kb {

namespace {

double segmentPointDistance(Vec2 a, Vec2 b, Vec2 p) {
  double dx = b.x - a.x, dy = b.y - a.y;
  double length2 = dx * dx + dy * dy;
  double t = length2 > 0 ? ((p.x - a.x) * dx + (p.y - a.y) * dy) / length2 : 0;
  t = std::clamp(t, 0.0, 1.0);
  double cx = a.x + t * dx - p.x, cy = a.y + t * dy - p.y;
  return std::sqrt(cx * cx + cy * cy);
}

bool separated(const std::array<Vec2, 4>& a, const std::array<Vec2, 4>& b) {
  for (const auto* poly : {&a, &b}) {
    for (int i = 0; i < 4; ++i) {
      Vec2 p = (*poly)[i], q = (*poly)[(i + 1) % 4];
      Vec2 axis{-(q.y - p.y), q.x - p.x};
      double min_a = 1e300, max_a = -1e300, min_b = 1e300, max_b = -1e300;
      for (const Vec2& v : a) {
        double d = v.x * axis.x + v.y * axis.y;
        min_a = std::min(min_a, d);
        max_a = std::max(max_a, d);
      }
      for (const Vec2& v : b) {
        double d = v.x * axis.x + v.y * axis.y;
        min_b = std::min(min_b, d);
        max_b = std::max(max_b, d);
      }
      if (max_a < min_b || max_b < min_a) return true;
    }
  }
  return false;
}

}  // namespace

std::array<Vec2, 4> OrientedBox::footprint() const {
  double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  double hx = size.x / 2, hy = size.y / 2;
  const double local[4][2] = {{-hx, -hy}, {hx, -hy}, {hx, hy}, {-hx, hy}};
  std::array<Vec2, 4> corners;
  for (int i = 0; i < 4; ++i) {
    corners[i] = {bottom_centre.x + c * local[i][0] - s * local[i][1],
                  bottom_centre.y + s * local[i][0] + c * local[i][1]};
  }
  return corners;
}

Vec3 OrientedBox::toLocal(Vec3 world) const {
  double dx = world.x - bottom_centre.x, dy = world.y - bottom_centre.y;
  double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
  return {c * dx + s * dy, -s * dx + c * dy, world.z - bottom_centre.z};
}

bool OrientedBox::footprintContains(Vec2 world, double margin) const {
  Vec3 local = toLocal({world.x, world.y, bottom_centre.z});
  return std::abs(local.x) <= size.x / 2 + margin && std::abs(local.y) <= size.y / 2 + margin;
}

double footprintGap(const OrientedBox& a, const OrientedBox& b) {
  auto fa = a.footprint(), fb = b.footprint();
  if (!separated(fa, fb)) return 0;
  double best = 1e300;
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      best = std::min(best, segmentPointDistance(fa[i], fa[(i + 1) % 4], fb[j]));
      best = std::min(best, segmentPointDistance(fb[i], fb[(i + 1) % 4], fa[j]));
    }
  }
  return best;
}

double wrapAngle(double angle_rad) {
  double a = std::remainder(angle_rad, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}

}  // namespace kb
