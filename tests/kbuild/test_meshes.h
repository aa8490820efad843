// Builders of small furniture-like meshes for the kbuild tests, already in the canonical frame
// (metres, +Z up, front towards -Y, origin at the bottom centre of the bounding box).
//
// Every part is an axis-aligned box (24 vertices, flat normals, outward counter-clockwise
// winding) appended as a separate, closed piece, the way catalog furniture is usually built;
// flipWinding() and doubleFaces() imitate the defects of real catalogs. The *Spec structs
// give the dimensions so tests can derive their expectations from them.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "kb/geometry.h"
#include "kb/mesh.h"

namespace kbuild::test {

/// A material with just a name and a colour (opacity 1, no texture).
kb::Material plainMaterial(const char* name, std::array<float, 3> colour);

/// Appends the box [min, max] using material index material (materials are added as needed,
/// grey by default).
void appendBox(kb::Mesh& mesh, kb::Vec3 min, kb::Vec3 max, uint32_t material = 0);
/// Appends a single-sided horizontal rectangle at height z_m, wound to face up or down.
void appendQuad(kb::Mesh& mesh, kb::Vec2 min, kb::Vec2 max, double z_m, uint32_t material = 0,
                bool facing_up = true);

/// A box of the given size standing on the origin.
kb::Mesh makeBox(kb::Vec3 size_m);
/// A single-sided rectangle at height z_m (0: on the floor), centred on the origin.
kb::Mesh makeFloorPlane(double width_m, double depth_m, double z_m = 0);

struct TableSpec {
  double width_m = 1.2, depth_m = 0.8, height_m = 0.75;
  double top_thickness_m = 0.04, leg_m = 0.06;
};
/// Four square legs at the corners under a top whose upper face is at height_m.
kb::Mesh makeTable(const TableSpec& spec = {});

struct BookcaseSpec {
  int shelf_count = 3;  ///< Boards inside, the lowest one just above the plinth.
  double width_m = 0.8, depth_m = 0.3, height_m = 1.2;
  double board_m = 0.02, plinth_m = 0.06;
};
/// Two side panels, a back panel, a top board, a kick plate under the lowest shelf, and
/// shelf_count shelves with equal free spaces between them and under the top board.
kb::Mesh makeBookcase(const BookcaseSpec& spec = {});
/// Heights of the shelves' upper faces, bottom to top (not including the top board).
std::vector<double> bookcaseShelfHeights(const BookcaseSpec& spec);
/// Free height above each shelf, up to the underside of the next board.
double bookcaseShelfClearance(const BookcaseSpec& spec);
/// Covered area of one shelf (between the side panels, in front of the back panel).
double bookcaseShelfArea(const BookcaseSpec& spec);

struct ChairSpec {
  double width_m = 0.45, depth_m = 0.45;
  double seat_height_m = 0.45, seat_thickness_m = 0.05;
  double back_height_m = 0.9, back_thickness_m = 0.04;
  double leg_m = 0.04;
};
/// Four legs, a seat whose upper face is at seat_height_m, and a backrest at the back (+Y)
/// rising from the seat to back_height_m.
kb::Mesh makeChair(const ChairSpec& spec = {});

struct SofaSpec {
  double width_m = 2.0, depth_m = 0.9, height_m = 0.85;
  double base_height_m = 0.3, cushion_m = 0.15, arm_width_m = 0.2, arm_height_m = 0.6;
  double back_depth_m = 0.2;
  int cushion_count = 3;
  double cushion_gap_m = 0.01;
};
/// A base, cushion_count seat cushions with narrow gaps between them, a back and two arms.
kb::Mesh makeSofa(const SofaSpec& spec = {});
/// Height of the cushions' upper faces.
inline double sofaSeatHeight(const SofaSpec& spec) { return spec.base_height_m + spec.cushion_m; }

/// Reverses the winding (and normals) of every triangle.
void flipWinding(kb::Mesh& mesh);
/// Appends a reversed copy of every triangle over the same vertices, as two-sided exports do.
void doubleFaces(kb::Mesh& mesh);

}  // namespace kbuild::test
