// Support-surface analysis on the test furniture: what each kind of model should offer, and
// that broken winding, doubled faces and single-sided planes do not change the answer.
#include "kbuild/support_surfaces.h"

#include <gtest/gtest.h>

#include <cmath>

#include "kb/polygon.h"
#include "kbuild/polygon_hull.h"
#include "kbuild/test_meshes.h"

namespace kbuild {
namespace {

std::vector<kb::SupportSurface> surfacesOf(const kb::Mesh& mesh, const SurfaceOptions& options = {}) {
  auto result = findSupportSurfaces(mesh, options);
  EXPECT_TRUE(result.ok()) << (result.ok() ? "" : result.error().message);
  return result.ok() ? result.value() : std::vector<kb::SupportSurface>{};
}

void expectOrdered(const std::vector<kb::SupportSurface>& surfaces) {
  for (size_t k = 0; k < surfaces.size(); ++k) {
    EXPECT_EQ(surfaces[k].order, static_cast<int>(k));
    if (k > 0) {
      EXPECT_GE(surfaces[k].height_m, surfaces[k - 1].height_m);
    }
    EXPECT_GT(kb::signedArea(surfaces[k].polygon), 0) << "polygon " << k << " is not CCW";
  }
}

TEST(SupportSurfaces, TableGivesOneOpenSurfaceAtItsTopWithTheTopsArea) {
  test::TableSpec spec;
  auto surfaces = surfacesOf(test::makeTable(spec));
  ASSERT_EQ(surfaces.size(), 1u);
  const kb::SupportSurface& top = surfaces[0];
  EXPECT_EQ(top.order, 0);
  EXPECT_NEAR(top.height_m, spec.height_m, 0.002);
  EXPECT_NEAR(top.area_m2, spec.width_m * spec.depth_m, 0.02 * spec.width_m * spec.depth_m);
  EXPECT_NEAR(kb::polygonArea(top.polygon), spec.width_m * spec.depth_m, 0.01);
  EXPECT_TRUE(std::isinf(top.clearance_m));
  EXPECT_FALSE(top.interior);
  expectOrdered(surfaces);
}

TEST(SupportSurfaces, ThreeShelfBookcaseGivesShelvesInOrderWithClearancesAndAnOpenTop) {
  test::BookcaseSpec spec;
  spec.shelf_count = 3;
  auto surfaces = surfacesOf(test::makeBookcase(spec));
  const std::vector<double> shelves = test::bookcaseShelfHeights(spec);
  ASSERT_EQ(surfaces.size(), shelves.size() + 1);
  expectOrdered(surfaces);
  for (size_t k = 0; k < shelves.size(); ++k) {
    SCOPED_TRACE("shelf " + std::to_string(k));
    EXPECT_NEAR(surfaces[k].height_m, shelves[k], 0.002);
    EXPECT_NEAR(surfaces[k].clearance_m, test::bookcaseShelfClearance(spec), 0.005);
    EXPECT_TRUE(surfaces[k].interior);
    EXPECT_NEAR(surfaces[k].area_m2, test::bookcaseShelfArea(spec),
                0.1 * test::bookcaseShelfArea(spec));
  }
  const kb::SupportSurface& top = surfaces.back();
  EXPECT_NEAR(top.height_m, spec.height_m, 0.002);
  EXPECT_FALSE(top.interior);
  EXPECT_TRUE(std::isinf(top.clearance_m));
  EXPECT_NEAR(top.area_m2, spec.width_m * spec.depth_m, 0.03 * spec.width_m * spec.depth_m);
}

TEST(SupportSurfaces, FiveShelfBookcaseGivesSixSurfaces) {
  test::BookcaseSpec spec;
  spec.shelf_count = 5;
  spec.height_m = 1.8;
  auto surfaces = surfacesOf(test::makeBookcase(spec));
  ASSERT_EQ(surfaces.size(), 6u);
  for (int k = 0; k < 5; ++k) EXPECT_TRUE(surfaces[k].interior) << k;
  EXPECT_FALSE(surfaces[5].interior);
}

TEST(SupportSurfaces, BoxWithFlippedWindingStillGivesItsTop) {
  kb::Mesh box = test::makeBox({0.5, 0.4, 0.45});
  test::flipWinding(box);
  auto surfaces = surfacesOf(box);
  ASSERT_EQ(surfaces.size(), 1u);
  EXPECT_NEAR(surfaces[0].height_m, 0.45, 0.002);
  EXPECT_NEAR(surfaces[0].area_m2, 0.2, 0.01);
  EXPECT_FALSE(surfaces[0].interior);
}

TEST(SupportSurfaces, BookcaseWithFlippedWindingAndDoubledFacesGivesTheSameSurfaces) {
  test::BookcaseSpec spec;
  kb::Mesh plain = test::makeBookcase(spec);
  kb::Mesh broken = plain;
  test::flipWinding(broken);
  test::doubleFaces(broken);
  auto expected = surfacesOf(plain);
  auto surfaces = surfacesOf(broken);
  ASSERT_EQ(surfaces.size(), expected.size());
  for (size_t k = 0; k < surfaces.size(); ++k) {
    EXPECT_NEAR(surfaces[k].height_m, expected[k].height_m, 1e-6);
    EXPECT_NEAR(surfaces[k].area_m2, expected[k].area_m2, 1e-6);
    EXPECT_EQ(surfaces[k].interior, expected[k].interior);
  }
}

TEST(SupportSurfaces, ThickClosedSlabGivesOnlyItsTopNotItsUnderside) {
  // A bed-like block on legs: 25 cm thick, so its underside has plenty of space below it.
  kb::Mesh bed;
  test::appendBox(bed, {-1.0, -0.8, 0.3}, {1.0, 0.8, 0.55});
  test::appendBox(bed, {-1.0, -0.8, 0.0}, {-0.9, -0.7, 0.3});
  test::appendBox(bed, {0.9, 0.7, 0.0}, {1.0, 0.8, 0.3});
  auto surfaces = surfacesOf(bed);
  ASSERT_EQ(surfaces.size(), 1u);
  EXPECT_NEAR(surfaces[0].height_m, 0.55, 0.002);
}

TEST(SupportSurfaces, SingleSidedShelfPlanesAreSurfacesWithTheirSpacingAsClearance) {
  kb::Mesh shelves;
  for (double z : {0.3, 0.6, 0.9, 1.2}) test::appendQuad(shelves, {-0.4, -0.15}, {0.4, 0.15}, z);
  test::appendQuad(shelves, {-0.4, -0.15}, {0.4, 0.15}, 0.0);  // floor-level base plate
  auto surfaces = surfacesOf(shelves);
  ASSERT_EQ(surfaces.size(), 4u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(surfaces[k].height_m, 0.3 * (k + 1), 0.002);
    EXPECT_NEAR(surfaces[k].clearance_m, 0.3, 0.002);
    EXPECT_TRUE(surfaces[k].interior);
  }
  EXPECT_FALSE(surfaces[3].interior);
}

TEST(SupportSurfaces, OpenSlabMadeOfTwoPlanesCountsOnlyItsUpperPlane) {
  // A 6 cm slab drawn as a top and a bottom plane without sides (over the min clearance).
  kb::Mesh slab;
  test::appendQuad(slab, {-0.5, -0.3}, {0.5, 0.3}, 0.76);
  test::appendQuad(slab, {-0.5, -0.3}, {0.5, 0.3}, 0.70);
  test::appendBox(slab, {-0.05, -0.05, 0}, {0.05, 0.05, 0.70});  // pedestal
  auto surfaces = surfacesOf(slab);
  ASSERT_EQ(surfaces.size(), 1u);
  EXPECT_NEAR(surfaces[0].height_m, 0.76, 0.002);
}

TEST(SupportSurfaces, ThickOpenShellCountsOnlyItsTopWhicheverWayItIsWound) {
  // A 20 cm thick top drawn as two single-sided planes facing apart, no sides (a mattress or
  // a thick table top exported without its edges), on a pedestal.
  kb::Mesh shell;
  test::appendQuad(shell, {-0.5, -0.4}, {0.5, 0.4}, 0.5, 0, /*facing_up=*/true);
  test::appendQuad(shell, {-0.5, -0.4}, {0.5, 0.4}, 0.3, 0, /*facing_up=*/false);
  test::appendBox(shell, {-0.05, -0.05, 0}, {0.05, 0.05, 0.3});
  auto surfaces = surfacesOf(shell);
  ASSERT_EQ(surfaces.size(), 1u);
  EXPECT_NEAR(surfaces[0].height_m, 0.5, 0.002);
  test::flipWinding(shell);
  surfaces = surfacesOf(shell);
  ASSERT_EQ(surfaces.size(), 1u);
  EXPECT_NEAR(surfaces[0].height_m, 0.5, 0.002);
}

TEST(SupportSurfaces, StackedPlanesFacingTheSameWayAreSeparateShelves) {
  kb::Mesh shelves;
  test::appendQuad(shelves, {-0.4, -0.15}, {0.4, 0.15}, 0.5, 0, /*facing_up=*/false);
  test::appendQuad(shelves, {-0.4, -0.15}, {0.4, 0.15}, 0.3, 0, /*facing_up=*/false);
  test::appendBox(shelves, {-0.4, 0.15, 0}, {0.4, 0.17, 0.5});  // back panel
  auto surfaces = surfacesOf(shelves);
  ASSERT_EQ(surfaces.size(), 2u);
  EXPECT_NEAR(surfaces[0].height_m, 0.3, 0.002);
  EXPECT_NEAR(surfaces[0].clearance_m, 0.2, 0.002);
  EXPECT_TRUE(surfaces[0].interior);
}

TEST(SupportSurfaces, ChairGivesItsSeatButNotTheTopEdgeOfItsBackrest) {
  test::ChairSpec spec;
  auto surfaces = surfacesOf(test::makeChair(spec));
  ASSERT_EQ(surfaces.size(), 1u);
  EXPECT_NEAR(surfaces[0].height_m, spec.seat_height_m, 0.002);
  const double seat_area = spec.width_m * (spec.depth_m - spec.back_thickness_m);
  EXPECT_NEAR(surfaces[0].area_m2, seat_area, 0.1 * seat_area);
  EXPECT_FALSE(surfaces[0].interior);
}

TEST(SupportSurfaces, SofaGivesOneSeatAcrossCushionSeamsPlusArmsAndBackTop) {
  test::SofaSpec spec;
  auto surfaces = surfacesOf(test::makeSofa(spec));
  int seats = 0, arms = 0;
  for (const auto& s : surfaces) {
    if (std::abs(s.height_m - test::sofaSeatHeight(spec)) < 0.01) ++seats;
    if (std::abs(s.height_m - spec.arm_height_m) < 0.01) ++arms;
  }
  EXPECT_EQ(seats, 1);
  EXPECT_EQ(arms, 2);
  EXPECT_NEAR(surfaces.back().height_m, spec.height_m, 0.002);  // top of the back
}

TEST(SupportSurfaces, FloorLevelPlaneGivesNone) {
  EXPECT_TRUE(surfacesOf(test::makeFloorPlane(2.0, 1.5)).empty());
  EXPECT_TRUE(surfacesOf(test::makeBox({2.0, 1.5, 0.01})).empty());  // a rug
}

TEST(SupportSurfaces, SmallTopsAreDroppedByMinimumArea) {
  EXPECT_TRUE(surfacesOf(test::makeBox({0.08, 0.08, 0.3})).empty());
  SurfaceOptions options;
  options.min_area_m2 = 0.001;
  EXPECT_EQ(surfacesOf(test::makeBox({0.08, 0.08, 0.3}), options).size(), 1u);
}

TEST(SupportSurfaces, EmptyMeshGivesNoSurfaces) { EXPECT_TRUE(surfacesOf(kb::Mesh{}).empty()); }

TEST(SupportSurfaces, IndexOutOfRangeIsAnError) {
  kb::Mesh mesh = test::makeBox({1, 1, 1});
  mesh.indices[5] = 1000;
  auto result = findSupportSurfaces(mesh);
  ASSERT_FALSE(result.ok());
  EXPECT_NE(result.error().message.find("out of range"), std::string::npos)
      << result.error().message;
}

}  // namespace
}  // namespace kbuild
