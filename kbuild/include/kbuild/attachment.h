// The attachment side of a model guessed from its proportions, for when the scene corpus has
// no observation of its category (the paper's fallback: "3D (blocky) objects are attached on
// the bottom, flat objects on their back or bottom, and thin objects on their side").
//
// Proportions are compared with one ratio, kThinRatio: an extent is "small" when it is at
// most kThinRatio times the smaller of the other two. Only one axis can be small at a time;
// a stick (two small axes) counts as blocky. 0.18 was chosen on the Sweet Home 3D catalogs:
// pictures, switches and flat TVs are below it (a wall flat TV 103x11x66 cm is 0.165), the
// shallowest bookcases above it (166x33x186 cm is 0.199).
#pragma once

#include "kb/geometry.h"
#include "kb/model_record.h"

namespace kbuild {

/// An extent at most this fraction of the smaller other extent makes a model flat or thin.
inline constexpr double kThinRatio = 0.18;

/// The side of the bounding box that touches the model's support, from its canonical size
/// (X width, Y depth, Z height; front faces -Y) [Units: m]:
///  - wall_piece (hangs on or is set into a wall)            -> Back;
///  - flat in depth, y <= kThinRatio * min(x, z) (a picture, a flat TV, a mirror) -> Back;
///  - flat in height, z <= kThinRatio * min(x, y) (a rug, a mat)                  -> Bottom;
///  - thin along X only, x <= kThinRatio * min(y, z) (a panel standing sideways)  -> Left;
///  - anything else, blocky (a chair, a cabinet, a lamp, a stick)                 -> Bottom.
/// A size with a non-finite or negative extent, or all zero, gives Bottom.
kb::Side guessAttachment(kb::Vec3 size_m, bool wall_piece);

}  // namespace kbuild
