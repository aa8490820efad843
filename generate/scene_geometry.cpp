// SceneGeometry from a Scene, and polygon triangulation. Models are read from the KB once per distinct
// id; surface outlines are scaled per axis in the model frame before being rotated into the
// world, because size_m may stretch a model unevenly.
#include "generate/scene_geometry.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

namespace generate {

int SceneGeometry::indexOf(const std::string& id) const {
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

bool SceneGeometry::supportedBy(int index, int ancestor) const {
  int at = index;
  for (size_t steps = 0; at >= 0 && steps <= objects.size(); ++steps) {
    at = objects[static_cast<size_t>(at)].parent_index;
    if (at == ancestor) return at >= 0;
  }
  return false;
}

kb::Vec2 frontDirection(const kb::OrientedBox& box) {
  return {std::sin(box.yaw_rad), -std::cos(box.yaw_rad)};
}

kb::Vec3 boxCentre(const kb::OrientedBox& box) {
  return box.bottom_centre + kb::Vec3{0, 0, box.size.z / 2};
}

kb::Result<SceneGeometry> sceneGeometry(const Scene& scene, const kb::KnowledgeBase* kb) {
  SceneGeometry g;
  g.room = scene.room.polygon;
  g.room_height_m = scene.room.height_m;
  g.camera = scene.camera.value_or(Camera{});
  std::map<std::string, std::optional<kb::ModelRecord>> models;
  for (const SceneObject& o : scene.objects) {
    BoxObject b;
    b.id = o.id;
    b.category = o.category;
    b.model_id = o.model_id;
    b.model_category = o.category;
    b.stand_in = o.model_id.empty() || kb != nullptr;  // settled below once the record is read
    b.box = o.box();
    b.has_front = o.has_front;
    b.support_parent = o.support_parent;
    b.support_surface = o.support_surface;

    // Surfaces from the model, scaled to the instance.
    if (kb != nullptr && !o.model_id.empty()) {
      auto it = models.find(o.model_id);
      if (it == models.end()) {
        kb::Result<std::optional<kb::ModelRecord>> record = kb->model(o.model_id);
        if (!record) return record.error();
        it = models.emplace(o.model_id, std::move(*record)).first;
      }
      if (it->second) {
        const kb::ModelRecord& m = *it->second;
        b.model_category = m.category;
        b.stand_in = m.source == kb::ModelSource::Procedural;
        const double sx = m.size_m.x > 0 ? o.size_m.x / m.size_m.x : 1;
        const double sy = m.size_m.y > 0 ? o.size_m.y / m.size_m.y : 1;
        const double sz = m.size_m.z > 0 ? o.size_m.z / m.size_m.z : 1;
        const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
        for (const kb::SupportSurface& surface : m.surfaces) {
          SupportLevel level;
          level.z_m = o.position_m.z + surface.height_m * sz;
          level.interior = surface.interior;
          for (const kb::Vec2& p : surface.polygon) {
            const double x = p.x * sx, y = p.y * sy;
            level.polygon.push_back(
                {o.position_m.x + c * x - s * y, o.position_m.y + s * x + c * y});
          }
          b.surfaces.push_back(std::move(level));
        }
      }
    }
    g.objects.push_back(std::move(b));
  }
  for (BoxObject& b : g.objects) b.parent_index = g.indexOf(b.support_parent);
  return g;
}

std::vector<int> triangulatePolygon(const kb::Polygon2& polygon) {
  std::vector<int> out;
  std::vector<int> ring;
  for (int i = 0; i < static_cast<int>(polygon.size()); ++i) ring.push_back(i);
  auto cross = [&](int a, int b, int c) {
    const kb::Vec2 p = polygon[static_cast<size_t>(a)], q = polygon[static_cast<size_t>(b)],
                   r = polygon[static_cast<size_t>(c)];
    return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
  };
  size_t guard = 0;
  while (ring.size() > 3 && guard++ < 10000) {
    bool clipped = false;
    const size_t n = ring.size();
    for (size_t i = 0; i < n; ++i) {
      const int a = ring[(i + n - 1) % n], b = ring[i], c = ring[(i + 1) % n];
      if (cross(a, b, c) <= 1e-12) continue;  // reflex or flat
      bool empty = true;
      for (const int v : ring) {
        if (v == a || v == b || v == c) continue;
        if (cross(a, b, v) >= 0 && cross(b, c, v) >= 0 && cross(c, a, v) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.insert(out.end(), {a, b, c});
      ring.erase(ring.begin() + static_cast<long>(i));
      clipped = true;
      break;
    }
    if (!clipped) break;  // degenerate: stop rather than loop
  }
  if (ring.size() == 3 && cross(ring[0], ring[1], ring[2]) > 0) {
    out.insert(out.end(), {ring[0], ring[1], ring[2]});
  }
  return out;
}

}  // namespace generate
