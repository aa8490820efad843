// repairMesh() and collisionMesh() on OpenMesh: the only file of the project that includes
// it. Triangles go into a TriMesh (double precision) in breadth-first order over shared
// edges, so each one after the first of a component meets an edge already there: as given
// when its halfedges are free, reversed when only the opposite ones are (it was flipped),
// else as separate geometry with vertices of its own (a non-manifold face). add_face's own
// checks are mirrored first, so OpenMesh never has to refuse a face (its refusals would
// print); its logging is switched off once all the same.
//
// Decimation is OpenMesh's DecimaterT: ModQuadricT gives the priority, ModNormalFlippingT
// forbids fold-overs, and a small module of ours bounds how far each removed vertex lies from
// the faces that replace its fan (ModHausdorffT, which keeps every removed point, made the
// catalog's decimation 2.5 times slower); one vertex at each extreme of the bounding box is
// locked. The mesh type compiles its own collapse test: Debian's libOpenMeshCore is built with
// assertions on, and its is_collapse_ok (string compares of property types on every status
// access) took half of the decimation time. Exceptions from OpenMesh are caught here.
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModNormalFlippingT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>
#include <algorithm>
#include <cmath>
#include <exception>
#include <mutex>

#include "kbuild/mesh_repair.h"
#include "mesh_repair_steps.h"

namespace kbuild {

namespace {

struct Traits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
};
using VertexHandle = OpenMesh::VertexHandle;
using HalfedgeHandle = OpenMesh::HalfedgeHandle;

/// OpenMesh's triangle mesh with the two connectivity queries the decimater asks most,
/// compiled here without the library's assertions (they hide the library's own).
class OmMesh : public OpenMesh::TriMesh_ArrayKernelT<Traits> {
 public:
  /// TriConnectivity::is_collapse_ok: the edge and its ends alive, neither wing a triangle
  /// with two boundary edges, the wings distinct, the one-rings of v0 and v1 sharing only the
  /// wing vertices (the link condition), and no interior edge between boundary vertices.
  bool is_collapse_ok(HalfedgeHandle v0v1) {
    if (status(edge_handle(v0v1)).deleted()) return false;
    const HalfedgeHandle v1v0 = opposite_halfedge_handle(v0v1);
    const VertexHandle v0 = to_vertex_handle(v1v0), v1 = to_vertex_handle(v0v1);
    if (status(v0).deleted() || status(v1).deleted()) return false;
    VertexHandle vl, vr;
    if (!wing(v0v1, vl) || !wing(v1v0, vr) || vl == vr) return false;
    for (VertexHandle v : vv_range(v0)) status(v).set_tagged(false);
    for (VertexHandle v : vv_range(v1)) status(v).set_tagged(true);
    for (VertexHandle v : vv_range(v0)) {
      if (status(v).tagged() && v != vl && v != vr) return false;
    }
    return !(is_boundary(v0) && is_boundary(v1) && !is_boundary(v0v1) && !is_boundary(v1v0));
  }

  /// The halfedge from a to b, or an invalid one.
  HalfedgeHandle find_halfedge(VertexHandle a, VertexHandle b) const {
    for (HalfedgeHandle h : voh_range(a)) {
      if (to_vertex_handle(h) == b) return h;
    }
    return HalfedgeHandle();
  }

 private:
  /// The tip of the triangle left of h (invalid on a boundary); false when both of its other
  /// edges are boundary edges.
  bool wing(HalfedgeHandle h, VertexHandle& tip) const {
    if (is_boundary(h)) return true;
    const HalfedgeHandle h1 = next_halfedge_handle(h), h2 = next_halfedge_handle(h1);
    tip = to_vertex_handle(h1);
    return !(is_boundary(opposite_halfedge_handle(h1)) &&
             is_boundary(opposite_halfedge_handle(h2)));
  }
};

/// Squared distance from p to the triangle (a, b, c), by the region of its closest point.
double distanceToTriangleSquared(const OpenMesh::Vec3d& p, const OpenMesh::Vec3d& a,
                                 const OpenMesh::Vec3d& b, const OpenMesh::Vec3d& c) {
  const OpenMesh::Vec3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = OpenMesh::dot(ab, ap), d2 = OpenMesh::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return ap.sqrnorm();
  const OpenMesh::Vec3d bp = p - b;
  const double d3 = OpenMesh::dot(ab, bp), d4 = OpenMesh::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return bp.sqrnorm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (ap - ab * (d1 / (d1 - d3))).sqrnorm();
  const OpenMesh::Vec3d cp = p - c;
  const double d5 = OpenMesh::dot(ab, cp), d6 = OpenMesh::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return cp.sqrnorm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (ap - ac * (d2 / (d2 - d6))).sqrnorm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    return (bp - (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))).sqrnorm();
  }
  const double denominator = 1 / (va + vb + vc);
  return (ap - ab * (vb * denominator) - ac * (vc * denominator)).sqrnorm();
}

/// A binary decimation module: a collapse is legal when the vertex it removes lies within
/// max_deviation of the faces that replace its fan (v0 moved onto v1). Each collapse is
/// bounded, not the sum of them; with the quadric priority that keeps the surface close.
template <class MeshT>
class ModVertexDeviationT : public OpenMesh::Decimater::ModBaseT<MeshT> {
 public:
  DECIMATING_MODULE(ModVertexDeviationT, MeshT, VertexDeviation);
  explicit ModVertexDeviationT(MeshT& mesh) : Base(mesh, true) {}
  void set_max_deviation(double metres) { max_squared_ = metres * metres; }

  float collapse_priority(const CollapseInfo& ci) override {
    const Mesh& m = Base::mesh();
    bool covered = false;
    for (auto f : m.vf_range(ci.v0)) {
      if (f == ci.fl || f == ci.fr) continue;
      OpenMesh::Vec3d corner[3];
      size_t k = 0;
      for (auto v : m.fv_range(f)) corner[k++] = v == ci.v0 ? ci.p1 : m.point(v);
      if (distanceToTriangleSquared(ci.p0, corner[0], corner[1], corner[2]) <= max_squared_) {
        covered = true;
        break;
      }
    }
    return covered ? float(Base::LEGAL_COLLAPSE) : float(Base::ILLEGAL_COLLAPSE);
  }

 private:
  double max_squared_ = 0;
};

void silenceOpenMesh() {
  static std::once_flag once;
  std::call_once(once, [] {
    omerr().disable();
    omlog().disable();
    omout().disable();
  });
}

/// Whether add_face(v) succeeds: each corner on the boundary (or isolated), each directed
/// edge new or a boundary halfedge, and, where two edges exist but do not follow each other,
/// a free gap elsewhere round their vertex for the patch to be relinked into.
bool canAddFace(const OmMesh& m, const std::array<VertexHandle, 3>& v) {
  HalfedgeHandle he[3];
  for (size_t i = 0; i < 3; ++i) {
    if (!m.is_boundary(v[i])) return false;
    he[i] = m.find_halfedge(v[i], v[(i + 1) % 3]);
    if (he[i].is_valid() && !m.is_boundary(he[i])) return false;
  }
  for (size_t i = 0; i < 3; ++i) {
    const HalfedgeHandle inner_prev = he[i], inner_next = he[(i + 1) % 3];
    if (!inner_prev.is_valid() || !inner_next.is_valid()) continue;
    if (m.next_halfedge_handle(inner_prev) == inner_next) continue;
    HalfedgeHandle boundary_prev = m.opposite_halfedge_handle(inner_next);
    do {
      boundary_prev = m.opposite_halfedge_handle(m.next_halfedge_handle(boundary_prev));
    } while (!m.is_boundary(boundary_prev) || boundary_prev == inner_prev);
    if (m.next_halfedge_handle(boundary_prev) == inner_next) return false;
  }
  return true;
}

/// Triangles (as points) in OpenMesh, added in `order`.
struct HalfedgeBuild {
  OmMesh mesh;
  std::vector<OmMesh::FaceHandle> face;  ///< Per triangle.
  std::vector<char> reversed;            ///< Per triangle: added with the winding reversed.
  std::vector<char> apart;               ///< Per triangle: separate geometry (non-manifold).
  int apart_count = 0;
};

void buildHalfedgeMesh(const std::vector<OpenMesh::Vec3d>& points,
                       const std::vector<std::array<uint32_t, 3>>& triangles,
                       const repair::FaceOrder& order, HalfedgeBuild& b) {
  silenceOpenMesh();
  b.face.assign(triangles.size(), OmMesh::FaceHandle());
  b.reversed.assign(triangles.size(), 0);
  b.apart.assign(triangles.size(), 0);
  std::vector<VertexHandle> vertex(points.size());
  auto point = [&](uint32_t p) {
    if (!vertex[p].is_valid()) vertex[p] = b.mesh.add_vertex(points[p]);
    return vertex[p];
  };
  for (uint32_t t : order.order) {
    const std::array<uint32_t, 3>& tri = triangles[t];
    const std::array<VertexHandle, 3> given{point(tri[0]), point(tri[1]), point(tri[2])};
    const std::array<VertexHandle, 3> flipped{given[0], given[2], given[1]};
    if (canAddFace(b.mesh, given)) b.face[t] = b.mesh.add_face(given[0], given[1], given[2]);
    if (!b.face[t].is_valid() && canAddFace(b.mesh, flipped)) {
      b.face[t] = b.mesh.add_face(flipped[0], flipped[1], flipped[2]);
      b.reversed[t] = b.face[t].is_valid();
    }
    if (!b.face[t].is_valid()) {
      b.face[t] =
          b.mesh.add_face(b.mesh.add_vertex(points[tri[0]]), b.mesh.add_vertex(points[tri[1]]),
                          b.mesh.add_vertex(points[tri[2]]));
      b.apart[t] = 1;
      ++b.apart_count;
    }
  }
}

/// Per component: whether to reverse all of it. A closed component (no boundary halfedge)
/// must enclose a positive volume; an open one keeps the winding most of its faces came with.
std::vector<char> componentsToReverse(const HalfedgeBuild& b, const repair::FaceOrder& order) {
  const size_t n = order.components;
  std::vector<char> open(n, 0);
  std::vector<double> volume(n, 0);
  std::vector<int> faces(n, 0), reversed(n, 0);
  std::vector<OpenMesh::Vec3d> origin(n);
  std::vector<char> has_origin(n, 0);
  for (size_t t = 0; t < b.face.size(); ++t) {
    if (b.apart[t]) continue;
    const uint32_t c = order.component[t];
    OpenMesh::Vec3d p[3];
    size_t k = 0;
    for (HalfedgeHandle h : b.mesh.fh_range(b.face[t])) {
      if (b.mesh.is_boundary(b.mesh.opposite_halfedge_handle(h))) open[c] = 1;
      p[k++] = b.mesh.point(b.mesh.to_vertex_handle(h));
    }
    if (!has_origin[c]) origin[c] = p[0], has_origin[c] = 1;
    volume[c] +=
        OpenMesh::dot(p[0] - origin[c], OpenMesh::cross(p[1] - origin[c], p[2] - origin[c]));
    ++faces[c];
    reversed[c] += b.reversed[t];
  }
  std::vector<char> out(n, 0);
  for (size_t c = 0; c < n; ++c) out[c] = open[c] ? 2 * reversed[c] > faces[c] : volume[c] < 0;
  return out;
}

OpenMesh::Vec3d toPoint(const kb::Vec3& p) { return {p.x, p.y, p.z}; }

/// The welded points of a mesh and its triangles on them, in breadth-first order.
struct PointMesh {
  std::vector<OpenMesh::Vec3d> points;
  std::vector<std::array<uint32_t, 3>> triangles;
  repair::FaceOrder order;
};

PointMesh pointMesh(const kb::Mesh& mesh, const std::vector<uint32_t>& vertex_point, size_t points) {
  PointMesh out;
  out.points.resize(points);
  for (size_t v = 0; v < mesh.vertexCount(); ++v)
    out.points[vertex_point[v]] = toPoint(mesh.vertex(v));
  out.triangles = repair::trianglePoints(mesh, vertex_point);
  out.order = repair::breadthFirstFaces(out.triangles);
  return out;
}

double diagonal(const kb::Mesh& mesh) {
  const kb::Vec3 size = mesh.bounds().size();
  return kb::length(size);
}

/// Orients the triangles of `mesh` (see the file comment); fills the orientation counts.
void orient(kb::Mesh& mesh, const std::vector<uint32_t>& vertex_point, size_t points,
            MeshRepairCounts& counts) {
  const PointMesh pm = pointMesh(mesh, vertex_point, points);
  HalfedgeBuild b;
  buildHalfedgeMesh(pm.points, pm.triangles, pm.order, b);
  const std::vector<char> reverse = componentsToReverse(b, pm.order);
  std::vector<char> flip(pm.triangles.size(), 0);
  for (size_t t = 0; t < flip.size(); ++t) {
    flip[t] = !b.apart[t] && (b.reversed[t] != reverse[pm.order.component[t]]);
    counts.faces_flipped += flip[t];
  }
  counts.nonmanifold_faces = b.apart_count;
  counts.components = static_cast<int>(pm.order.components);
  repair::flipTriangles(mesh, flip);
}

/// Locks one vertex at each of the six extremes of the bounding box.
void lockExtremes(OmMesh& m) {
  VertexHandle low[3], high[3];
  for (VertexHandle v : m.vertices()) {
    const OpenMesh::Vec3d& p = m.point(v);
    for (int c = 0; c < 3; ++c) {
      if (!low[c].is_valid() || p[c] < m.point(low[c])[c]) low[c] = v;
      if (!high[c].is_valid() || p[c] > m.point(high[c])[c]) high[c] = v;
    }
  }
  for (int c = 0; c < 3; ++c) {
    if (low[c].is_valid()) m.status(low[c]).set_locked(true);
    if (high[c].is_valid()) m.status(high[c]).set_locked(true);
  }
}

void decimate(OmMesh& m, const CollisionMeshOptions& options) {
  using Decimater = OpenMesh::Decimater::DecimaterT<OmMesh>;
  m.update_face_normals();
  lockExtremes(m);
  Decimater decimater(m);
  OpenMesh::Decimater::ModQuadricT<OmMesh>::Handle quadric;
  OpenMesh::Decimater::ModNormalFlippingT<OmMesh>::Handle normals;
  ModVertexDeviationT<OmMesh>::Handle deviation;
  decimater.add(quadric);
  decimater.add(normals);
  decimater.add(deviation);
  decimater.module(quadric).unset_max_err();
  decimater.module(normals).set_max_normal_deviation(options.max_normal_turn_deg);
  decimater.module(deviation).set_max_deviation(options.max_deviation_m);
  if (!decimater.initialize()) return;
  decimater.decimate_to_faces(0, static_cast<size_t>(std::max(1, options.target_triangles)));
  m.garbage_collection();
}

kb::Mesh meshOf(const OmMesh& m) {
  kb::Mesh out;
  out.positions.reserve(3 * m.n_vertices());
  for (VertexHandle v : m.vertices()) {
    const OpenMesh::Vec3d& p = m.point(v);
    out.positions.insert(out.positions.end(), {static_cast<float>(p[0]), static_cast<float>(p[1]),
                                               static_cast<float>(p[2])});
  }
  for (OmMesh::FaceHandle f : m.faces()) {
    for (VertexHandle v : m.fv_range(f)) out.indices.push_back(static_cast<uint32_t>(v.idx()));
  }
  out.triangle_material.assign(out.triangleCount(), 0);
  out.materials.emplace_back().name = "collision";
  return out;
}

}  // namespace

MeshRepairCounts repairMesh(kb::Mesh& mesh) {
  MeshRepairCounts counts;
  counts.triangles_before = counts.triangles_after = static_cast<int>(mesh.triangleCount());
  const double tolerance = kWeldToleranceFraction * diagonal(mesh);
  if (mesh.triangleCount() == 0 || !(tolerance > 0) || !std::isfinite(tolerance)) return counts;

  // Weld, then drop what has no area or repeats.
  const repair::PointWeld weld = repair::weldPoints(mesh, tolerance);
  std::vector<uint32_t> vertex_point = weld.vertex_point;
  counts.vertices_welded = repair::weldVertices(mesh, vertex_point, weld);
  const std::array<int, 2> dropped = repair::dropBadFaces(mesh, vertex_point, tolerance);
  counts.degenerate_faces = dropped[0];
  counts.duplicate_faces = dropped[1];

  // Orient on the halfedge structure; OpenMesh failing leaves the winding as it came.
  try {
    orient(mesh, vertex_point, weld.point_first.size(), counts);
  } catch (const std::exception&) {
    counts.faces_flipped = counts.nonmanifold_faces = 0;
  }
  repair::dropUnusedVertices(mesh);
  counts.triangles_after = static_cast<int>(mesh.triangleCount());
  return counts;
}

kb::Result<std::optional<kb::Mesh>> collisionMesh(const kb::Mesh& repaired,
                                              const CollisionMeshOptions& options) {
  const int64_t triangles = static_cast<int64_t>(repaired.triangleCount());
  if (triangles <= options.threshold_triangles) return std::optional<kb::Mesh>();
  const double tolerance = kWeldToleranceFraction * diagonal(repaired);
  if (!(tolerance > 0) || !std::isfinite(tolerance)) return std::optional<kb::Mesh>();
  try {
    const repair::PointWeld weld = repair::weldPoints(repaired, tolerance);
    const PointMesh pm = pointMesh(repaired, weld.vertex_point, weld.point_first.size());
    HalfedgeBuild b;
    buildHalfedgeMesh(pm.points, pm.triangles, pm.order, b);
    decimate(b.mesh, options);
    kb::Mesh out = meshOf(b.mesh);
    if (static_cast<int64_t>(out.triangleCount()) >= triangles) return std::optional<kb::Mesh>();
    return std::optional<kb::Mesh>(std::move(out));
  } catch (const std::exception& e) {
    return kb::fail(std::string("collision mesh: OpenMesh failed: ") + e.what());
  }
}

}  // namespace kbuild
