// `kbuild build` end to end: the embedded default corpus, carrying the model library over,
// bad corpus input, and (when ../shared is present) the real corpora.
#include "kbuild/corpus_build.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "kb/kb_fixture.h"
#include "kb/knowledge_base.h"
#include "kb/priors.h"
#include "kbuild/kb_lock.h"
#include "kbuild/kb_writer.h"
#include "kb/taxonomy_file.h"

namespace {

namespace fs = std::filesystem;

class CorpusBuild : public ::testing::Test {
 protected:
  void SetUp() override {
    auto t = kb::loadTaxonomyFile(std::string(SCENESEER_DATA_DIR) + "/taxonomy.tsv");
    ASSERT_TRUE(t.ok()) << t.error().message;
    taxonomy_ = std::move(t).value();
    kb_path_ = (dir_.path() / "c.kb").string();
    kb::ModelRecord lamp;
    lamp.id = "proc:test-lamp";
    lamp.name = "Lamp";
    lamp.category = "lamp";
    lamp.size_m = {0.3, 0.3, 0.5};
    lamp.mesh_path = "models/lamp.glb";
    kbuild::KbContents contents;
    contents.taxonomy = &taxonomy_;
    contents.models = {lamp};
    ASSERT_TRUE(kbuild::writeKb(kb_path_, contents).ok());
    options_.kb_path = kb_path_;
    options_.data_dir = SCENESEER_DATA_DIR;
  }
  std::unique_ptr<kb::KnowledgeBase> open() {
    auto kb = kb::KnowledgeBase::open(kb_path_);
    EXPECT_TRUE(kb.ok()) << kb.error().message;
    return kb.ok() ? std::move(kb).value() : nullptr;
  }
  static double probability(const kb::PriorAnswer& a, const std::string& name) {
    for (const auto& i : a.items) if (i.name == name) return i.probability;
    return 0;
  }
  kbtest::TempDir dir_;
  kb::Taxonomy taxonomy_;
  std::string kb_path_;
  kbuild::CorpusBuildOptions options_;
};

TEST_F(CorpusBuild, EmbeddedCorpusGivesPriorsAPersonExpects) {
  auto summary = kbuild::buildPriors(options_);
  ASSERT_TRUE(summary.ok()) << summary.error().message;
  EXPECT_GE(summary->scenes, 48);
  EXPECT_TRUE(summary->unmapped_labels.empty());
  auto kb = open();
  ASSERT_TRUE(kb);
  auto priors = kb->priors();
  ASSERT_TRUE(priors.ok());
  const kb::Priors& p = *priors.value();
  EXPECT_EQ(p.supportParents("monitor").items.front().name, "desk");
  EXPECT_EQ(p.supportParents("bed").items.front().name, "floor");
  EXPECT_EQ(p.supportParents("painting").items.front().name, "wall");
  EXPECT_NEAR(probability(p.occurrence("bedroom"), "bed"), 1.0, 1e-9);
  EXPECT_GT(probability(p.supportParents("book"), "bookcase"), 0.0);
  for (const char* type : {"office", "dining room", "living room", "bedroom", "kitchen", "bathroom"}) {
    bool found = false;
    for (const auto& t : p.sceneTypes()) found = found || (t.name == type && t.scenes >= 8);
    EXPECT_TRUE(found) << type;
  }
}

TEST_F(CorpusBuild, ModelLibraryIsCarriedOverUnchanged) {
  ASSERT_TRUE(kbuild::buildPriors(options_).ok());
  auto kb = open();
  ASSERT_TRUE(kb);
  auto lamp = kb->model("proc:test-lamp");
  ASSERT_TRUE(lamp.ok() && lamp->has_value());
  EXPECT_EQ(lamp->value().size_m.z, 0.5);
  // A second build replaces the priors rather than adding to them.
  auto first = kb->priors();
  ASSERT_TRUE(first.ok());
  int before = first.value()->supportParents("monitor").backoff.observations;
  kb.reset();
  ASSERT_TRUE(kbuild::buildPriors(options_).ok());
  auto again = open();
  EXPECT_EQ(again->priors().value()->supportParents("monitor").backoff.observations, before);
}

TEST_F(CorpusBuild, BrokenSceneFileIsNamedAndTheRestIsBuilt) {
  const fs::path corpus = dir_.path() / "corpus";
  fs::create_directories(corpus);
  for (const auto& f : fs::directory_iterator(std::string(SCENESEER_DATA_DIR) + "/scenes")) {
    if (f.path().extension() == ".json" && f.path().filename().string().rfind("office", 0) == 0) {
      fs::copy_file(f.path(), corpus / f.path().filename());
    }
  }
  std::ofstream(corpus / "zz-broken.json") << "{\"format\": \"sceneseer-scene\", \"version\": 1, \"objects\": [";
  options_.inputs = {corpus.string(), (dir_.path() / "missing-folder").string()};
  options_.allow_shrink = true;  // the missing folder gives nothing
  auto summary = kbuild::buildPriors(options_);
  ASSERT_TRUE(summary.ok()) << summary.error().message;
  bool named_file = false, named_folder = false;
  for (const auto& issue : summary->issues) {
    named_file = named_file || kbuild::formatIssue(issue).find("zz-broken.json") != std::string::npos;
    named_folder = named_folder || kbuild::formatIssue(issue).find("missing-folder") != std::string::npos;
  }
  EXPECT_TRUE(named_file);
  EXPECT_TRUE(named_folder);
  EXPECT_GE(summary->scenes, 8);
}

TEST_F(CorpusBuild, ASceneWithAnUnknownFieldIsMinedWithAWarningNamingTheFileAndField) {
  // kbuild's policy (docs/scene_format.md): scene files are read Lenient, so an unknown field is
  // ignored with an issue that names the file and the field, and the scene is mined.
  const fs::path corpus = dir_.path() / "corpus";
  fs::create_directories(corpus);
  std::ifstream in(std::string(SCENESEER_DATA_DIR) + "/scenes/office-01.json");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("\"category\": ");
  ASSERT_NE(at, std::string::npos);
  text.insert(at, "\"colour\": \"red\", ");
  std::ofstream(corpus / "office-typo.json") << text;
  options_.inputs = {corpus.string()};
  options_.allow_shrink = true;
  auto summary = kbuild::buildPriors(options_);
  ASSERT_TRUE(summary.ok()) << summary.error().message;
  EXPECT_EQ(summary->scenes, 1);
  bool named = false;
  for (const auto& issue : summary->issues) {
    const std::string line = kbuild::formatIssue(issue);
    if (line.find("office-typo.json") != std::string::npos &&
        line.find("unknown field 'colour' ignored") != std::string::npos) {
      named = true;
      EXPECT_FALSE(issue.skipped) << line;
    }
  }
  EXPECT_TRUE(named) << kbuild::listIssues(summary->issues, 20);
}

TEST_F(CorpusBuild, NoReadableSceneIsAnErrorAndTheKbIsUntouched) {
  options_.inputs = {(dir_.path() / "nothing-here").string()};
  auto before = fs::last_write_time(kb_path_);
  auto summary = kbuild::buildPriors(options_);
  ASSERT_FALSE(summary.ok());
  EXPECT_EQ(fs::last_write_time(kb_path_), before);
}

TEST_F(CorpusBuild, AMissingCorpusInputRefusesTheBuildNamingIt) {
  ASSERT_TRUE(kbuild::buildPriors(options_).ok());
  auto before = fs::last_write_time(kb_path_);
  const std::string missing = (dir_.path() / "missing-folder").string();
  options_.inputs = {std::string(SCENESEER_DATA_DIR) + "/scenes", missing};
  auto summary = kbuild::buildPriors(options_);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.error().message.find(missing), std::string::npos) << summary.error().message;
  EXPECT_NE(summary.error().message.find("--allow-shrink"), std::string::npos) << summary.error().message;
  EXPECT_EQ(fs::last_write_time(kb_path_), before);
}

TEST_F(CorpusBuild, FewerScenesThanThePriorsCameFromAreRefusedUnlessShrinkingIsAllowed) {
  ASSERT_TRUE(kbuild::buildPriors(options_).ok());
  const fs::path corpus = dir_.path() / "corpus";
  fs::create_directories(corpus);
  for (const auto& f : fs::directory_iterator(std::string(SCENESEER_DATA_DIR) + "/scenes")) {
    if (f.path().filename().string().rfind("office", 0) == 0) fs::copy_file(f.path(), corpus / f.path().filename());
  }
  options_.inputs = {corpus.string()};
  auto refused = kbuild::buildPriors(options_);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("scenes"), std::string::npos) << refused.error().message;
  options_.allow_shrink = true;
  EXPECT_TRUE(kbuild::buildPriors(options_).ok());
}

TEST_F(CorpusBuild, AFailedBuildListsTheProblems) {
  const fs::path corpus = dir_.path() / "corpus";
  fs::create_directories(corpus);
  std::ofstream(corpus / "broken.json") << "{\"format\": \"sceneseer-scene\", ";
  options_.inputs = {corpus.string()};
  auto summary = kbuild::buildPriors(options_);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.error().message.find("broken.json"), std::string::npos) << summary.error().message;
}

TEST_F(CorpusBuild, TheModelLibrarysMetaKeysAreCarriedOver) {
  // A KB as kbuild models writes it, with its meta keys.
  kbuild::KbContents contents;
  contents.taxonomy = &taxonomy_;
  kb::ModelRecord lamp;
  lamp.id = "proc:test-lamp";
  lamp.name = "Lamp";
  lamp.category = "lamp";
  contents.models = {lamp};
  contents.meta = {{"model_store", "/somewhere/models"}, {"data_dir", "/somewhere/data"}, {"options", "{}"}};
  ASSERT_TRUE(kbuild::writeKb(kb_path_, contents).ok());
  ASSERT_TRUE(kbuild::buildPriors(options_).ok());
  auto kb = open();
  ASSERT_TRUE(kb);
  EXPECT_EQ(kb->meta("model_store"), "/somewhere/models");
  EXPECT_EQ(kb->meta("data_dir"), "/somewhere/data");
  EXPECT_EQ(kb->meta("options"), "{}");
}

TEST_F(CorpusBuild, AStanfordFileWhoseUnitCannotBeEstimatedSaysToPassTheUnit) {
  const fs::path ssg = dir_.path() / "one.ssg";
  std::ofstream(ssg) << "StanfordSceneDatabase\nmodelCount 2\n"
                        "newModel 0 room01\ntransform 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nposition 100 150 0\n"
                        "frontDir 0 -1 0\nupDir 0 0 1\nbbTopPlane 0 0 135 200 0 135 200 300 135 0 300 135\n"
                        "parentId -1\nparentPlaneUVH 0.5 0.5 0\n"
                        "newModel 1 deskmodel\ntransform 1 0 0 0 0 1 0 0 0 0 1 0 50 100 0 1\nposition 100 130 0\n"
                        "frontDir 0 -1 0\nupDir 0 0 1\nbbTopPlane 50 100 43 150 100 43 150 160 43 50 160 43\n"
                        "parentId 0\nparentPlaneUVH 0.5 0.5 0\n"
                        "nodeNum 3\n0,object,room,,\n1,object,desk,,\n2,pair_relation,vertsupport,1,0\n"
                        "edgeNum 0\n";
  options_.inputs = {ssg.string()};
  auto refused = kbuild::buildPriors(options_);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("--ssg-unit"), std::string::npos) << refused.error().message;
  options_.ssg_metres_per_unit = 0.0173;
  auto built = kbuild::buildPriors(options_);
  ASSERT_TRUE(built.ok()) << built.error().message;
  EXPECT_EQ(built->scenes, 1);
}

TEST_F(CorpusBuild, AnObjectLabelThatIsNotUtf8IsLeftOutNamingTheFileAndTheByte) {
  const fs::path ssg = dir_.path() / "latin.ssg";
  std::ofstream(ssg) << "StanfordSceneDatabase\nmodelCount 3\n"
                        "newModel 0 room01\ntransform 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\nposition 100 150 0\n"
                        "frontDir 0 -1 0\nupDir 0 0 1\nbbTopPlane 0 0 135 200 0 135 200 300 135 0 300 135\n"
                        "parentId -1\nparentPlaneUVH 0.5 0.5 0\n"
                        "newModel 1 deskmodel\ntransform 1 0 0 0 0 1 0 0 0 0 1 0 50 100 0 1\nposition 100 130 0\n"
                        "frontDir 0 -1 0\nupDir 0 0 1\nbbTopPlane 50 100 43 150 100 43 150 160 43 50 160 43\n"
                        "parentId 0\nparentPlaneUVH 0.5 0.5 0\n"
                        "newModel 2 lampmodel\ntransform 1 0 0 0 0 1 0 0 0 0 1 0 90 120 43 1\nposition 100 130 43\n"
                        "frontDir 0 -1 0\nupDir 0 0 1\nbbTopPlane 90 120 60 110 120 60 110 140 60 90 140 60\n"
                        "parentId 1\nparentPlaneUVH 0.5 0.5 0\n"
                        "nodeNum 4\n0,object,room,,\n1,object,desk,,\n2,object,lamp\xe9,,\n"
                        "3,pair_relation,vertsupport,1,0\n"
                        "edgeNum 0\n";
  options_.inputs = {ssg.string()};
  options_.ssg_metres_per_unit = 0.0173;
  auto built = kbuild::buildPriors(options_);
  ASSERT_TRUE(built.ok()) << built.error().message;
  EXPECT_EQ(built->scenes, 1);
  bool named = false;
  for (const auto& issue : built->issues) {
    named = named || (issue.file == ssg.string() && issue.message.find("not valid UTF-8") != std::string::npos &&
                      issue.message.find("byte 5 (0xE9)") != std::string::npos);
  }
  EXPECT_TRUE(named) << "an issue names latin.ssg and the byte";
}

TEST_F(CorpusBuild, ASecondBuildOfTheSameKbIsRefusedWhileTheFirstRuns) {
  auto lock = kbuild::KbLock::acquire(kb_path_);
  ASSERT_TRUE(lock.ok()) << lock.error().message;
  auto summary = kbuild::buildPriors(options_);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.error().message.find("another kbuild"), std::string::npos) << summary.error().message;
}

TEST_F(CorpusBuild, KbWithoutModelLibrarySaysToRunKbuildModels) {
  options_.kb_path = (dir_.path() / "absent.kb").string();
  auto summary = kbuild::buildPriors(options_);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.error().message.find("kbuild models"), std::string::npos) << summary.error().message;
}

TEST_F(CorpusBuild, RealCorporaAreReadWithTheirReportedCounts) {
  const fs::path shared = fs::path(SCENESEER_SHARED_DIR) / "corpora";
  if (!fs::exists(shared / "stanford-ssg")) GTEST_SKIP() << "SKIPPED: " << shared << " absent (research corpora)";
  options_.inputs = {(shared / "stanford-ssg").string(), (shared / "sh3d-homes").string(),
                     (shared / "procthor-1k").string()};
  auto summary = kbuild::buildPriors(options_);
  ASSERT_TRUE(summary.ok()) << summary.error().message;
  std::map<std::string, kbuild::ReaderCounts> by_reader;
  for (const auto& r : summary->readers) by_reader[r.reader] = r;
  EXPECT_EQ(by_reader["stanford-ssg"].scenes, 133);
  EXPECT_GE(by_reader["stanford-ssg"].objects, 3400);
  EXPECT_EQ(by_reader["procthor"].scenes, 600);
  EXPECT_EQ(by_reader["procthor"].objects, 13745);
  EXPECT_EQ(by_reader["procthor"].support_relations, 8125);
  EXPECT_GE(by_reader["sh3d"].scenes, 60);
  EXPECT_GT(summary->ssg_metres_per_unit, 0.01);
  EXPECT_LT(summary->ssg_metres_per_unit, 0.03);
  auto kb = open();
  const kb::Priors& p = *kb->priors().value();
  EXPECT_EQ(p.supportParents("monitor").items.front().name, "desk");
  const std::string cup_parent = p.supportParents("cup").items.front().name;
  EXPECT_TRUE(kb->taxonomy().isA(cup_parent, "table") || cup_parent == "counter") << cup_parent;
  EXPECT_EQ(p.supportParents("chair").items.front().name, "floor");
}

}  // namespace
