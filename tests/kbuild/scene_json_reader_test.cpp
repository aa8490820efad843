// Tests of the scene JSON reader (kbuild/scene_json_reader.h), kb's scene codec under
// ReadPolicy::Lenient seen as a corpus: a good scene in the corpus model (support indices,
// lines), unknown fields mined with a warning (kbuild's policy), renumbering after skipped
// objects, the folder reader, and the embedded default corpus in data/scenes/ checked for the
// properties the miners rely on (enough scenes of each type, everything inside its room and
// resting on its support, no overlaps). The codec's own cases are in tests/kb/scene_json_test.cpp.
#include "kbuild/scene_json_reader.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "kb/polygon.h"
#include "kb/scene_text.h"

namespace kbuild {
namespace {

using kbtest::kDesk;
using kbtest::sceneWith;

bool anyIssueContains(const ImportIssues& issues, const std::string& text) {
  return std::any_of(issues.begin(), issues.end(), [&](const ImportIssue& issue) {
    return formatIssue(issue).find(text) != std::string::npos;
  });
}

std::string allIssues(const ImportIssues& issues) {
  std::string text;
  for (const ImportIssue& issue : issues) text += formatIssue(issue) + "\n";
  return text;
}

/// Reads one scene that must fail as a whole; returns the error message.
std::string sceneError(const std::string& text) {
  ImportIssues issues;
  kb::Result<CorpusScene> scene = readSceneJson(text, "bad.json", issues);
  EXPECT_FALSE(scene.ok());
  return scene.ok() ? std::string() : scene.error().message;
}

TEST(SceneJsonReader, ReadsEveryFieldOfAGoodScene) {
  const std::string text = sceneWith(
      R"({"id": "monitor-1", "category": "monitor", "label": "screen", "model_id": "proc:monitor",
  "attributes": ["black"], "position_m": [2, 2.8, 0.75], "yaw_rad": 0.5, "size_m": [0.6, 0.2, 0.45],
  "support": {"parent": "desk-1", "surface": 0}},
)" + std::string(kDesk) +
          R"(,
{"id": "painting-1", "category": "painting", "position_m": [2, 2.98, 1.4], "yaw_rad": 0,
  "size_m": [0.8, 0.04, 0.6], "has_front": true, "support": {"parent": "wall", "wall": 2}},
{"id": "pendant-lamp-1", "category": "pendant lamp", "position_m": [2, 1.5, 1.9], "yaw_rad": 0,
  "size_m": [0.4, 0.4, 0.6], "has_front": false, "support": {"parent": "ceiling"}},
{"id": "mug-1", "category": "mug", "position_m": [2.5, 2.5, 0.75], "yaw_rad": 0,
  "size_m": [0.1, 0.08, 0.1], "support": {"parent": "desk-1", "surface": null, "attachment": "bottom"}})",
      R"( "camera": {"position": [0.5, 0.5, 1.6], "target": [2, 2, 0.8], "up": [0, 0, 1], "fov_deg": 60},
 "provenance": {"text": "a desk with a monitor", "kb": "default.kb", "seed": 7, "condition": "full"},
 "warnings": ["none"],)");
  ImportIssues issues;
  kb::Result<CorpusScene> scene = readSceneJson(text, "scenes/test.json", issues);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_TRUE(issues.empty()) << allIssues(issues);

  EXPECT_EQ(scene->id, "test-scene");
  EXPECT_EQ(scene->source_path, "scenes/test.json");
  EXPECT_EQ(scene->corpus, "scene-json");
  EXPECT_EQ(scene->scene_type, "office");
  EXPECT_FALSE(scene->scene_type_inferred);
  EXPECT_EQ(scene->room_name, "study");
  ASSERT_EQ(scene->room_polygon.size(), 4u);
  EXPECT_DOUBLE_EQ(scene->room_polygon[1].x, 4);
  EXPECT_DOUBLE_EQ(scene->room_height_m, 2.5);
  ASSERT_EQ(scene->objects.size(), 5u);

  const CorpusObject& monitor = scene->objects[0];
  EXPECT_EQ(monitor.label, "screen");
  EXPECT_EQ(monitor.category, "monitor");
  EXPECT_EQ(monitor.model_id, "proc:monitor");
  EXPECT_EQ(monitor.attributes, std::vector<std::string>{"black"});
  EXPECT_DOUBLE_EQ(monitor.position_m.y, 2.8);
  EXPECT_DOUBLE_EQ(monitor.position_m.z, 0.75);
  EXPECT_DOUBLE_EQ(monitor.yaw_rad, 0.5);
  EXPECT_DOUBLE_EQ(monitor.size_m.z, 0.45);
  EXPECT_EQ(monitor.support, SupportKind::Object);
  EXPECT_EQ(monitor.support_parent, 1);  // the desk comes after it in the file
  EXPECT_EQ(monitor.attachment, kb::Side::Bottom);
  EXPECT_FALSE(monitor.support_derived);
  EXPECT_TRUE(monitor.has_orientation);
  EXPECT_EQ(monitor.line, 6);  // the camera, provenance and warnings take two lines

  const CorpusObject& desk = scene->objects[1];
  EXPECT_EQ(desk.label, "desk");  // the label defaults to the category
  EXPECT_EQ(desk.support, SupportKind::Floor);
  EXPECT_EQ(desk.support_parent, -1);
  EXPECT_EQ(desk.line, 9);
  EXPECT_EQ(scene->objects[2].support, SupportKind::Wall);
  EXPECT_EQ(scene->objects[2].attachment, kb::Side::Back);  // default for walls
  EXPECT_EQ(scene->objects[3].support, SupportKind::Ceiling);
  EXPECT_EQ(scene->objects[3].attachment, kb::Side::Top);  // default for the ceiling
  EXPECT_FALSE(scene->objects[3].has_orientation);
  EXPECT_EQ(scene->objects[4].support_parent, 1);
}

TEST(SceneJsonReader, ReadsLenientlyMiningAnObjectWithAnUnknownField) {
  // kbuild's policy (docs/scene_format.md): the field is ignored with a warning naming the file,
  // the line, the object and the field, and the object is mined.
  const std::string text = sceneWith(
      R"({"id": "c", "category": "chair", "colour": "red", "position_m": [1, 1, 0], "yaw_rad": 0,
  "size_m": [0.5, 0.5, 0.9], "support": {"parent": "floor"}})");
  ImportIssues issues;
  kb::Result<CorpusScene> scene = readSceneJson(text, "scene.json", issues);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->objects.size(), 1u);
  ASSERT_EQ(issues.size(), 1u) << allIssues(issues);
  EXPECT_EQ(formatIssue(issues[0]), "scene.json:4: objects[0] \"c\": unknown field 'colour' ignored");
  EXPECT_FALSE(issues[0].skipped);
}

TEST(SceneJsonReader, RenumbersSupportParentsOverTheKeptObjects) {
  const std::string text =
      sceneWith(R"({"id": "table-1", "category": "table", "position_m": [1, 1, 0],
  "yaw_rad": 0, "size_m": [1, 0, 0.7], "support": {"parent": "floor"}},
)" + std::string(kDesk) +
                R"(,
{"id": "mug-1", "category": "mug", "position_m": [2, 2.6, 0.75], "yaw_rad": 0,
  "size_m": [0.1, 0.1, 0.1], "support": {"parent": "desk-1", "surface": 0}})");
  ImportIssues issues;
  kb::Result<CorpusScene> scene = readSceneJson(text, "scene.json", issues);
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  ASSERT_EQ(scene->objects.size(), 2u) << allIssues(issues);
  EXPECT_EQ(scene->objects[0].category, "desk");
  EXPECT_EQ(scene->objects[1].support_parent, 0);  // objects[1] of the file, now the first
  ASSERT_EQ(issues.size(), 1u) << allIssues(issues);
  EXPECT_EQ(issues[0].file, "scene.json");
  EXPECT_EQ(issues[0].line, 4);  // the line the table starts on
  EXPECT_TRUE(issues[0].skipped);
  EXPECT_TRUE(anyIssueContains(issues, "scene.json:4: objects[0] \"table-1\": field 'size_m' must be > 0"));
}

TEST(SceneJsonReader, FailsASceneWithNoUsableObject) {
  EXPECT_NE(sceneError(sceneWith("")).find("field 'objects' is empty"), std::string::npos);
  EXPECT_NE(sceneError(sceneWith(R"({"id": "x"})")).find("none of its 1 objects is usable"),
            std::string::npos);
}

/// A fresh, empty folder under the system's temporary folder, removed at the end.
class TempFolder {
 public:
  explicit TempFolder(const std::string& name)
      : path_(std::filesystem::temp_directory_path() / (name + "-" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempFolder() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(path_ / name, std::ios::binary) << text;
  }

 private:
  std::filesystem::path path_;
};

TEST(SceneJsonFolder, ReadsJsonFilesInNameOrderAndReportsBadOnes) {
  const TempFolder folder("scene-json-folder-test");
  std::string second = sceneWith(kDesk);
  second.replace(second.find("test-scene"), 10, "second");
  folder.write("b.json", second);
  folder.write("a.JSON", sceneWith(kDesk));
  folder.write("c.json", "{\"format\": \"sceneseer-scene\", \"version\": 3}");
  folder.write("d.json", sceneWith(kDesk));  // the same id as a.JSON
  folder.write("notes.txt", "not a scene");
  std::filesystem::create_directories(folder.path() / "sub.json");

  ImportIssues issues;
  kb::Result<std::vector<CorpusScene>> scenes = readSceneJsonFolder(folder.path().string(), issues);
  ASSERT_TRUE(scenes.ok()) << scenes.error().message;
  ASSERT_EQ(scenes->size(), 3u) << allIssues(issues);
  EXPECT_EQ((*scenes)[0].id, "test-scene");
  EXPECT_EQ((*scenes)[1].id, "second");
  EXPECT_EQ((*scenes)[2].id, "d/test-scene");
  EXPECT_EQ((*scenes)[2].source_path, (folder.path() / "d.json").string());
  ASSERT_EQ(issues.size(), 2u) << allIssues(issues);
  EXPECT_EQ(issues[0].file, (folder.path() / "c.json").string());
  EXPECT_TRUE(issues[0].skipped);
  EXPECT_NE(issues[0].message.find("field 'version' is 3"), std::string::npos);
  EXPECT_FALSE(issues[1].skipped);
  EXPECT_NE(issues[1].message.find("read as \"d/test-scene\""), std::string::npos);
}

TEST(SceneJsonFolder, FailsOnAMissingFolder) {
  ImportIssues issues;
  kb::Result<std::vector<CorpusScene>> scenes = readSceneJsonFolder("/nonexistent/scenes", issues);
  ASSERT_FALSE(scenes.ok());
  EXPECT_NE(scenes.error().message.find("'/nonexistent/scenes' is not a folder"),
            std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// The embedded default corpus.

struct Footprint {
  kb::Vec2 corner[4];
};

Footprint footprintOf(const CorpusObject& object, double shrink = 0) {
  const double c = std::cos(object.yaw_rad), s = std::sin(object.yaw_rad);
  const double hx = std::max(0.0, object.size_m.x / 2 - shrink);
  const double hy = std::max(0.0, object.size_m.y / 2 - shrink);
  Footprint f;
  const double sx[4] = {-1, 1, 1, -1}, sy[4] = {-1, -1, 1, 1};
  for (int i = 0; i < 4; ++i) {
    const double lx = sx[i] * hx, ly = sy[i] * hy;
    f.corner[i] = {object.position_m.x + c * lx - s * ly, object.position_m.y + s * lx + c * ly};
  }
  return f;
}

/// Separating-axis test of two convex quadrilaterals; touching counts as apart.
bool overlaps(const Footprint& a, const Footprint& b) {
  for (const Footprint* f : {&a, &b}) {
    for (int i = 0; i < 4; ++i) {
      const kb::Vec2 p = f->corner[i], q = f->corner[(i + 1) % 4];
      const kb::Vec2 axis{-(q.y - p.y), q.x - p.x};
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (int k = 0; k < 4; ++k) {
        const double pa = a.corner[k].x * axis.x + a.corner[k].y * axis.y;
        const double pb = b.corner[k].x * axis.x + b.corner[k].y * axis.y;
        amin = std::min(amin, pa), amax = std::max(amax, pa);
        bmin = std::min(bmin, pb), bmax = std::max(bmax, pb);
      }
      if (amax <= bmin || bmax <= amin) return false;
    }
  }
  return true;
}

bool strictlyInside(kb::Vec2 p, const Footprint& f) {
  for (int i = 0; i < 4; ++i) {
    const kb::Vec2 a = f.corner[i], b = f.corner[(i + 1) % 4];
    if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) <= 0) return false;
  }
  return true;
}

bool isAncestor(const CorpusScene& scene, int ancestor, int object) {
  for (int at = scene.objects[object].support_parent; at >= 0;
       at = scene.objects[at].support_parent) {
    if (at == ancestor) return true;
    if (scene.objects[at].support != SupportKind::Object) break;
  }
  return false;
}

std::string describe(const CorpusScene& scene, int index) {
  const CorpusObject& o = scene.objects[index];
  return scene.id + " " + o.category + " (line " + std::to_string(o.line) + ")";
}

class DefaultSceneCorpus : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    issues_ = new ImportIssues;
    kb::Result<std::vector<CorpusScene>> scenes =
        readSceneJsonFolder(std::string(SCENESEER_DATA_DIR) + "/scenes", *issues_);
    scenes_ = new std::vector<CorpusScene>(scenes.ok() ? std::move(scenes).value()
                                                       : std::vector<CorpusScene>{});
    error_ = scenes.ok() ? "" : scenes.error().message;
  }
  static void TearDownTestSuite() {
    delete scenes_;
    delete issues_;
  }
  static std::vector<CorpusScene>* scenes_;
  static ImportIssues* issues_;
  static std::string error_;
};
std::vector<CorpusScene>* DefaultSceneCorpus::scenes_ = nullptr;
ImportIssues* DefaultSceneCorpus::issues_ = nullptr;
std::string DefaultSceneCorpus::error_;

TEST_F(DefaultSceneCorpus, ReadsWithoutIssuesAndCoversSixSceneTypes) {
  ASSERT_TRUE(error_.empty()) << error_;
  EXPECT_TRUE(issues_->empty()) << allIssues(*issues_);
  EXPECT_GE(scenes_->size(), 48u);
  std::map<std::string, int> per_type;
  for (const CorpusScene& scene : *scenes_) ++per_type[scene.scene_type];
  for (const char* type :
       {"office", "dining room", "living room", "bedroom", "kitchen", "bathroom"}) {
    EXPECT_GE(per_type[type], 8) << type;
  }
  EXPECT_EQ(per_type.size(), 6u);
}

TEST_F(DefaultSceneCorpus, EveryObjectIsInsideItsRoom) {
  for (const CorpusScene& scene : *scenes_) {
    ASSERT_GE(scene.room_polygon.size(), 3u) << scene.id;
    for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
      const CorpusObject& o = scene.objects[i];
      const Footprint f = footprintOf(o);
      for (const kb::Vec2& corner : f.corner) {
        EXPECT_TRUE(kb::contains(scene.room_polygon, corner, 0.01))
            << describe(scene, i) << " corner (" << corner.x << ", " << corner.y << ")";
      }
      for (const kb::Vec2& vertex : scene.room_polygon) {
        EXPECT_FALSE(strictlyInside(vertex, footprintOf(o, 0.01))) << describe(scene, i);
      }
      EXPECT_GE(o.position_m.z, -0.01) << describe(scene, i);
      EXPECT_LE(o.position_m.z + o.size_m.z, scene.room_height_m + 0.01) << describe(scene, i);
    }
  }
}

TEST_F(DefaultSceneCorpus, EveryObjectRestsOnItsSupport) {
  for (const CorpusScene& scene : *scenes_) {
    for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i) {
      const CorpusObject& o = scene.objects[i];
      const double bottom = o.position_m.z, top = bottom + o.size_m.z;
      switch (o.support) {
        case SupportKind::Floor:
          EXPECT_NEAR(bottom, 0, 0.01) << describe(scene, i);
          break;
        case SupportKind::Ceiling:
          EXPECT_NEAR(top, scene.room_height_m, 0.01) << describe(scene, i);
          break;
        case SupportKind::Wall: {
          EXPECT_EQ(o.attachment, kb::Side::Back) << describe(scene, i);
          EXPECT_GT(bottom, 0.1) << describe(scene, i);
          // The back face's centre lies on a wall and the back is parallel to it.
          const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
          const kb::Vec2 back{o.position_m.x - s * o.size_m.y / 2,
                              o.position_m.y + c * o.size_m.y / 2};
          bool on_wall = false;
          const kb::Polygon2& room = scene.room_polygon;
          for (size_t e = 0; e < room.size(); ++e) {
            const kb::Vec2 a = room[e], b = room[(e + 1) % room.size()];
            const double wall_angle = std::atan2(b.y - a.y, b.x - a.x);
            const double parallel = std::abs(std::sin(wall_angle - o.yaw_rad));
            on_wall = on_wall || (kb::pointSegmentDistance(back, a, b) <= 0.01 && parallel < 0.02);
          }
          EXPECT_TRUE(on_wall) << describe(scene, i);
          break;
        }
        case SupportKind::Object: {
          ASSERT_GE(o.support_parent, 0) << describe(scene, i);
          const CorpusObject& p = scene.objects[o.support_parent];
          const double parent_bottom = p.position_m.z, parent_top = parent_bottom + p.size_m.z;
          const bool on_top = std::abs(bottom - parent_top) <= 0.01;
          const bool on_shelf = bottom > parent_bottom + 0.01 && bottom < parent_top - 0.05 &&
                                top <= parent_top + 0.01;
          EXPECT_TRUE(on_top || on_shelf)
              << describe(scene, i) << " bottom " << bottom << " on " << p.category << " ["
              << parent_bottom << ", " << parent_top << "]";
          // Wholly over the parent's footprint.
          const Footprint parent = footprintOf(p, -0.005);
          for (const kb::Vec2& corner : footprintOf(o).corner) {
            EXPECT_TRUE(kb::contains(
                {parent.corner[0], parent.corner[1], parent.corner[2], parent.corner[3]}, corner,
                0.0))
                << describe(scene, i) << " overhangs " << p.category;
          }
          break;
        }
        case SupportKind::Unknown:
          ADD_FAILURE() << describe(scene, i) << " has no support";
          break;
      }
    }
  }
}

TEST_F(DefaultSceneCorpus, NoTwoObjectsOverlapExceptAChildInItsParent) {
  for (const CorpusScene& scene : *scenes_) {
    const int n = static_cast<int>(scene.objects.size());
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        const CorpusObject& a = scene.objects[i];
        const CorpusObject& b = scene.objects[j];
        if (isAncestor(scene, i, j) || isAncestor(scene, j, i)) continue;
        const bool same_level = a.support == b.support && a.support_parent == b.support_parent &&
                                a.support != SupportKind::Wall &&
                                std::abs(a.position_m.z - b.position_m.z) < 0.01;
        const bool footprints = overlaps(footprintOf(a, 0.005), footprintOf(b, 0.005));
        if (same_level) {
          EXPECT_FALSE(footprints) << describe(scene, i) << " and " << describe(scene, j)
                                   << " overlap on one support level";
        }
        const bool heights = a.position_m.z + a.size_m.z > b.position_m.z + 0.01 &&
                             b.position_m.z + b.size_m.z > a.position_m.z + 0.01;
        EXPECT_FALSE(footprints && heights)
            << describe(scene, i) << " and " << describe(scene, j) << " collide";
      }
    }
  }
}

TEST_F(DefaultSceneCorpus, SupportSurfaceIndicesAreConsistentHeights) {
  // The reader does not keep the surface index, so read it from the files: objects on the
  // same surface of one parent rest at one height, and higher indices are higher.
  for (const CorpusScene& scene : *scenes_) {
    std::ifstream in(scene.source_path);
    std::stringstream text;
    text << in.rdbuf();
    const nlohmann::json root = nlohmann::json::parse(text.str());
    std::map<std::string, std::map<int, double>> heights;  // parent -> surface -> bottom
    for (const nlohmann::json& o : root["objects"]) {
      const nlohmann::json& support = o["support"];
      const std::string parent = support["parent"];
      if (parent == "floor" || parent == "wall" || parent == "ceiling") {
        EXPECT_TRUE(!support.contains("surface") || support["surface"].is_null()) << scene.id;
        continue;
      }
      ASSERT_TRUE(support.contains("surface") && support["surface"].is_number_integer())
          << scene.id << " " << o["id"];
      const int surface = support["surface"];
      const double bottom = o["position_m"][2];
      const auto [it, inserted] = heights[parent].emplace(surface, bottom);
      EXPECT_NEAR(it->second, bottom, 0.01) << scene.id << " " << o["id"] << " surface " << surface;
    }
    for (const auto& [parent, surfaces] : heights) {
      double previous = -1;
      for (const auto& [surface, bottom] : surfaces) {
        EXPECT_GT(bottom, previous) << scene.id << " " << parent << " surface " << surface;
        previous = bottom;
      }
    }
  }
}

}  // namespace
}  // namespace kbuild
