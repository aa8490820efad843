// The model check: library models against the corpus priors of their categories, on a corpus
// the test builds (unit), and on the project's KBs (every model of the real library).
#include <gtest/gtest.h>

#include <filesystem>

#include "kb/default_paths.h"
#include "kb/kb_fixture.h"
#include "kb/knowledge_base.h"
#include "kb/priors.h"
#include "kbuild/kb_writer.h"
#include "kbuild/prior_miner.h"

namespace {

namespace fs = std::filesystem;
using kbuild::CorpusObject;
using kbuild::CorpusScene;
using kbuild::SupportKind;

kb::Taxonomy lampTaxonomy() {
  kb::Taxonomy t;
  for (auto [name, parent] : std::vector<std::pair<const char*, const char*>>{
           {"object", ""}, {"lighting", "object"}, {"lamp", "lighting"}, {"floor lamp", "lamp"},
           {"pendant lamp", "lamp"}, {"bathroom fixture", "object"}, {"washbasin", "bathroom fixture"}}) {
    EXPECT_TRUE(t.add({name, parent, {}, "", "curated"}).ok()) << name;
  }
  return t;
}

CorpusObject thing(const std::string& category, kb::Vec3 size, double x, SupportKind support) {
  CorpusObject o;
  o.label = o.category = category;
  o.size_m = size;
  o.position_m = {x, 0, support == SupportKind::Ceiling ? 2.6 - size.z : 0};
  o.support = support;
  o.attachment = support == SupportKind::Ceiling ? kb::Side::Top : kb::Side::Bottom;
  return o;
}

// 25 floor lamps 1.5-1.8 m on the floor, 5 pendant lamps 0.5-0.7 m on the ceiling, 6
// washbasins 0.85 m on the floor.
std::vector<CorpusScene> lampCorpus() {
  CorpusScene s;
  s.id = "lamps";
  s.scene_type = "living room";
  s.room_height_m = 2.6;
  for (int i = 0; i < 25; ++i) s.objects.push_back(thing("floor lamp", {0.4, 0.4, 1.5 + 0.012 * i}, i, SupportKind::Floor));
  for (int i = 0; i < 5; ++i) s.objects.push_back(thing("pendant lamp", {0.5, 0.5, 0.5 + 0.05 * i}, i, SupportKind::Ceiling));
  for (int i = 0; i < 6; ++i) s.objects.push_back(thing("washbasin", {0.6, 0.45, 0.85}, i, SupportKind::Floor));
  return {s};
}

kb::ModelRecord model(const std::string& id, const std::string& category, kb::Vec3 size, double elevation = 0) {
  kb::ModelRecord m;
  m.id = id;
  m.name = id;
  m.category = category;
  m.size_m = size;
  m.elevation_m = elevation;
  m.bbox.grow({-size.x / 2, -size.y / 2, 0});
  m.bbox.grow({size.x / 2, size.y / 2, size.z});
  m.mesh_path = "m.glb";
  return m;
}

class ModelCheck : public ::testing::Test {
 protected:
  void SetUp() override {
    taxonomy_ = lampTaxonomy();
    kbuild::MiningOptions options;
    options.taxonomy = &taxonomy_;
    mined_ = kbuild::minePriors(lampCorpus(), options);
    kbuild::KbContents contents;
    contents.taxonomy = &taxonomy_;
    contents.priors = &mined_;
    contents.check_counts = &counts_;
    contents.models = {model("tall", "floor lamp", {0.4, 0.4, 1.6}),
                       model("disc", "floor lamp", {0.3, 0.3, 0.05}),
                       model("hanging", "lamp", {0.5, 0.5, 0.6}, 1.9),
                       model("pedestal", "washbasin", {0.6, 0.45, 0.9}),
                       model("wall-hung", "washbasin", {0.6, 0.45, 0.45}, 0.45)};
    const std::string path = (dir_.path() / "c.kb").string();
    ASSERT_TRUE(kbuild::writeKb(path, contents).ok());
    auto opened = kb::KnowledgeBase::open(path);
    ASSERT_TRUE(opened.ok()) << opened.error().message;
    kb_ = std::move(opened).value();
  }
  kb::ModelRecord get(const std::string& id) {
    auto m = kb_->model(id);
    EXPECT_TRUE(m.ok() && m->has_value()) << id;
    return m.ok() && m->has_value() ? **m : kb::ModelRecord{};
  }
  kbtest::TempDir dir_;
  kb::Taxonomy taxonomy_;
  kbuild::MinedPriors mined_;
  kbuild::ModelCheckCounts counts_;
  std::unique_ptr<kb::KnowledgeBase> kb_;
};

TEST_F(ModelCheck, AModelOfItsCategorysSizeIsOk) {
  EXPECT_EQ(get("tall").fit, "ok");
  EXPECT_EQ(get("tall").category, "floor lamp");
  EXPECT_EQ(get("pedestal").fit, "ok");
}

TEST_F(ModelCheck, AFiveCentimetreFloorLampIsKeptOutAndNeverOffered) {
  kb::ModelRecord disc = get("disc");
  EXPECT_EQ(disc.fit, "kept out");
  EXPECT_NE(disc.fit_note.find("outside"), std::string::npos) << disc.fit_note;
  auto offered = kb_->modelsOfCategory("lamp");
  ASSERT_TRUE(offered.ok());
  for (const kb::ModelRecord& m : *offered) EXPECT_NE(m.id, "disc");
  auto hits = kb_->searchModels("floor lamp", 10);
  ASSERT_TRUE(hits.ok());
  for (const kb::ModelHit& h : *hits) EXPECT_NE(h.model.id, "disc");
}

TEST_F(ModelCheck, AHangingLampNamedOnlyLampMovesToTheKindThatHangs) {
  kb::ModelRecord hanging = get("hanging");
  EXPECT_EQ(hanging.fit, "recategorised") << hanging.fit_note;
  EXPECT_EQ(hanging.category, "pendant lamp");
  EXPECT_EQ(hanging.named_category, "lamp");
}

TEST_F(ModelCheck, AWallHungWashbasinIsKeptOutWhereWashbasinsStandOnTheFloor) {
  kb::ModelRecord basin = get("wall-hung");
  EXPECT_EQ(basin.fit, "kept out");
  EXPECT_NE(basin.fit_note.find("hangs"), std::string::npos) << basin.fit_note;
  EXPECT_EQ(counts_.kept_out, 2);
  EXPECT_EQ(counts_.recategorised, 1);
}

// Every model the project's KBs offer lies within [0.5 p10, 2 p90] of its category's corpus
// size prior and hangs only where its category is seen hanging (20% of its observations).
void expectEveryOfferedModelFits(const std::string& path) {
  auto opened = kb::KnowledgeBase::open(path);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  const kb::KnowledgeBase& kb = **opened;
  auto priors = kb.priors();
  ASSERT_TRUE(priors.ok());
  auto models = kb.models();
  ASSERT_TRUE(models.ok());
  int offered = 0;
  for (const kb::ModelRecord& m : *models) {
    if (m.keptOut()) continue;
    ++offered;
    const double largest = std::max({m.size_m.x, m.size_m.y, m.size_m.z});
    if (auto s = (*priors)->size(m.category); s && s->source == "corpus") {
      EXPECT_GE(largest, 0.5 * s->p10 - 1e-9) << path << ": " << m.id << " (" << m.name << ") in " << m.category;
      EXPECT_LE(largest, 2 * s->p90 + 1e-9) << path << ": " << m.id << " (" << m.name << ") in " << m.category;
    }
    kb::PriorAnswer parents = (*priors)->supportParents(m.category);
    if (parents.backoff.level != 0 || parents.backoff.observations < 5) continue;
    double hung = 0;
    for (const auto& item : parents.items) {
      if (item.name == "wall" || item.name == "ceiling") hung += item.probability;
    }
    const bool hangs = m.wall_piece || (m.elevation_m >= 0.3 && !m.door_or_window);
    if (hangs) EXPECT_GE(hung, 0.2) << path << ": " << m.id << " (" << m.name << ") hangs as a " << m.category;
    else EXPECT_GE(1 - hung, 0.1) << path << ": " << m.id << " (" << m.name << ") stands as a " << m.category;
  }
  EXPECT_GT(offered, 400) << path;
}

TEST(ModelCheckOfTheLibrary, EveryOfferedModelFitsTheDefaultKb) {
  const std::string path = kb::defaultKbPath();
  if (!fs::exists(path)) GTEST_SKIP() << "SKIPPED: " << path << " absent (run kbuild models; kbuild build)";
  expectEveryOfferedModelFits(path);
}

TEST(ModelCheckOfTheLibrary, EveryOfferedModelFitsTheRealCorporaKb) {
  const fs::path corpora = fs::path(SCENESEER_SHARED_DIR) / "corpora";
  const std::string base = kb::defaultKbPath();
  if (!fs::exists(corpora / "stanford-ssg") || !fs::exists(base)) {
    GTEST_SKIP() << "SKIPPED: " << corpora.string() << " or " << base << " absent";
  }
  kbtest::TempDir dir;
  const std::string path = (dir.path() / "real.kb").string();
  fs::copy_file(base, path);
  kbtest::ToolRun run = kbtest::runTool(std::string(SCENESEER_BIN_DIR) + "/kbuild build " +
                                        (corpora / "stanford-ssg").string() + " " +
                                        (corpora / "sh3d-homes").string() + " " +
                                        (corpora / "procthor-1k").string() + " --kb " + path);
  ASSERT_EQ(run.status, 0) << run.output;
  expectEveryOfferedModelFits(path);
}

}  // namespace
