// Tests of the Stanford scene graph reader: small scenes written inline (a room, a desk with a
// monitor on it, a picture on the wall), malformed and degenerate models, the unit-scale
// estimate, and the real corpus in ../shared when it is there.
#include "kbuild/ssg_reader.h"

#include <gtest/gtest.h>

#include "kb/polygon.h"
#include "kb/kb_fixture.h"
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace kbuild {
namespace {

namespace fs = std::filesystem;

using kb::kPi;
constexpr double kScale = 0.02;  // metres per unit in the inline scenes

struct Model {
  int index = 0;
  std::string id;
  std::string transform;  // 16 numbers, column-major
  std::string position, front = "0 -1 0", up = "0 0 1";
  std::string top;  // 12 numbers; empty: no bbTopPlane line
  int parent = 0;
};

std::string modelText(const Model& m) {
  std::ostringstream out;
  out << "newModel " << m.index << " " << m.id << "\n"
      << "transform " << m.transform << "\n"
      << "position " << m.position << "\n"
      << "frontDir " << m.front << "\n"
      << "upDir " << m.up << "\n";
  if (!m.top.empty()) out << "bbTopPlane " << m.top << "\n";
  out << "parentId " << m.parent << "\n"
      << "parentPlaneUVH 0.5 0.5 0\n";
  return out.str();
}

const char* kIdentityAt = "1 0 0 0 0 1 0 0 0 0 1 0 ";

// Room 200 x 300 units, top at 135, floor at 3.25; a desk 100 x 60 x 48 standing on it; a
// monitor turned 90 degrees (front towards +X) on the desk; a picture on the x = 0 wall.
std::vector<Model> deskScene() {
  std::vector<Model> models(4);
  models[0] = {0,        "room01", std::string(kIdentityAt) + "0 0 0 1",      "100 150 0",
               "0 -1 0", "0 0 1",  "0 0 135 200 0 135 200 300 135 0 300 135", -1};
  models[1] = {1,
               "deskmodel",
               std::string(kIdentityAt) + "50 100 3.25 1",
               "100 130 3.25",
               "0 -1 0",
               "0 0 1",
               "50 100 51.25 150 100 51.25 150 160 51.25 50 160 51.25",
               0};
  // Rotation +90 degrees about Z: columns (0,1,0) and (-1,0,0).
  models[2] = {2,
               "monitormodel",
               "0 1 0 0 -1 0 0 0 0 0 1 0 100 145 51.25 1",
               "100 145 51.25",
               "0 -1 0",
               "0 0 1",
               "95 135 81.25 105 135 81.25 105 155 81.25 95 155 81.25",
               1};
  // Also turned +90 degrees: it faces +X, its back against the x = 0 wall.
  models[3] = {3,        "picturemodel", "0 1 0 0 -1 0 0 0 0 0 1 0 1 150 80 1",     "1 150 80",
               "0 -1 0", "0 0 1",        "0 130 110 2 130 110 2 170 110 0 170 110", 0};
  return models;
}

std::string sceneText(const std::vector<Model>& models, const std::string& extra_nodes = "") {
  std::ostringstream out;
  out << "StanfordSceneDatabase\n"
      << "modelCount " << models.size() << "\n";
  for (const Model& m : models) out << modelText(m);
  out << "nodeNum 12\n"
      << "0,object,room,,\n"
      << "1,object,desk,,\n"
      << "2,object,monitor,,\n"
      << "3,object,wallart,,\n"
      << "4,attribute,office,,1\n"
      << "5,pair_relation,vertsupport,1,0\n"
      << "6,pair_relation,vertsupport,2,1\n"
      << "7,pair_relation,horizonsupport,3,0\n"
      << "8,pair_relation,leftside,2,3\n"
      << "9,pair_relation,front,3,1\n"
      << "10,group_relation_anno,casual,1 2,0\n"
      << extra_nodes << "edgeNum 1\n"
      << "0,5,1\n";
  return out.str();
}

/// The line number (1-based) of the first line starting with `prefix` after `after` lines.
int lineOf(const std::string& text, const std::string& prefix, int after = 0) {
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (n > after && line.rfind(prefix, 0) == 0) return n;
  }
  return -1;
}

const CorpusObject* find(const CorpusScene& scene, const std::string& label) {
  for (const CorpusObject& o : scene.objects) {
    if (o.label == label) return &o;
  }
  return nullptr;
}

TEST(SsgReader, ReadsTheRoomAsOutlineAndTheFurnitureAsObjects) {
  ImportIssues issues;
  kb::Result<CorpusScene> scene =
      readSsgScene(sceneText(deskScene()), "corpus/scene_test.ssg", kScale, issues);
  ASSERT_TRUE(scene) << scene.error().message;
  EXPECT_TRUE(issues.empty()) << formatIssue(issues.front());
  EXPECT_EQ(scene->id, "scene_test");
  EXPECT_EQ(scene->corpus, "stanford-ssg");
  ASSERT_EQ(scene->objects.size(), 3u);  // the room is not an object
  ASSERT_EQ(scene->room_polygon.size(), 4u);
  EXPECT_NEAR(kb::signedArea(scene->room_polygon), 200 * 300 * kScale * kScale, 1e-9);  // CCW, in m^2
  EXPECT_NEAR(scene->room_height_m, (135 - 3.25) * kScale, 1e-9);
}

TEST(SsgReader, PutsTheDeskOnTheFloorWithItsBoxInMetres) {
  ImportIssues issues;
  kb::Result<CorpusScene> scene =
      readSsgScene(sceneText(deskScene()), "scene_test.ssg", kScale, issues);
  ASSERT_TRUE(scene);
  const CorpusObject* desk = find(*scene, "desk");
  ASSERT_NE(desk, nullptr);
  EXPECT_EQ(desk->support, SupportKind::Floor);
  EXPECT_FALSE(desk->support_derived);
  EXPECT_EQ(desk->model_id, "deskmodel");
  EXPECT_EQ(desk->attributes, std::vector<std::string>{"office"});
  EXPECT_NEAR(desk->position_m.x, 100 * kScale, 1e-9);
  EXPECT_NEAR(desk->position_m.y, 130 * kScale, 1e-9);
  EXPECT_NEAR(desk->position_m.z, 0, 1e-9);  // measured from the floor at 3.25
  EXPECT_NEAR(desk->size_m.x, 100 * kScale, 1e-9);
  EXPECT_NEAR(desk->size_m.y, 60 * kScale, 1e-9);
  EXPECT_NEAR(desk->size_m.z, 48 * kScale, 1e-9);
  EXPECT_NEAR(desk->yaw_rad, 0, 1e-9);
  EXPECT_TRUE(desk->has_orientation);
}

TEST(SsgReader, PutsTheMonitorOnTheDeskTurnedByItsTransform) {
  ImportIssues issues;
  kb::Result<CorpusScene> scene =
      readSsgScene(sceneText(deskScene()), "scene_test.ssg", kScale, issues);
  ASSERT_TRUE(scene);
  const CorpusObject* monitor = find(*scene, "monitor");
  ASSERT_NE(monitor, nullptr);
  ASSERT_EQ(monitor->support, SupportKind::Object);
  EXPECT_EQ(scene->objects[monitor->support_parent].label, "desk");
  EXPECT_EQ(monitor->attachment, kb::Side::Bottom);
  // Front R * (0,-1,0) = (+1,0,0): the canonical -Y front turned +90 degrees.
  EXPECT_NEAR(monitor->yaw_rad, kPi / 2, 1e-9);
  EXPECT_NEAR(monitor->size_m.x, 20 * kScale, 1e-9);  // along its own X (world Y)
  EXPECT_NEAR(monitor->size_m.y, 10 * kScale, 1e-9);
  EXPECT_NEAR(monitor->size_m.z, 30 * kScale, 1e-9);
  EXPECT_NEAR(monitor->position_m.z, 48 * kScale, 1e-9);
}

TEST(SsgReader, HangsHorizonSupportedObjectsOnTheWallByTheirBack) {
  ImportIssues issues;
  kb::Result<CorpusScene> scene =
      readSsgScene(sceneText(deskScene()), "scene_test.ssg", kScale, issues);
  ASSERT_TRUE(scene);
  const CorpusObject* picture = find(*scene, "wallart");
  ASSERT_NE(picture, nullptr);
  EXPECT_EQ(picture->support, SupportKind::Wall);
  EXPECT_EQ(picture->attachment, kb::Side::Back);
}

TEST(SsgReader, MapsPairRelationsToTheProjectsWords) {
  ImportIssues issues;
  kb::Result<CorpusScene> scene =
      readSsgScene(sceneText(deskScene()), "scene_test.ssg", kScale, issues);
  ASSERT_TRUE(scene);
  auto has = [&](const std::string& relation, const std::string& a, const std::string& b) {
    return std::any_of(scene->relations.begin(), scene->relations.end(),
                       [&](const CorpusRelation& r) {
                         return r.relation == relation && scene->objects[r.a].label == a &&
                                scene->objects[r.b].label == b;
                       });
  };
  EXPECT_TRUE(has("on", "monitor", "desk"));
  EXPECT_TRUE(has("right_of", "monitor", "wallart"));  // SSG "leftside": the reference's +X
  EXPECT_TRUE(has("in_front_of", "wallart", "desk"));
  // Relations with the room are support, not object relations.
  EXPECT_EQ(scene->relations.size(), 3u);
}

TEST(SsgReader, InfersAnOfficeFromADeskWithAMonitor) {
  ImportIssues issues;
  kb::Result<CorpusScene> scene =
      readSsgScene(sceneText(deskScene()), "scene_test.ssg", kScale, issues);
  ASSERT_TRUE(scene);
  EXPECT_EQ(scene->scene_type, "office");
  EXPECT_TRUE(scene->scene_type_inferred);
}

TEST(SsgReader, ReportsAMalformedLineWithItsNumberAndSkipsOnlyThatModel) {
  std::vector<Model> models = deskScene();
  models[1].transform = "1 0 0 0 0 1 0 0 0 0 1 0 50 1OO 3.25 1";  // letter O in a number
  const std::string text = sceneText(models);
  ImportIssues issues;
  kb::Result<CorpusScene> scene = readSsgScene(text, "bad.ssg", kScale, issues);
  ASSERT_TRUE(scene) << scene.error().message;
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].file, "bad.ssg");
  EXPECT_EQ(issues[0].line, lineOf(text, "transform", lineOf(text, "newModel 1")));
  EXPECT_TRUE(issues[0].skipped);
  EXPECT_NE(issues[0].message.find("1OO"), std::string::npos) << issues[0].message;
  ASSERT_EQ(scene->objects.size(), 2u);
  EXPECT_EQ(find(*scene, "desk"), nullptr);
  // The monitor's parent is gone: its support is unknown rather than wrong.
  EXPECT_EQ(find(*scene, "monitor")->support, SupportKind::Unknown);
}

TEST(SsgReader, SkipsAModelWithANaNTransform) {
  std::vector<Model> models = deskScene();
  models[2].transform = "nan 1 0 0 -1 0 0 0 0 0 1 0 100 145 51.25 1";
  ImportIssues issues;
  kb::Result<CorpusScene> scene = readSsgScene(sceneText(models), "nan.ssg", kScale, issues);
  ASSERT_TRUE(scene);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_TRUE(issues[0].skipped);
  EXPECT_NE(issues[0].message.find("non-finite"), std::string::npos) << issues[0].message;
  EXPECT_EQ(issues[0].line, lineOf(sceneText(models), "newModel 2"));
  EXPECT_EQ(find(*scene, "monitor"), nullptr);
  EXPECT_NE(find(*scene, "desk"), nullptr);
}

TEST(SsgReader, SkipsAModelWithASingularTransform) {
  std::vector<Model> models = deskScene();
  models[2].transform = "0 0 0 0 0 0 0 0 0 0 0 0 100 145 51.25 1";
  ImportIssues issues;
  kb::Result<CorpusScene> scene = readSsgScene(sceneText(models), "flat.ssg", kScale, issues);
  ASSERT_TRUE(scene);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_NE(issues[0].message.find("degenerate transform"), std::string::npos);
  EXPECT_EQ(scene->objects.size(), 2u);
}

TEST(SsgReader, SkipsAModelWithoutItsBox) {
  std::vector<Model> models = deskScene();
  models[3].top.clear();
  ImportIssues issues;
  kb::Result<CorpusScene> scene = readSsgScene(sceneText(models), "nobox.ssg", kScale, issues);
  ASSERT_TRUE(scene);
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_NE(issues[0].message.find("bbTopPlane"), std::string::npos);
  EXPECT_EQ(find(*scene, "wallart"), nullptr);
}

TEST(SsgReader, GivesAnOrientationlessBoxToAModelLyingOnItsSide) {
  std::vector<Model> models = deskScene();
  models[2].up = "0 1 0";  // R * up is horizontal: the model lies on its side
  ImportIssues issues;
  kb::Result<CorpusScene> scene = readSsgScene(sceneText(models), "lying.ssg", kScale, issues);
  ASSERT_TRUE(scene);
  const CorpusObject* monitor = find(*scene, "monitor");
  ASSERT_NE(monitor, nullptr);
  EXPECT_FALSE(monitor->has_orientation);
  EXPECT_EQ(monitor->yaw_rad, 0);
  EXPECT_NEAR(monitor->size_m.x, 10 * kScale, 1e-9);  // world-aligned extents
  EXPECT_NEAR(monitor->size_m.y, 20 * kScale, 1e-9);
  EXPECT_EQ(monitor->support, SupportKind::Object);
}

TEST(SsgReader, ReportsMalformedNodeLinesWithoutLosingTheScene) {
  ImportIssues issues;
  kb::Result<CorpusScene> scene =
      readSsgScene(sceneText(deskScene(), "x,object,lamp,,\n11,attribute,round,,\n"), "nodes.ssg",
                   kScale, issues);
  ASSERT_TRUE(scene);
  ASSERT_EQ(issues.size(), 2u);
  EXPECT_FALSE(issues[0].skipped);
  EXPECT_GT(issues[0].line, 0);
  EXPECT_EQ(scene->objects.size(), 3u);
}

TEST(SsgReader, FailsTheSceneWhenTheHeaderIsBroken) {
  ImportIssues issues;
  kb::Result<CorpusScene> wrong_magic =
      readSsgScene("StanfordSceneDB\nmodelCount 0\n", "a.ssg", kScale, issues);
  ASSERT_FALSE(wrong_magic);
  EXPECT_NE(wrong_magic.error().message.find("a.ssg:1"), std::string::npos)
      << wrong_magic.error().message;

  kb::Result<CorpusScene> no_count =
      readSsgScene("StanfordSceneDatabase\nmodelCount many\n", "b.ssg", kScale, issues);
  ASSERT_FALSE(no_count);
  EXPECT_NE(no_count.error().message.find("b.ssg:2"), std::string::npos)
      << no_count.error().message;

  EXPECT_FALSE(readSsgScene("", "c.ssg", kScale, issues));
  EXPECT_FALSE(readSsgScene(sceneText(deskScene()), "d.ssg", 0.0, issues));
}

TEST(SsgReader, FailsForAMissingFileNamingIt) {
  ImportIssues issues;
  kb::Result<CorpusScene> scene = readSsgFile("/nonexistent/scene.ssg", kScale, issues);
  ASSERT_FALSE(scene);
  EXPECT_NE(scene.error().message.find("/nonexistent/scene.ssg"), std::string::npos);
}

using kbtest::TempDir;

TEST(SsgUnitScale, IsTheRatioOfRealToMeasuredDeskTops) {
  TempDir dir;
  std::vector<std::string> paths;
  for (int i = 0; i < 5; ++i) {
    std::vector<Model> models = deskScene();
    const double top = 3.25 + 48 + i;  // desk tops 48..52 units above the floor: median 50
    models[1].top = "50 100 " + std::to_string(top) + " 150 100 " + std::to_string(top) +
                    " 150 160 " + std::to_string(top) + " 50 160 " + std::to_string(top);
    const fs::path file = dir.path() / ("scene" + std::to_string(i) + ".ssg");
    std::ofstream(file) << sceneText(models);
    paths.push_back(file);
  }
  const SsgScaleEstimate estimate = estimateSsgUnitScaleDetailed(paths);
  EXPECT_EQ(estimate.files_read, 5);
  EXPECT_NEAR(estimate.metres_per_unit, 0.75 / 50, 1e-9);
  ASSERT_FALSE(estimate.references.empty());
  EXPECT_EQ(estimate.references[0].what, "desk");
  EXPECT_EQ(estimate.references[0].count, 5);
  EXPECT_NEAR(estimateSsgUnitScale(paths), 0.75 / 50, 1e-9);
}

TEST(SsgUnitScale, IsNaNWithoutEnoughReferenceFurniture) {
  TempDir dir;
  const fs::path file = dir.path() / "one.ssg";
  std::ofstream(file) << sceneText(deskScene());
  EXPECT_TRUE(std::isnan(estimateSsgUnitScale({file.string()})));
  EXPECT_TRUE(std::isnan(estimateSsgUnitScale({})));
}

// ---- The real corpus -------------------------------------------------------------------

std::vector<std::string> corpusFiles() {
  const fs::path folder = fs::path(SCENESEER_SHARED_DIR) / "corpora" / "stanford-ssg";
  std::vector<std::string> paths;
  if (!fs::is_directory(folder)) return paths;
  for (const auto& entry : fs::directory_iterator(folder)) {
    if (entry.path().extension() == ".ssg") paths.push_back(entry.path());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

TEST(SsgCorpus, ReadsEveryScene) {
  const std::vector<std::string> paths = corpusFiles();
  if (paths.empty())
    GTEST_SKIP() << "SKIPPED: " << SCENESEER_SHARED_DIR << "/corpora/stanford-ssg is absent";
  const double scale = estimateSsgUnitScale(paths);
  ImportIssues issues;
  int objects = 0, on_objects = 0, on_walls = 0, with_polygon = 0, relations = 0;
  for (const std::string& path : paths) {
    kb::Result<CorpusScene> scene = readSsgFile(path, scale, issues);
    ASSERT_TRUE(scene) << scene.error().message;
    objects += static_cast<int>(scene->objects.size());
    with_polygon += scene->room_polygon.size() == 4;
    relations += static_cast<int>(scene->relations.size());
    for (const CorpusObject& o : scene->objects) {
      on_objects += o.support == SupportKind::Object;
      on_walls += o.support == SupportKind::Wall;
      if (o.support == SupportKind::Object) {
        ASSERT_GE(o.support_parent, 0);
        ASSERT_LT(o.support_parent, static_cast<int>(scene->objects.size()));
      }
    }
  }
  // README: 3,594 nodes of which 133 rooms. 13 models have no bbTopPlane and 3 a singular
  // transform; they are skipped with an issue each.
  EXPECT_EQ(paths.size(), 133u);
  EXPECT_EQ(objects, 3594 - 133 - 16);
  EXPECT_EQ(
      std::count_if(issues.begin(), issues.end(), [](const ImportIssue& i) { return i.skipped; }),
      16);
  EXPECT_EQ(with_polygon, 133);
  EXPECT_GT(on_objects, 2400);
  EXPECT_EQ(on_walls, 284);  // horizonsupport to the room
  EXPECT_GT(relations, 10000);
}

TEST(SsgCorpus, EstimatesAboutOneAndThreeQuarterCentimetresPerUnit) {
  const std::vector<std::string> paths = corpusFiles();
  if (paths.empty())
    GTEST_SKIP() << "SKIPPED: " << SCENESEER_SHARED_DIR << "/corpora/stanford-ssg is absent";
  const SsgScaleEstimate estimate = estimateSsgUnitScaleDetailed(paths);
  EXPECT_EQ(estimate.files_read, 133);
  EXPECT_GT(estimate.metres_per_unit, 0.015);
  EXPECT_LT(estimate.metres_per_unit, 0.020);
  ASSERT_EQ(estimate.references.size(), 3u);
  EXPECT_EQ(estimate.references[0].count, 60);  // README: "median over 60 desks"
}

}  // namespace
}  // namespace kbuild
