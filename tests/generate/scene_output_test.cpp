// Scene JSON writing and reading, atomic writes and the whole-scene GLB.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <filesystem>
#include <fstream>

#include "generate/model_fixture.h"
#include "generate/scene_glb.h"
#include "generate/scene_json.h"

namespace generate {
namespace {

Scene studyScene() {
  Scene s;
  s.id = "study";
  s.scene_type = "office";
  s.room.name = "study";
  s.room.polygon = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  s.room.height_m = 2.6;
  SceneObject desk;
  desk.id = "desk-1";
  desk.category = "desk";
  desk.attributes = {"wood"};
  desk.position_m = {2, 2.64, 0};
  desk.size_m = {1.4, 0.7, 0.75};
  s.objects.push_back(desk);
  SceneObject lamp;
  lamp.id = "lamp-1";
  lamp.category = "desk lamp";
  lamp.label = "lamp";
  lamp.model_id = "proc:lamp";
  lamp.position_m = {1.6, 2.8, 0.75};
  lamp.yaw_rad = 0.123456789;
  lamp.size_m = {0.2, 0.2, 0.4};
  lamp.has_front = false;
  lamp.support_parent = "desk-1";
  lamp.support_surface = 0;
  s.objects.push_back(lamp);
  SceneObject picture;
  picture.id = "painting-1";
  picture.category = "painting";
  picture.position_m = {0.02, 1.5, 1.2};
  picture.yaw_rad = 1.5708;
  picture.size_m = {0.8, 0.04, 0.6};
  picture.support_parent = "wall";
  picture.attachment = kb::Side::Back;
  picture.wall_index = 3;
  s.objects.push_back(picture);
  s.camera = Camera{{0.3, 0.3, 1.6}, {2, 1.5, 0.8}, {0, 0, 1}, 60};
  s.provenance.text = "There is a desk with a lamp.";
  s.provenance.seed = 7;
  s.provenance.condition = "full";
  s.warnings = {"nothing could be placed on the lamp"};
  return s;
}

TEST(SceneJson, RoundTripKeepsEveryField) {
  const Scene s = studyScene();
  const std::string text = sceneToJson(s);
  kb::Result<Scene> back = sceneFromJson(text, "study.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->id, "study");
  EXPECT_EQ(back->scene_type, "office");
  EXPECT_EQ(back->room.name, "study");
  ASSERT_EQ(back->room.polygon.size(), 4u);
  ASSERT_EQ(back->objects.size(), 3u);
  const SceneObject& lamp = back->objects[1];
  EXPECT_EQ(lamp.label, "lamp");
  EXPECT_EQ(lamp.model_id, "proc:lamp");
  EXPECT_FALSE(lamp.has_front);
  EXPECT_EQ(lamp.support_parent, "desk-1");
  EXPECT_EQ(lamp.support_surface, 0);
  EXPECT_NEAR(lamp.yaw_rad, 0.1235, 1e-9);  // rounded to 1e-4
  const SceneObject& picture = back->objects[2];
  EXPECT_EQ(picture.wall_index, 3);
  EXPECT_EQ(picture.attachment, kb::Side::Back);
  ASSERT_TRUE(back->camera.has_value());
  EXPECT_DOUBLE_EQ(back->camera->position.z, 1.6);
  EXPECT_EQ(back->provenance.seed, 7);
  EXPECT_EQ(back->warnings.size(), 1u);
  EXPECT_EQ(sceneToJson(*back), text);  // stable: writing again gives the same bytes
}

TEST(SceneJson, WritesKeysInSchemaOrderAndVectorsOnOneLine) {
  const std::string text = sceneToJson(studyScene());
  EXPECT_LT(text.find("\"format\""), text.find("\"version\""));
  EXPECT_LT(text.find("\"room\""), text.find("\"objects\""));
  EXPECT_NE(text.find("\"position_m\": [2, 2.64, 0]"), std::string::npos) << text;
  EXPECT_EQ(text.find("\"has_front\": true"), std::string::npos);  // defaults left out
}

TEST(SceneJson, RejectsMalformedJsonWithLineAndColumn) {
  kb::Result<Scene> r = sceneFromJson("{\n  \"format\": \"sceneseer-scene\",\n  oops\n}", "a.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("a.json:3:"), std::string::npos) << r.error().message;
}

TEST(SceneJson, RejectsAnotherVersion) {
  std::string text = sceneToJson(studyScene());
  text.replace(text.find("\"version\": 1"), 12, "\"version\": 2");
  kb::Result<Scene> r = sceneFromJson(text, "a.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("version"), std::string::npos);
}

TEST(SceneJson, RejectsUnknownFieldNamingObjectAndField) {
  std::string text = sceneToJson(studyScene());
  text.replace(text.find("\"category\": \"desk\""), 18, "\"category\": \"desk\", \"colour\": 1");
  kb::Result<Scene> r = sceneFromJson(text, "a.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("objects[0] \"desk-1\""), std::string::npos)
      << r.error().message;
  EXPECT_NE(r.error().message.find("colour"), std::string::npos);
}

TEST(SceneJson, RejectsNonPositiveSizeMissingParentAndCycles) {
  Scene s = studyScene();
  s.objects[0].size_m.z = 0;
  EXPECT_FALSE(sceneFromJson(sceneToJson(s), "a.json").ok());
  s = studyScene();
  s.objects[1].support_parent = "table-9";
  kb::Result<Scene> missing = sceneFromJson(sceneToJson(s), "a.json");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("table-9"), std::string::npos);
  s = studyScene();
  s.objects[0].support_parent = "lamp-1";
  kb::Result<Scene> cycle = sceneFromJson(sceneToJson(s), "a.json");
  ASSERT_FALSE(cycle.ok());
  EXPECT_NE(cycle.error().message.find("cycle"), std::string::npos);
}

TEST(SceneJson, RejectsDuplicateAndReservedIds) {
  Scene s = studyScene();
  s.objects[1].id = "desk-1";
  s.objects[1].support_parent = "floor";
  EXPECT_FALSE(sceneFromJson(sceneToJson(s), "a.json").ok());
  s = studyScene();
  s.objects[0].id = "floor";
  s.objects[1].support_parent = "floor";
  EXPECT_FALSE(sceneFromJson(sceneToJson(s), "a.json").ok());
}

TEST(SceneJson, ReversesClockwisePolygonAndRemapsWalls) {
  Scene s = studyScene();
  s.room.polygon = {{0, 3}, {4, 3}, {4, 0}, {0, 0}};  // clockwise; edge 2 is (4,0)-(0,0)
  s.objects[2].wall_index = 2;
  std::vector<std::string> notes;
  kb::Result<Scene> r = sceneFromJson(sceneToJson(s), "a.json", &notes);
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(notes.size(), 1u);
  const kb::Polygon2& p = r->room.polygon;
  const int e = r->objects[2].wall_index;
  const kb::Vec2 a = p[static_cast<size_t>(e)], b = p[(static_cast<size_t>(e) + 1) % 4];
  // Same wall, now running (0,0) -> (4,0).
  EXPECT_DOUBLE_EQ(a.x, 0);
  EXPECT_DOUBLE_EQ(a.y, 0);
  EXPECT_DOUBLE_EQ(b.x, 4);
  EXPECT_DOUBLE_EQ(b.y, 0);
}

TEST(SceneJson, RejectsSelfCrossingPolygon) {
  Scene s = studyScene();
  s.room.polygon = {{0, 0}, {4, 0}, {0, 3}, {3, 3.5}};
  kb::Result<Scene> r = sceneFromJson(sceneToJson(s), "a.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("crosses"), std::string::npos);
}

TEST(SceneJson, DropsMalformedCameraWithNote) {
  std::string text = sceneToJson(studyScene());
  text.replace(text.find("\"fov_deg\": 60"), 13, "\"fov_deg\": 0");
  std::vector<std::string> notes;
  kb::Result<Scene> r = sceneFromJson(text, "a.json", &notes);
  ASSERT_TRUE(r.ok());
  EXPECT_FALSE(r->camera.has_value());
  EXPECT_EQ(notes.size(), 1u);
}

TEST(AtomicFile, ReplacesTargetAndLeavesNoTemporary) {
  kbtest::TempDir dir;
  const std::string path = (dir.path() / "scene.json").string();
  ASSERT_TRUE(writeFileAtomically(path, "old").ok());
  ASSERT_TRUE(writeFileAtomically(path, "new").ok());
  std::ifstream in(path);
  std::string content;
  in >> content;
  EXPECT_EQ(content, "new");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()), {}), 1);
  EXPECT_FALSE(writeFileAtomically((dir.path() / "missing" / "x").string(), "x").ok());
}

Scene diningScene() {
  Scene s;
  s.id = "dining";
  s.room.polygon = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  SceneObject table;
  table.id = "table-1";
  table.category = "dining table";
  table.model_id = gentest::kTable;
  table.position_m = {2, 1.5, 0};
  table.size_m = {1.2, 0.8, 0.75};
  s.objects.push_back(table);
  for (int i = 0; i < 2; ++i) {
    SceneObject chair;
    chair.id = "chair-" + std::to_string(i + 1);
    chair.category = "chair";
    chair.model_id = gentest::kChair;
    chair.position_m = {2, i == 0 ? 0.8 : 2.2, 0};
    chair.yaw_rad = i == 0 ? M_PI : 0;
    chair.size_m = {0.5, 0.5, 0.9};
    s.objects.push_back(chair);
  }
  SceneObject box;
  box.id = "vase-1";
  box.category = "vase";  // no model: a stand-in box
  box.position_m = {2, 1.5, 0.75};
  box.size_m = {0.1, 0.1, 0.3};
  box.support_parent = "table-1";
  s.objects.push_back(box);
  return s;
}

TEST(SceneGlb, ReadsBackWithOneNodePerObjectPlusFloorAndWalls) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  const Scene s = diningScene();
  const std::string path = (fixture.dir.path() / "scene.glb").string();
  ASSERT_TRUE(writeSceneGlb(s, *fixture.kb, path).ok());

  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadBinaryFromFile(&model, &err, &warn, path)) << err;
  ASSERT_EQ(model.nodes.size(), s.objects.size() + 1 + 4);
  EXPECT_EQ(model.scenes[0].nodes.size(), model.nodes.size());
  EXPECT_EQ(model.nodes[0].name, "table-1");
  EXPECT_EQ(model.nodes[4].name, "floor");
  EXPECT_EQ(model.nodes[5].name, "wall-0");
  // The two chairs share one mesh; +Y up: the chair at scene (2, 2.2, 0) is at glTF (2, 0, -2.2).
  EXPECT_EQ(model.nodes[1].mesh, model.nodes[2].mesh);
  ASSERT_EQ(model.nodes[2].translation.size(), 3u);
  EXPECT_NEAR(model.nodes[2].translation[0], 2, 1e-9);
  EXPECT_NEAR(model.nodes[2].translation[1], 0, 1e-9);
  EXPECT_NEAR(model.nodes[2].translation[2], -2.2, 1e-9);
  // The chair facing +Y (yaw pi) is turned half way about +Y.
  EXPECT_NEAR(std::abs(model.nodes[1].rotation[1]), 1, 1e-9);
  // Mesh positions have their bottom at y = 0 and the model's own height.
  const tinygltf::Accessor& position = model.accessors[static_cast<size_t>(
      model.meshes[static_cast<size_t>(model.nodes[0].mesh)].primitives[0].attributes.at(
          "POSITION"))];
  EXPECT_NEAR(position.minValues[1], 0, 1e-6);
  EXPECT_NEAR(position.maxValues[1], 0.75, 1e-6);
}

TEST(SceneGlb, DrawsUnknownModelAsBoxWithWarning) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  Scene s = diningScene();
  s.objects[0].model_id = "test:nothing";
  std::vector<std::string> warnings;
  GlbOptions options;
  options.warnings = &warnings;
  kb::Result<std::string> bytes = sceneGlbBytes(s, fixture.kb.get(), options);
  ASSERT_TRUE(bytes.ok());
  EXPECT_EQ(bytes->substr(0, 4), "glTF");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("table-1"), std::string::npos);
}

}  // namespace
}  // namespace generate
