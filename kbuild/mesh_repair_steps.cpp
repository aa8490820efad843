// The plain steps of mesh repair (mesh_repair_steps.h). Welding uses a hash grid of cells
// eight tolerances wide, so a vertex looks into its own cell and only those neighbours it is
// within a tolerance of (about 1.4 cells on average). Every table is one flat array of item
// indices with linear probing (FlatIndex), sized once from the vertex or triangle count: no
// allocation per entry, which made node-based maps the largest cost of the repair. Face
// adjacency is found by sorting edge keys.
#include "mesh_repair_steps.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace kbuild::repair {

namespace {

constexpr uint32_t kNone = UINT32_MAX;
/// Cells are this many tolerances wide. [Units: tolerance]
constexpr double kCellTolerances = 8;
/// Grid coordinates stay below 2^20 per axis (they are packed in 21 bits each).
constexpr double kMaxCells = 1 << 20;

/// Slots of item indices found by a hash and an equality test on the items; the items
/// themselves live with the caller. Holds at most the `capacity` it was made for.
class FlatIndex {
 public:
  explicit FlatIndex(size_t capacity) {
    size_t size = 16;
    while (size < 2 * capacity) size *= 2;
    slots_.assign(size, kNone);
    mask_ = size - 1;
  }
  /// The slot holding the item equal (by `same`) to the one hashed, or the empty slot where
  /// it belongs (*slot == kNone: write the new item's index there).
  template <class Same>
  uint32_t* find(uint64_t hash, Same same) {
    for (size_t i = (hash ^ (hash >> 31)) * 0x9E3779B97F4A7C15ull & mask_;; i = (i + 1) & mask_) {
      if (slots_[i] == kNone || same(slots_[i])) return &slots_[i];
    }
  }

 private:
  std::vector<uint32_t> slots_;
  size_t mask_ = 0;
};

uint64_t cellKey(int64_t x, int64_t y, int64_t z) {
  return (static_cast<uint64_t>(x + 1) << 42) | (static_cast<uint64_t>(y + 1) << 21) |
         static_cast<uint64_t>(z + 1);
}

double distanceSquared(const kb::Mesh& mesh, size_t a, size_t b) {
  double sum = 0;
  for (size_t c = 0; c < 3; ++c) {
    const double d = static_cast<double>(mesh.positions[3 * a + c]) - mesh.positions[3 * b + c];
    sum += d * d;
  }
  return sum;
}

/// The grid's cells, each a chain of points (through `next`), newest first.
class PointGrid {
 public:
  PointGrid(const kb::Mesh& mesh, double tolerance)
      : mesh_(mesh), tolerance_(tolerance), heads_(mesh.vertexCount()) {
    const kb::Box3 box = mesh.bounds();
    origin_[0] = box.min.x, origin_[1] = box.min.y, origin_[2] = box.min.z;
    const double extent = std::max({box.size().x, box.size().y, box.size().z});
    cell_ = std::max({kCellTolerances * tolerance, extent / kMaxCells, 1e-30});
  }

  /// The point vertex v joins, or kNone. `first` holds each point's first vertex.
  uint32_t find(size_t v, const std::vector<uint32_t>& first, const std::vector<uint32_t>& next) {
    int64_t cell[3];
    int low[3], high[3];
    for (size_t c = 0; c < 3; ++c) {
      const double offset = (mesh_.positions[3 * v + c] - origin_[c]) / cell_;
      cell[c] = static_cast<int64_t>(std::floor(offset));
      const double inside = (offset - static_cast<double>(cell[c])) * cell_;
      low[c] = inside < tolerance_ ? -1 : 0;
      high[c] = cell_ - inside < tolerance_ ? 1 : 0;
    }
    const double limit = tolerance_ * tolerance_;
    for (int dx = low[0]; dx <= high[0]; ++dx) {
      for (int dy = low[1]; dy <= high[1]; ++dy) {
        for (int dz = low[2]; dz <= high[2]; ++dz) {
          const uint32_t head = *slot(cellKey(cell[0] + dx, cell[1] + dy, cell[2] + dz));
          for (uint32_t p = head; p != kNone; p = next[p]) {
            if (distanceSquared(mesh_, v, first[p]) <= limit) return p;
          }
        }
      }
    }
    return kNone;
  }

  /// Adds point p (first vertex v) to its cell; returns the previous head of the chain.
  uint32_t insert(size_t v, uint32_t p) {
    int64_t cell[3];
    for (size_t c = 0; c < 3; ++c) {
      cell[c] = static_cast<int64_t>(std::floor((mesh_.positions[3 * v + c] - origin_[c]) / cell_));
    }
    const uint64_t key = cellKey(cell[0], cell[1], cell[2]);
    uint32_t* head = slot(key);
    const uint32_t previous = *head;
    cell_of_point_.resize(std::max<size_t>(cell_of_point_.size(), p + 1));
    cell_of_point_[p] = key;
    *head = p;
    return previous;
  }

 private:
  /// The head slot of a cell: the newest point in it (or kNone).
  uint32_t* slot(uint64_t key) {
    return heads_.find(key, [&](uint32_t p) { return cell_of_point_[p] == key; });
  }

  const kb::Mesh& mesh_;
  double tolerance_;
  double origin_[3] = {0, 0, 0};
  double cell_ = 1;
  FlatIndex heads_;
  std::vector<uint64_t> cell_of_point_;
};

/// A render vertex's identity: its point and its normal and UV, quantised.
struct VertexKey {
  uint32_t point;
  int64_t attribute[5];
  bool operator==(const VertexKey& o) const {
    return point == o.point && std::equal(attribute, attribute + 5, o.attribute);
  }
};
uint64_t hashOf(const VertexKey& k) {
  uint64_t h = k.point * 0x9E3779B97F4A7C15ull;
  for (int64_t a : k.attribute) h = (h ^ static_cast<uint64_t>(a)) * 0x100000001B3ull;
  return h;
}

/// Normals to 1e-4 and UVs to 1e-5: closer than that, two vertices render the same.
VertexKey vertexKey(const kb::Mesh& mesh, size_t v, uint32_t point) {
  VertexKey key{point, {0, 0, 0, 0, 0}};
  if (mesh.normals.size() == mesh.positions.size()) {
    for (size_t c = 0; c < 3; ++c) key.attribute[c] = std::llround(mesh.normals[3 * v + c] * 1e4);
  }
  if (mesh.uvs.size() == 2 * mesh.vertexCount()) {
    for (size_t c = 0; c < 2; ++c) key.attribute[3 + c] = std::llround(mesh.uvs[2 * v + c] * 1e5);
  }
  return key;
}

/// Twice the area over the longest edge: the triangle's smallest height.
double smallestHeight(const kb::Mesh& mesh, uint32_t a, uint32_t b, uint32_t c) {
  const kb::Vec3 p = mesh.vertex(a), q = mesh.vertex(b), r = mesh.vertex(c);
  const kb::Vec3 u = q - p, v = r - p, w = r - q;
  const double longest = std::sqrt(std::max({kb::dot(u, u), kb::dot(v, v), kb::dot(w, w)}));
  return longest > 0 ? kb::length(kb::cross(u, v)) / longest : 0;
}

struct FaceKey {
  uint32_t point[3];
  uint32_t material;
  bool operator==(const FaceKey& o) const {
    return std::equal(point, point + 3, o.point) && material == o.material;
  }
};
uint64_t hashOf(const FaceKey& k) {
  uint64_t h = k.material * 0x9E3779B97F4A7C15ull;
  for (uint32_t p : k.point) h = (h ^ p) * 0x100000001B3ull;
  return h;
}

/// Keeps the triangles with keep[t] set, in order.
void keepTriangles(kb::Mesh& mesh, const std::vector<char>& keep) {
  size_t out = 0;
  const bool materials = !mesh.triangle_material.empty();
  for (size_t t = 0; t < keep.size(); ++t) {
    if (!keep[t]) continue;
    for (size_t k = 0; k < 3; ++k) mesh.indices[3 * out + k] = mesh.indices[3 * t + k];
    if (materials) mesh.triangle_material[out] = mesh.triangle_material[t];
    ++out;
  }
  mesh.indices.resize(3 * out);
  if (materials) mesh.triangle_material.resize(out);
}

}  // namespace

PointWeld weldPoints(const kb::Mesh& mesh, double tolerance) {
  PointWeld weld;
  const size_t n = mesh.vertexCount();
  weld.vertex_point.resize(n);
  std::vector<uint32_t> next;
  PointGrid grid(mesh, tolerance);
  for (size_t v = 0; v < n; ++v) {
    uint32_t p = grid.find(v, weld.point_first, next);
    if (p == kNone) {
      p = static_cast<uint32_t>(weld.point_first.size());
      weld.point_first.push_back(static_cast<uint32_t>(v));
      next.push_back(grid.insert(v, p));
    }
    weld.vertex_point[v] = p;
  }
  return weld;
}

int weldVertices(kb::Mesh& mesh, std::vector<uint32_t>& vertex_point, const PointWeld& weld) {
  const size_t n = mesh.vertexCount();
  const bool normals = mesh.normals.size() == 3 * n, uvs = mesh.uvs.size() == 2 * n;
  kb::Mesh out;
  out.positions.reserve(3 * n);
  if (normals) out.normals.reserve(3 * n);
  if (uvs) out.uvs.reserve(2 * n);
  std::vector<uint32_t> new_point, new_index(n);
  std::vector<VertexKey> keys;  // of the new vertices
  keys.reserve(n);
  new_point.reserve(n);
  FlatIndex seen(n);
  for (size_t v = 0; v < n; ++v) {
    const uint32_t point = vertex_point[v];
    const VertexKey key = vertexKey(mesh, v, point);
    uint32_t* slot = seen.find(hashOf(key), [&](uint32_t i) { return keys[i] == key; });
    if (*slot == kNone) {
      *slot = static_cast<uint32_t>(new_point.size());
      keys.push_back(key);
      new_point.push_back(point);
      const size_t first = weld.point_first[point];
      out.positions.insert(out.positions.end(), &mesh.positions[3 * first],
                           &mesh.positions[3 * first] + 3);
      if (normals)
        out.normals.insert(out.normals.end(), &mesh.normals[3 * v], &mesh.normals[3 * v] + 3);
      if (uvs) out.uvs.insert(out.uvs.end(), &mesh.uvs[2 * v], &mesh.uvs[2 * v] + 2);
    }
    new_index[v] = *slot;
  }
  for (uint32_t& i : mesh.indices) i = new_index[i];
  mesh.positions = std::move(out.positions);
  mesh.normals = std::move(out.normals);
  mesh.uvs = std::move(out.uvs);
  vertex_point = std::move(new_point);
  return static_cast<int>(n - mesh.vertexCount());
}

std::array<int, 2> dropBadFaces(kb::Mesh& mesh, const std::vector<uint32_t>& vertex_point,
                                double tolerance) {
  std::array<int, 2> dropped{0, 0};
  const size_t triangles = mesh.triangleCount();
  std::vector<char> keep(triangles, 1);
  std::vector<FaceKey> keys;  // of the triangles kept so far
  FlatIndex seen(triangles);
  for (size_t t = 0; t < triangles; ++t) {
    const uint32_t* corner = &mesh.indices[3 * t];
    FaceKey key{{vertex_point[corner[0]], vertex_point[corner[1]], vertex_point[corner[2]]},
                mesh.triangle_material.empty() ? 0 : mesh.triangle_material[t]};
    std::sort(key.point, key.point + 3);
    const bool collapsed = key.point[0] == key.point[1] || key.point[1] == key.point[2];
    if (collapsed || smallestHeight(mesh, corner[0], corner[1], corner[2]) < tolerance) {
      keep[t] = 0;
      ++dropped[0];
    } else if (uint32_t* slot = seen.find(hashOf(key), [&](uint32_t i) { return keys[i] == key; });
               *slot != kNone) {
      keep[t] = 0;
      ++dropped[1];
    } else {
      *slot = static_cast<uint32_t>(keys.size());
      keys.push_back(key);
    }
  }
  keepTriangles(mesh, keep);
  return dropped;
}

std::vector<std::array<uint32_t, 3>> trianglePoints(const kb::Mesh& mesh,
                                                    const std::vector<uint32_t>& vertex_point) {
  std::vector<std::array<uint32_t, 3>> out(mesh.triangleCount());
  for (size_t t = 0; t < out.size(); ++t) {
    for (size_t k = 0; k < 3; ++k) out[t][k] = vertex_point[mesh.indices[3 * t + k]];
  }
  return out;
}

FaceOrder breadthFirstFaces(const std::vector<std::array<uint32_t, 3>>& triangles) {
  // Adjacency: sort (edge, triangle) pairs; an edge of exactly two triangles links them.
  const size_t n = triangles.size();
  std::vector<std::pair<uint64_t, uint32_t>> edges;
  edges.reserve(3 * n);
  for (size_t t = 0; t < n; ++t) {
    for (size_t k = 0; k < 3; ++k) {
      const uint64_t a = triangles[t][k], b = triangles[t][(k + 1) % 3];
      edges.push_back({std::min(a, b) << 32 | std::max(a, b), static_cast<uint32_t>(t)});
    }
  }
  std::sort(edges.begin(), edges.end());
  std::vector<std::vector<uint32_t>> neighbours(n);
  for (size_t i = 0; i < edges.size();) {
    size_t j = i + 1;
    while (j < edges.size() && edges[j].first == edges[i].first) ++j;
    if (j - i == 2 && edges[i].second != edges[i + 1].second) {
      neighbours[edges[i].second].push_back(edges[i + 1].second);
      neighbours[edges[i + 1].second].push_back(edges[i].second);
    }
    i = j;
  }

  // Breadth-first from each unvisited triangle in index order.
  FaceOrder order;
  order.order.reserve(n);
  order.component.assign(n, kNone);
  for (size_t seed = 0; seed < n; ++seed) {
    if (order.component[seed] != kNone) continue;
    const size_t start = order.order.size();
    order.component[seed] = order.components;
    order.order.push_back(static_cast<uint32_t>(seed));
    for (size_t q = start; q < order.order.size(); ++q) {
      for (uint32_t other : neighbours[order.order[q]]) {
        if (order.component[other] != kNone) continue;
        order.component[other] = order.components;
        order.order.push_back(other);
      }
    }
    ++order.components;
  }
  return order;
}

void flipTriangles(kb::Mesh& mesh, const std::vector<char>& flip) {
  const size_t n = mesh.vertexCount();
  const bool normals = mesh.normals.size() == 3 * n, uvs = mesh.uvs.size() == 2 * n;
  std::unordered_map<uint32_t, uint32_t> negated;  // vertex -> its copy with the normal negated
  for (size_t t = 0; t < flip.size(); ++t) {
    if (!flip[t]) continue;
    uint32_t* corner = &mesh.indices[3 * t];
    std::swap(corner[1], corner[2]);
    if (!normals) continue;
    const kb::Vec3 p = mesh.vertex(corner[0]), u = mesh.vertex(corner[1]) - p,
                   v = mesh.vertex(corner[2]) - p;
    const kb::Vec3 face = kb::cross(u, v);
    for (size_t k = 0; k < 3; ++k) {
      const uint32_t i = corner[k];
      const float* nv = &mesh.normals[3 * i];
      if (nv[0] * face.x + nv[1] * face.y + nv[2] * face.z >= 0) continue;
      auto [it, inserted] = negated.try_emplace(i, static_cast<uint32_t>(mesh.vertexCount()));
      if (inserted) {
        for (size_t c = 0; c < 3; ++c) mesh.positions.push_back(mesh.positions[3 * i + c]);
        for (size_t c = 0; c < 3; ++c) mesh.normals.push_back(-mesh.normals[3 * i + c]);
        if (uvs)
          for (size_t c = 0; c < 2; ++c) mesh.uvs.push_back(mesh.uvs[2 * i + c]);
      }
      corner[k] = it->second;
    }
  }
}

void dropUnusedVertices(kb::Mesh& mesh) {
  const size_t n = mesh.vertexCount();
  const bool normals = mesh.normals.size() == 3 * n, uvs = mesh.uvs.size() == 2 * n;
  std::vector<uint32_t> new_index(n, kNone);
  for (uint32_t i : mesh.indices) new_index[i] = 0;
  uint32_t kept = 0;
  for (size_t v = 0; v < n; ++v) {
    if (new_index[v] == kNone) continue;
    new_index[v] = kept;
    for (size_t c = 0; c < 3; ++c) mesh.positions[3 * kept + c] = mesh.positions[3 * v + c];
    if (normals)
      for (size_t c = 0; c < 3; ++c) mesh.normals[3 * kept + c] = mesh.normals[3 * v + c];
    if (uvs)
      for (size_t c = 0; c < 2; ++c) mesh.uvs[2 * kept + c] = mesh.uvs[2 * v + c];
    ++kept;
  }
  for (uint32_t& i : mesh.indices) i = new_index[i];
  mesh.positions.resize(3 * kept);
  if (normals) mesh.normals.resize(3 * kept);
  if (uvs) mesh.uvs.resize(2 * kept);
}

}  // namespace kbuild::repair
