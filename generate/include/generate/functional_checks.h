// Functional placement checks: whether a scene is arranged the way people arrange rooms, the
// measurable form of issue 16's rules. Each figure is a share over the instances it applies to
// (a scene without a bed has no bed_head_to_wall total), judged on world boxes by the
// instance's model category (furniture_roles.h):
//
// | key                  | met / total |
// |----------------------|-------------|
// | bed_head_to_wall     | floor beds whose head (back side) is against a wall / floor beds |
// | nightstand_at_head   | nightstands within 0.5 m beside the head half of a bed / nightstands in scenes with a bed |
// | seating_faces_focus  | sofas and armchairs whose front points within 45 degrees at a focus (television, tv stand, fireplace), a table within 1.5 m or another sofa or armchair within 3 m / those in scenes with any such target |
// | tv_faces_seating     | televisions whose front points within 45 degrees at a seat / televisions in scenes with seats |
// | desk_chair_in_front  | desks with a seat in front (centre in the desk's front half, gap <= 0.6 m, facing it within 45 degrees or under it) / desks in scenes with seats |
// | chairs_at_table      | chairs standing at a table, desk or counter (footprints overlap, or facing it within 45 degrees at a gap <= 0.6 m) / floor chairs in scenes with such a table |
// | back_to_wall         | storage, tv stands, fireplaces, counters, kitchen appliances, bathroom fixtures, pianos, radiators on the floor with their back against a wall / those on the floor |
// | door_clear           | doors on the floor, back against a wall, whose swing square (door width deep) holds no obstacle / doors |
// | window_clear         | windows with nothing rising above their sill within 0.5 m in front / windows |
// | covering_on_floor    | rugs, mats and carpets lying on the floor / floor coverings |
// | room_has_door        | 1 / 1 when the scene has a door, 0 / 1 when not |
//
// "Against a wall" is metrics.md's against_wall (back within 0.05 m of a wall, parallel within
// 10 degrees); "faces" is the front axis (sin yaw, -cos yaw) pointing at the other's box centre.
#pragma once

#include <string>
#include <vector>

#include "generate/plausibility.h"
#include "generate/scene_geometry.h"
#include "kb/taxonomy.h"

namespace generate {

struct FunctionalFigures {
  Figure bed_head_to_wall;
  Figure nightstand_at_head;
  Figure seating_faces_focus;
  Figure tv_faces_seating;
  Figure desk_chair_in_front;
  Figure chairs_at_table;
  Figure back_to_wall;
  Figure door_clear;
  Figure window_clear;
  Figure covering_on_floor;
  Figure room_has_door;
  /// Every miss in words ("bed-1: its head is not against a wall").
  std::vector<std::string> findings;
};

/// The functional figures of one scene. taxonomy may be null (exact category names only).
FunctionalFigures functionalFigures(const SceneGeometry& geometry, const kb::Taxonomy* taxonomy);

/// The figures' keys in table order, and one figure by key (nullptr for an unknown key).
const std::vector<std::string>& functionalFigureKeys();
const Figure* functionalFigure(const FunctionalFigures& figures, const std::string& key);

}  // namespace generate
