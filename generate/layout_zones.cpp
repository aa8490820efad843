// Roles and zones: what each object is for, which objects belong together, and the order in
// which layout places them (doors, then each zone as a unit and every large wall piece by
// size, then the rest; children right after their parent).
//
// Zones (used when the condition has placement priors; stated relations always come first):
//   sleep    a bed and up to two nightstands (at its head sides), a rug (under its foot)
//   seating  a focus (tv stand, floor television or fireplace), sofas and armchairs facing it,
//            a coffee table between them, side tables, floor lamps and speakers beside them,
//            a rug under the coffee table
//   dining   a dining table (or other table) with the chairs and stools around it, a rug
//   work     a desk with one chair in front of it and a bin under or beside it
// Chairs go to what the text relates them to, else to desks in offices and bedrooms (one each),
// else to dining tables, shared out, else to any table.
#include <algorithm>
#include <set>

#include "layout_internal.h"

namespace generate::layout_detail {

namespace {

/// The zone a stated relation puts a onto (b's), for relations that mean "belongs with".
bool bindingRelation(Relation r) {
  return r == Relation::NextTo || r == Relation::Near || r == Relation::Around || r == Relation::InFrontOf ||
         r == Relation::Facing || r == Relation::LeftOf || r == Relation::RightOf || r == Relation::Under ||
         r == Relation::Behind;
}

}  // namespace

bool Layout::hasFront(const PlannedObject& o) const {
  for (const char* group : {"tableware", "food", "plant", "vase", "candle", "box", "ball", "rug"}) {
    if (kb_.taxonomy().contains(group) && kb_.taxonomy().isA(o.category, group)) return false;
  }
  return true;
}

FloorUse Layout::floorUse(FurnitureRole r) const {
  switch (r) {
    case FurnitureRole::Bed: return FloorUse::LongSides;
    case FurnitureRole::Nightstand: return FloorUse::Nightstand;
    case FurnitureRole::Chair: case FurnitureRole::Stool: case FurnitureRole::Bench: return FloorUse::Seat;
    case FurnitureRole::Armchair: return FloorUse::Seat;
    case FurnitureRole::Desk: return FloorUse::Front;
    case FurnitureRole::DiningTable: case FurnitureRole::CoffeeTable: case FurnitureRole::SideTable:
    case FurnitureRole::Table: case FurnitureRole::Counter:
      return FloorUse::Table;
    case FurnitureRole::Sofa: case FurnitureRole::Storage: case FurnitureRole::TvStand:
    case FurnitureRole::KitchenAppliance: case FurnitureRole::BathroomFixture:
      return FloorUse::Front;
    case FurnitureRole::Door: return FloorUse::Door;
    default: return FloorUse::None;
  }
}

void Layout::classify() {
  const kb::Taxonomy& t = kb_.taxonomy();
  items_.assign(plan_.objects.size(), Item{});
  for (size_t i = 0; i < plan_.objects.size(); ++i) {
    const PlannedObject& o = plan_.objects[i];
    Item& it = items_[i];
    it.role = furnitureRole(o.category, &t);
    if (!o.model.category.empty() && o.model.category != o.category) {
      // The instanced model decides what the evaluator sees; keep the plan's role when the
      // model's says nothing more.
      const FurnitureRole model_role = furnitureRole(o.model.category, &t);
      if (model_role != FurnitureRole::Other) it.role = model_role;
    }
    it.size = o.size_m;
    it.has_front = hasFront(o);
    if (it.role == FurnitureRole::FloorCovering) it.size.z = std::min(it.size.z, kCoveringThickness);
    // Doors and windows are made for walls with a thickness; ours have none, so they stand
    // against the wall no deeper than a frame.
    if (it.role == FurnitureRole::Door || it.role == FurnitureRole::Window) it.size.y = std::min(it.size.y, 0.12);
    it.wall_strict = o.support == PlannedSupport::Floor && backToWall(it.role);
    it.wall_affine = it.wall_strict || it.role == FurnitureRole::Desk || it.role == FurnitureRole::Sofa ||
                     it.role == FurnitureRole::Nightstand;
    // Some storage stands free (a kitchen island is a counter; shelves may divide a room).
    if (o.category == "kitchen island") it.wall_strict = it.wall_affine = false;
    it.use = o.support == PlannedSupport::Floor ? floorUse(it.role) : FloorUse::None;
  }
  // A tv stand without a wall (a television hung over it) still goes to a wall.
}

void Layout::planZones() {
  zones_.clear();
  const size_t n = plan_.objects.size();
  std::vector<int> zone_of(n, -1);
  auto floor = [&](size_t i) {
    return plan_.objects[i].support == PlannedSupport::Floor && !plan_.objects[i].fixed;
  };
  auto role = [&](size_t i) { return items_[i].role; };
  // Stated partners: a binds to b.
  std::vector<std::vector<int>> stated(n);
  for (const PlannedConstraint& c : plan_.constraints) {
    if (c.a < 0 || c.b < 0 || !bindingRelation(c.relation)) continue;
    stated[static_cast<size_t>(c.a)].push_back(c.b);
    for (int g : c.group) {
      if (g != c.a) stated[static_cast<size_t>(g)].push_back(c.b);
    }
  }
  auto stated_to = [&](size_t i, int b) {
    return std::find(stated[i].begin(), stated[i].end(), b) != stated[i].end();
  };
  auto add_member = [&](size_t zi, size_t i) {
    zones_[zi].members.push_back(static_cast<int>(i));
    zone_of[i] = static_cast<int>(zi);
  };
  auto free_object = [&](size_t i, FurnitureRole r) { return floor(i) && zone_of[i] < 0 && role(i) == r; };

  // Phase: sleep zones.
  for (size_t b = 0; b < n; ++b) {
    if (role(b) != FurnitureRole::Bed || !floor(b)) continue;
    zones_.push_back({ZoneKind::Sleep, static_cast<int>(b), -1, -1, -1, {}});
    zone_of[b] = static_cast<int>(zones_.size() - 1);
  }
  for (size_t pass = 0; pass < 2; ++pass) {
    for (size_t i = 0; i < n; ++i) {
      if (!free_object(i, FurnitureRole::Nightstand)) continue;
      for (size_t zi = 0; zi < zones_.size(); ++zi) {
        Zone& z = zones_[zi];
        if (z.kind != ZoneKind::Sleep) continue;
        const bool mine = stated_to(i, z.anchor);
        if ((pass == 0 && !mine) || z.members.size() >= 2) continue;
        add_member(zi, i);
        break;
      }
    }
  }
  // Phase: work zones (a desk gets the chair the text relates to it, else one in offices).
  const bool dining_present = std::any_of(items_.begin(), items_.end(), [](const Item& it) {
    return it.role == FurnitureRole::DiningTable;
  });
  for (size_t d = 0; d < n; ++d) {
    if (role(d) != FurnitureRole::Desk || !floor(d)) continue;
    zones_.push_back({ZoneKind::Work, static_cast<int>(d), -1, -1, -1, {}});
    zone_of[d] = static_cast<int>(zones_.size() - 1);
  }
  auto is_chair = [&](size_t i) {
    return role(i) == FurnitureRole::Chair || role(i) == FurnitureRole::Stool ||
           (role(i) == FurnitureRole::Armchair && plan_.objects[i].category == "office chair");
  };
  for (size_t pass = 0; pass < 2; ++pass) {
    for (size_t zi = 0; zi < zones_.size(); ++zi) {
      Zone& z = zones_[zi];
      if (z.kind != ZoneKind::Work) continue;
      for (size_t i = 0; i < n && z.members.empty(); ++i) {
        if (!floor(i) || zone_of[i] >= 0 || !is_chair(i)) continue;
        const bool mine = stated_to(i, z.anchor);
        bool bound_elsewhere = !stated[i].empty() && !mine;
        if (pass == 0 && !mine) continue;
        if (pass == 1 && (bound_elsewhere || (dining_present && plan_.scene_type == "dining room"))) continue;
        add_member(zi, i);
      }
    }
  }
  // Phase: dining zones: tables with the chairs around them.
  std::vector<size_t> tables;
  for (size_t t = 0; t < n; ++t) {
    if (!floor(t) || zone_of[t] >= 0) continue;
    const FurnitureRole r = role(t);
    if (r == FurnitureRole::DiningTable || r == FurnitureRole::Table || r == FurnitureRole::Counter) tables.push_back(t);
  }
  std::stable_sort(tables.begin(), tables.end(), [&](size_t a, size_t b) {
    return (role(a) == FurnitureRole::DiningTable) > (role(b) == FurnitureRole::DiningTable);
  });
  const size_t first_dining = zones_.size();
  for (size_t t : tables) {
    zones_.push_back({ZoneKind::Dining, static_cast<int>(t), -1, -1, -1, {}});
    zone_of[t] = static_cast<int>(zones_.size() - 1);
  }
  for (size_t i = 0; i < n; ++i) {
    if (!floor(i) || zone_of[i] >= 0 || !is_chair(i)) continue;
    int target = -1;
    for (size_t zi = first_dining; zi < zones_.size(); ++zi) {
      if (stated_to(i, zones_[zi].anchor)) target = static_cast<int>(zi);
    }
    if (target < 0 && !stated[i].empty()) continue;  // bound to something that is no table
    if (target < 0) {
      // The dining table with the fewest chairs per metre of edge.
      double best = 1e9;
      for (size_t zi = first_dining; zi < zones_.size(); ++zi) {
        const kb::Vec3 s = items_[static_cast<size_t>(zones_[zi].anchor)].size;
        const double load = (zones_[zi].members.size() + 1) / (s.x + s.y);
        const double penalty = role(static_cast<size_t>(zones_[zi].anchor)) == FurnitureRole::DiningTable ? 0 : 10;
        if (load + penalty < best) best = load + penalty, target = static_cast<int>(zi);
      }
    }
    if (target >= 0) add_member(static_cast<size_t>(target), i);
  }
  // Chairs still without a place go to desks that have none.
  for (size_t zi = 0; zi < first_dining; ++zi) {
    Zone& z = zones_[zi];
    if (z.kind != ZoneKind::Work || !z.members.empty()) continue;
    for (size_t i = 0; i < n && z.members.empty(); ++i) {
      if (floor(i) && zone_of[i] < 0 && is_chair(i) && stated[i].empty()) add_member(zi, i);
    }
  }
  // Phase: the seating zone: seats around a focus.
  std::vector<size_t> seats, coffee, sides, extras;
  int focus = -1;
  for (size_t i = 0; i < n; ++i) {
    const FurnitureRole r = role(i);
    if (plan_.objects[i].fixed) continue;
    if ((r == FurnitureRole::TvStand || r == FurnitureRole::Fireplace || r == FurnitureRole::Television) &&
        (floor(i) || r == FurnitureRole::Television)) {
      // A television on a stand is focused through its stand.
      if (r == FurnitureRole::Television && plan_.objects[i].support == PlannedSupport::Object) continue;
      auto rank = [&](int k) {
        const FurnitureRole x = role(static_cast<size_t>(k));
        return x == FurnitureRole::TvStand ? 0 : x == FurnitureRole::Television ? 1 : 2;
      };
      if (focus < 0 || rank(static_cast<int>(i)) < rank(focus)) focus = static_cast<int>(i);
    }
    if (!floor(i) || zone_of[i] >= 0) continue;
    if (r == FurnitureRole::Sofa || r == FurnitureRole::Armchair) seats.push_back(i);
    if (r == FurnitureRole::CoffeeTable) coffee.push_back(i);
    if (r == FurnitureRole::SideTable) sides.push_back(i);
    if (r == FurnitureRole::FloorLamp || r == FurnitureRole::Speaker) extras.push_back(i);
  }
  if (!seats.empty() || !coffee.empty()) {
    std::stable_sort(seats.begin(), seats.end(), [&](size_t a, size_t b) {
      const kb::Vec3 sa = items_[a].size, sb = items_[b].size;
      if ((role(a) == FurnitureRole::Sofa) != (role(b) == FurnitureRole::Sofa)) return role(a) == FurnitureRole::Sofa;
      return sa.x * sa.y > sb.x * sb.y;
    });
    Zone z;
    z.kind = ZoneKind::Seating;
    z.focus = focus >= 0 && zone_of[static_cast<size_t>(focus)] < 0 ? focus : -1;
    z.main_seat = seats.empty() ? -1 : static_cast<int>(seats.front());
    z.centre = coffee.empty() ? -1 : static_cast<int>(coffee.front());
    z.anchor = z.focus >= 0 ? z.focus : z.main_seat >= 0 ? z.main_seat : z.centre;
    zones_.push_back(z);
    const size_t zi = zones_.size() - 1;
    zone_of[static_cast<size_t>(z.anchor)] = static_cast<int>(zi);
    auto add = [&](size_t i) {
      if (zone_of[i] < 0) add_member(zi, i);
    };
    if (z.main_seat >= 0) add(static_cast<size_t>(z.main_seat));
    if (z.centre >= 0) add(static_cast<size_t>(z.centre));
    for (size_t i : seats) add(i);
    for (size_t i : coffee) add(i);
    for (size_t i : sides) add(i);
    for (size_t i : extras) {
      if (stated[i].empty()) add(i);
    }
  }
  // Phase: floor coverings join the zone they are stated under, else seating, dining, sleep.
  for (size_t i = 0; i < n; ++i) {
    if (!floor(i) || role(i) != FurnitureRole::FloorCovering) continue;
    int target = -1;
    for (int b : stated[i]) {
      if (zone_of[static_cast<size_t>(b)] >= 0) target = zone_of[static_cast<size_t>(b)];
    }
    if (target < 0 && !stated[i].empty()) continue;
    for (ZoneKind kind : {ZoneKind::Seating, ZoneKind::Dining, ZoneKind::Sleep}) {
      for (size_t zi = 0; zi < zones_.size() && target < 0; ++zi) {
        if (zones_[zi].kind == kind) target = static_cast<int>(zi);
      }
    }
    if (target >= 0) add_member(static_cast<size_t>(target), i);
  }
  // Phase: bins under desks.
  for (size_t i = 0; i < n; ++i) {
    if (!floor(i) || zone_of[i] >= 0 || role(i) != FurnitureRole::TrashCan || !stated[i].empty()) continue;
    for (size_t zi = 0; zi < zones_.size(); ++zi) {
      if (zones_[zi].kind == ZoneKind::Work) {
        add_member(zi, i);
        break;
      }
    }
  }
  // Slots: each member's index among the zone's members of the same kind.
  for (Zone& z : zones_) {
    for (size_t k = 0; k < z.members.size(); ++k) {
      const int i = z.members[k];
      items_[static_cast<size_t>(i)].zone = static_cast<int>(&z - zones_.data());
      int slot = 0, slots = 0;
      for (size_t m = 0; m < z.members.size(); ++m) {
        const int j = z.members[m];
        const bool same = is_chair(static_cast<size_t>(i)) ? is_chair(static_cast<size_t>(j))
                                                            : role(static_cast<size_t>(j)) == role(static_cast<size_t>(i));
        if (!same) continue;
        if (m < k) ++slot;
        ++slots;
      }
      items_[static_cast<size_t>(i)].slot = slot;
      items_[static_cast<size_t>(i)].slots = std::max(1, slots);
    }
    items_[static_cast<size_t>(z.anchor)].zone = static_cast<int>(&z - zones_.data());
  }
}

std::vector<int> Layout::rootOrder() const {
  const size_t n = plan_.objects.size();
  std::vector<int> roots;
  for (size_t i = 0; i < n; ++i) {
    const PlannedObject& o = plan_.objects[i];
    if (!(o.support == PlannedSupport::Object && o.parent >= 0)) roots.push_back(static_cast<int>(i));
  }
  std::vector<int> referenced(n, 0);
  for (const PlannedConstraint& c : plan_.constraints) {
    if (c.b >= 0) referenced[static_cast<size_t>(c.b)] += 1;
  }
  auto area = [&](int i) { return items_[static_cast<size_t>(i)].size.x * items_[static_cast<size_t>(i)].size.y; };
  // Units: a zone (its anchor's and members' area) or a single object.
  struct Unit {
    std::vector<int> objects;
    int rank = 0;  // 0 doors, 1 floor, 2 windows, 3 walls, 4 ceiling
    bool referenced = false;
    double area = 0;
  };
  std::vector<Unit> units;
  std::set<int> in_zone;
  for (const Zone& z : zones_) {
    Unit u;
    u.objects.push_back(z.anchor);
    for (int m : z.members) u.objects.push_back(m);
    for (int m : u.objects) {
      u.area += area(m);
      u.referenced = u.referenced || referenced[static_cast<size_t>(m)] > 0;
      in_zone.insert(m);
    }
    u.rank = 1;
    units.push_back(u);
  }
  for (int r : roots) {
    if (in_zone.count(r)) continue;
    const PlannedObject& o = plan_.objects[static_cast<size_t>(r)];
    Unit u;
    u.objects = {r};
    u.area = area(r);
    u.referenced = referenced[static_cast<size_t>(r)] > 0;
    const FurnitureRole role = items_[static_cast<size_t>(r)].role;
    if (o.fixed) u.rank = -1;
    else if (role == FurnitureRole::Door) u.rank = 0;
    // Where tall furniture leaves the wall free, unless something is placed by it ("a desk next
    // to the window"): then it goes first, with the furniture that refers to it.
    else if (role == FurnitureRole::Window) u.rank = u.referenced ? 1 : 2;
    // So does a hung object others are placed by ("speakers on each side of the tv" on a wall).
    else if (o.support == PlannedSupport::Wall) u.rank = u.referenced ? 1 : 3;
    else if (o.support == PlannedSupport::Ceiling) u.rank = 4;
    else u.rank = 1;
    // Floor coverings lie under things: after the floor furniture they go under.
    if (role == FurnitureRole::FloorCovering) u.rank = 1, u.area = 0, u.referenced = false;
    units.push_back(u);
  }
  std::stable_sort(units.begin(), units.end(), [&](const Unit& a, const Unit& b) {
    if (a.rank != b.rank) return a.rank < b.rank;
    if (a.referenced != b.referenced) return a.referenced;
    return a.area > b.area;
  });
  std::vector<int> order;
  for (const Unit& u : units) {
    for (int i : u.objects) {
      if (std::find(roots.begin(), roots.end(), i) != roots.end()) order.push_back(i);
    }
  }
  return order;
}

}  // namespace generate::layout_detail
