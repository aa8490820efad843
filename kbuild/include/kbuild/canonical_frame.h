// Moves a loaded mesh from its source frame into the KB's canonical model frame.
//
// Canonical frame (geometry.h): metres, +Z up, front towards -Y, +X to the viewer's right,
// origin at the bottom centre of the bounding box. One affine map does it: the catalog's
// modelRotation (in the source frame), then the axis change given by the entry's up/front
// axes, then a per-axis scale to the catalog size, then the translation to the bottom centre.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "kb/result.h"
#include "kbuild/catalog_entry.h"
#include "kb/mesh.h"

namespace kbuild {

/// Row-major 3x3 matrix taking source coordinates to canonical axes (no scale), for an up
/// axis "y" or "z" and a front axis "+x", "-x", "+y", "-y", "+z", "-z" perpendicular to it
/// (any signed axis, "+z" or "-x", is accepted for up as well; no sign means +). Sweet Home 3D and
/// glTF (up "y", front "+z") give ours = (x, -z, y). nullopt for unknown or parallel axes.
std::optional<std::array<double, 9>> axisChange(const std::string& up_axis,
                                                const std::string& front_axis);

/// Transforms `mesh` in place: positions by entry.model_rotation (if any), then axisChange(
/// entry.up_axis, entry.front_axis), then scaled along X/Y/Z to entry.width_m / depth_m /
/// height_m where those are > 0 (an axis with 0 keeps its size, source units taken as metres),
/// then translated so the bounding box's bottom centre is the origin. Normals get the
/// inverse-transpose and are renormalised; if the map mirrors, triangle winding is flipped so
/// faces keep their outward side.
/// Errors (mesh unchanged): no triangles or vertices, a non-finite coordinate, unknown axes, a
/// singular modelRotation, or zero extent along an axis that has to be scaled to a size.
kb::Status canonicalise(kb::Mesh& mesh, const CatalogEntry& entry);

}  // namespace kbuild
