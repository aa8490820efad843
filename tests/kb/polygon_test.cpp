// Tests of kb/polygon.h: signed area and orientation, the closed boundary rule of contains(),
// distances to the boundary and the simplicity check with the problem it names.
#include "kb/polygon.h"

#include <gtest/gtest.h>

#include <cmath>

namespace kb {
namespace {

const Polygon2 kSquare{{0, 0}, {2, 0}, {2, 2}, {0, 2}};               // counter-clockwise
const Polygon2 kEll{{0, 0}, {4, 0}, {4, 1}, {1, 1}, {1, 3}, {0, 3}};  // an L, area 4 + 2

TEST(Polygon, SignedAreaIsPositiveCounterClockwiseAndNegativeClockwise) {
  EXPECT_DOUBLE_EQ(signedArea(kSquare), 4.0);
  EXPECT_DOUBLE_EQ(signedArea(kEll), 6.0);
  Polygon2 clockwise(kSquare.rbegin(), kSquare.rend());
  EXPECT_DOUBLE_EQ(signedArea(clockwise), -4.0);
  EXPECT_DOUBLE_EQ(polygonArea(clockwise), 4.0);
  EXPECT_DOUBLE_EQ(signedArea({{0, 0}, {1, 1}}), 0.0);  // fewer than three points
  EXPECT_EQ(orientation(kSquare), Orientation::CounterClockwise);
  EXPECT_EQ(orientation(clockwise), Orientation::Clockwise);
  EXPECT_EQ(orientation({{0, 0}, {1, 0}, {2, 0}}), Orientation::Degenerate);
}

TEST(Polygon, MakeCounterClockwiseReversesOnlyAClockwisePolygon) {
  Polygon2 p(kSquare.rbegin(), kSquare.rend());
  EXPECT_TRUE(makeCounterClockwise(p));
  EXPECT_GT(signedArea(p), 0);
  EXPECT_FALSE(makeCounterClockwise(p));
  Polygon2 flat{{0, 0}, {1, 0}, {2, 0}};
  EXPECT_FALSE(makeCounterClockwise(flat));
  EXPECT_DOUBLE_EQ(flat[1].x, 1.0);
}

TEST(Polygon, ContainsCountsTheBoundaryAsInside) {
  EXPECT_TRUE(contains(kSquare, {1, 1}));
  EXPECT_FALSE(contains(kSquare, {3, 1}));
  // Every side and every corner, including the right and top edges that a half-open
  // crossing test would leave out.
  for (Vec2 p : {Vec2{0, 1}, Vec2{2, 1}, Vec2{1, 0}, Vec2{1, 2}, Vec2{0, 0}, Vec2{2, 2}}) {
    EXPECT_TRUE(contains(kSquare, p)) << p.x << ", " << p.y;
  }
  EXPECT_TRUE(contains(kSquare, {2 + 1e-10, 1}));  // within the default tolerance
  EXPECT_FALSE(contains(kSquare, {2 + 1e-6, 1}));
  EXPECT_TRUE(contains(kSquare, {2 + 1e-6, 1}, 1e-5));  // a caller's tolerance
  // The notch of the L is outside, its inner corner on the boundary.
  EXPECT_FALSE(contains(kEll, {2, 2}));
  EXPECT_TRUE(contains(kEll, {1, 1}));
  EXPECT_TRUE(contains(Polygon2(kEll.rbegin(), kEll.rend()), {0.5, 2}));  // either orientation
  EXPECT_FALSE(contains({{0, 0}, {1, 0}}, {0.5, 0}));                     // not a polygon
}

TEST(Polygon, BoundaryDistanceIsToTheNearestEdgeInsideOrOut) {
  EXPECT_DOUBLE_EQ(boundaryDistance(kSquare, {1, 0.5}), 0.5);
  EXPECT_DOUBLE_EQ(boundaryDistance(kSquare, {5, 2}), 3.0);
  EXPECT_DOUBLE_EQ(boundaryDistance(kSquare, {3, 3}), std::sqrt(2.0));  // to the corner
  EXPECT_DOUBLE_EQ(boundaryDistance(kSquare, {2, 1}), 0.0);
  EXPECT_TRUE(std::isinf(boundaryDistance({}, {0, 0})));
  EXPECT_DOUBLE_EQ(pointSegmentDistance({1, 1}, {0, 0}, {0, 0}), std::sqrt(2.0));
}

TEST(Polygon, SegmentsTouchIsClosed) {
  EXPECT_TRUE(segmentsTouch({0, 0}, {2, 2}, {0, 2}, {2, 0}));   // cross
  EXPECT_TRUE(segmentsTouch({0, 0}, {2, 0}, {1, 0}, {1, 5}));   // an end on the other
  EXPECT_TRUE(segmentsTouch({0, 0}, {2, 0}, {1, 0}, {3, 0}));   // collinear overlap
  EXPECT_FALSE(segmentsTouch({0, 0}, {2, 0}, {3, 0}, {4, 0}));  // collinear apart
  EXPECT_FALSE(segmentsTouch({0, 0}, {2, 0}, {0, 1}, {2, 1}));
}

TEST(Polygon, SimplicityProblemNamesThePointsOrEdges) {
  EXPECT_FALSE(simplicityProblem(kSquare));
  EXPECT_FALSE(simplicityProblem(kEll));
  EXPECT_FALSE(simplicityProblem(Polygon2(kEll.rbegin(), kEll.rend())));

  using Kind = PolygonProblem::Kind;
  auto problem = simplicityProblem({{0, 0}, {4, 0}, {0, 3}, {4, 3}});  // a bow tie
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->kind, Kind::EdgesTouch);
  EXPECT_EQ(describe(*problem), "edges 1 and 3 cross; the outline must be a simple polygon");
  // Two edges that only touch are not simple either (the closed rule): a vertex on an edge.
  problem = simplicityProblem({{0, 0}, {4, 0}, {4, 3}, {2, 0}, {0, 3}});
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->kind, Kind::EdgesTouch);
  problem = simplicityProblem({{0, 0}, {4, 0}, {4, 0}, {0, 3}});
  ASSERT_TRUE(problem);
  EXPECT_EQ(describe(*problem), "points 1 and 2 are the same point");
  problem = simplicityProblem({{0, 0}, {1, 0}, {2, 0}});
  ASSERT_TRUE(problem);
  EXPECT_EQ(problem->kind, Kind::NoArea);
  EXPECT_EQ(simplicityProblem({{0, 0}, {1, 0}})->kind, Kind::TooFewPoints);
  EXPECT_EQ(simplicityProblem({{0, 0}, {1, NAN}, {0, 1}})->kind, Kind::NotFinite);
}

}  // namespace
}  // namespace kb
