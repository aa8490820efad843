// MeshCollider and PosedMeshCollider on CGAL's AABB tree: the only file of generate that
// includes CGAL. MeshCollider keeps world-space triangles, surface sample points and one tree
// per instance (built on first use, with its distance acceleration) for its lifetime.
// PosedMeshCollider keeps the same per shape in the shape's own frame, shared through a small
// process-wide cache (the last kShapeCacheSize shapes used), each with a cache of free cells.
#include "generate/mesh_collision.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>
#include <list>
#include <map>
#include <mutex>
#include <tuple>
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

/// Skewed directions so a ray rarely runs along an edge or through a vertex.
const K::Vector_3 kRayDirections[3] = {
    {0.0123, 0.0231, 1.0}, {1.0, 0.0311, 0.0173}, {-0.0219, 1.0, 0.0141}};

struct Body {
  std::vector<Triangle> triangles;
  std::vector<Point> samples;
  kb::Box3 bounds;
  std::unique_ptr<Tree> tree;  // built on first use
};

kb::Vec3 toWorld(const RayInstance& inst, const float* v) {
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

Body makeBody(const RayInstance& inst) {
  Body body;
  if (!inst.mesh) return body;
  const ModelMesh& m = *inst.mesh;
  double area = 0;
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    kb::Vec3 w[3];
    for (int k = 0; k < 3; ++k) w[k] = toWorld(inst, &m.positions[3 * size_t(m.indices[t + k])]);
    Triangle tri(Point(w[0].x, w[0].y, w[0].z), Point(w[1].x, w[1].y, w[1].z),
                 Point(w[2].x, w[2].y, w[2].z));
    if (tri.is_degenerate()) continue;
    for (const kb::Vec3& p : w) body.bounds.grow(p);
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
  return body;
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
    if (!b.tree) {
      b.tree = std::make_unique<Tree>(b.triangles.cbegin(), b.triangles.cend());
      b.tree->accelerate_distance_queries();
    }
    return *b.tree;
  }

  /// Majority of three ray parities.
  bool inside(Tree& t, const Point& p) const {
    int odd = 0;
    for (const K::Vector_3& d : kRayDirections) {
      if (t.number_of_intersected_primitives(K::Ray_3(p, d)) % 2 == 1) ++odd;
    }
    return odd >= 2;
  }
};

MeshCollider::MeshCollider(const std::vector<RayInstance>& instances)
    : impl_(std::make_unique<Impl>()) {
  impl_->bodies.reserve(instances.size());
  for (const RayInstance& inst : instances) impl_->bodies.push_back(makeBody(inst));
}

MeshCollider::MeshCollider(MeshCollider&&) noexcept = default;
MeshCollider& MeshCollider::operator=(MeshCollider&&) noexcept = default;
MeshCollider::~MeshCollider() = default;

size_t MeshCollider::size() const { return impl_->bodies.size(); }

kb::Box3 MeshCollider::bounds(size_t i) const { return impl_->bodies[i].bounds; }

double MeshCollider::depthInside(size_t a, size_t b, std::optional<IgnoredLayer> ignore) {
  Body& A = impl_->bodies[a];
  Body& B = impl_->bodies[b];
  if (A.triangles.empty() || B.triangles.empty() || !boxesTouch(A.bounds, B.bounds, 0)) return 0;
  Tree& tree = impl_->tree(b);
  double depth = 0;
  for (const Point& p : A.samples) {
    if (!inBox(B.bounds, p)) continue;
    if (ignore && p.z() >= ignore->min_z && p.z() <= ignore->max_z) continue;
    const double d = std::sqrt(CGAL::to_double(tree.squared_distance(p)));
    if (d <= depth) continue;  // cannot deepen the answer
    if (impl_->inside(tree, p)) depth = d;
  }
  return depth;
}

double MeshCollider::penetration(size_t a, size_t b, std::optional<IgnoredLayer> ignore) {
  return std::max(depthInside(a, b, ignore), depthInside(b, a, ignore));
}

// --- PosedMeshCollider ------------------------------------------------------------------------

namespace {

constexpr double kCell = 0.05;      // [m] edge of a cached inside/outside cell
constexpr size_t kShapeCacheSize = 256;

/// A cell no surface crosses: all of it is inside (or outside) the closed volume.
struct ClearCell {
  bool clear = false;
  bool inside = false;
  double centre_distance = 0;  // [m] from the cell's centre to the surface
};

struct Shape {
  Body body;  // in the shape's own frame
  std::mutex mutex;  // guards the tree and the cells
  std::unordered_map<uint64_t, ClearCell> cells;
};

using ShapeKey = std::tuple<const ModelMesh*, double, double, double, double, double, double>;

ShapeKey keyOf(const RayInstance& inst) {
  return {inst.mesh.get(), inst.scale.x, inst.scale.y, inst.scale.z,
          inst.mesh_origin.x, inst.mesh_origin.y, inst.mesh_origin.z};
}

/// The process-wide shapes, most recently used first; meshes are kept alive by their key's
/// owner (the shape holds a reference to the mesh so the pointer in the key stays unique).
class ShapeCache {
 public:
  std::shared_ptr<Shape> get(const RayInstance& inst) {
    const ShapeKey key = keyOf(inst);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      auto it = index_.find(key);
      if (it != index_.end()) {
        order_.splice(order_.begin(), order_, it->second);
        return it->second->shape;
      }
    }
    RayInstance local = inst;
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
    std::shared_ptr<const ModelMesh> mesh;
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

uint64_t cellKey(const Point& q) {
  auto part = [](double v) {
    return static_cast<uint64_t>(static_cast<int64_t>(std::floor(v / kCell)) + (1 << 20)) & 0x1fffff;
  };
  return part(q.x()) | (part(q.y()) << 21) | (part(q.z()) << 42);
}

/// The cell of q in shape s (classified on first use). Caller holds s.mutex.
const ClearCell& cellOf(Shape& s, Tree& tree, const Point& q) {
  const uint64_t key = cellKey(q);
  auto it = s.cells.find(key);
  if (it != s.cells.end()) return it->second;
  const Point centre((std::floor(q.x() / kCell) + 0.5) * kCell, (std::floor(q.y() / kCell) + 0.5) * kCell,
                     (std::floor(q.z() / kCell) + 0.5) * kCell);
  ClearCell c;
  c.centre_distance = std::sqrt(CGAL::to_double(tree.squared_distance(centre)));
  const double half_diagonal = kCell * std::sqrt(3.0) / 2;
  if (c.centre_distance > half_diagonal + 1e-4) {
    c.clear = true;
    c.inside = insideAlong(tree, centre, kRayDirections);
  }
  return s.cells.emplace(key, c).first->second;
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

size_t PosedMeshCollider::addShape(const RayInstance& instance) {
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
  return impl_->shapes[shape]->body.triangles.size();
}

double PosedMeshCollider::depthInside(size_t a, const MeshPose& pa, size_t b, const MeshPose& pb,
                                      std::optional<IgnoredLayer> ignore, double stop_above_m) {
  const Shape& A = *impl_->shapes[a];
  Shape& B = *impl_->shapes[b];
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
  const double half_diagonal = kCell * std::sqrt(3.0) / 2;
  const kb::Box3& bb = B.body.bounds;
  double depth = 0;
  for (const Point& p : A.body.samples) {
    if (ignore) {
      const double wz = p.z() + pa.position.z;
      if (wz >= ignore->min_z && wz <= ignore->max_z) continue;
    }
    const Point q(c * p.x() - s * p.y() + ox, s * p.x() + c * p.y() + oy, p.z() + oz);
    if (!inBox(bb, q)) continue;
    const ClearCell& cell = cellOf(B, tree, q);
    if (cell.clear && !cell.inside) continue;
    if (cell.clear && cell.centre_distance - half_diagonal > stop_above_m) {
      return cell.centre_distance - half_diagonal;
    }
    const double d = std::sqrt(CGAL::to_double(tree.squared_distance(q)));
    if (d <= depth) continue;
    if (cell.clear || insideAlong(tree, q, dirs)) {
      depth = d;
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
