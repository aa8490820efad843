// Convex hull and polygon area.
#include "kbuild/polygon_hull.h"

#include <gtest/gtest.h>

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
  EXPECT_GT(signedPolygonArea(hull), 0);
  EXPECT_DOUBLE_EQ(polygonArea(hull), 2.0);
}

TEST(PolygonHull, AreaIgnoresOrientationAndDegenerateInputsGiveZero) {
  kb::Polygon2 clockwise{{0, 0}, {0, 1}, {2, 1}, {2, 0}};
  EXPECT_DOUBLE_EQ(polygonArea(clockwise), 2.0);
  EXPECT_DOUBLE_EQ(signedPolygonArea(clockwise), -2.0);
  EXPECT_EQ(convexHull({}).size(), 0u);
  EXPECT_EQ(convexHull({{1, 1}, {1, 1}}).size(), 1u);
  EXPECT_DOUBLE_EQ(polygonArea(convexHull({{0, 0}, {1, 1}, {2, 2}})), 0.0);
}

}  // namespace
}  // namespace kbuild
