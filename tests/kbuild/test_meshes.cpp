// Builders of the kbuild tests' furniture-like meshes (see test_meshes.h).
#include "kbuild/test_meshes.h"

#include <algorithm>

namespace kbuild::test {

namespace {

void ensureMaterial(kb::Mesh& mesh, uint32_t material) {
  while (mesh.materials.size() <= material) {
    mesh.materials.push_back(plainMaterial("grey", {0.6f, 0.6f, 0.6f}));
  }
}

// Appends the quad p0..p3 as two triangles wound counter-clockwise around normal.
void appendFace(kb::Mesh& mesh, const kb::Vec3 (&p)[4], kb::Vec3 normal, uint32_t material) {
  const uint32_t base = static_cast<uint32_t>(mesh.vertexCount());
  for (const kb::Vec3& v : p) {
    mesh.positions.insert(mesh.positions.end(), {static_cast<float>(v.x), static_cast<float>(v.y),
                                                 static_cast<float>(v.z)});
    mesh.normals.insert(
        mesh.normals.end(),
        {static_cast<float>(normal.x), static_cast<float>(normal.y), static_cast<float>(normal.z)});
    mesh.uvs.insert(mesh.uvs.end(), {0.0f, 0.0f});
  }
  const bool ccw = kb::dot(kb::cross(p[1] - p[0], p[2] - p[0]), normal) > 0;
  if (ccw) {
    mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
  } else {
    mesh.indices.insert(mesh.indices.end(), {base, base + 2, base + 1, base, base + 3, base + 2});
  }
  mesh.triangle_material.insert(mesh.triangle_material.end(), {material, material});
}

}  // namespace

kb::Material plainMaterial(const char* name, std::array<float, 3> colour) {
  kb::Material material;
  material.name = name;
  material.base_colour = colour;
  return material;
}

void appendBox(kb::Mesh& mesh, kb::Vec3 lo, kb::Vec3 hi, uint32_t material) {
  ensureMaterial(mesh, material);
  const double x[2] = {lo.x, hi.x}, y[2] = {lo.y, hi.y}, z[2] = {lo.z, hi.z};
  for (int side = 0; side < 2; ++side) {
    const double s = side == 0 ? -1 : 1;
    appendFace(mesh,
               {{x[side], y[0], z[0]},
                {x[side], y[1], z[0]},
                {x[side], y[1], z[1]},
                {x[side], y[0], z[1]}},
               {s, 0, 0}, material);
    appendFace(mesh,
               {{x[0], y[side], z[0]},
                {x[1], y[side], z[0]},
                {x[1], y[side], z[1]},
                {x[0], y[side], z[1]}},
               {0, s, 0}, material);
    appendFace(mesh,
               {{x[0], y[0], z[side]},
                {x[1], y[0], z[side]},
                {x[1], y[1], z[side]},
                {x[0], y[1], z[side]}},
               {0, 0, s}, material);
  }
}

void appendQuad(kb::Mesh& mesh, kb::Vec2 lo, kb::Vec2 hi, double z_m, uint32_t material,
                bool facing_up) {
  ensureMaterial(mesh, material);
  appendFace(mesh, {{lo.x, lo.y, z_m}, {hi.x, lo.y, z_m}, {hi.x, hi.y, z_m}, {lo.x, hi.y, z_m}},
             {0, 0, facing_up ? 1.0 : -1.0}, material);
}

kb::Mesh makeBox(kb::Vec3 size_m) {
  kb::Mesh mesh;
  appendBox(mesh, {-size_m.x / 2, -size_m.y / 2, 0}, {size_m.x / 2, size_m.y / 2, size_m.z});
  return mesh;
}

kb::Mesh makeFloorPlane(double width_m, double depth_m, double z_m) {
  kb::Mesh mesh;
  appendQuad(mesh, {-width_m / 2, -depth_m / 2}, {width_m / 2, depth_m / 2}, z_m);
  return mesh;
}

kb::Mesh makeTable(const TableSpec& spec) {
  kb::Mesh mesh;
  const double hw = spec.width_m / 2, hd = spec.depth_m / 2;
  const double leg_top = spec.height_m - spec.top_thickness_m;
  appendBox(mesh, {-hw, -hd, leg_top}, {hw, hd, spec.height_m});
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const double cx = sx * (hw - spec.leg_m / 2), cy = sy * (hd - spec.leg_m / 2);
      appendBox(mesh, {cx - spec.leg_m / 2, cy - spec.leg_m / 2, 0},
                {cx + spec.leg_m / 2, cy + spec.leg_m / 2, leg_top});
    }
  }
  return mesh;
}

namespace {
// Free height of one compartment.
double compartment(const BookcaseSpec& spec) {
  const double inner = spec.height_m - spec.board_m - spec.plinth_m;
  return inner / std::max(1, spec.shelf_count) - spec.board_m;
}
}  // namespace

kb::Mesh makeBookcase(const BookcaseSpec& spec) {
  kb::Mesh mesh;
  const double hw = spec.width_m / 2, hd = spec.depth_m / 2, b = spec.board_m;
  const double top_bottom = spec.height_m - b;
  appendBox(mesh, {-hw, -hd, 0}, {-hw + b, hd, top_bottom});             // left side
  appendBox(mesh, {hw - b, -hd, 0}, {hw, hd, top_bottom});               // right side
  appendBox(mesh, {-hw, -hd, top_bottom}, {hw, hd, spec.height_m});      // top
  appendBox(mesh, {-hw + b, hd - b, 0}, {hw - b, hd, top_bottom});       // back
  appendBox(mesh, {-hw + b, -hd, 0}, {hw - b, -hd + b, spec.plinth_m});  // kick plate
  for (double top : bookcaseShelfHeights(spec)) {
    appendBox(mesh, {-hw + b, -hd, top - b}, {hw - b, hd - b, top});
  }
  return mesh;
}

std::vector<double> bookcaseShelfHeights(const BookcaseSpec& spec) {
  std::vector<double> heights;
  for (int k = 0; k < spec.shelf_count; ++k) {
    heights.push_back(spec.plinth_m + k * (compartment(spec) + spec.board_m) + spec.board_m);
  }
  return heights;
}

double bookcaseShelfClearance(const BookcaseSpec& spec) { return compartment(spec); }

double bookcaseShelfArea(const BookcaseSpec& spec) {
  return (spec.width_m - 2 * spec.board_m) * (spec.depth_m - spec.board_m);
}

kb::Mesh makeChair(const ChairSpec& spec) {
  kb::Mesh mesh;
  const double hw = spec.width_m / 2, hd = spec.depth_m / 2, l = spec.leg_m;
  const double seat_bottom = spec.seat_height_m - spec.seat_thickness_m;
  for (double sx : {-1.0, 1.0}) {
    for (double sy : {-1.0, 1.0}) {
      const double cx = sx * (hw - l / 2), cy = sy * (hd - l / 2);
      appendBox(mesh, {cx - l / 2, cy - l / 2, 0}, {cx + l / 2, cy + l / 2, seat_bottom});
    }
  }
  appendBox(mesh, {-hw, -hd, seat_bottom}, {hw, hd, spec.seat_height_m});
  appendBox(mesh, {-hw, hd - spec.back_thickness_m, spec.seat_height_m},
            {hw, hd, spec.back_height_m});
  return mesh;
}

kb::Mesh makeSofa(const SofaSpec& spec) {
  kb::Mesh mesh;
  const double hw = spec.width_m / 2, hd = spec.depth_m / 2, a = spec.arm_width_m;
  appendBox(mesh, {-hw + a, -hd, 0}, {hw - a, hd, spec.base_height_m});  // base
  appendBox(mesh, {-hw + a, hd - spec.back_depth_m, spec.base_height_m},
            {hw - a, hd, spec.height_m});
  appendBox(mesh, {-hw, -hd, 0}, {-hw + a, hd, spec.arm_height_m});  // arms
  appendBox(mesh, {hw - a, -hd, 0}, {hw, hd, spec.arm_height_m});
  const int n = std::max(1, spec.cushion_count);
  const double inner = spec.width_m - 2 * a;
  const double cushion_w = (inner - (n - 1) * spec.cushion_gap_m) / n;
  for (int k = 0; k < n; ++k) {
    const double x0 = -hw + a + k * (cushion_w + spec.cushion_gap_m);
    appendBox(mesh, {x0, -hd, spec.base_height_m},
              {x0 + cushion_w, hd - spec.back_depth_m, spec.base_height_m + spec.cushion_m});
  }
  return mesh;
}

void flipWinding(kb::Mesh& mesh) {
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    std::swap(mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]);
  }
  for (float& n : mesh.normals) n = -n;
}

void doubleFaces(kb::Mesh& mesh) {
  const size_t count = mesh.triangleCount();
  for (size_t t = 0; t < count; ++t) {
    mesh.indices.insert(mesh.indices.end(),
                        {mesh.indices[3 * t], mesh.indices[3 * t + 2], mesh.indices[3 * t + 1]});
    mesh.triangle_material.push_back(mesh.triangle_material[t]);
  }
}

}  // namespace kbuild::test
