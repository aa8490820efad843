// Walkable floor, after SceneEval's and PhyScene's walkable metric: the navigability and
// accessibility figures of ../shared/design/metrics.md.
//
// The room polygon is rasterised at 1 cm, eroded by the walker's radius (0.1 m), and the
// footprints of every instance whose box centre is below 2.0 m, grown by that radius, are
// removed (flat floor coverings, 0.03 m tall or less, are walked on). Navigability is the
// largest 4-connected free region over all free area; where the room has a door, the floor
// just inside it must touch that region, or navigability is 0. An instance that is used from a
// side is accessible when at least half of its access strip (0.2 m deep, starting 0.05 m out,
// as wide as the side) is usable floor: in the largest region, or covered only by the instance
// itself and the objects that may stand in front of it (a seat and the table it serves, a bed
// and its nightstands).
#pragma once

#include <string>
#include <vector>

#include "generate/scene_geometry.h"

namespace generate {

/// How an instance takes part in the walkable test, decided by its category.
enum class FloorRole {
  Obstacle,       ///< Blocks the floor only.
  UsedFromFront,  ///< Sofas, storage, appliances, bathroom fixtures...
  Bed,            ///< Used from either long side.
  Seat,           ///< Chair, stool, bench: used from the front, may stand at a table.
  Table,          ///< Table, counter: a seat may stand at it.
  Desk,           ///< Used from the front, and a seat may stand at it.
  Nightstand,     ///< May stand beside a bed.
  Door,           ///< The floor inside it must reach the walkable region.
};

struct AccessFinding {
  int object = -1;          ///< Index into SceneGeometry::objects.
  double usable_share = 0;  ///< Of its best access strip.
  bool accessible = false;
};

struct WalkableFloor {
  double navigability = 1;  ///< 0..1; 1 when all free floor is one region.
  bool has_door = false;
  bool door_reached = true;  ///< Some door's inside strip touches the largest region.
  double free_area_m2 = 0;
  double largest_area_m2 = 0;
  std::vector<AccessFinding> access;  ///< One per instance used from a side, scene order.
};

struct WalkableOptions {
  double cell_m = 0.01;          ///< [Limit: > 0] [Units: m]
  double walker_radius_m = 0.1;  ///< Erosion and footprint growth. [m]
  double obstacle_max_centre_m = 2.0;
  double floor_covering_max_m = 0.03;
  double strip_offset_m = 0.05, strip_depth_m = 0.2;
};

/// The walkable figures of a scene; `roles` has one entry per instance (same order). A room
/// with fewer than three corners has navigability 1 and every instance accessible.
WalkableFloor walkableFloor(const SceneGeometry& geometry, const std::vector<FloorRole>& roles,
                            const WalkableOptions& options = {});

}  // namespace generate
