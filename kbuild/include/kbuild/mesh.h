// An indexed triangle mesh with per-triangle materials: the one in-memory mesh of kbuild.
//
// Loaders (OBJ, glTF, procedural) produce it, the canonicaliser moves it into the model's
// canonical frame (metres, +Z up, front -Y, origin at the bottom centre), the analysers read
// it and the GLB writer stores it. Vertices are de-indexed so that position, normal and UV
// share one index; that is what glTF needs and what the ray caster accepts.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "kb/geometry.h"

namespace kbuild {

struct Material {
  std::string name;
  /// Linear-ish RGB in [0, 1] as given by the source (MTL Kd, glTF baseColorFactor).
  std::array<float, 3> base_colour{0.8f, 0.8f, 0.8f};
  float opacity = 1.0f;
  /// Encoded image (PNG or JPEG bytes) when the source has a diffuse texture, else empty.
  std::vector<unsigned char> texture_bytes;
  std::string texture_name;  ///< The texture's file name, for messages and the GLB.
  std::string texture_mime;  ///< "image/png" or "image/jpeg".
  /// Mean colour of the texture in [0, 1], filled by the loader when it decodes the texture.
  std::array<float, 3> texture_mean{1.0f, 1.0f, 1.0f};
  bool has_texture_mean = false;
};

struct Mesh {
  std::vector<float> positions;      ///< x, y, z per vertex.
  std::vector<float> normals;        ///< x, y, z per vertex, or empty.
  std::vector<float> uvs;            ///< u, v per vertex, or empty.
  std::vector<uint32_t> indices;     ///< Three per triangle.
  std::vector<uint32_t> triangle_material;  ///< One index into materials per triangle.
  std::vector<Material> materials;

  size_t vertexCount() const { return positions.size() / 3; }
  size_t triangleCount() const { return indices.size() / 3; }
  kb::Vec3 vertex(size_t i) const {
    return {positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]};
  }
  kb::Box3 bounds() const {
    kb::Box3 box;
    for (size_t i = 0; i < vertexCount(); ++i) box.grow(vertex(i));
    return box;
  }
};

}  // namespace kbuild
