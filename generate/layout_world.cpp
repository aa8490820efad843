// What a candidate may not do: go through a placed object's mesh (the evaluator's test, on the
// same placed meshes sceneInstances gives it), cut the walkable floor into pieces, shut the
// door off, or block an access strip (walkable.h's rules on a 4 cm raster).
//
// The mesh test runs only for pairs whose boxes overlap by more than the tolerance (the mesh
// fills its box, so boxes apart by that much cannot hold a point deeper than it), with the
// contact layer of a child on its direct parent skipped as the evaluator skips it. A floor
// covering at most kCoveringThickness thick cannot be reached into by anything standing on the
// floor by more than that, so rugs and what stands on them are not tested against each other.
#include <chrono>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "generate/box_tests.h"
#include "generate/model_mesh.h"
#include "layout_internal.h"

namespace generate::layout_detail {

namespace {

/// Boxes overlap by more than `margin` on every separating axis (footprint and height).
bool boxesOverlapBy(const kb::OrientedBox& a, const kb::OrientedBox& b, double margin) {
  auto shrink = [margin](kb::OrientedBox x) {
    x.size = {std::max(x.size.x - margin, 1e-6), std::max(x.size.y - margin, 1e-6), std::max(x.size.z - margin, 1e-6)};
    x.bottom_centre.z += margin / 2;
    return x;
  };
  const kb::OrientedBox sa = shrink(a), sb = shrink(b);
  if (sa.bottom() >= sb.top() || sb.bottom() >= sa.top()) return false;
  return kb::footprintGap(sa, sb) <= 0;
}

/// How far two footprints reach into each other: the least overlap along the four axes of
/// their sides (0 when they are apart). [m]
double footprintOverlapDepth(const kb::OrientedBox& a, const kb::OrientedBox& b) {
  const auto ca = a.footprint(), cb = b.footprint();
  double depth = 1e18;
  for (const kb::OrientedBox* box : {&a, &b}) {
    for (int k = 0; k < 2; ++k) {
      const double ang = box->yaw_rad + k * 1.5707963267948966;
      const double ux = std::cos(ang), uy = std::sin(ang);
      double a0 = 1e18, a1 = -1e18, b0 = 1e18, b1 = -1e18;
      for (const kb::Vec2& p : ca) a0 = std::min(a0, p.x * ux + p.y * uy), a1 = std::max(a1, p.x * ux + p.y * uy);
      for (const kb::Vec2& p : cb) b0 = std::min(b0, p.x * ux + p.y * uy), b1 = std::max(b1, p.x * ux + p.y * uy);
      depth = std::min(depth, std::min(a1, b1) - std::max(a0, b0));
    }
  }
  return std::max(0.0, depth);
}

std::shared_ptr<const kb::Mesh> unitBox() {
  static const auto box = std::make_shared<const kb::Mesh>(unitBoxMesh({0.5f, 0.5f, 0.5f}));
  return box;
}

double footprintDistance(const kb::OrientedBox& b, double x, double y) {
  const kb::Vec3 l = b.toLocal({x, y, b.bottom_centre.z});
  const double dx = std::max(std::abs(l.x) - b.size.x / 2, 0.0);
  const double dy = std::max(std::abs(l.y) - b.size.y / 2, 0.0);
  return std::hypot(dx, dy);
}

}  // namespace

// --- Meshes -----------------------------------------------------------------------------------

void Layout::loadShapes() {
  ModelMeshCache& cache = sharedModelMeshCache();
  for (size_t i = 0; i < plan_.objects.size(); ++i) {
    const PlannedObject& o = plan_.objects[i];
    std::shared_ptr<const kb::Mesh> mesh;
    if (!o.model_id.empty()) {
      if (auto loaded = cache.collisionMesh(kb_, o.model_id)) mesh = *loaded;
    }
    if (!mesh) mesh = unitBox();
    const kb::Box3 bounds = mesh->bounds();
    const kb::Vec3 extent = bounds.size();
    const kb::Vec3 size = items_[i].size;
    kb::RayInstance inst;
    inst.mesh = mesh;
    inst.scale = {extent.x > 1e-9 ? size.x / extent.x : 1, extent.y > 1e-9 ? size.y / extent.y : 1,
                  extent.z > 1e-9 ? size.z / extent.z : 1};
    const kb::Vec3 c = bounds.centre();
    inst.mesh_origin = {c.x, c.y, bounds.min.z};
    items_[i].shape = static_cast<int>(collider_.addShape(inst));
  }
}

std::optional<IgnoredLayer> Layout::contactLayer(int child, const kb::OrientedBox& child_box) const {
  const PlannedObject& o = plan_.objects[static_cast<size_t>(child)];
  if (o.support != PlannedSupport::Object || o.parent < 0 || !placed_[static_cast<size_t>(o.parent)]) return std::nullopt;
  const double bottom = child_box.bottom();
  double z = bottom, best = 1e300;
  for (const Surface& s : surfacesOf(o.parent)) {
    if (s.index < 0) continue;
    if (std::abs(s.z - bottom) < best) best = std::abs(s.z - bottom), z = s.z;
  }
  const double top = placed_[static_cast<size_t>(o.parent)]->box.top();
  if (std::abs(top - bottom) < best) z = top;
  return IgnoredLayer{z - 0.03, z + 0.03};
}

bool Layout::meshFree(int i, const kb::OrientedBox& box) {
  const Item& it = items_[static_cast<size_t>(i)];
  const bool covering = it.role == FurnitureRole::FloorCovering && box.bottom() <= 1e-6;
  const MeshPose pose{box.bottom_centre, box.yaw_rad};
  for (size_t j = 0; j < placed_.size(); ++j) {
    if (!placed_[j] || static_cast<int>(j) == i) continue;
    const kb::OrientedBox& other = placed_[j]->box;
    const bool other_covering = items_[j].role == FurnitureRole::FloorCovering && other.bottom() <= 1e-6;
    if (covering && other_covering) {
      if (boxesCollide(box, other)) return false;  // rugs do not pile up
      continue;
    }
    if (covering || other_covering) continue;  // a thin layer: see the file comment
    if (!boxesOverlapBy(box, other, kMeshTolerance)) continue;
    std::optional<IgnoredLayer> layer;
    const bool on_other = plan_.objects[static_cast<size_t>(i)].parent == static_cast<int>(j);
    const bool other_on = plan_.objects[j].parent == i;
    if (on_other) layer = contactLayer(i, box);
    if (other_on) layer = contactLayer(static_cast<int>(j), other);
    // Not worth the mesh test: footprints deep in each other where neither fits under the
    // other's raised surface (a sofa half inside an armchair). Tucks go less deep than this.
    if (!on_other && !other_on && footprintOverlapDepth(box, other) > kDeepOverlap &&
        !fitsUnderRaised(i, box, static_cast<int>(j), other) && !fitsUnderRaised(static_cast<int>(j), other, i, box)) {
      if (debug_) std::fprintf(stderr, "  deep: %s through %s\n", plan_.objects[static_cast<size_t>(i)].category.c_str(), plan_.objects[j].category.c_str());
      return false;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const bool through = collider_.penetrates(static_cast<size_t>(it.shape), pose, static_cast<size_t>(items_[j].shape),
                                              {other.bottom_centre, other.yaw_rad}, kMeshTolerance, layer);
    if (debug_) {
      auto& pair = mesh_pairs_[plan_.objects[static_cast<size_t>(i)].category + " / " + plan_.objects[j].category];
      ++pair.first;
      pair.second += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
    if (through) {
      if (debug_) {
        std::fprintf(stderr, "  mesh: %s at (%.2f %.2f %.2f yaw %.2f) through %s\n", plan_.objects[static_cast<size_t>(i)].category.c_str(),
                     box.bottom_centre.x, box.bottom_centre.y, box.bottom_centre.z, box.yaw_rad, plan_.objects[j].category.c_str());
      }
      return false;
    }
  }
  return true;
}

bool Layout::fitsUnderRaised(int a, const kb::OrientedBox& a_box, int b, const kb::OrientedBox& b_box) const {
  // b's lowest support surface more than 0.3 m up, as in box_tests.h.
  const PlannedObject& o = plan_.objects[static_cast<size_t>(b)];
  const double sz = o.model.size_m.z > 0 ? items_[static_cast<size_t>(b)].size.z / o.model.size_m.z : 1;
  std::optional<double> lowest;
  for (const kb::SupportSurface& s : o.model.surfaces) {
    const double h = s.height_m * sz;
    if (h > 0.3 && (!lowest || h < *lowest)) lowest = h;
  }
  (void)a;
  return lowest && fitsBeneath(a_box, b_box, *lowest);
}

// --- Walkable floor ------------------------------------------------------------------------------

bool Layout::floorObstacle(int i, const kb::OrientedBox& box) const {
  (void)i;
  if (box.bottom() + box.size.z / 2 >= 2.0) return false;
  return !(box.size.z <= 0.03 && box.bottom() <= 0.01);
}

bool Layout::mayStandAt(int a, const kb::OrientedBox& ab, int b, const kb::OrientedBox& bb) const {
  const FloorUse ua = items_[static_cast<size_t>(a)].use, ub = items_[static_cast<size_t>(b)].use;
  if (ua == FloorUse::Seat && (ub == FloorUse::Table || items_[static_cast<size_t>(b)].role == FurnitureRole::Desk)) {
    if (kb::footprintGap(ab, bb) <= 0) return true;
    const kb::Vec2 f = frontDirection(ab);
    const kb::Vec3 ca = boxCentre(ab), cb = boxCentre(bb);
    const double dx = cb.x - ca.x, dy = cb.y - ca.y, len = std::hypot(dx, dy);
    if (len < 1e-9) return true;
    return (f.x * dx + f.y * dy) / len >= std::cos(kPi / 4) && kb::footprintGap(ab, bb) <= 0.6;
  }
  if (ua == FloorUse::Nightstand && items_[static_cast<size_t>(b)].role == FurnitureRole::Bed) {
    return kb::footprintGap(ab, bb) <= 0.5;
  }
  return false;
}

int Layout::floorVerdict(int i, const kb::OrientedBox& box) {
  const bool obstacle = floorObstacle(i, box);
  const Item& it = items_[static_cast<size_t>(i)];
  if (!obstacle && it.use == FloorUse::None) return 2;
  // The walkable test judges objects used from the floor: bottom at most 0.1 m up.
  std::vector<FloorGrid::User> users;
  std::vector<kb::OrientedBox> doors;
  std::vector<std::pair<int, kb::OrientedBox>> obstacles;
  std::vector<int> user_objects;
  for (size_t j = 0; j < placed_.size(); ++j) {
    if (!placed_[j]) continue;
    const kb::OrientedBox& b = placed_[j]->box;
    if (items_[j].use == FloorUse::Door) doors.push_back(b);
    if (floorObstacle(static_cast<int>(j), b)) obstacles.push_back({static_cast<int>(j), b});
    const FloorUse u = items_[j].use;
    if ((u == FloorUse::Front || u == FloorUse::LongSides || u == FloorUse::Seat) && b.bottom() <= 0.1) {
      users.push_back({b, u, static_cast<int>(j)});
      user_objects.push_back(static_cast<int>(j));
    }
  }
  if (it.use == FloorUse::Door) doors.push_back(box);
  if (obstacle) obstacles.push_back({i, box});
  const bool self_user = (it.use == FloorUse::Front || it.use == FloorUse::LongSides || it.use == FloorUse::Seat) &&
                         box.bottom() <= 0.1;
  if (self_user) users.push_back({box, it.use, i});
  auto exempt = [&](int a, int b) {
    if (a == b) return true;
    const kb::OrientedBox* ab = a == i ? &box : &placed_[static_cast<size_t>(a)]->box;
    const kb::OrientedBox* bb = b == i ? &box : &placed_[static_cast<size_t>(b)]->box;
    return mayStandAt(a, *ab, b, *bb) || mayStandAt(b, *bb, a, *ab);
  };
  if (obstacle) floor_.cover(box, +1);
  const FloorGrid::Judgement j = floor_.judge(users, doors, obstacles, exempt);
  if (obstacle) floor_.cover(box, -1);
  // Phase: compare with the floor as it was, by the strict rule and the relaxed one.
  if (!j.door_reached) return 0;
  auto passes = [&](bool strict) {
    const double nav_floor = strict ? 0.97 : 0.85;
    if (j.navigability < std::min(nav_floor, floor_nav_ - 1e-9)) return false;
    const double margin = strict ? 0.6 : 0.5;
    for (size_t k = 0; k < users.size(); ++k) {
      const int o = users[k].id;
      if (o == i) {
        if (j.access[k] < margin) return false;
        continue;
      }
      const double before = floor_access_[static_cast<size_t>(o)];
      if (before >= 0.5 && j.access[k] < 0.5) return false;
      if (strict && before >= margin && j.access[k] < margin) return false;
    }
    return true;
  };
  return passes(true) ? 2 : passes(false) ? 1 : 0;
}

void FloorGrid::build(const kb::Polygon2& room, double cell_m, double walker_radius_m) {
  cell_ = cell_m;
  radius_ = walker_radius_m;
  double xa = 1e300, ya = 1e300, xb = -1e300, yb = -1e300;
  for (const kb::Vec2& p : room) {
    xa = std::min(xa, p.x), ya = std::min(ya, p.y), xb = std::max(xb, p.x), yb = std::max(yb, p.y);
  }
  if (room.size() < 3) xa = ya = 0, xb = yb = cell_m;
  x0_ = xa, y0_ = ya;
  nx_ = std::max(1, static_cast<int>(std::ceil((xb - xa) / cell_)));
  ny_ = std::max(1, static_cast<int>(std::ceil((yb - ya) / cell_)));
  const size_t n = static_cast<size_t>(nx_) * ny_;
  room_.assign(n, 0);
  covered_.assign(n, 0);
  label_.assign(n, -1);
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const kb::Vec2 c{cx(i), cy(j)};
      room_[at(i, j)] = room.size() >= 3 && kb::contains(room, c) && kb::boundaryDistance(room, c) >= radius_;
    }
  }
}

template <typename F>
void FloorGrid::forCells(const kb::OrientedBox& b, double radius, F f) const {
  const double reach = std::hypot(b.size.x, b.size.y) / 2 + radius;
  const int i0 = std::max(0, static_cast<int>(std::floor((b.bottom_centre.x - reach - x0_) / cell_)));
  const int j0 = std::max(0, static_cast<int>(std::floor((b.bottom_centre.y - reach - y0_) / cell_)));
  const int i1 = std::min(nx_ - 1, static_cast<int>(std::floor((b.bottom_centre.x + reach - x0_) / cell_)));
  const int j1 = std::min(ny_ - 1, static_cast<int>(std::floor((b.bottom_centre.y + reach - y0_) / cell_)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i)
      if (footprintDistance(b, cx(i), cy(j)) <= radius) f(at(i, j), cx(i), cy(j));
}

void FloorGrid::cover(const kb::OrientedBox& box, int delta) {
  forCells(box, radius_, [&](size_t k, double, double) {
    covered_[k] = static_cast<unsigned short>(std::max(0, static_cast<int>(covered_[k]) + delta));
  });
}

double FloorGrid::stripShare(const User& u, int side, int largest,
                             const std::vector<std::pair<int, kb::OrientedBox>>& obstacles,
                             const std::function<bool(int, int)>& exempt) const {
  const kb::OrientedBox& b = u.box;
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
  const double nxl = side == 0 ? 0 : (side == 1 ? -1 : 1), nyl = side == 0 ? -1 : 0;
  const double half = side == 0 ? b.size.x / 2 : b.size.y / 2;
  const double reach = side == 0 ? b.size.y / 2 : b.size.x / 2;
  const double d0 = reach + 0.05, d1 = d0 + 0.2, mid = (d0 + d1) / 2;
  kb::OrientedBox strip;
  strip.bottom_centre = {b.bottom_centre.x + c * nxl * mid - s * nyl * mid, b.bottom_centre.y + s * nxl * mid + c * nyl * mid, 0};
  strip.yaw_rad = b.yaw_rad;
  strip.size = side == 0 ? kb::Vec3{2 * half, 0.2, 1} : kb::Vec3{0.2, 2 * half, 1};
  size_t total = 0, usable = 0;
  forCells(strip, 0, [&](size_t k, double x, double y) {
    ++total;
    if (!room_[k]) return;
    if (largest >= 0 && label_[k] == largest) {
      ++usable;
      return;
    }
    if (label_[k] >= 0) return;  // free, but cut off from the main floor
    for (const auto& [id, ob] : obstacles) {
      if (footprintDistance(ob, x, y) > radius_) continue;
      if (!exempt(u.id, id)) return;
    }
    ++usable;
  });
  return total > 0 ? static_cast<double>(usable) / total : 0;
}

FloorGrid::Judgement FloorGrid::judge(const std::vector<User>& users, const std::vector<kb::OrientedBox>& doors,
                                      const std::vector<std::pair<int, kb::OrientedBox>>& obstacles,
                                      const std::function<bool(int, int)>& exempt) {
  Judgement out;
  // Phase: label the free floor (4-connected).
  std::fill(label_.begin(), label_.end(), -1);
  int next = 0, largest = -1;
  size_t largest_size = 0, free_cells = 0;
  for (size_t k = 0; k < room_.size(); ++k) {
    if (!room_[k] || covered_[k] || label_[k] >= 0) continue;
    size_t size = 0;
    label_[k] = next;
    stack_.push_back(k);
    while (!stack_.empty()) {
      const size_t c = stack_.back();
      stack_.pop_back();
      ++size;
      const int i = static_cast<int>(c % nx_), j = static_cast<int>(c / nx_);
      const int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
      for (int d = 0; d < 4; ++d) {
        const int a = i + di[d], b = j + dj[d];
        if (a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
        const size_t m = at(a, b);
        if (room_[m] && !covered_[m] && label_[m] < 0) {
          label_[m] = next;
          stack_.push_back(m);
        }
      }
    }
    free_cells += size;
    if (size > largest_size) largest_size = size, largest = next;
    ++next;
  }
  out.navigability = free_cells ? static_cast<double>(largest_size) / free_cells : 0;
  // Phase: doors.
  if (!doors.empty()) {
    out.door_reached = false;
    for (const kb::OrientedBox& d : doors) {
      forCells(d, 0.35, [&](size_t k, double, double) {
        if (largest >= 0 && label_[k] == largest) out.door_reached = true;
      });
      if (out.door_reached) break;
    }
  }
  // Phase: access strips.
  for (const User& u : users) {
    double share = 0;
    if (u.use == FloorUse::LongSides) {
      share = std::max(stripShare(u, 1, largest, obstacles, exempt), stripShare(u, 2, largest, obstacles, exempt));
    } else {
      share = stripShare(u, 0, largest, obstacles, exempt);
    }
    out.access.push_back(share);
  }
  return out;
}

}  // namespace generate::layout_detail
