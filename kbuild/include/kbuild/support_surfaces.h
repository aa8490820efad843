// Support surfaces of a model: the upward-facing horizontal regions where other objects can
// rest (a table top, the shelves and top of a bookcase, a chair's seat), found from geometry.
//
// Method: vertical rays cast down through the model on an XY grid, every crossing kept. Along
// each ray the crossings are classified: on a closed part of the mesh (mesh_parts.h) crossings
// alternate between entering and leaving material, so a part's underside is known exactly;
// single-sided planes and open parts count as sheets, and a sheet just below a surface
// (within slab_thickness_m) is taken as that slab's underside, as is a sheet a little further
// below that faces the opposite way. Only that relative orientation of two crossings is used,
// which survives a globally flipped winding; doubled faces count as two-sided and fall back to
// the distance rule. Nothing depends on normals pointing outwards. A crossing on a near-horizontal
// triangle with free air above it, at least min_clearance_m high, is a support sample. Samples are
// grouped into regions by grid connectivity and height; big enough regions become surfaces. The
// grid cell follows the footprint (about 128 cells along the longer side), so a model costs a few
// thousand to twenty thousand rays.
#pragma once

#include <vector>

#include "kb/model_record.h"
#include "kb/result.h"
#include "kb/mesh.h"

namespace kbuild {

struct SurfaceOptions {
  /// Smallest covered area of a surface. [Units: m^2]
  double min_area_m2 = 0.01;
  /// Smallest free height above a support sample. [Units: m]
  double min_clearance_m = 0.05;
  /// Lowest surface height above the model's bottom; lower faces are floor-level. [Units: m]
  double min_height_m = 0.03;
  /// Steepest triangle still counted as horizontal. [Units: degrees] [Limit: 0..89]
  double max_slope_deg = 20;
  /// Smallest mean width (covered area / longest extent): drops the top edges of panels.
  /// [Units: m]
  double min_width_m = 0.05;
  /// Heights of neighbouring samples in one region differ by at most this (seats are bumpy).
  /// [Units: m]
  double height_tolerance_m = 0.02;
  /// Gaps in a region up to this wide are bridged (the seams between sofa cushions). [Units: m]
  double max_gap_m = 0.02;
  /// A sheet this close below a surface sample is that slab's underside. [Units: m]
  double slab_thickness_m = 0.10;
  /// A single-sided sheet up to this far below a single-sided top sheet, wound the other way,
  /// is the other side of the same shell (a thick table top, a mattress). [Units: m]
  double max_shell_thickness_m = 0.30;
  /// Grid cell: longer footprint side / target_cells_along, clamped to [min, max]. [Units: m]
  int target_cells_along = 128;
  double min_cell_m = 0.005;
  double max_cell_m = 0.03;
};

/// The support surfaces of a mesh in its canonical frame (metres, +Z up, origin at the bottom
/// centre; see geometry.h), ordered bottom to top with order = 0, 1, ... Each surface has its
/// height above the mesh's lowest point (the median of its samples), its outline (convex hull
/// of its grid cells, counter-clockwise), its covered area, its clearance (median free height
/// above, +infinity when most of it is open to the sky) and interior = covered by the model's
/// own geometry (finite clearance). Triangle winding and normals are not used.
/// An empty or flat-footprint mesh gives no surfaces.
/// Errors: a mesh that cannot be ray-cast (index out of range, non-finite position).
kb::Result<std::vector<kb::SupportSurface>> findSupportSurfaces(const kb::Mesh& canonical_mesh,
                                                                const SurfaceOptions& options = {});

}  // namespace kbuild
