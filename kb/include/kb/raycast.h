// Ray casting over Embree: the project's only view of it, for kbuild's geometry analysis and
// generate's preview, visibility and collision tests alike.
//
// Embree stays inside raycast_embree.cpp, which creates one device per process, shared by every
// caster (Embree devices are thread-safe). Queries are const and may run from several threads
// at once. Three casters:
// - RayCaster, one mesh: allHits() returns every surface a ray crosses in one traversal (an
//   intersection filter records each hit and rejects it so the traversal goes on), which is what
//   support-surface analysis needs: vertical rays through a bookcase cross every shelf;
// - SceneRayCaster, a scene of instanced meshes: each distinct mesh gets one bottom-level
//   scene, cached for as long as the mesh lives (four chairs of one model share it, and a
//   re-render after an edit rebuilds only the small top level);
// - RayCrossingCounter, a triangle soup: the parity count behind inside tests.
// Hit normals come from the triangle winding as given, which real catalogs do not keep
// consistent, so callers should look at |normal_z| rather than its sign.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "kb/geometry.h"
#include "kb/mesh.h"
#include "kb/result.h"

namespace kb {

/// One intersection of a ray with a triangle.
struct RayHit {
  /// Distance from the ray origin along the (normalised) direction. [Units: m]
  double distance_m = 0;
  /// Unit geometric normal, right-handed from the winding: cross(v1 - v0, v2 - v0). Its sign
  /// is only as reliable as the mesh's winding.
  Vec3 normal;
  /// normal.z, the quantity the support analysis asks about. [Range: -1..1]
  double normal_z = 0;
  /// Index of the triangle in the mesh (indices[3*triangle ..]).
  uint32_t triangle = 0;
};

class RayCaster {
 public:
  /// Builds the acceleration structure for mesh (positions and indices only; the mesh need not
  /// outlive the caster). An empty mesh gives a caster that never hits.
  /// Errors: an index out of range, a non-finite position, or an Embree failure (its message).
  static Result<RayCaster> build(const Mesh& mesh);

  RayCaster(RayCaster&& other) noexcept;
  RayCaster& operator=(RayCaster&& other) noexcept;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;
  ~RayCaster();

  /// Every hit along the ray from origin in direction dir (any non-zero length; normalised
  /// here) up to max_dist_m, sorted by distance. A ray through a shared edge or vertex gives
  /// one hit (hits at the same distance with the same normal are merged); coincident
  /// triangles of opposite winding (doubled faces) give one hit each. [Units: m, mesh frame]
  std::vector<RayHit> allHits(Vec3 origin, Vec3 dir, double max_dist_m) const;
  /// As above, writing into hits (cleared first) so a loop over many rays reuses one buffer.
  void allHits(Vec3 origin, Vec3 dir, double max_dist_m, std::vector<RayHit>& hits) const;

  /// The nearest hit within max_dist_m, or nullopt.
  std::optional<RayHit> firstHit(Vec3 origin, Vec3 dir, double max_dist_m) const;

  size_t triangleCount() const;

 private:
  struct Impl;
  explicit RayCaster(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};


/// One mesh placed in the world: world = position + Rz(yaw) * (scale * (local - mesh_origin)).
struct RayInstance {
  std::shared_ptr<const Mesh> mesh;
  Vec3 position;        ///< World position of mesh_origin. [m]
  double yaw_rad = 0;       ///< About +Z. [rad]
  Vec3 scale{1, 1, 1};  ///< Per axis, in the mesh frame.
  Vec3 mesh_origin;     ///< The mesh point placed at position (its bottom centre).
};

struct SceneRayHit {
  double distance_m = 0;  ///< Along the normalised direction. [m]
  int instance = -1;      ///< Index into the instances given to build().
  uint32_t triangle = 0;  ///< Triangle of that instance's mesh.
  Vec3 normal;        ///< Unit world normal from the winding (sign as reliable as the mesh).
};

class SceneRayCaster {
 public:
  /// Builds the scene. Instances with a null or empty mesh are skipped (never hit).
  /// Errors: an Embree failure (its message).
  static Result<SceneRayCaster> build(const std::vector<RayInstance>& instances);

  SceneRayCaster(SceneRayCaster&&) noexcept;
  SceneRayCaster& operator=(SceneRayCaster&&) noexcept;
  ~SceneRayCaster();

  /// The nearest hit from origin along dir (any non-zero length) within max_distance_m.
  std::optional<SceneRayHit> firstHit(Vec3 origin, Vec3 dir, double max_distance_m) const;

  /// Nearest hits of a row of rays sharing one origin (a camera row): dirs has 3 floats per
  /// ray, unnormalised; hits is resized to the ray count, instance -1 for a miss.
  void firstHits(Vec3 origin, const std::vector<float>& dirs, double max_distance_m,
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
  static Result<RayCrossingCounter> build(const std::vector<float>& xyz);

  RayCrossingCounter(RayCrossingCounter&&) noexcept;
  RayCrossingCounter& operator=(RayCrossingCounter&&) noexcept;
  ~RayCrossingCounter();

  /// Triangles the ray from `origin` along `dir` (any non-zero length) crosses.
  int crossings(Vec3 origin, Vec3 dir) const;

 private:
  struct Impl;
  explicit RayCrossingCounter(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace kb
