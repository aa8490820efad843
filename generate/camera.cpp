// The view function. Candidates are generated geometrically (LookAt ring, overview corners),
// scored through the VisibilityFn, and the best kept (first wins ties, so the order of the
// candidates is the tie-break). Screen shares use a pinhole projection of box corners with the
// camera's vertical field of view and the preview's 4:3 aspect.
#include "generate/camera.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "kb/raycast.h"
#include "generate/scene_geometry.h"
#include "generate/scene_instances.h"

namespace generate {

namespace {

using kb::kPi;

kb::Vec3 normalised(kb::Vec3 v) {
  const double l = kb::length(v);
  return l > 0 ? v * (1 / l) : v;
}

/// Pinhole projection of the camera.
struct Projector {
  kb::Vec3 origin, forward, right, up;
  double half_w = 1, half_h = 1;

  explicit Projector(const Camera& c) {
    origin = c.position;
    forward = normalised(c.target - c.position);
    right = kb::cross(forward, c.up);
    if (kb::length(right) < 1e-9) right = kb::cross(forward, kb::Vec3{0, 1, 0});
    right = normalised(right);
    up = kb::cross(right, forward);
    half_h = std::tan(std::clamp(c.fov_deg, 1.0, 179.0) * kPi / 360);
    half_w = half_h * kPreviewAspect;
  }
  /// Normalised device coordinates (x right, y up, inside the frame in [-1, 1]); false behind.
  bool ndc(kb::Vec3 p, double& x, double& y) const {
    const kb::Vec3 q = p - origin;
    const double z = kb::dot(q, forward);
    if (z <= 1e-3) return false;
    x = kb::dot(q, right) / (z * half_w);
    y = kb::dot(q, up) / (z * half_h);
    return true;
  }
};

std::array<kb::Vec3, 8> boxCorners(const kb::OrientedBox& b, double shrink = 1) {
  std::array<kb::Vec3, 8> out;
  const double c = std::cos(b.yaw_rad), s = std::sin(b.yaw_rad);
  int k = 0;
  for (const double sx : {-0.5, 0.5})
    for (const double sy : {-0.5, 0.5})
      for (const double sz : {0.0, 1.0}) {
        const double x = sx * b.size.x * shrink, y = sy * b.size.y * shrink;
        const double z = (0.5 + (sz - 0.5) * shrink) * b.size.z;
        out[static_cast<size_t>(k++)] = {b.bottom_centre.x + c * x - s * y,
                                         b.bottom_centre.y + s * x + c * y, b.bottom_centre.z + z};
      }
  return out;
}

std::array<double, 4> screenRect(const Projector& p, const kb::OrientedBox& box) {
  std::array<double, 4> r{1e9, 1e9, -1e9, -1e9};
  bool any = false;
  for (const kb::Vec3& corner : boxCorners(box)) {
    double x, y;
    if (!p.ndc(corner, x, y)) continue;
    any = true;
    const double u = (x + 1) / 2, v = (1 - y) / 2;
    r = {std::min(r[0], u), std::min(r[1], v), std::max(r[2], u), std::max(r[3], v)};
  }
  if (!any) return {1, 1, 0, 0};
  r = {std::clamp(r[0], 0.0, 1.0), std::clamp(r[1], 0.0, 1.0), std::clamp(r[2], 0.0, 1.0),
       std::clamp(r[3], 0.0, 1.0)};
  if (r[0] >= r[2] || r[1] >= r[3]) return {1, 1, 0, 0};
  return r;
}

std::vector<int> selectedIndices(const Scene& scene, const std::vector<std::string>& ids) {
  std::vector<int> out;
  for (const std::string& id : ids) {
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      if (scene.objects[i].id == id &&
          std::find(out.begin(), out.end(), static_cast<int>(i)) == out.end()) {
        out.push_back(static_cast<int>(i));
      }
    }
  }
  return out;
}

kb::Vec2 centroidOf(const kb::Polygon2& polygon) {
  kb::Vec2 c;
  for (const kb::Vec2& p : polygon) c.x += p.x, c.y += p.y;
  if (!polygon.empty()) c.x /= polygon.size(), c.y /= polygon.size();
  return c;
}

/// Moves p towards `towards` until it is inside the polygon shrunk by `inset` (or at `towards`).
kb::Vec2 keepInside(const kb::Polygon2& polygon, kb::Vec2 p, kb::Vec2 towards, double inset) {
  if (polygon.size() < 3) return p;
  for (int step = 0; step <= 20; ++step) {
    const double t = step / 20.0;
    const kb::Vec2 q{p.x + (towards.x - p.x) * t, p.y + (towards.y - p.y) * t};
    if (kb::contains(polygon, q) && kb::boundaryDistance(polygon, q) >= inset) return q;
  }
  return towards;
}

}  // namespace

double screenBonus(double share) { return std::clamp((share - 0.2) / 0.2, 0.0, 1.0); }

CameraScore cameraScore(const Scene& scene, const std::vector<std::string>& selected_ids,
                        const Camera& camera, const VisibilityFn& visibility) {
  CameraScore score;
  const std::vector<ObjectView> views = visibility(camera);
  const std::vector<int> selected = selectedIndices(scene, selected_ids);
  int visible = 0;
  for (const ObjectView& v : views) visible += v.visible ? 1 : 0;
  score.vis_all = views.empty() ? 0 : static_cast<double>(visible) / views.size();
  std::array<double, 4> rect{1e9, 1e9, -1e9, -1e9};
  for (const int i : selected) {
    if (static_cast<size_t>(i) >= views.size()) continue;
    const ObjectView& v = views[static_cast<size_t>(i)];
    if (!v.visible) continue;
    score.vis_sel += 1;
    if (v.screen_rect[0] < v.screen_rect[2]) {
      rect = {std::min(rect[0], v.screen_rect[0]), std::min(rect[1], v.screen_rect[1]),
              std::max(rect[2], v.screen_rect[2]), std::max(rect[3], v.screen_rect[3])};
    }
  }
  score.scr_sel = rect[0] < rect[2] ? (rect[2] - rect[0]) * (rect[3] - rect[1]) : 0;
  score.bonus = screenBonus(score.scr_sel);
  score.total = score.vis_sel + score.bonus + score.vis_all;
  return score;
}

Camera chooseCamera(const Scene& scene, const std::vector<std::string>& selected_ids,
                    const VisibilityFn& visibility) {
  const std::vector<int> selected = selectedIndices(scene, selected_ids);
  const kb::Polygon2& room = scene.room.polygon;
  const kb::Vec2 room_centre = centroidOf(room);
  std::vector<Camera> candidates;
  std::vector<std::string> scored_ids;

  if (!selected.empty()) {
    // LookAt: the selection's centroid, top and bounding sphere.
    kb::Vec3 centre;
    double top = 0;
    for (const int i : selected) {
      const kb::OrientedBox b = scene.objects[static_cast<size_t>(i)].box();
      centre = centre + boxCentre(b);
      top = std::max(top, b.top());
    }
    centre = centre * (1.0 / selected.size());
    double radius = 0.1;
    for (const int i : selected) {
      for (const kb::Vec3& c : boxCorners(scene.objects[static_cast<size_t>(i)].box())) {
        radius = std::max(radius, kb::length(c - centre));
      }
    }
    const double fov = 60;
    const double distance = std::max(0.6, radius / std::tan(fov * kPi / 360) / 0.6);
    const double height = top + 0.3;
    const SceneObject& first = scene.objects[static_cast<size_t>(selected.front())];
    const double start =
        first.has_front ? std::atan2(-std::cos(first.yaw_rad), std::sin(first.yaw_rad)) : -kPi / 2;
    for (int k = 0; k < 12; ++k) {
      const double a = start + k * kPi / 6;
      kb::Vec2 p{centre.x + distance * std::cos(a), centre.y + distance * std::sin(a)};
      p = keepInside(room, p, {centre.x, centre.y}, 0.1);
      // A position the room pushes too close (behind a wall object) is no view of it.
      if (std::hypot(p.x - centre.x, p.y - centre.y) < 0.6 * distance) continue;
      Camera c;
      c.position = {p.x, p.y, height};
      c.target = centre;
      c.fov_deg = fov;
      candidates.push_back(c);
    }
    if (candidates.empty()) {
      // The room is too small for the ring: look from the room's centre instead.
      Camera c;
      c.position = {room_centre.x, room_centre.y, height};
      if (std::hypot(room_centre.x - centre.x, room_centre.y - centre.y) < 0.05)
        c.position.x += 0.3;
      c.target = centre;
      c.fov_deg = fov;
      candidates.push_back(c);
    }
    scored_ids = selected_ids;
  } else {
    // Overview: from each corner, raised, pulled back until everything fits.
    std::vector<kb::Vec3> must_see;
    for (const kb::Vec2& p : room) must_see.push_back({p.x, p.y, 0});
    for (const SceneObject& o : scene.objects)
      for (const kb::Vec3& c : boxCorners(o.box())) must_see.push_back(c);
    const kb::Vec3 target{room_centre.x, room_centre.y, 0.3};
    const double height = scene.room.height_m + 0.6;
    for (const kb::Vec2& corner : room) {
      kb::Vec2 dir{corner.x - room_centre.x, corner.y - room_centre.y};
      const double l = std::hypot(dir.x, dir.y);
      if (l < 1e-6) continue;
      dir = {dir.x / l, dir.y / l};
      Camera c;
      c.target = target;
      c.fov_deg = 60;
      for (int step = 0; step < 60; ++step) {
        const double d = l * 0.9 + 0.25 * step;
        c.position = {room_centre.x + dir.x * d, room_centre.y + dir.y * d, height + 0.08 * step};
        const Projector p(c);
        bool fits = true;
        for (const kb::Vec3& q : must_see) {
          double x, y;
          if (!p.ndc(q, x, y) || std::abs(x) > 0.95 || std::abs(y) > 0.95) {
            fits = false;
            break;
          }
        }
        if (fits) break;
      }
      candidates.push_back(c);
    }
    for (const SceneObject& o : scene.objects) scored_ids.push_back(o.id);
    if (candidates.empty()) return Camera{};
  }

  // Keep the best f.
  size_t best = 0;
  double best_score = -1;
  for (size_t i = 0; i < candidates.size(); ++i) {
    const double f = cameraScore(scene, scored_ids, candidates[i], visibility).total;
    if (f > best_score + 1e-9) {
      best_score = f;
      best = i;
    }
  }
  return candidates[best];
}

kb::Result<VisibilityFn> rayVisibility(const Scene& scene, const kb::KnowledgeBase* kb,
                                       ModelMeshCache* cache) {
  struct State {
    SceneInstances placed;
    std::optional<kb::SceneRayCaster> caster;
    std::vector<kb::OrientedBox> boxes;
    std::vector<int> instance_of_object;
    kb::Polygon2 room;
  };
  auto state = std::make_shared<State>();
  state->placed = sceneInstances(scene, kb, cache != nullptr ? *cache : sharedModelMeshCache());
  kb::Result<kb::SceneRayCaster> caster = kb::SceneRayCaster::build(state->placed.instances);
  if (!caster) return caster.error();
  state->caster.emplace(std::move(*caster));
  state->room = scene.room.polygon;
  state->instance_of_object.assign(scene.objects.size(), -1);
  for (size_t i = 0; i < state->placed.object_of_instance.size(); ++i) {
    const int o = state->placed.object_of_instance[i];
    if (o >= 0) state->instance_of_object[static_cast<size_t>(o)] = static_cast<int>(i);
  }
  for (const SceneObject& o : scene.objects) state->boxes.push_back(o.box());

  return VisibilityFn([state](const Camera& camera) {
    const Projector projector(camera);
    // Walls the camera is outside of do not occlude.
    auto culled = [&](int instance) {
      const int e = state->placed.wall_of_instance[static_cast<size_t>(instance)];
      if (e < 0) return false;
      const kb::Polygon2& r = state->room;
      const kb::Vec2 p = r[static_cast<size_t>(e)], q = r[(static_cast<size_t>(e) + 1) % r.size()];
      return (camera.position.x - p.x) * (q.y - p.y) - (camera.position.y - p.y) * (q.x - p.x) > 0;
    };
    std::vector<ObjectView> views(state->boxes.size());
    for (size_t i = 0; i < state->boxes.size(); ++i) {
      const kb::OrientedBox& box = state->boxes[i];
      ObjectView& view = views[i];
      view.screen_rect = screenRect(projector, box);
      std::vector<kb::Vec3> points = {boxCentre(box)};
      for (const kb::Vec3& c : boxCorners(box, 0.7)) points.push_back(c);
      int seen = 0;
      for (const kb::Vec3& point : points) {
        double x, y;
        if (!projector.ndc(point, x, y) || std::abs(x) > 1 || std::abs(y) > 1) continue;
        kb::Vec3 origin = camera.position;
        const kb::Vec3 dir = normalised(point - origin);
        double remaining = kb::length(point - origin);
        bool visible = false;
        for (int hop = 0; hop < 8; ++hop) {
          std::optional<kb::SceneRayHit> hit = state->caster->firstHit(origin, dir, remaining + 1e-3);
          if (!hit) {
            visible = true;
            break;
          }
          if (hit->instance == state->instance_of_object[i]) {
            visible = true;
            break;
          }
          if (!culled(hit->instance)) break;
          origin = origin + dir * (hit->distance_m + 1e-3);
          remaining -= hit->distance_m + 1e-3;
          if (remaining <= 0) {
            visible = true;
            break;
          }
        }
        seen += visible ? 1 : 0;
      }
      view.visible_share = static_cast<double>(seen) / points.size();
      view.visible = seen > 0;
    }
    return views;
  });
}

}  // namespace generate
