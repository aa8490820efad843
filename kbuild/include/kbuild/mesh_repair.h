// Mesh repair and the collision mesh at import: what OpenMesh does for kbuild.
//
// repairMesh() cleans a loaded, canonical mesh in place before any analysis. Coincident
// vertices are welded within a tolerance relative to the model's size, but a vertex stays
// apart where its normal or UV differs, so texture and shading seams survive in the render
// mesh. Zero-area and duplicate faces are dropped. Faces are then oriented consistently per
// edge-connected component on OpenMesh's halfedge structure (closed components outwards).
// Faces the halfedge structure refuses (a third face on an edge, a face at a vertex already
// closed all round) are kept as separate geometry, as they came, and counted: none is lost.
//
// collisionMesh() decimates a heavy repaired mesh for collision tests by OpenMesh's quadric
// decimation, forbidding normal flips and collapses that leave the removed vertex far from
// the surface; the vertices at the extremes of the bounding box are locked, so the collision
// mesh has exactly the full mesh's bounds and is placed in a scene exactly like it.
//
// OpenMesh is only in kbuild/mesh_repair_openmesh.cpp; the plain steps (welding, face
// filters, face order) are kbuild/mesh_repair_steps.cpp. Nothing here prints or throws.
#pragma once

#include <optional>

#include "kb/result.h"
#include "kb/mesh.h"

namespace kbuild {

/// Welding tolerance as a fraction of the bounding-box diagonal: vertices closer than this
/// are one point, and a triangle less high than this (over its longest edge) has no area.
/// 1e-5 of a 2 m sofa is 20 um: far above the float noise of exported coordinates (about
/// 1e-7 relative) and far below any gap a modeller leaves on purpose.
inline constexpr double kWeldToleranceFraction = 1e-5;

/// What repairMesh() did to one mesh.
struct MeshRepairCounts {
  int triangles_before = 0;   ///< As loaded.
  int triangles_after = 0;    ///< After repair.
  int vertices_welded = 0;    ///< Merged into an earlier vertex (same point, normal and UV).
  int degenerate_faces = 0;   ///< Dropped: zero area (two corners welded, or no height).
  int duplicate_faces = 0;    ///< Dropped: same welded corners and material, either winding.
  int faces_flipped = 0;      ///< Reversed to agree with the rest of their component.
  int nonmanifold_faces = 0;  ///< Refused by the halfedge structure; kept as separate geometry.
  int components = 0;         ///< Edge-connected components (over edges of exactly two faces).

  int facesDropped() const { return degenerate_faces + duplicate_faces; }
  /// True when the repair changed the mesh (or found non-manifold faces).
  bool anything() const {
    return vertices_welded + facesDropped() + faces_flipped + nonmanifold_faces > 0;
  }
};

/// Repairs `mesh` in place (any frame; the tolerance follows its size): weld, drop degenerate
/// and duplicate faces, orient consistently (see the file comment). Normals of a flipped face
/// are negated where they disagree with its new winding; vertices no face uses are removed.
/// Materials and their order are kept. A mesh with no triangles or no extent is left as it is.
MeshRepairCounts repairMesh(kb::Mesh& mesh);

/// A mesh with more triangles than this is heavy: collision tests (CGAL AABB trees and a
/// point lattice over every triangle, generate/mesh_collision_cgal.cpp) get a decimated copy.
/// Two thirds of the catalog models are under it. [Units: triangles]
inline constexpr int kCollisionMeshThreshold = 5000;
/// The triangle count decimation aims at: enough for a chair's slats or a table's legs to
/// keep their shape at the deviation below. [Units: triangles]
inline constexpr int kCollisionMeshTarget = 2000;
/// Largest distance of a vertex a collapse removes from the faces that replace it (checked at
/// each collapse; the quadric priority keeps the sum small): the collision test's own
/// tolerance for a touch is 5 mm. Decimation stops above the target rather than break it.
/// [Units: m in the canonical frame]
inline constexpr double kCollisionMaxDeviationM = 0.005;
/// Largest change of a face normal a collapse may cause: no fold-overs. [Units: degrees]
inline constexpr double kCollisionMaxNormalTurnDeg = 60;

struct CollisionMeshOptions {
  int threshold_triangles = kCollisionMeshThreshold;
  int target_triangles = kCollisionMeshTarget;
  double max_deviation_m = kCollisionMaxDeviationM;
  double max_normal_turn_deg = kCollisionMaxNormalTurnDeg;
};

/// The collision mesh of a repaired mesh with more than options.threshold_triangles
/// triangles: positions and triangles only (one material), bounds equal to the mesh's, at
/// most options.target_triangles triangles unless the deviation bound stops it earlier.
/// nullopt when the mesh is not heavy, or when decimation removed nothing: the mesh is its
/// own collision mesh. Errors: OpenMesh failed (its message; the full mesh has to serve).
kb::Result<std::optional<kb::Mesh>> collisionMesh(const kb::Mesh& repaired,
                                              const CollisionMeshOptions& options = {});

}  // namespace kbuild
