// Fixture KB with box meshes; see model_fixture.h.
#include "generate/model_fixture.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "kb/gltf.h"
#include "kb/sqlite_db.h"

namespace gentest {

void writeBoxGlb(const std::string& path, kb::Vec3 size, std::array<double, 3> colour) {
  writePartsGlb(path, {{{0, 0, 0}, size}}, colour);
}

void writePartsGlb(const std::string& path, const std::vector<BoxPart>& parts,
                   std::array<double, 3> colour) {
  // 8 corners a part in the canonical frame, 12 triangles, no normals.
  kb::Mesh mesh;
  const uint32_t box[36] = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                            2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  for (const BoxPart& part : parts) {
    const uint32_t base = static_cast<uint32_t>(mesh.vertexCount());
    const double w = part.size.x / 2, d = part.size.y / 2, h = part.size.z;
    for (int i = 0; i < 8; ++i) {
      mesh.positions.push_back(static_cast<float>(part.bottom_centre.x + ((i & 1) ? w : -w)));
      mesh.positions.push_back(static_cast<float>(part.bottom_centre.y + ((i & 2) ? d : -d)));
      mesh.positions.push_back(static_cast<float>(part.bottom_centre.z + ((i & 4) ? h : 0)));
    }
    for (uint32_t v : box) mesh.indices.push_back(base + v);
  }
  mesh.triangle_material.assign(mesh.triangleCount(), 0);
  kb::Material& material = mesh.materials.emplace_back();
  material.name = "box";
  for (size_t c = 0; c < 3; ++c) material.base_colour[c] = static_cast<float>(colour[c]);
  const kb::Status written = kb::writeModelGlb(mesh, path);
  ASSERT_TRUE(written.ok()) << written.error().message;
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
