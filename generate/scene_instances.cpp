// Scene objects, floor and walls as RayInstances. Stand-in boxes of one category share one
// mesh (and so one Embree bottom level) through a small process-wide table.
#include "generate/scene_instances.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>

#include "generate/scene_geometry.h"

namespace generate {

namespace {

std::shared_ptr<const kb::Mesh> standInBox(const std::string& category) {
  static std::mutex mutex;
  static std::map<std::string, std::shared_ptr<const kb::Mesh>> boxes;
  std::lock_guard<std::mutex> lock(mutex);
  auto& box = boxes[category];
  if (!box) box = std::make_shared<const kb::Mesh>(unitBoxMesh(categoryColour(category)));
  return box;
}

// A copy of a model's mesh whose opaque materials take the tint colour, each keeping its
// brightness relative to the others (light panels stay lighter than dark legs); textures are
// dropped so that the tint shows. Transparent materials (glass) are left as they are.
std::shared_ptr<const kb::Mesh> tintedMesh(const kb::Mesh& mesh, const std::array<double, 3>& rgb) {
  auto luminance = [](const std::array<float, 3>& c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; };
  double mean = 0;
  int opaque = 0;
  for (const kb::Material& m : mesh.materials) {
    if (m.opacity < 0.5) continue;
    mean += luminance(m.flatColour());
    ++opaque;
  }
  mean = opaque > 0 && mean > 0 ? mean / opaque : 1;
  auto copy = std::make_shared<kb::Mesh>(mesh);
  for (kb::Material& m : copy->materials) {
    if (m.opacity < 0.5) continue;
    const double relative = std::clamp(luminance(m.flatColour()) / mean, 0.6, 1.3);
    // The tint is sRGB (as the colour vocabulary); glTF base colours are linear.
    for (int c = 0; c < 3; ++c) {
      const double srgb = std::clamp(rgb[c] * relative, 0.0, 1.0);
      m.base_colour[c] = static_cast<float>(srgb <= 0.04045 ? srgb / 12.92 : std::pow((srgb + 0.055) / 1.055, 2.4));
    }
    m.has_texture_mean = false;
    m.texture_mean = {1, 1, 1};
    m.texture_bytes.clear();
    m.texture_mime.clear();
    m.decoded.reset();
  }
  return copy;
}

kb::Material plainMaterial(const char* name, std::array<float, 3> colour) {
  kb::Material m;
  m.name = name;
  m.base_colour = colour;
  return m;
}

}  // namespace

kb::Mesh floorMesh(const kb::Polygon2& polygon, std::array<float, 3> colour) {
  kb::Mesh m;
  for (const kb::Vec2& p : polygon) {
    m.positions.insert(m.positions.end(), {static_cast<float>(p.x), static_cast<float>(p.y), 0.0f});
    m.normals.insert(m.normals.end(), {0.0f, 0.0f, 1.0f});
  }
  for (const int i : triangulatePolygon(polygon)) m.indices.push_back(static_cast<uint32_t>(i));
  m.triangle_material.assign(m.triangleCount(), 0);
  m.materials.push_back(plainMaterial("floor", colour));
  return m;
}

kb::Mesh wallMesh(const kb::Polygon2& polygon, int edge, double height_m,
                   std::array<float, 3> colour) {
  kb::Mesh m;
  const kb::Vec2 p = polygon[static_cast<size_t>(edge)];
  const kb::Vec2 q = polygon[(static_cast<size_t>(edge) + 1) % polygon.size()];
  const double length = std::hypot(q.x - p.x, q.y - p.y);
  // Inward normal of a counter-clockwise polygon: left of the edge.
  const float nx = length > 0 ? static_cast<float>(-(q.y - p.y) / length) : 0;
  const float ny = length > 0 ? static_cast<float>((q.x - p.x) / length) : 0;
  const double corners[4][3] = {
      {p.x, p.y, 0}, {q.x, q.y, 0}, {q.x, q.y, height_m}, {p.x, p.y, height_m}};
  for (const auto& c : corners) {
    m.positions.insert(m.positions.end(), {static_cast<float>(c[0]), static_cast<float>(c[1]),
                                           static_cast<float>(c[2])});
    m.normals.insert(m.normals.end(), {nx, ny, 0.0f});
  }
  // Wound so that the winding normal points into the room: (q - p) x up is the edge's right,
  // which is outside a counter-clockwise polygon, so the triangles go p, top of q, q.
  m.indices = {0, 2, 1, 0, 3, 2};
  m.triangle_material = {0, 0};
  m.materials.push_back(plainMaterial("wall", colour));
  return m;
}

SceneInstances sceneInstances(const Scene& scene, const kb::KnowledgeBase* kb,
                              ModelMeshCache& cache, const InstanceOptions& options) {
  SceneInstances out;
  auto add = [&](kb::RayInstance instance, int object, int wall) {
    out.instances.push_back(std::move(instance));
    out.object_of_instance.push_back(object);
    out.wall_of_instance.push_back(wall);
  };

  // Objects; tinted meshes are made once per model and tint.
  std::map<std::pair<const kb::Mesh*, std::array<double, 3>>, std::shared_ptr<const kb::Mesh>> tinted;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    std::shared_ptr<const kb::Mesh> mesh;
    if (!o.model_id.empty() && kb != nullptr) {
      kb::Result<std::shared_ptr<const kb::Mesh>> loaded =
          options.collision_meshes ? cache.collisionMesh(*kb, o.model_id)
                                   : cache.get(*kb, o.model_id);
      if (loaded) {
        mesh = *loaded;
      } else {
        out.warnings.push_back(o.id + ": drawn as a box (" + loaded.error().message + ")");
      }
    }
    if (!mesh) mesh = standInBox(o.category);
    if (!options.collision_meshes && (!o.tint_colour.empty() || !o.tint_material.empty())) {
      auto& t = tinted[{mesh.get(), o.tint_rgb}];
      if (!t) t = tintedMesh(*mesh, o.tint_rgb);
      mesh = t;
    }
    const kb::Box3 bounds = mesh->bounds();
    const kb::Vec3 size = bounds.size();
    kb::RayInstance instance;
    instance.mesh = mesh;
    instance.position = o.position_m;
    instance.yaw_rad = o.yaw_rad;
    instance.scale = {size.x > 1e-9 ? o.size_m.x / size.x : 1,
                      size.y > 1e-9 ? o.size_m.y / size.y : 1,
                      size.z > 1e-9 ? o.size_m.z / size.z : 1};
    const kb::Vec3 c = bounds.centre();
    instance.mesh_origin = {c.x, c.y, bounds.min.z};
    add(std::move(instance), static_cast<int>(i), -1);
  }

  // Floor and walls.
  const kb::Polygon2& polygon = scene.room.polygon;
  if (polygon.size() >= 3) {
    if (options.floor) {
      kb::RayInstance floor;
      floor.mesh = std::make_shared<const kb::Mesh>(floorMesh(polygon, kFloorColour));
      out.floor_instance = static_cast<int>(out.instances.size());
      add(std::move(floor), -1, -1);
    }
    if (options.walls) {
      for (size_t e = 0; e < polygon.size(); ++e) {
        const kb::Vec2 p = polygon[e], q = polygon[(e + 1) % polygon.size()];
        if (options.cull_walls_facing) {
          const kb::Vec3 c = *options.cull_walls_facing;
          // Outward normal (right of the edge); cull when the point is outside this wall.
          const double ox = q.y - p.y, oy = -(q.x - p.x);
          if ((c.x - p.x) * ox + (c.y - p.y) * oy > 0) continue;
        }
        kb::RayInstance wall;
        wall.mesh = std::make_shared<const kb::Mesh>(
            wallMesh(polygon, static_cast<int>(e), scene.room.height_m, kWallColour));
        add(std::move(wall), -1, static_cast<int>(e));
      }
    }
  }
  return out;
}

}  // namespace generate
