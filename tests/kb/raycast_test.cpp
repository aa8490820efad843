// Tests of kb's Embree wrapper (kb/raycast.h) as generate uses it: a scene of instanced meshes
// answers the nearest hit with the instance, distance and world normal, a row of rays agrees
// with single rays, and the crossing counter gives the parity of inside and outside.
#include "kb/raycast.h"

#include <gtest/gtest.h>

#include <memory>

#include "kbuild/io_test_support.h"  // header-only mesh fixtures

namespace kb {
namespace {

using kbuild::io_test::boxMesh;

/// A unit cube [-0.5, 0.5] x [-0.5, 0.5] x [0, 1] shared by the instances.
std::shared_ptr<const Mesh> unitCube() {
  return std::make_shared<const Mesh>(boxMesh({-0.5, -0.5, 0}, {0.5, 0.5, 1}));
}

RayInstance placed(std::shared_ptr<const Mesh> mesh, Vec3 position, double yaw_rad, Vec3 scale) {
  RayInstance instance;
  instance.mesh = std::move(mesh);
  instance.position = position;
  instance.yaw_rad = yaw_rad;
  instance.scale = scale;
  return instance;
}

TEST(SceneRayCaster, GivesTheNearestInstanceItsDistanceAndWorldNormal) {
  const auto cube = unitCube();
  // A 2 m long box (scaled along its X, turned a quarter so it runs along world Y) at x = 3,
  // and a plain cube at x = 6 behind it.
  auto caster = SceneRayCaster::build({placed(cube, {3, 0, 0}, kPi / 2, {2, 1, 1}),
                                       placed(cube, {6, 0, 0}, 0, {1, 1, 1})});
  ASSERT_TRUE(caster.ok()) << caster.error().message;
  std::optional<SceneRayHit> hit = caster->firstHit({0, 0, 0.5}, {2, 0, 0}, 100);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->instance, 0);
  EXPECT_NEAR(hit->distance_m, 2.5, 1e-5);  // its 1 m wide side faces the ray
  EXPECT_NEAR(std::abs(hit->normal.x), 1, 1e-5);
  // The turned box spans y in [-1, 1]; the cube only [-0.5, 0.5].
  hit = caster->firstHit({0, 0.9, 0.5}, {1, 0, 0}, 100);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->instance, 0);
  EXPECT_FALSE(caster->firstHit({0, 1.2, 0.5}, {1, 0, 0}, 100).has_value());
  // Behind the first box the ray meets the second one.
  hit = caster->firstHit({4, 0, 0.5}, {1, 0, 0}, 100);
  ASSERT_TRUE(hit.has_value());
  EXPECT_EQ(hit->instance, 1);
  EXPECT_NEAR(hit->distance_m, 1.5, 1e-5);
  EXPECT_FALSE(caster->firstHit({0, 0, 0.5}, {1, 0, 0}, 2.0).has_value());  // too short
}

TEST(SceneRayCaster, ARowOfRaysAgreesWithSingleRays) {
  auto caster = SceneRayCaster::build({placed(unitCube(), {3, 0, 0}, 0.3, {1, 1, 2})});
  ASSERT_TRUE(caster.ok()) << caster.error().message;
  const Vec3 origin{0, 0, 1};
  std::vector<float> dirs;
  for (int i = -4; i <= 4; ++i) dirs.insert(dirs.end(), {2.0f, 0.3f * i, 0.1f * i});
  std::vector<SceneRayHit> hits;
  caster->firstHits(origin, dirs, 50, hits);
  ASSERT_EQ(hits.size(), 9u);
  int hit_count = 0;
  for (size_t i = 0; i < hits.size(); ++i) {
    std::optional<SceneRayHit> one =
        caster->firstHit(origin, {dirs[3 * i], dirs[3 * i + 1], dirs[3 * i + 2]}, 50);
    ASSERT_EQ(one.has_value(), hits[i].instance >= 0) << i;
    if (!one) continue;
    ++hit_count;
    EXPECT_NEAR(one->distance_m, hits[i].distance_m, 1e-4) << i;
  }
  EXPECT_GT(hit_count, 2);
  EXPECT_LT(hit_count, 9);
}

TEST(RayCrossingCounter, CountsOddInsideAndEvenOutside) {
  const Mesh cube = boxMesh({0, 0, 0}, {1, 1, 1});
  std::vector<float> soup;
  for (uint32_t index : cube.indices) {
    soup.insert(soup.end(), cube.positions.begin() + 3 * index, cube.positions.begin() + 3 * index + 3);
  }
  auto counter = RayCrossingCounter::build(soup);
  ASSERT_TRUE(counter.ok()) << counter.error().message;
  EXPECT_EQ(counter->crossings({0.3, 0.4, 0.45}, {0.2, 1, 0.1}) % 2, 1);
  EXPECT_EQ(counter->crossings({-1, 0.4, 0.45}, {1, 0.05, 0.02}), 2);
  EXPECT_EQ(counter->crossings({-1, 0.4, 0.45}, {-1, 0, 0}), 0);
}

TEST(RayCaster, AllHitsCrossEveryShelfOfAStack) {
  // Three thin slabs at heights 0, 0.4 and 0.8: a vertical ray crosses six faces.
  Mesh stack;
  for (const double z : {0.0, 0.4, 0.8}) {
    const Mesh slab = boxMesh({0, 0, z}, {1, 1, z + 0.02});
    const uint32_t base = static_cast<uint32_t>(stack.vertexCount());
    stack.positions.insert(stack.positions.end(), slab.positions.begin(), slab.positions.end());
    for (uint32_t index : slab.indices) stack.indices.push_back(base + index);
  }
  auto caster = RayCaster::build(stack);
  ASSERT_TRUE(caster.ok()) << caster.error().message;
  const std::vector<RayHit> hits = caster->allHits({0.5, 0.5, 2}, {0, 0, -1}, 10);
  ASSERT_EQ(hits.size(), 6u);
  EXPECT_NEAR(hits.front().distance_m, 2 - 0.82, 1e-5);
  EXPECT_NEAR(hits.back().distance_m, 2, 1e-5);
  EXPECT_NEAR(std::abs(hits.front().normal_z), 1, 1e-6);
}

}  // namespace
}  // namespace kb
