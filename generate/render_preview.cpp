// The preview renderer. Phases: place the meshes (scene_instances), build the Embree scene,
// cast one row of primary rays at a time on each worker thread, shade each hit, encode PNG with
// stb_image_write (Debian's libstb carries the implementation).
//
// Shading is in linear RGB, then sRGB-encoded: albedo * (ambient + diffuse * N.L * shadow),
// with N the winding normal turned towards the viewer (catalog windings are not consistent).
// The light comes from above, behind and left of the camera so that the faces one sees are lit.
#include "generate/render_preview.h"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <thread>

#include "generate/atomic_file.h"
#include "generate/raycast_embree.h"
#include "generate/scene_instances.h"

namespace generate {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kAmbient = 0.38, kDiffuse = 0.70, kShadowKeep = 0.35;

kb::Vec3 normalised(kb::Vec3 v) {
  const double l = kb::length(v);
  return l > 0 ? v * (1 / l) : v;
}

unsigned char toSrgb(double linear) {
  linear = std::clamp(linear, 0.0, 1.0);
  const double s = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1 / 2.4) - 0.055;
  return static_cast<unsigned char>(std::lround(s * 255));
}

struct Frame {
  kb::Vec3 origin, forward, right, up;
  double half_w = 0, half_h = 0;
};

void appendPng(void* context, void* data, int size) {
  auto* out = static_cast<std::string*>(context);
  out->append(static_cast<const char*>(data), static_cast<size_t>(size));
}

}  // namespace

kb::Result<std::vector<unsigned char>> renderToRgb(const Scene& scene, const kb::KnowledgeBase* kb,
                                                   const Camera& camera, int width, int height,
                                                   const RenderOptions& options) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192) {
    return kb::fail("image size " + std::to_string(width) + " x " + std::to_string(height) +
                    " is outside 1..8192");
  }
  // Camera frame.
  Frame f;
  f.origin = camera.position;
  f.forward = normalised(camera.target - camera.position);
  if (kb::length(camera.target - camera.position) < 1e-9)
    return kb::fail("camera target equals its position");
  f.right = kb::cross(f.forward, camera.up);
  if (kb::length(f.right) < 1e-9) return kb::fail("camera up is along the viewing direction");
  f.right = normalised(f.right);
  f.up = kb::cross(f.right, f.forward);
  const double fov = std::clamp(camera.fov_deg, 1.0, 179.0) * kPi / 180;
  f.half_h = std::tan(fov / 2);
  f.half_w = f.half_h * width / height;

  // Geometry.
  InstanceOptions instance_options;
  if (options.cull_walls) instance_options.cull_walls_facing = camera.position;
  ModelMeshCache& cache = options.cache != nullptr ? *options.cache : sharedModelMeshCache();
  SceneInstances placed = sceneInstances(scene, kb, cache, instance_options);
  if (options.warnings != nullptr) {
    options.warnings->insert(options.warnings->end(), placed.warnings.begin(),
                             placed.warnings.end());
  }
  kb::Result<SceneRayCaster> caster = SceneRayCaster::build(placed.instances);
  if (!caster) return caster.error();

  // Per-instance triangle colours are looked up through the mesh's materials.
  const kb::Vec3 light =
      normalised(f.up * 1.0 + kb::Vec3{0, 0, 1.2} - f.forward * 0.6 - f.right * 0.5);
  double max_distance = 100;
  for (const kb::Vec2& p : scene.room.polygon) {
    max_distance =
        std::max(max_distance, 4 * std::hypot(p.x - camera.position.x, p.y - camera.position.y));
  }

  std::vector<unsigned char> rgb(static_cast<size_t>(width) * static_cast<size_t>(height) * 3);
  auto renderRows = [&](int first_row, int step) {
    std::vector<float> dirs(static_cast<size_t>(width) * 3);
    std::vector<SceneRayHit> hits;
    for (int y = first_row; y < height; y += step) {
      const double v = (1 - 2 * (y + 0.5) / height) * f.half_h;
      for (int x = 0; x < width; ++x) {
        const double u = (2 * (x + 0.5) / width - 1) * f.half_w;
        const kb::Vec3 d = f.forward + f.right * u + f.up * v;
        dirs[3 * static_cast<size_t>(x)] = static_cast<float>(d.x);
        dirs[3 * static_cast<size_t>(x) + 1] = static_cast<float>(d.y);
        dirs[3 * static_cast<size_t>(x) + 2] = static_cast<float>(d.z);
      }
      caster->firstHits(f.origin, dirs, max_distance, hits);
      for (int x = 0; x < width; ++x) {
        const SceneRayHit& hit = hits[static_cast<size_t>(x)];
        const kb::Vec3 d =
            normalised({dirs[3 * static_cast<size_t>(x)], dirs[3 * static_cast<size_t>(x) + 1],
                        dirs[3 * static_cast<size_t>(x) + 2]});
        double colour[3];
        if (hit.instance < 0) {
          // Background: a pale vertical gradient.
          const double t = std::clamp(0.5 + 0.5 * d.z, 0.0, 1.0);
          colour[0] = 0.55 + 0.25 * t, colour[1] = 0.58 + 0.25 * t, colour[2] = 0.62 + 0.28 * t;
        } else {
          const RayInstance& inst = placed.instances[static_cast<size_t>(hit.instance)];
          const ModelMesh& mesh = *inst.mesh;
          const uint32_t material = hit.triangle < mesh.triangle_material.size()
                                        ? mesh.triangle_material[hit.triangle]
                                        : 0;
          const std::array<float, 3> albedo = material < mesh.materials.size()
                                                  ? mesh.materials[material].flatColour()
                                                  : std::array<float, 3>{0.7f, 0.7f, 0.7f};
          kb::Vec3 n = hit.normal;
          if (kb::dot(n, d) > 0) n = n * -1.0;  // face the viewer
          double lambert = std::max(0.0, kb::dot(n, light));
          if (options.shadows && lambert > 0) {
            const kb::Vec3 p = f.origin + d * hit.distance_m + n * 1e-3;
            if (caster->firstHit(p, light, max_distance)) lambert *= kShadowKeep;
          }
          const double shade = kAmbient + kDiffuse * lambert;
          for (size_t c = 0; c < 3; ++c) colour[c] = albedo[c] * shade;
        }
        unsigned char* out = &rgb[3 * (static_cast<size_t>(y) * static_cast<size_t>(width) +
                                       static_cast<size_t>(x))];
        for (int c = 0; c < 3; ++c) out[c] = toSrgb(colour[c]);
      }
    }
  };

  // Rows interleaved over the threads.
  const int threads = std::clamp(options.threads, 1, 64);
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) workers.emplace_back(renderRows, t, threads);
  renderRows(0, threads);
  for (std::thread& w : workers) w.join();
  return rgb;
}

kb::Result<std::string> encodePng(const std::vector<unsigned char>& rgb, int width, int height) {
  if (width < 1 || height < 1 ||
      rgb.size() != static_cast<size_t>(width) * static_cast<size_t>(height) * 3) {
    return kb::fail("PNG encoding: the pixel buffer does not match " + std::to_string(width) +
                    " x " + std::to_string(height));
  }
  std::string png;
  if (stbi_write_png_to_func(appendPng, &png, width, height, 3, rgb.data(), width * 3) == 0) {
    return kb::fail("PNG encoding failed");
  }
  return png;
}

kb::Status renderPreview(const Scene& scene, const kb::KnowledgeBase& kb, const Camera& camera,
                         int width, int height, const std::string& png_path,
                         const RenderOptions& options) {
  kb::Result<std::vector<unsigned char>> rgb =
      renderToRgb(scene, &kb, camera, width, height, options);
  if (!rgb) return rgb.error();
  kb::Result<std::string> png = encodePng(*rgb, width, height);
  if (!png) return png.error();
  return writeFileAtomically(png_path, *png);
}

}  // namespace generate
