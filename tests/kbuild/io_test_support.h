// Small fixtures shared by the catalog and mesh I/O tests: a temporary folder that removes
// itself, file writing, a box mesh and two tiny PNG images built inline.
#pragma once

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "kb/mesh.h"

namespace kbuild::io_test {

/// A fresh folder under the system temp dir, removed with its contents on destruction.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = (std::filesystem::temp_directory_path() /
             ("kbuild-io-" + std::to_string(::getpid()) + "-" + std::to_string(counter++)))
                .string();
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::string& path() const { return path_; }
  std::string file(std::string_view name) const { return path_ + "/" + std::string(name); }

  /// Writes `bytes` to `name` (creating sub-folders) and returns the full path.
  std::string write(std::string_view name, std::string_view bytes) const {
    const std::filesystem::path full = file(name);
    std::filesystem::create_directories(full.parent_path());
    std::ofstream out(full, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    return full.string();
  }
  std::string write(std::string_view name, const std::vector<unsigned char>& bytes) const {
    return write(name, std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()));
  }

 private:
  std::string path_;
};

/// An axis-aligned box [min, max] as 12 triangles with outward winding and flat normals, all
/// using material 0 (a default grey one is added).
inline kb::Mesh boxMesh(kb::Vec3 lo, kb::Vec3 hi) {
  kb::Mesh mesh;
  const float x[2] = {float(lo.x), float(hi.x)}, y[2] = {float(lo.y), float(hi.y)},
              z[2] = {float(lo.z), float(hi.z)};
  // Each face: axis, side, and four corners counter-clockwise seen from outside.
  auto quad = [&](std::array<std::array<float, 3>, 4> corners, std::array<float, 3> normal) {
    const uint32_t base = static_cast<uint32_t>(mesh.vertexCount());
    for (const auto& c : corners) {
      mesh.positions.insert(mesh.positions.end(), c.begin(), c.end());
      mesh.normals.insert(mesh.normals.end(), normal.begin(), normal.end());
    }
    for (uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) mesh.indices.push_back(base + i);
    mesh.triangle_material.push_back(0);
    mesh.triangle_material.push_back(0);
  };
  quad({{{x[1], y[0], z[0]}, {x[1], y[1], z[0]}, {x[1], y[1], z[1]}, {x[1], y[0], z[1]}}},
       {1, 0, 0});
  quad({{{x[0], y[0], z[0]}, {x[0], y[0], z[1]}, {x[0], y[1], z[1]}, {x[0], y[1], z[0]}}},
       {-1, 0, 0});
  quad({{{x[0], y[1], z[0]}, {x[0], y[1], z[1]}, {x[1], y[1], z[1]}, {x[1], y[1], z[0]}}},
       {0, 1, 0});
  quad({{{x[0], y[0], z[0]}, {x[1], y[0], z[0]}, {x[1], y[0], z[1]}, {x[0], y[0], z[1]}}},
       {0, -1, 0});
  quad({{{x[0], y[0], z[1]}, {x[1], y[0], z[1]}, {x[1], y[1], z[1]}, {x[0], y[1], z[1]}}},
       {0, 0, 1});
  quad({{{x[0], y[0], z[0]}, {x[0], y[1], z[0]}, {x[1], y[1], z[0]}, {x[1], y[0], z[0]}}},
       {0, 0, -1});
  mesh.materials.emplace_back().name = "grey";
  return mesh;
}

/// A 2x1 RGBA PNG: one opaque red pixel, one opaque blue pixel (mean 0.5, 0, 0.5).
inline const std::vector<unsigned char> kRedBluePng = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
    0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00, 0x00, 0xf4,
    0x22, 0x7f, 0x8a, 0x00, 0x00, 0x00, 0x0e, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8,
    0xcf, 0xc0, 0x00, 0x42, 0xff, 0x01, 0x0f, 0xf9, 0x03, 0xfd, 0x85, 0x11, 0x99, 0x76, 0x00,
    0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

/// A 2x1 RGBA PNG: one opaque red pixel, one fully transparent green pixel (mean red).
inline const std::vector<unsigned char> kRedAndClearGreenPng = {
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44,
    0x52, 0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x01, 0x08, 0x06, 0x00, 0x00, 0x00, 0xf4,
    0x22, 0x7f, 0x8a, 0x00, 0x00, 0x00, 0x0f, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0xf8,
    0xcf, 0xc0, 0xf0, 0x1f, 0x08, 0x19, 0x00, 0x0f, 0xf9, 0x02, 0xfe, 0x2d, 0x47, 0x81, 0xf4,
    0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44, 0xae, 0x42, 0x60, 0x82};

}  // namespace kbuild::io_test
