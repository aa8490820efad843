// The Embree ray caster: every crossing in order, nearest hit, normals, bad meshes.
#include <gtest/gtest.h>

#include <thread>

#include "kb/raycast.h"
#include "kbuild/test_meshes.h"

namespace kbuild {
namespace {

TEST(RayCaster, AllHitsReturnsEveryCrossingSortedByDistance) {
  test::BookcaseSpec spec;  // top board and three shelves, two faces each
  auto caster = kb::RayCaster::build(test::makeBookcase(spec));
  ASSERT_TRUE(caster.ok()) << caster.error().message;
  auto hits = caster->allHits({0, 0, 2.0}, {0, 0, -1}, 3.0);
  ASSERT_EQ(hits.size(), 8u);
  for (size_t k = 1; k < hits.size(); ++k) EXPECT_LT(hits[k - 1].distance_m, hits[k].distance_m);
  EXPECT_NEAR(hits[0].distance_m, 2.0 - spec.height_m, 1e-5);
  for (const kb::RayHit& hit : hits) EXPECT_NEAR(std::abs(hit.normal_z), 1.0, 1e-6);
}

TEST(RayCaster, AllHitsStopsAtMaxDistanceAndNormalisesTheDirection) {
  auto caster = kb::RayCaster::build(test::makeBox({1, 1, 1}));
  ASSERT_TRUE(caster.ok());
  auto hits = caster->allHits({0, 0, 3}, {0, 0, -10}, 2.5);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].distance_m, 2.0, 1e-5);
}

TEST(RayCaster, FirstHitGivesTheNearestWithTheWindingNormal) {
  kb::Mesh box = test::makeBox({1, 1, 1});
  auto caster = kb::RayCaster::build(box);
  ASSERT_TRUE(caster.ok());
  auto hit = caster->firstHit({0, 0, 3}, {0, 0, -1}, 10);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->distance_m, 2.0, 1e-5);
  EXPECT_NEAR(hit->normal_z, 1.0, 1e-6);  // outward winding: the top faces up
  EXPECT_LT(hit->triangle, box.triangleCount());
  test::flipWinding(box);
  auto flipped = kb::RayCaster::build(box);
  ASSERT_TRUE(flipped.ok());
  EXPECT_NEAR(flipped->firstHit({0, 0, 3}, {0, 0, -1}, 10)->normal_z, -1.0, 1e-6);
  EXPECT_FALSE(caster->firstHit({5, 5, 3}, {0, 0, -1}, 10).has_value());
}

TEST(RayCaster, EmptyMeshNeverHits) {
  auto caster = kb::RayCaster::build(kb::Mesh{});
  ASSERT_TRUE(caster.ok());
  EXPECT_TRUE(caster->allHits({0, 0, 1}, {0, 0, -1}, 10).empty());
  EXPECT_FALSE(caster->firstHit({0, 0, 1}, {0, 0, -1}, 10).has_value());
}

TEST(RayCaster, RejectsIndexOutOfRangeAndNonFinitePositions) {
  kb::Mesh mesh = test::makeBox({1, 1, 1});
  mesh.indices[0] = 99;
  auto bad_index = kb::RayCaster::build(mesh);
  ASSERT_FALSE(bad_index.ok());
  EXPECT_NE(bad_index.error().message.find("out of range"), std::string::npos);
  mesh = test::makeBox({1, 1, 1});
  mesh.positions[4] = std::nanf("");
  EXPECT_FALSE(kb::RayCaster::build(mesh).ok());
}

TEST(RayCaster, CastersMoveAndWorkFromSeveralThreads) {
  auto built = kb::RayCaster::build(test::makeTable());
  ASSERT_TRUE(built.ok());
  kb::RayCaster caster = std::move(built.value());
  std::vector<size_t> counts(4, 0);
  std::vector<std::thread> threads;
  for (size_t t = 0; t < counts.size(); ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 1000; ++i) counts[t] += caster.allHits({0, 0, 2}, {0, 0, -1}, 3).size();
    });
  }
  for (auto& thread : threads) thread.join();
  for (size_t count : counts) EXPECT_EQ(count, 2000u);
}

}  // namespace
}  // namespace kbuild
