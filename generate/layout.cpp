// The layout sampler's driver: the room, the zones, the placement order, the bounded search
// per object, and the scene it returns with warnings naming what it could not meet.
//
// Budget: LayoutOptions gives proposals per object, a total of proposals (a validation, the mesh
// and floor tests of one candidate, counts as kValidationCost) and a time budget in this
// thread's CPU time for the whole layout. Each object gets its share of what is left (never
// fewer than kMinProposals); past the total or the time budget objects get that floor only,
// and past three times the time budget they are left out, each with a warning. The total is
// what normally binds, so a seed gives the same scene on a busy machine as on an idle one.
#include "generate/layout.h"

#include "generate/appearance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <ctime>

#include "generate/appearance.h"
#include "generate/box_tests.h"
#include "layout_internal.h"

namespace generate {

namespace layout_detail {

namespace {
constexpr int kMinProposals = 16;
constexpr int kSpreadRetries = 12;      ///< Validations past max_validations, spread out.
constexpr double kSpreadRetry_m = 0.15;  ///< How far those are from every failed candidate.
constexpr int kValidationCost = 4;  ///< A mesh and floor test counts as this many proposals.
constexpr double kGridCell = 0.04;
constexpr double kWalkerRadius = 0.1;
constexpr double kHeadRoom_m = 2.0;  // metrics.md: what has its middle below this blocks the floor

/// This thread's CPU time: the budget is not eaten by other processes on a busy machine. [ms]
double cpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

/// "the lamp" or "the lamp (lamp-2)".
std::string named(const PlannedObject& o) { return "the " + (o.word.empty() ? o.category : o.word); }

}  // namespace

Layout::Layout(const ScenePlan& plan, const kb::KnowledgeBase& kb, const LayoutOptions& options,
               std::mt19937_64& rng)
    : plan_(plan), kb_(kb), options_(options), rng_(rng), placed_(plan.objects.size()) {
  if (auto p = kb.priors(); p && !p.value()->empty()) priors_ = p.value();
  functional_ = usesPlacementPriors(options.condition);
  debug_ = std::getenv("SCENESEER_LAYOUT_DEBUG") != nullptr;
}

double Layout::spentMs() const { return cpuMs() - start_ms_; }

bool Layout::overBudget() const {
  return cpuMs() - start_ms_ > options_.time_budget_ms || proposals_used_ >= options_.max_proposals;
}

// A lamp hung from the ceiling is made smaller, keeping its proportions, until its middle is at
// head height or above (metrics.md's walkable floor counts anything whose middle is lower as
// an obstacle): the one chandelier model is 1.74 m tall and hung to 0.86 m above the floor,
// over the table and the chairs around it.
void Layout::keepHeadRoomUnderCeilingObjects() {
  const double highest = 2 * (room_.height_m - kHeadRoom_m);
  for (size_t i = 0; i < plan_.objects.size(); ++i) {
    kb::Vec3& size = items_[i].size;
    if (plan_.objects[i].support != PlannedSupport::Ceiling || size.z <= highest || highest <= 0) continue;
    const double f = highest / size.z;
    size = {size.x * f, size.y * f, size.z * f};
  }
}

Scene Layout::run() {
  start_ms_ = cpuMs();
  // Phase: roles, zones and the room.
  classify();
  if (functional_) planZones();
  room_ = plan_.room ? *plan_.room : fitRoom();
  keepHeadRoomUnderCeilingObjects();
  buildWalls();
  camera_ = plan_.camera ? *plan_.camera : generationCamera(room_);
  view_ = viewAxes(camera_);
  floor_.build(room_.polygon, kGridCell, kWalkerRadius);
  floor_access_.assign(plan_.objects.size(), -1);
  p_interior_.assign(plan_.objects.size(), -1);
  double t0 = cpuMs();
  loadShapes();
  time_shapes_ += cpuMs() - t0;

  children_.assign(plan_.objects.size(), {});
  for (size_t i = 0; i < plan_.objects.size(); ++i) {
    const PlannedObject& o = plan_.objects[i];
    if (o.support == PlannedSupport::Object && o.parent >= 0) children_[static_cast<size_t>(o.parent)].push_back(static_cast<int>(i));
  }
  // Children: larger first, those others refer to first.
  std::vector<int> referenced(plan_.objects.size(), 0);
  for (const PlannedConstraint& c : plan_.constraints) {
    if (c.b >= 0) referenced[static_cast<size_t>(c.b)] += 1;
  }
  for (auto& list : children_) {
    std::stable_sort(list.begin(), list.end(), [&](int x, int y) {
      if ((referenced[static_cast<size_t>(x)] > 0) != (referenced[static_cast<size_t>(y)] > 0))
        return referenced[static_cast<size_t>(x)] > 0;
      const kb::Vec3 a = items_[static_cast<size_t>(x)].size, b = items_[static_cast<size_t>(y)].size;
      return a.x * a.y > b.x * b.y;
    });
  }
  // Phase: objects of an existing scene stay where they are.
  for (size_t i = 0; i < plan_.objects.size(); ++i) {
    const PlannedObject& o = plan_.objects[i];
    if (o.fixed) commit(static_cast<int>(i), Placement{*o.fixed, o.fixed_surface, o.fixed_wall});
  }
  objects_left_ = 0;
  for (size_t i = 0; i < plan_.objects.size(); ++i) objects_left_ += placed_[i] ? 0 : 1;

  std::vector<std::string> warnings = plan_.warnings;
  for (int r : rootOrder()) placeTree(r, warnings);
  reportUnreached(warnings);
  unmetWarnings(warnings);
  if (debug_) {
    std::fprintf(stderr, "layout time: %.0f ms: shapes %.0f, proposals and scores %.0f, mesh %.0f, floor %.0f\n", spentMs(),
                 time_shapes_, time_propose_, time_mesh_, time_floor_);
    std::vector<std::pair<double, std::string>> pairs;
    for (const auto& [name, tests] : mesh_pairs_) pairs.push_back({tests.second, name + " (" + std::to_string(tests.first) + " tests)"});
    std::sort(pairs.rbegin(), pairs.rend());
    for (size_t k = 0; k < pairs.size() && k < 4; ++k) std::fprintf(stderr, "  mesh %.1f ms: %s\n", pairs[k].first, pairs[k].second.c_str());
  }
  return output(std::move(warnings));
}

// Objects no tree reached (their support parents form a loop) are never dropped unsaid.
void Layout::reportUnreached(std::vector<std::string>& warnings) const {
  for (size_t i = 0; i < plan_.objects.size(); ++i) {
    if (reached_.count(static_cast<int>(i)) || placed_[i]) continue;
    warnings.push_back("could not place " + named(plan_.objects[i]) +
                       ": what it would stand on is not in the scene; left it out");
  }
}

void Layout::placeTree(int i, std::vector<std::string>& warnings) {
  reached_.insert(i);
  if (!placed_[static_cast<size_t>(i)] && !place(i)) {
    if (rehomeChildren(i, warnings) || placeWithoutInferredParent(i, warnings)) return;
    const PlannedObject& o = plan_.objects[static_cast<size_t>(i)];
    int lost = 0;
    std::vector<int> stack = children_[static_cast<size_t>(i)];
    while (!stack.empty()) {
      const int c = stack.back();
      stack.pop_back();
      reached_.insert(c);
      ++lost;
      --objects_left_;
      for (int g : children_[static_cast<size_t>(c)]) stack.push_back(g);
    }
    const bool timed_out = cpuMs() - start_ms_ > 3 * options_.time_budget_ms;
    if (!timed_out && plan_.objects[static_cast<size_t>(i)].support == PlannedSupport::Floor) ++left_out_;
    warnings.push_back("could not place " + named(o) +
                       (timed_out ? " within the layout's time budget" : " without a collision or overhang") +
                       "; left it out" + (lost ? " (and the " + std::to_string(lost) + " objects on it)" : ""));
    return;
  }
  for (int c : children_[static_cast<size_t>(i)]) placeTree(c, warnings);
}

// An inferred support that found no room (a mouse pad on a crowded desk) is left out, and what
// it was to carry goes straight onto that support's own support (the mouse onto the desk).
bool Layout::rehomeChildren(int i, std::vector<std::string>& warnings) {
  const PlannedObject& o = plan_.objects[static_cast<size_t>(i)];
  if (!o.inferred || o.support != PlannedSupport::Object || o.parent < 0 ||
      !placed_[static_cast<size_t>(o.parent)] || children_[static_cast<size_t>(i)].empty())
    return false;
  const int up = o.parent;
  std::vector<int> moved;
  moved.swap(children_[static_cast<size_t>(i)]);
  for (int c : moved) plan_.objects[static_cast<size_t>(c)].parent = up;
  warnings.push_back("no room for " + named(o) + " on " + named(plan_.objects[static_cast<size_t>(up)]) +
                     "; left it out and put what it was to carry there directly");
  for (int c : moved) placeTree(c, warnings);
  return true;
}

// A stated object that found no room on the support inference put under it (the mouse on its
// mouse pad, the pad squeezed in beside two monitors and a keyboard): the inferred support is
// taken away again and the object tried on the support below it, as the text said.
bool Layout::placeWithoutInferredParent(int i, std::vector<std::string>& warnings) {
  PlannedObject& o = plan_.objects[static_cast<size_t>(i)];
  const int p = o.parent;
  if (o.support != PlannedSupport::Object || p < 0) return false;
  const PlannedObject& pad = plan_.objects[static_cast<size_t>(p)];
  if (!pad.inferred || children_[static_cast<size_t>(p)].size() != 1) return false;
  // A television too wide for the stand inference gave it ("a big TV") hangs on a wall instead.
  if (pad.support == PlannedSupport::Floor && items_[static_cast<size_t>(i)].role == FurnitureRole::Television &&
      placed_[static_cast<size_t>(p)]) {
    const std::optional<Placement> was = placed_[static_cast<size_t>(p)];
    placed_[static_cast<size_t>(p)].reset();
    if (floorObstacle(p, was->box)) floor_.cover(was->box, -1);
    o.support = PlannedSupport::Wall;
    o.parent = -1;
    ++objects_left_;
    if (place(i)) {
      children_[static_cast<size_t>(p)].clear();
      warnings.push_back("no room for " + named(o) + " on " + named(pad) + "; left " + named(pad) +
                         " out and hung " + named(o) + " on a wall");
      for (int c : children_[static_cast<size_t>(i)]) placeTree(c, warnings);
      return true;
    }
    o.support = PlannedSupport::Object;
    o.parent = p;
    placed_[static_cast<size_t>(p)] = was;
    if (floorObstacle(p, was->box)) floor_.cover(was->box, +1);
    return false;
  }
  const int up = pad.parent;
  if (pad.support != PlannedSupport::Object || up < 0 || !placed_[static_cast<size_t>(up)]) return false;
  const std::optional<Placement> was = placed_[static_cast<size_t>(p)];
  placed_[static_cast<size_t>(p)].reset();
  o.parent = up;
  ++objects_left_;  // place() counts it again
  if (!place(i)) {
    o.parent = p;
    placed_[static_cast<size_t>(p)] = was;
    return false;
  }
  children_[static_cast<size_t>(p)].clear();
  warnings.push_back("no room for " + named(o) + " on " + named(pad) + "; left " + named(pad) + " out and put " +
                     named(o) + " on " + named(plan_.objects[static_cast<size_t>(up)]) + " directly");
  for (int c : children_[static_cast<size_t>(i)]) placeTree(c, warnings);
  return true;
}

void Layout::commit(int i, const Placement& p) {
  placed_[static_cast<size_t>(i)] = p;
  addReserves(i, p);
  if (floorObstacle(i, p.box)) floor_.cover(p.box, +1);
  // The floor as it now is, for the next candidate's comparison.
  const FloorUse u = items_[static_cast<size_t>(i)].use;
  const bool matters = plan_.objects[static_cast<size_t>(i)].support == PlannedSupport::Floor &&
                       (floorObstacle(i, p.box) || u != FloorUse::None);
  if (!matters) return;
  std::vector<FloorGrid::User> users;
  std::vector<kb::OrientedBox> doors;
  std::vector<std::pair<int, kb::OrientedBox>> obstacles;
  for (size_t j = 0; j < placed_.size(); ++j) {
    if (!placed_[j]) continue;
    const kb::OrientedBox& b = placed_[j]->box;
    if (items_[j].use == FloorUse::Door) doors.push_back(b);
    if (floorObstacle(static_cast<int>(j), b)) obstacles.push_back({static_cast<int>(j), b});
    const FloorUse use = items_[j].use;
    if ((use == FloorUse::Front || use == FloorUse::LongSides || use == FloorUse::Seat) && b.bottom() <= 0.1)
      users.push_back({b, use, static_cast<int>(j)});
  }
  auto exempt = [&](int a, int b) {
    return a == b || mayStandAt(a, placed_[static_cast<size_t>(a)]->box, b, placed_[static_cast<size_t>(b)]->box) ||
           mayStandAt(b, placed_[static_cast<size_t>(b)]->box, a, placed_[static_cast<size_t>(a)]->box);
  };
  const FloorGrid::Judgement j = floor_.judge(users, doors, obstacles, exempt);
  floor_nav_ = j.door_reached ? j.navigability : 0;
  for (size_t k = 0; k < users.size(); ++k) floor_access_[static_cast<size_t>(users[k].id)] = j.access[k];
}

bool Layout::place(int i) {
  const PlannedObject& o = plan_.objects[static_cast<size_t>(i)];
  --objects_left_;
  if (cpuMs() - start_ms_ > 3 * options_.time_budget_ms) return false;
  // Phase: this object's share of the budget.
  int proposals = options_.samples;
  if (overBudget()) {
    proposals = kMinProposals;
  } else {
    const long left = std::max<long>(0, options_.max_proposals - proposals_used_);
    proposals = static_cast<int>(std::clamp<long>(left / std::max(1, objects_left_ + 1), kMinProposals, options_.samples));
  }
  std::vector<Surface> surfaces;
  if (o.support == PlannedSupport::Object) {
    if (o.parent < 0 || !placed_[static_cast<size_t>(o.parent)]) return false;
    surfaces = surfacesOf(o.parent);
  }
  // Phase: proposals that pass the cheap tests, scored.
  std::vector<Candidate> candidates;
  int why[4] = {0, 0, 0, 0};
  double t0 = cpuMs();
  for (int attempt = 0; attempt < proposals; ++attempt) {
    ++proposals_used_;
    std::optional<Placement> p = propose(i, surfaces);
    if (!p) { ++why[0]; continue; }
    if (!insideRoom(p->box)) ++why[1];
    else if (inReserve(i, p->box)) ++why[2];
    if (items_[static_cast<size_t>(i)].role == FurnitureRole::Window && windowBlocked(p->box)) continue;
    const Surface* on = nullptr;
    for (const Surface& sf : surfaces) {
      if (sf.index == p->surface) on = &sf;
    }
    if (o.support == PlannedSupport::Object) {
      if (!on) continue;
      // A printer deeper than a narrow cabinet top fits across it: a quarter turn, then the
      // middle of the surface, before giving up on this sample.
      if (footprintShareOutside(p->box, on->world) > 0.05) fitAcross(p->box, *on);
      if (footprintShareOutside(p->box, on->world) > 0.05) continue;
      if (p->box.size.z > on->clearance + 1e-6) continue;
    }
    if (!insideRoom(p->box)) continue;
    // What stands on a placed object is kept clear of doors and windows by its parent.
    if (o.support != PlannedSupport::Object && inReserve(i, p->box)) continue;
    if (functional_ && items_[static_cast<size_t>(i)].wall_strict && o.support == PlannedSupport::Floor &&
        againstWallIndex(p->box, true, room_.polygon) < 0 && attempt < proposals / 2) {
      continue;  // backs to walls first; free-standing only as a last resort
    }
    candidates.push_back({*p, score(i, *p, on) + uniform(0, 1e-3)});
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
  time_propose_ += cpuMs() - t0;
  // Phase: the best first through the mesh test and the walkable floor.
  const bool floor_check = o.support == PlannedSupport::Floor;
  const int max_tests = overBudget() ? 8 : options_.max_validations;
  std::optional<Placement> fallback;
  std::vector<kb::OrientedBox> failed;  // near repeats of a failed candidate are not retried
  // Past max_tests, a few more candidates well away from every failed one: the best ones often
  // crowd round one spot (the middle of a small rug, a desk's free corner).
  auto repeats = [&](const kb::OrientedBox& b, bool spread) {
    return std::any_of(failed.begin(), failed.end(), [&](const kb::OrientedBox& f) {
      const double d = std::hypot(f.bottom_centre.x - b.bottom_centre.x, f.bottom_centre.y - b.bottom_centre.y);
      if (spread) return d < kSpreadRetry_m;
      return d < 0.04 && std::abs(f.bottom_centre.z - b.bottom_centre.z) < 0.02 &&
             std::abs(kb::wrapAngle(f.yaw_rad - b.yaw_rad)) < 0.15;
    });
  };
  int tests = 0;
  for (const Candidate& c : candidates) {
    const kb::OrientedBox& b = c.placement.box;
    const bool spread = tests >= max_tests;
    if (repeats(b, spread)) continue;
    if (tests++ >= max_tests + kSpreadRetries) break;
    proposals_used_ += kValidationCost;
    t0 = cpuMs();
    const bool free = meshFree(i, c.placement.box);
    time_mesh_ += cpuMs() - t0;
    if (!free) {
      failed.push_back(b);
      continue;
    }
    t0 = cpuMs();
    const int verdict = floor_check ? floorVerdict(i, c.placement.box) : 2;
    time_floor_ += cpuMs() - t0;
    if (verdict == 1 && !fallback) fallback = c.placement;
    if (verdict < 2) continue;
    commit(i, c.placement);
    return true;
  }
  if (fallback) {
    commit(i, *fallback);
    return true;
  }
  if (debug_) {
    int mesh_fail = 0, floor_fail = 0;
    for (size_t k = 0; k < candidates.size() && k < static_cast<size_t>(max_tests); ++k) {
      if (!meshFree(i, candidates[k].placement.box)) ++mesh_fail;
      else if (floorVerdict(i, candidates[k].placement.box) == 0) ++floor_fail;
    }
    std::fprintf(stderr, "layout: %s: %d proposals (%d none, %d out, %d reserve), %zu candidates, %d mesh, %d floor\n",
                 o.category.c_str(), proposals, why[0], why[1], why[2], candidates.size(), mesh_fail, floor_fail);
  }
  return false;
}

void Layout::unmetWarnings(std::vector<std::string>& warnings) const {
  std::set<std::string> said;
  for (const PlannedConstraint& c : plan_.constraints) {
    if (!c.stated || c.a < 0 || !placed_[static_cast<size_t>(c.a)]) continue;
    if (c.b >= 0 && !placed_[static_cast<size_t>(c.b)]) continue;
    if (c.relation == Relation::On || c.relation == Relation::Inside) continue;
    if (holds(c, c.a, placed_[static_cast<size_t>(c.a)]->box)) continue;
    std::string what = named(plan_.objects[static_cast<size_t>(c.a)]) + " is not " + relationName(c.relation);
    std::replace(what.begin(), what.end(), '_', ' ');
    if (c.b >= 0) what += " " + named(plan_.objects[static_cast<size_t>(c.b)]);
    if (said.insert(what).second) warnings.push_back(what + " as asked");
  }
  if (floor_nav_ < 0.95) warnings.push_back("the furniture leaves the floor in pieces: not every part can be walked to");
}

Scene Layout::output(std::vector<std::string> warnings) const {
  Scene scene;
  scene.scene_type = plan_.scene_type;
  scene.room = room_;
  scene.camera = camera_;
  scene.warnings = std::move(warnings);
  // Kept objects keep their ids; new ones get "<category>-<n>".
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
      const std::string candidate = base + "-" + std::to_string(n);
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
    s.size_m = items_[i].size;
    s.scale = o.scale;
    s.has_front = items_[i].has_front;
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
        s.support_parent = ids[static_cast<size_t>(o.parent)];
        s.support_surface = placed_[i]->surface;
        break;
    }
    if (o.support != PlannedSupport::Wall && o.support != PlannedSupport::Ceiling) s.attachment = kb::Side::Bottom;
    scene.objects.push_back(std::move(s));
  }
  return scene;
}

}  // namespace layout_detail

kb::Result<Scene> layoutScene(const ScenePlan& plan, const kb::KnowledgeBase& kb, const LayoutOptions& options,
                              std::mt19937_64& rng) {
  // A fitted room that turns out too small is grown (by a third of its area) and the layout
  // run again, at most twice and only while the first run left time in its budget.
  std::optional<Scene> best;
  int best_left_out = 0;
  double scale = 1, spent_ms = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    layout_detail::Layout layout(plan, kb, options, rng);
    layout.room_scale_ = scale;
    Scene scene = layout.run();
    spent_ms += layout.spentMs();
    if (!best || layout.left_out_ < best_left_out) {
      best = std::move(scene);
      best_left_out = layout.left_out_;
    }
    if (plan.room || best_left_out == 0 || spent_ms > 0.5 * options.time_budget_ms) break;
    scale *= 1.33;
  }
  return std::move(*best);
}

}  // namespace generate
