// Plain geometric value types shared by every part of the project.
//
// Frame convention (written once, in docs/conventions.md): metres, right-handed, +Z up. A
// model's canonical frame has its origin at the bottom centre of its bounding box, +Z up and
// its front facing -Y (a viewer standing in front of it looks along +Y); +X is the viewer's
// right. Converters at every boundary (OBJ and glTF are +Y up) translate into this frame.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace kb {

/// pi, the one definition of the project.
inline constexpr double kPi = 3.14159265358979323846;

struct Vec2 {
  double x = 0, y = 0;
};

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(Vec3 a, double s) { return {a.x * s, a.y * s, a.z * s}; }
inline double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline Vec3 cross(Vec3 a, Vec3 b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(Vec3 a) { return std::sqrt(dot(a, a)); }

/// Axis-aligned box. An empty box has min > max; grow() makes it valid.
struct Box3 {
  Vec3 min{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
           std::numeric_limits<double>::infinity()};
  Vec3 max{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
           -std::numeric_limits<double>::infinity()};

  bool empty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
  void grow(Vec3 p) {
    min = {std::min(min.x, p.x), std::min(min.y, p.y), std::min(min.z, p.z)};
    max = {std::max(max.x, p.x), std::max(max.y, p.y), std::max(max.z, p.z)};
  }
  Vec3 size() const { return empty() ? Vec3{} : max - min; }
  Vec3 centre() const { return (min + max) * 0.5; }
};

/// A simple polygon in a horizontal plane, counter-clockwise seen from above (+Z).
using Polygon2 = std::vector<Vec2>;

}  // namespace kb
