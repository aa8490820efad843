// Candidate placements. A floor object draws its proposal from one of several generators,
// weighted by what applies to it: its stated constraints with placed objects (and, for the
// object a relation refers to, the mirror of a placed partner's), its zone's rules, the KB's
// relative-position samples, the walls (back to a wall), its stated region, and uniformly.
// Objects on a surface draw the surface by P_surf_sup and area first.
#include <algorithm>
#include <cmath>

#include "generate/box_tests.h"
#include "layout_internal.h"

namespace generate::layout_detail {

namespace {

double yawFacing(kb::Vec2 direction) { return std::atan2(direction.x, -direction.y); }

kb::Vec2 rotate(kb::Vec2 v, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x - s * v.y, s * v.x + c * v.y};
}

/// The world box at (x, y) in `ref`'s frame, turned by `dyaw` from ref's yaw.
kb::OrientedBox inFrame(const kb::OrientedBox& ref, double x, double y, double dyaw, double z, kb::Vec3 size) {
  const kb::Vec2 w = rotate({x, y}, ref.yaw_rad);
  return {{ref.bottom_centre.x + w.x, ref.bottom_centre.y + w.y, z}, ref.yaw_rad + dyaw, size};
}

/// Distance from a box's centre to its footprint edge along a unit direction.
double reachAlong(const kb::OrientedBox& b, kb::Vec2 dir) {
  const kb::Vec2 local = rotate(dir, -b.yaw_rad);
  const double tx = std::abs(local.x) > 1e-9 ? (b.size.x / 2) / std::abs(local.x) : 1e9;
  const double ty = std::abs(local.y) > 1e-9 ? (b.size.y / 2) / std::abs(local.y) : 1e9;
  return std::min(tx, ty);
}

}  // namespace

double Layout::uniform(double lo, double hi) {
  if (hi <= lo) return lo;
  return std::uniform_real_distribution<double>(lo, hi)(rng_);
}

kb::Vec2 Layout::randomFloorPoint() {
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (const kb::Vec2& v : room_.polygon) {
    min_x = std::min(min_x, v.x), max_x = std::max(max_x, v.x);
    min_y = std::min(min_y, v.y), max_y = std::max(max_y, v.y);
  }
  for (int tries = 0; tries < 20; ++tries) {
    const kb::Vec2 p{uniform(min_x, max_x), uniform(min_y, max_y)};
    if (kb::contains(room_.polygon, p)) return p;
  }
  return {0, 0};
}

int Layout::randomWall() {
  std::vector<int> choices;
  for (size_t k = 0; k < walls_.size(); ++k) {
    // The front wall (k == 0) is behind the camera's view: nothing is put against it.
    if (k == 0 && walls_.size() > 1) continue;
    if (walls_[k].length < 0.3) continue;
    choices.push_back(static_cast<int>(k));
  }
  if (choices.empty()) return 0;
  // Longer walls are proposed more often.
  std::vector<double> w;
  for (int k : choices) w.push_back(walls_[static_cast<size_t>(k)].length);
  std::discrete_distribution<size_t> pick(w.begin(), w.end());
  return choices[pick(rng_)];
}

kb::OrientedBox Layout::againstWallBox(int i, int k, double u, double bottom) const {
  const Wall& w = walls_[static_cast<size_t>(k)];
  const kb::Vec3 size = items_[static_cast<size_t>(i)].size;
  const kb::Vec2 p{w.a.x + w.along.x * u + w.inward.x * (size.y / 2 + 0.005),
                   w.a.y + w.along.y * u + w.inward.y * (size.y / 2 + 0.005)};
  return {{p.x, p.y, bottom}, yawFacing(w.inward), size};
}

std::optional<kb::OrientedBox> Layout::againstWall(int i, double z) {
  const int k = randomWall();
  const kb::Vec3 size = items_[static_cast<size_t>(i)].size;
  const double lo = size.x / 2 + 0.02, hi = walls_[static_cast<size_t>(k)].length - size.x / 2 - 0.02;
  if (hi < lo) return std::nullopt;
  // Half the time slid into a corner of the wall.
  double u = uniform(lo, hi);
  const double r = uniform(0, 1);
  if (r < 0.25) u = lo + uniform(0, 0.15);
  else if (r < 0.5) u = hi - uniform(0, 0.15);
  return againstWallBox(i, k, u, z);
}

kb::OrientedBox Layout::uniformFloorBox(int i) {
  const kb::Vec2 xy = randomFloorPoint();
  double yaw = yawFacing({-xy.x, -xy.y});
  if (uniform(0, 1) < 0.5) yaw = kPi / 2 * std::floor(uniform(0, 4));
  return {{xy.x, xy.y, 0}, yaw, items_[static_cast<size_t>(i)].size};
}

// --- Surfaces -----------------------------------------------------------------------------------

std::vector<Surface> Layout::surfacesOf(int p) const {
  const PlannedObject& o = plan_.objects[static_cast<size_t>(p)];
  const kb::OrientedBox& box = placed_[static_cast<size_t>(p)]->box;
  const kb::Vec3 size = items_[static_cast<size_t>(p)].size;
  std::vector<Surface> out;
  const kb::Vec3 model = o.model.size_m;
  const double sx = model.x > 0 ? size.x / model.x : 1, sy = model.y > 0 ? size.y / model.y : 1;
  const double sz = model.z > 0 ? size.z / model.z : 1;
  for (size_t k = 0; k < o.model.surfaces.size(); ++k) {
    const kb::SupportSurface& s = o.model.surfaces[k];
    Surface w;
    for (const kb::Vec2& v : s.polygon) {
      const kb::Vec2 r = rotate({v.x * sx, v.y * sy}, box.yaw_rad);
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

const Surface* Layout::drawSurface(int i, const std::vector<Surface>& surfaces) {
  const PlannedObject& o = plan_.objects[static_cast<size_t>(i)];
  const kb::Vec3 size = items_[static_cast<size_t>(i)].size;
  // P_surf_sup(up-interior | category), read once per object.
  double& p_interior = p_interior_[static_cast<size_t>(i)];
  if (p_interior < 0) {
    p_interior = 0.3;
    if (priors_ && usesSupportPriors(options_.condition)) {
      p_interior = 0;
      for (const auto& item : priors_->supportSurfaces(o.category).items) {
        if (item.name == "up-interior") p_interior = item.probability;
      }
    }
  }
  std::vector<double> weights;
  for (const Surface& s : surfaces) {
    const double area = std::max(1e-4, kb::signedArea(s.world));
    const bool fits = s.clearance >= size.z && area >= 0.6 * size.x * size.y;
    weights.push_back(fits ? area * (s.interior ? p_interior + 0.05 : 1.0 - p_interior + 0.05) : 0);
  }
  if (std::all_of(weights.begin(), weights.end(), [](double w) { return w <= 0; })) return nullptr;
  std::discrete_distribution<size_t> pick(weights.begin(), weights.end());
  return &surfaces[pick(rng_)];
}

std::optional<kb::OrientedBox> Layout::surfaceProposal(int i, const Surface& s) {
  const PlannedObject& o = plan_.objects[static_cast<size_t>(i)];
  const kb::OrientedBox& parent = placed_[static_cast<size_t>(o.parent)]->box;
  const kb::Vec3 size = items_[static_cast<size_t>(i)].size;
  const double kind = uniform(0, 1);
  std::optional<kb::OrientedBox> proposal;
  // A television stands centred on its stand (or table), facing where it faces.
  const FurnitureRole role = items_[static_cast<size_t>(i)].role;
  if (role == FurnitureRole::Television && kind < 0.6) {
    double cx = 0, cy = 0;
    for (const kb::Vec2& v : s.world) cx += v.x / s.world.size(), cy += v.y / s.world.size();
    const kb::Vec2 back = rotate({0, 1}, parent.yaw_rad);
    const double shift = uniform(-0.05, 0.1);
    return kb::OrientedBox{{cx + back.x * shift, cy + back.y * shift, s.z}, parent.yaw_rad, size};
  }
  if (kind < 0.4) proposal = constraintProposal(i, s.z);
  if (!proposal && kind < 0.75 && usesPlacementPriors(options_.condition)) proposal = priorProposal(i, s.z);
  if (!proposal) {
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    for (const kb::Vec2& v : s.world) {
      min_x = std::min(min_x, v.x), max_x = std::max(max_x, v.x);
      min_y = std::min(min_y, v.y), max_y = std::max(max_y, v.y);
    }
    double yaw = parent.yaw_rad;
    if (!usesSupportPriors(options_.condition)) yaw = uniform(-kPi, kPi);
    else if (uniform(0, 1) < 0.15) yaw += uniform(-0.5, 0.5);
    proposal = kb::OrientedBox{{uniform(min_x, max_x), uniform(min_y, max_y), s.z}, yaw, size};
  }
  proposal->bottom_centre.z = s.z;
  return proposal;
}

// --- Dispatch -----------------------------------------------------------------------------------

std::optional<Placement> Layout::propose(int i, const std::vector<Surface>& surfaces) {
  const PlannedObject& o = plan_.objects[static_cast<size_t>(i)];
  switch (o.support) {
    case PlannedSupport::Wall: return wallProposal(i);
    case PlannedSupport::Ceiling: {
      kb::Vec2 xy = randomFloorPoint();
      if (auto c = constraintProposal(i, 0); c && uniform(0, 1) < 0.7) xy = {c->bottom_centre.x, c->bottom_centre.y};
      const kb::Vec3 size = items_[static_cast<size_t>(i)].size;
      return Placement{{{xy.x, xy.y, room_.height_m - size.z}, uniform(-kPi, kPi), size}, -1, -1};
    }
    case PlannedSupport::Floor: {
      auto box = floorProposal(i);
      if (!box) return std::nullopt;
      return Placement{*box, -1, -1};
    }
    case PlannedSupport::Object: {
      const Surface* s = drawSurface(i, surfaces);
      if (!s) return std::nullopt;
      auto box = surfaceProposal(i, *s);
      if (!box) return std::nullopt;
      return Placement{*box, s->index, -1};
    }
  }
  return std::nullopt;
}

std::optional<kb::OrientedBox> Layout::floorProposal(int i) {
  const Item& it = items_[static_cast<size_t>(i)];
  const PlannedObject& o = plan_.objects[static_cast<size_t>(i)];
  const bool support_priors = usesSupportPriors(options_.condition);
  // Doors: in a wall, on the floor.
  if (it.role == FurnitureRole::Door) return againstWall(i, 0);
  enum Gen { kConstraint, kInverse, kZone, kPrior, kWall, kRegion, kUniform };
  std::vector<std::pair<Gen, double>> gens;
  bool has_constraint = false, has_inverse = false;
  for (const PlannedConstraint& c : plan_.constraints) {
    const char r = role(c, i);
    if (r == 'a' && (c.b < 0 || placed_[static_cast<size_t>(c.b)])) has_constraint = true;
    if (r == 'b' && c.a >= 0 && placed_[static_cast<size_t>(c.a)]) has_inverse = true;
  }
  if (has_constraint) gens.push_back({kConstraint, 0.5});
  if (has_inverse) gens.push_back({kInverse, 0.35});
  const bool zoned = functional_ && it.zone >= 0 && zones_[static_cast<size_t>(it.zone)].anchor != i;
  if (zoned) gens.push_back({kZone, has_constraint ? 0.3 : 0.6});
  if (usesPlacementPriors(options_.condition) && priors_) gens.push_back({kPrior, 0.15});
  const bool walls = (support_priors || functional_) && it.wall_affine;
  if (walls) gens.push_back({kWall, it.wall_strict ? 0.9 : 0.3});
  if (!o.region.empty()) gens.push_back({kRegion, 0.4});
  gens.push_back({kUniform, it.wall_strict && functional_ ? 0.04 : 0.2});
  std::vector<double> w;
  for (const auto& g : gens) w.push_back(g.second);
  std::discrete_distribution<size_t> pick(w.begin(), w.end());
  std::optional<kb::OrientedBox> box;
  switch (gens[pick(rng_)].first) {
    case kConstraint: box = constraintProposal(i, 0); break;
    case kInverse: box = inverseProposal(i, 0); break;
    case kZone: box = zoneProposal(i); break;
    case kPrior: box = priorProposal(i, 0); break;
    case kWall: box = againstWall(i, 0); break;
    case kRegion: {
      if (o.region == "corner" && room_.polygon.size() >= 3) {
        const kb::Vec2 c = room_.polygon[std::uniform_int_distribution<size_t>(0, room_.polygon.size() - 1)(rng_)];
        const kb::Vec2 inward{-c.x, -c.y};
        const double len = std::max(1e-9, std::hypot(inward.x, inward.y));
        const double d = std::hypot(it.size.x, it.size.y) / 2 + uniform(0.05, 0.3);
        box = kb::OrientedBox{{c.x + inward.x / len * d, c.y + inward.y / len * d, 0},
                              kPi / 2 * std::floor(uniform(0, 4)), it.size};
      } else {
        box = kb::OrientedBox{{uniform(-0.4, 0.4), uniform(-0.4, 0.4), 0}, kPi / 2 * std::floor(uniform(0, 4)), it.size};
      }
      break;
    }
    case kUniform: break;
  }
  if (!box) box = uniformFloorBox(i);
  box->bottom_centre.z = 0;
  box->size = it.size;
  return box;
}

// Tries the box turned by a quarter (either way) where it stands, then at the surface's middle
// in both turns; keeps the first that lies on the surface, else leaves the box as it was.
void Layout::fitAcross(kb::OrientedBox& box, const Surface& s) const {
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

std::optional<Placement> Layout::wallProposal(int i) {
  const PlannedObject& o = plan_.objects[static_cast<size_t>(i)];
  const Item& it = items_[static_cast<size_t>(i)];
  const kb::Vec3 size = it.size;
  const double kind = uniform(0, 1);
  int k = randomWall();
  double bottom = o.model.elevation_m > 0.3 ? o.model.elevation_m : std::max(0.15, 1.5 - size.z / 2);
  if (it.role == FurnitureRole::Window) {
    bottom = o.model.elevation_m >= 0.6 && o.model.elevation_m <= 1.1 ? o.model.elevation_m : 0.9;
  }
  if (it.role == FurnitureRole::Television) bottom = std::max(0.3, 1.15 - size.z / 2);
  // Fixed to a wall but standing on the floor: a door, a radiator, a fireplace.
  if (it.role == FurnitureRole::Door || it.role == FurnitureRole::Radiator || it.role == FurnitureRole::Fireplace) bottom = 0;
  if (bottom + size.z > room_.height_m) bottom = std::max(0.11, room_.height_m - size.z - 0.05);
  const double lo = size.x / 2 + 0.02;
  double u = uniform(lo, walls_[static_cast<size_t>(k)].length - size.x / 2 - 0.02);
  // A television on a wall faces the seats: the wall the main seat looks at.
  if (functional_ && it.role == FurnitureRole::Television && kind < 0.7) {
    for (const Zone& z : zones_) {
      if (z.kind != ZoneKind::Seating || z.main_seat < 0 || !placed_[static_cast<size_t>(z.main_seat)]) continue;
      const kb::OrientedBox& seat = placed_[static_cast<size_t>(z.main_seat)]->box;
      const kb::Vec2 f = frontDirection(seat);
      // March along the seat's front to the wall it looks at.
      kb::Vec2 p{seat.bottom_centre.x, seat.bottom_centre.y};
      for (int step = 0; step < 200 && kb::contains(room_.polygon, p); ++step) p = {p.x + f.x * 0.05, p.y + f.y * 0.05};
      k = nearestWall(p);
      const Wall& w = walls_[static_cast<size_t>(k)];
      u = (p.x - w.a.x) * w.along.x + (p.y - w.a.y) * w.along.y + uniform(-0.15, 0.15);
    }
  }
  // "Above X": over X's position along the wall nearest to it.
  for (const PlannedConstraint& c : plan_.constraints) {
    if (c.a == i && c.relation == Relation::Above && c.b >= 0 && placed_[static_cast<size_t>(c.b)] && kind < 0.7) {
      const kb::OrientedBox& b = placed_[static_cast<size_t>(c.b)]->box;
      k = againstWallIndex(b, true, room_.polygon);
      if (k < 0) k = nearestWall({b.bottom_centre.x, b.bottom_centre.y});
      const Wall& w = walls_[static_cast<size_t>(k)];
      u = (b.bottom_centre.x - w.a.x) * w.along.x + (b.bottom_centre.y - w.a.y) * w.along.y + uniform(-0.1, 0.1);
      bottom = std::max(bottom, b.top() + uniform(0.15, 0.4));
      if (bottom + size.z > room_.height_m) bottom = room_.height_m - size.z - 0.02;
    }
  }
  const Wall& w = walls_[static_cast<size_t>(k)];
  const double hi = w.length - size.x / 2 - 0.02;
  if (hi < lo) return std::nullopt;
  u = std::clamp(u, lo, hi);
  return Placement{againstWallBox(i, k, u, bottom), -1, k};
}

// --- Stated constraints -----------------------------------------------------------------------

std::optional<kb::OrientedBox> Layout::constraintProposal(int i, double z) {
  std::vector<const PlannedConstraint*> mine;
  for (const PlannedConstraint& c : plan_.constraints) {
    const char r = role(c, i);
    if (r == 'a' && (c.b < 0 || placed_[static_cast<size_t>(c.b)])) mine.push_back(&c);
    if (r == 'b' && c.relation == Relation::Facing && c.a >= 0 && placed_[static_cast<size_t>(c.a)]) mine.push_back(&c);
  }
  if (mine.empty()) return std::nullopt;
  const PlannedConstraint& c = *mine[std::uniform_int_distribution<size_t>(0, mine.size() - 1)(rng_)];
  const kb::Vec3 size = items_[static_cast<size_t>(i)].size;
  if (role(c, i) == 'b') {
    // i (or what it carries) is what a faces: across from a's front, facing back.
    const kb::OrientedBox& a = placed_[static_cast<size_t>(c.a)]->box;
    const kb::Vec2 front = frontDirection(a);
    const double d = a.size.y / 2 + size.y / 2 + uniform(1.2, 3.0);
    const kb::Vec2 p{a.bottom_centre.x + front.x * d, a.bottom_centre.y + front.y * d};
    return kb::OrientedBox{{p.x, p.y, z}, yawFacing({-front.x, -front.y}), size};
  }
  if (c.b < 0) {
    if (c.relation != Relation::AgainstWall) return std::nullopt;
    return againstWall(i, z);
  }
  const kb::OrientedBox& b = placed_[static_cast<size_t>(c.b)]->box;
  const kb::Vec2 bc{b.bottom_centre.x, b.bottom_centre.y};
  const kb::Vec2 front = frontDirection(b);
  const double gap = uniform(0.03, 0.35);
  auto at = [&](kb::Vec2 p, double yaw) { return kb::OrientedBox{{p.x, p.y, z}, yaw, size}; };
  auto facing_b = [&](kb::Vec2 p) { return yawFacing({bc.x - p.x, bc.y - p.y}); };
  switch (c.relation) {
    case Relation::LeftOf: case Relation::RightOf: {
      const double sign = c.relation == Relation::RightOf ? 1 : -1;
      const kb::Vec2 r = view_.right;
      const double reach = reachAlong(b, {sign * r.x, sign * r.y});
      const double d = reach + size.x / 2 + gap;
      const kb::Vec2 p{bc.x + sign * r.x * d + view_.forward.x * uniform(-0.15, 0.15),
                       bc.y + sign * r.y * d + view_.forward.y * uniform(-0.15, 0.15)};
      return at(p, uniform(0, 1) < 0.6 ? b.yaw_rad : facing_b(p) + kPi);
    }
    case Relation::InFrontOf: case Relation::Behind: {
      const double sign = c.relation == Relation::InFrontOf ? 1 : -1;
      const double d = b.size.y / 2 + size.y / 2 + gap;
      const kb::Vec2 p{bc.x + sign * front.x * d, bc.y + sign * front.y * d};
      return at(p, uniform(0, 1) < 0.5 ? facing_b(p) : b.yaw_rad);
    }
    case Relation::NextTo: case Relation::Near: {
      const double angle = uniform(-kPi, kPi);
      const kb::Vec2 dir{std::cos(angle), std::sin(angle)};
      const double d = reachAlong(b, dir) + std::max(size.x, size.y) / 2 +
                       (c.relation == Relation::Near ? uniform(0.1, 1.0) : gap);
      const kb::Vec2 p{bc.x + d * dir.x, bc.y + d * dir.y};
      return at(p, uniform(0, 1) < 0.5 ? b.yaw_rad : facing_b(p) + kPi);
    }
    case Relation::Facing: {
      const double d = b.size.y / 2 + size.y / 2 + uniform(1.0, 2.8);
      const kb::Vec2 p{bc.x + front.x * d, bc.y + front.y * d};  // across from b's front
      return at(p, facing_b(p));
    }
    case Relation::Around: {
      const int n = static_cast<int>(std::max<size_t>(1, c.group.size()));
      const int slot = static_cast<int>(std::find(c.group.begin(), c.group.end(), i) - c.group.begin());
      const double angle = b.yaw_rad - kPi / 2 + 2 * kPi * slot / n + uniform(-0.15, 0.15);
      const kb::Vec2 dir{std::cos(angle), std::sin(angle)};
      const double d = reachAlong(b, dir) + size.y / 2 + uniform(-0.15, 0.25);
      const kb::Vec2 p{bc.x + dir.x * d, bc.y + dir.y * d};
      return at(p, facing_b(p));
    }
    case Relation::Under: {
      const kb::Vec2 off = rotate({uniform(-b.size.x / 4, b.size.x / 4), uniform(-b.size.y / 4, b.size.y / 4)}, b.yaw_rad);
      return at({bc.x + off.x, bc.y + off.y}, b.yaw_rad + (uniform(0, 1) < 0.5 ? 0 : kPi / 2));
    }
    case Relation::Above: return at(bc, b.yaw_rad);
    default: return std::nullopt;
  }
}

std::optional<kb::OrientedBox> Layout::inverseProposal(int i, double z) {
  // i is the b of a relation whose a is placed: put i where a would hold it.
  std::vector<const PlannedConstraint*> mine;
  for (const PlannedConstraint& c : plan_.constraints) {
    if (role(c, i) == 'b' && c.a >= 0 && placed_[static_cast<size_t>(c.a)]) mine.push_back(&c);
  }
  if (mine.empty()) return std::nullopt;
  const PlannedConstraint& c = *mine[std::uniform_int_distribution<size_t>(0, mine.size() - 1)(rng_)];
  const kb::OrientedBox& a = placed_[static_cast<size_t>(c.a)]->box;
  const kb::Vec2 ac{a.bottom_centre.x, a.bottom_centre.y};
  const kb::Vec3 size = items_[static_cast<size_t>(i)].size;
  const double gap = uniform(0.03, 0.3);
  switch (c.relation) {
    case Relation::LeftOf: case Relation::RightOf: {
      // a left of b: b to a's right (the viewer's).
      const double sign = c.relation == Relation::LeftOf ? 1 : -1;
      const kb::Vec2 r{sign * view_.right.x, sign * view_.right.y};
      const double d = reachAlong(a, r) + size.x / 2 + gap;
      return kb::OrientedBox{{ac.x + r.x * d, ac.y + r.y * d, z}, a.yaw_rad, size};
    }
    case Relation::NextTo: case Relation::Near: {
      const double angle = uniform(-kPi, kPi);
      const kb::Vec2 dir{std::cos(angle), std::sin(angle)};
      const double d = reachAlong(a, dir) + std::max(size.x, size.y) / 2 +
                       (c.relation == Relation::Near ? uniform(0.1, 1.0) : gap);
      return kb::OrientedBox{{ac.x + dir.x * d, ac.y + dir.y * d, z}, a.yaw_rad, size};
    }
    case Relation::InFrontOf: {
      // a in front of b: b behind a, facing it.
      const double angle = uniform(-kPi, kPi);
      const kb::Vec2 dir{std::cos(angle), std::sin(angle)};
      const double d = reachAlong(a, dir) + size.y / 2 + gap;
      const kb::Vec2 p{ac.x + dir.x * d, ac.y + dir.y * d};
      return kb::OrientedBox{{p.x, p.y, z}, yawFacing({-dir.x, -dir.y}), size};
    }
    case Relation::Facing: return constraintProposal(i, z);
    default: return std::nullopt;
  }
}

// --- Learned relative positions ------------------------------------------------------------

std::optional<kb::OrientedBox> Layout::priorProposal(int i, double z) {
  // A sample about the parent (on a surface), the zone's anchor, or a placed sibling.
  const PlannedObject& o = plan_.objects[static_cast<size_t>(i)];
  int ref = -1;
  const char* relation = "sibling";
  if (o.support == PlannedSupport::Object) {
    ref = o.parent;
    relation = "child_parent";
  } else {
    const Item& it = items_[static_cast<size_t>(i)];
    if (it.zone >= 0) {
      const Zone& zone = zones_[static_cast<size_t>(it.zone)];
      if (zone.anchor != i && placed_[static_cast<size_t>(zone.anchor)] && uniform(0, 1) < 0.7) ref = zone.anchor;
    }
    if (ref < 0) {
      std::vector<int> same;
      for (size_t j = 0; j < placed_.size(); ++j) {
        if (placed_[j] && plan_.objects[j].support == o.support && items_[j].role != FurnitureRole::Door &&
            items_[j].role != FurnitureRole::Window)
          same.push_back(static_cast<int>(j));
      }
      if (same.empty()) return std::nullopt;
      ref = same[std::uniform_int_distribution<size_t>(0, same.size() - 1)(rng_)];
    }
  }
  const RelPosPrior& r = relpos(i, ref, relation);
  if (r.answer.samples.empty()) return std::nullopt;
  const kb::RelPos& s = r.answer.samples[std::uniform_int_distribution<size_t>(0, r.answer.samples.size() - 1)(rng_)];
  std::normal_distribution<double> noise(0, r.answer.bandwidth_m), turn(0, r.answer.bandwidth_rad);
  const kb::OrientedBox& rb = placed_[static_cast<size_t>(ref)]->box;
  return inFrame(rb, s.x_m + noise(rng_), s.y_m + noise(rng_), s.theta_rad + turn(rng_), z,
                 items_[static_cast<size_t>(i)].size);
}

// --- Zone rules -----------------------------------------------------------------------------

std::optional<kb::OrientedBox> Layout::nightstandBox(int i, const Zone& z, int side) const {
  if (!placed_[static_cast<size_t>(z.anchor)]) return std::nullopt;
  const kb::OrientedBox& bed = placed_[static_cast<size_t>(z.anchor)]->box;
  const kb::Vec3 s = items_[static_cast<size_t>(i)].size;
  const double sign = side == 0 ? -1 : 1;
  const double x = sign * (bed.size.x / 2 + s.x / 2 + 0.04);
  const double y = bed.size.y / 2 - s.y / 2 - 0.005;  // backs in line with the bed's head
  return inFrame(bed, x, y, 0, 0, s);
}

std::optional<kb::OrientedBox> Layout::seatAtTableBox(int i, int table, int slot, int slots, double tuck) const {
  if (!placed_[static_cast<size_t>(table)]) return std::nullopt;
  const kb::OrientedBox& t = placed_[static_cast<size_t>(table)]->box;
  const kb::Vec3 s = items_[static_cast<size_t>(i)].size;
  const int n = std::max(1, slots);
  // Rays evenly round the table (pairs across its long sides when it is long and the count
  // is even), each seat at the edge its ray meets, facing that edge.
  const bool long_x = t.size.x >= t.size.y;
  const double elongation = std::max(t.size.x, t.size.y) / std::max(0.1, std::min(t.size.x, t.size.y));
  double offset = long_x ? kPi / 2 : 0;  // first ray across the long side, in the table's frame
  if (n % 2 == 0 && n >= 4 && elongation > 1.4) offset += kPi / n;
  if (n == 1) offset = long_x ? -kPi / 2 : kPi;  // one chair: the front long side
  const double angle = offset + 2 * kPi * slot / n;
  const kb::Vec2 dir{std::cos(angle), std::sin(angle)};
  const double tx = std::abs(dir.x) > 1e-9 ? (t.size.x / 2) / std::abs(dir.x) : 1e9;
  const double ty = std::abs(dir.y) > 1e-9 ? (t.size.y / 2) / std::abs(dir.y) : 1e9;
  double x = 0, y = 0, dyaw = 0;
  if (tx < ty) {  // meets a short (x) edge
    const double sx = dir.x > 0 ? 1 : -1;
    y = std::clamp(dir.y * tx, -t.size.y / 2 + s.x / 2, t.size.y / 2 - s.x / 2);
    if (t.size.y < s.x) y = 0;
    x = sx * (t.size.x / 2 + s.y / 2 - tuck);
    dyaw = sx > 0 ? -kPi / 2 : kPi / 2;  // front towards the table
  } else {
    const double sy = dir.y > 0 ? 1 : -1;
    x = std::clamp(dir.x * ty, -t.size.x / 2 + s.x / 2, t.size.x / 2 - s.x / 2);
    if (t.size.x < s.x) x = 0;
    y = sy * (t.size.y / 2 + s.y / 2 - tuck);
    dyaw = sy > 0 ? 0 : kPi;
  }
  return inFrame(t, x, y, dyaw, 0, s);
}

std::optional<kb::OrientedBox> Layout::deskChairBox(int i, int desk, double tuck, double shift) const {
  if (!placed_[static_cast<size_t>(desk)]) return std::nullopt;
  const kb::OrientedBox& d = placed_[static_cast<size_t>(desk)]->box;
  const kb::Vec3 s = items_[static_cast<size_t>(i)].size;
  return inFrame(d, shift, -(d.size.y / 2 + s.y / 2 - tuck), kPi, 0, s);
}

std::optional<kb::OrientedBox> Layout::seatingBox(int i, const Zone& z) {
  const Item& it = items_[static_cast<size_t>(i)];
  const kb::Vec3 s = it.size;
  auto placed_box = [&](int k) -> const kb::OrientedBox* {
    return k >= 0 && placed_[static_cast<size_t>(k)] ? &placed_[static_cast<size_t>(k)]->box : nullptr;
  };
  const kb::OrientedBox* focus = placed_box(z.focus);
  const kb::OrientedBox* seat = placed_box(z.main_seat);
  const kb::OrientedBox* centre = placed_box(z.centre);
  auto facing_point = [&](kb::Vec2 p, kb::Vec2 target) { return yawFacing({target.x - p.x, target.y - p.y}); };
  const bool is_seat = it.role == FurnitureRole::Sofa || it.role == FurnitureRole::Armchair;
  if (is_seat && i == z.main_seat) {
    if (!focus) return std::nullopt;  // the walls place it
    const kb::Vec2 f = frontDirection(*focus);
    const kb::Vec2 fc{focus->bottom_centre.x, focus->bottom_centre.y};
    double d = focus->size.y / 2 + s.y / 2 + uniform(1.7, 3.0);
    if (uniform(0, 1) < 0.4) {
      // Back against the wall across the room, when that is at viewing distance.
      kb::Vec2 p = fc;
      double run = 0;
      while (run < 8 && kb::contains(room_.polygon, {p.x + f.x * 0.05, p.y + f.y * 0.05})) {
        p = {p.x + f.x * 0.05, p.y + f.y * 0.05};
        run += 0.05;
      }
      const double to_wall = run - s.y / 2 - 0.01;
      if (to_wall - focus->size.y / 2 - s.y / 2 >= 1.5 && to_wall <= 4.2) d = to_wall;
    }
    const kb::Vec2 p{fc.x + f.x * d, fc.y + f.y * d};
    return kb::OrientedBox{{p.x, p.y, 0}, yawFacing({-f.x, -f.y}), s};
  }
  if (is_seat) {
    // Round the coffee table, facing it: its two ends first, then the corners on the focus
    // side and the main seat's side; across from the main seat only when nothing is watched.
    // A seat is slid along itself towards the focus, clear of the main seat.
    if (centre) {
      const kb::Vec2 cc{centre->bottom_centre.x, centre->bottom_centre.y};
      // From the main seat towards the table and the focus.
      kb::Vec2 ahead = frontDirection(*centre);
      if (seat) {
        ahead = frontDirection(*seat);
      } else if (focus) {
        const kb::Vec2 f = frontDirection(*focus);
        ahead = {-f.x, -f.y};
      }
      // Ends of the table, then its corners on the focus side; a fifth and sixth seat pair up
      // at the ends, further towards the focus. Never between the main seat and the table.
      std::vector<double> angles = {kPi / 2, -kPi / 2, 0.9, -0.9};
      if (!focus) angles.insert(angles.begin() + 2, 0.0);
      const int n_angles = static_cast<int>(angles.size());
      const int first = seat ? 1 : 0;  // the main seat is slot 0 of the seats
      const int slot = std::max(0, it.slot - first);
      int pick = uniform(0, 1) < 0.7 ? slot : static_cast<int>(uniform(0, n_angles + 1.99));
      const bool second_row = pick >= n_angles;
      if (second_row) pick = pick % 2;
      const kb::Vec2 dir = rotate(ahead, angles[static_cast<size_t>(pick % n_angles)] + uniform(-0.15, 0.15));
      const double d = reachAlong(*centre, dir) + s.y / 2 + uniform(0.3, 0.6);
      kb::Vec2 p{cc.x + dir.x * d, cc.y + dir.y * d};
      if (second_row) {
        const double shift = s.x + uniform(0.1, 0.3);
        p = {p.x + ahead.x * shift, p.y + ahead.y * shift};
      }
      double yaw = facing_point(p, cc);
      if (focus && uniform(0, 1) < 0.3) yaw = facing_point(p, {focus->bottom_centre.x, focus->bottom_centre.y});
      // Slide a long seat along itself towards the focus side.
      const kb::Vec2 along = rotate({1, 0}, yaw);
      const double sign = along.x * ahead.x + along.y * ahead.y >= 0 ? 1 : -1;
      const double slide = sign * uniform(0, std::max(0.0, s.x / 2 - 0.3));
      p = {p.x + along.x * slide, p.y + along.y * slide};
      return kb::OrientedBox{{p.x, p.y, 0}, yaw, s};
    }
    if (focus) {
      const kb::Vec2 f = frontDirection(*focus);
      const double angle = (it.slot % 2 == 0 ? 1 : -1) * uniform(0.45, 0.8);
      const kb::Vec2 dir = rotate(f, angle);
      const double d = focus->size.y / 2 + s.y / 2 + uniform(1.6, 2.8);
      const kb::Vec2 p{focus->bottom_centre.x + dir.x * d, focus->bottom_centre.y + dir.y * d};
      return kb::OrientedBox{{p.x, p.y, 0}, facing_point(p, {focus->bottom_centre.x, focus->bottom_centre.y}), s};
    }
    if (seat) {
      const kb::Vec2 f = frontDirection(*seat);
      const double d = seat->size.y / 2 + s.y / 2 + uniform(1.6, 2.6);
      const kb::Vec2 p{seat->bottom_centre.x + f.x * d, seat->bottom_centre.y + f.y * d};
      return kb::OrientedBox{{p.x, p.y, 0}, yawFacing({-f.x, -f.y}), s};
    }
    return std::nullopt;
  }
  if (it.role == FurnitureRole::CoffeeTable) {
    if (seat) {
      const double gap = uniform(0.3, 0.5);
      return inFrame(*seat, uniform(-0.05, 0.05), -(seat->size.y / 2 + gap + s.y / 2), 0, 0, s);
    }
    if (focus) return inFrame(*focus, 0, -(focus->size.y / 2 + uniform(1.2, 1.8) + s.y / 2), 0, 0, s);
    return std::nullopt;
  }
  if (it.role == FurnitureRole::SideTable || it.role == FurnitureRole::FloorLamp) {
    if (!seat) return std::nullopt;
    const double sign = uniform(0, 1) < 0.5 ? -1 : 1;
    const double x = sign * (seat->size.x / 2 + s.x / 2 + uniform(0.03, 0.12));
    return inFrame(*seat, x, seat->size.y / 2 - s.y / 2 - uniform(0, 0.1), 0, 0, s);
  }
  if (it.role == FurnitureRole::Speaker) {
    const kb::OrientedBox* by = focus ? focus : seat;
    if (!by) return std::nullopt;
    const double sign = it.slot % 2 == 0 ? -1 : 1;
    const double x = sign * (by->size.x / 2 + s.x / 2 + uniform(0.03, 0.2));
    return inFrame(*by, x, by->size.y / 2 - s.y / 2 - 0.005, 0, 0, s);
  }
  return std::nullopt;
}

std::optional<kb::OrientedBox> Layout::coveringBox(int i, const Zone& z) {
  const kb::Vec3 s = items_[static_cast<size_t>(i)].size;
  auto box = [&](int k) -> const kb::OrientedBox* {
    return k >= 0 && placed_[static_cast<size_t>(k)] ? &placed_[static_cast<size_t>(k)]->box : nullptr;
  };
  const double turn = uniform(0, 1) < 0.5 ? 0 : kPi / 2;
  switch (z.kind) {
    case ZoneKind::Seating: {
      const kb::OrientedBox* c = box(z.centre);
      const kb::OrientedBox* seat = box(z.main_seat);
      if (c) return inFrame(*c, uniform(-0.1, 0.1), uniform(-0.2, 0.2), turn, 0, s);
      if (seat) return inFrame(*seat, 0, -(seat->size.y / 2 + s.y / 2 * 0.8), turn, 0, s);
      return std::nullopt;
    }
    case ZoneKind::Dining: {
      const kb::OrientedBox* t = box(z.anchor);
      if (t) return inFrame(*t, uniform(-0.05, 0.05), uniform(-0.05, 0.05), turn, 0, s);
      return std::nullopt;
    }
    case ZoneKind::Sleep: {
      const kb::OrientedBox* b = box(z.anchor);
      if (b) return inFrame(*b, 0, -b->size.y * uniform(0.1, 0.35), turn, 0, s);
      return std::nullopt;
    }
    case ZoneKind::Work: {
      const kb::OrientedBox* d = box(z.anchor);
      if (d) return inFrame(*d, 0, -(d->size.y / 2), turn, 0, s);
      return std::nullopt;
    }
  }
  return std::nullopt;
}

std::optional<kb::OrientedBox> Layout::zoneProposal(int i) {
  const Item& it = items_[static_cast<size_t>(i)];
  const Zone& z = zones_[static_cast<size_t>(it.zone)];
  if (it.role == FurnitureRole::FloorCovering) return coveringBox(i, z);
  switch (z.kind) {
    case ZoneKind::Sleep:
      if (it.role == FurnitureRole::Nightstand) {
        const int side = uniform(0, 1) < 0.8 ? it.slot % 2 : 1 - it.slot % 2;
        return nightstandBox(i, z, side);
      }
      return std::nullopt;
    case ZoneKind::Work: {
      if (it.role == FurnitureRole::TrashCan) {
        if (!placed_[static_cast<size_t>(z.anchor)]) return std::nullopt;
        const kb::OrientedBox& d = placed_[static_cast<size_t>(z.anchor)]->box;
        const double sign = uniform(0, 1) < 0.5 ? -1 : 1;
        if (uniform(0, 1) < 0.6) {  // under the desk, at a back corner
          return inFrame(d, sign * (d.size.x / 2 - it.size.x / 2 - 0.06), d.size.y / 2 - it.size.y / 2 - 0.06, 0, 0, it.size);
        }
        return inFrame(d, sign * (d.size.x / 2 + it.size.x / 2 + 0.05), d.size.y / 2 - it.size.y / 2 - 0.02, 0, 0, it.size);
      }
      const double tuck = uniform(0, 1) < 0.6 ? uniform(0.1, 0.45) * it.size.y : uniform(-0.1, 0.05);
      return deskChairBox(i, z.anchor, tuck, uniform(-0.15, 0.15));
    }
    case ZoneKind::Dining: {
      const int slot = uniform(0, 1) < 0.8 ? it.slot : static_cast<int>(uniform(0, it.slots - 0.01));
      const double tuck = uniform(0, 1) < 0.6 ? uniform(0.1, 0.4) * it.size.y : uniform(-0.12, 0.05);
      return seatAtTableBox(i, z.anchor, slot, it.slots, tuck);
    }
    case ZoneKind::Seating: return seatingBox(i, z);
  }
  return std::nullopt;
}

}  // namespace generate::layout_detail
