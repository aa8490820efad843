// Ray casting against a whole scene of instanced meshes: what the preview renderer and the
// camera's visibility rays see of Embree.
//
// Each distinct ModelMesh gets one bottom-level Embree scene, cached for as long as the mesh
// lives (four chairs of one model share it, and a re-render after an edit rebuilds only the
// small top level); each scene object is an instance of it with its own transform. Queries are
// const and may run from several threads at once.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "generate/model_mesh.h"
#include "kb/geometry.h"
#include "kb/result.h"

namespace generate {

/// One mesh placed in the world: world = position + Rz(yaw) * (scale * (local - mesh_origin)).
struct RayInstance {
  std::shared_ptr<const ModelMesh> mesh;
  kb::Vec3 position;        ///< World position of mesh_origin. [m]
  double yaw_rad = 0;       ///< About +Z. [rad]
  kb::Vec3 scale{1, 1, 1};  ///< Per axis, in the mesh frame.
  kb::Vec3 mesh_origin;     ///< The mesh point placed at position (its bottom centre).
};

struct SceneRayHit {
  double distance_m = 0;  ///< Along the normalised direction. [m]
  int instance = -1;      ///< Index into the instances given to build().
  uint32_t triangle = 0;  ///< Triangle of that instance's mesh.
  kb::Vec3 normal;        ///< Unit world normal from the winding (sign as reliable as the mesh).
};

class SceneRayCaster {
 public:
  /// Builds the scene. Instances with a null or empty mesh are skipped (never hit).
  /// Errors: an Embree failure (its message).
  static kb::Result<SceneRayCaster> build(const std::vector<RayInstance>& instances);

  SceneRayCaster(SceneRayCaster&&) noexcept;
  SceneRayCaster& operator=(SceneRayCaster&&) noexcept;
  ~SceneRayCaster();

  /// The nearest hit from origin along dir (any non-zero length) within max_distance_m.
  std::optional<SceneRayHit> firstHit(kb::Vec3 origin, kb::Vec3 dir, double max_distance_m) const;

  /// Nearest hits of a row of rays sharing one origin (a camera row): dirs has 3 floats per
  /// ray, unnormalised; hits is resized to the ray count, instance -1 for a miss.
  void firstHits(kb::Vec3 origin, const std::vector<float>& dirs, double max_distance_m,
                 std::vector<SceneRayHit>& hits) const;

 private:
  struct Impl;
  explicit SceneRayCaster(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Counts how many triangles of one triangle soup a ray crosses: the parity behind the inside
/// tests of layout's mesh test (mesh_collision.h), on Embree instead of an AABB tree's exact
/// predicates. Every triangle met past the origin counts once (a ray through a shared edge may
/// count it twice, as any parity count does). Queries are const and thread-safe.
class RayCrossingCounter {
 public:
  /// Builds over `xyz`: 9 floats per triangle, in the frame queries use. Errors: Embree failed.
  static kb::Result<RayCrossingCounter> build(const std::vector<float>& xyz);

  RayCrossingCounter(RayCrossingCounter&&) noexcept;
  RayCrossingCounter& operator=(RayCrossingCounter&&) noexcept;
  ~RayCrossingCounter();

  /// Triangles the ray from `origin` along `dir` (any non-zero length) crosses.
  int crossings(kb::Vec3 origin, kb::Vec3 dir) const;

 private:
  struct Impl;
  explicit RayCrossingCounter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace generate
