// Mesh-level interpenetration between placed instances, for the collision rate of
// ../shared/design/metrics.md: the world-space triangles of two models intersect, or one lies
// inside the other's closed volume, by more than a tolerance.
//
// Each instance's triangles are put in world space once; a CGAL AABB tree over them is built
// lazily, only for instances that take part in a candidate pair (their boxes touch), so a
// scene of forty objects with a few neighbours each builds a few trees. The depth of A in B is
// the largest distance to B's surface of a point of A's surface (vertices plus a lattice of
// points over every triangle, about 2 cm apart) that lies inside B. Inside is decided by the
// parity of ray crossings along three fixed, skewed directions, by majority, so that a mesh with
// an open bottom or a missing face is still judged sensibly. Depth 0 means the surfaces at most
// touch. Queries are deterministic; the class is not thread-safe (trees are built on demand).
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <vector>

#include "kb/raycast.h"
#include "kb/geometry.h"

namespace generate {

/// Which surface points of A a depth query skips: those with world z in [min_z, max_z] (the
/// contact layer of a child on its direct support parent).
struct IgnoredLayer {
  double min_z = 0, max_z = 0;
};

class MeshCollider {
 public:
  /// Takes the placed meshes (the same instances the ray caster uses). Instances with no
  /// mesh or no triangles never collide.
  explicit MeshCollider(const std::vector<kb::RayInstance>& instances);
  MeshCollider(MeshCollider&&) noexcept;
  MeshCollider& operator=(MeshCollider&&) noexcept;
  ~MeshCollider();

  size_t size() const;
  /// World bounds of instance i's vertices (empty box for no mesh). [m]
  kb::Box3 bounds(size_t i) const;
  /// How deep the surface of instance a reaches inside instance b, in metres (0 when no point
  /// of a is inside b deeper than 5 mm, a touch). Points of a in `ignore` are skipped.
  /// Symmetric use: call both ways.
  double depthInside(size_t a, size_t b, std::optional<IgnoredLayer> ignore = std::nullopt);
  /// max(depthInside(a, b), depthInside(b, a)) with the same layer skipped on both sides.
  double penetration(size_t a, size_t b, std::optional<IgnoredLayer> ignore = std::nullopt);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// A rigid placement on the floor plane: world = position + Rz(yaw_rad) * p for a point p of a
/// shape's own frame. [m, rad]
struct MeshPose {
  kb::Vec3 position;
  double yaw_rad = 0;
};

/// MeshCollider's test for shapes that move, as layout needs it: every candidate placement
/// whose box meets a placed object's is judged by the evaluator's mesh test.
///
/// A shape is an instance's mesh in its own frame (scaled as placed, mesh_origin at the origin,
/// unrotated), with its surface points (the same lattice as MeshCollider's) and, on first use,
/// its AABB tree. A query puts two shapes at two poses and measures how deep one reaches inside
/// the other as MeshCollider would for the two instances at those poses: the surface points of
/// a are carried into b's frame, and the three ray directions are turned with them. Identical
/// shapes (one model at one scale: four chairs) are stored once. Each shape keeps a cache of
/// 5 cm cells that no surface of it crosses, classified inside or outside once, so points deep
/// in free space (the floor under a table top, a rug under a sofa) cost one lookup. For meshes
/// with holes the cached class may differ from a point's own three-ray vote; closed meshes give
/// MeshCollider's answer. Not thread-safe.
class PosedMeshCollider {
 public:
  PosedMeshCollider();
  PosedMeshCollider(PosedMeshCollider&&) noexcept;
  PosedMeshCollider& operator=(PosedMeshCollider&&) noexcept;
  ~PosedMeshCollider();

  /// The shape of `instance` (mesh, scale, mesh_origin; its position and yaw are ignored): the
  /// index of an identical shape added before, or of a new one. An instance without a mesh or
  /// triangles gives a shape that never collides.
  size_t addShape(const kb::RayInstance& instance);
  size_t shapeCount() const;
  /// Bounds of a shape in its own frame (empty for no triangles). [m]
  kb::Box3 shapeBounds(size_t shape) const;
  /// Triangles of a shape (after dropping degenerate ones).
  size_t triangleCount(size_t shape) const;
  /// How deep the surface of shape a at pose pa reaches inside shape b at pose pb, in metres
  /// (0 when no point of a is inside b). Points of a whose world z lies in `ignore` are skipped.
  /// With a finite `stop_above_m` the search stops as soon as some point is deeper than it and
  /// returns that point's depth (not necessarily the largest); when none is, it returns some
  /// depth at most `stop_above_m` (points no deeper than it are not examined).
  double depthInside(size_t a, const MeshPose& pa, size_t b, const MeshPose& pb,
                     std::optional<IgnoredLayer> ignore = std::nullopt,
                     double stop_above_m = std::numeric_limits<double>::infinity());
  /// True when a reaches inside b, or b inside a, by more than `tolerance_m` (MeshCollider's
  /// penetration above the tolerance), the same layer skipped on both sides.
  bool penetrates(size_t a, const MeshPose& pa, size_t b, const MeshPose& pb, double tolerance_m,
                  std::optional<IgnoredLayer> ignore = std::nullopt);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace generate
