// The convex hull (CGAL), checked with kb/polygon.h's area.
#include "kbuild/polygon_hull.h"

#include <gtest/gtest.h>

#include "kb/polygon.h"

namespace kbuild {
namespace {

TEST(PolygonHull, HullOfGridPointsIsTheCounterClockwiseRectangle) {
  std::vector<kb::Vec2> points;
  for (int i = 0; i <= 4; ++i) {
    for (int j = 0; j <= 2; ++j) points.push_back({i * 0.5, j * 0.5});
  }
  points.push_back({1.0, 0.5});  // duplicate
  kb::Polygon2 hull = convexHull(points);
  ASSERT_EQ(hull.size(), 4u);  // collinear boundary points dropped
  EXPECT_GT(kb::signedArea(hull), 0);
  EXPECT_DOUBLE_EQ(kb::polygonArea(hull), 2.0);
}

TEST(PolygonHull, DegenerateInputsGiveDegenerateHulls) {
  EXPECT_EQ(convexHull({}).size(), 0u);
  EXPECT_EQ(convexHull({{1, 1}, {1, 1}}).size(), 1u);
  EXPECT_DOUBLE_EQ(kb::polygonArea(convexHull({{0, 0}, {1, 1}, {2, 2}})), 0.0);
}

}  // namespace
}  // namespace kbuild
