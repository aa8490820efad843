// The meshes of the KB's model store as generate uses them: kb::Mesh in the model's canonical
// frame (+Z up, front -Y) with per-triangle materials, read by kb::readModelGlb() once per model
// and shared by the renderer, the GLB writer and the visibility rays. The cache decodes each
// base-colour texture for the preview (Material::decoded); the encoded bytes stay for the GLB
// writer and their mean colour for flat shading.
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
#include "kb/mesh.h"
#include "kb/result.h"

namespace generate {

/// A unit box, [-0.5, 0.5] x [-0.5, 0.5] x [0, 1], one material of the given colour.
kb::Mesh unitBoxMesh(std::array<float, 3> colour);

/// A colour for a stand-in box, derived from its category (stable, muted).
std::array<float, 3> categoryColour(const std::string& category);

/// Loaded meshes by (KB path, model id). Thread-safe; meshes are immutable once loaded.
/// The largest side of a texture decoded for the preview. [pixels]
inline constexpr int kPreviewTextureSide = 512;

class ModelMeshCache {
 public:
  /// The mesh of a model. Errors: the model is not in the KB, has no mesh path, or its file
  /// cannot be loaded. A failure is not cached (a later call tries again).
  kb::Result<std::shared_ptr<const kb::Mesh>> get(const kb::KnowledgeBase& kb,
                                                   const std::string& model_id);
  /// The mesh collision tests use: the model's decimated collision mesh when the KB has one
  /// (a heavy model; its bounds equal the full mesh's, so it is placed the same way), else
  /// the full mesh, as get(). Errors as get(), for whichever file is loaded.
  kb::Result<std::shared_ptr<const kb::Mesh>> collisionMesh(const kb::KnowledgeBase& kb,
                                                             const std::string& model_id);
  void clear();

 private:
  kb::Result<std::shared_ptr<const kb::Mesh>> load(const kb::KnowledgeBase& kb,
                                                    const std::string& model_id, bool collision);

  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const kb::Mesh>> meshes_;
};

/// The process-wide cache the renderer and GLB writer use by default.
ModelMeshCache& sharedModelMeshCache();

}  // namespace generate
