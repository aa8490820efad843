// The import pipeline end to end on catalogs the tests build: good models are imported and
// analysed, broken ones are named and skipped, and unchanged inputs are reused.
#include "kbuild/model_import.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "kb/kb_fixture.h"
#include "kb/knowledge_base.h"
#include "kb/priors.h"
#include "kbuild/corpus_build.h"
#include "kbuild/kb_lock.h"
#include "kbuild/mesh_repair.h"
#include "kbuild/sh3f_fixture.h"

namespace {

namespace fs = std::filesystem;

const char* kMtl = "newmtl oak\nKd 0.55 0.35 0.17\n";

std::string catalogWithProblems() {
  std::string p = "# test catalog\nlicense=CC0\n";
  p += kbtest::propertiesEntry(1, "Test#table", "Table", "Living room", "/table/model.obj", 120, 80, 75);
  p += kbtest::propertiesEntry(2, "Test#ghost", "Chair", "Living room", "/ghost/model.obj", 50, 50, 90);
  p += kbtest::propertiesEntry(3, "Test#flat", "Bookcase", "Living room", "/flat/model.obj", 80, 30, 180);
  p += kbtest::propertiesEntry(4, "Test#badsize", "Desk", "Office", "/table/model.obj", 120, 60, 75);
  // Break entry 4's width: a malformed number.
  size_t at = p.find("width#4=120");
  p.replace(at, std::string("width#4=120").size(), "width#4=12O");
  return p;
}

class ModelImport : public ::testing::Test {
 protected:
  void SetUp() override {
    catalog_ = (dir_.path() / "test.sh3f").string();
    std::string degenerate = "mtllib model.mtl\nusemtl oak\nv 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n";
    kbtest::writeZip(catalog_, {{"PluginFurnitureCatalog.properties", catalogWithProblems()},
                                {"table/model.obj", kbtest::tableObj()},
                                {"table/model.mtl", kMtl},
                                {"flat/model.obj", degenerate},
                                {"flat/model.mtl", kMtl}});
    corrupt_ = (dir_.path() / "corrupt.sh3f").string();
    std::ofstream(corrupt_) << "PK\x03\x04 this is not really a zip archive";
    options_.inputs = {catalog_};
    options_.kb_path = (dir_.path() / "kb" / "test.kb").string();
    options_.data_dir = SCENESEER_DATA_DIR;
    options_.procedural = false;
    options_.threads = 2;
  }
  static bool mentions(const kbuild::ImportIssues& issues, const std::string& a, const std::string& b) {
    for (const auto& i : issues) {
      std::string text = kbuild::formatIssue(i);
      if (text.find(a) != std::string::npos && text.find(b) != std::string::npos) return true;
    }
    return false;
  }
  kbtest::TempDir dir_;
  std::string catalog_, corrupt_;
  kbuild::ModelImportOptions options_;
};

TEST_F(ModelImport, ImportsGoodModelsAndNamesEveryBrokenOne) {
  options_.inputs = {catalog_, corrupt_};
  options_.allow_shrink = true;  // the corrupt catalog gives nothing
  auto summary = kbuild::importModels(options_);
  ASSERT_TRUE(summary.ok()) << summary.error().message;
  EXPECT_EQ(summary->imported, 1);
  EXPECT_EQ(summary->skipped, 2);  // missing OBJ, degenerate mesh; the bad size never became an entry
  EXPECT_TRUE(mentions(summary->issues, "corrupt.sh3f", "")) << "corrupt archive not reported";
  EXPECT_TRUE(mentions(summary->issues, "Test#ghost", "model.obj")) << "missing OBJ not reported";
  EXPECT_TRUE(mentions(summary->issues, "Test#flat", "")) << "degenerate mesh not reported";
  EXPECT_TRUE(mentions(summary->issues, "test.sh3f:", "width")) << "malformed number not reported with its line";
  for (const auto& issue : summary->issues) std::printf("  reported: %s\n", kbuild::formatIssue(issue).c_str());

  auto kb = kb::KnowledgeBase::open(options_.kb_path);
  ASSERT_TRUE(kb.ok()) << kb.error().message;
  auto table = (*kb)->model("sh3f:Test#table");
  ASSERT_TRUE(table.ok() && table->has_value());
  const kb::ModelRecord& t = table->value();
  EXPECT_EQ(t.category, "table");
  EXPECT_NEAR(t.size_m.x, 1.20, 1e-3);
  EXPECT_NEAR(t.size_m.y, 0.80, 1e-3);
  EXPECT_NEAR(t.size_m.z, 0.75, 1e-3);
  ASSERT_EQ(t.surfaces.size(), 1u);
  EXPECT_NEAR(t.surfaces[0].height_m, 0.75, 0.02);
  EXPECT_NEAR(t.surfaces[0].area_m2, 0.96, 0.1);
  EXPECT_EQ(t.license, "CC0");
  EXPECT_FALSE(t.colours.empty());
  EXPECT_TRUE(fs::exists(fs::path(options_.kb_path).parent_path() / t.mesh_path)) << t.mesh_path;
}

TEST_F(ModelImport, SecondRunWithUnchangedInputsReusesTheAnalysis) {
  ASSERT_TRUE(kbuild::importModels(options_).ok());
  auto again = kbuild::importModels(options_);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->reused, 1);
  EXPECT_EQ(again->analysed, 0);
  EXPECT_EQ(again->imported, 1);
}

TEST_F(ModelImport, ReimportKeepsThePriorsMinedBefore) {
  ASSERT_TRUE(kbuild::importModels(options_).ok());
  kbuild::CorpusBuildOptions build;
  build.kb_path = options_.kb_path;
  build.data_dir = SCENESEER_DATA_DIR;
  ASSERT_TRUE(kbuild::buildPriors(build).ok());
  ASSERT_TRUE(kbuild::importModels(options_).ok());
  auto kb = kb::KnowledgeBase::open(options_.kb_path);
  ASSERT_TRUE(kb.ok());
  auto priors = (*kb)->priors();
  ASSERT_TRUE(priors.ok());
  EXPECT_FALSE(priors.value()->empty());
  EXPECT_EQ(priors.value()->supportParents("monitor").items.front().name, "desk");
}

TEST_F(ModelImport, StrictCountsAreAvailableAndNothingUsableIsAnError) {
  options_.inputs = {corrupt_};
  auto summary = kbuild::importModels(options_);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.error().message.find("nothing to import"), std::string::npos);
  EXPECT_FALSE(fs::exists(options_.kb_path));
}

int modelCount(const std::string& kb_path) {
  auto kb = kb::KnowledgeBase::open(kb_path);
  if (!kb) return -1;
  auto n = (*kb)->modelCount();
  return n ? *n : -1;
}

TEST_F(ModelImport, AMissingInputLeavesTheLibraryAsItWasAndIsNamed) {
  options_.procedural = true;
  ASSERT_TRUE(kbuild::importModels(options_).ok());
  const int before = modelCount(options_.kb_path);
  ASSERT_GT(before, 1);
  const std::string nope = (dir_.path() / "nope.sh3f").string();
  options_.inputs = {nope};
  auto summary = kbuild::importModels(options_);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.error().message.find(nope), std::string::npos) << summary.error().message;
  EXPECT_NE(summary.error().message.find("--allow-shrink"), std::string::npos) << summary.error().message;
  EXPECT_EQ(modelCount(options_.kb_path), before);
}

TEST_F(ModelImport, AnyFailedInputRefusesTheImportEvenWhenOthersAreGood) {
  options_.inputs = {catalog_, corrupt_};
  auto summary = kbuild::importModels(options_);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.error().message.find("corrupt.sh3f"), std::string::npos) << summary.error().message;
  EXPECT_FALSE(fs::exists(options_.kb_path));
}

TEST_F(ModelImport, AMalformedManifestRefusesTheImport) {
  ASSERT_TRUE(kbuild::importModels(options_).ok());
  const fs::path folder = dir_.path() / "mine";
  fs::create_directories(folder);
  std::ofstream(folder / "models.json") << "{\"models\": [ {\"id\": \"x\", ";
  options_.inputs = {folder.string()};
  auto summary = kbuild::importModels(options_);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.error().message.find("models.json"), std::string::npos) << summary.error().message;
  EXPECT_EQ(modelCount(options_.kb_path), 1);
}

TEST_F(ModelImport, ASmallerLibraryIsRefusedUnlessShrinkingIsAllowed) {
  options_.procedural = true;
  ASSERT_TRUE(kbuild::importModels(options_).ok());
  const int before = modelCount(options_.kb_path);
  options_.procedural = false;
  auto refused = kbuild::importModels(options_);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("would hold 1 models"), std::string::npos) << refused.error().message;
  EXPECT_EQ(modelCount(options_.kb_path), before);
  options_.allow_shrink = true;
  auto allowed = kbuild::importModels(options_);
  ASSERT_TRUE(allowed.ok()) << allowed.error().message;
  EXPECT_EQ(modelCount(options_.kb_path), 1);
}

TEST_F(ModelImport, AFolderWhoseModelsAreAllSkippedIsAnErrorThatListsThem) {
  const fs::path folder = dir_.path() / "mine";
  fs::create_directories(folder);
  std::ofstream(folder / "models.json") << "{\"models\": [{\"id\": \"a\", \"file\": \"a.obj\"}]}";
  std::ofstream(folder / "a.obj") << "v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n";  // degenerate
  options_.inputs = {folder.string()};
  auto summary = kbuild::importModels(options_);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.error().message.find("nothing to import"), std::string::npos) << summary.error().message;
  EXPECT_NE(summary.error().message.find("a.obj"), std::string::npos) << "the problems are listed: "
                                                                         << summary.error().message;
}

TEST_F(ModelImport, ARefusedSmallerLibraryListsTheModelsSkippedAndWhy) {
  const fs::path folder = dir_.path() / "mine";
  fs::create_directories(folder);
  std::ofstream(folder / "models.json")
      << "{\"models\": [{\"id\": \"good\", \"file\": \"good.obj\", \"category\": \"table\"},"
         " {\"id\": \"flat\", \"file\": \"flat.obj\", \"category\": \"table\"}]}";
  std::ofstream(folder / "good.obj") << "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 2 3 4\nf 1 3 4\n";
  std::ofstream(folder / "flat.obj") << "v 0 0 0\nv 0 0 0\nv 0 0 0\nf 1 2 3\n";  // degenerate
  options_.procedural = true;
  ASSERT_TRUE(kbuild::importModels(options_).ok());
  const int before = modelCount(options_.kb_path);
  options_.procedural = false;
  options_.inputs = {folder.string()};
  auto refused = kbuild::importModels(options_);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().message.find("would hold 1 models"), std::string::npos) << refused.error().message;
  EXPECT_NE(refused.error().message.find("flat"), std::string::npos)
      << "the skipped model is named: " << refused.error().message;
  EXPECT_EQ(modelCount(options_.kb_path), before);
}

TEST_F(ModelImport, AManifestCategoryTheTaxonomyKnowsIsUsed) {
  const fs::path folder = dir_.path() / "mine";
  fs::create_directories(folder);
  std::ofstream(folder / "models.json")
      << "{\"models\": [{\"id\": \"x1\", \"file\": \"t.obj\", \"category\": \"lamp\"},"
         " {\"id\": \"nan1\", \"file\": \"t.obj\", \"category\": \"table\"}]}";
  std::ofstream(folder / "t.obj") << kbtest::tableObj();
  options_.inputs = {folder.string()};
  auto summary = kbuild::importModels(options_);
  ASSERT_TRUE(summary.ok()) << summary.error().message;
  auto kb = kb::KnowledgeBase::open(options_.kb_path);
  ASSERT_TRUE(kb.ok());
  auto lamp = (*kb)->model("folder:x1");
  ASSERT_TRUE(lamp.ok() && lamp->has_value());
  // The manifest's "lamp" is used, and made specific by its shape as a catalog's would be
  // (data/category_shapes.tsv: a lamp under 1 m tall, not on a wall or ceiling, is a table lamp).
  EXPECT_EQ(lamp->value().category, "table lamp");
  EXPECT_EQ(lamp->value().category_how, "shape");
  auto table = (*kb)->model("folder:nan1");
  ASSERT_TRUE(table.ok() && table->has_value()) << "an id that WordNet reads as a person is not excluded";
  EXPECT_EQ(table->value().category, "table");
}

TEST_F(ModelImport, AFlatMeshWithoutASizeGetsAThicknessSoNoExtentIsZero) {
  const fs::path folder = dir_.path() / "mine";
  fs::create_directories(folder);
  std::ofstream(folder / "models.json") << "{\"models\": [{\"id\": \"rug\", \"file\": \"rug.obj\", \"category\": \"rug\"}]}";
  std::ofstream(folder / "rug.obj") << "v 0 0 0\nv 2 0 0\nv 2 0 1.5\nv 0 0 1.5\nf 1 2 3 4\n";  // flat, y up
  options_.inputs = {folder.string()};
  auto summary = kbuild::importModels(options_);
  ASSERT_TRUE(summary.ok()) << summary.error().message;
  auto kb = kb::KnowledgeBase::open(options_.kb_path);
  ASSERT_TRUE(kb.ok());
  auto rug = (*kb)->model("folder:rug");
  ASSERT_TRUE(rug.ok() && rug->has_value()) << kbuild::listIssues(summary->issues, 5);
  const kb::Vec3 size = rug->value().size_m;
  EXPECT_GT(size.x, 0);
  EXPECT_GT(size.y, 0);
  EXPECT_GT(size.z, 0) << "a zero extent gives scenes that the scene reader refuses";
}

// A 30 x 30 tessellated cube (10,800 triangles, each face with its own vertices) with its
// first triangle wound the wrong way and its second given twice: a heavy, flawed model.
std::string flawedHeavyPoufObj() {
  std::string obj = kbtest::tessellatedCubeObj(30);
  const size_t first = obj.find("\nf ") + 1, end = obj.find('\n', first);
  std::istringstream corners(obj.substr(first + 2, end - first - 2));
  std::string a, b, c;
  corners >> a >> b >> c;
  obj.replace(first, end - first, "f " + a + " " + c + " " + b);
  const size_t second = obj.find('\n', first) + 1;
  obj += obj.substr(second, obj.find('\n', second) + 1 - second);
  return obj;
}

TEST_F(ModelImport, RepairsEveryMeshAndGivesAHeavyOneACollisionMesh) {
  std::string p =
      kbtest::propertiesEntry(1, "Test#pouf", "Pouf", "Living room", "/pouf/model.obj", 50, 50, 45);
  p += kbtest::propertiesEntry(2, "Test#table", "Table", "Living room", "/table/model.obj", 120, 80,
                               75);
  kbtest::writeZip(catalog_, {{"PluginFurnitureCatalog.properties", p},
                              {"pouf/model.obj", flawedHeavyPoufObj()},
                              {"pouf/model.mtl", kMtl},
                              {"table/model.obj", kbtest::tableObj()},
                              {"table/model.mtl", kMtl}});
  auto summary = kbuild::importModels(options_);
  ASSERT_TRUE(summary.ok()) << summary.error().message;
  EXPECT_TRUE(mentions(summary->repairs, "Test#pouf", "1 faces flipped"))
      << kbuild::listIssues(summary->repairs, 5);
  EXPECT_TRUE(mentions(summary->repairs, "Test#pouf", "collision mesh"));
  EXPECT_EQ(summary->repair.models, 2);
  EXPECT_EQ(summary->repair.decimated, 1);
  EXPECT_EQ(summary->repair.faces_flipped, 1);

  auto kb = kb::KnowledgeBase::open(options_.kb_path);
  ASSERT_TRUE(kb.ok()) << kb.error().message;
  const fs::path folder = fs::path(options_.kb_path).parent_path();
  auto pouf = (*kb)->model("sh3f:Test#pouf");
  ASSERT_TRUE(pouf.ok() && pouf->has_value());
  const kb::ModelRecord& m = pouf->value();
  EXPECT_EQ(m.source_triangle_count, 10801);
  EXPECT_EQ(m.triangle_count, 10800);
  EXPECT_EQ(m.faces_dropped, 1);
  EXPECT_EQ(m.faces_flipped, 1);
  EXPECT_EQ(m.nonmanifold_faces, 0);
  EXPECT_EQ(m.vertices_welded, 6 * 31 * 31 - (6 * 30 * 30 + 2)) << "the cube's edges and corners";
  ASSERT_FALSE(m.collision_mesh_path.empty());
  EXPECT_TRUE(fs::exists(folder / m.collision_mesh_path)) << m.collision_mesh_path;
  EXPECT_LE(m.collision_triangle_count, kbuild::kCollisionMeshTarget);
  EXPECT_GT(m.collision_triangle_count, 0);

  auto table = (*kb)->model("sh3f:Test#table");
  ASSERT_TRUE(table.ok() && table->has_value());
  EXPECT_TRUE(table->value().collision_mesh_path.empty())
      << "a light model is its own collision mesh";
  EXPECT_EQ(table->value().collision_triangle_count, table->value().triangle_count);

  // Reused next time, collision mesh and counts included.
  auto again = kbuild::importModels(options_);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->reused, 2);
  auto reopened = kb::KnowledgeBase::open(options_.kb_path);
  ASSERT_TRUE(reopened.ok());
  auto kept = (*reopened)->model("sh3f:Test#pouf");
  ASSERT_TRUE(kept.ok() && kept->has_value());
  EXPECT_EQ(kept->value().collision_mesh_path, m.collision_mesh_path);
  EXPECT_EQ(kept->value().source_triangle_count, 10801);
  // The repair's note stays with the reused model: nothing the KB recorded is lost.
  EXPECT_TRUE(mentions(again->repairs, "Test#pouf", "1 faces flipped")) << kbuild::listIssues(again->repairs, 5);
  auto notes = (*reopened)->importIssues();
  ASSERT_TRUE(notes.ok());
  EXPECT_TRUE(std::any_of(notes->begin(), notes->end(), [](const kb::RecordedIssue& i) {
    return i.entry.find("Test#pouf") != std::string::npos && i.message.rfind("mesh repair: ", 0) == 0;
  }));
}

TEST_F(ModelImport, ASecondImportOfTheSameKbIsRefusedWhileTheFirstRuns) {
  auto lock = kbuild::KbLock::acquire(options_.kb_path);
  ASSERT_TRUE(lock.ok()) << lock.error().message;
  auto summary = kbuild::importModels(options_);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.error().message.find("another kbuild"), std::string::npos) << summary.error().message;
  EXPECT_NE(summary.error().message.find(std::to_string(getpid())), std::string::npos) << summary.error().message;
}

TEST_F(ModelImport, MissingDataFolderIsAClearError) {
  options_.data_dir = (dir_.path() / "nowhere").string();
  auto summary = kbuild::importModels(options_);
  ASSERT_FALSE(summary.ok());
  EXPECT_NE(summary.error().message.find("nowhere"), std::string::npos) << summary.error().message;
}

}  // namespace
