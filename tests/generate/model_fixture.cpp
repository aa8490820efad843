// Fixture KB with box meshes; see model_fixture.h.
#include "generate/model_fixture.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <cstring>
#include <filesystem>

#include "kb/sqlite_db.h"

namespace gentest {

void writeBoxGlb(const std::string& path, kb::Vec3 size, std::array<double, 3> colour) {
  writePartsGlb(path, {{{0, 0, 0}, size}}, colour);
}

void writePartsGlb(const std::string& path, const std::vector<BoxPart>& parts,
                   std::array<double, 3> colour) {
  // 8 corners a part in glTF coordinates (x, z, -y), 12 triangles.
  std::vector<float> p;
  std::vector<uint16_t> idx;
  float lo[3] = {1e9f, 1e9f, 1e9f}, hi[3] = {-1e9f, -1e9f, -1e9f};
  const uint16_t box[36] = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                            2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  for (const BoxPart& part : parts) {
    const uint16_t base = static_cast<uint16_t>(p.size() / 3);
    const double w = part.size.x / 2, d = part.size.y / 2, h = part.size.z;
    for (int i = 0; i < 8; ++i) {
      const float x = static_cast<float>(part.bottom_centre.x + ((i & 1) ? w : -w));
      const float y = static_cast<float>(part.bottom_centre.y + ((i & 2) ? d : -d));
      const float z = static_cast<float>(part.bottom_centre.z + ((i & 4) ? h : 0));
      const float g[3] = {x, z, -y};
      for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], g[k]), hi[k] = std::max(hi[k], g[k]);
      p.insert(p.end(), {g[0], g[1], g[2]});
    }
    for (uint16_t v : box) idx.push_back(static_cast<uint16_t>(base + v));
  }
  tinygltf::Model m;
  tinygltf::Buffer buffer;
  buffer.data.resize(p.size() * 4 + idx.size() * 2);
  std::memcpy(buffer.data.data(), p.data(), p.size() * 4);
  std::memcpy(buffer.data.data() + p.size() * 4, idx.data(), idx.size() * 2);
  m.buffers.push_back(buffer);
  tinygltf::BufferView vp, vi;
  vp.buffer = 0, vp.byteOffset = 0, vp.byteLength = p.size() * 4,
  vp.target = TINYGLTF_TARGET_ARRAY_BUFFER;
  vi.buffer = 0, vi.byteOffset = p.size() * 4, vi.byteLength = idx.size() * 2,
  vi.target = TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER;
  m.bufferViews = {vp, vi};
  tinygltf::Accessor ap, ai;
  ap.bufferView = 0, ap.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT, ap.count = p.size() / 3,
  ap.type = TINYGLTF_TYPE_VEC3;
  ap.minValues = {lo[0], lo[1], lo[2]}, ap.maxValues = {hi[0], hi[1], hi[2]};
  ai.bufferView = 1, ai.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
  ai.count = idx.size(), ai.type = TINYGLTF_TYPE_SCALAR;
  m.accessors = {ap, ai};
  tinygltf::Material material;
  material.name = "box";
  material.pbrMetallicRoughness.baseColorFactor = {colour[0], colour[1], colour[2], 1.0};
  m.materials.push_back(material);
  tinygltf::Primitive primitive;
  primitive.attributes["POSITION"] = 0;
  primitive.indices = 1;
  primitive.material = 0;
  primitive.mode = TINYGLTF_MODE_TRIANGLES;
  tinygltf::Mesh mesh;
  mesh.primitives.push_back(primitive);
  m.meshes.push_back(mesh);
  tinygltf::Node node;
  node.mesh = 0;
  m.nodes.push_back(node);
  tinygltf::Scene scene;
  scene.nodes = {0};
  m.scenes.push_back(scene);
  m.defaultScene = 0;
  m.asset.version = "2.0";
  tinygltf::TinyGLTF writer;
  ASSERT_TRUE(writer.WriteGltfSceneToFile(&m, path, true, true, false, true)) << path;
}

std::string writeModelKb(const std::string& dir) {
  const std::string path = dir + "/fixture.kb";
  std::filesystem::create_directories(dir + "/models");
  kbtest::writeFixtureKb(path,
                         {{"object", ""},
                          {"furniture", "object"},
                          {"table", "furniture"},
                          {"dining table", "table"},
                          {"chair", "furniture"},
                          {"sofa", "furniture"},
                          {"tableware", "object"},
                          {"cup", "tableware"},
                          {"plate", "tableware"},
                          {"lamp", "object"},
                          {"desk lamp", "lamp"},
                          {"painting", "object"},
                          {"bowl", "tableware"}},
                         {{kTable, "Table", "dining table", "[]", "[\"brown\"]", "[\"wood\"]"},
                          {kChair, "Chair", "chair", "[]", "[\"red\"]", "[\"wood\"]"},
                          {kCup, "Cup", "cup", "[]", "[\"white\"]", "[]"},
                          {kPlate, "Plate", "plate", "[]", "[\"white\"]", "[]"},
                          {kLamp, "Lamp", "desk lamp", "[]", "[\"red\"]", "[\"metal\"]"},
                          {kPainting, "Painting", "painting", "[]", "[\"blue\"]", "[]"}});
  struct Shape {
    const char* id;
    kb::Vec3 size;
    std::array<double, 3> colour;
  };
  const Shape shapes[] = {{kTable, {1.2, 0.8, 0.75}, {0.35, 0.2, 0.08}},
                          {kChair, {0.5, 0.5, 0.9}, {0.8, 0.05, 0.05}},
                          {kCup, {0.1, 0.1, 0.1}, {0.9, 0.9, 0.9}},
                          {kPlate, {0.25, 0.25, 0.02}, {0.9, 0.9, 0.9}},
                          {kLamp, {0.2, 0.2, 0.4}, {0.8, 0.1, 0.1}},
                          {kPainting, {0.8, 0.03, 0.6}, {0.1, 0.2, 0.8}}};
  auto db = kb::Database::open(path, kb::Database::Mode::Create);
  EXPECT_TRUE(db.ok());
  if (!db.ok()) return path;
  for (const Shape& s : shapes) {
    std::string file = std::string(s.id).substr(5) + ".glb";
    writeBoxGlb(dir + "/models/" + file, s.size, s.colour);
    auto st = (*db)->prepare(
        "UPDATE models SET width_m = ?, depth_m = ?, height_m = ?, mesh_path = ?, bbox_min_x = ?, "
        "bbox_min_y = ?, bbox_min_z = 0, bbox_max_x = ?, bbox_max_y = ?, bbox_max_z = ? WHERE id = "
        "?");
    EXPECT_TRUE(st.ok());
    st->bind(1, s.size.x).bind(2, s.size.y).bind(3, s.size.z).bind(4, "models/" + file);
    st->bind(5, -s.size.x / 2).bind(6, -s.size.y / 2).bind(7, s.size.x / 2).bind(8, s.size.y / 2);
    st->bind(9, s.size.z).bind(10, std::string(s.id));
    EXPECT_TRUE(st->run().ok());
  }
  EXPECT_TRUE((*db)
                  ->exec("INSERT INTO model_surfaces VALUES ('test:table', 0, 0.75, 0.96, NULL, 0, "
                         "'[[-0.6,-0.4],[0.6,-0.4],[0.6,0.4],[-0.6,0.4]]');"
                         "INSERT INTO model_surfaces VALUES ('test:plate', 0, 0.02, 0.06, NULL, 0, "
                         "'[[-0.125,-0.125],[0.125,-0.125],[0.125,0.125],[-0.125,0.125]]');"
                         "INSERT INTO category_synonyms VALUES ('couch', 'sofa');"
                         "INSERT INTO sizes VALUES ('chair', 'models', 10, 0.5, 0.5, 0.9, 0.7, "
                         "0.85, 0.9, 0.95, 1.1);")
                  .ok());
  return path;
}

ModelKb::ModelKb() {
  const std::string path = writeModelKb(dir.path().string());
  auto opened = kb::KnowledgeBase::open(path);
  EXPECT_TRUE(opened.ok()) << (opened.ok() ? "" : opened.error().message);
  if (opened.ok()) kb = std::move(*opened);
}

}  // namespace gentest
