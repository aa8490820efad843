// Tests of the mesh repair and the collision mesh (kbuild/mesh_repair.h) on meshes built
// inline: welding (and the seams it keeps), dropped faces, orientation per component, faces
// the halfedge structure refuses, and decimation of a dense sphere and a dense sheet.
#include "kbuild/mesh_repair.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "kbuild/io_test_support.h"

namespace kbuild {
namespace {

/// The triangles of `mesh` as separate corners: every corner its own vertex, no normals.
kb::Mesh deIndexed(const kb::Mesh& mesh) {
  kb::Mesh out;
  for (uint32_t i : mesh.indices) {
    out.indices.push_back(static_cast<uint32_t>(out.vertexCount()));
    out.positions.insert(out.positions.end(), &mesh.positions[3 * i], &mesh.positions[3 * i] + 3);
  }
  out.triangle_material = mesh.triangle_material;
  out.materials = mesh.materials;
  return out;
}

/// A unit cube [0, 1]^3 with 36 corners (12 triangles, outward), no normals.
kb::Mesh soupCube(kb::Vec3 lo = {0, 0, 0}, kb::Vec3 hi = {1, 1, 1}) {
  return deIndexed(io_test::boxMesh(lo, hi));
}

void reverse(kb::Mesh& mesh, size_t t) { std::swap(mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]); }

kb::Vec3 corner(const kb::Mesh& m, size_t t, size_t k) { return m.vertex(m.indices[3 * t + k]); }

/// Triangles whose winding normal points away from `centre`.
int outwardTriangles(const kb::Mesh& m, kb::Vec3 centre) {
  int outward = 0;
  for (size_t t = 0; t < m.triangleCount(); ++t) {
    const kb::Vec3 a = corner(m, t, 0), b = corner(m, t, 1), c = corner(m, t, 2);
    const kb::Vec3 mid = (a + b + c) * (1.0 / 3);
    outward += kb::dot(kb::cross(b - a, c - a), mid - centre) > 0 ? 1 : 0;
  }
  return outward;
}

TEST(MeshRepair, WeldsADuplicatedVertexCubeToEightVerticesAndTwelveFaces) {
  kb::Mesh cube = soupCube();
  ASSERT_EQ(cube.vertexCount(), 36u);
  const MeshRepairCounts counts = repairMesh(cube);
  EXPECT_EQ(cube.vertexCount(), 8u);
  EXPECT_EQ(cube.triangleCount(), 12u);
  EXPECT_EQ(counts.vertices_welded, 28);
  EXPECT_EQ(counts.triangles_before, 12);
  EXPECT_EQ(counts.triangles_after, 12);
  EXPECT_EQ(counts.facesDropped() + counts.faces_flipped + counts.nonmanifold_faces, 0);
  EXPECT_EQ(counts.components, 1);
  EXPECT_EQ(outwardTriangles(cube, {0.5, 0.5, 0.5}), 12);
}

TEST(MeshRepair, KeepsVerticesApartWhereTheirNormalsDiffer) {
  kb::Mesh cube = io_test::boxMesh({0, 0, 0}, {1, 1, 1});  // 24 vertices, a normal per face
  const MeshRepairCounts counts = repairMesh(cube);
  EXPECT_EQ(cube.vertexCount(), 24u) << "the hard edges are shading seams";
  EXPECT_EQ(counts.vertices_welded, 0);
  EXPECT_EQ(counts.components, 1) << "but the faces are joined by position";
}

TEST(MeshRepair, KeepsAUvSeamButWeldsVerticesWhoseUvsAgree) {
  // Two quads side by side sharing the edge x = 1: on the left one the seam's UVs end at
  // u = 1, on the right one they start again at u = 0 (a texture seam). Shared corners within
  // each quad are duplicated with equal UVs.
  kb::Mesh m;
  auto corner = [&](float x, float y, float u, float v) {
    m.positions.insert(m.positions.end(), {x, y, 0});
    m.uvs.insert(m.uvs.end(), {u, v});
    m.indices.push_back(static_cast<uint32_t>(m.vertexCount() - 1));
  };
  for (float x0 : {0.0f, 1.0f}) {
    const float u0 = 0, u1 = 1;
    corner(x0, 0, u0, 0), corner(x0 + 1, 0, u1, 0), corner(x0 + 1, 1, u1, 1);
    corner(x0, 0, u0, 0), corner(x0 + 1, 1, u1, 1), corner(x0, 1, u0, 1);
  }
  m.triangle_material.assign(4, 0);
  m.materials.emplace_back();
  const MeshRepairCounts counts = repairMesh(m);
  EXPECT_EQ(m.vertexCount(), 8u) << "4 per quad: the seam's two points keep both UVs";
  EXPECT_EQ(counts.vertices_welded, 4);
  EXPECT_EQ(counts.components, 1) << "the quads still join across the seam";
}

TEST(MeshRepair, WeldsWithinTheToleranceOnly) {
  kb::Mesh cube = soupCube();
  cube.positions[0] += 1e-7f;  // float noise: the same point
  kb::Mesh apart = soupCube();
  apart.positions[0] += 1e-3f;  // 1 mm on a 1.7 m diagonal: a point of its own
  repairMesh(cube);
  repairMesh(apart);
  EXPECT_EQ(cube.vertexCount(), 8u);
  EXPECT_EQ(apart.vertexCount(), 9u);
}

TEST(MeshRepair, DropsDegenerateAndDuplicateFaces) {
  kb::Mesh m = soupCube();
  auto add = [&](std::initializer_list<kb::Vec3> corners) {
    for (const kb::Vec3& p : corners) {
      m.positions.insert(m.positions.end(), {float(p.x), float(p.y), float(p.z)});
      m.indices.push_back(static_cast<uint32_t>(m.vertexCount() - 1));
    }
    m.triangle_material.push_back(0);
  };
  add({{0, 0, 0}, {1, 0, 0}, {0.5, 0, 0}});  // three corners on a line: no area
  add({{0, 0, 0}, {0, 0, 0}, {1, 1, 1}});    // two corners on one point
  for (size_t k = 0; k < 3; ++k) m.indices.push_back(m.indices[k]);  // a copy of triangle 0
  m.triangle_material.push_back(0);
  for (size_t k : {0, 2, 1}) m.indices.push_back(m.indices[3 + k]);  // triangle 1 reversed
  m.triangle_material.push_back(0);
  ASSERT_EQ(m.triangleCount(), 16u);

  const MeshRepairCounts counts = repairMesh(m);
  EXPECT_EQ(counts.degenerate_faces, 2);
  EXPECT_EQ(counts.duplicate_faces, 2);
  EXPECT_EQ(counts.triangles_after, 12);
  EXPECT_EQ(m.triangleCount(), 12u);
  EXPECT_EQ(m.vertexCount(), 8u) << "the degenerate faces' own corners are gone";
  EXPECT_EQ(counts.nonmanifold_faces, 0);
}

TEST(MeshRepair, KeepsACoincidentFaceOfAnotherMaterialAsSeparateGeometry) {
  kb::Mesh m = soupCube();
  m.materials.push_back(io_test::boxMesh({0, 0, 0}, {1, 1, 1}).materials[0]);
  for (size_t k = 0; k < 3; ++k) m.indices.push_back(m.indices[k]);  // a decal on face 0
  m.triangle_material.push_back(1);
  const MeshRepairCounts counts = repairMesh(m);
  EXPECT_EQ(counts.duplicate_faces, 0);
  EXPECT_EQ(m.triangleCount(), 13u);
  EXPECT_EQ(counts.nonmanifold_faces, 1) << "its edges already have two faces each";
}

TEST(MeshRepair, FlipsTheOneFlippedFaceOfACubeSoAllFaceOutwards) {
  for (size_t bad : {0, 5, 11}) {
    kb::Mesh cube = soupCube();
    reverse(cube, bad);
    ASSERT_EQ(outwardTriangles(cube, {0.5, 0.5, 0.5}), 11);
    const MeshRepairCounts counts = repairMesh(cube);
    EXPECT_EQ(counts.faces_flipped, 1) << "triangle " << bad;
    EXPECT_EQ(counts.nonmanifold_faces, 0);
    EXPECT_EQ(outwardTriangles(cube, {0.5, 0.5, 0.5}), 12) << "triangle " << bad;
  }
}

TEST(MeshRepair, TurnsAnInsideOutCubeOutwards) {
  kb::Mesh cube = soupCube();
  for (size_t t = 0; t < 12; ++t) reverse(cube, t);
  const MeshRepairCounts counts = repairMesh(cube);
  EXPECT_EQ(counts.faces_flipped, 12);
  EXPECT_EQ(outwardTriangles(cube, {0.5, 0.5, 0.5}), 12);
}

TEST(MeshRepair, OrientsEachComponentOnItsOwn) {
  kb::Mesh a = soupCube({0, 0, 0}, {1, 1, 1}), b = soupCube({2, 0, 0}, {3, 1, 1});
  reverse(a, 3);
  for (size_t t = 0; t < 12; ++t) reverse(b, t);
  kb::Mesh both = a;
  const uint32_t base = static_cast<uint32_t>(both.vertexCount());
  both.positions.insert(both.positions.end(), b.positions.begin(), b.positions.end());
  for (uint32_t i : b.indices) both.indices.push_back(base + i);
  both.triangle_material.insert(both.triangle_material.end(), 12, 0);
  const MeshRepairCounts counts = repairMesh(both);
  EXPECT_EQ(counts.components, 2);
  EXPECT_EQ(counts.faces_flipped, 13);
  kb::Mesh left = both, right = both;
  left.indices.resize(36);
  right.indices.erase(right.indices.begin(), right.indices.begin() + 36);
  EXPECT_EQ(outwardTriangles(left, {0.5, 0.5, 0.5}), 12);
  EXPECT_EQ(outwardTriangles(right, {2.5, 0.5, 0.5}), 12);
}

TEST(MeshRepair, AnOpenSheetKeepsTheWindingMostOfItsFacesHave) {
  kb::Mesh sheet;
  for (int i = 0; i < 3; ++i) {  // three quads in a row, facing +Z, one triangle reversed
    const float x = static_cast<float>(i);
    sheet.positions.insert(sheet.positions.end(), {x, 0, 0, x + 1, 0, 0, x + 1, 1, 0, x, 1, 0});
    const uint32_t v = static_cast<uint32_t>(4 * i);
    sheet.indices.insert(sheet.indices.end(), {v, v + 1, v + 2, v, v + 2, v + 3});
  }
  sheet.triangle_material.assign(6, 0);
  reverse(sheet, 0);
  const MeshRepairCounts counts = repairMesh(sheet);
  EXPECT_EQ(counts.faces_flipped, 1);
  for (size_t t = 0; t < sheet.triangleCount(); ++t) {
    const kb::Vec3 a = corner(sheet, t, 0), b = corner(sheet, t, 1), c = corner(sheet, t, 2);
    EXPECT_GT(kb::cross(b - a, c - a).z, 0) << "triangle " << t;
  }
}

TEST(MeshRepair, AFlippedFaceWhoseNormalsFollowedItsWrongWindingGetsThemNegated) {
  kb::Mesh cube = io_test::boxMesh({0, 0, 0}, {1, 1, 1});
  // Face 0 (two triangles, own vertices 0..3) wound and shaded inwards.
  for (size_t t : {0, 1}) reverse(cube, t);
  for (size_t v = 0; v < 4; ++v)
    for (size_t c = 0; c < 3; ++c) cube.normals[3 * v + c] *= -1;
  const MeshRepairCounts counts = repairMesh(cube);
  EXPECT_EQ(counts.faces_flipped, 2);
  for (size_t t = 0; t < cube.triangleCount(); ++t) {
    const kb::Vec3 a = corner(cube, t, 0), b = corner(cube, t, 1), c = corner(cube, t, 2);
    const kb::Vec3 face = kb::cross(b - a, c - a);
    for (size_t k = 0; k < 3; ++k) {
      const float* n = &cube.normals[3 * cube.indices[3 * t + k]];
      EXPECT_GT(n[0] * face.x + n[1] * face.y + n[2] * face.z, 0) << "triangle " << t;
    }
  }
  EXPECT_EQ(cube.vertexCount(), 24u) << "the inward-shaded copies are gone";
}

TEST(MeshRepair, KeepsEveryFaceOfANonManifoldInput) {
  // A fin: three triangles on one edge; and a second cube touching the first at one corner.
  kb::Mesh m = soupCube();
  auto add = [&](std::initializer_list<kb::Vec3> corners) {
    for (const kb::Vec3& p : corners) {
      m.positions.insert(m.positions.end(), {float(p.x), float(p.y), float(p.z)});
      m.indices.push_back(static_cast<uint32_t>(m.vertexCount() - 1));
    }
    m.triangle_material.push_back(0);
  };
  add({{1, 0, 1}, {1, 1, 1}, {2, 0.5, 1.5}});  // on the cube's top right edge: its third face
  const kb::Mesh other = soupCube({1, 1, 1}, {2, 2, 2});
  const uint32_t base = static_cast<uint32_t>(m.vertexCount());
  m.positions.insert(m.positions.end(), other.positions.begin(), other.positions.end());
  for (uint32_t i : other.indices) m.indices.push_back(base + i);
  m.triangle_material.insert(m.triangle_material.end(), 12, 0);
  ASSERT_EQ(m.triangleCount(), 25u);

  const MeshRepairCounts counts = repairMesh(m);
  EXPECT_EQ(m.triangleCount(), 25u) << "no face is lost";
  EXPECT_EQ(counts.triangles_after, 25);
  EXPECT_GE(counts.nonmanifold_faces, 1);
  EXPECT_EQ(counts.faces_flipped, 0);
  kb::Mesh first = m, second = m;  // triangles keep their order: 12 of the cube, the fin, 12
  first.indices.resize(36);
  second.indices.erase(second.indices.begin(), second.indices.begin() + 39);
  EXPECT_EQ(outwardTriangles(first, {0.5, 0.5, 0.5}), 12);
  EXPECT_EQ(outwardTriangles(second, {1.5, 1.5, 1.5}), 12);
}

TEST(MeshRepair, LeavesAnEmptyMeshAlone) {
  kb::Mesh empty;
  const MeshRepairCounts counts = repairMesh(empty);
  EXPECT_EQ(counts.triangles_before, 0);
  EXPECT_FALSE(counts.anything());
}

/// A UV sphere of `segments` x `rings` (2 * segments * (rings - 1) triangles), de-indexed.
kb::Mesh sphere(double radius, int segments, int rings) {
  kb::Mesh indexed;
  auto at = [&](int ring, int segment) -> uint32_t {
    if (ring == 0) return 0;
    if (ring == rings) return 1;
    return static_cast<uint32_t>(2 + (ring - 1) * segments + segment % segments);
  };
  indexed.positions.insert(indexed.positions.end(), {0, 0, float(radius)});
  indexed.positions.insert(indexed.positions.end(), {0, 0, float(-radius)});
  for (int r = 1; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const double theta = kb::kPi * r / rings, phi = 2 * kb::kPi * s / segments;
      indexed.positions.insert(
          indexed.positions.end(),
          {float(radius * std::sin(theta) * std::cos(phi)),
           float(radius * std::sin(theta) * std::sin(phi)), float(radius * std::cos(theta))});
    }
  }
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const uint32_t a = at(r, s), b = at(r + 1, s), c = at(r + 1, s + 1), d = at(r, s + 1);
      if (r != rings - 1) indexed.indices.insert(indexed.indices.end(), {a, b, c});
      if (r != 0) indexed.indices.insert(indexed.indices.end(), {a, c, d});
    }
  }
  indexed.triangle_material.assign(indexed.triangleCount(), 0);
  indexed.materials.emplace_back();
  return deIndexed(indexed);
}

TEST(CollisionMesh, DecimatesADenseSphereBelowTheTargetAndKeepsItsBounds) {
  kb::Mesh ball = sphere(0.5, 100, 101);
  ASSERT_EQ(ball.triangleCount(), 20000u);
  repairMesh(ball);
  auto collision = collisionMesh(ball);
  ASSERT_TRUE(collision.ok()) << collision.error().message;
  ASSERT_TRUE(collision->has_value());
  const kb::Mesh& c = **collision;
  EXPECT_LE(c.triangleCount(), static_cast<size_t>(kCollisionMeshTarget));
  EXPECT_GT(c.triangleCount(), 500u);
  const kb::Box3 full = ball.bounds(), low = c.bounds();
  for (double d : {low.min.x - full.min.x, low.min.y - full.min.y, low.min.z - full.min.z,
                   low.max.x - full.max.x, low.max.y - full.max.y, low.max.z - full.max.z}) {
    EXPECT_LE(std::abs(d), 0.01 * 1.0) << "within 1% of the 1 m extent";
  }
  for (size_t v = 0; v < c.vertexCount(); ++v) {
    EXPECT_NEAR(kb::length(c.vertex(v)), 0.5, 1e-5) << "decimation keeps vertices where they were";
  }
  EXPECT_EQ(c.triangle_material.size(), c.triangleCount());
}

TEST(CollisionMesh, ADenseFlatSheetKeepsItsOutlineExactly) {
  kb::Mesh sheet;  // 100 x 60 quads over 2 m x 1.2 m: 12,000 triangles
  const int nx = 100, ny = 60;
  for (int j = 0; j <= ny; ++j) {
    for (int i = 0; i <= nx; ++i) {
      sheet.positions.insert(sheet.positions.end(), {0.02f * i, 0.02f * j, 0});
    }
  }
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const uint32_t a = static_cast<uint32_t>(j * (nx + 1) + i), b = a + 1,
                     c = a + static_cast<uint32_t>(nx + 1) + 1, d = c - 1;
      sheet.indices.insert(sheet.indices.end(), {a, b, c, a, c, d});
    }
  }
  sheet.triangle_material.assign(sheet.triangleCount(), 0);
  auto collision = collisionMesh(sheet);
  ASSERT_TRUE(collision.ok() && collision->has_value());
  EXPECT_LE((*collision)->triangleCount(), static_cast<size_t>(kCollisionMeshTarget));
  const kb::Box3 full = sheet.bounds(), low = (*collision)->bounds();
  EXPECT_EQ(low.min.x, full.min.x);
  EXPECT_EQ(low.max.x, full.max.x);
  EXPECT_EQ(low.min.y, full.min.y);
  EXPECT_EQ(low.max.y, full.max.y);
  double area = 0;
  const kb::Mesh& c = **collision;
  for (size_t t = 0; t < c.triangleCount(); ++t) {
    area += 0.5 * kb::length(kb::cross(corner(c, t, 1) - corner(c, t, 0),
                                       corner(c, t, 2) - corner(c, t, 0)));
  }
  EXPECT_NEAR(area, 2.0 * 1.2, 0.02) << "no corner of the sheet was cut off";
}

TEST(CollisionMesh, ALightMeshIsItsOwnCollisionMesh) {
  kb::Mesh cube = soupCube();
  repairMesh(cube);
  auto collision = collisionMesh(cube);
  ASSERT_TRUE(collision.ok());
  EXPECT_FALSE(collision->has_value());
}

}  // namespace
}  // namespace kbuild
