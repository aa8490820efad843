// An object's box in the world: bottom-centre position, yaw about +Z and extents in its own
// frame, and the few 2D footprint computations that priors and scene metrics share (gap
// between footprints, point inside footprint, frame changes).
#pragma once

#include <array>

#include "kb/geometry.h"

namespace kb {

struct OrientedBox {
  Vec3 bottom_centre;  ///< World position of the centre of the bottom face. [m]
  double yaw_rad = 0;  ///< Rotation about +Z. [rad]
  Vec3 size;           ///< Extent along the box's own X, Y, Z. [m]

  double bottom() const { return bottom_centre.z; }
  double top() const { return bottom_centre.z + size.z; }
  /// The four footprint corners, counter-clockwise seen from above.
  std::array<Vec2, 4> footprint() const;
  /// A world point expressed in the box's frame (origin at the bottom centre, unrotated).
  Vec3 toLocal(Vec3 world) const;
  /// True when the world point's projection lies inside the footprint (grown by `margin`).
  bool footprintContains(Vec2 world, double margin = 0) const;
};

/// Smallest horizontal distance between two footprints; 0 when they overlap. [m]
double footprintGap(const OrientedBox& a, const OrientedBox& b);

/// Angle wrapped into (-pi, pi].
double wrapAngle(double angle_rad);

}  // namespace kb
