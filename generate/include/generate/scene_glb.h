// The whole scene as one GLB file for any glTF viewer (Blender, three.js, gltf-viewer): one node
// per object instancing its model's mesh (materials and base-colour textures kept), stand-in
// boxes for objects without a usable model, the floor and one node per wall. glTF is +Y up with
// the canonical front along +Z: gltf = (x, z, -y) of the scene frame.
#pragma once

#include <string>
#include <vector>

#include "generate/model_mesh.h"
#include "generate/scene.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

struct GlbOptions {
  ModelMeshCache* cache = nullptr;  ///< null: the process-wide cache.
  /// Receives one line per object written as a stand-in box because its model failed.
  std::vector<std::string>* warnings = nullptr;
};

/// The GLB bytes. Nodes, in order: the objects (Scene::objects order, named by id, with the
/// category and model id in extras), "floor", then "wall-<i>" for every polygon edge. A mesh is
/// written once per model and shared by every instance of it; each node's transform places the
/// mesh's bottom centre at position_m, turns it by yaw_rad about the up axis and scales it to
/// size_m. Errors: none from bad models (they become boxes); a KB read failure is reported as
/// a warning too. Returns an error only when the scene has no usable room polygon.
kb::Result<std::string> sceneGlbBytes(const Scene& scene, const kb::KnowledgeBase* kb,
                                      const GlbOptions& options = {});

/// Writes sceneGlbBytes() atomically to path. Errors: those of sceneGlbBytes or the write.
kb::Status writeSceneGlb(const Scene& scene, const kb::KnowledgeBase& kb, const std::string& path,
                         const GlbOptions& options = {});

}  // namespace generate
