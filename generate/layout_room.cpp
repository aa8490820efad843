// The room: its outline fitted to the scene type and the floor its objects need, its walls,
// and the floor kept free in front of doors and windows.
//
// Size: floor furniture covers about a third of the floor (plus room for a door), at least the
// corpora's 10th percentile of rooms of the type (KB room statistics, else a table) and beyond
// their 90th only when the furniture needs it; every side holds the largest object and a way
// round it. A room holding both a seating and a dining group, and any room above 30 m2, is an
// L: the classic living-dining room. When layout cannot fit everything it grows the room and
// tries again (layout.cpp).
#include <algorithm>
#include <cmath>

#include "generate/box_tests.h"
#include "layout_internal.h"

namespace generate {

namespace {

struct TypeDefaults {
  double min_area_m2, typical_area_m2, coverage;
};

/// Used when the KB has no room statistics for the type. Areas in m2, coverage the share of
/// the floor under floor furniture.
TypeDefaults defaultsFor(const std::string& scene_type) {
  if (scene_type == "office") return {8, 12, 0.32};
  if (scene_type == "bedroom") return {9, 13, 0.34};
  if (scene_type == "living room") return {12, 20, 0.33};
  if (scene_type == "dining room") return {10, 15, 0.33};
  if (scene_type == "kitchen") return {8, 11, 0.36};
  if (scene_type == "bathroom") return {4.5, 6, 0.38};
  return {8, 13, 0.33};
}

Room rectangle(const std::string& name, double w, double d) {
  Room room;
  room.name = name;
  room.polygon = {{-w / 2, -d / 2}, {w / 2, -d / 2}, {w / 2, d / 2}, {-w / 2, d / 2}};
  room.height_m = 2.6;
  return room;
}

/// An L: the rectangle w x d less a notch nx x ny at its back right corner (+X, +Y), so the
/// front wall (edge 0) stays whole. Counter-clockwise.
Room lShape(const std::string& name, double w, double d, double nx, double ny) {
  Room room;
  room.name = name;
  room.polygon = {{-w / 2, -d / 2}, {w / 2, -d / 2},      {w / 2, d / 2 - ny},
                  {w / 2 - nx, d / 2 - ny}, {w / 2 - nx, d / 2}, {-w / 2, d / 2}};
  room.height_m = 2.6;
  return room;
}

}  // namespace

Room roomFor(const std::string& scene_type, double floor_footprint_m2) {
  const TypeDefaults t = defaultsFor(scene_type);
  const double area = std::max(t.min_area_m2, floor_footprint_m2 / t.coverage);
  const double aspect = 1.2;
  const double d = std::sqrt(area / aspect);
  return rectangle(scene_type, d * aspect, d);
}

namespace layout_detail {

Room Layout::fitRoom() const {
  TypeDefaults t = defaultsFor(plan_.scene_type);
  double max_area = 1e9;
  if (priors_) {
    // The corpora's rooms of the type bound the size: at least their 10th percentile, and
    // beyond their 90th only when the furniture needs it.
    if (std::optional<kb::RoomPrior> r = priors_->room(plan_.scene_type); r && r->rooms >= 3) {
      t.min_area_m2 = std::clamp(r->area_p10_m2, 4.0, 14.0);
      max_area = std::max(r->area_p90_m2, t.min_area_m2);
    }
  }
  // Phase: the floor the objects need.
  double footprint = 0, longest = 0;
  for (size_t i = 0; i < plan_.objects.size(); ++i) {
    const PlannedObject& o = plan_.objects[i];
    if (o.support != PlannedSupport::Floor || items_[i].role == FurnitureRole::FloorCovering) continue;
    footprint += o.size_m.x * o.size_m.y;
    longest = std::max({longest, o.size_m.x, o.size_m.y});
  }
  // Furniture covers about a third of a furnished room's floor (the corpora's rooms are
  // emptier: a fifth to a quarter); a door's swing and a way in come on top.
  double area = std::max(t.min_area_m2, footprint / t.coverage + 1.5);
  if (area > max_area) area = std::max(max_area, footprint / 0.42 + 1.5);
  area *= room_scale_;
  // Phase: the shape.
  bool seating = false, dining = false;
  for (const Zone& z : zones_) {
    seating = seating || z.kind == ZoneKind::Seating;
    dining = dining || z.kind == ZoneKind::Dining;
  }
  const double aspect = std::uniform_real_distribution<double>(1.05, 1.35)(rng_);
  const double min_side = longest + 1.2;
  if ((seating && dining && area >= 20) || area > 30) {
    // Notch of a quarter to a third of each side; area = w d - nx ny.
    const double fx = std::uniform_real_distribution<double>(0.3, 0.4)(rng_);
    const double fy = std::uniform_real_distribution<double>(0.3, 0.4)(rng_);
    const double d = std::max(std::sqrt(area / (aspect * (1 - fx * fy))), min_side / (1 - fy));
    const double w = std::max(d * aspect, min_side / (1 - fx));
    return lShape(plan_.scene_type, w, d, fx * w, fy * d);
  }
  const double d = std::max(std::sqrt(area / aspect), min_side);
  const double w = std::max(area / d, min_side);
  return rectangle(plan_.scene_type, w, d);
}

void Layout::buildWalls() {
  walls_.clear();
  for (size_t k = 0; k < room_.polygon.size(); ++k) {
    const kb::Vec2 a = room_.polygon[k], b = room_.polygon[(k + 1) % room_.polygon.size()];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    if (len < 1e-9) {
      walls_.push_back({a, b, {0, 0}, {0, 0}, 0});
      continue;
    }
    walls_.push_back({a, b, {-(b.y - a.y) / len, (b.x - a.x) / len}, {(b.x - a.x) / len, (b.y - a.y) / len}, len});
  }
}

int Layout::nearestWall(kb::Vec2 p) const {
  int best = 0;
  double best_d = 1e18;
  for (size_t k = 0; k < walls_.size(); ++k) {
    const Wall& w = walls_[k];
    if (w.length <= 0) continue;
    const double t = std::clamp((p.x - w.a.x) * w.along.x + (p.y - w.a.y) * w.along.y, 0.0, w.length);
    const double d = std::hypot(p.x - (w.a.x + t * w.along.x), p.y - (w.a.y + t * w.along.y));
    if (d < best_d) best_d = d, best = static_cast<int>(k);
  }
  return best;
}

bool Layout::insideRoom(const kb::OrientedBox& box) const {
  for (const kb::Vec2& c : box.footprint()) {
    if (!kb::contains(room_.polygon, c) && kb::boundaryDistance(room_.polygon, c) > 0.005) return false;
  }
  // The footprint's corners inside an L do not keep its edges out of the notch.
  if (room_.polygon.size() > 4) {
    for (const kb::Vec2& v : room_.polygon) {
      if (box.footprintContains(v, -0.005)) return false;
    }
  }
  return box.top() <= room_.height_m + 1e-6 && box.bottom() >= -1e-6;
}

bool Layout::inReserve(int i, const kb::OrientedBox& box) const {
  for (const Reserve& r : reserves_) {
    if (r.owner == i) continue;
    if (box.top() <= r.max_top_m + 1e-6 || box.bottom() >= 2.0) continue;
    kb::OrientedBox inner = r.box;
    inner.size.x = std::max(inner.size.x - 0.02, 0.001);
    inner.size.y = std::max(inner.size.y - 0.02, 0.001);
    if (kb::footprintGap(inner, box) <= 0) return true;
  }
  return false;
}

bool Layout::windowBlocked(const kb::OrientedBox& window) const {
  const kb::Vec2 f = frontDirection(window);
  const double depth = 0.55, d = window.size.y / 2 + depth / 2;
  const kb::OrientedBox front{{window.bottom_centre.x + f.x * d, window.bottom_centre.y + f.y * d, 0},
                              window.yaw_rad, {std::max(window.size.x - 0.02, 0.01), depth - 0.02, 3.0}};
  for (size_t j = 0; j < placed_.size(); ++j) {
    if (!placed_[j] || items_[j].role == FurnitureRole::Window) continue;
    const kb::OrientedBox& b = placed_[j]->box;
    if (b.top() <= window.bottom() + 0.01 || b.bottom() + b.size.z / 2 >= 2.0) continue;
    if (kb::footprintGap(front, b) <= 0) return true;
  }
  return false;
}

void Layout::addReserves(int i, const Placement& p) {
  const FurnitureRole role = items_[i].role;
  if (role != FurnitureRole::Door && role != FurnitureRole::Window) return;
  const kb::OrientedBox& b = p.box;
  const kb::Vec2 f = frontDirection(b);
  const double depth = role == FurnitureRole::Door ? b.size.x + 0.15 : 0.55;
  const double d = b.size.y / 2 + depth / 2;
  Reserve r;
  r.box = {{b.bottom_centre.x + f.x * d, b.bottom_centre.y + f.y * d, 0}, b.yaw_rad,
           {b.size.x + (role == FurnitureRole::Door ? 0.1 : 0.0), depth, 3.0}};
  r.max_top_m = role == FurnitureRole::Door ? 0.03 : b.bottom();
  r.owner = i;
  reserves_.push_back(r);
}

double Layout::cornerDistance(const kb::OrientedBox& box) const {
  double best = 1e9;
  for (const kb::Vec2& c : room_.polygon) {
    best = std::min(best, std::hypot(box.bottom_centre.x - c.x, box.bottom_centre.y - c.y));
  }
  return best;
}

}  // namespace layout_detail

Camera generationCamera(const Room& room) {
  double min_y = 1e9, max_y = -1e9, max_x = -1e9;
  for (const kb::Vec2& v : room.polygon) {
    min_y = std::min(min_y, v.y);
    max_y = std::max(max_y, v.y);
    max_x = std::max(max_x, std::abs(v.x));
  }
  Camera c;
  double depth = max_y - min_y;
  c.position = {0, min_y - 0.35 * depth - 0.6 * max_x, room.height_m * 1.25};
  c.target = {0, min_y + 0.5 * depth, 0.45};
  c.up = {0, 0, 1};
  c.fov_deg = 60;
  return c;
}

}  // namespace generate
