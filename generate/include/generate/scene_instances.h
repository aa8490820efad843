// A scene as placed meshes for ray casting: each object's model mesh (or a stand-in box)
// scaled into its box, the floor polygon, and one quad per wall. The renderer and the camera's
// visibility rays build their Embree scene from this.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "generate/model_mesh.h"
#include "kb/raycast.h"
#include "generate/scene.h"
#include "kb/knowledge_base.h"

namespace generate {

struct SceneInstances {
  std::vector<kb::RayInstance> instances;
  /// Per instance: the index of its scene object, or -1 for floor and walls.
  std::vector<int> object_of_instance;
  /// Per instance: the wall (polygon edge) it is, or -1.
  std::vector<int> wall_of_instance;
  int floor_instance = -1;
  /// Objects drawn as stand-in boxes because their model could not be used, in words.
  std::vector<std::string> warnings;
};

struct InstanceOptions {
  /// Walls whose outer side faces this point are left out, so a camera outside the room sees
  /// in. nullopt keeps every wall.
  std::optional<kb::Vec3> cull_walls_facing;
  bool floor = true;
  bool walls = true;
  /// Place each model's collision mesh (ModelMeshCache::collisionMesh: decimated for heavy
  /// models) rather than its full mesh, untinted: for collision tests, not for pictures.
  bool collision_meshes = false;
};

/// Floor colour and wall colour used by the renderer and the GLB writer (linear RGB).
inline constexpr std::array<float, 3> kFloorColour{0.62f, 0.50f, 0.36f};
inline constexpr std::array<float, 3> kWallColour{0.80f, 0.79f, 0.76f};

/// The floor polygon triangulated at z = 0 (normal +Z), one material.
kb::Mesh floorMesh(const kb::Polygon2& polygon, std::array<float, 3> colour);
/// One wall: the quad over polygon edge `edge` from z = 0 to height_m, facing into the room.
kb::Mesh wallMesh(const kb::Polygon2& polygon, int edge, double height_m,
                   std::array<float, 3> colour);

/// Places every object's mesh in its box: scale = size_m / mesh bounds (per axis), the mesh's
/// bottom centre at position_m, turned by yaw_rad. Objects without a model, or whose model
/// cannot be loaded (kb null, not in the KB, bad file), become stand-in boxes coloured by
/// category, and the latter get a warning. Never fails.
SceneInstances sceneInstances(const Scene& scene, const kb::KnowledgeBase* kb,
                              ModelMeshCache& cache, const InstanceOptions& options = {});

}  // namespace generate
