// Streaming mining: the seeded reservoir (bounded, exact totals, independent of how the
// observations were split) and the accumulator, whose merged halves equal one pass.
#include "kbuild/prior_accumulator.h"

#include <gtest/gtest.h>

#include "kbuild/sample_reservoir.h"

namespace {

using kbuild::CorpusObject;
using kbuild::CorpusScene;
using kbuild::SupportKind;

kbuild::ValueRow row(uint32_t scene, double v) {
  kbuild::ValueRow r;
  r.order = {0, 0, scene, 0};
  r.priority = kbuild::samplePriority(7, r.order);
  r.v[0] = v;
  return r;
}

TEST(SampleReservoir, KeepsEveryRowBelowTheCapInCorpusOrder) {
  kbuild::SampleReservoir<kbuild::ValueRow> r;
  for (uint32_t i = 0; i < 10; ++i) r.add(row(9 - i, i), 16);
  EXPECT_EQ(r.total(), 10);
  auto sorted = r.sorted();
  ASSERT_EQ(sorted.size(), 10u);
  for (uint32_t i = 0; i < 10; ++i) EXPECT_EQ(sorted[i].order.scene, i);
}

TEST(SampleReservoir, AboveTheCapKeepsTheCapAndCountsEverything) {
  kbuild::SampleReservoir<kbuild::ValueRow> r;
  for (uint32_t i = 0; i < 1000; ++i) r.add(row(i, i), 50);
  EXPECT_EQ(r.total(), 1000);
  EXPECT_EQ(r.rows().size(), 50u);
  double mean = 0;
  for (const auto& k : r.rows()) mean += k.v[0] / 50;
  EXPECT_GT(mean, 300);  // a spread sample, not the first 50 (mean 24.5)
  EXPECT_LT(mean, 700);
}

TEST(SampleReservoir, MergedPartsKeepTheSameRowsAsOnePass) {
  kbuild::SampleReservoir<kbuild::ValueRow> whole, odd, even;
  for (uint32_t i = 0; i < 500; ++i) {
    whole.add(row(i, i), 40);
    (i % 2 ? odd : even).add(row(i, i), 40);
  }
  even.merge(odd, 40);
  EXPECT_EQ(even.total(), whole.total());
  auto a = whole.sorted(), b = even.sorted();
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].order, b[i].order);
}

CorpusObject object(const std::string& category, double x, double y, SupportKind support,
                    int parent = -1) {
  CorpusObject o;
  o.label = o.category = category;
  o.position_m = {x, y, support == SupportKind::Object ? 0.75 : 0};
  o.size_m = support == SupportKind::Object ? kb::Vec3{0.1, 0.1, 0.1} : kb::Vec3{1.2, 0.8, 0.75};
  o.support = support;
  o.support_parent = parent;
  return o;
}

// Scene i: a table with i % 4 cups on it and a chair beside it.
CorpusScene scene(int i) {
  CorpusScene s;
  s.scene_type = i % 3 ? "kitchen" : "dining room";
  s.objects = {object("table", 0, 0, SupportKind::Floor),
               object("chair", 0.9 + 0.01 * i, 0, SupportKind::Floor)};
  for (int c = 0; c < i % 4; ++c)
    s.objects.push_back(object("cup", -0.3 + 0.2 * c, 0.01 * i, SupportKind::Object, 0));
  s.room_polygon = {{-2, -2}, {2 + 0.1 * i, -2}, {2 + 0.1 * i, 2}, {-2, 2}};
  return s;
}

TEST(PriorAccumulator, TwoHalvesMergedGiveTheTablesOfOnePass) {
  kbuild::MiningOptions options;
  options.relpos_cap = 8;  // below the cup-table count: the reservoir must merge exactly too
  kbuild::PriorAccumulator whole(options), first(options), second(options);
  for (uint32_t i = 0; i < 40; ++i) {
    whole.addScene(scene(static_cast<int>(i)), {0, 0, i});
    (i < 17 ? first : second).addScene(scene(static_cast<int>(i)), {0, 0, i});
  }
  ASSERT_TRUE(second.merge(first).ok());
  kbuild::MinedPriors a = whole.finish(), b = second.finish();
  EXPECT_EQ(a.scene_types, b.scene_types);
  EXPECT_EQ(a.occurrence, b.occurrence);
  EXPECT_EQ(a.object_counts, b.object_counts);
  EXPECT_EQ(a.support, b.support);
  EXPECT_EQ(a.child_counts, b.child_counts);
  EXPECT_EQ(a.cooccurrence, b.cooccurrence);
  EXPECT_EQ(a.bandwidths, b.bandwidths);
  ASSERT_EQ(a.relpos.size(), b.relpos.size());
  for (size_t i = 0; i < a.relpos.size(); ++i) EXPECT_EQ(a.relpos[i].x_m, b.relpos[i].x_m);
  EXPECT_EQ(a.rooms.at("kitchen").area_p50, b.rooms.at("kitchen").area_p50);
}

TEST(PriorAccumulator, CappedSamplesKeepExactTotalsAndChildCountsIncludeNone) {
  kbuild::MiningOptions options;
  options.relpos_cap = 5;
  kbuild::PriorAccumulator acc(options);
  for (uint32_t i = 0; i < 40; ++i) acc.addScene(scene(static_cast<int>(i)), {0, 0, i});
  kbuild::MinedPriors p = acc.finish();
  // 40 scenes with 0, 1, 2, 3 cups in turn: 60 cups on tables in all.
  EXPECT_EQ(std::get<0>(p.bandwidths.at({"cup", "table", "child_parent"})), 60);
  int kept = 0;
  for (const auto& r : p.relpos)
    kept += p.relpos_names[r.obj] == "cup" && p.relpos_names[r.ref] == "table" ? 1 : 0;
  EXPECT_EQ(kept, 5);
  EXPECT_EQ(p.child_counts.at({"table", "cup", 0}), 10);
  EXPECT_EQ(p.child_counts.at({"table", "cup", 3}), 10);
  EXPECT_EQ(
      p.occurrence.at({"kitchen", "cup"}).second + p.occurrence.at({"dining room", "cup"}).second,
      60);
}

TEST(PriorAccumulator, AccumulatorsOfDifferentCapsDoNotMerge) {
  kbuild::MiningOptions a, b;
  b.relpos_cap = 3;
  kbuild::PriorAccumulator x(a), y(b);
  kb::Status s = x.merge(y);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("relpos cap"), std::string::npos);
}

}  // namespace
