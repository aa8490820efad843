// Connected parts of a triangle soup, and whether each is closed: internal to the geometry
// analysers (support_surfaces.cpp uses it to know which crossings of a ray enter or leave
// solid material).
//
// Loaders de-index meshes, so a box's faces share no vertex index; parts are therefore found
// on vertices welded by position (quantised to a tolerance) and joined through triangles. A
// part is closed when every one of its edges is shared by at least two triangles: true of a
// watertight box, also of a box with a doubled face; false of a single-sided plane or a box
// missing a face. The weld is a flat open-addressing hash table and edges are counted by
// radix-sorting their keys: a 200k-triangle model takes about 20 ms, a typical one well under
// a millisecond.
#pragma once

#include <cstdint>
#include <vector>

#include "kb/mesh.h"

namespace kbuild {

struct MeshParts {
  std::vector<uint32_t> triangle_part;  ///< Part of each triangle, 0..part_count-1.
  std::vector<uint8_t> part_closed;     ///< 1 when every edge of the part has >= 2 triangles.
  size_t partCount() const { return part_closed.size(); }
};

/// Parts of mesh with vertices closer than about weld_tolerance_m merged. Triangles with an
/// index out of range form their own open part. [Units: m]
MeshParts findMeshParts(const kb::Mesh& mesh, double weld_tolerance_m = 1e-5);

}  // namespace kbuild
