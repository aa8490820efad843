// generate's scene files (Strict reading; the codec's cases are tests/kb/scene_json_test.cpp),
// atomic writes and the whole-scene GLB.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "generate/model_fixture.h"
#include "generate/render_preview.h"
#include "generate/scene_glb.h"
#include "generate/scene_json.h"
#include "kb/gltf.h"

namespace generate {
namespace {

/// A room with a desk: the smallest scene generate writes.
Scene deskScene() {
  Scene s;
  s.id = "study";
  s.scene_type = "office";
  s.room.polygon = {{0, 0}, {4, 0}, {4, 3}, {0, 3}};
  SceneObject desk;
  desk.id = "desk-1";
  desk.category = "desk";
  desk.position_m = {2, 2.64, 0};
  desk.size_m = {1.4, 0.7, 0.75};
  s.objects.push_back(desk);
  return s;
}

TEST(SceneJson, GenerateReadsScenesStrictlyAndRefusesAnUnknownField) {
  // generate's policy (docs/scene_format.md): a scene that says something the format does not
  // know is refused, naming the file, the line, the object and the field.
  std::string text = sceneToJson(deskScene());
  kb::Result<Scene> back = sceneFromJson(text, "study.json");
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(sceneToJson(*back), text);  // stable: writing again gives the same bytes
  text.replace(text.find("\"category\": \"desk\""), 18, "\"category\": \"desk\", \"colour\": 1");
  kb::Result<Scene> r = sceneFromJson(text, "a.json");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("a.json:11: objects[0] \"desk-1\": unknown field 'colour'"),
            std::string::npos)
      << r.error().message;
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
    chair.yaw_rad = i == 0 ? kb::kPi : 0;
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

/// The JSON chunk of a GLB.
nlohmann::json glbJson(const std::string& glb) {
  EXPECT_EQ(glb.substr(0, 4), "glTF");
  uint32_t length = 0;
  std::memcpy(&length, glb.data() + 12, 4);
  return nlohmann::json::parse(glb.substr(20, length));
}

/// Index of the node named `name`, or -1.
int nodeNamed(const nlohmann::json& g, const std::string& name) {
  for (size_t i = 0; i < g["nodes"].size(); ++i)
    if (g["nodes"][i].value("name", "") == name) return static_cast<int>(i);
  return -1;
}

/// Index of the node whose children hold `child`, or -1 for a root.
int parentOf(const nlohmann::json& g, int child) {
  for (size_t i = 0; i < g["nodes"].size(); ++i) {
    for (const auto& c : g["nodes"][i].value("children", nlohmann::json::array()))
      if (c == child) return static_cast<int>(i);
  }
  return -1;
}

TEST(SceneGlb, ReadsBackWholeAndObjectsUnderTheirSupports) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  const Scene s = diningScene();
  const std::string path = (fixture.dir.path() / "scene.glb").string();
  ASSERT_TRUE(writeSceneGlb(s, *fixture.kb, path).ok());

  // kb's reader takes the whole file (every accessor and buffer view checked): all the meshes
  // under their nodes, in glTF's frame, the room's height up +Y.
  kb::Result<kb::Mesh> flattened = kb::readGltf(path);
  ASSERT_TRUE(flattened.ok()) << flattened.error().message;
  EXPECT_NEAR(flattened->bounds().max.y, s.room.height_m, 1e-6);
  EXPECT_NEAR(flattened->bounds().min.y, 0, 1e-6);
  std::ifstream in(path, std::ios::binary);
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const nlohmann::json model = glbJson(file);
  const nlohmann::json& nodes = model["nodes"];
  // Per object a placing node and a mesh node; floor, 4 walls, ceiling and camera.
  ASSERT_EQ(nodes.size(), 2 * s.objects.size() + 1 + 4 + 1 + 1);
  auto named = [&](const std::string& name) -> const nlohmann::json& {
    const int index = nodeNamed(model, name);
    if (index < 0) ADD_FAILURE() << "no node " << name;
    return nodes[static_cast<size_t>(std::max(index, 0))];
  };
  auto child = [&](const nlohmann::json& node) -> const nlohmann::json& {
    return nodes[node["children"][0].get<size_t>()];
  };
  // The two chairs share one mesh; +Y up: the chair at scene (2, 2.2, 0) is at glTF (2, 0, -2.2)
  // relative to the floor, which is at the origin.
  const nlohmann::json& chair1 = named("chair-1");
  const nlohmann::json& chair2 = named("chair-2");
  EXPECT_EQ(child(chair1)["mesh"], child(chair2)["mesh"]);
  ASSERT_EQ(chair2["translation"].size(), 3u);
  EXPECT_NEAR(chair2["translation"][0].get<double>(), 2, 1e-9);
  EXPECT_NEAR(chair2["translation"][1].get<double>(), 0, 1e-9);
  EXPECT_NEAR(chair2["translation"][2].get<double>(), -2.2, 1e-9);
  // The chair facing +Y (yaw pi) is turned half way about +Y.
  EXPECT_NEAR(std::abs(chair1["rotation"][1].get<double>()), 1, 1e-9);
  // Mesh positions have their bottom at y = 0 and the model's own height.
  const nlohmann::json& table_mesh = child(named("table-1"));
  EXPECT_EQ(table_mesh["name"], "table-1-mesh");
  const nlohmann::json& position = model["accessors"][model["meshes"][table_mesh["mesh"].get<size_t>()]
                                                           ["primitives"][0]["attributes"]["POSITION"]
                                                               .get<size_t>()];
  EXPECT_NEAR(position["min"][1].get<double>(), 0, 1e-6);
  EXPECT_NEAR(position["max"][1].get<double>(), 0.75, 1e-6);

  // The vase hangs under the table, at the table top in the table's frame.
  auto bytes = sceneGlbBytes(s, fixture.kb.get());
  ASSERT_TRUE(bytes.ok());
  const nlohmann::json g = glbJson(*bytes);
  const int vase = nodeNamed(g, "vase-1"), table = nodeNamed(g, "table-1"), floor = nodeNamed(g, "floor");
  EXPECT_EQ(parentOf(g, vase), table);
  EXPECT_EQ(parentOf(g, table), floor);
  EXPECT_EQ(parentOf(g, floor), -1);
  const auto& t = g["nodes"][static_cast<size_t>(vase)]["translation"];
  EXPECT_NEAR(t[0].get<double>(), 0, 1e-9);
  EXPECT_NEAR(t[1].get<double>(), 0.75, 1e-9);
  EXPECT_NEAR(t[2].get<double>(), 0, 1e-9);
  EXPECT_EQ(g["nodes"][static_cast<size_t>(table)]["extras"]["category"], "dining table");
  EXPECT_EQ(g["nodes"][static_cast<size_t>(table)]["extras"]["model_name"], "Table");
  EXPECT_EQ(g["nodes"][static_cast<size_t>(vase)]["extras"]["support"], "table-1");
}

TEST(SceneGlb, ChildrenFollowATurnedParent) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  Scene s = diningScene();
  s.objects[0].yaw_rad = kb::kPi / 2;  // the table turned a quarter
  s.objects[3].position_m = {2.3, 1.5, 0.75};  // the vase 0.3 m along world +X
  auto bytes = sceneGlbBytes(s, fixture.kb.get());
  ASSERT_TRUE(bytes.ok());
  const nlohmann::json g = glbJson(*bytes);
  // In the table's frame, world +X is the table's -Y (its front): glTF +Z.
  const auto& t = g["nodes"][static_cast<size_t>(nodeNamed(g, "vase-1"))]["translation"];
  EXPECT_NEAR(t[0].get<double>(), 0, 1e-9);
  EXPECT_NEAR(t[1].get<double>(), 0.75, 1e-9);
  EXPECT_NEAR(t[2].get<double>(), 0.3, 1e-9);
}

TEST(SceneGlb, WallsAreSingleSidedAndFaceIntoTheRoom) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  const Scene s = diningScene();
  auto bytes = sceneGlbBytes(s, fixture.kb.get());
  ASSERT_TRUE(bytes.ok());
  const nlohmann::json g = glbJson(*bytes);
  for (int w = 0; w < 4; ++w) {
    const nlohmann::json& node = g["nodes"][static_cast<size_t>(nodeNamed(g, "wall-" + std::to_string(w)))];
    const nlohmann::json& primitive = g["meshes"][node["mesh"].get<size_t>()]["primitives"][0];
    EXPECT_FALSE(g["materials"][primitive["material"].get<size_t>()]["doubleSided"].get<bool>()) << w;
    // The winding normal of the first triangle points at the room's centre (glTF (2, y, -1.5)).
    const std::string& bin = *bytes;
    uint32_t json_length = 0;
    std::memcpy(&json_length, bin.data() + 12, 4);
    const char* chunk = bin.data() + 20 + json_length + 8;
    auto floats = [&](size_t accessor) {
      const auto& a = g["accessors"][accessor];
      const auto& v = g["bufferViews"][a["bufferView"].get<size_t>()];
      return reinterpret_cast<const float*>(chunk + v["byteOffset"].get<size_t>());
    };
    const auto& ia = g["accessors"][primitive["indices"].get<size_t>()];
    const auto& iv = g["bufferViews"][ia["bufferView"].get<size_t>()];
    // Indices are unsigned short (5123) for small meshes, else unsigned int.
    const char* index_bytes = chunk + iv["byteOffset"].get<size_t>();
    auto index = [&](size_t k) -> size_t {
      if (ia["componentType"] == 5123) return reinterpret_cast<const uint16_t*>(index_bytes)[k];
      return reinterpret_cast<const uint32_t*>(index_bytes)[k];
    };
    const float* p = floats(primitive["attributes"]["POSITION"].get<size_t>());
    const float* a = p + 3 * index(0);
    const float* b = p + 3 * index(1);
    const float* c = p + 3 * index(2);
    const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    const double to_centre[3] = {2 - a[0], 1.3 - a[1], -1.5 - a[2]};
    EXPECT_GT(n[0] * to_centre[0] + n[1] * to_centre[1] + n[2] * to_centre[2], 0) << "wall-" << w;
  }
}

/// A GLB holding one textured quad (0.1 m, standing) whose base colour is the given PNG.
void writeTexturedQuadGlb(const std::string& path, const std::string& png) {
  std::string bin;
  auto put = [&](const void* data, size_t size) {
    while (bin.size() % 4) bin.push_back('\0');
    const size_t at = bin.size();
    bin.append(static_cast<const char*>(data), size);
    return at;
  };
  const float positions[] = {-0.05f, 0, -0.05f, 0.05f, 0, -0.05f, 0.05f, 0.1f, 0.05f, -0.05f, 0.1f, 0.05f};
  const float uvs[] = {0, 0, 1, 0, 1, 1, 0, 1};
  const uint16_t indices[] = {0, 1, 2, 0, 2, 3};
  const size_t p = put(positions, sizeof positions), u = put(uvs, sizeof uvs), i = put(indices, sizeof indices);
  const size_t image = put(png.data(), png.size());
  while (bin.size() % 4) bin.push_back('\0');
  nlohmann::json g = {
      {"asset", {{"version", "2.0"}}},
      {"buffers", {{{"byteLength", bin.size()}}}},
      {"bufferViews",
       {{{"buffer", 0}, {"byteOffset", p}, {"byteLength", sizeof positions}},
        {{"buffer", 0}, {"byteOffset", u}, {"byteLength", sizeof uvs}},
        {{"buffer", 0}, {"byteOffset", i}, {"byteLength", sizeof indices}},
        {{"buffer", 0}, {"byteOffset", image}, {"byteLength", png.size()}}}},
      {"accessors",
       {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"},
         {"min", {-0.05, 0, -0.05}}, {"max", {0.05, 0.1, 0.05}}},
        {{"bufferView", 1}, {"componentType", 5126}, {"count", 4}, {"type", "VEC2"}},
        {{"bufferView", 2}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}},
      {"images", {{{"bufferView", 3}, {"mimeType", "image/png"}}}},
      {"textures", {{{"source", 0}}}},
      {"materials", {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}}},
      {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}, {"TEXCOORD_0", 1}}}, {"indices", 2}, {"material", 0}}}}}}},
      {"nodes", {{{"mesh", 0}}}},
      {"scenes", {{{"nodes", {0}}}}},
      {"scene", 0}};
  std::string json = g.dump();
  while (json.size() % 4) json.push_back(' ');
  std::string out = "glTF";
  auto u32 = [&](uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
  u32(2);
  u32(static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin.size()));
  u32(static_cast<uint32_t>(json.size()));
  out += "JSON" + json;
  u32(static_cast<uint32_t>(bin.size()));
  out.append("BIN\0", 4);
  out += bin;
  std::ofstream(path, std::ios::binary) << out;
}

TEST(SceneGlb, EmbedsEachDistinctImageOnce) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  auto png = encodePng({200, 30, 30, 30, 200, 30, 30, 30, 200, 200, 200, 30}, 2, 2);
  ASSERT_TRUE(png.ok());
  // Two models, each its own file and mesh, with the same image bytes.
  writeTexturedQuadGlb((fixture.dir.path() / "models" / "cup.glb").string(), *png);
  writeTexturedQuadGlb((fixture.dir.path() / "models" / "plate.glb").string(), *png);
  Scene s = diningScene();
  for (const char* model : {gentest::kCup, gentest::kPlate, gentest::kCup}) {
    SceneObject o;
    o.id = std::string(model).substr(5) + "-" + std::to_string(s.objects.size());
    o.category = std::string(model).substr(5);
    o.model_id = model;
    o.position_m = {2.3 + 0.12 * static_cast<double>(s.objects.size() - 4), 1.5, 0.75};
    o.size_m = {0.1, 0.1, 0.1};
    o.support_parent = "table-1";
    s.objects.push_back(o);
  }
  auto bytes = sceneGlbBytes(s, fixture.kb.get());
  ASSERT_TRUE(bytes.ok());
  const nlohmann::json g = glbJson(*bytes);
  ASSERT_TRUE(g.contains("images"));
  EXPECT_EQ(g["images"].size(), 1u);
  EXPECT_EQ(g["textures"].size(), 1u);
  int textured = 0;
  for (const auto& m : g["materials"]) textured += m["pbrMetallicRoughness"].contains("baseColorTexture");
  EXPECT_EQ(textured, 2);  // the cup's and the plate's materials share it
}

TEST(SceneGlb, CarriesThePreviewCameraAndTheSceneDescription) {
  gentest::ModelKb fixture;
  ASSERT_TRUE(fixture.kb);
  Scene s = diningScene();
  s.scene_type = "dining room";
  s.provenance.text = "There is a dining table.";
  s.provenance.kb = "fixture.kb";
  Camera camera;
  camera.position = {0.5, 0.5, 1.6};
  camera.target = {2, 1.5, 0.8};
  s.camera = camera;
  auto bytes = sceneGlbBytes(s, fixture.kb.get());
  ASSERT_TRUE(bytes.ok());
  const nlohmann::json g = glbJson(*bytes);
  const nlohmann::json& extras = g["scenes"][0]["extras"];
  EXPECT_EQ(extras["text"], "There is a dining table.");
  EXPECT_EQ(extras["scene_type"], "dining room");
  EXPECT_EQ(extras["kb"], "fixture.kb");
  const int index = nodeNamed(g, "camera");
  ASSERT_GE(index, 0);
  const nlohmann::json& node = g["nodes"][static_cast<size_t>(index)];
  EXPECT_EQ(parentOf(g, index), -1);
  ASSERT_EQ(g["cameras"][node["camera"].get<size_t>()]["type"], "perspective");
  EXPECT_NEAR(g["cameras"][0]["perspective"]["yfov"].get<double>(), kb::kPi / 3, 1e-9);
  EXPECT_NEAR(node["translation"][0].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(node["translation"][1].get<double>(), 1.6, 1e-9);
  EXPECT_NEAR(node["translation"][2].get<double>(), -0.5, 1e-9);
  // The camera's -Z, rotated by the node's quaternion, points at the target.
  const double x = node["rotation"][0], y = node["rotation"][1], z = node["rotation"][2], w = node["rotation"][3];
  const double forward[3] = {-(2 * (x * z + w * y)), -(2 * (y * z - w * x)), -(1 - 2 * (x * x + y * y))};
  double want[3] = {2 - 0.5, 0.8 - 1.6, -1.5 + 0.5};
  const double n = std::sqrt(want[0] * want[0] + want[1] * want[1] + want[2] * want[2]);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(forward[k], want[k] / n, 1e-9) << k;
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
