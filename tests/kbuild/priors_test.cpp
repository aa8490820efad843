// Priors on corpora the tests build, where the answer is known by hand: mined by kbuild,
// written to a KB, and queried back through kb::Priors with backoff.
#include <gtest/gtest.h>

#include <cmath>

#include "kb/kb_fixture.h"
#include "kb/knowledge_base.h"
#include "kb/priors.h"
#include "kbuild/kb_writer.h"
#include "kbuild/prior_miner.h"

namespace {

using kbuild::CorpusObject;
using kbuild::CorpusScene;
using kbuild::SupportKind;

kb::Taxonomy testTaxonomy() {
  kb::Taxonomy t;
  for (auto [name, parent] : std::vector<std::pair<const char*, const char*>>{
           {"object", ""}, {"furniture", "object"}, {"table", "furniture"}, {"desk", "furniture"},
           {"chair", "furniture"}, {"tableware", "object"}, {"cup", "tableware"}, {"mug", "tableware"},
           {"plate", "tableware"}, {"appliance", "object"}, {"refrigerator", "appliance"}}) {
    EXPECT_TRUE(t.add({name, parent, {}, "", "curated"}).ok()) << name;
  }
  return t;
}

CorpusObject furniture(const std::string& category, double x, double y, double yaw = 0) {
  CorpusObject o;
  o.label = o.category = category;
  o.position_m = {x, y, 0};
  o.yaw_rad = yaw;
  o.size_m = {1.2, 0.8, 0.75};
  o.support = SupportKind::Floor;
  return o;
}

CorpusObject on(const std::string& category, int parent, const CorpusScene& scene, double dx, double dy) {
  CorpusObject o;
  o.label = o.category = category;
  const CorpusObject& p = scene.objects[parent];
  o.position_m = {p.position_m.x + dx, p.position_m.y + dy, p.position_m.z + p.size_m.z};
  o.size_m = {0.08, 0.08, 0.1};
  o.support = SupportKind::Object;
  o.support_parent = parent;
  return o;
}

// 6 cups on tables, 4 cups and 3 mugs on desks.
std::vector<CorpusScene> cupCorpus() {
  CorpusScene s;
  s.id = "cups";
  s.scene_type = "office";
  s.objects = {furniture("table", 0, 0), furniture("table", 3, 0), furniture("desk", 0, 3)};
  for (int i = 0; i < 3; ++i) s.objects.push_back(on("cup", 0, s, -0.4 + 0.3 * i, 0));
  for (int i = 0; i < 3; ++i) s.objects.push_back(on("cup", 1, s, -0.4 + 0.3 * i, 0));
  for (int i = 0; i < 4; ++i) s.objects.push_back(on("cup", 2, s, -0.45 + 0.3 * i, 0.2));
  for (int i = 0; i < 3; ++i) s.objects.push_back(on("mug", 2, s, -0.3 + 0.3 * i, -0.2));
  return {s};
}

class Priors : public ::testing::Test {
 protected:
  const kb::Priors& build(const std::vector<CorpusScene>& scenes) {
    taxonomy_ = testTaxonomy();
    mined_ = kbuild::minePriors(scenes);
    kbuild::KbContents contents;
    contents.taxonomy = &taxonomy_;
    contents.priors = &mined_;
    path_ = (dir_.path() / "p.kb").string();
    EXPECT_TRUE(kbuild::writeKb(path_, contents).ok());
    auto opened = kb::KnowledgeBase::open(path_);
    EXPECT_TRUE(opened.ok()) << opened.error().message;
    kb_ = std::move(opened).value();
    auto p = kb_->priors();
    EXPECT_TRUE(p.ok());
    return *p.value();
  }
  static double probability(const kb::PriorAnswer& a, const std::string& name) {
    for (const auto& i : a.items) if (i.name == name) return i.probability;
    return 0;
  }
  kbtest::TempDir dir_;
  kb::Taxonomy taxonomy_;
  kbuild::MinedPriors mined_;
  std::string path_;
  std::unique_ptr<kb::KnowledgeBase> kb_;
};

TEST_F(Priors, SixCupsOnTablesAndFourOnDesksGiveTableSixTenths) {
  const kb::Priors& p = build(cupCorpus());
  kb::PriorAnswer a = p.supportParents("cup");
  EXPECT_NEAR(probability(a, "table"), 0.6, 1e-9);
  EXPECT_NEAR(probability(a, "desk"), 0.4, 1e-9);
  EXPECT_EQ(a.backoff.level, 0);
  EXPECT_EQ(a.backoff.observations, 10);
  EXPECT_EQ(a.items.front().name, "table");
}

TEST_F(Priors, CategoryWithThreeObservationsBacksOffToItsParent) {
  const kb::Priors& p = build(cupCorpus());
  kb::PriorAnswer a = p.supportParents("mug");
  EXPECT_EQ(a.backoff.requested, "mug");
  EXPECT_EQ(a.backoff.used, "tableware");
  EXPECT_EQ(a.backoff.level, 1);
  EXPECT_EQ(a.backoff.observations, 13);
  EXPECT_NEAR(probability(a, "desk"), 7.0 / 13.0, 1e-9);
}

TEST_F(Priors, FiveObservationsAreEnoughNotToBackOff) {
  auto corpus = cupCorpus();
  CorpusScene& s = corpus[0];
  s.objects.push_back(on("mug", 2, s, 0.5, -0.2));
  s.objects.push_back(on("mug", 0, s, 0.5, -0.2));
  const kb::Priors& p = build(corpus);
  kb::PriorAnswer a = p.supportParents("mug");
  EXPECT_EQ(a.backoff.level, 0);
  EXPECT_EQ(a.backoff.observations, 5);
  EXPECT_NEAR(probability(a, "desk"), 0.8, 1e-9);
}

TEST_F(Priors, RelativePositionsAreInTheReferenceObjectsFrame) {
  CorpusScene s;
  s.scene_type = "dining room";
  s.objects = {furniture("table", 2, 1, kb::kPi / 2)};
  for (int i = 0; i < 5; ++i) {
    CorpusObject cup = on("cup", 0, s, 0, 0.3);  // 0.3 m along world +Y
    cup.yaw_rad = kb::kPi / 2 + 0.1;
    s.objects.push_back(cup);
  }
  const kb::Priors& p = build({s});
  auto a = p.relativePositions("cup", "table", "child_parent");
  ASSERT_TRUE(a.ok());
  ASSERT_EQ(a->samples.size(), 5u);
  // The table is turned a quarter left: world +Y is its local +X.
  EXPECT_NEAR(a->samples[0].x_m, 0.3, 1e-9);
  EXPECT_NEAR(a->samples[0].y_m, 0.0, 1e-9);
  EXPECT_NEAR(a->samples[0].z_m, 0.75, 1e-9);
  EXPECT_NEAR(a->samples[0].theta_rad, 0.1, 1e-9);
  EXPECT_GE(a->bandwidth_m, 0.05);
}

TEST_F(Priors, OccurrenceIsTheShareOfScenesOfTheType) {
  std::vector<CorpusScene> scenes(3);
  for (auto& s : scenes) s.scene_type = "kitchen";
  scenes[0].objects = {furniture("refrigerator", 0, 0), furniture("table", 2, 0)};
  scenes[1].objects = {furniture("refrigerator", 0, 0)};
  scenes[2].objects = {furniture("table", 0, 0)};
  const kb::Priors& p = build(scenes);
  kb::PriorAnswer a = p.occurrence("kitchen");
  EXPECT_NEAR(probability(a, "refrigerator"), 2.0 / 3.0, 1e-9);
  EXPECT_EQ(p.sceneTypes().front().scenes, 3);
}

TEST_F(Priors, ChildCountsIncludeParentsWithNone) {
  CorpusScene s;
  s.scene_type = "dining room";
  s.objects = {furniture("table", 0, 0), furniture("table", 3, 0)};
  s.objects.push_back(on("plate", 0, s, -0.3, 0));
  s.objects.push_back(on("plate", 0, s, 0.3, 0));
  std::vector<CorpusScene> scenes(3, s);  // six tables: three with two plates, three with none
  scenes[2].objects.resize(2);
  scenes[2].objects.push_back(on("plate", 1, scenes[2], 0, 0));
  const kb::Priors& p = build(scenes);
  kb::CountPrior c = p.childCounts("table", "plate");
  EXPECT_EQ(c.histogram[0], 3);
  EXPECT_EQ(c.histogram[1], 1);
  EXPECT_EQ(c.histogram[2], 2);
}

TEST(PriorMiner, SameScenesGiveTheSameTables) {
  auto a = kbuild::minePriors(cupCorpus());
  auto b = kbuild::minePriors(cupCorpus());
  EXPECT_EQ(a.support, b.support);
  EXPECT_EQ(a.occurrence, b.occurrence);
  ASSERT_EQ(a.relpos.size(), b.relpos.size());
  for (size_t i = 0; i < a.relpos.size(); ++i) EXPECT_EQ(a.relpos[i].x_m, b.relpos[i].x_m);
}

}  // namespace
