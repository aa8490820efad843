// The whole scene as one GLB file for any glTF viewer (Blender, three.js, gltf-viewer): a node
// per object instancing its model's mesh (materials and base-colour textures kept, each distinct
// image embedded once), stand-in boxes for objects without a usable model, the floor, one node
// per wall, a camera and the scene's description. glTF is +Y up with the canonical front along
// +Z: gltf = (x, z, -y) of the scene frame.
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

/// The GLB bytes. The node tree follows the support tree, so moving a table in a viewer moves
/// what stands on it:
/// - roots: "floor", "wall-<i>" for every polygon edge (meshes in world coordinates, materials
///   single-sided with the faces towards the room, so a camera outside sees in through the
///   walls between it and the room), "ceiling" (an empty node at the room's height), "camera";
/// - each object is a node named by its id under its support's node ("floor", "wall-<i>",
///   "ceiling" or the parent object's node), carrying translation and yaw relative to it, with
///   one child "<id>-mesh" holding the mesh and its scale to size_m. Object extras: category,
///   model_id, support, size_m, label, attributes, surface, and the model's model_name,
///   creator and license from the KB;
/// - the camera node is the scene's camera (the preview's), a perspective camera of fov_deg
///   and aspect 4:3;
/// - the scene's extras: id, text, scene_type, kb, seed, condition, commands, generator.
/// A mesh is written once per model and shared by every instance of it; an image is embedded
/// once however many materials use it. Errors: none from bad models (they become boxes); a KB
/// read failure is reported as a warning too. Returns an error only when the scene has no usable
/// room polygon.
kb::Result<std::string> sceneGlbBytes(const Scene& scene, const kb::KnowledgeBase* kb,
                                      const GlbOptions& options = {});

/// Writes sceneGlbBytes() atomically to path. Errors: those of sceneGlbBytes or the write.
kb::Status writeSceneGlb(const Scene& scene, const kb::KnowledgeBase& kb, const std::string& path,
                         const GlbOptions& options = {});

}  // namespace generate
