// The editor's operations (see edit_operations.h for the rules they follow).
#include "generate/edit_operations.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>

#include "edit_internal.h"
#include "generate/appearance.h"
#include "generate/box_tests.h"
#include "generate/camera.h"
#include "generate/inference.h"
#include "generate/layout.h"
#include "generate/model_selection.h"
#include "generate/object_resolution.h"
#include "generate/plausibility.h"
#include "generate/relations.h"
#include "generate/scene_plan.h"

namespace generate {
namespace {

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

std::string joinIds(const std::vector<std::string>& ids) {
  std::string out;
  for (size_t i = 0; i < ids.size(); ++i) out += (i ? ", " : "") + ids[i];
  return out;
}

int indexOf(const Scene& scene, const std::string& id) {
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

/// Ids resting on `id`, directly or through others, parents before children.
std::vector<std::string> descendants(const Scene& scene, const std::string& id) {
  std::vector<std::string> out, frontier{id};
  while (!frontier.empty()) {
    std::string p = frontier.back();
    frontier.pop_back();
    for (const SceneObject& o : scene.objects) {
      if (o.support_parent == p && !contains(out, o.id)) {
        out.push_back(o.id);
        frontier.push_back(o.id);
      }
    }
  }
  return out;
}

bool restsOn(const Scene& scene, const std::string& id, const std::string& ancestor) {
  return contains(descendants(scene, ancestor), id);
}

std::map<std::string, int> planIndex(const ScenePlan& plan) {
  std::map<std::string, int> index;
  for (size_t i = 0; i < plan.objects.size(); ++i) {
    if (!plan.objects[i].id.empty()) index[plan.objects[i].id] = static_cast<int>(i);
  }
  return index;
}

/// Resolves the operation's targets (without its goal constraints for insert and move).
kb::Result<std::vector<std::string>> resolveTargets(const Operation& op, OperationContext& ctx,
                                                    const EditState& state,
                                                    const SceneGeometry& geometry, EditStep& step,
                                                    bool describe) {
  ResolutionContext rc{state.scene, geometry, ctx.kb, state.selection, ctx.bound};
  std::vector<std::string> ids;
  for (const ObjectSpec& target : op.targets) {
    auto r = resolveObject(target, describe ? op.constraints : std::vector<Constraint>{},
                           ctx.parsed, rc);
    if (!r) return r.error();
    if (!r->note.empty()) step.messages.push_back(r->note);
    ctx.bound[target.id] = r->ids;
    for (const std::string& id : r->ids) {
      if (!contains(ids, id)) ids.push_back(id);
    }
  }
  if (ids.empty()) return kb::fail("the command names no object to act on");
  return ids;
}

/// The scene id a parse id means (bound earlier, or resolved without constraints).
kb::Result<std::string> resolveReference(const std::string& parse_id, OperationContext& ctx,
                                         const EditState& state, const SceneGeometry& geometry) {
  if (auto b = ctx.bound.find(parse_id); b != ctx.bound.end()) {
    for (const std::string& id : b->second)
      if (state.scene.find(id)) return id;
  }
  const ObjectSpec* spec = ctx.parsed.findObject(parse_id);
  if (!spec) return kb::fail("the command refers to an object it does not name");
  ResolutionContext rc{state.scene, geometry, ctx.kb, state.selection, ctx.bound};
  auto r = resolveObject(*spec, {}, ctx.parsed, rc);
  if (!r) {
    // A reference to one of several alike objects: any will do as a place ("next to the chair").
    ObjectSpec loose = *spec;
    loose.count.at_least = true;
    r = resolveObject(loose, {}, ctx.parsed, rc);
    if (!r) return r.error();
  }
  ctx.bound[parse_id] = r->ids;
  return r->ids.front();
}

struct Laid {
  Scene scene;
  std::vector<std::string> ids;  ///< Per plan object: its scene id, or "" when left out.
};

/// Lays the plan out, giving kept objects back what the plan does not carry (attributes,
/// labels, provenance).
kb::Result<Laid> runLayout(const Scene& before, const ScenePlan& plan, OperationContext& ctx) {
  LayoutOptions options;
  options.samples = ctx.samples;
  auto laid = layoutScene(plan, ctx.kb, options, ctx.rng);
  if (!laid) return laid.error();
  Laid out;
  out.scene = std::move(laid).value();
  out.ids.assign(plan.objects.size(), "");
  size_t j = 0;
  for (size_t i = 0; i < plan.objects.size() && j < out.scene.objects.size(); ++i) {
    const SceneObject& o = out.scene.objects[j];
    const PlannedObject& p = plan.objects[i];
    bool match =
        p.id.empty() ? o.category == p.category && indexOf(before, o.id) < 0 : o.id == p.id;
    if (p.id.empty() && o.category == p.category && !contains(out.ids, o.id)) match = true;
    if (match) {
      out.ids[i] = o.id;
      ++j;
    }
  }
  // A replacement may keep the id and the model and differ by its tint ("change the rug to a
  // red rug"): what the plan tints keeps the plan's tint and attributes.
  std::set<std::string> tinted;
  for (size_t i = 0; i < plan.objects.size(); ++i) {
    const PlannedObject& p = plan.objects[i];
    if (!out.ids[i].empty() && (!p.tint_colour.empty() || !p.tint_material.empty())) tinted.insert(out.ids[i]);
  }
  for (SceneObject& o : out.scene.objects) {
    if (const SceneObject* old = before.find(o.id); old && old->model_id == o.model_id) {
      if (!tinted.count(o.id)) {
        o.attributes = old->attributes;
        o.tint_colour = old->tint_colour;
        o.tint_rgb = old->tint_rgb;
        o.tint_material = old->tint_material;
      }
      o.label = old->label;
      o.has_front = old->has_front;
    }
  }
  out.scene.id = before.id;
  out.scene.provenance = before.provenance;
  out.scene.warnings = before.warnings;
  out.scene.camera = before.camera;
  return out;
}

/// Carries what rested on `id` along with it from `old_box` to its new box, keeping offsets.
void carryChildren(Scene& scene, const std::string& id, const kb::OrientedBox& old_box) {
  const SceneObject* moved = scene.find(id);
  if (!moved) return;
  const kb::OrientedBox now = moved->box();
  const double dyaw = now.yaw_rad - old_box.yaw_rad;
  const double c = std::cos(dyaw), s = std::sin(dyaw);
  for (const std::string& d : descendants(scene, id)) {
    SceneObject* o = scene.find(d);
    const double ox = o->position_m.x - old_box.bottom_centre.x,
                 oy = o->position_m.y - old_box.bottom_centre.y;
    o->position_m = {now.bottom_centre.x + c * ox - s * oy, now.bottom_centre.y + s * ox + c * oy,
                     o->position_m.z + now.bottom_centre.z - old_box.bottom_centre.z};
    o->yaw_rad += dyaw;
  }
}

int collisionCount(const Scene& scene, const kb::KnowledgeBase& kb) {
  auto g = sceneGeometry(scene, &kb);
  if (!g) return 1 << 20;
  PlausibilityContext context;
  context.scene = &scene;
  context.kb = &kb;
  context.walkable = false;
  context.posed_meshes = true;
  Plausibility p = plausibility(*g, context);
  return p.collision.met + p.unsupported.met + p.out_of_room.met;
}

/// How many of the goal constraints of `op` hold for the bound objects in `scene`.
int goalsHeld(const Operation& op, OperationContext& ctx, const Scene& scene, int* total) {
  auto g = sceneGeometry(scene, &ctx.kb);
  *total = 0;
  if (!g) return 0;
  int held = 0;
  for (const Constraint& c : op.constraints) {
    auto a = ctx.bound.find(c.a);
    if (a == ctx.bound.end()) continue;
    std::vector<int> as, bs;
    for (const std::string& id : a->second) as.push_back(g->indexOf(id));
    if (!c.b.empty()) {
      auto b = ctx.bound.find(c.b);
      if (b == ctx.bound.end()) continue;
      for (const std::string& id : b->second) bs.push_back(g->indexOf(id));
    }
    ++*total;
    auto h = relationHolds(*g, relationName(c.relation), as, bs);
    if (h && *h) ++held;
  }
  return held;
}

/// Where a new object will go, when the command already says: its support, and for an object
/// parent that parent's category. The model is chosen for it (a lamp replacing a bowl on a
/// table is a table lamp, not a pendant).
struct NewPlacement {
  PlannedSupport support = PlannedSupport::Floor;
  std::string parent_category;
};

/// A new planned object for a spec: support by the KB's priors (a one-object inference) unless
/// `where` gives it, and a model honouring its attributes and that support.
kb::Result<PlannedObject> newObject(const ObjectSpec& spec, const Scene& scene,
                                    OperationContext& ctx, std::string* inferred_parent_category,
                                    const std::optional<NewPlacement>& where = std::nullopt) {
  SceneTemplate t;
  t.scene_type = scene.scene_type;
  ObjectSpec one = spec;
  one.count = {};
  one.definite = false;
  t.objects.push_back(one);
  InferenceOptions inference;
  inference.condition = Condition::Full;
  auto plan = inferPlan(t, ctx.kb, inference, ctx.rng);
  if (!plan) return plan.error();
  if (where) {
    for (size_t k = 0; k < plan->objects.size(); ++k) {
      PlannedObject& o = plan->objects[k];
      if (o.spec_id != spec.id) continue;
      o.support = where->support;
      o.parent = -1;
      if (where->support == PlannedSupport::Object) {
        PlannedObject parent;
        parent.category = where->parent_category;
        parent.word = where->parent_category;
        parent.inferred = true;
        plan->objects.push_back(parent);
        plan->objects[k].parent = static_cast<int>(plan->objects.size()) - 1;
      }
      break;
    }
  }
  if (kb::Status s = selectModels(plan.value(), ctx.kb, ModelSelectionOptions{}, ctx.rng); !s)
    return s.error();
  for (const PlannedObject& o : plan->objects) {
    if (o.spec_id != spec.id) continue;
    PlannedObject out = o;
    if (out.support == PlannedSupport::Object) {
      if (inferred_parent_category && out.parent >= 0)
        *inferred_parent_category = plan->objects[out.parent].category;
      out.support = PlannedSupport::Floor;
    }
    out.parent = -1;
    out.id.clear();
    out.fixed.reset();
    return out;
  }
  return kb::fail("could not make a " + spec.category);
}

/// The nearest scene object of a category (for "add a lamp": on the nearest table).
int nearestOfCategory(const Scene& scene, const kb::Taxonomy& taxonomy,
                      const std::string& category) {
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (categoryAnswers(taxonomy, scene.objects[i].category, category)) return static_cast<int>(i);
  }
  return -1;
}

void addGoal(ScenePlan& plan, Relation relation, int a, int b) {
  PlannedConstraint c;
  c.relation = relation;
  c.a = a;
  c.b = b;
  plan.constraints.push_back(c);
}

/// Floor coverings are at most this thick (layout flattens them to 8 mm). [m]
constexpr double kFloorLayerThickness_m = 0.03;

bool insideRoom(const kb::OrientedBox& box, const Room& room) {
  for (const kb::Vec2& p : box.footprint()) {
    if (!kb::contains(room.polygon, p) && kb::boundaryDistance(room.polygon, p) > 0.01)
      return false;
  }
  return box.top() <= room.height_m + 0.01;
}

/// A rug, mat or carpet as layout lays it: a layer on the floor that things stand on.
bool floorLayer(const kb::OrientedBox& box) {
  return box.bottom() <= 1e-3 && box.size.z <= kFloorLayerThickness_m;
}

/// Objects of `scene` (other than `self`, its ancestors and what rests on it) whose boxes
/// collide with `box`. Floor layers collide only with each other (rugs do not pile up).
std::vector<std::string> colliders(const Scene& scene, const SceneGeometry& g,
                                   const std::string& self, const kb::OrientedBox& box) {
  std::vector<std::string> out;
  const std::vector<std::string> below = descendants(scene, self);
  for (const BoxObject& o : g.objects) {
    if (o.id == self || contains(below, o.id) || restsOn(scene, self, o.id)) continue;
    if (floorLayer(box) != floorLayer(o.box)) continue;
    if (!boxesCollide(box, o.box, kPlacementShrink_m)) continue;
    if (auto low = lowestRaisedSurface(o); low && fitsBeneath(box, o.box, *low)) continue;
    out.push_back(o.id);
  }
  return out;
}

// --- Operations ---------------------------------------------------------------------------------

kb::Status selectOp(const Operation& op, OperationContext& ctx, EditState& state, EditStep& step,
                    const SceneGeometry& g, bool look) {
  auto ids = resolveTargets(op, ctx, state, g, step, true);
  if (!ids) return ids.error();
  state.selection = *ids;
  if (!look) {
    step.messages.push_back("selected " + joinIds(*ids));
    return kb::ok();
  }
  VisibilityFn visibility;
  if (ctx.ray_visibility) {
    auto rays = rayVisibility(state.scene, &ctx.kb);
    if (!rays) return rays.error();
    visibility = *rays;
  } else {
    size_t n = state.scene.objects.size();
    visibility = [n](const Camera&) {
      std::vector<ObjectView> v(n);
      for (ObjectView& o : v) o = {true, 1.0, {0.3, 0.3, 0.7, 0.7}};
      return v;
    };
  }
  state.camera = chooseCamera(state.scene, *ids, visibility);
  state.scene.camera = state.camera;
  step.camera_changed = true;
  step.messages.push_back("looking at " + joinIds(*ids));
  return kb::ok();
}

kb::Status insertOnce(const Operation& op, OperationContext& ctx, EditState& state, EditStep& step,
                      const SceneGeometry& g, bool smaller);

constexpr const char* kNoRoomForNew = "could not find room for the new object without a collision or overhang";

// Inserts; when there is no room for objects of the usual size and the command gave no size,
// tries small ones once ("add a rug" beside the room's big rug) and says so.
kb::Status insertOp(const Operation& op, OperationContext& ctx, EditState& state, EditStep& step,
                    const SceneGeometry& g) {
  kb::Status first = insertOnce(op, ctx, state, step, g, false);
  if (first || first.error().message != kNoRoomForNew) return first;
  const bool sized = std::all_of(op.targets.begin(), op.targets.end(),
                                 [](const ObjectSpec& t) { return !t.attributes.size.empty(); });
  if (sized || !insertOnce(op, ctx, state, step, g, true)) return first;
  step.messages.push_back("there was no room for one of the usual size, so it is a small one");
  return kb::ok();
}

kb::Status insertOnce(const Operation& op, OperationContext& ctx, EditState& state, EditStep& step,
                      const SceneGeometry& g, bool smaller) {
  auto base = planFromScene(state.scene, ctx.kb);
  if (!base) return base.error();
  std::map<std::string, std::vector<int>> made;  // parse id -> plan indices
  std::map<std::string, std::string> parent_hint;
  ScenePlan plan = std::move(base).value();
  for (ObjectSpec target : op.targets) {
    const int n = std::max(1, target.count.n);
    if (smaller && target.attributes.size.empty()) target.attributes.size = "small";
    std::string hint;
    std::optional<NewPlacement> where;
    if (!op.support.empty()) {
      if (const SceneObject* on = state.scene.find(op.support)) where = NewPlacement{PlannedSupport::Object, on->category};
    }
    auto o = newObject(target, state.scene, ctx, &hint, where);
    if (!o) return o.error();
    for (int k = 0; k < n; ++k) {
      made[target.id].push_back(static_cast<int>(plan.objects.size()));
      plan.objects.push_back(*o);
    }
    parent_hint[target.id] = hint;
  }
  std::map<std::string, int> index = planIndex(plan);
  auto refIndex = [&](const std::string& parse_id) -> kb::Result<int> {
    if (auto m = made.find(parse_id); m != made.end()) return m->second.front();
    auto id = resolveReference(parse_id, ctx, state, g);
    if (!id) return id.error();
    if (!index.count(*id)) return kb::fail(*id + " is no longer in the scene");
    return index.at(*id);
  };
  // Phase: supports and goals.
  std::set<std::string> supported;
  for (const Constraint& c : op.constraints) {
    auto a = made.find(c.a);
    if (a == made.end()) continue;
    int b = -1;
    if (!c.b.empty()) {
      auto r = refIndex(c.b);
      if (!r) return r.error();
      b = *r;
    }
    for (int i : a->second) {
      if (c.relation == Relation::On && b >= 0) {
        plan.objects[i].support = PlannedSupport::Object;
        plan.objects[i].parent = b;
        plan.objects[i].support_stated = true;
        supported.insert(c.a);
      } else if (c.relation == Relation::OnWall) {
        plan.objects[i].support = PlannedSupport::Wall;
      } else {
        addGoal(plan, c.relation, i, b);
      }
    }
  }
  for (auto& [spec_id, indices] : made) {
    if (supported.count(spec_id) || parent_hint[spec_id].empty()) continue;
    int p = nearestOfCategory(state.scene, ctx.kb.taxonomy(), parent_hint[spec_id]);
    if (p < 0) continue;
    for (int i : indices) {
      plan.objects[i].support = PlannedSupport::Object;
      plan.objects[i].parent = index.at(state.scene.objects[p].id);
    }
  }
  // Phase: layout, a few tries for the goals to hold.
  std::optional<Laid> best;
  int best_held = -1;
  for (int attempt = 0; attempt < 4; ++attempt) {
    auto laid = runLayout(state.scene, plan, ctx);
    if (!laid) return laid.error();
    bool all_placed = true;
    for (auto& [spec_id, indices] : made) {
      std::vector<std::string> ids;
      for (int i : indices) {
        if (laid->ids[i].empty())
          all_placed = false;
        else
          ids.push_back(laid->ids[i]);
      }
      ctx.bound[spec_id] = ids;
    }
    if (!all_placed) continue;
    int total = 0;
    int held = goalsHeld(op, ctx, laid->scene, &total);
    if (held > best_held) {
      best_held = held;
      best = std::move(laid).value();
    }
    if (held == total) break;
  }
  if (!best) return kb::fail(kNoRoomForNew);
  std::vector<std::string> added;
  for (auto& [spec_id, indices] : made) {
    std::vector<std::string> ids;
    for (int i : indices) ids.push_back(best->ids[i]);
    ctx.bound[spec_id] = ids;
    for (const std::string& id : ids) added.push_back(id);
  }
  state.scene = std::move(best->scene);
  state.selection = added;
  // Phase: "add a plant in the corner", "a rug in the middle of the room", "a chair on the
  // right": the layout's region is a preference; put such new objects on the floor at the
  // place itself when it is free.
  const ViewAxes view = viewAxes(state.camera);
  for (const ObjectSpec& target : op.targets) {
    const std::string& r = target.region;
    const bool side = r == "left" || r == "right" || r == "front" || r == "back";
    if (r != "corner" && r != "center" && !side) continue;
    for (const std::string& id : ctx.bound[target.id]) {
      const SceneObject* o = state.scene.find(id);
      if (!o || o->support_parent == "wall" || o->support_parent == "ceiling") continue;
      if (side) {
        // Already on that side of the room's middle in the view: leave it.
        double x = 0, y = 0;
        for (const kb::Vec2& p : state.scene.room.polygon) {
          x += p.x;
          y += p.y;
        }
        const double n = std::max<size_t>(1, state.scene.room.polygon.size());
        const double dx = o->position_m.x - x / n, dy = o->position_m.y - y / n;
        const double right = dx * view.right.x + dy * view.right.y;
        const double away = dx * view.forward.x + dy * view.forward.y;
        if ((r == "left" && right < 0) || (r == "right" && right > 0) ||
            (r == "back" && away > 0) || (r == "front" && away < 0))
          continue;
      }
      EditState trial = state;
      EditStep ignored;
      // Kept only when the meshes agree with the boxes (no more collisions than before).
      if (edit_detail::moveToRoomPlace(trial, ctx.kb, id, target.region, ignored) &&
          collisionCount(trial.scene, ctx.kb) <= collisionCount(state.scene, ctx.kb))
        state = std::move(trial);
    }
  }
  std::string where;
  for (const std::string& id : added) {
    const SceneObject* o = state.scene.find(id);
    where += (where.empty() ? "" : "; ") + id + " on " + o->support_parent;
  }
  step.messages.push_back("added " + where);
  return kb::ok();
}

kb::Status removeOp(const Operation& op, OperationContext& ctx, EditState& state, EditStep& step,
                    const SceneGeometry& g) {
  auto ids = resolveTargets(op, ctx, state, g, step, true);
  if (!ids) return ids.error();
  std::vector<std::string> gone = *ids, with;
  for (const std::string& id : *ids) {
    for (const std::string& d : descendants(state.scene, id)) {
      if (!contains(gone, d)) {
        gone.push_back(d);
        with.push_back(d);
      }
    }
  }
  std::erase_if(state.scene.objects, [&](const SceneObject& o) { return contains(gone, o.id); });
  std::erase_if(state.selection, [&](const std::string& id) { return contains(gone, id); });
  step.messages.push_back("removed " + joinIds(*ids) +
                          (with.empty() ? "" : " and what rested on it: " + joinIds(with)));
  return kb::ok();
}

// What a replacement asked for that its model does not show, in words: a colour or material
// that is tinted instead, a shape or style word ("round") no model of the KB has.
std::vector<std::string> unmetAttributes(const ObjectSpec& asked, const PlannedObject& made) {
  std::vector<std::string> out;
  if (!made.tint_colour.empty())
    out.push_back("no " + made.tint_colour + " " + asked.category +
                  " model in the KB, so it is tinted " + made.tint_colour);
  if (!made.tint_material.empty())
    out.push_back("no " + made.tint_material + " " + asked.category +
                  " model in the KB, so it is tinted like " + made.tint_material);
  std::string words = made.model.name;
  for (const std::string& t : made.model.tags) words += " " + t;
  for (char& c : words) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const std::string& m : asked.attributes.modifiers) {
    if (words.find(m) == std::string::npos)
      out.push_back("the KB has no " + m + " " + asked.category + ", so the new one is not " + m);
  }
  return out;
}

bool validPlace(const Scene& scene, const SceneGeometry& g, const std::string& id,
                const kb::OrientedBox& box);

/// The box nearest to `box` (itself, then rings of 5 cm out to `reach_m`, same orientation) where
/// object `id`'s replacement stands free on `id`'s support; nullopt when there is none.
std::optional<kb::OrientedBox> nearestFreeShift(const Scene& scene, const SceneGeometry& g,
                                                const std::string& id, const kb::OrientedBox& box,
                                                double reach_m = 0.4) {
  if (validPlace(scene, g, id, box)) return box;
  for (double r = 0.05; r <= reach_m + 1e-9; r += 0.05) {
    for (int k = 0; k < 16; ++k) {
      kb::OrientedBox moved = box;
      moved.bottom_centre.x += r * std::cos(k * kb::kPi / 8);
      moved.bottom_centre.y += r * std::sin(k * kb::kPi / 8);
      if (validPlace(scene, g, id, moved)) return moved;
    }
  }
  return std::nullopt;
}

kb::Status replaceOp(const Operation& op, OperationContext& ctx, EditState& state, EditStep& step,
                     const SceneGeometry& g) {
  if (!op.replacement)
    return kb::fail("say what to replace it with (\"replace the lamp with a floor lamp\")");
  auto ids = resolveTargets(op, ctx, state, g, step, true);
  if (!ids) return ids.error();
  std::vector<std::string> new_ids;
  for (const std::string& old_id : *ids) {
    auto base = planFromScene(state.scene, ctx.kb);
    if (!base) return base.error();
    ScenePlan plan = std::move(base).value();
    std::map<std::string, int> index = planIndex(plan);
    const int i = index.at(old_id);
    const PlannedObject& replaced = plan.objects[i];
    NewPlacement where{replaced.support, ""};
    if (replaced.support == PlannedSupport::Object && replaced.parent >= 0) {
      where.parent_category = plan.objects[replaced.parent].category;
    }
    auto made = newObject(*op.replacement, state.scene, ctx, nullptr, where);
    if (!made) return made.error();
    std::vector<std::string> unmet = unmetAttributes(*op.replacement, *made);
    PlannedObject& o = plan.objects[i];
    const kb::OrientedBox old_box = *o.fixed;
    PlannedObject fresh = *made;
    fresh.support = o.support;
    fresh.parent = o.parent;
    fresh.support_stated = true;
    fresh.fixed = kb::OrientedBox{old_box.bottom_centre, old_box.yaw_rad, fresh.size_m};
    fresh.fixed_surface = o.fixed_surface;
    fresh.fixed_wall = o.fixed_wall;
    o = fresh;
    // Phase: what it supported is re-placed on the new object.
    std::vector<std::string> children;
    for (size_t k = 0; k < plan.objects.size(); ++k) {
      if (plan.objects[k].support == PlannedSupport::Object && plan.objects[k].parent == i) {
        plan.objects[k].fixed.reset();
        children.push_back(plan.objects[k].id);
      }
    }
    // Phase: neighbours that would collide make room, keeping the relations they had.
    std::vector<std::string> released;
    // A bigger new object that pokes through a wall where the old one stood moves in by the
    // least distance (rings of 5 cm, up to 0.6 m), keeping its orientation.
    for (double r = 0.05; !insideRoom(*o.fixed, state.scene.room) && r <= 0.6 + 1e-9; r += 0.05) {
      for (int k = 0; k < 16; ++k) {
        kb::OrientedBox moved =
            kb::OrientedBox{old_box.bottom_centre, old_box.yaw_rad, fresh.size_m};
        moved.bottom_centre.x += r * std::cos(k * kb::kPi / 8);
        moved.bottom_centre.y += r * std::sin(k * kb::kPi / 8);
        if (insideRoom(moved, state.scene.room)) {
          o.fixed = moved;
          break;
        }
      }
    }
    double shifted_m = 0;
    if (!insideRoom(*o.fixed, state.scene.room)) {
      o.fixed.reset();
    } else if (auto free = nearestFreeShift(state.scene, g, old_id, *o.fixed)) {
      // Phase: a new object that would touch a neighbour moves aside by the least distance
      // rather than pushing the neighbour (a wider armchair for a dining chair backs off the
      // table; the table stays).
      shifted_m = std::hypot(free->bottom_centre.x - o.fixed->bottom_centre.x,
                             free->bottom_centre.y - o.fixed->bottom_centre.y);
      o.fixed = *free;
    } else {
      for (const std::string& c : colliders(state.scene, g, old_id, *o.fixed)) {
        const int k = index.at(c);
        plan.objects[k].fixed.reset();
        released.push_back(c);
        const int gi = g.indexOf(c), go = g.indexOf(old_id);
        for (Relation r : {Relation::NextTo, Relation::Facing, Relation::Near}) {
          auto h = relationHolds(g, relationName(r), {gi}, {go});
          if (h && *h) addGoal(plan, r, k, i);
        }
        for (const std::string& d : descendants(state.scene, c))
          plan.objects[index.at(d)].fixed.reset();
      }
    }
    auto laid = runLayout(state.scene, plan, ctx);
    if (!laid) return laid.error();
    if (laid->ids[i].empty())
      return kb::fail("could not fit the new " + op.replacement->category + " where " + old_id +
                      " was");
    std::vector<std::string> lost;
    for (size_t k = 0; k < plan.objects.size(); ++k) {
      if (laid->ids[k].empty()) lost.push_back(plan.objects[k].id);
    }
    if (!lost.empty() && lost.size() > children.size()) {
      return kb::fail("replacing " + old_id + " would leave no room for " + joinIds(lost));
    }
    state.scene = std::move(laid->scene);
    new_ids.push_back(laid->ids[i]);
    std::string msg = "replaced " + old_id + " with " + laid->ids[i];
    std::vector<std::string> kept;
    for (const std::string& c : children) {
      if (!contains(lost, c)) kept.push_back(c);
    }
    if (!kept.empty()) msg += "; re-placed " + joinIds(kept) + " on it";
    if (!lost.empty()) msg += "; " + joinIds(lost) + " did not fit on it and were removed";
    if (!released.empty()) msg += "; moved " + joinIds(released) + " to make room";
    if (shifted_m > 0.005)
      msg += "; shifted it " + std::to_string(static_cast<int>(std::lround(shifted_m * 100))) +
             " cm to clear its neighbours";
    for (const std::string& u : unmet) msg += "; " + u;
    step.messages.push_back(msg);
    for (std::string& s : state.selection) {
      if (s == old_id) s = laid->ids[i];
    }
  }
  for (const ObjectSpec& t : op.targets) ctx.bound[t.id] = new_ids;
  ctx.bound[op.replacement->id] = new_ids;
  state.selection = new_ids;
  return kb::ok();
}

/// Viewer-centric direction on the floor for a move word, or nullopt.
std::optional<kb::Vec2> directionVector(const std::string& direction, const Camera& camera) {
  ViewAxes v = viewAxes(camera);
  if (direction == "left") return kb::Vec2{-v.right.x, -v.right.y};
  if (direction == "right") return v.right;
  if (direction == "back" || direction == "backward" || direction == "backwards") return v.forward;
  if (direction == "forward" || direction == "front" || direction == "forwards")
    return kb::Vec2{-v.forward.x, -v.forward.y};
  return std::nullopt;
}

/// True when `box` is a valid place for object `id` on its current support.
bool validPlace(const Scene& scene, const SceneGeometry& g, const std::string& id,
                const kb::OrientedBox& box) {
  const SceneObject* o = scene.find(id);
  if (!insideRoom(box, scene.room)) return false;
  if (o->support_parent != "floor" && o->support_parent != "wall" &&
      o->support_parent != "ceiling") {
    const int p = g.indexOf(o->support_parent);
    if (p < 0) return false;
    const BoxObject& parent = g.objects[p];
    kb::Polygon2 surface;
    for (const SupportLevel& s : parent.surfaces) {
      if (std::abs(s.z_m - box.bottom()) < 0.03) surface = s.polygon;
    }
    if (surface.empty()) {
      auto f = parent.box.footprint();
      surface.assign(f.begin(), f.end());
    }
    if (footprintShareOutside(box, surface) > 0.1) return false;
  }
  return colliders(scene, g, id, box).empty();
}

kb::Status moveByDirection(const Operation& op, OperationContext& ctx, EditState& state,
                           EditStep& step, const SceneGeometry& g, const std::string& id) {
  SceneObject* o = state.scene.find(id);
  if (o->support_parent == "wall" || o->support_parent == "ceiling") {
    return kb::fail(id + " hangs on the " + o->support_parent +
                    "; say where to put it instead of a direction");
  }
  std::optional<kb::Vec2> dir;
  if (op.direction == "closer" || op.direction == "away") {
    if (op.direction_reference.empty())
      return kb::fail("closer to what? (\"move the chair closer to the desk\")");
    auto ref = resolveReference(op.direction_reference, ctx, state, g);
    if (!ref) return ref.error();
    const SceneObject* r = state.scene.find(*ref);
    kb::Vec2 d{r->position_m.x - o->position_m.x, r->position_m.y - o->position_m.y};
    double len = std::hypot(d.x, d.y);
    if (len < 1e-6) return kb::fail(id + " is already at " + *ref);
    dir = kb::Vec2{d.x / len, d.y / len};
    if (op.direction == "away") dir = kb::Vec2{-dir->x, -dir->y};
  } else {
    dir = directionVector(op.direction, state.camera);
  }
  if (!dir)
    return kb::fail("cannot move " + id + " " + op.direction +
                    ": things rest on supports; say where to put it");
  const kb::OrientedBox old_box = o->box();
  const bool on_floor = o->support_parent == "floor";
  const bool to_room_edge = op.text.find("of the room") != std::string::npos;
  // "a bit", "a little", "slightly": a short step, never a long one.
  const bool little = op.text.find("a bit") != std::string::npos ||
                      op.text.find("a little") != std::string::npos ||
                      op.text.find("slightly") != std::string::npos;
  double step_m = op.distance_m.value_or(little ? (on_floor ? 0.15 : 0.1) : (on_floor ? 0.5 : 0.2));
  std::vector<double> tries;
  if (little && !op.distance_m) {
    for (double f : {1.0, 0.75, 0.5, 1.5, 0.25}) tries.push_back(step_m * f);
  } else if (to_room_edge) {
    for (double d = 12.0; d > 0.04; d -= 0.05) tries.push_back(d);
  } else if (op.distance_m) {
    // The distance said, else the nearest free one within a fifth of it (the step says so).
    tries = {step_m, 0.9 * step_m, 1.1 * step_m, 0.8 * step_m, 1.2 * step_m};
  } else {
    for (double f : {1.0, 0.75, 1.25, 0.5, 1.5, 0.25, 2.0}) tries.push_back(step_m * f);
  }
  for (double d : tries) {
    kb::OrientedBox box = old_box;
    box.bottom_centre.x += dir->x * d;
    box.bottom_centre.y += dir->y * d;
    if (!validPlace(state.scene, g, id, box)) continue;
    o->position_m = box.bottom_centre;
    carryChildren(state.scene, id, old_box);
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f m", d);
    std::string said;
    if (op.distance_m && std::abs(d - *op.distance_m) > 1e-9) {
      char want[64];
      std::snprintf(want, sizeof want, " (%.2f m that way is taken)", *op.distance_m);
      said = want;
    }
    step.messages.push_back("moved " + id + " " + op.direction + " by " + buf + said);
    return kb::ok();
  }
  return kb::fail("there is no room to move " + id + " " + op.direction +
                  " without a collision or leaving its support");
}

kb::Status moveToGoal(const Operation& op, OperationContext& ctx, EditState& state, EditStep& step,
                      const SceneGeometry& g, const std::string& id,
                      const std::string& target_spec) {
  auto base = planFromScene(state.scene, ctx.kb);
  if (!base) return base.error();
  ScenePlan plan = std::move(base).value();
  std::map<std::string, int> index = planIndex(plan);
  const int i = index.at(id);
  const SceneObject* o = state.scene.find(id);
  const kb::OrientedBox old_box = o->box();
  plan.objects[i].fixed.reset();
  std::vector<std::string> refs;
  bool new_support = false;
  for (const Constraint& c : op.constraints) {
    if (c.a != target_spec) continue;
    int b = -1;
    if (!c.b.empty()) {
      auto r = resolveReference(c.b, ctx, state, g);
      if (!r) return r.error();
      if (*r == id || restsOn(state.scene, *r, id))
        return kb::fail("cannot put " + id + " on or by what rests on it");
      b = index.at(*r);
      refs.push_back(*r);
    }
    if (c.relation == Relation::On && b >= 0) {
      plan.objects[i].support = PlannedSupport::Object;
      plan.objects[i].parent = b;
      new_support = true;
    } else if (c.relation == Relation::OnWall) {
      plan.objects[i].support = PlannedSupport::Wall;
      new_support = true;
    } else {
      addGoal(plan, c.relation, i, b);
    }
  }
  if (!op.support.empty() && !new_support) {
    auto r = resolveReference(op.support, ctx, state, g);
    if (!r) return r.error();
    plan.objects[i].support = PlannedSupport::Object;
    plan.objects[i].parent = index.at(*r);
    new_support = true;
  }
  // Rule: an object on another keeps that support when what it is placed by shares it; else
  // it goes to the floor ("move the lamp next to the sofa").
  if (!new_support && plan.objects[i].support == PlannedSupport::Object && !refs.empty()) {
    bool shared = true;
    for (const std::string& r : refs) {
      const SceneObject* ro = state.scene.find(r);
      if (ro->support_parent != o->support_parent && r != o->support_parent) shared = false;
    }
    if (!shared) {
      plan.objects[i].support = PlannedSupport::Floor;
      plan.objects[i].parent = -1;
    }
  }
  const int before_bad = collisionCount(state.scene, ctx.kb);
  std::optional<Scene> best;
  int best_held = -1, total = 0;
  auto attempts = [&](const ScenePlan& p, const std::vector<std::string>& released) -> kb::Status {
    for (int attempt = 0; attempt < 4; ++attempt) {
      auto laid = runLayout(state.scene, p, ctx);
      if (!laid) return laid.error();
      bool all = true;
      for (size_t k = 0; k < p.objects.size(); ++k) {
        if (laid->ids[k].empty()) all = false;
      }
      if (!all) continue;
      Scene s = std::move(laid->scene);
      carryChildren(s, id, old_box);
      for (const std::string& r : released) {
        if (const SceneObject* was = state.scene.find(r)) carryChildren(s, r, was->box());
      }
      if (collisionCount(s, ctx.kb) > before_bad) continue;
      int held = goalsHeld(op, ctx, s, &total);
      if (held > best_held) {
        best_held = held;
        best = std::move(s);
      }
      if (held == total) break;
    }
    return kb::ok();
  };
  if (kb::Status s = attempts(plan, {}); !s) return s;
  // Phase: when the goal cannot hold with the references where they are, small references
  // on the same support make room ("the lamp to the left of the vase" on a crowded table).
  std::vector<std::string> released;
  if (best_held < total) {
    ScenePlan wider = plan;
    for (const std::string& r : refs) {
      const SceneObject* ro = state.scene.find(r);
      if (r == o->support_parent || ro->support_parent != o->support_parent ||
          ro->support_parent == "floor")
        continue;
      if (!descendants(state.scene, r).empty()) continue;
      wider.objects[index.at(r)].fixed.reset();
      released.push_back(r);
    }
    const int held_before = best_held;
    if (!released.empty()) {
      if (kb::Status s = attempts(wider, released); !s) return s;
    }
    if (best_held <= held_before) released.clear();
  }
  if (!best)
    return kb::fail("could not find a place for " + id +
                    " as asked without a collision or overhang");
  state.scene = std::move(*best);
  std::string msg = "moved " + id + " (now on " + state.scene.find(id)->support_parent + ")";
  if (!released.empty()) msg += "; moved " + joinIds(released) + " to make room";
  if (best_held < total) msg += "; could not make every stated relation hold";
  step.messages.push_back(msg);
  return kb::ok();
}

// Moves that are not a re-layout: facing only ("turn the chair to face the bed", "move the tv
// to face the couch") turns in place; the middle of the room, a corner, the wall, or the middle
// of a surface ("in the middle of the table") go straight to that spot, or as near as is free.
// Returns nullopt when the move is none of these.
std::optional<kb::Status> moveInPlace(const Operation& op, OperationContext& ctx, EditState& state,
                                      EditStep& step, const SceneGeometry& g, const std::string& id,
                                      const std::string& spec_id) {
  std::string region;
  for (const ObjectSpec& t : op.targets) {
    if (t.id == spec_id) region = t.region;
  }
  std::vector<const Constraint*> mine;
  for (const Constraint& c : op.constraints) {
    if (c.a == spec_id) mine.push_back(&c);
  }
  const bool far = op.text.find("far wall") != std::string::npos ||
                   op.text.find("back wall") != std::string::npos;
  if (!op.direction.empty()) return std::nullopt;
  if (!mine.empty() && std::all_of(mine.begin(), mine.end(), [](const Constraint* c) {
        return c->relation == Relation::Facing && !c->b.empty();
      })) {
    auto ref = resolveReference(mine.front()->b, ctx, state, g);
    if (!ref) return ref.error();
    return edit_detail::faceObject(state, ctx.kb, id, *ref, step);
  }
  const bool middle_of = op.text.find("middle of") != std::string::npos ||
                         op.text.find("centre of") != std::string::npos ||
                         op.text.find("center of") != std::string::npos;
  if ((region == "center" || middle_of) && mine.size() == 1 &&
      mine.front()->relation == Relation::On) {
    auto ref = resolveReference(mine.front()->b, ctx, state, g);
    if (!ref) return ref.error();
    return edit_detail::moveToSurfaceCentre(state, ctx.kb, id, *ref, step);
  }
  if (region == "corner" && std::all_of(mine.begin(), mine.end(), [](const Constraint* c) {
        return c->relation == Relation::AgainstWall;
      }))
    return edit_detail::moveToRoomPlace(state, ctx.kb, id, "corner", step);
  if (region == "center" && mine.empty())
    return edit_detail::moveToRoomPlace(state, ctx.kb, id, region, step);
  if (mine.size() == 1 && mine.front()->relation == Relation::AgainstWall)
    return edit_detail::moveToRoomPlace(state, ctx.kb, id, far ? "far wall" : "wall", step);
  return std::nullopt;
}

kb::Status moveOp(const Operation& op, OperationContext& ctx, EditState& state, EditStep& step,
                  const SceneGeometry& g) {
  auto ids = resolveTargets(op, ctx, state, g, step, false);
  if (!ids) return ids.error();
  for (const std::string& id : *ids) {
    auto geometry = sceneGeometry(state.scene, &ctx.kb);
    if (!geometry) return geometry.error();
    std::string spec = op.targets.empty() ? "" : op.targets.front().id;
    for (const ObjectSpec& t : op.targets) {
      if (contains(ctx.bound[t.id], id)) spec = t.id;
    }
    if (auto done = moveInPlace(op, ctx, state, step, *geometry, id, spec)) {
      if (!*done) return *done;
      continue;
    }
    kb::Status s = !op.direction.empty() && op.constraints.empty()
                       ? moveByDirection(op, ctx, state, step, *geometry, id)
                       : moveToGoal(op, ctx, state, step, *geometry, id, spec);
    if (!s) return s;
  }
  state.selection = *ids;
  return kb::ok();
}

// Per-axis factors of a scale command. "bigger", "smaller", "twice as big" keep the height
// of a category whose height serves a use (a table stays 0.75 m tall, a bed's mattress at
// sitting height); "taller", "higher", "shorter", "lower" change only the height, "wider",
// "longer", "narrower" only the footprint.
kb::Vec3 scaleFactors(const Operation& op, const SceneObject& o, const kb::Taxonomy& taxonomy) {
  std::string text = op.text;
  for (char& ch : text) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  auto says = [&](std::initializer_list<const char*> words) {
    for (const char* w : words) {
      if (text.find(w) != std::string::npos) return true;
    }
    return false;
  };
  const double k = op.factor;
  const bool height = says({"taller", "higher", "shorter", "lower", "as tall", "as high"});
  const bool footprint = says({"wider", "longer", "narrower", "as wide", "as long"});
  if (height && !footprint) return {1, 1, k};
  if (footprint && !height) return {k, k, 1};
  if (!height && functionalHeight(o.category, taxonomy)) return {k, k, 1};
  return {k, k, k};
}

kb::Status scaleOp(const Operation& op, OperationContext& ctx, EditState& state, EditStep& step,
                   const SceneGeometry& g) {
  if (!(op.factor > 0.05 && op.factor < 20))
    return kb::fail("a scale factor must be between 0.05 and 20");
  auto ids = resolveTargets(op, ctx, state, g, step, true);
  if (!ids) return ids.error();
  for (const std::string& id : *ids) {
    Scene scaled = state.scene;
    SceneObject* o = scaled.find(id);
    const kb::OrientedBox old_box = o->box();
    const kb::Vec3 f = scaleFactors(op, *o, ctx.kb.taxonomy());
    o->size_m = {o->size_m.x * f.x, o->size_m.y * f.y, o->size_m.z * f.z};
    o->scale *= std::cbrt(f.x * f.y * f.z);
    // Children keep their horizontal offsets and rise or sink with the surface they are on.
    for (const std::string& d : descendants(scaled, id)) {
      SceneObject* c = scaled.find(d);
      c->position_m.z = old_box.bottom() + (c->position_m.z - old_box.bottom()) * f.z;
    }
    // Phase: an enlarged object that now pokes through a wall is pushed back in (with what
    // it carries) before anything else is considered.
    if (SceneObject* big = scaled.find(id);
        !insideRoom(big->box(), scaled.room) && big->support_parent == "floor") {
      const kb::OrientedBox was = big->box();
      double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
      for (const kb::Vec2& v : scaled.room.polygon) {
        min_x = std::min(min_x, v.x);
        max_x = std::max(max_x, v.x);
        min_y = std::min(min_y, v.y);
        max_y = std::max(max_y, v.y);
      }
      double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
      for (const kb::Vec2& v : was.footprint()) {
        lo_x = std::min(lo_x, v.x);
        hi_x = std::max(hi_x, v.x);
        lo_y = std::min(lo_y, v.y);
        hi_y = std::max(hi_y, v.y);
      }
      double dx = lo_x < min_x ? min_x - lo_x + 0.005 : (hi_x > max_x ? max_x - hi_x - 0.005 : 0);
      double dy = lo_y < min_y ? min_y - lo_y + 0.005 : (hi_y > max_y ? max_y - hi_y - 0.005 : 0);
      big->position_m.x += dx;
      big->position_m.y += dy;
      carryChildren(scaled, id, was);
    }
    // Phase: what it carries and no longer fits goes to the middle of its surface when that
    // is free (a bowl on a table made half the size), before any re-layout.
    if (auto first = sceneGeometry(scaled, &ctx.kb)) {
      for (const std::string& d : descendants(scaled, id)) {
        const SceneObject* c = scaled.find(d);
        if (c->support_parent != id || validPlace(scaled, *first, d, c->box())) continue;
        EditState trial;
        trial.scene = scaled;
        trial.camera = state.camera;
        EditStep ignored;
        if (edit_detail::moveToSurfaceCentre(trial, ctx.kb, d, id, ignored)) {
          scaled = std::move(trial.scene);
          auto again = sceneGeometry(scaled, &ctx.kb);
          if (!again) break;
          *first = std::move(again).value();
        }
      }
    }
    auto base = planFromScene(scaled, ctx.kb);
    if (!base) return base.error();
    ScenePlan plan = std::move(base).value();
    std::map<std::string, int> index = planIndex(plan);
    auto sg = sceneGeometry(scaled, &ctx.kb);
    if (!sg) return sg.error();
    std::vector<std::string> replaced, released;
    for (const std::string& d : descendants(scaled, id)) {
      const SceneObject* c = scaled.find(d);
      if (c->support_parent != id) continue;
      if (!validPlace(scaled, *sg, d, c->box())) {
        plan.objects[index.at(d)].fixed.reset();
        replaced.push_back(d);
      }
    }
    // Phase: a scaled object that overhangs its support or leaves the room first tries the
    // nearest free spot on the same support (a bigger lamp shifts on its nightstand).
    if (const SceneObject* big = scaled.find(id);
        !insideRoom(big->box(), scaled.room) ||
        (big->support_parent != "floor" && !validPlace(scaled, *sg, id, big->box()) &&
         colliders(scaled, *sg, id, big->box()).empty())) {
      EditState trial;
      trial.scene = scaled;
      trial.camera = state.camera;
      edit_detail::Spot here{big->box(), big->support_parent, big->support_surface};
      if (auto shifted = edit_detail::putAt(trial, ctx.kb, id, {here}, 1.0)) {
        scaled = std::move(trial.scene);
        auto again = sceneGeometry(scaled, &ctx.kb);
        if (!again) return again.error();
        sg = std::move(again);
        base = planFromScene(scaled, ctx.kb);
        if (!base) return base.error();
        plan = std::move(base).value();
        index = planIndex(plan);
        replaced.clear();
        for (const std::string& d : descendants(scaled, id)) {
          const SceneObject* c = scaled.find(d);
          if (c->support_parent != id) continue;
          if (!validPlace(scaled, *sg, d, c->box())) {
            plan.objects[index.at(d)].fixed.reset();
            replaced.push_back(d);
          }
        }
      }
    }
    const SceneObject* so = scaled.find(id);
    const kb::OrientedBox scaled_box = so->box();
    bool target_released = false;
    if (!insideRoom(so->box(), scaled.room) ||
        (so->support_parent != "floor" && !validPlace(scaled, *sg, id, so->box()) &&
         colliders(scaled, *sg, id, so->box()).empty())) {
      plan.objects[index.at(id)].fixed.reset();
      replaced.push_back(id);
      target_released = true;
    } else {
      for (const std::string& c : colliders(scaled, *sg, id, so->box())) {
        plan.objects[index.at(c)].fixed.reset();
        addGoal(plan, Relation::NextTo, index.at(c), index.at(id));  // making room nearby
        released.push_back(c);
        for (const std::string& d : descendants(scaled, c)) plan.objects[index.at(d)].fixed.reset();
      }
    }
    auto laid = runLayout(scaled, plan, ctx);
    if (!laid) return laid.error();
    for (size_t k = 0; k < plan.objects.size(); ++k) {
      if (laid->ids[k].empty() && plan.objects[k].id == id)
        return kb::fail("there is no room for " + id + " at that size, where it is or elsewhere on its support (try a "
                        "smaller factor, or move or remove what is around it)");
      if (laid->ids[k].empty())
        return kb::fail("scaling " + id + " leaves no room for " + plan.objects[k].id);
    }
    state.scene = std::move(laid->scene);
    if (target_released) carryChildren(state.scene, id, scaled_box);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", op.factor);
    std::string msg = "scaled " + id + " by " + buf;
    if (!replaced.empty()) msg += "; re-placed " + joinIds(replaced);
    if (!released.empty()) msg += "; moved " + joinIds(released) + " to make room";
    step.messages.push_back(msg);
  }
  state.selection = *ids;
  return kb::ok();
}

}  // namespace

kb::Status applyOperation(const Operation& operation, OperationContext& context, EditState& state,
                          EditStep& step) {
  auto geometry = sceneGeometry(state.scene, &context.kb);
  if (!geometry) return geometry.error();
  const SceneGeometry& g = *geometry;
  switch (operation.kind) {
    case OperationKind::Select:
      return selectOp(operation, context, state, step, g, false);
    case OperationKind::LookAt:
      return selectOp(operation, context, state, step, g, true);
    case OperationKind::Insert:
      return insertOp(operation, context, state, step, g);
    case OperationKind::Remove:
      return removeOp(operation, context, state, step, g);
    case OperationKind::Replace:
      return replaceOp(operation, context, state, step, g);
    case OperationKind::Move:
      return moveOp(operation, context, state, step, g);
    case OperationKind::Scale:
      return scaleOp(operation, context, state, step, g);
  }
  return kb::fail("unknown operation");
}

// --- Direct placement (the studio's drag and rotate handle) ------------------------------------

std::string placementCommand(const Placement& placement) {
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, " %.4f %.4f %.4f", placement.x_m, placement.y_m,
                placement.yaw_rad);
  return "@place " + placement.id + numbers;
}

std::optional<kb::Result<Placement>> parsePlacementCommand(const std::string& command) {
  size_t b = 0;
  while (b < command.size() && std::isspace(static_cast<unsigned char>(command[b]))) ++b;
  if (command.compare(b, 6, "@place") != 0) return std::nullopt;
  if (command.size() > b + 6 && !std::isspace(static_cast<unsigned char>(command[b + 6])))
    return std::nullopt;
  std::vector<std::string> words;
  std::string word;
  for (size_t i = b + 6; i <= command.size(); ++i) {
    if (i == command.size() || std::isspace(static_cast<unsigned char>(command[i]))) {
      if (!word.empty()) words.push_back(word);
      word.clear();
    } else {
      word += command[i];
    }
  }
  const char* usage = "@place takes an object id, x and y in metres and a yaw in radians";
  if (words.size() != 4) return kb::Result<Placement>(kb::fail(usage));
  Placement p;
  p.id = words[0];
  double* fields[] = {&p.x_m, &p.y_m, &p.yaw_rad};
  for (int i = 0; i < 3; ++i) {
    const std::string& w = words[static_cast<size_t>(i) + 1];
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (end == w.c_str() || *end != '\0' || !std::isfinite(v) || std::abs(v) > 1e4)
      return kb::Result<Placement>(kb::fail(std::string(usage) + "; '" + w + "' is not one"));
    *fields[i] = v;
  }
  return kb::Result<Placement>(p);
}

std::string selectionCommand(const std::vector<std::string>& ids) {
  std::string out = "@select";
  for (const std::string& id : ids) out += " " + id;
  return out;
}

std::optional<std::vector<std::string>> parseSelectionCommand(const std::string& command) {
  size_t b = 0;
  while (b < command.size() && std::isspace(static_cast<unsigned char>(command[b]))) ++b;
  if (command.compare(b, 7, "@select") != 0) return std::nullopt;
  if (command.size() > b + 7 && !std::isspace(static_cast<unsigned char>(command[b + 7]))) return std::nullopt;
  std::vector<std::string> ids;
  std::string word;
  for (size_t i = b + 7; i <= command.size(); ++i) {
    if (i == command.size() || std::isspace(static_cast<unsigned char>(command[i]))) {
      if (!word.empty()) ids.push_back(word);
      word.clear();
    } else {
      word += command[i];
    }
  }
  return ids;
}

namespace edit_detail {

std::vector<std::string> descendantsOf(const Scene& scene, const std::string& id) {
  return descendants(scene, id);
}
void carryChildrenOf(Scene& scene, const std::string& id, const kb::OrientedBox& old_box) {
  carryChildren(scene, id, old_box);
}
bool freePlace(const Scene& scene, const SceneGeometry& g, const std::string& id,
               const kb::OrientedBox& box) {
  return validPlace(scene, g, id, box);
}
std::vector<std::string> collidersOf(const Scene& scene, const SceneGeometry& g,
                                     const std::string& self, const kb::OrientedBox& box) {
  return colliders(scene, g, self, box);
}

}  // namespace edit_detail

namespace {

struct ChosenSupport {
  std::string parent = "floor";
  int surface = -1;
  double z_m = 0;
  kb::Polygon2 outline;  ///< What the footprint must stay over (the room for the floor).
};

// The support under (x, y) for object `id` (see placeObject).
ChosenSupport supportUnder(const Scene& scene, const SceneGeometry& g, const SceneObject& o,
                           kb::Vec2 at) {
  ChosenSupport floor;
  floor.outline = scene.room.polygon;
  if (o.support_parent == "floor") return floor;
  const std::vector<std::string> below = descendants(scene, o.id);
  std::optional<ChosenSupport> best;
  bool best_is_parent = false;
  for (const BoxObject& b : g.objects) {
    if (b.id == o.id || contains(below, b.id)) continue;
    const bool is_parent = b.id == o.support_parent;
    // An object without analysed surfaces (a stand-in box) offers its top.
    std::vector<SupportLevel> top;
    if (b.surfaces.empty()) {
      const auto f = b.box.footprint();
      top.push_back(SupportLevel{b.box.top(), std::vector<kb::Vec2>(f.begin(), f.end()), false});
    }
    const std::vector<SupportLevel>& levels = b.surfaces.empty() ? top : b.surfaces;
    for (size_t s = 0; s < levels.size(); ++s) {
      const SupportLevel& level = levels[s];
      if (level.interior && !is_parent) continue;
      if (level.polygon.size() < 3 || !kb::contains(level.polygon, at)) continue;
      // The parent's surfaces first (the one it is on before the others), then the highest.
      const int index = b.surfaces.empty() ? -1 : static_cast<int>(s);
      const bool current = is_parent && index == o.support_surface;
      const bool better = !best || (is_parent && !best_is_parent) ||
                          (is_parent == best_is_parent && (current || level.z_m > best->z_m));
      if (!better) continue;
      best = ChosenSupport{b.id, index, level.z_m,
                           kb::Polygon2(level.polygon.begin(), level.polygon.end())};
      best_is_parent = is_parent;
      if (current) return *best;
    }
  }
  return best ? *best : floor;
}

std::string metres(double x, double y) {
  char text[64];
  std::snprintf(text, sizeof text, "(%.2f, %.2f)", x, y);
  return text;
}

}  // namespace

kb::Status placeObject(const Placement& placement, const kb::KnowledgeBase& kb, EditState& state,
                       EditStep& step) {
  SceneObject* o = state.scene.find(placement.id);
  if (!o) return kb::fail("there is no object '" + placement.id + "' in the scene");
  if (o->support_parent == "wall" || o->support_parent == "ceiling") {
    return kb::fail(o->id + " hangs on the " + o->support_parent +
                    "; say where to put it (\"move the " + o->category + " to ...\")");
  }
  auto geometry = sceneGeometry(state.scene, &kb);
  if (!geometry) return geometry.error();
  const SceneGeometry& g = *geometry;
  const std::string old_parent = o->support_parent;
  const kb::OrientedBox old_box = o->box();
  const ChosenSupport support = supportUnder(state.scene, g, *o, {placement.x_m, placement.y_m});

  kb::OrientedBox box = old_box;
  box.bottom_centre = {placement.x_m, placement.y_m, support.z_m};
  box.yaw_rad = placement.yaw_rad;
  if (!insideRoom(box, state.scene.room)) return kb::fail(o->id + " would leave the room there");
  if (support.parent != "floor" && footprintShareOutside(box, support.outline) > 0.1)
    return kb::fail(o->id + " would hang over the edge of " + support.parent);

  // Phase: move it with what rests on it, then look for collisions of all of them.
  o->position_m = box.bottom_centre;
  o->yaw_rad = placement.yaw_rad;
  o->support_parent = support.parent;
  o->support_surface = support.surface;
  carryChildren(state.scene, placement.id, old_box);
  auto moved = sceneGeometry(state.scene, &kb);
  if (!moved) return moved.error();
  std::vector<std::string> group = descendants(state.scene, placement.id);
  group.insert(group.begin(), placement.id);
  for (const std::string& id : group) {
    const SceneObject* m = state.scene.find(id);
    std::vector<std::string> hit = colliders(state.scene, *moved, id, m->box());
    std::erase_if(hit, [&](const std::string& h) { return contains(group, h); });
    if (!hit.empty()) {
      return kb::fail((id == placement.id ? id : id + " (on " + placement.id + ")") +
                      " would collide with " + joinIds(hit));
    }
  }

  // Phase: say what was done.
  const double turned =
      std::remainder(placement.yaw_rad - old_box.yaw_rad, 2 * kb::kPi);
  std::string message = "moved " + placement.id + " to " + metres(placement.x_m, placement.y_m);
  if (support.parent != old_parent)
    message += ", from " + old_parent + " onto " + (support.parent == "floor" ? "the floor" : support.parent);
  else if (support.parent != "floor")
    message += " on " + support.parent;
  if (std::abs(turned) > 1e-4) {
    char degrees[48];
    std::snprintf(degrees, sizeof degrees, ", turned %+.0f degrees", turned * 180 / kb::kPi);
    message += degrees;
  }
  if (group.size() > 1) message += "; " + joinIds({group.begin() + 1, group.end()}) + " moved with it";
  step.messages.push_back(message);
  state.selection = {placement.id};
  return kb::ok();
}

}  // namespace generate
