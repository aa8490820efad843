// canonicalise(): composes rotation, axis change and scale into one 3x3 matrix in double
// precision, measures the bounds once through it, then rewrites positions and normals in one
// pass each.
#include "kbuild/canonical_frame.h"

#include <cmath>

namespace kbuild {

namespace {

using Matrix3 = std::array<double, 9>;  // Row-major.

Matrix3 multiply(const Matrix3& a, const Matrix3& b) {
  Matrix3 c{};
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) {
      double sum = 0;
      for (int j = 0; j < 3; ++j) sum += a[3 * r + j] * b[3 * j + k];
      c[3 * r + k] = sum;
    }
  }
  return c;
}

double determinant(const Matrix3& m) {
  return m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
         m[2] * (m[3] * m[7] - m[4] * m[6]);
}

/// The cofactor matrix: det(m) times the inverse-transpose, which is all normals need.
Matrix3 cofactor(const Matrix3& m) {
  return {m[4] * m[8] - m[5] * m[7], m[5] * m[6] - m[3] * m[8], m[3] * m[7] - m[4] * m[6],
          m[2] * m[7] - m[1] * m[8], m[0] * m[8] - m[2] * m[6], m[1] * m[6] - m[0] * m[7],
          m[1] * m[5] - m[2] * m[4], m[2] * m[3] - m[0] * m[5], m[0] * m[4] - m[1] * m[3]};
}

/// "+x", "-z", "y" (meaning "+y") ... as a unit vector.
std::optional<kb::Vec3> axisVector(std::string name) {
  double sign = 1;
  if (!name.empty() && (name[0] == '+' || name[0] == '-')) {
    sign = name[0] == '-' ? -1 : 1;
    name.erase(0, 1);
  }
  if (name == "x" || name == "X") return kb::Vec3{sign, 0, 0};
  if (name == "y" || name == "Y") return kb::Vec3{0, sign, 0};
  if (name == "z" || name == "Z") return kb::Vec3{0, 0, sign};
  return std::nullopt;
}

}  // namespace

std::optional<std::array<double, 9>> axisChange(const std::string& up_axis,
                                                const std::string& front_axis) {
  std::optional<kb::Vec3> up = axisVector(up_axis);
  std::optional<kb::Vec3> front = axisVector(front_axis);
  if (!up || !front || std::fabs(kb::dot(*up, *front)) > 0.5) return std::nullopt;
  // Canonical right = up x front; rows map a source vector to (right, -front, up) components.
  const kb::Vec3 right = kb::cross(*up, *front);
  return Matrix3{right.x, right.y, right.z, -front->x, -front->y, -front->z, up->x, up->y, up->z};
}

kb::Status canonicalise(kb::Mesh& mesh, const CatalogEntry& entry) {
  const std::string what = "model '" + entry.id + "'";
  if (mesh.vertexCount() == 0 || mesh.triangleCount() == 0) {
    return kb::fail("cannot place " + what + " in the canonical frame: its mesh is empty");
  }
  std::optional<Matrix3> axes = axisChange(entry.up_axis, entry.front_axis);
  if (!axes) {
    return kb::fail("cannot place " + what + ": up axis '" + entry.up_axis + "' and front '" +
                    entry.front_axis + "' are not two perpendicular axes (up y or z, front " +
                    "+x -x +y -y +z -z)");
  }
  Matrix3 m = *axes;
  if (entry.model_rotation) {
    if (std::fabs(determinant(*entry.model_rotation)) < 1e-9) {
      return kb::fail("cannot place " + what + ": its modelRotation is singular");
    }
    m = multiply(m, *entry.model_rotation);
  }

  // Bounds after rotation, to find the scale.
  kb::Box3 box;
  const size_t n = mesh.vertexCount();
  for (size_t i = 0; i < n; ++i) {
    const double x = mesh.positions[3 * i], y = mesh.positions[3 * i + 1],
                 z = mesh.positions[3 * i + 2];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      return kb::fail("cannot place " + what + ": vertex " + std::to_string(i) +
                      " has a non-finite coordinate");
    }
    box.grow({m[0] * x + m[1] * y + m[2] * z, m[3] * x + m[4] * y + m[5] * z,
              m[6] * x + m[7] * y + m[8] * z});
  }
  const kb::Vec3 size = box.size();
  const double targets[3] = {entry.width_m, entry.depth_m, entry.height_m};
  const double extents[3] = {size.x, size.y, size.z};
  const char* axis_names[3] = {"width (X)", "depth (Y)", "height (Z)"};
  const double largest = std::max({extents[0], extents[1], extents[2]});
  double scale[3] = {1, 1, 1};
  for (int a = 0; a < 3; ++a) {
    if (!(targets[a] > 0)) continue;
    if (!(extents[a] > 1e-9 * std::max(1.0, largest))) {
      return kb::fail("cannot place " + what + ": its mesh is flat along the " + axis_names[a] +
                      " axis, so it cannot be scaled to " + std::to_string(targets[a]) + " m");
    }
    scale[a] = targets[a] / extents[a];
  }
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) m[3 * r + k] *= scale[r];
  }
  const kb::Vec3 offset{-(box.centre().x * scale[0]), -(box.centre().y * scale[1]),
                        -(box.min.z * scale[2])};

  // Positions.
  for (size_t i = 0; i < n; ++i) {
    float* p = &mesh.positions[3 * i];
    const double x = p[0], y = p[1], z = p[2];
    p[0] = static_cast<float>(m[0] * x + m[1] * y + m[2] * z + offset.x);
    p[1] = static_cast<float>(m[3] * x + m[4] * y + m[5] * z + offset.y);
    p[2] = static_cast<float>(m[6] * x + m[7] * y + m[8] * z + offset.z);
  }

  // Normals: inverse-transpose (the cofactor matrix up to a positive factor when det > 0).
  const double det = determinant(m);
  if (mesh.normals.size() == mesh.positions.size()) {
    Matrix3 c = cofactor(m);
    if (det < 0) {
      for (double& value : c) value = -value;
    }
    for (size_t i = 0; i < n; ++i) {
      float* p = &mesh.normals[3 * i];
      const double x = p[0], y = p[1], z = p[2];
      const double nx = c[0] * x + c[1] * y + c[2] * z, ny = c[3] * x + c[4] * y + c[5] * z,
                   nz = c[6] * x + c[7] * y + c[8] * z;
      const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
      if (len > 0 && std::isfinite(len)) {
        p[0] = static_cast<float>(nx / len);
        p[1] = static_cast<float>(ny / len);
        p[2] = static_cast<float>(nz / len);
      }
    }
  }

  // A mirroring map turns faces inside out: swap two corners to keep them outward.
  if (det < 0) {
    for (size_t t = 0; t + 2 < mesh.indices.size(); t += 3)
      std::swap(mesh.indices[t + 1], mesh.indices[t + 2]);
  }
  return kb::ok();
}

}  // namespace kbuild
