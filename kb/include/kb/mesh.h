// The one in-memory triangle mesh of the project, and its materials.
//
// Loaders (OBJ and glTF in kbuild, the model store's GLB files everywhere) fill it; kbuild's
// analysers read it and write it to the model store; generate places, renders and exports it.
// Vertices are de-indexed so that position, normal and UV share one index, which is what glTF
// needs and what the ray caster accepts. The frame is the producer's: a model-store mesh is in
// the model's canonical frame (metres, +Z up, front -Y, origin at the bottom centre,
// geometry.h); a user glTF file read as it is stays in glTF's +Y up (kb/gltf.h says which).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "kb/geometry.h"
#include "kb/texture.h"

namespace kb {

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
  /// The texture decoded for sampling (generate's preview), or null: loaders leave it null,
  /// decodeTextures() fills it.
  std::shared_ptr<const DecodedTexture> decoded;

  /// The colour a flat shader should use: base colour times the texture's mean.
  std::array<float, 3> flatColour() const {
    if (!has_texture_mean) return base_colour;
    return {base_colour[0] * texture_mean[0], base_colour[1] * texture_mean[1],
            base_colour[2] * texture_mean[2]};
  }
};

struct Mesh {
  std::vector<float> positions;      ///< x, y, z per vertex. [m]
  std::vector<float> normals;        ///< x, y, z per vertex, unit, or empty.
  std::vector<float> uvs;            ///< u, v per vertex (glTF convention, v = 0 the image's top), or empty.
  std::vector<uint32_t> indices;     ///< Three per triangle.
  std::vector<uint32_t> triangle_material;  ///< One index into materials per triangle.
  std::vector<Material> materials;

  size_t vertexCount() const { return positions.size() / 3; }
  size_t triangleCount() const { return indices.size() / 3; }
  Vec3 vertex(size_t i) const {
    return {positions[3 * i], positions[3 * i + 1], positions[3 * i + 2]};
  }
  /// The box of the positions (one pass over the vertices: callers in a loop keep the result).
  Box3 bounds() const {
    Box3 box;
    for (size_t i = 0; i < vertexCount(); ++i) box.grow(vertex(i));
    return box;
  }
};

/// Decodes every material's texture (decodeTexture, at most max_side pixels a side) into
/// Material::decoded; a texture that cannot be decoded leaves it null.
void decodeTextures(Mesh& mesh, int max_side);

}  // namespace kb
