// The meshes of the KB's model store as generate uses them: triangles in the model's canonical
// frame (+Z up, front -Y) with per-triangle materials, loaded once per model and shared by the
// renderer, the GLB writer and the visibility rays.
//
// The store's GLB files are +Y up (gltf = (x, z, -y)); the loader converts to the canonical
// frame and keeps the encoded base-colour textures (for the GLB writer) and their mean colour
// (for the renderer's flat shading).
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "kb/geometry.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

/// A decoded base-colour texture for the preview: 8-bit sRGB, at most kMaxSide a side.
struct TextureImage {
  static constexpr int kMaxSide = 512;
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  ///< Row-major from the image's top row.
  /// The texel at (u, v), wrapped (REPEAT), glTF convention (v = 0 the top row), sRGB in [0, 1].
  std::array<float, 3> at(double u, double v) const;
};

struct MeshMaterial {
  std::string name;
  std::array<float, 3> base_colour{0.8f, 0.8f, 0.8f};  ///< Linear RGB in 0..1.
  float opacity = 1;
  bool has_texture_mean = false;
  std::array<float, 3> texture_mean{1, 1, 1};  ///< Mean of the base-colour texture, 0..1.
  std::string texture_mime;                    ///< "image/png" or "image/jpeg", or empty.
  std::vector<unsigned char> texture_bytes;    ///< The encoded texture, or empty.
  std::shared_ptr<const TextureImage> texture;  ///< The same, decoded for the preview, or null.

  /// The colour a flat shader should use: base colour times the texture's mean.
  std::array<float, 3> flatColour() const;
};

struct ModelMesh {
  std::vector<float> positions;             ///< x, y, z per vertex, canonical frame. [m]
  std::vector<float> normals;               ///< Per vertex, unit, or empty.
  std::vector<float> uvs;                   ///< Per vertex, or empty.
  std::vector<uint32_t> indices;            ///< Three per triangle.
  std::vector<uint32_t> triangle_material;  ///< Index into materials, one per triangle.
  std::vector<MeshMaterial> materials;
  kb::Box3 bounds;  ///< Of the positions. [m]

  size_t vertexCount() const { return positions.size() / 3; }
  size_t triangleCount() const { return indices.size() / 3; }
};

/// Loads a GLB or glTF file of the model store into the canonical frame. Errors: unreadable or
/// malformed file, no triangles (the message names the file).
kb::Result<ModelMesh> loadModelGlb(const std::string& path);

/// A unit box, [-0.5, 0.5] x [-0.5, 0.5] x [0, 1], one material of the given colour.
ModelMesh unitBoxMesh(std::array<float, 3> colour);

/// A colour for a stand-in box, derived from its category (stable, muted).
std::array<float, 3> categoryColour(const std::string& category);

/// Loaded meshes by (KB path, model id). Thread-safe; meshes are immutable once loaded.
class ModelMeshCache {
 public:
  /// The mesh of a model. Errors: the model is not in the KB, has no mesh path, or its file
  /// cannot be loaded. A failure is not cached (a later call tries again).
  kb::Result<std::shared_ptr<const ModelMesh>> get(const kb::KnowledgeBase& kb,
                                                   const std::string& model_id);
  /// The mesh collision tests use: the model's decimated collision mesh when the KB has one
  /// (a heavy model; its bounds equal the full mesh's, so it is placed the same way), else
  /// the full mesh, as get(). Errors as get(), for whichever file is loaded.
  kb::Result<std::shared_ptr<const ModelMesh>> collisionMesh(const kb::KnowledgeBase& kb,
                                                             const std::string& model_id);
  void clear();

 private:
  kb::Result<std::shared_ptr<const ModelMesh>> load(const kb::KnowledgeBase& kb,
                                                    const std::string& model_id, bool collision);

  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const ModelMesh>> meshes_;
};

/// The process-wide cache the renderer and GLB writer use by default.
ModelMeshCache& sharedModelMeshCache();

}  // namespace generate
