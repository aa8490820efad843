// In-place edits (edit_internal.h): turning an object, facing it towards another, recolouring
// it, and putting it at a named place of the room or of a surface. Unlike a re-layout, each
// computes the goal box directly and then searches outwards from it for the nearest free box,
// so an object never crosses the room to turn and nothing else moves.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "edit_internal.h"
#include "generate/appearance.h"
#include "generate/relations.h"
#include "generate/scene_geometry.h"

namespace generate::edit_detail {
namespace {

using kb::kPi;

std::string fmt(const char* format, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, x);
  return buf;
}

std::string joined(const std::vector<std::string>& ids) {
  std::string out;
  for (size_t i = 0; i < ids.size(); ++i) out += (i ? ", " : "") + ids[i];
  return out;
}

/// The object with its support and box set to `spot`, in a copy of `scene`.
Scene withSpot(const Scene& scene, const std::string& id, const Spot& spot) {
  Scene s = scene;
  SceneObject* o = s.find(id);
  const kb::OrientedBox old_box = o->box();
  o->position_m = spot.box.bottom_centre;
  o->yaw_rad = spot.box.yaw_rad;
  o->support_parent = spot.parent;
  o->support_surface = spot.surface;
  carryChildrenOf(s, id, old_box);
  return s;
}

Spot currentSpot(const SceneObject& o) {
  return Spot{o.box(), o.support_parent, o.support_surface};
}

/// The yaw that points an object's front along `d`.
double yawFacing(kb::Vec2 d) { return std::atan2(d.x, -d.y); }

}  // namespace

kb::Result<double> putAt(EditState& state, const kb::KnowledgeBase& kb, const std::string& id,
                         const std::vector<Spot>& goals, double reach_m) {
  if (goals.empty()) return kb::fail("no place to put " + id);
  auto g = sceneGeometry(state.scene, &kb);
  if (!g) return g.error();
  auto freeAt = [&](const Spot& spot) {
    Scene s = withSpot(state.scene, id, spot);
    return freePlace(s, *g, id, spot.box);
  };
  for (const Spot& goal : goals) {
    if (freeAt(goal)) {
      state.scene = withSpot(state.scene, id, goal);
      return 0.0;
    }
  }
  // Phase: rings around the first goal, nearest first.
  const Spot& first = goals.front();
  for (double r = 0.05; r <= reach_m + 1e-9; r += 0.05) {
    for (int k = 0; k < 16; ++k) {
      const double a = 2 * kPi * k / 16;
      Spot s = first;
      s.box.bottom_centre.x += r * std::cos(a);
      s.box.bottom_centre.y += r * std::sin(a);
      if (freeAt(s)) {
        state.scene = withSpot(state.scene, id, s);
        return r;
      }
    }
  }
  Scene s = withSpot(state.scene, id, first);
  std::vector<std::string> hit = collidersOf(s, *g, id, first.box);
  if (hit.empty()) return kb::fail(id + " would leave the room or its support there");
  return kb::fail(id + " would collide with " + joined(hit) +
                  " and there is no free place within " + fmt("%.1f m", reach_m));
}

kb::Status turnObject(EditState& state, const kb::KnowledgeBase& kb, const std::string& id,
                      double turn_rad, EditStep& step) {
  const SceneObject* o = state.scene.find(id);
  if (!o) return kb::fail("there is no object '" + id + "' in the scene");
  if (o->support_parent == "wall" || o->support_parent == "ceiling")
    return kb::fail(id + " hangs on the " + o->support_parent + " and cannot be turned");
  Spot goal = currentSpot(*o);
  goal.box.yaw_rad = std::remainder(o->yaw_rad + turn_rad, 2 * kPi);
  auto moved = putAt(state, kb, id, {goal}, 0.5);
  if (!moved) return kb::fail("turning " + id + " in place: " + moved.error().message);
  std::string msg =
      "turned " + id + " by " + fmt("%+.0f degrees", turn_rad * 180 / kPi) + " in place";
  if (*moved > 0) msg += fmt("; moved it %.2f m to make room for the turn", *moved);
  step.messages.push_back(msg);
  return kb::ok();
}

kb::Status faceObject(EditState& state, const kb::KnowledgeBase& kb, const std::string& id,
                      const std::string& target, EditStep& step) {
  const SceneObject* o = state.scene.find(id);
  const SceneObject* t = state.scene.find(target);
  if (!o || !t) return kb::fail("there is no object to face");
  if (id == target) return kb::fail(id + " cannot face itself");
  const kb::Vec2 d{t->position_m.x - o->position_m.x, t->position_m.y - o->position_m.y};
  if (std::hypot(d.x, d.y) < 1e-6) return kb::fail(id + " is where " + target + " is");
  const double turn = std::remainder(yawFacing(d) - o->yaw_rad, 2 * kPi);
  const size_t before = step.messages.size();
  if (kb::Status s = turnObject(state, kb, id, turn, step); !s) return s;
  if (step.messages.size() > before) step.messages.back() += " to face " + target;
  return kb::ok();
}

kb::Status recolourObject(EditState& state, const kb::KnowledgeBase& kb, const std::string& id,
                          const std::string& colour, const std::string& material, EditStep& step) {
  SceneObject* o = state.scene.find(id);
  if (!o) return kb::fail("there is no object '" + id + "' in the scene");
  const std::string word = colour.empty() ? material : colour;
  // Phase: a model of the same category that shows the word, about the same size, with no
  // children to re-seat (their surface heights would change).
  auto models = kb.modelsOfCategory(o->category);
  const bool carries = !descendantsOf(state.scene, id).empty();
  if (models && !carries) {
    const kb::ModelRecord* best = nullptr;
    double best_err = 0.15;
    for (const kb::ModelRecord& m : *models) {
      const auto& words = colour.empty() ? m.materials : m.colours;
      if (std::find(words.begin(), words.end(), word) == words.end() || m.id == o->model_id)
        continue;
      const double err =
          std::max({std::abs(m.size_m.x / o->size_m.x - 1), std::abs(m.size_m.y / o->size_m.y - 1),
                    std::abs(m.size_m.z / o->size_m.z - 1)});
      if (err < best_err) {
        best_err = err;
        best = &m;
      }
    }
    if (best) {
      EditState trial = state;
      SceneObject* t = trial.scene.find(id);
      t->model_id = best->id;
      t->model_name = best->name;
      t->creator = best->creator;
      t->license = best->license;
      t->size_m = best->size_m;
      t->scale = 1;
      t->tint_colour.clear();
      t->tint_material.clear();
      auto g = sceneGeometry(trial.scene, &kb);
      if (g && freePlace(trial.scene, *g, id, t->box())) {
        state = std::move(trial);
        step.messages.push_back("made " + id + " " + word + " with the KB's " + word + " " +
                                o->category + " model " + best->id);
        return kb::ok();
      }
    }
  }
  // Phase: the current model tinted, as generation tints.
  if (!colour.empty()) {
    auto rgb = colourRgb(colour);
    if (!rgb) return kb::fail("there is no colour '" + colour + "' to paint " + id + " with");
    o->tint_colour = colour;
    o->tint_rgb = *rgb;
  } else {
    auto rgb = materialRgb(material);
    if (!rgb) return kb::fail("there is no material '" + material + "' to give " + id);
    o->tint_material = material;
    if (o->tint_colour.empty()) o->tint_rgb = *rgb;
  }
  std::erase_if(o->attributes, [&](const std::string& a) {
    return !colour.empty() ? colourRgb(a).has_value() : materialRgb(a).has_value();
  });
  o->attributes.push_back(word);
  step.messages.push_back("tinted " + id + " " + word + " (no " + word + " " + o->category +
                          " of its size in the KB)");
  return kb::ok();
}

kb::Status moveToRoomPlace(EditState& state, const kb::KnowledgeBase& kb, const std::string& id,
                           const std::string& place, EditStep& step) {
  const SceneObject* o = state.scene.find(id);
  if (!o) return kb::fail("there is no object '" + id + "' in the scene");
  if (o->support_parent == "wall" || o->support_parent == "ceiling")
    return kb::fail(id + " hangs on the " + o->support_parent + "; it cannot stand in the " +
                    place);
  const kb::Polygon2& poly = state.scene.room.polygon;
  if (poly.size() < 3) return kb::fail("the room has no outline");
  const kb::OrientedBox box = o->box();
  const double half_w = box.size.x / 2, half_d = box.size.y / 2;
  std::vector<Spot> goals;
  auto floorSpot = [&](double x, double y, double yaw) {
    return Spot{kb::OrientedBox{{x, y, 0}, yaw, box.size}, "floor", -1};
  };
  const size_t n = poly.size();
  auto inward = [&](size_t i) {  // inward normal of edge i -> i+1 (counter-clockwise outline)
    const kb::Vec2 a = poly[i], b = poly[(i + 1) % n];
    const double len = std::hypot(b.x - a.x, b.y - a.y);
    return kb::Vec2{-(b.y - a.y) / len, (b.x - a.x) / len};
  };
  if (place == "center") {
    double x = 0, y = 0;
    for (const kb::Vec2& v : poly) {
      x += v.x;
      y += v.y;
    }
    goals.push_back(floorSpot(x / n, y / n, box.yaw_rad));
  } else if (place == "corner") {
    // Convex corners, nearest first; back to either wall.
    std::vector<std::pair<double, size_t>> corners;
    for (size_t i = 0; i < n; ++i) {
      const kb::Vec2 p = poly[i];
      corners.push_back({std::hypot(p.x - box.bottom_centre.x, p.y - box.bottom_centre.y), i});
    }
    std::sort(corners.begin(), corners.end());
    for (auto [dist, i] : corners) {
      const size_t prev = (i + n - 1) % n;
      const kb::Vec2 n1 = inward(prev), n2 = inward(i);
      if (n1.x * n2.y - n1.y * n2.x < 0.1) continue;  // not a convex corner
      for (int back = 0; back < 2; ++back) {
        const kb::Vec2 wall = back == 0 ? n1 : n2, side = back == 0 ? n2 : n1;
        const double gap = 0.02;
        goals.push_back(floorSpot(poly[i].x + wall.x * (half_d + gap) + side.x * (half_w + gap),
                                  poly[i].y + wall.y * (half_d + gap) + side.y * (half_w + gap),
                                  yawFacing(wall)));
      }
    }
  } else if (place == "wall" || place == "far wall") {
    const kb::Vec3 eye = state.camera.position;
    std::vector<std::pair<double, size_t>> walls;
    for (size_t i = 0; i < n; ++i) {
      const kb::Vec2 a = poly[i], b = poly[(i + 1) % n];
      const double len2 = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
      const double t = std::clamp(
          ((box.bottom_centre.x - a.x) * (b.x - a.x) + (box.bottom_centre.y - a.y) * (b.y - a.y)) /
              len2,
          0.0, 1.0);
      const kb::Vec2 foot{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
      const double key =
          place == "wall" ? std::hypot(foot.x - box.bottom_centre.x, foot.y - box.bottom_centre.y)
                          : -std::hypot((a.x + b.x) / 2 - eye.x, (a.y + b.y) / 2 - eye.y);
      walls.push_back({key, i});
      (void)foot;
    }
    std::sort(walls.begin(), walls.end());
    for (auto [key, i] : walls) {
      const kb::Vec2 a = poly[i], b = poly[(i + 1) % n], in = inward(i);
      const double len = std::hypot(b.x - a.x, b.y - a.y);
      const kb::Vec2 along{(b.x - a.x) / len, (b.y - a.y) / len};
      double t = (box.bottom_centre.x - a.x) * along.x + (box.bottom_centre.y - a.y) * along.y;
      t = std::clamp(t, half_w + 0.02, std::max(half_w + 0.02, len - half_w - 0.02));
      goals.push_back(floorSpot(a.x + along.x * t + in.x * (half_d + 0.01),
                                a.y + along.y * t + in.y * (half_d + 0.01), yawFacing(in)));
      if (place == "far wall") break;
    }
  } else if (place == "left" || place == "right" || place == "front" || place == "back") {
    // A side of the room in the view: halfway from the middle to the walls that way.
    const ViewAxes v = viewAxes(state.camera);
    const kb::Vec2 axis = place == "left"    ? kb::Vec2{-v.right.x, -v.right.y}
                          : place == "right" ? v.right
                          : place == "back"  ? v.forward
                                             : kb::Vec2{-v.forward.x, -v.forward.y};
    double x = 0, y = 0, far = 0;
    for (const kb::Vec2& p : poly) {
      x += p.x;
      y += p.y;
    }
    x /= n;
    y /= n;
    for (const kb::Vec2& p : poly) far = std::max(far, (p.x - x) * axis.x + (p.y - y) * axis.y);
    goals.push_back(floorSpot(x + axis.x * far * 0.5, y + axis.y * far * 0.5, box.yaw_rad));
  } else {
    return kb::fail("there is no place '" + place + "' in the room");
  }
  if (goals.empty()) return kb::fail("the room has no " + place);
  const bool side = place == "left" || place == "right" || place == "front" || place == "back";
  auto moved = putAt(state, kb, id, goals, place == "center" || side ? 2.0 : 1.0);
  if (!moved) return kb::fail("putting " + id + " in the " + place + ": " + moved.error().message);
  std::string msg = "moved " + id + " to the " +
                    (place == "center" ? "middle of the room"
                     : side            ? place + " of the room"
                                       : place);
  if (*moved > 0) msg += fmt(" (%.2f m from the spot itself, which is taken)", *moved);
  step.messages.push_back(msg);
  return kb::ok();
}

kb::Status moveToSurfaceCentre(EditState& state, const kb::KnowledgeBase& kb, const std::string& id,
                               const std::string& parent, EditStep& step) {
  auto g = sceneGeometry(state.scene, &kb);
  if (!g) return g.error();
  const int p = g->indexOf(parent);
  const SceneObject* o = state.scene.find(id);
  if (p < 0 || !o) return kb::fail("there is no " + parent + " to put it on");
  const BoxObject& b = g->objects[p];
  const kb::Vec3 c = b.box.bottom_centre;
  // The highest exterior surface over the parent's centre, else its top.
  double z = b.box.top();
  int surface = -1;
  for (size_t s = 0; s < b.surfaces.size(); ++s) {
    const SupportLevel& level = b.surfaces[s];
    if (level.interior || level.polygon.size() < 3 || !kb::contains(level.polygon, {c.x, c.y}))
      continue;
    if (surface < 0 || level.z_m > z) {
      z = level.z_m;
      surface = static_cast<int>(s);
    }
  }
  Spot goal{kb::OrientedBox{{c.x, c.y, z}, o->yaw_rad, o->size_m}, parent, surface};
  auto moved = putAt(state, kb, id, {goal}, 0.4);
  if (!moved)
    return kb::fail("putting " + id + " in the middle of " + parent + ": " + moved.error().message);
  std::string msg = "put " + id + " in the middle of " + parent;
  if (*moved > 0) msg += fmt(" (%.2f m off the centre, which is taken)", *moved);
  step.messages.push_back(msg);
  return kb::ok();
}

}  // namespace generate::edit_detail
