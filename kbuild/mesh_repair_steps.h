// The plain steps of mesh repair, internal to kbuild/mesh_repair_openmesh.cpp (which adds the
// halfedge work): welding by position and by render attributes, the filters of degenerate
// and duplicate faces, the breadth-first face order over shared edges, and the clean-up
// after faces were flipped. None needs OpenMesh; each works on plain arrays and is linear or
// n log n in the triangles.
//
// A "point" is a class of vertices welded by position; vertex_point[v] names the point of
// render vertex v. Points are numbered in order of first appearance, so results are
// deterministic.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "kb/mesh.h"

namespace kbuild::repair {

/// The point of every vertex: vertices within `tolerance` of a point's first vertex join it
/// (greedy, in index order, over a hash grid of cell `tolerance`). point_first[p] is the
/// first vertex of point p. [Units: those of the mesh]
struct PointWeld {
  std::vector<uint32_t> vertex_point;
  std::vector<uint32_t> point_first;
};
PointWeld weldPoints(const kb::Mesh& mesh, double tolerance);

/// Merges the vertices of one point that also have the same normal and UV (to 1e-4 and
/// 1e-5) and moves every vertex onto its point's first position, so seams close. Rewrites
/// positions, normals, uvs and indices; vertex_point is updated to the new vertices.
/// Returns how many vertices were merged into another.
int weldVertices(kb::Mesh& mesh, std::vector<uint32_t>& vertex_point, const PointWeld& weld);

/// Drops triangles with two corners on one point or with a height (over the longest edge)
/// below `tolerance`, then triangles whose three points and material repeat an earlier
/// triangle's, in either winding; the first one stays. Returns {degenerate, duplicate}.
std::array<int, 2> dropBadFaces(kb::Mesh& mesh, const std::vector<uint32_t>& vertex_point,
                                double tolerance);

/// The three points of each triangle.
std::vector<std::array<uint32_t, 3>> trianglePoints(const kb::Mesh& mesh,
                                                    const std::vector<uint32_t>& vertex_point);

/// Triangles in breadth-first order across edges shared by exactly two triangles (an edge
/// of three or more joins nothing), seeded from the lowest unvisited triangle; component[t]
/// counts from 0 in seed order.
struct FaceOrder {
  std::vector<uint32_t> order;
  std::vector<uint32_t> component;
  uint32_t components = 0;
};
FaceOrder breadthFirstFaces(const std::vector<std::array<uint32_t, 3>>& triangles);

/// Reverses the winding of every triangle t with flip[t] set. Where a vertex normal of such a
/// triangle points against its new winding, the corner gets a copy of the vertex with the
/// normal negated (the source's normals agreed with the wrong winding).
void flipTriangles(kb::Mesh& mesh, const std::vector<char>& flip);

/// Removes vertices no triangle uses, keeping the order of the rest.
void dropUnusedVertices(kb::Mesh& mesh);

}  // namespace kbuild::repair
