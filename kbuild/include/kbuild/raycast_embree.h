// Ray casting against one mesh: the geometry analysers' only view of Embree.
//
// A RayCaster owns one Embree scene built from a Mesh; the Embree device behind it is created
// once per process and shared by every caster (Embree devices are thread-safe). Queries are
// const and may run from several threads at once. allHits() returns every surface a ray
// crosses in one traversal (an intersection filter records each hit and rejects it so the
// traversal goes on), which is what support-surface analysis needs: vertical rays through a
// bookcase cross every shelf. Hit normals come from the triangle winding as given, which real
// catalogs do not keep consistent, so callers should look at |normal_z| rather than its sign.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "kb/geometry.h"
#include "kb/result.h"
#include "kbuild/mesh.h"

namespace kbuild {

/// One intersection of a ray with a triangle.
struct RayHit {
  /// Distance from the ray origin along the (normalised) direction. [Units: m]
  double distance_m = 0;
  /// Unit geometric normal, right-handed from the winding: cross(v1 - v0, v2 - v0). Its sign
  /// is only as reliable as the mesh's winding.
  kb::Vec3 normal;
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
  static kb::Result<RayCaster> build(const Mesh& mesh);

  RayCaster(RayCaster&& other) noexcept;
  RayCaster& operator=(RayCaster&& other) noexcept;
  RayCaster(const RayCaster&) = delete;
  RayCaster& operator=(const RayCaster&) = delete;
  ~RayCaster();

  /// Every hit along the ray from origin in direction dir (any non-zero length; normalised
  /// here) up to max_dist_m, sorted by distance. A ray through a shared edge or vertex gives
  /// one hit (hits at the same distance with the same normal are merged); coincident
  /// triangles of opposite winding (doubled faces) give one hit each. [Units: m, mesh frame]
  std::vector<RayHit> allHits(kb::Vec3 origin, kb::Vec3 dir, double max_dist_m) const;
  /// As above, writing into hits (cleared first) so a loop over many rays reuses one buffer.
  void allHits(kb::Vec3 origin, kb::Vec3 dir, double max_dist_m, std::vector<RayHit>& hits) const;

  /// The nearest hit within max_dist_m, or nullopt.
  std::optional<RayHit> firstHit(kb::Vec3 origin, kb::Vec3 dir, double max_dist_m) const;

  size_t triangleCount() const;

 private:
  struct Impl;
  explicit RayCaster(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace kbuild
