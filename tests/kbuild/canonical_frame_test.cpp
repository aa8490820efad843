// Tests of canonicalise(): Sweet Home 3D axes to ours, modelRotation before sizing, the
// bottom-centre origin, per-axis scale, normals under non-uniform scale and mirroring, and the
// errors for meshes that cannot be placed.
#include "kbuild/canonical_frame.h"

#include <gtest/gtest.h>

#include "kbuild/io_test_support.h"

namespace kbuild {
namespace {

CatalogEntry sh3fEntry(double width_m, double depth_m, double height_m) {
  CatalogEntry entry;
  entry.id = "Test#box";
  entry.width_m = width_m;
  entry.depth_m = depth_m;
  entry.height_m = height_m;
  return entry;  // up "y", front "+z": the Sweet Home 3D defaults.
}

void expectBox(const kb::Box3& box, kb::Vec3 lo, kb::Vec3 hi, double tolerance = 1e-6) {
  EXPECT_NEAR(box.min.x, lo.x, tolerance);
  EXPECT_NEAR(box.min.y, lo.y, tolerance);
  EXPECT_NEAR(box.min.z, lo.z, tolerance);
  EXPECT_NEAR(box.max.x, hi.x, tolerance);
  EXPECT_NEAR(box.max.y, hi.y, tolerance);
  EXPECT_NEAR(box.max.z, hi.z, tolerance);
}

/// True when every triangle's winding agrees with its corners' normals (outward faces).
bool windingMatchesNormals(const kb::Mesh& mesh) {
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const uint32_t a = mesh.indices[3 * t], b = mesh.indices[3 * t + 1],
                   c = mesh.indices[3 * t + 2];
    const kb::Vec3 n = kb::cross(mesh.vertex(b) - mesh.vertex(a), mesh.vertex(c) - mesh.vertex(a));
    const kb::Vec3 vn{mesh.normals[3 * a], mesh.normals[3 * a + 1], mesh.normals[3 * a + 2]};
    if (kb::dot(n, vn) <= 0) return false;
    if (std::fabs(kb::dot(n, vn) / kb::length(n) - 1) > 1e-5) return false;  // Also parallel.
  }
  return true;
}

TEST(AxisChange, MapsSweetHome3dAxesToOurs) {
  const auto m = axisChange("y", "+z");
  ASSERT_TRUE(m.has_value());
  // ours = (x, -z, y)
  const std::array<double, 9> expected{1, 0, 0, 0, 0, -1, 0, 1, 0};
  EXPECT_EQ(*m, expected);
  const auto same = axisChange("z", "-y");
  ASSERT_TRUE(same.has_value());
  EXPECT_EQ(*same, (std::array<double, 9>{1, 0, 0, 0, 1, 0, 0, 0, 1}));
  EXPECT_FALSE(axisChange("y", "-y").has_value());
  EXPECT_FALSE(axisChange("w", "+z").has_value());
}

TEST(Canonicalise, MovesSh3fBoxToBottomCentreAndCatalogSize) {
  // OBJ units (cm-ish): 200 wide (x), 100 high (y), 400 deep (z).
  kb::Mesh mesh = io_test::boxMesh({0, 0, 0}, {200, 100, 400});
  ASSERT_TRUE(canonicalise(mesh, sh3fEntry(1.0, 2.0, 0.5)).ok());
  expectBox(mesh.bounds(), {-0.5, -1.0, 0}, {0.5, 1.0, 0.5});
  EXPECT_TRUE(windingMatchesNormals(mesh));
}

TEST(Canonicalise, TurnsTheObjFrontTowardsMinusY) {
  kb::Mesh mesh = io_test::boxMesh({0, 0, 0}, {2, 1, 4});
  // Vertex 0 of the +X face is (2, 0, 0): right, bottom, back in OBJ (front is +Z).
  ASSERT_TRUE(canonicalise(mesh, sh3fEntry(0, 0, 0)).ok());
  const kb::Vec3 p = mesh.vertex(0);
  EXPECT_NEAR(p.x, 1.0, 1e-6);  // Right.
  EXPECT_NEAR(p.y, 2.0, 1e-6);  // Back (+Y).
  EXPECT_NEAR(p.z, 0.0, 1e-6);  // Bottom.
  // The OBJ's +Z face normal (front) now points along -Y; its +Y (top) along +Z.
  const size_t front_face_vertex = 16, top_face_vertex = 8;
  EXPECT_NEAR(mesh.normals[3 * front_face_vertex + 1], -1.0f, 1e-6);
  EXPECT_NEAR(mesh.normals[3 * top_face_vertex + 2], 1.0f, 1e-6);
  // No size given: source units kept as metres.
  expectBox(mesh.bounds(), {-1, -2, 0}, {1, 2, 1});
}

TEST(Canonicalise, AppliesModelRotationBeforeSizing) {
  // Authored Z-up: tall along z (height 3), width 1 (x), depth 2 (y).
  kb::Mesh mesh = io_test::boxMesh({0, 0, 0}, {1, 2, 3});
  CatalogEntry entry = sh3fEntry(0.1, 0.2, 0.9);
  // 90 degrees about X as Sweet Home 3D writes it: source (x, y, z) -> (x, z, -y).
  entry.model_rotation = std::array<double, 9>{1, 0, 0, 0, 0, 1, 0, -1, 0};
  ASSERT_TRUE(canonicalise(mesh, entry).ok());
  expectBox(mesh.bounds(), {-0.05, -0.1, 0}, {0.05, 0.1, 0.9});
  EXPECT_TRUE(windingMatchesNormals(mesh));
  // Without sizes the rotated extents show the mapping: the authored z became our height.
  kb::Mesh unsized = io_test::boxMesh({0, 0, 0}, {1, 2, 3});
  CatalogEntry keep = sh3fEntry(0, 0, 0);
  keep.model_rotation = entry.model_rotation;
  ASSERT_TRUE(canonicalise(unsized, keep).ok());
  expectBox(unsized.bounds(), {-0.5, -1, 0}, {0.5, 1, 3});
}

TEST(Canonicalise, KeepsNormalsPerpendicularUnderNonUniformScale) {
  // A slanted triangle with its true normal, then a strongly non-uniform scale.
  kb::Mesh mesh;
  mesh.positions = {0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 2, 0};
  const kb::Vec3 n = kb::cross(kb::Vec3{1, 0, 0}, kb::Vec3{0, 1, 1}) * (1 / std::sqrt(2.0));
  for (int i = 0; i < 4; ++i) {
    mesh.normals.insert(mesh.normals.end(), {float(n.x), float(n.y), float(n.z)});
  }
  mesh.indices = {0, 1, 2};
  mesh.triangle_material = {0};
  mesh.materials.emplace_back();
  ASSERT_TRUE(canonicalise(mesh, sh3fEntry(5.0, 0.1, 3.0)).ok());
  EXPECT_TRUE(windingMatchesNormals(mesh));
  const double len =
      std::sqrt(mesh.normals[0] * mesh.normals[0] + mesh.normals[1] * mesh.normals[1] +
                mesh.normals[2] * mesh.normals[2]);
  EXPECT_NEAR(len, 1.0, 1e-6);
}

TEST(Canonicalise, FlipsWindingWhenTheRotationMirrors) {
  kb::Mesh mesh = io_test::boxMesh({0, 0, 0}, {1, 1, 1});
  CatalogEntry entry = sh3fEntry(0, 0, 0);
  entry.model_rotation = std::array<double, 9>{-1, 0, 0, 0, 1, 0, 0, 0, 1};  // Mirror in x.
  ASSERT_TRUE(canonicalise(mesh, entry).ok());
  EXPECT_TRUE(windingMatchesNormals(mesh));
}

TEST(Canonicalise, HonoursFolderAxes) {
  // A Z-up model facing +X: its front (+x) must end at -Y and its up at +Z.
  kb::Mesh mesh = io_test::boxMesh({0, 0, 0}, {4, 2, 1});
  CatalogEntry entry = sh3fEntry(0, 0, 0);
  entry.up_axis = "z";
  entry.front_axis = "+x";
  ASSERT_TRUE(canonicalise(mesh, entry).ok());
  // Source x (depth 4) becomes our Y; source y (2) our X.
  expectBox(mesh.bounds(), {-1, -2, 0}, {1, 2, 1});
  EXPECT_NEAR(mesh.normals[1], -1.0f, 1e-6);  // Vertex 0 is on the source +X face.
  EXPECT_TRUE(windingMatchesNormals(mesh));
}

TEST(Canonicalise, RejectsEmptyMesh) {
  kb::Mesh mesh;
  auto status = canonicalise(mesh, sh3fEntry(1, 1, 1));
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("Test#box"), std::string::npos);
}

TEST(Canonicalise, RejectsMeshFlatAlongAnAxisThatMustBeScaled) {
  kb::Mesh mesh;
  mesh.positions = {0, 0, 0, 1, 0, 0, 0, 0, 1};  // In the OBJ's XZ plane: no height.
  mesh.indices = {0, 1, 2};
  mesh.triangle_material = {0};
  const std::vector<float> before = mesh.positions;
  auto status = canonicalise(mesh, sh3fEntry(1, 1, 1));
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("height"), std::string::npos) << status.error().message;
  EXPECT_EQ(mesh.positions, before);
  // Without a height to reach, the flat mesh is fine.
  EXPECT_TRUE(canonicalise(mesh, sh3fEntry(1, 1, 0)).ok());
}

TEST(Canonicalise, RejectsUnknownAxes) {
  kb::Mesh mesh = io_test::boxMesh({0, 0, 0}, {1, 1, 1});
  CatalogEntry entry = sh3fEntry(1, 1, 1);
  entry.front_axis = "+y";  // Parallel to up.
  auto status = canonicalise(mesh, entry);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("perpendicular"), std::string::npos);
}

}  // namespace
}  // namespace kbuild
