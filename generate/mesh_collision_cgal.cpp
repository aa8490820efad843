// MeshCollider on CGAL's AABB tree: the only file of generate that includes CGAL. World-space
// triangles per instance, surface sample points per instance, and one tree per instance built
// on first use (with its distance acceleration), all kept for the collider's lifetime.
#include "generate/mesh_collision.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <cmath>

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

}  // namespace generate
