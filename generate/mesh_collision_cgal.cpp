// MeshCollider and PosedMeshCollider on CGAL's AABB tree: the only file of generate that
// includes CGAL. MeshCollider keeps, per instance, its world bounds at once; its world-space
// triangles and surface sample points the first time a pair with touching bounds needs them,
// and its tree (with its distance acceleration) the first time it is tested against; all kept
// for the collider's lifetime. PosedMeshCollider keeps the same per shape in the shape's own
// frame, shared through a small process-wide cache (the last kShapeCacheSize shapes used),
// each with a cache of free cells.
#include "generate/mesh_collision.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <list>
#include <numeric>
#include <map>
#include <mutex>
#include <tuple>
#include <cstdio>
#include <cstdlib>
#include <unordered_map>

namespace generate {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Triangle = K::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using Primitive = CGAL::AABB_triangle_primitive<K, TriangleIterator>;
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;

constexpr double kSampleSpacing = 0.02;  // [m] between surface points
constexpr size_t kMaxSamples = 40000;    // per instance; the spacing grows beyond it
constexpr int kMaxLattice = 48;          // subdivisions of one triangle's edges
constexpr double kNegligibleDepth = 0.005;  // [m] half the collision threshold of metrics.md
constexpr size_t kDeepestTested = 1000;     // candidate points always tested, deepest first
constexpr size_t kMaxTested = 4000;         // candidate points tested at most per pair and side

/// Skewed directions so a ray rarely runs along an edge or through a vertex.
const K::Vector_3 kRayDirections[3] = {
    {0.0123, 0.0231, 1.0}, {1.0, 0.0311, 0.0173}, {-0.0219, 1.0, 0.0141}};

struct Body {
  kb::RayInstance instance;
  bool built = false;  // triangles and samples made
  std::vector<Triangle> triangles;
  std::vector<Point> samples;
  kb::Box3 bounds;
  std::unique_ptr<Tree> tree;  // built on first use
};

kb::Vec3 toWorld(const kb::RayInstance& inst, const float* v) {
  const double x = inst.scale.x * (v[0] - inst.mesh_origin.x);
  const double y = inst.scale.y * (v[1] - inst.mesh_origin.y);
  const double z = inst.scale.z * (v[2] - inst.mesh_origin.z);
  const double c = std::cos(inst.yaw_rad), s = std::sin(inst.yaw_rad);
  return {inst.position.x + c * x - s * y, inst.position.y + s * x + c * y, inst.position.z + z};
}

/// Lattice points over a triangle, `k` subdivisions per edge (k = 0: its vertices only).
void sampleTriangle(const Point& a, const Point& b, const Point& c, int k, std::vector<Point>& out) {
  if (k <= 0) {
    out.insert(out.end(), {a, b, c});
    return;
  }
  const K::Vector_3 u = b - a, v = c - a;
  for (int i = 0; i <= k; ++i) {
    for (int j = 0; i + j <= k; ++j) out.push_back(a + u * (double(i) / k) + v * (double(j) / k));
  }
}

/// The instance and its world bounds (from its vertices); the rest is made by buildBody.
Body makeBody(const kb::RayInstance& inst) {
  Body body;
  body.instance = inst;
  if (!inst.mesh) {
    body.built = true;
    return body;
  }
  const kb::Mesh& m = *inst.mesh;
  for (size_t v = 0; v + 2 < m.positions.size(); v += 3) body.bounds.grow(toWorld(inst, &m.positions[v]));
  return body;
}

/// World triangles and surface samples of a body, once.
void buildBody(Body& body) {
  if (body.built) return;
  body.built = true;
  const kb::RayInstance& inst = body.instance;
  const kb::Mesh& m = *inst.mesh;
  double area = 0;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    kb::Vec3 w[3];
    for (int k = 0; k < 3; ++k) w[k] = toWorld(inst, &m.positions[3 * size_t(m.indices[t + k])]);
    Triangle tri(Point(w[0].x, w[0].y, w[0].z), Point(w[1].x, w[1].y, w[1].z),
                 Point(w[2].x, w[2].y, w[2].z));
    if (tri.is_degenerate()) continue;
    area += std::sqrt(CGAL::to_double(tri.squared_area()));
    body.triangles.push_back(tri);
  }
  // Surface points: a lattice about kSampleSpacing apart, coarser for very large meshes.
  const double spacing =
      std::max(kSampleSpacing, std::sqrt(2 * area / static_cast<double>(kMaxSamples)));
  for (const Triangle& tri : body.triangles) {
    double longest = 0;
    for (int e = 0; e < 3; ++e)
      longest = std::max(longest, std::sqrt(CGAL::to_double(
                                      CGAL::squared_distance(tri.vertex(e), tri.vertex(e + 1)))));
    const int k = std::min(kMaxLattice, static_cast<int>(std::floor(longest / spacing)));
    sampleTriangle(tri.vertex(0), tri.vertex(1), tri.vertex(2), k, body.samples);
  }
}

bool boxesTouch(const kb::Box3& a, const kb::Box3& b, double margin) {
  return a.min.x <= b.max.x + margin && b.min.x <= a.max.x + margin &&
         a.min.y <= b.max.y + margin && b.min.y <= a.max.y + margin &&
         a.min.z <= b.max.z + margin && b.min.z <= a.max.z + margin;
}

bool inBox(const kb::Box3& box, const Point& p) {
  return p.x() >= box.min.x && p.x() <= box.max.x && p.y() >= box.min.y && p.y() <= box.max.y &&
         p.z() >= box.min.z && p.z() <= box.max.z;
}

}  // namespace

struct MeshCollider::Impl {
  std::vector<Body> bodies;

  Tree& tree(size_t i) {
    Body& b = bodies[i];
    buildBody(b);
    if (!b.tree) {
      b.tree = std::make_unique<Tree>(b.triangles.cbegin(), b.triangles.cend());
      b.tree->accelerate_distance_queries();
    }
    return *b.tree;
  }

  /// Majority of three ray parities (the third ray only when the first two disagree).
  bool inside(Tree& t, const Point& p) const {
    int odd = 0;
    for (int k = 0; k < 3; ++k) {
      if (t.number_of_intersected_primitives(K::Ray_3(p, kRayDirections[k])) % 2 == 1) ++odd;
      if (k == 1 && odd != 1) return odd == 2;
    }
    return odd >= 2;
  }
};

MeshCollider::MeshCollider(const std::vector<kb::RayInstance>& instances)
    : impl_(std::make_unique<Impl>()) {
  impl_->bodies.reserve(instances.size());
  for (const kb::RayInstance& inst : instances) impl_->bodies.push_back(makeBody(inst));
}

MeshCollider::MeshCollider(MeshCollider&&) noexcept = default;
MeshCollider& MeshCollider::operator=(MeshCollider&&) noexcept = default;
MeshCollider::~MeshCollider() = default;

size_t MeshCollider::size() const { return impl_->bodies.size(); }

kb::Box3 MeshCollider::bounds(size_t i) const { return impl_->bodies[i].bounds; }

double MeshCollider::depthInside(size_t a, size_t b, std::optional<IgnoredLayer> ignore) {
  Body& A = impl_->bodies[a];
  Body& B = impl_->bodies[b];
  if (!boxesTouch(A.bounds, B.bounds, 0)) return 0;
  buildBody(A);
  buildBody(B);
  if (A.triangles.empty() || B.triangles.empty()) return 0;
  Tree& tree = impl_->tree(b);
  // Deepest candidates first: the first one inside is the answer, so most pairs cast few rays.
  // Points within kNegligibleDepth of B's surface are touching, not inside, for every use.
  std::vector<std::pair<double, const Point*>> candidates;
  for (const Point& p : A.samples) {
    if (!inBox(B.bounds, p)) continue;
    if (ignore && p.z() >= ignore->min_z && p.z() <= ignore->max_z) continue;
    const double d = std::sqrt(CGAL::to_double(tree.squared_distance(p)));
    if (d > kNegligibleDepth) candidates.emplace_back(d, &p);
  }
  std::sort(candidates.begin(), candidates.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  // The deepest kDeepestTested all; beyond them an even share, so at most kMaxTested in all.
  const size_t stride =
      candidates.size() <= kMaxTested ? 1 : (candidates.size() - kDeepestTested) / (kMaxTested - kDeepestTested) + 1;
  for (size_t k = 0; k < candidates.size(); k += k < kDeepestTested ? 1 : stride) {
    if (impl_->inside(tree, *candidates[k].second)) return candidates[k].first;
  }
  return 0;
}

double MeshCollider::penetration(size_t a, size_t b, std::optional<IgnoredLayer> ignore) {
  return std::max(depthInside(a, b, ignore), depthInside(b, a, ignore));
}

// --- PosedMeshCollider ------------------------------------------------------------------------

namespace {

constexpr double kCell = 0.05;      // [m] edge of a coarse cached cell (fine ones are a third)
constexpr size_t kShapeCacheSize = 256;

/// A cell no surface crosses: all of it is inside (or outside) the closed volume.
struct ClearCell {
  bool clear = false;
  bool inside = false;
  double centre_distance = 0;  // [m] from the cell's centre to the surface
  double half_diagonal = 0;    // [m]
};

/// The surface points of a shape bucketed on a coarse grid over its bounds, so that a query
/// visits only the points near the other shape.
struct Buckets {
  double cell = 0.1;
  int nx = 0, ny = 0, nz = 0;
  kb::Vec3 origin;
  std::vector<uint32_t> start;  // nx * ny * nz + 1 offsets into items
  std::vector<uint32_t> items;  // sample indices
};

Buckets bucketSamples(const std::vector<Point>& samples, const kb::Box3& bounds) {
  Buckets b;
  if (samples.empty() || bounds.empty()) return b;
  const kb::Vec3 size = bounds.size();
  b.cell = std::max({0.05, size.x / 48, size.y / 48, size.z / 48});
  b.origin = bounds.min;
  b.nx = std::max(1, static_cast<int>(std::ceil(size.x / b.cell + 1e-9)));
  b.ny = std::max(1, static_cast<int>(std::ceil(size.y / b.cell + 1e-9)));
  b.nz = std::max(1, static_cast<int>(std::ceil(size.z / b.cell + 1e-9)));
  const size_t cells = static_cast<size_t>(b.nx) * b.ny * b.nz;
  auto index = [&](const Point& p) {
    const int i = std::clamp(static_cast<int>((p.x() - b.origin.x) / b.cell), 0, b.nx - 1);
    const int j = std::clamp(static_cast<int>((p.y() - b.origin.y) / b.cell), 0, b.ny - 1);
    const int k = std::clamp(static_cast<int>((p.z() - b.origin.z) / b.cell), 0, b.nz - 1);
    return (static_cast<size_t>(k) * b.ny + j) * b.nx + i;
  };
  b.start.assign(cells + 1, 0);
  for (const Point& p : samples) ++b.start[index(p) + 1];
  for (size_t c = 0; c < cells; ++c) b.start[c + 1] += b.start[c];
  b.items.resize(samples.size());
  std::vector<uint32_t> fill(b.start.begin(), b.start.end() - 1);
  for (size_t k = 0; k < samples.size(); ++k) b.items[fill[index(samples[k])]++] = static_cast<uint32_t>(k);
  return b;
}

struct Shape {
  Body body;  // in the shape's own frame: bounds at once, the rest on first use (built)
  Buckets buckets;
  std::once_flag built;  // triangles, samples and buckets: most shapes never meet a mesh test
  std::optional<kb::RayCrossingCounter> counter;  // Embree parity, built with the tree
  bool counter_tried = false;
  std::mutex mutex;  // guards the tree and the cells
  std::unordered_map<uint64_t, ClearCell> cells;
};

using ShapeKey = std::tuple<const kb::Mesh*, double, double, double, double, double, double>;

ShapeKey keyOf(const kb::RayInstance& inst) {
  return {inst.mesh.get(), inst.scale.x, inst.scale.y, inst.scale.z,
          inst.mesh_origin.x, inst.mesh_origin.y, inst.mesh_origin.z};
}

/// The process-wide shapes, most recently used first; meshes are kept alive by their key's
/// owner (the shape holds a reference to the mesh so the pointer in the key stays unique).
class ShapeCache {
 public:
  std::shared_ptr<Shape> get(const kb::RayInstance& inst) {
    const ShapeKey key = keyOf(inst);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = index_.find(key);
      if (it != index_.end()) {
        order_.splice(order_.begin(), order_, it->second);
        return it->second->shape;
      }
    }
    kb::RayInstance local = inst;
    local.position = {0, 0, 0};
    local.yaw_rad = 0;
    auto shape = std::make_shared<Shape>();
    shape->body = makeBody(local);
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = index_.find(key);
    if (it != index_.end()) return it->second->shape;
    order_.push_front({key, inst.mesh, shape});
    index_[key] = order_.begin();
    while (order_.size() > kShapeCacheSize) {
      index_.erase(order_.back().key);
      order_.pop_back();
    }
    return shape;
  }

 private:
  struct Entry {
    ShapeKey key;
    std::shared_ptr<const kb::Mesh> mesh;
    std::shared_ptr<Shape> shape;
  };
  std::mutex mutex_;
  std::list<Entry> order_;
  std::map<ShapeKey, std::list<Entry>::iterator> index_;
};

ShapeCache& shapeCache() {
  static ShapeCache cache;
  return cache;
}

/// The shape's triangles, surface samples and their buckets, made once (thread-safe).
void ensureBuilt(Shape& s) {
  std::call_once(s.built, [&s] {
    buildBody(s.body);
    s.buckets = bucketSamples(s.body.samples, s.body.bounds);
  });
}

Tree& treeOf(Body& b) {
  if (!b.tree) {
    b.tree = std::make_unique<Tree>(b.triangles.cbegin(), b.triangles.cend());
    b.tree->accelerate_distance_queries();
  }
  return *b.tree;
}

bool insideAlong(Tree& t, const Point& p, const K::Vector_3 (&dirs)[3]) {
  int odd = 0;
  for (const K::Vector_3& d : dirs) {
    if (t.number_of_intersected_primitives(K::Ray_3(p, d)) % 2 == 1) ++odd;
  }
  return odd >= 2;
}

/// The shape's parity test: Embree's crossing counts where it could be built, else the tree's.
/// Caller holds s.mutex.
bool insideShape(Shape& s, Tree& t, const Point& p, const K::Vector_3 (&dirs)[3]) {
  if (!s.counter_tried) {
    s.counter_tried = true;
    std::vector<float> xyz;
    xyz.reserve(9 * s.body.triangles.size());
    for (const Triangle& tri : s.body.triangles) {
      for (int k = 0; k < 3; ++k) {
        xyz.push_back(static_cast<float>(tri.vertex(k).x()));
        xyz.push_back(static_cast<float>(tri.vertex(k).y()));
        xyz.push_back(static_cast<float>(tri.vertex(k).z()));
      }
    }
    if (auto built = kb::RayCrossingCounter::build(xyz)) s.counter.emplace(std::move(built).value());
  }
  if (!s.counter) return insideAlong(t, p, dirs);
  int odd = 0;
  for (const K::Vector_3& d : dirs) {
    if (s.counter->crossings({p.x(), p.y(), p.z()}, {d.x(), d.y(), d.z()}) % 2 == 1) ++odd;
  }
  return odd >= 2;
}

/// A stride coprime with n, about n / phi, so that k -> (k + stride) mod n visits every index.
size_t strideFor(size_t n) {
  size_t stride = static_cast<size_t>(static_cast<double>(n) * 0.618034) | 1;
  while (std::gcd(stride, n) != 1) stride += 2;
  return stride % n == 0 ? 1 : stride;
}

uint64_t cellKey(const Point& q, double size, uint64_t level) {
  auto part = [size](double v) {
    return static_cast<uint64_t>(static_cast<int64_t>(std::floor(v / size)) + (1 << 19)) & 0xfffff;
  };
  return part(q.x()) | (part(q.y()) << 20) | (part(q.z()) << 40) | (level << 60);
}

long g_cells = 0, g_points = 0, g_rays = 0;
struct Report {
  ~Report() {
    if (std::getenv("SCENESEER_LAYOUT_DEBUG"))
      std::fprintf(stderr, "posed: %ld cells, %ld points, %ld ray tests\n", g_cells, g_points, g_rays);
  }
} g_report;

/// The cell of q at one level (classified on first use). Caller holds s.mutex.
const ClearCell& cellAt(Shape& s, Tree& tree, const Point& q, int level) {
  const double size = level == 0 ? kCell : kCell / 3;
  const uint64_t key = cellKey(q, size, static_cast<uint64_t>(level));
  auto it = s.cells.find(key);
  if (it != s.cells.end()) return it->second;
  const Point centre((std::floor(q.x() / size) + 0.5) * size, (std::floor(q.y() / size) + 0.5) * size,
                     (std::floor(q.z() / size) + 0.5) * size);
  ClearCell c;
  ++g_cells;
  c.centre_distance = std::sqrt(CGAL::to_double(tree.squared_distance(centre)));
  c.half_diagonal = size * std::sqrt(3.0) / 2;
  if (c.centre_distance > c.half_diagonal + 1e-4) {
    c.clear = true;
    c.inside = insideShape(s, tree, centre, kRayDirections);
  }
  return s.cells.emplace(key, c).first->second;
}

/// The finest classified cell of q: a 5 cm cell, or when a surface crosses it, the 1.7 cm
/// cell inside it.
const ClearCell& cellOf(Shape& s, Tree& tree, const Point& q) {
  const ClearCell& coarse = cellAt(s, tree, q, 0);
  if (coarse.clear) return coarse;
  return cellAt(s, tree, q, 1);
}

}  // namespace

struct PosedMeshCollider::Impl {
  std::vector<std::shared_ptr<Shape>> shapes;
  std::map<ShapeKey, size_t> index;
};

PosedMeshCollider::PosedMeshCollider() : impl_(std::make_unique<Impl>()) {}
PosedMeshCollider::PosedMeshCollider(PosedMeshCollider&&) noexcept = default;
PosedMeshCollider& PosedMeshCollider::operator=(PosedMeshCollider&&) noexcept = default;
PosedMeshCollider::~PosedMeshCollider() = default;

size_t PosedMeshCollider::addShape(const kb::RayInstance& instance) {
  const ShapeKey key = keyOf(instance);
  auto it = impl_->index.find(key);
  if (it != impl_->index.end()) return it->second;
  impl_->shapes.push_back(shapeCache().get(instance));
  impl_->index[key] = impl_->shapes.size() - 1;
  return impl_->shapes.size() - 1;
}

size_t PosedMeshCollider::shapeCount() const { return impl_->shapes.size(); }

kb::Box3 PosedMeshCollider::shapeBounds(size_t shape) const { return impl_->shapes[shape]->body.bounds; }

size_t PosedMeshCollider::triangleCount(size_t shape) const {
  ensureBuilt(*impl_->shapes[shape]);
  return impl_->shapes[shape]->body.triangles.size();
}

double PosedMeshCollider::depthInside(size_t a, const MeshPose& pa, size_t b, const MeshPose& pb,
                                      std::optional<IgnoredLayer> ignore, double stop_above_m) {
  const Shape& A = *impl_->shapes[a];
  Shape& B = *impl_->shapes[b];
  ensureBuilt(*impl_->shapes[a]);
  ensureBuilt(B);
  if (A.body.triangles.empty() || B.body.triangles.empty()) return 0;
  std::lock_guard<std::mutex> lock(B.mutex);
  Tree& tree = treeOf(B.body);
  // a's frame to b's frame: q = R(ya - yb) p + R(-yb) (pa - pb).
  const double c = std::cos(pa.yaw_rad - pb.yaw_rad), s = std::sin(pa.yaw_rad - pb.yaw_rad);
  const double cb = std::cos(-pb.yaw_rad), sb = std::sin(-pb.yaw_rad);
  const double dx = pa.position.x - pb.position.x, dy = pa.position.y - pb.position.y;
  const double ox = cb * dx - sb * dy, oy = sb * dx + cb * dy, oz = pa.position.z - pb.position.z;
  K::Vector_3 dirs[3];
  for (int k = 0; k < 3; ++k) {
    const K::Vector_3& d = kRayDirections[k];
    dirs[k] = K::Vector_3(cb * d.x() - sb * d.y(), sb * d.x() + cb * d.y(), d.z());
  }
  const bool bounded = std::isfinite(stop_above_m);
  const kb::Box3& bb = B.body.bounds;
  double depth = 0;
  // Phase: a's points near b: the buckets of a's grid that b's bounds (in a's frame) meet.
  std::vector<uint32_t> near;
  {
    const Buckets& g = A.buckets;
    // b's frame to a's frame: the inverse rotation of (c, s) and the offset.
    double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
    for (int corner = 0; corner < 8; ++corner) {
      const double bx = (corner & 1) ? bb.max.x : bb.min.x, by = (corner & 2) ? bb.max.y : bb.min.y;
      const double bz = (corner & 4) ? bb.max.z : bb.min.z;
      const double ux = bx - ox, uy = by - oy;
      const double ax = c * ux + s * uy, ay = -s * ux + c * uy, az = bz - oz;
      lo[0] = std::min(lo[0], ax), hi[0] = std::max(hi[0], ax);
      lo[1] = std::min(lo[1], ay), hi[1] = std::max(hi[1], ay);
      lo[2] = std::min(lo[2], az), hi[2] = std::max(hi[2], az);
    }
    if (g.nx == 0) return 0;
    const int i0 = std::max(0, static_cast<int>(std::floor((lo[0] - g.origin.x) / g.cell)));
    const int j0 = std::max(0, static_cast<int>(std::floor((lo[1] - g.origin.y) / g.cell)));
    const int k0 = std::max(0, static_cast<int>(std::floor((lo[2] - g.origin.z) / g.cell)));
    const int i1 = std::min(g.nx - 1, static_cast<int>(std::floor((hi[0] - g.origin.x) / g.cell)));
    const int j1 = std::min(g.ny - 1, static_cast<int>(std::floor((hi[1] - g.origin.y) / g.cell)));
    const int k1 = std::min(g.nz - 1, static_cast<int>(std::floor((hi[2] - g.origin.z) / g.cell)));
    for (int k = k0; k <= k1; ++k)
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const size_t cell = (static_cast<size_t>(k) * g.ny + j) * g.nx + i;
          near.insert(near.end(), g.items.begin() + g.start[cell], g.items.begin() + g.start[cell + 1]);
        }
  }
  // With a stop, visit the points in a strided order: a deep point, if there is one, turns up
  // early instead of after every point of the triangles before it.
  const size_t n = near.size();
  const size_t stride = bounded && n > 64 ? strideFor(n) : 1;
  for (size_t visit = 0, k = 0; visit < n; ++visit, k = (k + stride) % n) {
    const Point& p = A.body.samples[near[k]];
    if (ignore) {
      const double wz = p.z() + pa.position.z;
      if (wz >= ignore->min_z && wz <= ignore->max_z) continue;
    }
    const Point q(c * p.x() - s * p.y() + ox, s * p.x() + c * p.y() + oy, p.z() + oz);
    if (!inBox(bb, q)) continue;
    const ClearCell& cell = cellOf(B, tree, q);
    if (cell.clear && !cell.inside) continue;
    if (cell.clear && cell.centre_distance - cell.half_diagonal > stop_above_m) {
      return cell.centre_distance - cell.half_diagonal;
    }
    ++g_points;
    const double d = std::sqrt(CGAL::to_double(tree.squared_distance(q)));
    // With a stop, only a point deeper than it matters; without one, only a deeper one.
    if (d <= (bounded ? stop_above_m : depth)) continue;
    if (!cell.clear) ++g_rays;
    if (cell.clear || insideShape(B, tree, q, dirs)) {
      depth = std::max(depth, d);
      if (depth > stop_above_m) return depth;
    }
  }
  return depth;
}

bool PosedMeshCollider::penetrates(size_t a, const MeshPose& pa, size_t b, const MeshPose& pb,
                                   double tolerance_m, std::optional<IgnoredLayer> ignore) {
  return depthInside(a, pa, b, pb, ignore, tolerance_m) > tolerance_m ||
         depthInside(b, pb, a, pa, ignore, tolerance_m) > tolerance_m;
}

}  // namespace generate
