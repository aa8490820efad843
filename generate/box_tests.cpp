// Box tests for layout and editing: separating axes on shrunk footprints plus z ranges.
#include "generate/box_tests.h"

#include <algorithm>
#include <cmath>

namespace generate {

bool boxesCollide(const kb::OrientedBox& a, const kb::OrientedBox& b, double shrink_m) {
  auto shrink = [shrink_m](kb::OrientedBox x) {
    const double d = 2 * shrink_m;
    x.size = {std::max(x.size.x - d, 1e-6), std::max(x.size.y - d, 1e-6),
              std::max(x.size.z - d, 1e-6)};
    x.bottom_centre.z += shrink_m;
    return x;
  };
  const kb::OrientedBox sa = shrink(a), sb = shrink(b);
  if (sa.bottom() >= sb.top() || sb.bottom() >= sa.top()) return false;
  return kb::footprintGap(sa, sb) <= 0;
}

double footprintShareOutside(const kb::OrientedBox& a, const kb::Polygon2& support) {
  constexpr int kGrid = 10;
  const double c = std::cos(a.yaw_rad), s = std::sin(a.yaw_rad);
  int outside = 0;
  for (int i = 0; i < kGrid; ++i) {
    for (int j = 0; j < kGrid; ++j) {
      const double x = ((i + 0.5) / kGrid - 0.5) * a.size.x;
      const double y = ((j + 0.5) / kGrid - 0.5) * a.size.y;
      const kb::Vec2 p{a.bottom_centre.x + c * x - s * y, a.bottom_centre.y + s * x + c * y};
      if (!kb::contains(support, p)) ++outside;
    }
  }
  return static_cast<double>(outside) / (kGrid * kGrid);
}

bool fitsBeneath(const kb::OrientedBox& a, const kb::OrientedBox& b, double lowest_raised_m) {
  return a.top() <= b.bottom() + lowest_raised_m - 0.03;
}

std::optional<double> lowestRaisedSurface(const BoxObject& b) {
  std::optional<double> lowest;
  for (const SupportLevel& s : b.surfaces) {
    double h = s.z_m - b.box.bottom();
    if (h > 0.3 && (!lowest || h < *lowest)) lowest = h;
  }
  return lowest;
}

}  // namespace generate
