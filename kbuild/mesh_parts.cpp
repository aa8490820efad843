// Welding, union-find and edge counting for findMeshParts (see mesh_parts.h).
#include "mesh_parts.h"

#include <cmath>
#include <numeric>

namespace kbuild {

namespace {

uint64_t mix64(uint64_t x) {
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdull;
  x ^= x >> 33;
  x *= 0xc4ceb9fe1a85ec53ull;
  x ^= x >> 33;
  return x;
}

size_t tableSizeFor(size_t count) {
  size_t size = 16;
  while (size < 2 * count) size <<= 1;
  return size;
}

// Welded id per vertex: vertices whose positions quantise to the same cell share an id.
std::vector<uint32_t> weldVertices(const Mesh& mesh, double tolerance_m, uint32_t& welded_count) {
  const size_t n = mesh.vertexCount();
  struct Slot {
    int64_t x, y, z;
    uint32_t id;  // 0 = empty, else welded id + 1
  };
  const size_t size = tableSizeFor(n);
  std::vector<Slot> table(size, Slot{0, 0, 0, 0});
  std::vector<uint32_t> welded(n);
  const double scale = 1.0 / tolerance_m;
  welded_count = 0;
  for (size_t v = 0; v < n; ++v) {
    int64_t x = std::llround(mesh.positions[3 * v] * scale);
    int64_t y = std::llround(mesh.positions[3 * v + 1] * scale);
    int64_t z = std::llround(mesh.positions[3 * v + 2] * scale);
    uint64_t h = mix64(static_cast<uint64_t>(x) * 0x9E3779B97F4A7C15ull ^
                       mix64(static_cast<uint64_t>(y) + 0x632BE59BD9B4E019ull) ^
                       (static_cast<uint64_t>(z) << 21));
    size_t i = h & (size - 1);
    while (true) {
      Slot& slot = table[i];
      if (slot.id == 0) {
        slot = Slot{x, y, z, ++welded_count};
        welded[v] = slot.id - 1;
        break;
      }
      if (slot.x == x && slot.y == y && slot.z == z) {
        welded[v] = slot.id - 1;
        break;
      }
      i = (i + 1) & (size - 1);
    }
  }
  return welded;
}

uint32_t findRoot(std::vector<uint32_t>& parent, uint32_t a) {
  while (parent[a] != a) {
    parent[a] = parent[parent[a]];
    a = parent[a];
  }
  return a;
}

void unite(std::vector<uint32_t>& parent, uint32_t a, uint32_t b) {
  a = findRoot(parent, a);
  b = findRoot(parent, b);
  if (a != b) parent[std::max(a, b)] = std::min(a, b);
}

// Flat hash from an undirected edge to the number of triangles using it.
class EdgeCounter {
 public:
  explicit EdgeCounter(size_t edge_count) : keys_(tableSizeFor(edge_count), kEmpty),
                                            counts_(keys_.size(), 0) {}
  uint32_t& at(uint32_t a, uint32_t b) {
    uint64_t key = a < b ? (uint64_t{a} << 32 | b) : (uint64_t{b} << 32 | a);
    size_t mask = keys_.size() - 1;
    size_t i = mix64(key) & mask;
    while (keys_[i] != kEmpty && keys_[i] != key) i = (i + 1) & mask;
    keys_[i] = key;
    return counts_[i];
  }

 private:
  static constexpr uint64_t kEmpty = ~uint64_t{0};
  std::vector<uint64_t> keys_;
  std::vector<uint32_t> counts_;
};

}  // namespace

MeshParts findMeshParts(const Mesh& mesh, double weld_tolerance_m) {
  MeshParts parts;
  const size_t triangle_count = mesh.triangleCount();
  const size_t vertex_count = mesh.vertexCount();
  if (!(weld_tolerance_m > 0)) weld_tolerance_m = 1e-5;

  // Weld, then join welded vertices through triangles.
  uint32_t welded_count = 0;
  std::vector<uint32_t> welded = weldVertices(mesh, weld_tolerance_m, welded_count);
  std::vector<uint32_t> parent(welded_count);
  std::iota(parent.begin(), parent.end(), 0u);
  auto valid = [&](size_t t) {
    return mesh.indices[3 * t] < vertex_count && mesh.indices[3 * t + 1] < vertex_count &&
           mesh.indices[3 * t + 2] < vertex_count;
  };
  for (size_t t = 0; t < triangle_count; ++t) {
    if (!valid(t)) continue;
    uint32_t a = welded[mesh.indices[3 * t]];
    unite(parent, a, welded[mesh.indices[3 * t + 1]]);
    unite(parent, a, welded[mesh.indices[3 * t + 2]]);
  }

  // Number the parts in order of first triangle.
  constexpr uint32_t kNone = ~uint32_t{0};
  std::vector<uint32_t> root_part(welded_count, kNone);
  parts.triangle_part.assign(triangle_count, 0);
  uint32_t part_count = 0;
  std::vector<uint32_t> invalid_triangles;
  for (size_t t = 0; t < triangle_count; ++t) {
    if (!valid(t)) {
      invalid_triangles.push_back(static_cast<uint32_t>(t));
      continue;
    }
    uint32_t root = findRoot(parent, welded[mesh.indices[3 * t]]);
    if (root_part[root] == kNone) root_part[root] = part_count++;
    parts.triangle_part[t] = root_part[root];
  }
  parts.part_closed.assign(part_count, 1);
  for (uint32_t t : invalid_triangles) {
    parts.triangle_part[t] = part_count++;
    parts.part_closed.push_back(0);
  }

  // Count triangles per edge; a part with an edge used once is open.
  EdgeCounter edges(3 * triangle_count);
  for (size_t t = 0; t < triangle_count; ++t) {
    if (!valid(t)) continue;
    uint32_t v[3] = {welded[mesh.indices[3 * t]], welded[mesh.indices[3 * t + 1]],
                     welded[mesh.indices[3 * t + 2]]};
    for (int e = 0; e < 3; ++e) {
      uint32_t a = v[e], b = v[(e + 1) % 3];
      if (a != b) ++edges.at(a, b);
    }
  }
  for (size_t t = 0; t < triangle_count; ++t) {
    if (!valid(t)) continue;
    uint32_t v[3] = {welded[mesh.indices[3 * t]], welded[mesh.indices[3 * t + 1]],
                     welded[mesh.indices[3 * t + 2]]};
    for (int e = 0; e < 3; ++e) {
      uint32_t a = v[e], b = v[(e + 1) % 3];
      if (a != b && edges.at(a, b) < 2) parts.part_closed[parts.triangle_part[t]] = 0;
    }
  }
  return parts;
}

}  // namespace kbuild
