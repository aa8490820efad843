// Welding, union-find and edge counting for findMeshParts (see mesh_parts.h).
//
// Tuned for de-indexed meshes of up to a few hundred thousand triangles: the weld is a flat
// open-addressing table keyed by a 64-bit hash of the quantised position (a hash collision
// would join two parts, which for 1e6 vertices has a probability near 1e-8), and edges are
// counted by radix-sorting 64-bit edge keys instead of hashing them.
#include "mesh_parts.h"

#include <algorithm>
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

// Rounds to the nearest integer; a truncating cast is much cheaper than llround.
int64_t quantise(double value) {
  return static_cast<int64_t>(value >= 0 ? value + 0.5 : value - 0.5);
}

// Welded id per vertex: vertices whose positions quantise to the same point share an id. The
// table starts small and doubles (de-indexed meshes repeat each position several times).
std::vector<uint32_t> weldVertices(const kb::Mesh& mesh, double tolerance_m, uint32_t& welded_count) {
  const size_t n = mesh.vertexCount();
  size_t size = 1024;
  while (size < n / 4) size <<= 1;
  std::vector<uint64_t> keys(size, 0);  // 0 = empty
  std::vector<uint32_t> ids(size);
  std::vector<uint32_t> welded(n);
  const double scale = 1.0 / tolerance_m;
  welded_count = 0;
  for (size_t v = 0; v < n; ++v) {
    const uint64_t x = static_cast<uint64_t>(quantise(mesh.positions[3 * v] * scale));
    const uint64_t y = static_cast<uint64_t>(quantise(mesh.positions[3 * v + 1] * scale));
    const uint64_t z = static_cast<uint64_t>(quantise(mesh.positions[3 * v + 2] * scale));
    const uint64_t key = mix64(mix64(mix64(x) ^ y) ^ z) | 1;
    size_t mask = size - 1;
    size_t i = key & mask;
    while (keys[i] != 0 && keys[i] != key) i = (i + 1) & mask;
    if (keys[i] == 0) {
      keys[i] = key;
      ids[i] = welded_count++;
      if (2 * size_t{welded_count} > size) {  // grow to keep the load under one half
        std::vector<uint64_t> old_keys(2 * size, 0);
        std::vector<uint32_t> old_ids(2 * size);
        old_keys.swap(keys);
        old_ids.swap(ids);
        size *= 2;
        mask = size - 1;
        for (size_t k = 0; k < old_keys.size(); ++k) {
          if (old_keys[k] == 0) continue;
          size_t j = old_keys[k] & mask;
          while (keys[j] != 0) j = (j + 1) & mask;
          keys[j] = old_keys[k];
          ids[j] = old_ids[k];
        }
      }
      welded[v] = welded_count - 1;
    } else {
      welded[v] = ids[i];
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

// LSD radix sort with 16-bit digits; passes whose digit is the same for every key are skipped.
void radixSort(std::vector<uint64_t>& keys) {
  std::vector<uint64_t> buffer(keys.size());
  std::vector<uint32_t> histogram(1 << 16);
  for (int shift = 0; shift < 64; shift += 16) {
    std::fill(histogram.begin(), histogram.end(), 0u);
    for (uint64_t k : keys) ++histogram[(k >> shift) & 0xFFFF];
    if (histogram[(keys.front() >> shift) & 0xFFFF] == keys.size()) continue;
    uint32_t sum = 0;
    for (uint32_t& h : histogram) {
      uint32_t count = h;
      h = sum;
      sum += count;
    }
    for (uint64_t k : keys) buffer[histogram[(k >> shift) & 0xFFFF]++] = k;
    keys.swap(buffer);
  }
}

}  // namespace

MeshParts findMeshParts(const kb::Mesh& mesh, double weld_tolerance_m) {
  MeshParts parts;
  const size_t triangle_count = mesh.triangleCount();
  const size_t vertex_count = mesh.vertexCount();
  if (!(weld_tolerance_m > 0)) weld_tolerance_m = 1e-5;
  auto valid = [&](size_t t) {
    return mesh.indices[3 * t] < vertex_count && mesh.indices[3 * t + 1] < vertex_count &&
           mesh.indices[3 * t + 2] < vertex_count;
  };

  // Weld, then join welded vertices through triangles.
  uint32_t welded_count = 0;
  const std::vector<uint32_t> welded = weldVertices(mesh, weld_tolerance_m, welded_count);
  std::vector<uint32_t> parent(welded_count);
  std::iota(parent.begin(), parent.end(), 0u);
  for (size_t t = 0; t < triangle_count; ++t) {
    if (!valid(t)) continue;
    const uint32_t a = welded[mesh.indices[3 * t]];
    unite(parent, a, welded[mesh.indices[3 * t + 1]]);
    unite(parent, a, welded[mesh.indices[3 * t + 2]]);
  }

  // Number the parts by welded vertex root, in order of first triangle.
  constexpr uint32_t kNone = ~uint32_t{0};
  std::vector<uint32_t> vertex_part(welded_count, kNone);
  parts.triangle_part.assign(triangle_count, 0);
  uint32_t part_count = 0;
  std::vector<uint32_t> invalid_triangles;
  for (size_t t = 0; t < triangle_count; ++t) {
    if (!valid(t)) {
      invalid_triangles.push_back(static_cast<uint32_t>(t));
      continue;
    }
    const uint32_t root = findRoot(parent, welded[mesh.indices[3 * t]]);
    if (vertex_part[root] == kNone) vertex_part[root] = part_count++;
    parts.triangle_part[t] = vertex_part[root];
  }
  for (uint32_t v = 0; v < welded_count; ++v) vertex_part[v] = vertex_part[findRoot(parent, v)];
  parts.part_closed.assign(part_count, 1);
  for (uint32_t t : invalid_triangles) {
    parts.triangle_part[t] = part_count++;
    parts.part_closed.push_back(0);
  }

  // Count triangles per edge; a part with an edge used only once is open.
  std::vector<uint64_t> edges;
  edges.reserve(3 * triangle_count);
  for (size_t t = 0; t < triangle_count; ++t) {
    if (!valid(t)) continue;
    const uint32_t v[3] = {welded[mesh.indices[3 * t]], welded[mesh.indices[3 * t + 1]],
                           welded[mesh.indices[3 * t + 2]]};
    for (int e = 0; e < 3; ++e) {
      const uint32_t a = std::min(v[e], v[(e + 1) % 3]), b = std::max(v[e], v[(e + 1) % 3]);
      if (a != b) edges.push_back(uint64_t{a} << 32 | b);
    }
  }
  if (edges.empty()) return parts;
  radixSort(edges);
  for (size_t begin = 0; begin < edges.size();) {
    size_t end = begin + 1;
    while (end < edges.size() && edges[end] == edges[begin]) ++end;
    if (end - begin < 2) parts.part_closed[vertex_part[edges[begin] >> 32]] = 0;
    begin = end;
  }
  return parts;
}

}  // namespace kbuild
