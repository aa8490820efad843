// The layout sampler: room, placement order, proposals, rejection, scoring.
#include "generate/layout.h"

#include "generate/appearance.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "generate/box_tests.h"
#include "generate/plausibility.h"
#include "generate/relations.h"
#include "generate/scene_geometry.h"
#include "kb/priors.h"

namespace generate {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Wall {
  kb::Vec2 a, b, inward;
  double length = 0;
};

struct Surface {
  kb::Polygon2 world;  // outline in the world
  double z = 0;        // world height
  double clearance = 1e9;
  bool interior = false;
  int index = -1;      // model surface index, -1 for a box top
};

struct Placement {
  kb::OrientedBox box;
  int surface = -1;
  int wall = -1;
};

double yawFacing(kb::Vec2 direction) { return std::atan2(direction.x, -direction.y); }

kb::Vec2 rotate(kb::Vec2 v, double yaw) {
  double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

// Categories people put against a wall (their back to it), by taxonomy group.
bool wallAffine(const std::string& category, const kb::Taxonomy& t) {
  for (const char* group : {"bed", "storage furniture", "sofa", "desk", "counter", "kitchen appliance",
                            "bathroom fixture", "piano", "tv stand", "nightstand", "radiator", "fireplace"}) {
    if (t.contains(group) && t.isA(category, group)) return true;
  }
  return false;
}

class Layout {
 public:
  // Categories fixed to a wall that still stand on the floor.
  bool standsOnTheFloor(const std::string& category) const {
    for (const char* group : {"door", "radiator", "fireplace", "staircase", "opening"}) {
      if (kb_.taxonomy().contains(group) && kb_.taxonomy().isA(category, group)) {
        return std::string(group) != "opening" || !kb_.taxonomy().isA(category, "window");
      }
    }
    return false;
  }

  Layout(const ScenePlan& plan, const kb::KnowledgeBase& kb, const LayoutOptions& options, std::mt19937_64& rng)
      : plan_(plan), kb_(kb), options_(options), rng_(rng), placed_(plan.objects.size()) {
    if (auto p = kb.priors(); p && !p.value()->empty()) priors_ = p.value();
  }

  Scene run() {
    Scene scene;
    scene.scene_type = plan_.scene_type;
    double footprint = 0;
    for (const PlannedObject& o : plan_.objects) {
      if (o.support == PlannedSupport::Floor) footprint += o.size_m.x * o.size_m.y;
    }
    room_ = plan_.room ? *plan_.room : roomFor(plan_.scene_type, footprint);
    scene.room = room_;
    for (size_t k = 0; k < room_.polygon.size(); ++k) {
      kb::Vec2 a = room_.polygon[k], b = room_.polygon[(k + 1) % room_.polygon.size()];
      double len = std::hypot(b.x - a.x, b.y - a.y);
      walls_.push_back({a, b, {-(b.y - a.y) / len, (b.x - a.x) / len}, len});
    }
    camera_ = plan_.camera ? *plan_.camera : generationCamera(room_);
    view_ = viewAxes(camera_);
    scene.camera = camera_;
    scene.warnings = plan_.warnings;

    children_.assign(plan_.objects.size(), {});
    std::vector<int> roots;
    for (size_t i = 0; i < plan_.objects.size(); ++i) {
      const PlannedObject& o = plan_.objects[i];
      if (o.support == PlannedSupport::Object && o.parent >= 0) children_[o.parent].push_back(static_cast<int>(i));
      else roots.push_back(static_cast<int>(i));
    }
    // Referenced objects first (what others are placed relative to), then larger first.
    std::vector<int> referenced(plan_.objects.size(), 0);
    for (const PlannedConstraint& c : plan_.constraints) {
      if (c.b >= 0) referenced[c.b] += 1;
    }
    auto bigger = [&](int x, int y) {
      const PlannedObject &a = plan_.objects[x], &b = plan_.objects[y];
      bool wall_a = a.support == PlannedSupport::Wall, wall_b = b.support == PlannedSupport::Wall;
      if (wall_a != wall_b) return !wall_a;  // floor before walls, so "above the sofa" can work
      if ((referenced[x] > 0) != (referenced[y] > 0)) return referenced[x] > 0;
      return a.size_m.x * a.size_m.y > b.size_m.x * b.size_m.y;
    };
    std::stable_sort(roots.begin(), roots.end(), bigger);
    for (auto& list : children_) std::stable_sort(list.begin(), list.end(), bigger);
    // Objects of an existing scene stay where they are.
    for (size_t i = 0; i < plan_.objects.size(); ++i) {
      const PlannedObject& o = plan_.objects[i];
      if (o.fixed) placed_[i] = Placement{*o.fixed, o.fixed_surface, o.fixed_wall};
    }
    for (int r : roots) placeTree(r, scene.warnings);
    reportUnreached(scene.warnings);

    // Phase: the scene. Kept objects keep their ids; new ones get "<category>-<n>".
    std::set<std::string> taken;
    for (const PlannedObject& o : plan_.objects) {
      if (!o.id.empty()) taken.insert(o.id);
    }
    std::vector<std::string> ids(plan_.objects.size());
    for (size_t i = 0; i < plan_.objects.size(); ++i) {
      if (!placed_[i]) continue;
      if (!plan_.objects[i].id.empty()) {
        ids[i] = plan_.objects[i].id;
        continue;
      }
      std::string base = plan_.objects[i].category;
      std::replace(base.begin(), base.end(), ' ', '-');
      for (int n = 1;; ++n) {
        std::string candidate = base + "-" + std::to_string(n);
        if (taken.insert(candidate).second) {
          ids[i] = candidate;
          break;
        }
      }
    }
    for (size_t i = 0; i < plan_.objects.size(); ++i) {
      if (!placed_[i]) continue;
      const PlannedObject& o = plan_.objects[i];
      SceneObject s;
      s.id = ids[i];
      s.category = o.category;
      s.label = o.word != o.category ? o.word : "";
      if (o.fixed && o.word == o.category) s.label.clear();
      s.model_id = o.model_id;
      s.attributes = o.shown_attributes;  // only what the object shows (model_selection.h)
      s.tint_colour = o.tint_colour;
      s.tint_material = o.tint_material;
      if (auto rgb = o.tint_colour.empty() ? materialRgb(o.tint_material) : colourRgb(o.tint_colour)) s.tint_rgb = *rgb;
      if (!o.model_id.empty()) {
        s.model_name = o.model.name;
        s.creator = o.model.creator;
        s.license = o.model.license;
      }
      s.position_m = placed_[i]->box.bottom_centre;
      s.yaw_rad = kb::wrapAngle(placed_[i]->box.yaw_rad);
      s.size_m = o.size_m;
      s.scale = o.scale;
      s.has_front = hasFront(o);
      switch (o.support) {
        case PlannedSupport::Floor: s.support_parent = "floor"; break;
        case PlannedSupport::Wall:
          s.support_parent = "wall";
          s.wall_index = placed_[i]->wall;
          s.attachment = kb::Side::Back;
          break;
        case PlannedSupport::Ceiling:
          s.support_parent = "ceiling";
          s.attachment = kb::Side::Top;
          break;
        case PlannedSupport::Object:
          s.support_parent = ids[o.parent];
          s.support_surface = placed_[i]->surface;
          break;
      }
      if (o.support != PlannedSupport::Wall && o.support != PlannedSupport::Ceiling) s.attachment = kb::Side::Bottom;
      scene.objects.push_back(std::move(s));
    }
    return scene;
  }

 private:
  bool hasFront(const PlannedObject& o) const {
    for (const char* group : {"tableware", "food", "plant", "vase", "candle", "box", "ball", "rug"}) {
      if (kb_.taxonomy().contains(group) && kb_.taxonomy().isA(o.category, group)) return false;
    }
    return true;
  }

  // Objects no tree reached (their support parents form a loop) are never dropped unsaid.
  void reportUnreached(std::vector<std::string>& warnings) const {
    for (size_t i = 0; i < plan_.objects.size(); ++i) {
      if (reached_.count(static_cast<int>(i)) || placed_[i]) continue;
      warnings.push_back("could not place the " + plan_.objects[i].category +
                         ": what it would stand on is not in the scene; left it out");
    }
  }

  void placeTree(int i, std::vector<std::string>& warnings) {
    reached_.insert(i);
    if (!placed_[i] && !place(i)) {
      std::string what = plan_.objects[i].category;
      int lost = 0;
      std::vector<int> stack = children_[i];
      while (!stack.empty()) {
        int c = stack.back();
        stack.pop_back();
        reached_.insert(c);
        ++lost;
        for (int g : children_[c]) stack.push_back(g);
      }
      warnings.push_back("could not place the " + what + " without a collision or overhang; left it out" +
                         (lost ? " (and the " + std::to_string(lost) + " objects on it)" : ""));
      return;
    }
    for (int c : children_[i]) placeTree(c, warnings);
  }

  // --- Supports -----------------------------------------------------------------------------

  std::vector<Surface> surfacesOf(int p) const {
    const PlannedObject& o = plan_.objects[p];
    const kb::OrientedBox& box = placed_[p]->box;
    std::vector<Surface> out;
    const kb::Vec3 model = o.model.size_m;
    const double sx = model.x > 0 ? o.size_m.x / model.x : 1, sy = model.y > 0 ? o.size_m.y / model.y : 1;
    const double sz = model.z > 0 ? o.size_m.z / model.z : 1;
    for (size_t k = 0; k < o.model.surfaces.size(); ++k) {
      const kb::SupportSurface& s = o.model.surfaces[k];
      Surface w;
      for (const kb::Vec2& v : s.polygon) {
        kb::Vec2 r = rotate({v.x * sx, v.y * sy}, box.yaw_rad);
        w.world.push_back({box.bottom_centre.x + r.x, box.bottom_centre.y + r.y});
      }
      w.z = box.bottom_centre.z + s.height_m * sz;
      w.clearance = std::isfinite(s.clearance_m) ? s.clearance_m * sz : 1e9;
      w.interior = s.interior;
      w.index = static_cast<int>(k);
      out.push_back(std::move(w));
    }
    if (out.empty()) {  // a stand-in or a model without surfaces: its top
      Surface top;
      for (const kb::Vec2& c : box.footprint()) top.world.push_back(c);
      top.z = box.top();
      out.push_back(top);
    }
    return out;
  }

  // The surface for one proposal, drawn by P_surf_sup (exterior or interior) and area.
  const Surface* drawSurface(int i, const std::vector<Surface>& surfaces) {
    const PlannedObject& o = plan_.objects[i];
    double p_interior = 0.3;
    if (priors_ && usesSupportPriors(options_.condition)) {
      // One KB query per category, not one per sample.
      auto known = interior_share_.find(o.category);
      if (known == interior_share_.end()) {
        double share = 0;
        for (const auto& item : priors_->supportSurfaces(o.category).items) {
          if (item.name == "up-interior") share = item.probability;
        }
        known = interior_share_.emplace(o.category, share).first;
      }
      p_interior = known->second;
    }
    std::vector<double> weights;
    for (const Surface& s : surfaces) {
      double area = std::max(1e-4, polygonArea(s.world));
      bool fits = s.clearance >= o.size_m.z && area >= 0.6 * o.size_m.x * o.size_m.y;
      double w = fits ? area * (s.interior ? p_interior + 0.05 : 1.0 - p_interior + 0.05) : 0;
      weights.push_back(w);
    }
    if (std::all_of(weights.begin(), weights.end(), [](double w) { return w <= 0; })) return nullptr;
    std::discrete_distribution<size_t> pick(weights.begin(), weights.end());
    return &surfaces[pick(rng_)];
  }

  // --- Checks -------------------------------------------------------------------------------

  bool insideRoom(const kb::OrientedBox& box) const {
    for (const kb::Vec2& c : box.footprint()) {
      if (!polygonContains(room_.polygon, c) && polygonBoundaryDistance(room_.polygon, c) > 0.005) return false;
    }
    return box.top() <= room_.height_m + 1e-6 && box.bottom() >= -1e-6;
  }

  // Both walks are bounded by the object count, so a support cycle cannot hang them.
  bool ancestorOf(int maybe, int i) const {
    size_t steps = 0;
    for (int p = plan_.objects[i].parent; p >= 0 && steps++ <= plan_.objects.size(); p = plan_.objects[p].parent) {
      if (p == maybe) return true;
      if (plan_.objects[p].support != PlannedSupport::Object) break;
    }
    return false;
  }

  // Free space below another object's raised surface (under a table top) is not a collision.
  bool fitsUnder(const kb::OrientedBox& a, int j, const kb::OrientedBox& b) const {
    const PlannedObject& o = plan_.objects[j];
    double sz = o.model.size_m.z > 0 ? o.size_m.z / o.model.size_m.z : 1;
    std::optional<double> lowest;
    for (const auto& s : o.model.surfaces) {
      double h = s.height_m * sz;
      if (h > 0.3 && (!lowest || h < *lowest)) lowest = h;
    }
    return lowest && fitsBeneath(a, b, *lowest);
  }

  bool collides(int i, const kb::OrientedBox& box) const {
    for (size_t j = 0; j < placed_.size(); ++j) {
      if (!placed_[j] || static_cast<int>(j) == i) continue;
      if (ancestorOf(static_cast<int>(j), i)) continue;
      if (!boxesCollide(box, placed_[j]->box, kPlacementShrink_m)) continue;
      if (fitsUnder(box, static_cast<int>(j), placed_[j]->box) || fitsUnder(placed_[j]->box, i, box)) continue;
      return true;
    }
    return false;
  }

  // --- Scoring ------------------------------------------------------------------------------

  // True when d rests (through any chain) on i.
  bool descendantOf(int d, int i) const {
    size_t steps = 0;
    for (int p = d; p >= 0 && plan_.objects[p].support == PlannedSupport::Object && steps++ <= plan_.objects.size();) {
      p = plan_.objects[p].parent;
      if (p == i) return true;
    }
    return false;
  }

  // How i takes part in a constraint: as a ('a'), as b ('b'), or not ('-'). An unplaced object
  // resting on i takes part through i: the television's constraints place its stand.
  char role(const PlannedConstraint& c, int i) const {
    auto stands_for = [&](int x) { return x == i || (x >= 0 && !placed_[x] && descendantOf(x, i)); };
    if (stands_for(c.a) || std::any_of(c.group.begin(), c.group.end(), stands_for)) return 'a';
    if (stands_for(c.b)) return 'b';
    return '-';
  }

  bool holds(const PlannedConstraint& c, int i, const kb::OrientedBox& box) const {
    const bool i_is_a = role(c, i) == 'a';
    if (c.b < 0) {
      if (c.relation == Relation::AgainstWall) return againstWallIndex(box, true, room_.polygon) >= 0;
      return plan_.objects[i].support == PlannedSupport::Wall;
    }
    const int other = i_is_a ? c.b : c.a;
    if (!placed_[other]) return true;  // judged when the other one is placed
    // A proxy (the stand under the television) is judged at its top, where the object will be.
    kb::OrientedBox proxy = box;
    const kb::OrientedBox& a = i_is_a ? proxy : placed_[c.a]->box;
    const kb::OrientedBox& b = i_is_a ? placed_[c.b]->box : proxy;
    const bool b_front = hasFront(plan_.objects[c.b]);
    switch (c.relation) {
      case Relation::On: case Relation::Inside: return true;  // by construction of the support
      case Relation::Under: return underBox(a, b);
      case Relation::Above: return aboveBox(a, b);
      case Relation::NextTo: return nextToBox(a, b);
      case Relation::Near: return nearBox(a, b);
      case Relation::LeftOf: return leftOfBox(a, b, view_);
      case Relation::RightOf: return rightOfBox(a, b, view_);
      case Relation::InFrontOf: return inFrontOfBox(a, b, b_front, view_);
      case Relation::Behind: return behindBox(a, b, b_front, view_);
      case Relation::Facing: return facingBox(a, true, b);
      case Relation::Around: {
        if (!nextToBox(a, b)) return false;
        return facingBox(a, true, b);
      }
      case Relation::AgainstWall: case Relation::OnWall: return true;
    }
    return true;
  }

  // The relative-position samples of i's category about ref's, read once per pair. Answers
  // that had to back off far (the object to a grandparent, the reference at all) say little
  // about this pair and are treated as none.
  const kb::RelPosAnswer& relpos(int i, int ref, const char* relation) {
    const std::string key = plan_.objects[i].category + "|" + plan_.objects[ref].category + "|" + relation;
    auto cached = relpos_.find(key);
    if (cached == relpos_.end()) {
      kb::RelPosAnswer answer;
      if (priors_) {
        if (auto r = priors_->relativePositions(plan_.objects[i].category, plan_.objects[ref].category, relation,
                                                plan_.scene_type);
            r && r->obj_backoff.level <= 1 && r->ref_backoff.level == 0) {
          answer = std::move(r).value();
        }
      }
      cached = relpos_.emplace(key, std::move(answer)).first;
    }
    return cached->second;
  }

  // Kernel similarity of a placement to the relative-position samples of (i about ref).
  double priorScore(int i, const kb::OrientedBox& box, int ref, const char* relation) {
    const kb::RelPosAnswer& a = relpos(i, ref, relation);
    if (a.samples.empty()) return 0.5;
    const kb::OrientedBox& r = placed_[ref]->box;
    kb::Vec3 local = r.toLocal(box.bottom_centre);
    double theta = kb::wrapAngle(box.yaw_rad - r.yaw_rad);
    double best = 0;
    const double h2 = 2 * a.bandwidth_m * a.bandwidth_m, t2 = 2 * a.bandwidth_rad * a.bandwidth_rad;
    for (const kb::RelPos& s : a.samples) {
      double d2 = (local.x - s.x_m) * (local.x - s.x_m) + (local.y - s.y_m) * (local.y - s.y_m);
      double dt = kb::wrapAngle(theta - s.theta_rad);
      best = std::max(best, std::exp(-d2 / h2 - dt * dt / t2));
    }
    return best;
  }

  // Where a would go to meet relation(a, b) at a small gap, for looking ahead.
  std::optional<kb::OrientedBox> besideBox(Relation relation, const kb::Vec3& size, const kb::OrientedBox& b) const {
    const kb::Vec2 bc{b.bottom_centre.x, b.bottom_centre.y};
    const kb::Vec2 front = frontDirection(b);
    const double gap = 0.1;
    switch (relation) {
      case Relation::LeftOf: case Relation::RightOf: {
        double sign = relation == Relation::RightOf ? 1 : -1;
        double reach = std::abs(b.size.x * std::cos(b.yaw_rad)) / 2 + std::abs(b.size.y * std::sin(b.yaw_rad)) / 2;
        return kb::OrientedBox{{bc.x + sign * (reach + size.x / 2 + gap), bc.y, b.bottom_centre.z}, b.yaw_rad, size};
      }
      case Relation::InFrontOf: case Relation::Behind: {
        double sign = relation == Relation::InFrontOf ? 1 : -1;
        double d = b.size.y / 2 + size.y / 2 + gap;
        return kb::OrientedBox{{bc.x + sign * front.x * d, bc.y + sign * front.y * d, b.bottom_centre.z}, b.yaw_rad, size};
      }
      default: return std::nullopt;
    }
  }

  // For a constraint relation(a, i) whose a is not placed yet: is there room for a where the
  // relation would hold, next to this placement of i?
  bool roomBeside(const PlannedConstraint& c, int i, const Placement& p, const Surface* surface) const {
    if (c.a < 0 || placed_[c.a] || c.b != i) return true;
    auto proxy = besideBox(c.relation, plan_.objects[c.a].size_m, p.box);
    if (!proxy) return true;
    if (!insideRoom(*proxy) || boxesCollide(*proxy, p.box)) return false;
    if (surface && footprintShareOutside(*proxy, surface->world) > 0.1) return false;
    for (size_t j = 0; j < placed_.size(); ++j) {
      if (placed_[j] && static_cast<int>(j) != plan_.objects[i].parent && boxesCollide(*proxy, placed_[j]->box)) {
        return false;
      }
    }
    return true;
  }

  // For "chairs around the table": is there room for every chair in its slot around this
  // placement of the table?
  bool roomAround(const PlannedConstraint& c, const Placement& p) const {
    const kb::OrientedBox& b = p.box;
    const int n = static_cast<int>(c.group.size());
    int free = 0;
    for (int slot = 0; slot < n; ++slot) {
      const kb::Vec3 size = plan_.objects[c.group[slot]].size_m;
      double angle = b.yaw_rad - kPi / 2 + 2 * kPi * slot / n;
      kb::Vec2 dir{std::cos(angle), std::sin(angle)};
      kb::Vec2 local = rotate(dir, -b.yaw_rad);
      double tx = std::abs(local.x) > 1e-9 ? (b.size.x / 2) / std::abs(local.x) : 1e9;
      double ty = std::abs(local.y) > 1e-9 ? (b.size.y / 2) / std::abs(local.y) : 1e9;
      double d = std::min(tx, ty) + size.y / 2 + 0.1;
      kb::Vec2 q{b.bottom_centre.x + dir.x * d, b.bottom_centre.y + dir.y * d};
      kb::OrientedBox chair{{q.x, q.y, 0}, yawFacing({-dir.x, -dir.y}), size};
      if (!insideRoom(chair)) continue;
      bool blocked = false;
      for (size_t j = 0; j < placed_.size() && !blocked; ++j) {
        blocked = placed_[j] && plan_.objects[j].support == PlannedSupport::Floor && boxesCollide(chair, placed_[j]->box);
      }
      free += blocked ? 0 : 1;
    }
    return free == n;
  }

  double score(int i, const Placement& p, const Surface* surface = nullptr) {
    const PlannedObject& o = plan_.objects[i];
    // L_rel: the object's explicit constraints, and room for the objects still to come that
    // must stand beside it.
    int n = 0, met = 0;
    for (const PlannedConstraint& c : plan_.constraints) {
      if (c.b == i && c.relation == Relation::Around && !c.group.empty() && !placed_[c.group.front()]) {
        ++n;
        met += roomAround(c, p) ? 1 : 0;
        continue;
      }
      if (c.b == i && c.a >= 0 && !placed_[c.a] && besideBox(c.relation, {0.1, 0.1, 0.1}, p.box)) {
        ++n;
        met += roomBeside(c, i, p, surface) ? 1 : 0;
        continue;
      }
      if (role(c, i) == '-') continue;
      ++n;
      met += holds(c, i, p.box) ? 1 : 0;
    }
    double l_rel = n ? static_cast<double>(met) / n : 1.0;
    // L_obj: relative-position priors about the parent and the nearest placed sibling.
    double l_obj = 0.5;
    bool use_priors = usesPlacementPriors(options_.condition) || (usesSpatialGrounding(options_.condition) && n > 0);
    if (use_priors && priors_) {
      double sum = 0;
      int terms = 0;
      if (o.support == PlannedSupport::Object && o.parent >= 0) {
        sum += priorScore(i, p.box, o.parent, "child_parent");
        ++terms;
      }
      int sibling = nearestSibling(i, p.box);
      if (sibling >= 0) {
        sum += priorScore(i, p.box, sibling, "sibling");
        ++terms;
      }
      if (terms) l_obj = sum / terms;
    }
    double bonus = 0;
    if (o.support == PlannedSupport::Floor && usesSupportPriors(options_.condition) &&
        wallAffine(o.category, kb_.taxonomy()) && againstWallIndex(p.box, true, room_.polygon) >= 0) {
      bonus += 0.15;
    }
    if (o.region == "corner") bonus += 0.3 * (1.0 - std::min(1.0, cornerDistance(p.box) / 1.5));
    if (o.region == "center") bonus += 0.3 * (1.0 - std::min(1.0, std::hypot(p.box.bottom_centre.x, p.box.bottom_centre.y) / 1.5));
    return 0.25 * l_obj + 0.75 * l_rel + bonus;
  }

  int nearestSibling(int i, const kb::OrientedBox& box) const {
    const PlannedObject& o = plan_.objects[i];
    int best = -1;
    double best_gap = 2.0;
    for (size_t j = 0; j < placed_.size(); ++j) {
      if (!placed_[j] || static_cast<int>(j) == i) continue;
      const PlannedObject& s = plan_.objects[j];
      if (s.support != o.support || (o.support == PlannedSupport::Object && s.parent != o.parent)) continue;
      double gap = kb::footprintGap(box, placed_[j]->box);
      if (gap < best_gap) {
        best_gap = gap;
        best = static_cast<int>(j);
      }
    }
    return best;
  }

  double cornerDistance(const kb::OrientedBox& box) const {
    double best = 1e9;
    for (const kb::Vec2& c : room_.polygon) {
      best = std::min(best, std::hypot(box.bottom_centre.x - c.x, box.bottom_centre.y - c.y));
    }
    return best;
  }

  // --- Proposals ----------------------------------------------------------------------------

  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng_); }

  kb::Vec2 randomFloorPoint() {
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    for (const kb::Vec2& v : room_.polygon) {
      min_x = std::min(min_x, v.x); max_x = std::max(max_x, v.x);
      min_y = std::min(min_y, v.y); max_y = std::max(max_y, v.y);
    }
    for (int tries = 0; tries < 20; ++tries) {
      kb::Vec2 p{uniform(min_x, max_x), uniform(min_y, max_y)};
      if (polygonContains(room_.polygon, p)) return p;
    }
    return {0, 0};
  }

  // A placement with its back against wall k at position u along it.
  kb::OrientedBox againstWallBox(int i, int k, double u, double bottom) const {
    const Wall& w = walls_[k];
    const kb::Vec3 size = plan_.objects[i].size_m;
    kb::Vec2 along{(w.b.x - w.a.x) / w.length, (w.b.y - w.a.y) / w.length};
    kb::Vec2 p{w.a.x + along.x * u + w.inward.x * (size.y / 2 + 0.005),
               w.a.y + along.y * u + w.inward.y * (size.y / 2 + 0.005)};
    return {{p.x, p.y, bottom}, yawFacing(w.inward), size};
  }

  int randomWall(bool avoid_front) {
    std::vector<int> choices;
    for (size_t k = 0; k < walls_.size(); ++k) {
      // The front wall (k == 0) faces the camera's back: pictures there would not be seen.
      if (avoid_front && k == 0 && walls_.size() > 1) continue;
      choices.push_back(static_cast<int>(k));
    }
    return choices[std::uniform_int_distribution<size_t>(0, choices.size() - 1)(rng_)];
  }

  // Proposals that aim at one stated constraint of i with an already placed object.
  std::optional<kb::OrientedBox> constraintProposal(int i, double z) {
    std::vector<const PlannedConstraint*> mine;
    for (const PlannedConstraint& c : plan_.constraints) {
      const char r = role(c, i);
      if (r == 'a' && (c.b < 0 || placed_[c.b])) mine.push_back(&c);
      if (r == 'b' && c.relation == Relation::Facing && c.a >= 0 && placed_[c.a]) mine.push_back(&c);
    }
    if (mine.empty()) return std::nullopt;
    const PlannedConstraint& c = *mine[std::uniform_int_distribution<size_t>(0, mine.size() - 1)(rng_)];
    const kb::Vec3 size = plan_.objects[i].size_m;
    if (role(c, i) == 'b') {
      // i (or what it carries) is what a faces: put it across from a's front, facing back.
      const kb::OrientedBox& a = placed_[c.a]->box;
      const kb::Vec2 front = frontDirection(a);
      const double d = a.size.y / 2 + size.y / 2 + uniform(1.2, 3.0);
      kb::Vec2 p{a.bottom_centre.x + front.x * d, a.bottom_centre.y + front.y * d};
      return kb::OrientedBox{{p.x, p.y, z}, yawFacing({-front.x, -front.y}), size};
    }
    if (c.b < 0) {
      if (c.relation != Relation::AgainstWall) return std::nullopt;
      int k = randomWall(true);
      double u = uniform(size.x / 2 + 0.02, std::max(size.x / 2 + 0.03, walls_[k].length - size.x / 2 - 0.02));
      return againstWallBox(i, k, u, z);
    }
    const kb::OrientedBox& b = placed_[c.b]->box;
    const kb::Vec2 bc{b.bottom_centre.x, b.bottom_centre.y};
    const kb::Vec2 front = frontDirection(b);
    const double gap = uniform(0.03, 0.35);
    auto at = [&](kb::Vec2 p, double yaw) { return kb::OrientedBox{{p.x, p.y, z}, yaw, size}; };
    auto facing_b = [&](kb::Vec2 p) { return yawFacing({bc.x - p.x, bc.y - p.y}); };
    switch (c.relation) {
      case Relation::LeftOf: case Relation::RightOf: {
        double sign = c.relation == Relation::RightOf ? 1 : -1;
        double reach = std::abs(b.size.x * std::cos(b.yaw_rad)) / 2 + std::abs(b.size.y * std::sin(b.yaw_rad)) / 2;
        kb::Vec2 p{bc.x + sign * (reach + size.x / 2 + gap), bc.y + uniform(-0.15, 0.15)};
        return at(p, uniform(0, 1) < 0.5 ? b.yaw_rad : facing_b(p) + kPi);
      }
      case Relation::InFrontOf: case Relation::Behind: {
        double sign = c.relation == Relation::InFrontOf ? 1 : -1;
        double d = b.size.y / 2 + size.y / 2 + gap;
        kb::Vec2 p{bc.x + sign * front.x * d, bc.y + sign * front.y * d};
        double yaw = uniform(0, 1) < 0.5 ? facing_b(p) : b.yaw_rad;
        return at(p, yaw);
      }
      case Relation::NextTo: case Relation::Near: {
        double angle = uniform(-kPi, kPi);
        double reach = std::max(b.size.x, b.size.y) / 2 + std::max(size.x, size.y) / 2;
        double d = reach + (c.relation == Relation::Near ? uniform(0.1, 1.0) : gap);
        kb::Vec2 p{bc.x + d * std::cos(angle), bc.y + d * std::sin(angle)};
        return at(p, uniform(0, 1) < 0.5 ? b.yaw_rad : facing_b(p) + kPi);
      }
      case Relation::Facing: {
        kb::Vec2 p = randomFloorPoint();
        double d = std::max(1.5, std::hypot(p.x - bc.x, p.y - bc.y));
        kb::Vec2 dir{front.x, front.y};
        p = {bc.x + dir.x * d, bc.y + dir.y * d};  // across from b's front when b faces us
        return at(p, facing_b(p));
      }
      case Relation::Around: {
        int n = static_cast<int>(std::max<size_t>(1, c.group.size()));
        int slot = static_cast<int>(std::find(c.group.begin(), c.group.end(), i) - c.group.begin());
        double angle = b.yaw_rad - kPi / 2 + 2 * kPi * slot / n + uniform(-0.15, 0.15);
        kb::Vec2 dir{std::cos(angle), std::sin(angle)};
        // Distance to b's footprint edge along dir, plus half the chair and a small gap.
        kb::Vec2 local = rotate(dir, -b.yaw_rad);
        double tx = std::abs(local.x) > 1e-9 ? (b.size.x / 2) / std::abs(local.x) : 1e9;
        double ty = std::abs(local.y) > 1e-9 ? (b.size.y / 2) / std::abs(local.y) : 1e9;
        double d = std::min(tx, ty) + size.y / 2 + uniform(0.02, 0.25);
        kb::Vec2 p{bc.x + dir.x * d, bc.y + dir.y * d};
        return at(p, facing_b(p));
      }
      case Relation::Under: {
        kb::Vec2 off = rotate({uniform(-b.size.x / 4, b.size.x / 4), uniform(-b.size.y / 4, b.size.y / 4)}, b.yaw_rad);
        return at({bc.x + off.x, bc.y + off.y}, b.yaw_rad + (uniform(0, 1) < 0.5 ? 0 : kPi / 2));
      }
      case Relation::Above: {
        return at({bc.x, bc.y}, b.yaw_rad);
      }
      default: return std::nullopt;
    }
  }

  std::optional<kb::OrientedBox> priorProposal(int i, double z) {
    // A sample about the parent (on a surface) or about a placed sibling on the floor.
    const PlannedObject& o = plan_.objects[i];
    int ref = -1;
    const char* relation = "sibling";
    if (o.support == PlannedSupport::Object) {
      ref = o.parent;
      relation = "child_parent";
    } else {
      std::vector<int> floor;
      for (size_t j = 0; j < placed_.size(); ++j) {
        if (placed_[j] && plan_.objects[j].support == o.support) floor.push_back(static_cast<int>(j));
      }
      if (floor.empty()) return std::nullopt;
      ref = floor[std::uniform_int_distribution<size_t>(0, floor.size() - 1)(rng_)];
    }
    const kb::RelPosAnswer& r = relpos(i, ref, relation);
    if (r.samples.empty()) return std::nullopt;
    const kb::RelPos& s = r.samples[std::uniform_int_distribution<size_t>(0, r.samples.size() - 1)(rng_)];
    std::normal_distribution<double> noise(0, r.bandwidth_m), turn(0, r.bandwidth_rad);
    const kb::OrientedBox& rb = placed_[ref]->box;
    // Scale parent-relative offsets to this parent's size where the sample came from another.
    kb::Vec2 local{s.x_m + noise(rng_), s.y_m + noise(rng_)};
    kb::Vec2 w = rotate(local, rb.yaw_rad);
    return kb::OrientedBox{{rb.bottom_centre.x + w.x, rb.bottom_centre.y + w.y, z},
                           rb.yaw_rad + s.theta_rad + turn(rng_), o.size_m};
  }

  // --- Placement ----------------------------------------------------------------------------

  bool place(int i) {
    const PlannedObject& o = plan_.objects[i];
    std::optional<Placement> best;
    double best_score = -1e9;
    std::vector<Surface> surfaces;
    if (o.support == PlannedSupport::Object) {
      if (o.parent < 0 || !placed_[o.parent]) return false;
      surfaces = surfacesOf(o.parent);
    }
    const bool use_support_priors = usesSupportPriors(options_.condition);
    for (int attempt = 0; attempt < options_.samples; ++attempt) {
      Placement p;
      const double kind = uniform(0, 1);
      if (o.support == PlannedSupport::Wall) {
        int k = randomWall(true);
        double bottom = o.model.elevation_m > 0.3 ? o.model.elevation_m : std::max(0.15, 1.5 - o.size_m.z / 2);
        if (standsOnTheFloor(o.category)) bottom = 0;  // a door or radiator on its wall, at the floor
        if (bottom + o.size_m.z > room_.height_m) bottom = std::max(0.11, room_.height_m - o.size_m.z - 0.05);
        double lo = o.size_m.x / 2 + 0.02, hi = walls_[k].length - o.size_m.x / 2 - 0.02;
        if (hi < lo) continue;
        double u = uniform(lo, hi);
        // "Above X": over X's position along the wall nearest to it.
        for (const PlannedConstraint& c : plan_.constraints) {
          if (c.a == i && c.relation == Relation::Above && c.b >= 0 && placed_[c.b] && kind < 0.7) {
            const kb::OrientedBox& b = placed_[c.b]->box;
            k = againstWallIndex(b, true, room_.polygon);
            if (k < 0) k = nearestWall({b.bottom_centre.x, b.bottom_centre.y});
            const Wall& w = walls_[k];
            u = ((b.bottom_centre.x - w.a.x) * (w.b.x - w.a.x) + (b.bottom_centre.y - w.a.y) * (w.b.y - w.a.y)) / w.length;
            u = std::clamp(u + uniform(-0.1, 0.1), o.size_m.x / 2 + 0.02, std::max(o.size_m.x / 2 + 0.03, w.length - o.size_m.x / 2 - 0.02));
            bottom = std::max(bottom, b.top() + uniform(0.15, 0.4));
            if (bottom + o.size_m.z > room_.height_m) bottom = room_.height_m - o.size_m.z - 0.02;
          }
        }
        p.box = againstWallBox(i, k, u, bottom);
        p.wall = k;
      } else if (o.support == PlannedSupport::Ceiling) {
        kb::Vec2 xy = randomFloorPoint();
        if (auto c = constraintProposal(i, 0); c && kind < 0.7) xy = {c->bottom_centre.x, c->bottom_centre.y};
        p.box = {{xy.x, xy.y, room_.height_m - o.size_m.z}, uniform(-kPi, kPi), o.size_m};
      } else if (o.support == PlannedSupport::Floor) {
        std::optional<kb::OrientedBox> proposal;
        if (kind < 0.55) proposal = constraintProposal(i, 0);
        if (!proposal && kind < 0.8 && use_support_priors) proposal = priorProposal(i, 0);
        if (!proposal && kind < 0.9 && use_support_priors && wallAffine(o.category, kb_.taxonomy())) {
          int k = randomWall(true);
          double lo = o.size_m.x / 2 + 0.02, hi = walls_[k].length - o.size_m.x / 2 - 0.02;
          if (hi > lo) proposal = againstWallBox(i, k, uniform(lo, hi), 0);
        }
        if (!proposal) {
          kb::Vec2 xy = randomFloorPoint();
          double yaw = yawFacing({-xy.x, -xy.y});
          if (uniform(0, 1) < 0.5) yaw = kPi / 2 * std::floor(uniform(0, 4));
          proposal = kb::OrientedBox{{xy.x, xy.y, 0}, yaw, o.size_m};
        }
        p.box = *proposal;
      } else {
        const Surface* s = drawSurface(i, surfaces);
        if (!s) return false;
        p.surface = s->index;
        std::optional<kb::OrientedBox> proposal;
        if (kind < 0.4) proposal = constraintProposal(i, s->z);
        if (!proposal && kind < 0.75 && usesPlacementPriors(options_.condition)) proposal = priorProposal(i, s->z);
        if (!proposal) {
          double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
          for (const kb::Vec2& v : s->world) {
            min_x = std::min(min_x, v.x); max_x = std::max(max_x, v.x);
            min_y = std::min(min_y, v.y); max_y = std::max(max_y, v.y);
          }
          double yaw = placed_[o.parent]->box.yaw_rad;
          if (!use_support_priors) yaw = uniform(-kPi, kPi);
          proposal = kb::OrientedBox{{uniform(min_x, max_x), uniform(min_y, max_y), s->z}, yaw, o.size_m};
        }
        proposal->bottom_centre.z = s->z;
        p.box = *proposal;
        // A printer deeper than a narrow cabinet top fits across it: a quarter turn, then the
        // middle of the surface, before giving up on this sample.
        if (footprintShareOutside(p.box, s->world) > 0.05) fitAcross(p.box, *s);
        if (footprintShareOutside(p.box, s->world) > 0.05) continue;
        if (p.box.size.z > s->clearance + 1e-6) continue;
      }
      if (!insideRoom(p.box) || collides(i, p.box)) continue;
      const Surface* on_surface = nullptr;
      for (const Surface& sf : surfaces) {
        if (sf.index == p.surface) on_surface = &sf;
      }
      double sc = score(i, p, on_surface) + uniform(0, 1e-3);
      if (sc > best_score) {
        best_score = sc;
        best = p;
      }
    }
    if (!best) return false;
    placed_[i] = best;
    return true;
  }

  // Tries the box turned by a quarter (either way) where it stands, then at the surface's
  // middle in both turns; keeps the first that lies on the surface, else leaves the box as it was.
  void fitAcross(kb::OrientedBox& box, const Surface& s) const {
    kb::Vec2 middle{0, 0};
    for (const kb::Vec2& v : s.world) middle = {middle.x + v.x / s.world.size(), middle.y + v.y / s.world.size()};
    for (const kb::Vec2 at : {kb::Vec2{box.bottom_centre.x, box.bottom_centre.y}, middle}) {
      for (const double turn : {0.0, kPi / 2, -kPi / 2}) {
        kb::OrientedBox tried = box;
        tried.bottom_centre.x = at.x;
        tried.bottom_centre.y = at.y;
        tried.yaw_rad = kb::wrapAngle(box.yaw_rad + turn);
        if (footprintShareOutside(tried, s.world) <= 0.05) {
          box = tried;
          return;
        }
      }
    }
  }

  int nearestWall(kb::Vec2 p) const {
    int best = 0;
    double best_d = 1e9;
    for (size_t k = 0; k < walls_.size(); ++k) {
      const Wall& w = walls_[k];
      double t = std::clamp(((p.x - w.a.x) * (w.b.x - w.a.x) + (p.y - w.a.y) * (w.b.y - w.a.y)) / (w.length * w.length), 0.0, 1.0);
      double d = std::hypot(p.x - (w.a.x + t * (w.b.x - w.a.x)), p.y - (w.a.y + t * (w.b.y - w.a.y)));
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(k);
      }
    }
    return best;
  }

  const ScenePlan& plan_;
  const kb::KnowledgeBase& kb_;
  const LayoutOptions& options_;
  std::mt19937_64& rng_;
  const kb::Priors* priors_ = nullptr;
  Room room_;
  std::vector<Wall> walls_;
  std::set<int> reached_;  // objects a support tree reached, placed or reported
  std::map<std::string, double> interior_share_;  // category -> P(up-interior surface)
  Camera camera_;
  ViewAxes view_;
  std::vector<std::optional<Placement>> placed_;
  std::vector<std::vector<int>> children_;
  std::map<std::string, kb::RelPosAnswer> relpos_;
};

}  // namespace

Room roomFor(const std::string& scene_type, double floor_footprint_m2) {
  static const std::map<std::string, std::pair<double, double>> kBase = {
      {"office", {4.0, 3.5}},      {"bedroom", {4.2, 4.0}}, {"living room", {5.0, 4.5}},
      {"dining room", {4.5, 4.0}}, {"kitchen", {4.0, 3.5}}, {"bathroom", {3.0, 2.6}}};
  auto it = kBase.find(scene_type);
  auto [w, d] = it == kBase.end() ? std::pair<double, double>{4.5, 4.0} : it->second;
  // Furniture should cover at most about a third of the floor.
  double needed = floor_footprint_m2 * 3.0;
  if (needed > w * d) {
    double f = std::sqrt(needed / (w * d));
    w *= f;
    d *= f;
  }
  Room room;
  room.name = scene_type;
  room.polygon = {{-w / 2, -d / 2}, {w / 2, -d / 2}, {w / 2, d / 2}, {-w / 2, d / 2}};
  room.height_m = 2.6;
  return room;
}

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

kb::Result<Scene> layoutScene(const ScenePlan& plan, const kb::KnowledgeBase& kb, const LayoutOptions& options,
                              std::mt19937_64& rng) {
  Layout layout(plan, kb, options, rng);
  return layout.run();
}

}  // namespace generate
