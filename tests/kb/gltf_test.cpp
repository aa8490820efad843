// Tests of kb's glTF codec (kb/gltf.h): a model-store GLB written and read back keeps its
// canonical positions, materials and textures, and stands +Y up in the file as glTF wants; a
// damaged file is refused naming it; the document writer turns the project's frame into glTF's.
#include "kb/gltf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>

#include "kb/kb_fixture.h"
#include "kbuild/io_test_support.h"  // header-only mesh and PNG fixtures

namespace kb {
namespace {

using kbuild::io_test::boxMesh;
using kbuild::io_test::kRedBluePng;

/// A box 0.8 wide, 0.5 deep and 0.75 high standing on the origin, its top and bottom a
/// textured second material.
Mesh texturedBox() {
  Mesh mesh = boxMesh({-0.4, -0.25, 0}, {0.4, 0.25, 0.75});
  mesh.uvs.assign(2 * mesh.vertexCount(), 0.25f);
  Material wood;
  wood.name = "wood";
  wood.base_colour = {0.7f, 0.5f, 0.3f};
  wood.texture_bytes = kRedBluePng;
  wood.texture_mime = "image/png";
  wood.texture_name = "stripes.png";
  mesh.materials.push_back(wood);
  for (size_t t = 8; t < 12; ++t) mesh.triangle_material[t] = 1;
  return mesh;
}

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(ModelGlb, RoundTripKeepsCanonicalPositionsMaterialsAndTextures) {
  kbtest::TempDir dir;
  const Mesh original = texturedBox();
  const std::string path = (dir.path() / "box.glb").string();
  const Status written = writeModelGlb(original, path);
  ASSERT_TRUE(written.ok()) << written.error().message;

  Result<Mesh> loaded = readModelGlb(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  // The attributes are shared by the two primitives: the same vertices in the same order.
  ASSERT_EQ(loaded->vertexCount(), original.vertexCount());
  ASSERT_EQ(loaded->triangleCount(), original.triangleCount());
  for (size_t i = 0; i < original.positions.size(); ++i) {
    EXPECT_FLOAT_EQ(loaded->positions[i], original.positions[i]) << i;
    EXPECT_FLOAT_EQ(loaded->normals[i], original.normals[i]) << i;
  }
  ASSERT_EQ(loaded->materials.size(), 2u);
  const Material& wood = loaded->materials[loaded->triangle_material[8]];
  EXPECT_EQ(wood.name, "wood");
  EXPECT_EQ(wood.texture_bytes, kRedBluePng);
  EXPECT_EQ(wood.texture_mime, "image/png");
  EXPECT_EQ(wood.texture_name, "stripes.png");
  ASSERT_TRUE(wood.has_texture_mean);
  EXPECT_NEAR(wood.texture_mean[0], 0.5f, 0.01f);
  EXPECT_NEAR(wood.base_colour[1], 0.5f, 1e-6);
  EXPECT_FLOAT_EQ(loaded->uvs[0], 0.25f);

  // In the file the box is +Y up with its front (our -Y) towards +Z: gltf = (x, z, -y).
  Result<Mesh> raw = readGltf(path);
  ASSERT_TRUE(raw.ok()) << raw.error().message;
  for (size_t i = 0; i < original.vertexCount(); ++i) {
    const Vec3 expected = gltfFromCanonical(original.vertex(i));
    EXPECT_FLOAT_EQ(raw->positions[3 * i], static_cast<float>(expected.x));
    EXPECT_FLOAT_EQ(raw->positions[3 * i + 1], static_cast<float>(expected.y));
    EXPECT_FLOAT_EQ(raw->positions[3 * i + 2], static_cast<float>(expected.z));
  }
  EXPECT_NEAR(raw->bounds().max.y, 0.75, 1e-6);
  EXPECT_NEAR(raw->bounds().max.z, 0.25, 1e-6);
}

TEST(ModelGlb, WritesTheSameBytesForTheSameMesh) {
  kbtest::TempDir dir;
  const std::string a = (dir.path() / "a.glb").string(), b = (dir.path() / "b.glb").string();
  ASSERT_TRUE(writeModelGlb(texturedBox(), a).ok());
  ASSERT_TRUE(writeModelGlb(texturedBox(), b).ok());
  EXPECT_EQ(readFile(a), readFile(b));
}

TEST(ModelGlb, LeavesMissingNormalsMissingWhereAUserFileGetsThemComputed) {
  kbtest::TempDir dir;
  Mesh mesh = boxMesh({0, 0, 0}, {1, 1, 1});
  mesh.normals.clear();
  const std::string path = (dir.path() / "plain.glb").string();
  ASSERT_TRUE(writeModelGlb(mesh, path).ok());
  Result<Mesh> store = readModelGlb(path);
  ASSERT_TRUE(store.ok()) << store.error().message;
  EXPECT_TRUE(store->normals.empty());
  Result<Mesh> user = readGltf(path);
  ASSERT_TRUE(user.ok()) << user.error().message;
  EXPECT_EQ(user->normals.size(), user->positions.size());
}

TEST(ModelGlb, DamagedFileGivesAnErrorNamingIt) {
  kbtest::TempDir dir;
  const std::string path = (dir.path() / "damaged.glb").string();
  ASSERT_TRUE(writeModelGlb(texturedBox(), path).ok());
  const std::string bytes = readFile(path);
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << bytes.substr(0, bytes.size() / 2);  // the binary chunk cut in half
  }
  Result<Mesh> mesh = readModelGlb(path);
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message.find(path), std::string::npos) << mesh.error().message;
  Result<Mesh> missing = readModelGlb((dir.path() / "none.glb").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("none.glb"), std::string::npos);
}

TEST(ModelGlb, RefusesAMeshWhoseTrianglesUseAMissingMaterial) {
  kbtest::TempDir dir;
  Mesh mesh = boxMesh({0, 0, 0}, {1, 1, 1});
  mesh.triangle_material[2] = 5;
  const Status status = writeModelGlb(mesh, (dir.path() / "bad.glb").string());
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("bad.glb"), std::string::npos);
  EXPECT_NE(status.error().message.find("material 5"), std::string::npos);
}

/// The JSON chunk of GLB bytes.
nlohmann::json jsonChunk(const std::string& glb) {
  uint32_t length = 0;
  std::memcpy(&length, glb.data() + 12, 4);
  return nlohmann::json::parse(glb.substr(20, length));
}

TEST(GlbDocument, PlacesNodesInGltfAxes) {
  GlbDocument document("test");
  GlbMeshOptions options;
  options.origin = {0, 0, 0.5};  // the box's bottom half goes below the glTF origin
  Result<int> mesh = document.addMesh(boxMesh({0, 0, 0}, {1, 1, 1}), options);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  GlbNode node;
  node.name = "box";
  node.mesh = *mesh;
  node.translation = Vec3{1, 2, 3};
  node.yaw_rad = kPi / 2;
  node.scale = Vec3{1, 2, 3};
  node.extras_json = R"({"role": "test"})";
  const int index = document.addNode(node);
  Result<std::string> bytes = document.finish({index}, "scene");
  ASSERT_TRUE(bytes.ok()) << bytes.error().message;
  const nlohmann::json g = jsonChunk(*bytes);
  const nlohmann::json& n = g["nodes"][0];
  EXPECT_EQ(n["translation"], nlohmann::json::array({1.0, 3.0, -2.0}));
  EXPECT_EQ(n["scale"], nlohmann::json::array({1.0, 3.0, 2.0}));
  EXPECT_NEAR(n["rotation"][1].get<double>(), std::sin(kPi / 4), 1e-12);  // about glTF +Y
  EXPECT_NEAR(n["rotation"][3].get<double>(), std::cos(kPi / 4), 1e-12);
  EXPECT_EQ(n["extras"]["role"], "test");
  const nlohmann::json& position = g["accessors"][0];
  EXPECT_NEAR(position["min"][1].get<double>(), -0.5, 1e-6);  // our z - 0.5 is glTF y
  EXPECT_NEAR(position["max"][1].get<double>(), 0.5, 1e-6);
  EXPECT_NEAR(position["min"][2].get<double>(), -1, 1e-6);  // our y is glTF -z
}

TEST(GlbDocument, RefusesExtrasThatAreNotAJsonObjectNamingTheNode) {
  GlbDocument document("test");
  GlbNode node;
  node.name = "lamp-1";
  node.extras_json = "[1, 2";
  const int index = document.addNode(node);
  Result<std::string> bytes = document.finish({index});
  ASSERT_FALSE(bytes.ok());
  EXPECT_NE(bytes.error().message.find("lamp-1"), std::string::npos);
}

}  // namespace
}  // namespace kb
