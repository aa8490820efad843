// Tests of the GLB writer, read back with the glTF loader: triangle count, bounds, colours,
// opacity and embedded textures survive; the container is well formed; writes are atomic and
// bad meshes are refused. Also the loader's node transforms on a hand-written .gltf.
#include "kb/gltf.h"

#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "kbuild/canonical_frame.h"
#include "kb/gltf.h"
#include "kbuild/io_test_support.h"

namespace kbuild {
namespace {

using io_test::TempDir;

/// Back from glTF (+Y up, front +Z) to ours, without rescaling or moving the origin.
void toCanonical(kb::Mesh& mesh) {
  CatalogEntry entry;
  entry.id = "readback";
  ASSERT_TRUE(canonicalise(mesh, entry).ok());
}

kb::Mesh twoMaterialBox() {
  kb::Mesh mesh = io_test::boxMesh({-0.4, -0.25, 0}, {0.4, 0.25, 0.75});
  mesh.materials[0].base_colour = {0.7f, 0.2f, 0.1f};
  kb::Material glass;
  glass.name = "glass";
  glass.base_colour = {0.1f, 0.3f, 0.9f};
  glass.opacity = 0.4f;
  mesh.materials.push_back(glass);
  for (size_t t = 8; t < 12; ++t) mesh.triangle_material[t] = 1;  // Top and bottom faces.
  return mesh;
}

const kb::Material* byName(const kb::Mesh& mesh, const std::string& name) {
  for (const kb::Material& m : mesh.materials) {
    if (m.name == name) return &m;
  }
  return nullptr;
}

TEST(GlbWriter, RoundTripKeepsTrianglesBoundsAndColours) {
  TempDir dir;
  const kb::Mesh original = twoMaterialBox();
  const std::string path = dir.file("box.glb");
  auto status = kb::writeModelGlb(original, path);
  ASSERT_TRUE(status.ok()) << status.error().message;

  auto loaded = kb::readGltf(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  // Stored +Y up: the 0.75 m height is along glTF Y.
  EXPECT_NEAR(loaded->bounds().max.y, 0.75, 1e-6);
  toCanonical(*loaded);
  EXPECT_EQ(loaded->triangleCount(), original.triangleCount());
  const kb::Box3 a = original.bounds(), b = loaded->bounds();
  EXPECT_NEAR(b.min.x, a.min.x, 1e-5);
  EXPECT_NEAR(b.min.y, a.min.y, 1e-5);
  EXPECT_NEAR(b.min.z, a.min.z, 1e-5);
  EXPECT_NEAR(b.max.x, a.max.x, 1e-5);
  EXPECT_NEAR(b.max.y, a.max.y, 1e-5);
  EXPECT_NEAR(b.max.z, a.max.z, 1e-5);
  ASSERT_EQ(loaded->materials.size(), 2u);
  const kb::Material* grey = byName(*loaded, "grey");
  const kb::Material* glass = byName(*loaded, "glass");
  ASSERT_NE(grey, nullptr);
  ASSERT_NE(glass, nullptr);
  EXPECT_NEAR(grey->base_colour[0], 0.7f, 1e-6);
  EXPECT_NEAR(grey->base_colour[1], 0.2f, 1e-6);
  EXPECT_NEAR(grey->base_colour[2], 0.1f, 1e-6);
  EXPECT_FLOAT_EQ(grey->opacity, 1.0f);
  EXPECT_NEAR(glass->base_colour[2], 0.9f, 1e-6);
  EXPECT_NEAR(glass->opacity, 0.4f, 1e-6);
  // Normals came through too, still outward: the top face's normal is +Z again.
  ASSERT_EQ(loaded->normals.size(), loaded->positions.size());
  size_t up = 0;
  for (size_t i = 0; i < loaded->vertexCount(); ++i) up += loaded->normals[3 * i + 2] > 0.999f;
  EXPECT_EQ(up, 4u);
  // No temporary file is left beside the target.
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()),
                          std::filesystem::directory_iterator()),
            1);
}

TEST(GlbWriter, WritesAWellFormedContainer) {
  TempDir dir;
  const std::string path = dir.file("box.glb");
  ASSERT_TRUE(kb::writeModelGlb(io_test::boxMesh({0, 0, 0}, {1, 1, 1}), path).ok());
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                std::istreambuf_iterator<char>());
  ASSERT_GE(bytes.size(), 28u);
  uint32_t header[5];
  std::memcpy(header, bytes.data(), sizeof header);
  EXPECT_EQ(header[0], 0x46546C67u);  // "glTF"
  EXPECT_EQ(header[1], 2u);
  EXPECT_EQ(header[2], bytes.size());
  EXPECT_EQ(header[3] % 4, 0u);
  EXPECT_EQ(header[4], 0x4E4F534Au);  // "JSON"
  EXPECT_EQ(bytes.size() % 4, 0u);
}

TEST(GlbWriter, EmbedsTexturesOnceAndReadsThemBack) {
  TempDir dir;
  kb::Mesh mesh = io_test::boxMesh({0, 0, 0}, {1, 1, 1});
  mesh.uvs.assign(2 * mesh.vertexCount(), 0.5f);
  kb::Material& wood = mesh.materials[0];
  wood.texture_bytes = io_test::kRedBluePng;
  wood.texture_mime = "image/png";
  wood.texture_name = "stripes.png";
  kb::Material copy = wood;
  copy.name = "second";
  mesh.materials.push_back(copy);
  mesh.triangle_material[0] = 1;
  const std::string path = dir.file("textured.glb");
  ASSERT_TRUE(kb::writeModelGlb(mesh, path).ok());
  const auto size = std::filesystem::file_size(path);
  auto loaded = kb::readGltf(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  ASSERT_EQ(loaded->materials.size(), 2u);
  for (const kb::Material& m : loaded->materials) {
    EXPECT_EQ(m.texture_bytes, io_test::kRedBluePng);
    EXPECT_EQ(m.texture_mime, "image/png");
    ASSERT_TRUE(m.has_texture_mean);
    EXPECT_NEAR(m.texture_mean[0], 0.5f, 0.01f);
  }
  ASSERT_EQ(loaded->uvs.size(), 2 * loaded->vertexCount());
  EXPECT_FLOAT_EQ(loaded->uvs[0], 0.5f);
  // The shared image is embedded once.
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_EQ(bytes.size(), size);
  const std::string png(io_test::kRedBluePng.begin(), io_test::kRedBluePng.end());
  const size_t first = bytes.find(png);
  ASSERT_NE(first, std::string::npos);
  EXPECT_EQ(bytes.find(png, first + 1), std::string::npos);
}

TEST(GlbWriter, UsesUnsignedIntIndicesForLargeMeshes) {
  TempDir dir;
  kb::Mesh mesh;
  const uint32_t strips = 40000;  // 80002 vertices.
  for (uint32_t i = 0; i <= strips; ++i) {
    mesh.positions.insert(mesh.positions.end(),
                          {float(i) * 1e-4f, 0.0f, 0.0f, float(i) * 1e-4f, 1e-2f, 1e-2f});
  }
  for (uint32_t i = 0; i < strips; ++i) {
    const uint32_t a = 2 * i;
    mesh.indices.insert(mesh.indices.end(), {a, a + 2, a + 1, a + 1, a + 2, a + 3});
    mesh.triangle_material.insert(mesh.triangle_material.end(), {0, 0});
  }
  mesh.materials.emplace_back();
  const std::string path = dir.file("big.glb");
  ASSERT_TRUE(kb::writeModelGlb(mesh, path).ok());
  auto loaded = kb::readGltf(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().message;
  EXPECT_EQ(loaded->triangleCount(), mesh.triangleCount());
  EXPECT_EQ(loaded->vertexCount(), mesh.vertexCount());
}

TEST(GlbWriter, RefusesBadMeshesAndLeavesNoTemporaryFile) {
  TempDir dir;
  EXPECT_FALSE(kb::writeModelGlb(kb::Mesh{}, dir.file("empty.glb")).ok());
  kb::Mesh bad = io_test::boxMesh({0, 0, 0}, {1, 1, 1});
  bad.triangle_material[3] = 7;
  auto status = kb::writeModelGlb(bad, dir.file("bad.glb"));
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("material 7"), std::string::npos);
  auto unwritable =
      kb::writeModelGlb(io_test::boxMesh({0, 0, 0}, {1, 1, 1}), dir.file("no/such/folder/x.glb"));
  ASSERT_FALSE(unwritable.ok());
  EXPECT_NE(unwritable.error().message.find("x.glb"), std::string::npos);
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(GltfLoader, AppliesNodeTransformsAndMaterials) {
  TempDir dir;
  // One triangle (0,0,0) (1,0,0) (0,1,0) as a base64 buffer, instanced by a parent node that
  // translates by (10, 0, 0) and a child that scales by 2.
  const std::string gltf = R"({
    "asset": {"version": "2.0"},
    "scene": 0,
    "scenes": [{"nodes": [0]}],
    "nodes": [{"translation": [10, 0, 0], "children": [1]}, {"scale": [2, 2, 2], "mesh": 0}],
    "meshes": [{"primitives": [{"attributes": {"POSITION": 0}, "material": 0}]}],
    "materials": [{"name": "paint", "pbrMetallicRoughness": {"baseColorFactor": [0.25, 0.5, 0.75, 1]}}],
    "buffers": [{"byteLength": 36, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAA"}],
    "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}],
    "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                   "min": [0, 0, 0], "max": [1, 1, 0]}]
  })";
  const std::string path = dir.write("tri.gltf", gltf);
  auto mesh = kb::readGltf(path);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  EXPECT_EQ(mesh->triangleCount(), 1u);
  const kb::Box3 box = mesh->bounds();
  EXPECT_NEAR(box.min.x, 10, 1e-6);
  EXPECT_NEAR(box.max.x, 12, 1e-6);
  EXPECT_NEAR(box.max.y, 2, 1e-6);
  ASSERT_EQ(mesh->materials.size(), 1u);
  EXPECT_EQ(mesh->materials[0].name, "paint");
  EXPECT_FLOAT_EQ(mesh->materials[0].base_colour[1], 0.5f);
  // Normals computed from the face: +Z.
  ASSERT_EQ(mesh->normals.size(), 9u);
  EXPECT_NEAR(mesh->normals[2], 1.0f, 1e-6);
}

TEST(GltfLoader, RejectsMalformedFileNamingIt) {
  TempDir dir;
  const std::string path = dir.write("broken.gltf", "{ not json");
  auto mesh = kb::readGltf(path);
  ASSERT_FALSE(mesh.ok());
  EXPECT_NE(mesh.error().message.find(path), std::string::npos);
  auto missing = kb::readGltf(dir.file("none.glb"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().message.find("none.glb"), std::string::npos);
}

}  // namespace
}  // namespace kbuild
