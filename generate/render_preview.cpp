// The preview renderer. Phases: place the meshes (scene_instances), build the Embree scene,
// cast one row of primary rays at a time on each worker thread, shade each hit, encode PNG with
// stb_image_write (Debian's libstb carries the implementation).
//
// Shading is in linear RGB, then sRGB-encoded: albedo * (ambient + diffuse * N.L * shadow),
// with N the winding normal turned towards the viewer (catalog windings are not consistent)
// and the albedo as a glTF viewer takes it: the base colour (linear) times the base-colour
// texture (sRGB) at the hit's UV. Each pixel averages stratified sub-pixel samples (4 by
// default), each with its shadow ray to another point of a disc-shaped light (the
// pattern turned by a fixed angle per pixel, so a penumbra is fine noise, not stepped copies), so edges are
// smooth and shadows soft. The light comes from above, behind and left of the camera so that
// the faces one sees are lit.
#include "generate/render_preview.h"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <thread>

#include "generate/atomic_file.h"
#include "kb/raycast.h"
#include "generate/scene_instances.h"

namespace generate {

namespace {

using kb::kPi;
constexpr double kAmbient = 0.38, kDiffuse = 0.70, kShadowKeep = 0.35;
constexpr double kLightRadius = 0.12;  // of the light disc, per unit of distance: soft shadows

/// A fixed turn in [0, 1) per pixel (an integer hash), so that renders stay deterministic.
double pixelTurn(int x, int y) {
  uint32_t h = static_cast<uint32_t>(x) * 73856093u ^ static_cast<uint32_t>(y) * 19349663u;
  h ^= h >> 16, h *= 0x7feb352du, h ^= h >> 15, h *= 0x846ca68bu, h ^= h >> 16;
  return (h & 0xffffff) / static_cast<double>(0x1000000);
}

double srgbToLinear(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// The albedo (linear RGB) where a ray hits triangle t of an instance at world point p: the
// material's base colour times its texture at the point's UV (found from the barycentric
// coordinates of the point in the mesh frame), as a glTF viewer draws it; without a texture
// or UVs, the base colour times the texture's mean.
std::array<float, 3> surfaceColour(const kb::RayInstance& inst, uint32_t t, kb::Vec3 p) {
  const kb::Mesh& mesh = *inst.mesh;
  const uint32_t material = t < mesh.triangle_material.size() ? mesh.triangle_material[t] : 0;
  if (material >= mesh.materials.size()) return {0.7f, 0.7f, 0.7f};
  const kb::Material& m = mesh.materials[material];
  const size_t n = mesh.vertexCount();
  if (!m.decoded || mesh.uvs.size() != 2 * n || 3 * static_cast<size_t>(t) + 2 >= mesh.indices.size()) {
    std::array<float, 3> c = m.base_colour;
    if (m.has_texture_mean) {
      for (int k = 0; k < 3; ++k) c[k] = static_cast<float>(c[k] * srgbToLinear(m.texture_mean[k]));
    }
    return c;
  }
  // The point in the mesh frame: local = origin + S^-1 Rz(-yaw) (p - position).
  const double cy = std::cos(inst.yaw_rad), sy = std::sin(inst.yaw_rad);
  const kb::Vec3 w = p - inst.position;
  const kb::Vec3 r{cy * w.x + sy * w.y, -sy * w.x + cy * w.y, w.z};
  const kb::Vec3 local{inst.mesh_origin.x + r.x / inst.scale.x, inst.mesh_origin.y + r.y / inst.scale.y,
                       inst.mesh_origin.z + r.z / inst.scale.z};
  const uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
  auto vertex = [&](uint32_t i) {
    return kb::Vec3{mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]};
  };
  const kb::Vec3 a = vertex(i0), e1 = vertex(i1) - a, e2 = vertex(i2) - a, q = local - a;
  const double d00 = kb::dot(e1, e1), d01 = kb::dot(e1, e2), d11 = kb::dot(e2, e2);
  const double d20 = kb::dot(q, e1), d21 = kb::dot(q, e2), det = d00 * d11 - d01 * d01;
  double b1 = 0.333, b2 = 0.333;
  if (std::abs(det) > 1e-18) {
    b1 = std::clamp((d11 * d20 - d01 * d21) / det, 0.0, 1.0);
    b2 = std::clamp((d00 * d21 - d01 * d20) / det, 0.0, 1.0 - b1);
  }
  const double b0 = 1 - b1 - b2;
  const double u = b0 * mesh.uvs[2 * i0] + b1 * mesh.uvs[2 * i1] + b2 * mesh.uvs[2 * i2];
  const double v = b0 * mesh.uvs[2 * i0 + 1] + b1 * mesh.uvs[2 * i1 + 1] + b2 * mesh.uvs[2 * i2 + 1];
  const std::array<float, 4> texel = m.decoded->at(u, v);
  return {static_cast<float>(m.base_colour[0] * srgbToLinear(texel[0])),
          static_cast<float>(m.base_colour[1] * srgbToLinear(texel[1])),
          static_cast<float>(m.base_colour[2] * srgbToLinear(texel[2]))};
}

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
  kb::Result<kb::SceneRayCaster> caster = kb::SceneRayCaster::build(placed.instances);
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
  // Soft shadows: each sample's shadow ray goes to another point of a disc-shaped light.
  kb::Vec3 light_u = normalised(kb::cross(light, {0, 0, 1}));
  if (kb::length(light_u) < 1e-6) light_u = {1, 0, 0};
  const kb::Vec3 light_v = kb::cross(light, light_u);
  const int samples = std::clamp(options.samples_per_pixel, 1, 16);
  const int side = std::max(1, static_cast<int>(std::lround(std::sqrt(samples))));
  auto renderRows = [&](int first_row, int step) {
    std::vector<float> dirs(static_cast<size_t>(width) * 3);
    std::vector<kb::SceneRayHit> hits;
    std::vector<double> sum(static_cast<size_t>(width) * 3);
    for (int y = first_row; y < height; y += step) {
      std::fill(sum.begin(), sum.end(), 0.0);
      for (int k = 0; k < samples; ++k) {
        // Stratified sub-pixel offsets, the same pattern in every pixel.
        const double sx = (k % side + 0.5) / side, sy = ((k / side) % side + 0.5) / side;
        const double v = (1 - 2 * (y + sy) / height) * f.half_h;
        for (int x = 0; x < width; ++x) {
          const double u = (2 * (x + sx) / width - 1) * f.half_w;
          const kb::Vec3 d = f.forward + f.right * u + f.up * v;
          dirs[3 * static_cast<size_t>(x)] = static_cast<float>(d.x);
          dirs[3 * static_cast<size_t>(x) + 1] = static_cast<float>(d.y);
          dirs[3 * static_cast<size_t>(x) + 2] = static_cast<float>(d.z);
        }
        caster->firstHits(f.origin, dirs, max_distance, hits);
        const double radius = kLightRadius * std::sqrt((k + 0.5) / samples);
        for (int x = 0; x < width; ++x) {
          // The light-disc pattern turned by a fixed per-pixel angle: with the same few points
          // in every pixel a shadow edge would show as that many stepped copies.
          const double angle = 2 * kPi * ((k + 0.5) / samples + pixelTurn(x, y));
          const kb::Vec3 to_light =
              normalised(light + light_u * (radius * std::cos(angle)) + light_v * (radius * std::sin(angle)));
          const kb::SceneRayHit& hit = hits[static_cast<size_t>(x)];
          const kb::Vec3 d =
              normalised({dirs[3 * static_cast<size_t>(x)], dirs[3 * static_cast<size_t>(x) + 1],
                          dirs[3 * static_cast<size_t>(x) + 2]});
          double colour[3];
          if (hit.instance < 0) {
            // Background: a pale vertical gradient.
            const double t = std::clamp(0.5 + 0.5 * d.z, 0.0, 1.0);
            colour[0] = 0.55 + 0.25 * t, colour[1] = 0.58 + 0.25 * t, colour[2] = 0.62 + 0.28 * t;
          } else {
            const kb::RayInstance& inst = placed.instances[static_cast<size_t>(hit.instance)];
            const kb::Vec3 p = f.origin + d * hit.distance_m;
            const std::array<float, 3> albedo = surfaceColour(inst, hit.triangle, p);
            kb::Vec3 n = hit.normal;
            if (kb::dot(n, d) > 0) n = n * -1.0;  // face the viewer
            double lambert = std::max(0.0, kb::dot(n, to_light));
            if (options.shadows && lambert > 0) {
              if (caster->firstHit(p + n * 1e-3, to_light, max_distance)) lambert *= kShadowKeep;
            }
            const double shade = kAmbient + kDiffuse * lambert;
            for (size_t c = 0; c < 3; ++c) colour[c] = albedo[c] * shade;
          }
          for (int c = 0; c < 3; ++c) sum[3 * static_cast<size_t>(x) + c] += colour[c];
        }
      }
      for (int x = 0; x < width; ++x) {
        unsigned char* out = &rgb[3 * (static_cast<size_t>(y) * static_cast<size_t>(width) +
                                       static_cast<size_t>(x))];
        for (int c = 0; c < 3; ++c) out[c] = toSrgb(sum[3 * static_cast<size_t>(x) + c] / samples);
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
