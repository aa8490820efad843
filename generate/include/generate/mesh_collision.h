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

#include <memory>
#include <optional>
#include <vector>

#include "generate/raycast_embree.h"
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
  explicit MeshCollider(const std::vector<RayInstance>& instances);
  MeshCollider(MeshCollider&&) noexcept;
  MeshCollider& operator=(MeshCollider&&) noexcept;
  ~MeshCollider();

  size_t size() const;
  /// World bounds of instance i's triangles (empty box for no triangles). [m]
  kb::Box3 bounds(size_t i) const;
  /// How deep the surface of instance a reaches inside instance b, in metres (0 when no point
  /// of a is inside b). Points of a in `ignore` are skipped. Symmetric use: call both ways.
  double depthInside(size_t a, size_t b, std::optional<IgnoredLayer> ignore = std::nullopt);
  /// max(depthInside(a, b), depthInside(b, a)) with the same layer skipped on both sides.
  double penetration(size_t a, size_t b, std::optional<IgnoredLayer> ignore = std::nullopt);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace generate
