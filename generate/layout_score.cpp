// Scoring a candidate: L = 0.25 L_obj + 0.75 L_rel (the paper's weights), plus the functional
// terms of the zone rules and the look-ahead for what is still to come.
//
// L_rel: the share of the object's stated constraints that hold (metrics.md predicates),
// counting constraints of unplaced objects that rest on it (a television's place its stand),
// and whether there is room, at this placement, for the objects still to come beside it or
// around it. L_obj: the kernel similarity to the KB's relative-position samples about the
// parent and the nearest placed sibling, from a k-d tree per category pair (relpos_index.h).
// Functional terms (placement-prior conditions): backs to walls, a bed's head to a wall,
// nightstands at the head, seats facing their focus, chairs at their table, and room for the
// zone's members around an anchor.
#include <algorithm>
#include <cmath>
#include <mutex>

#include "generate/box_tests.h"
#include "layout_internal.h"

namespace generate::layout_detail {

namespace {

double yawFacing(kb::Vec2 direction) { return std::atan2(direction.x, -direction.y); }

/// The front of a points at b's centre within `max_deg` (0 .. 1: 1 straight at it).
double aimScore(const kb::OrientedBox& a, const kb::OrientedBox& b) {
  const kb::Vec2 f = frontDirection(a);
  const kb::Vec3 ca = boxCentre(a), cb = boxCentre(b);
  const double dx = cb.x - ca.x, dy = cb.y - ca.y, len = std::hypot(dx, dy);
  if (len < 1e-9) return 0;
  return std::max(0.0, (f.x * dx + f.y * dy) / len);
}

bool aims(const kb::OrientedBox& a, const kb::OrientedBox& b, double max_deg) {
  return aimScore(a, b) >= std::cos(max_deg * kPi / 180);
}

/// Process-wide k-d trees per (priors, key): the KB is read-only once built.
std::shared_ptr<const RelPosIndex> sharedIndex(const kb::Priors* priors, const std::string& key,
                                               const kb::RelPosAnswer& answer) {
  static std::mutex mutex;
  static std::map<std::pair<const kb::Priors*, std::string>, std::shared_ptr<const RelPosIndex>> cache;
  std::lock_guard<std::mutex> lock(mutex);
  auto& slot = cache[{priors, key}];
  if (!slot) slot = std::make_shared<const RelPosIndex>(answer);
  return slot;
}

}  // namespace

// --- Constraints ------------------------------------------------------------------------------

// Bounded by the object count, so a support cycle cannot hang it.
bool Layout::descendantOf(int d, int i) const {
  size_t steps = 0;
  for (int p = d; p >= 0 && plan_.objects[static_cast<size_t>(p)].support == PlannedSupport::Object &&
                  steps++ <= plan_.objects.size();) {
    p = plan_.objects[static_cast<size_t>(p)].parent;
    if (p == i) return true;
  }
  return false;
}

char Layout::role(const PlannedConstraint& c, int i) const {
  auto stands_for = [&](int x) {
    return x == i || (x >= 0 && !placed_[static_cast<size_t>(x)] && descendantOf(x, i));
  };
  if (stands_for(c.a) || std::any_of(c.group.begin(), c.group.end(), stands_for)) return 'a';
  if (stands_for(c.b)) return 'b';
  return '-';
}

bool Layout::holds(const PlannedConstraint& c, int i, const kb::OrientedBox& box) const {
  const bool i_is_a = role(c, i) == 'a';
  if (c.b < 0) {
    if (c.relation == Relation::AgainstWall) return againstWallIndex(box, true, room_.polygon) >= 0;
    return plan_.objects[static_cast<size_t>(i)].support == PlannedSupport::Wall;
  }
  const int other = i_is_a ? c.b : c.a;
  if (!placed_[static_cast<size_t>(other)]) return true;  // judged when the other one is placed
  const kb::OrientedBox& a = i_is_a ? box : placed_[static_cast<size_t>(c.a)]->box;
  const kb::OrientedBox& b = i_is_a ? placed_[static_cast<size_t>(c.b)]->box : box;
  const bool b_front = items_[static_cast<size_t>(c.b)].has_front;
  switch (c.relation) {
    case Relation::On: case Relation::Inside: return true;  // by construction of the support
    case Relation::Under: {
      std::vector<SupportLevel> levels;
      if (placed_[static_cast<size_t>(c.b)] && i_is_a) {
        for (const Surface& s : surfacesOf(c.b)) levels.push_back({s.z, s.world, s.interior});
      }
      return underBox(a, b, levels);
    }
    case Relation::Above: return aboveBox(a, b);
    case Relation::NextTo: return nextToBox(a, b);
    case Relation::Near: return nearBox(a, b);
    case Relation::LeftOf: return leftOfBox(a, b, view_);
    case Relation::RightOf: return rightOfBox(a, b, view_);
    case Relation::InFrontOf: return inFrontOfBox(a, b, b_front, view_);
    case Relation::Behind: return behindBox(a, b, b_front, view_);
    case Relation::Facing: return facingBox(a, true, b);
    case Relation::Around: return nextToBox(a, b) && facingBox(a, true, b);
    case Relation::AgainstWall: case Relation::OnWall: return true;
  }
  return true;
}

std::optional<kb::OrientedBox> Layout::besideBox(Relation relation, const kb::Vec3& size,
                                                 const kb::OrientedBox& b) const {
  const kb::Vec2 bc{b.bottom_centre.x, b.bottom_centre.y};
  const kb::Vec2 front = frontDirection(b);
  const double gap = 0.1;
  switch (relation) {
    case Relation::LeftOf: case Relation::RightOf: {
      const double sign = relation == Relation::RightOf ? 1 : -1;
      const double reach = std::abs(b.size.x * std::cos(b.yaw_rad)) / 2 + std::abs(b.size.y * std::sin(b.yaw_rad)) / 2;
      return kb::OrientedBox{{bc.x + sign * (reach + size.x / 2 + gap), bc.y, b.bottom_centre.z}, b.yaw_rad, size};
    }
    case Relation::InFrontOf: case Relation::Behind: {
      const double sign = relation == Relation::InFrontOf ? 1 : -1;
      const double d = b.size.y / 2 + size.y / 2 + gap;
      return kb::OrientedBox{{bc.x + sign * front.x * d, bc.y + sign * front.y * d, b.bottom_centre.z}, b.yaw_rad, size};
    }
    default: return std::nullopt;
  }
}

bool Layout::proxyFits(const kb::OrientedBox& proxy, int except) const {
  if (!insideRoom(proxy) || inReserve(-1, proxy)) return false;
  for (size_t j = 0; j < placed_.size(); ++j) {
    if (!placed_[j] || static_cast<int>(j) == except) continue;
    if (plan_.objects[j].support != PlannedSupport::Floor) continue;
    if (items_[j].role == FurnitureRole::FloorCovering) continue;
    if (boxesCollide(proxy, placed_[j]->box)) return false;
  }
  return true;
}

bool Layout::roomBeside(const PlannedConstraint& c, int i, const Placement& p, const Surface* surface) const {
  if (c.a < 0 || placed_[static_cast<size_t>(c.a)] || c.b != i) return true;
  auto proxy = besideBox(c.relation, items_[static_cast<size_t>(c.a)].size, p.box);
  if (!proxy) return true;
  if (!insideRoom(*proxy) || boxesCollide(*proxy, p.box)) return false;
  if (surface && footprintShareOutside(*proxy, surface->world) > 0.1) return false;
  for (size_t j = 0; j < placed_.size(); ++j) {
    if (placed_[j] && static_cast<int>(j) != plan_.objects[static_cast<size_t>(i)].parent &&
        items_[j].role != FurnitureRole::FloorCovering && boxesCollide(*proxy, placed_[j]->box)) {
      return false;
    }
  }
  return true;
}

bool Layout::roomAround(const PlannedConstraint& c, const Placement& p) const {
  const kb::OrientedBox& b = p.box;
  const int n = static_cast<int>(c.group.size());
  for (int slot = 0; slot < n; ++slot) {
    const kb::Vec3 size = items_[static_cast<size_t>(c.group[static_cast<size_t>(slot)])].size;
    const double angle = b.yaw_rad - kPi / 2 + 2 * kPi * slot / n;
    const kb::Vec2 dir{std::cos(angle), std::sin(angle)};
    const double c0 = std::cos(-b.yaw_rad), s0 = std::sin(-b.yaw_rad);
    const kb::Vec2 local{c0 * dir.x - s0 * dir.y, s0 * dir.x + c0 * dir.y};
    const double tx = std::abs(local.x) > 1e-9 ? (b.size.x / 2) / std::abs(local.x) : 1e9;
    const double ty = std::abs(local.y) > 1e-9 ? (b.size.y / 2) / std::abs(local.y) : 1e9;
    const double d = std::min(tx, ty) + size.y / 2 + 0.05;
    const kb::Vec2 q{b.bottom_centre.x + dir.x * d, b.bottom_centre.y + dir.y * d};
    const kb::OrientedBox chair{{q.x, q.y, 0}, yawFacing({-dir.x, -dir.y}), size};
    if (!proxyFits(chair, -1)) return false;
  }
  return true;
}

double Layout::relationScore(int i, const Placement& p, const Surface* surface, int& n) {
  int met = 0;
  n = 0;
  for (const PlannedConstraint& c : plan_.constraints) {
    if (c.b == i && c.relation == Relation::Around && !c.group.empty() &&
        !placed_[static_cast<size_t>(c.group.front())]) {
      ++n;
      met += roomAround(c, p) ? 1 : 0;
      continue;
    }
    if (c.b == i && c.a >= 0 && !placed_[static_cast<size_t>(c.a)] && besideBox(c.relation, {0.1, 0.1, 0.1}, p.box)) {
      ++n;
      met += roomBeside(c, i, p, surface) ? 1 : 0;
      continue;
    }
    if (role(c, i) == '-') continue;
    ++n;
    met += holds(c, i, p.box) ? 1 : 0;
  }
  return n ? static_cast<double>(met) / n : 1.0;
}

// --- Relative-position priors -------------------------------------------------------------------

const RelPosPrior& Layout::relpos(int i, int ref, const char* relation) {
  const std::string key = plan_.objects[static_cast<size_t>(i)].category + "|" +
                          plan_.objects[static_cast<size_t>(ref)].category + "|" + relation + "|" + plan_.scene_type;
  auto cached = relpos_.find(key);
  if (cached == relpos_.end()) {
    RelPosPrior prior;
    // Answers that had to back off far (the object to a grandparent, the reference at all)
    // say little about this pair and are treated as none.
    if (priors_) {
      if (auto r = priors_->relativePositions(plan_.objects[static_cast<size_t>(i)].category,
                                              plan_.objects[static_cast<size_t>(ref)].category, relation,
                                              plan_.scene_type);
          r && r->obj_backoff.level <= 1 && r->ref_backoff.level == 0) {
        prior.answer = std::move(r).value();
      }
    }
    if (!prior.answer.samples.empty()) prior.index = sharedIndex(priors_, key, prior.answer);
    cached = relpos_.emplace(key, std::move(prior)).first;
  }
  return cached->second;
}

double Layout::priorScore(int i, const kb::OrientedBox& box, int ref, const char* relation) {
  const RelPosPrior& a = relpos(i, ref, relation);
  if (!a.index) return 0.5;
  const kb::OrientedBox& r = placed_[static_cast<size_t>(ref)]->box;
  const kb::Vec3 local = r.toLocal(box.bottom_centre);
  return a.index->kernel(local.x, local.y, kb::wrapAngle(box.yaw_rad - r.yaw_rad));
}

int Layout::nearestSibling(int i, const kb::OrientedBox& box) const {
  const PlannedObject& o = plan_.objects[static_cast<size_t>(i)];
  int best = -1;
  double best_gap = 2.0;
  for (size_t j = 0; j < placed_.size(); ++j) {
    if (!placed_[j] || static_cast<int>(j) == i) continue;
    const PlannedObject& s = plan_.objects[j];
    if (items_[j].role == FurnitureRole::Door || items_[j].role == FurnitureRole::Window) continue;
    if (s.support != o.support || (o.support == PlannedSupport::Object && s.parent != o.parent)) continue;
    const double gap = kb::footprintGap(box, placed_[j]->box);
    if (gap < best_gap) best_gap = gap, best = static_cast<int>(j);
  }
  return best;
}

// --- Functional terms -------------------------------------------------------------------------

double Layout::memberRoom(int i, const Placement& p) const {
  // Room at this placement of an anchor for its zone's members, by proxies at their rule
  // places (no tuck): the share that fit.
  const Item& it = items_[static_cast<size_t>(i)];
  if (it.zone < 0) return 1;
  const Zone& z = zones_[static_cast<size_t>(it.zone)];
  if (z.anchor != i || z.members.empty()) return 1;
  auto* self = const_cast<Layout*>(this);
  // Place the anchor provisionally so the rule boxes can be computed about it.
  std::optional<Placement> saved = self->placed_[static_cast<size_t>(i)];
  self->placed_[static_cast<size_t>(i)] = p;
  int total = 0, fit = 0;
  for (int m : z.members) {
    const Item& mi = items_[static_cast<size_t>(m)];
    std::optional<kb::OrientedBox> proxy;
    switch (z.kind) {
      case ZoneKind::Sleep:
        if (mi.role == FurnitureRole::Nightstand) proxy = nightstandBox(m, z, mi.slot % 2);
        break;
      case ZoneKind::Work:
        if (mi.role != FurnitureRole::TrashCan && mi.role != FurnitureRole::FloorCovering)
          proxy = deskChairBox(m, i, -0.05, 0);
        break;
      case ZoneKind::Dining:
        if (mi.role != FurnitureRole::FloorCovering) proxy = seatAtTableBox(m, i, mi.slot, mi.slots, -0.05);
        break;
      case ZoneKind::Seating:
        if (m == z.main_seat && z.focus == i) {
          const kb::Vec2 f = frontDirection(p.box);
          const double d = p.box.size.y / 2 + mi.size.y / 2 + 2.0;
          proxy = kb::OrientedBox{{p.box.bottom_centre.x + f.x * d, p.box.bottom_centre.y + f.y * d, 0},
                                  p.box.yaw_rad + kPi, mi.size};
        } else if (mi.role == FurnitureRole::CoffeeTable && z.anchor == i && z.focus < 0) {
          const kb::Vec2 f = frontDirection(p.box);
          const double d = p.box.size.y / 2 + mi.size.y / 2 + 0.4;
          proxy = kb::OrientedBox{{p.box.bottom_centre.x + f.x * d, p.box.bottom_centre.y + f.y * d, 0},
                                  p.box.yaw_rad, mi.size};
        }
        break;
    }
    if (!proxy) continue;
    ++total;
    if (proxyFits(*proxy, i) && !boxesCollide(*proxy, p.box)) ++fit;
  }
  self->placed_[static_cast<size_t>(i)] = saved;
  return total ? static_cast<double>(fit) / total : 1.0;
}

double Layout::functionalScore(int i, const Placement& p) {
  const Item& it = items_[static_cast<size_t>(i)];
  const PlannedObject& o = plan_.objects[static_cast<size_t>(i)];
  const kb::OrientedBox& box = p.box;
  double s = 0;
  const bool floor = o.support == PlannedSupport::Floor;
  const bool against = floor && (it.wall_affine || it.role == FurnitureRole::Door) &&
                       againstWallIndex(box, true, room_.polygon) >= 0;
  if (it.wall_strict && against) s += 0.45;
  else if (it.wall_affine && against) s += 0.15;
  auto placed_box = [&](int k) -> const kb::OrientedBox* {
    return k >= 0 && placed_[static_cast<size_t>(k)] ? &placed_[static_cast<size_t>(k)]->box : nullptr;
  };
  if (it.role == FurnitureRole::Door) {
    // Doors near a corner, as in most rooms, leave the long runs of wall free.
    s += 0.2 * (1.0 - std::min(1.0, std::max(0.0, cornerDistance(box) - box.size.x / 2 - 0.1) / 1.5));
  }
  if (it.role == FurnitureRole::Bed && floor) {
    // Nightstands the text puts left or right of the bed want the head on the back wall,
    // where the viewer's left and right are the bed's sides.
    bool sided = false;
    for (const PlannedConstraint& c : plan_.constraints) {
      sided = sided || (c.b == i && (c.relation == Relation::LeftOf || c.relation == Relation::RightOf));
    }
    if (sided) s += 0.25 * aimScore(box, {{box.bottom_centre.x, box.bottom_centre.y - 5, 0}, 0, {0.1, 0.1, 0.1}});
  }
  if (it.zone >= 0) {
    const Zone& z = zones_[static_cast<size_t>(it.zone)];
    if (z.anchor == i) s += 0.5 * memberRoom(i, p);
    switch (z.kind) {
      case ZoneKind::Sleep:
        if (it.role == FurnitureRole::Nightstand) {
          if (const kb::OrientedBox* bed = placed_box(z.anchor)) {
            const kb::Vec3 local = bed->toLocal(box.bottom_centre);
            const bool beside = kb::footprintGap(box, *bed) <= 0.3 && local.y >= 0 &&
                                std::abs(local.x) >= bed->size.x / 2 - 0.05;
            if (beside) s += 0.35;
          }
        }
        break;
      case ZoneKind::Work:
        if (isSeat(it.role)) {
          if (const kb::OrientedBox* desk = placed_box(z.anchor)) {
            const kb::Vec3 local = desk->toLocal(box.bottom_centre);
            if (local.y < 0 && aims(box, *desk, 30) && kb::footprintGap(box, *desk) <= 0.4) s += 0.35;
          }
        }
        break;
      case ZoneKind::Dining:
        if (isSeat(it.role)) {
          if (const kb::OrientedBox* table = placed_box(z.anchor)) {
            if (aims(box, *table, 35) && kb::footprintGap(box, *table) <= 0.4) s += 0.35;
            s += 0.1 * (1.0 - std::min(1.0, kb::footprintGap(box, *table) / 0.4));
          }
        }
        break;
      case ZoneKind::Seating: {
        const kb::OrientedBox* focus = placed_box(z.focus);
        const kb::OrientedBox* centre = placed_box(z.centre);
        const kb::OrientedBox* seat = placed_box(z.main_seat);
        if (it.role == FurnitureRole::Sofa || it.role == FurnitureRole::Armchair) {
          double aim = 0;
          // Facing the focus counts in full when the focus faces back (a television seen
          // from the front), a little when it is seen from the side.
          if (focus) aim = std::max(aim, aims(box, *focus, 30) ? (aims(*focus, box, 45) ? 1.0 : 0.4) : 0.0);
          if (centre) aim = std::max(aim, aims(box, *centre, 40) ? 1.0 : 0.0);
          if (!focus && !centre && seat && i != z.main_seat) aim = aims(box, *seat, 40) ? 1.0 : 0.0;
          s += 0.35 * aim;
          if (focus) {
            const double d = kb::footprintGap(box, *focus);
            if (d >= 1.2 && d <= 3.6) s += 0.1;
          }
        }
        if (it.role == FurnitureRole::CoffeeTable && seat) {
          const kb::Vec3 local = seat->toLocal(box.bottom_centre);
          if (local.y < 0 && kb::footprintGap(box, *seat) <= 0.7) s += 0.3;
        }
        if ((it.role == FurnitureRole::SideTable || it.role == FurnitureRole::FloorLamp) && seat) {
          if (kb::footprintGap(box, *seat) <= 0.3) s += 0.2;
        }
        if (it.role == FurnitureRole::Speaker && focus && kb::footprintGap(box, *focus) <= 0.5) s += 0.2;
        break;
      }
    }
  }
  if (it.role == FurnitureRole::Television) {
    for (const Zone& z : zones_) {
      if (const kb::OrientedBox* seat = placed_box(z.main_seat); seat && z.kind == ZoneKind::Seating) {
        if (aims(box, *seat, 30)) s += 0.25;
      }
    }
  }
  if (it.role == FurnitureRole::FloorCovering && floor) {
    // A rug lies under the middle of its group (the coffee table, the dining table, the
    // bed's foot), the more of the group on it the better, and not under wall furniture.
    const Zone* z = it.zone >= 0 ? &zones_[static_cast<size_t>(it.zone)] : nullptr;
    const int middle = !z ? -1 : z->kind == ZoneKind::Seating ? (z->centre >= 0 ? z->centre : z->main_seat) : z->anchor;
    int on = 0;
    for (size_t j = 0; j < placed_.size(); ++j) {
      if (!placed_[j] || plan_.objects[j].support != PlannedSupport::Floor || static_cast<int>(j) == i) continue;
      const kb::OrientedBox& b = placed_[j]->box;
      if (!box.footprintContains({b.bottom_centre.x, b.bottom_centre.y})) continue;
      if (static_cast<int>(j) == middle) s += 0.4;
      else if (items_[j].wall_strict && items_[j].role != FurnitureRole::Bed) s -= 0.2;
      else if (z && items_[j].zone == it.zone) ++on;
    }
    s += 0.05 * std::min(4, on);
  }
  return s;
}

double Layout::score(int i, const Placement& p, const Surface* surface) {
  const PlannedObject& o = plan_.objects[static_cast<size_t>(i)];
  int n = 0;
  const double l_rel = relationScore(i, p, surface, n);
  // L_obj: relative-position priors about the parent and the nearest placed sibling.
  double l_obj = 0.5;
  const bool use_priors = usesPlacementPriors(options_.condition) || (usesSpatialGrounding(options_.condition) && n > 0);
  if (use_priors && priors_) {
    double sum = 0;
    int terms = 0;
    if (o.support == PlannedSupport::Object && o.parent >= 0) {
      sum += priorScore(i, p.box, o.parent, "child_parent");
      ++terms;
    }
    const int sibling = nearestSibling(i, p.box);
    if (sibling >= 0) {
      sum += priorScore(i, p.box, sibling, "sibling");
      ++terms;
    }
    if (terms) l_obj = sum / terms;
  }
  double bonus = 0;
  if (functional_) {
    bonus += functionalScore(i, p);
  } else if (o.support == PlannedSupport::Floor && usesSupportPriors(options_.condition) &&
             items_[static_cast<size_t>(i)].wall_affine && againstWallIndex(p.box, true, room_.polygon) >= 0) {
    bonus += 0.15;
  }
  if (o.region == "corner") bonus += 0.3 * (1.0 - std::min(1.0, cornerDistance(p.box) / 1.5));
  if (o.region == "center") {
    bonus += 0.3 * (1.0 - std::min(1.0, std::hypot(p.box.bottom_centre.x, p.box.bottom_centre.y) / 1.5));
  }
  return 0.25 * l_obj + 0.75 * l_rel + bonus;
}

}  // namespace generate::layout_detail
