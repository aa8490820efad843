// Functional checks: one pass per figure over the scene's boxes, roles by model category.
#include "generate/functional_checks.h"

#include <algorithm>
#include <cmath>

#include "generate/furniture_roles.h"
#include "generate/relations.h"

namespace generate {

namespace {

using kb::kPi;

double cosDeg(double deg) { return std::cos(deg * kPi / 180); }

/// The front of a points at b's centre within `max_deg`.
bool pointsAt(const kb::OrientedBox& a, const kb::OrientedBox& b, double max_deg) {
  const kb::Vec2 f = frontDirection(a);
  const kb::Vec3 ca = boxCentre(a), cb = boxCentre(b);
  const double dx = cb.x - ca.x, dy = cb.y - ca.y, len = std::hypot(dx, dy);
  if (len < 1e-9) return false;
  return (f.x * dx + f.y * dy) / len >= cosDeg(max_deg);
}

bool onFloor(const BoxObject& o) { return o.box.bottom() <= 0.01 && o.support_parent != "wall"; }

/// An obstacle to walking and to a door's swing: not flat on the floor, below 2 m.
bool obstacle(const BoxObject& o) {
  if (o.box.bottom() + o.box.size.z / 2 >= 2.0) return false;
  return !(o.box.size.z <= 0.03 && o.box.bottom() <= 0.01);
}

/// The rectangle in front of a box: `depth` deep, as wide as the box, starting `offset` out.
kb::OrientedBox frontRegion(const kb::OrientedBox& b, double offset, double depth) {
  const kb::Vec2 f = frontDirection(b);
  const double d = b.size.y / 2 + offset + depth / 2;
  kb::OrientedBox r;
  r.bottom_centre = {b.bottom_centre.x + f.x * d, b.bottom_centre.y + f.y * d, 0};
  r.yaw_rad = b.yaw_rad;
  r.size = {b.size.x, depth, 3.0};
  return r;
}

bool footprintsOverlap(const kb::OrientedBox& a, const kb::OrientedBox& b) {
  return kb::footprintGap(a, b) <= 0;
}

/// The region less 0.01 m a side, so that what merely touches it does not count.
kb::OrientedBox shrunk(kb::OrientedBox r) {
  r.size.x = std::max(r.size.x - 0.02, 0.001);
  r.size.y = std::max(r.size.y - 0.02, 0.001);
  return r;
}

struct Judge {
  const SceneGeometry& g;
  std::vector<FurnitureRole> roles;
  FunctionalFigures& f;

  bool any(bool (*pred)(FurnitureRole)) const {
    return std::any_of(roles.begin(), roles.end(), pred);
  }
  bool anyRole(FurnitureRole r) const { return std::find(roles.begin(), roles.end(), r) != roles.end(); }
  void count(Figure& fig, bool met, const std::string& miss) {
    ++fig.total;
    if (met) ++fig.met;
    else f.findings.push_back(miss);
  }

  void beds() {
    for (size_t i = 0; i < g.objects.size(); ++i) {
      if (roles[i] != FurnitureRole::Bed || !onFloor(g.objects[i])) continue;
      count(f.bed_head_to_wall, againstWallIndex(g.objects[i].box, true, g.room) >= 0,
            g.objects[i].id + ": its head is not against a wall");
    }
    if (!anyRole(FurnitureRole::Bed)) return;
    for (size_t i = 0; i < g.objects.size(); ++i) {
      if (roles[i] != FurnitureRole::Nightstand) continue;
      bool met = false;
      for (size_t j = 0; j < g.objects.size() && !met; ++j) {
        if (roles[j] != FurnitureRole::Bed) continue;
        const kb::OrientedBox& bed = g.objects[j].box;
        const kb::OrientedBox& n = g.objects[i].box;
        if (kb::footprintGap(n, bed) > 0.5) continue;
        const kb::Vec3 local = bed.toLocal(n.bottom_centre);
        // Beside the bed (not in front of its foot or behind its head), in its head half.
        met = local.y >= 0 && local.y <= bed.size.y / 2 + 0.3 && std::abs(local.x) >= bed.size.x / 2 - 0.05;
      }
      count(f.nightstand_at_head, met, g.objects[i].id + ": not beside the head of a bed");
    }
  }

  void seating() {
    auto is_target = [&](size_t self, size_t j) {
      const FurnitureRole r = roles[j];
      const double gap = kb::footprintGap(g.objects[self].box, g.objects[j].box);
      if (isFocus(r)) return true;
      if (isTableLike(r) && r != FurnitureRole::Desk) return gap <= 1.5;
      if (r == FurnitureRole::Sofa || r == FurnitureRole::Armchair) return gap <= 3.0;
      return false;
    };
    for (size_t i = 0; i < g.objects.size(); ++i) {
      if (roles[i] != FurnitureRole::Sofa && roles[i] != FurnitureRole::Armchair) continue;
      bool has_target = false, met = false;
      for (size_t j = 0; j < g.objects.size(); ++j) {
        if (j == i || !is_target(i, j)) continue;
        has_target = true;
        if (pointsAt(g.objects[i].box, g.objects[j].box, 45)) met = true;
      }
      if (has_target) count(f.seating_faces_focus, met, g.objects[i].id + ": faces nothing to sit at or look at");
    }
    if (!any(isSeat)) return;
    for (size_t i = 0; i < g.objects.size(); ++i) {
      if (roles[i] != FurnitureRole::Television) continue;
      bool met = false;
      for (size_t j = 0; j < g.objects.size() && !met; ++j) {
        if (isSeat(roles[j]) && pointsAt(g.objects[i].box, g.objects[j].box, 45)) met = true;
      }
      count(f.tv_faces_seating, met, g.objects[i].id + ": faces no seat");
    }
  }

  bool seatAt(size_t seat, size_t table) const {
    const kb::OrientedBox &s = g.objects[seat].box, &t = g.objects[table].box;
    if (footprintsOverlap(s, t)) return true;
    return kb::footprintGap(s, t) <= 0.6 && pointsAt(s, t, 45);
  }

  void tables() {
    if (any(isSeat)) {
      for (size_t i = 0; i < g.objects.size(); ++i) {
        if (roles[i] != FurnitureRole::Desk || !onFloor(g.objects[i])) continue;
        bool met = false;
        for (size_t j = 0; j < g.objects.size() && !met; ++j) {
          if (!isSeat(roles[j]) || roles[j] == FurnitureRole::Sofa) continue;
          const kb::Vec3 local = g.objects[i].box.toLocal(g.objects[j].box.bottom_centre);
          met = local.y < 0 && seatAt(j, i);
        }
        count(f.desk_chair_in_front, met, g.objects[i].id + ": no chair in front of it");
      }
    }
    if (!any(isTableLike)) return;
    for (size_t i = 0; i < g.objects.size(); ++i) {
      if (roles[i] != FurnitureRole::Chair || !onFloor(g.objects[i])) continue;
      bool met = false;
      for (size_t j = 0; j < g.objects.size() && !met; ++j) {
        if (isTableLike(roles[j]) && roles[j] != FurnitureRole::SideTable) met = seatAt(i, j);
      }
      count(f.chairs_at_table, met, g.objects[i].id + ": stands at no table");
    }
  }

  void walls() {
    for (size_t i = 0; i < g.objects.size(); ++i) {
      const FurnitureRole r = roles[i];
      if (!backToWall(r) || r == FurnitureRole::Bed || r == FurnitureRole::Door) continue;
      if (g.objects[i].box.bottom() > 0.1) continue;  // wall cabinets, hung pieces
      count(f.back_to_wall, againstWallIndex(g.objects[i].box, true, g.room) >= 0,
            g.objects[i].id + ": its back is not against a wall");
    }
  }

  void openings() {
    bool door = false;
    for (size_t i = 0; i < g.objects.size(); ++i) {
      const BoxObject& o = g.objects[i];
      if (roles[i] == FurnitureRole::Door) {
        door = true;
        bool met = o.box.bottom() <= 0.01 && againstWallIndex(o.box, true, g.room) >= 0;
        const kb::OrientedBox swing = shrunk(frontRegion(o.box, 0, o.box.size.x));
        std::string blocker;
        for (size_t j = 0; j < g.objects.size() && met && blocker.empty(); ++j) {
          if (j == i || !obstacle(g.objects[j])) continue;
          if (footprintsOverlap(swing, g.objects[j].box)) blocker = g.objects[j].id;
        }
        met = met && blocker.empty();
        count(f.door_clear, met,
              o.id + (blocker.empty() ? ": not on the floor against a wall" : ": its swing is blocked by " + blocker));
      }
      if (roles[i] == FurnitureRole::Window) {
        const kb::OrientedBox front = shrunk(frontRegion(o.box, 0, 0.5));
        std::string blocker;
        for (size_t j = 0; j < g.objects.size() && blocker.empty(); ++j) {
          if (j == i || roles[j] == FurnitureRole::Window || !obstacle(g.objects[j])) continue;
          if (g.objects[j].box.top() <= o.box.bottom() + 0.01) continue;
          if (footprintsOverlap(front, g.objects[j].box)) blocker = g.objects[j].id;
        }
        count(f.window_clear, blocker.empty(), o.id + ": " + blocker + " rises in front of it");
      }
      if (roles[i] == FurnitureRole::FloorCovering) {
        count(f.covering_on_floor, o.support_parent == "floor" && o.box.bottom() <= 0.01,
              o.id + ": a floor covering not lying on the floor");
      }
    }
    count(f.room_has_door, door, "the room has no door");
  }
};

}  // namespace

FunctionalFigures functionalFigures(const SceneGeometry& g, const kb::Taxonomy* taxonomy) {
  FunctionalFigures f;
  Judge judge{g, {}, f};
  for (const BoxObject& o : g.objects) judge.roles.push_back(furnitureRole(o.model_category, taxonomy));
  judge.beds();
  judge.seating();
  judge.tables();
  judge.walls();
  judge.openings();
  return f;
}

const std::vector<std::string>& functionalFigureKeys() {
  static const std::vector<std::string> keys = {
      "bed_head_to_wall", "nightstand_at_head", "seating_faces_focus", "tv_faces_seating",
      "desk_chair_in_front", "chairs_at_table", "back_to_wall", "door_clear",
      "window_clear", "covering_on_floor", "room_has_door"};
  return keys;
}

const Figure* functionalFigure(const FunctionalFigures& f, const std::string& key) {
  if (key == "bed_head_to_wall") return &f.bed_head_to_wall;
  if (key == "nightstand_at_head") return &f.nightstand_at_head;
  if (key == "seating_faces_focus") return &f.seating_faces_focus;
  if (key == "tv_faces_seating") return &f.tv_faces_seating;
  if (key == "desk_chair_in_front") return &f.desk_chair_in_front;
  if (key == "chairs_at_table") return &f.chairs_at_table;
  if (key == "back_to_wall") return &f.back_to_wall;
  if (key == "door_clear") return &f.door_clear;
  if (key == "window_clear") return &f.window_clear;
  if (key == "covering_on_floor") return &f.covering_on_floor;
  if (key == "room_has_door") return &f.room_has_door;
  return nullptr;
}

}  // namespace generate
