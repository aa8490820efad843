// The plausibility rates: one pass per figure over the instances, each in its own function.
// Meshes come from the same placed instances the renderer draws (sceneInstances), so what is
// judged is what a viewer of the GLB sees, except that heavy models are judged by their
// decimated collision meshes (within 5 mm of the full surface, the same bounds); prior-based
// figures read the KB's priors once.
#include "generate/plausibility.h"

#include "generate/english.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>

#include "generate/box_tests.h"
#include "generate/mesh_collision.h"
#include "generate/relations.h"
#include "generate/scene_instances.h"
#include "generate/walkable.h"
#include "kb/priors.h"

namespace generate {

namespace {

using Tol = PlausibilityTolerances;

std::string metres(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", v);
  return buf;
}

std::string percent(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100 * v);
  return buf;
}

/// The placed meshes, one per geometry object (boxes when there is no scene or KB).
std::vector<kb::RayInstance> placedMeshes(const SceneGeometry& g, const PlausibilityContext& ctx) {
  std::vector<kb::RayInstance> out(g.objects.size());
  if (ctx.scene != nullptr && ctx.kb != nullptr && ctx.scene->objects.size() == g.objects.size()) {
    InstanceOptions options;
    options.floor = options.walls = false;
    options.collision_meshes = true;  // decimated meshes of heavy models, same bounds
    ModelMeshCache& cache = ctx.meshes != nullptr ? *ctx.meshes : sharedModelMeshCache();
    SceneInstances si = sceneInstances(*ctx.scene, ctx.kb, cache, options);
    for (size_t k = 0; k < si.instances.size(); ++k) {
      const int o = si.object_of_instance[k];
      if (o >= 0) out[static_cast<size_t>(o)] = si.instances[k];
    }
    return out;
  }
  static const auto box = std::make_shared<const kb::Mesh>(unitBoxMesh({0.5f, 0.5f, 0.5f}));
  for (size_t i = 0; i < g.objects.size(); ++i) {
    const kb::OrientedBox& b = g.objects[i].box;
    kb::RayInstance& r = out[i];
    r.mesh = box;
    r.position = b.bottom_centre;
    r.yaw_rad = b.yaw_rad;
    r.scale = b.size;
    r.mesh_origin = {0, 0, 0};
  }
  return out;
}

/// The contact layer of a child resting on its direct parent: around the parent's surface
/// nearest the child's bottom (or the child's bottom itself).
IgnoredLayer contactLayer(const BoxObject& child, const BoxObject& parent) {
  double z = child.box.bottom();
  double best = 1e300;
  for (const SupportLevel& s : parent.surfaces) {
    if (std::abs(s.z_m - child.box.bottom()) < best) best = std::abs(s.z_m - child.box.bottom()), z = s.z_m;
  }
  if (std::abs(parent.box.top() - child.box.bottom()) < best) z = parent.box.top();
  return {z - Tol::kContactLayer, z + Tol::kContactLayer};
}

void collisions(const SceneGeometry& g, const PlausibilityContext& ctx, Plausibility& p) {
  const size_t n = g.objects.size();
  const std::vector<kb::RayInstance> meshes = placedMeshes(g, ctx);
  std::optional<MeshCollider> collider;
  std::optional<PosedMeshCollider> posed;
  std::vector<size_t> shape(n);
  if (ctx.posed_meshes) {
    posed.emplace();
    for (size_t i = 0; i < n; ++i) shape[i] = posed->addShape(meshes[i]);
  } else {
    collider.emplace(meshes);
  }
  // With posed meshes, a pair they find free is free; one they find touching is measured again
  // by MeshCollider, whose answer stands (their cached cells can misjudge an open mesh, a rug).
  auto depthOf = [&](size_t i, size_t j, std::optional<IgnoredLayer> layer) {
    if (posed) {
      const MeshPose pi{meshes[i].position, meshes[i].yaw_rad}, pj{meshes[j].position, meshes[j].yaw_rad};
      if (!posed->penetrates(shape[i], pi, shape[j], pj, Tol::kPenetration, layer)) return 0.0;
      if (!collider) collider.emplace(meshes);
    }
    return collider->penetration(i, j, layer);
  };
  std::vector<char> colliding(n, 0), overlapping(n, 0);
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      const BoxObject &a = g.objects[i], &b = g.objects[j];
      if (ctx.collide_only_with && !ctx.collide_only_with->count(a.id) && !ctx.collide_only_with->count(b.id)) continue;
      const bool a_on_b = a.parent_index == static_cast<int>(j);
      const bool b_on_a = b.parent_index == static_cast<int>(i);
      if (!a_on_b && !b_on_a && boxesCollide(a.box, b.box)) overlapping[i] = overlapping[j] = 1;
      std::optional<IgnoredLayer> layer;
      if (a_on_b) layer = contactLayer(a, b);
      if (b_on_a) layer = contactLayer(b, a);
      const double depth = depthOf(i, j, layer);
      if (depth <= Tol::kPenetration) continue;
      colliding[i] = colliding[j] = 1;
      p.penetrations.push_back({a.id, b.id, depth});
      p.findings.push_back(a.id + " penetrates " + b.id + " by " + metres(depth));
    }
  }
  p.collision.total = p.box_overlap.total = static_cast<int>(n);
  for (size_t i = 0; i < n; ++i) {
    if (colliding[i]) ++p.collision.met, p.colliding_ids.push_back(g.objects[i].id);
    if (overlapping[i]) ++p.box_overlap.met;
  }
}

bool supportedBySomething(const SceneGeometry& g, size_t i) {
  const BoxObject& a = g.objects[i];
  const double bottom = a.box.bottom();
  if (std::abs(bottom) <= Tol::kSupportGap) return true;  // floor
  if (a.support_parent == "wall" && againstWallIndex(a.box, a.has_front, g.room) >= 0) return true;
  if (a.support_parent == "ceiling" && std::abs(a.box.top() - g.room_height_m) <= Tol::kSupportGap) {
    return true;
  }
  const kb::Vec2 centre{a.box.bottom_centre.x, a.box.bottom_centre.y};
  for (size_t j = 0; j < g.objects.size(); ++j) {
    if (j == i) continue;
    const BoxObject& b = g.objects[j];
    if (!b.box.footprintContains(centre)) continue;
    if (std::abs(bottom - b.box.top()) <= Tol::kSupportGap) return true;
    for (const SupportLevel& s : b.surfaces) {
      if (std::abs(bottom - s.z_m) <= Tol::kSupportGap) return true;
    }
  }
  return false;
}

bool leavesRoom(const SceneGeometry& g, const BoxObject& a) {
  if (a.box.bottom() < -Tol::kRoomSlack || a.box.top() > g.room_height_m + Tol::kRoomSlack) {
    return true;
  }
  if (g.room.size() < 3) return false;
  for (const kb::Vec2& corner : a.box.footprint()) {
    if (!kb::contains(g.room, corner) && kb::boundaryDistance(g.room, corner) > Tol::kRoomSlack) {
      return true;
    }
  }
  return false;
}

/// The outline an instance should stay within, or nullopt when it has none (wall, ceiling).
std::optional<kb::Polygon2> supportOutline(const SceneGeometry& g, const BoxObject& a) {
  if (a.support_parent == "floor") {
    if (g.room.size() < 3) return std::nullopt;
    return g.room;
  }
  if (a.parent_index < 0) return std::nullopt;
  const BoxObject& p = g.objects[static_cast<size_t>(a.parent_index)];
  if (a.support_surface >= 0 && a.support_surface < static_cast<int>(p.surfaces.size()) &&
      p.surfaces[static_cast<size_t>(a.support_surface)].polygon.size() >= 3) {
    return p.surfaces[static_cast<size_t>(a.support_surface)].polygon;
  }
  for (const SupportLevel& s : p.surfaces) {
    if (std::abs(s.z_m - a.box.bottom()) <= RelationTolerances::kRest && s.polygon.size() >= 3) {
      return s.polygon;
    }
  }
  const auto corners = p.box.footprint();
  return kb::Polygon2(corners.begin(), corners.end());
}

void support(const SceneGeometry& g, Plausibility& p) {
  const size_t n = g.objects.size();
  p.unsupported.total = p.out_of_room.total = static_cast<int>(n);
  for (size_t i = 0; i < n; ++i) {
    const BoxObject& a = g.objects[i];
    const bool supported = supportedBySomething(g, i);
    if (!supported) {
      ++p.unsupported.met;
      p.unsupported_ids.push_back(a.id);
      p.findings.push_back(a.id + " floats: its bottom at " + metres(a.box.bottom()) +
                           " rests on nothing");
    }
    if (leavesRoom(g, a)) {
      ++p.out_of_room.met;
      p.out_of_room_ids.push_back(a.id);
      p.findings.push_back(a.id + " leaves the room");
    }
    if (!supported) continue;
    std::optional<kb::Polygon2> outline = supportOutline(g, a);
    if (!outline) continue;
    ++p.overhang.total;
    const double outside = footprintShareOutside(a.box, *outline);
    if (outside > Tol::kOverhangShare) {
      ++p.overhang.met;
      p.overhanging_ids.push_back(a.id);
      p.findings.push_back(a.id + " overhangs its support by " + percent(outside) + " of its footprint");
    }
  }
}

/// Probability of `name` in a prior answer, counting items related to it in the taxonomy.
double probabilityOf(const kb::PriorAnswer& answer, const std::string& name, const kb::Taxonomy& t) {
  double sum = 0;
  for (const kb::WeightedItem& item : answer.items) {
    const bool related = item.name == name ||
                         (t.contains(item.name) && t.contains(name) &&
                          (t.isA(name, item.name) || t.isA(item.name, name)));
    if (related) sum += item.probability;
  }
  return std::min(sum, 1.0);
}

bool asked(const PlausibilityContext& ctx, const kb::Taxonomy& t, const BoxObject& child,
           const BoxObject& parent) {
  auto match = [&](const std::string& x, const std::string& y) {
    return x == y || (t.contains(x) && t.contains(y) && (t.isA(x, y) || t.isA(y, x)));
  };
  for (const auto& [c, q] : ctx.asked_supports) {
    if ((match(child.category, c) || match(child.model_category, c)) &&
        (match(parent.category, q) || match(parent.model_category, q))) {
      return true;
    }
  }
  return false;
}

void priorFigures(const SceneGeometry& g, const PlausibilityContext& ctx, Plausibility& p) {
  if (ctx.kb == nullptr) return;
  kb::Result<const kb::Priors*> loaded = ctx.kb->priors();
  if (!loaded || *loaded == nullptr || (*loaded)->empty()) {
    p.findings.push_back("the KB has no priors: wall misuse, odd support and size outliers not judged");
    return;
  }
  const kb::Priors& priors = **loaded;
  const kb::Taxonomy& t = ctx.kb->taxonomy();
  p.wall_misuse.total = static_cast<int>(g.objects.size());
  for (const BoxObject& a : g.objects) {
    const std::string& cat = a.model_category;
    // Walls: only what the KB sees hung by its back; floor things stay on the floor.
    if (a.support_parent == "wall") {
      const double back = probabilityOf(priors.attachmentSides(cat), "back", t);
      if (back < Tol::kWallBackShare) {
        ++p.wall_misuse.met;
        p.findings.push_back(a.id + " hangs on a wall, but the KB sees " + cat + " attached by its back in " +
                             percent(back) + " of observations");
        continue;
      }
    }
    if ((a.support_parent == "wall" || a.support_parent == "floor") && a.box.bottom() > Tol::kSupportGap) {
      const double floor = probabilityOf(priors.supportParents(cat), "floor", t);
      if (floor >= Tol::kFloorStanding) {
        ++p.wall_misuse.met;
        p.findings.push_back(a.id + " (" + cat + ", floor-standing) is " + metres(a.box.bottom()) +
                             " above the floor");
      }
    }
  }
  // Odd supports: a parent the support prior gives the child under 1%.
  for (const BoxObject& a : g.objects) {
    if (a.parent_index < 0) continue;
    const BoxObject& parent = g.objects[static_cast<size_t>(a.parent_index)];
    ++p.odd_support.total;
    const double prob = probabilityOf(priors.supportParents(a.model_category), parent.model_category, t);
    if (prob < Tol::kOddSupport && !asked(ctx, t, a, parent)) {
      ++p.odd_support.met;
      p.findings.push_back(a.id + " stands on " + parent.id + ": the KB gives " + withIndefiniteArticle(a.model_category) +
                           " on " + withIndefiniteArticle(parent.model_category) + " " + percent(prob));
    }
  }
  // Size outliers against the corpus size prior of the model's category.
  for (const BoxObject& a : g.objects) {
    std::optional<kb::SizePrior> size = priors.size(a.model_category);
    if (!size || size->n == 0 || size->p90 <= 0) continue;
    ++p.size_outlier.total;
    const double largest = std::max({a.box.size.x, a.box.size.y, a.box.size.z});
    if (largest < 0.5 * size->p10 || largest > 2 * size->p90) {
      ++p.size_outlier.met;
      p.findings.push_back(a.id + " is " + metres(largest) + " at its largest, outside " +
                           metres(0.5 * size->p10) + " .. " + metres(2 * size->p90) + " for " +
                           a.model_category);
    }
  }
}

void standIns(const SceneGeometry& g, Plausibility& p) {
  p.stand_in.total = static_cast<int>(g.objects.size());
  for (const BoxObject& a : g.objects) {
    if (!a.stand_in) continue;
    ++p.stand_in.met;
    p.findings.push_back(a.id + " is a stand-in, not a real model");
  }
}

FloorRole roleOf(const BoxObject& a, const kb::Taxonomy* t) {
  auto is = [&](const char* name) {
    const std::string& c = a.model_category;
    return c == name || (t != nullptr && t->contains(c) && t->contains(name) && t->isA(c, name));
  };
  if (is("door")) return FloorRole::Door;
  if (is("bed")) return FloorRole::Bed;
  if (is("nightstand")) return FloorRole::Nightstand;
  if (is("chair") || is("stool") || is("bench")) return FloorRole::Seat;
  if (is("desk")) return FloorRole::Desk;
  if (is("table") || is("counter")) return FloorRole::Table;
  for (const char* name : {"sofa", "dresser", "wardrobe", "cabinet", "bookcase", "refrigerator", "oven",
                           "dishwasher", "washing machine", "tv stand", "toilet", "sink", "bathtub"}) {
    if (is(name)) return FloorRole::UsedFromFront;
  }
  return FloorRole::Obstacle;
}

void walkable(const SceneGeometry& g, const PlausibilityContext& ctx, Plausibility& p) {
  std::vector<FloorRole> roles;
  const kb::Taxonomy* t = ctx.kb != nullptr ? &ctx.kb->taxonomy() : nullptr;
  for (const BoxObject& a : g.objects) roles.push_back(roleOf(a, t));
  const WalkableFloor floor = walkableFloor(g, roles);
  p.navigability = floor.navigability;
  if (!floor.door_reached) p.findings.push_back("no door opens onto the walkable floor");
  else if (floor.navigability < 0.95)
    p.findings.push_back("the walkable floor is cut into pieces: the largest holds " +
                         percent(floor.navigability) + " of it");
  for (const AccessFinding& f : floor.access) {
    ++p.accessibility.total;
    if (f.accessible) {
      ++p.accessibility.met;
    } else {
      p.findings.push_back(g.objects[static_cast<size_t>(f.object)].id + " cannot be reached: " +
                           percent(f.usable_share) + " of its access strip is free floor");
    }
  }
}

}  // namespace

Plausibility plausibility(const SceneGeometry& g, const PlausibilityContext& ctx) {
  Plausibility p;
  collisions(g, ctx, p);
  support(g, p);
  priorFigures(g, ctx, p);
  standIns(g, p);
  if (ctx.walkable) walkable(g, ctx, p);
  return p;
}

}  // namespace generate
