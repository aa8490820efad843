// The layout sampler's internals, shared by the layout_*.cpp files (not a public header).
//
// One Layout object lays out one plan. Its phases, each in its own file:
//   layout_room.cpp       the room fitted to the content, walls, doors' and windows' reserves
//   layout_zones.cpp      roles, zones (a bed with its nightstands, seats around a focus, chairs
//                         around a table, a desk with its chair) and the placement order
//   layout_proposals.cpp  candidate placements: stated constraints, zone rules, learned
//                         relative positions, walls, uniform
//   layout_score.cpp      L = 0.25 L_obj + 0.75 L_rel plus the functional terms
//   layout_world.cpp      the mesh test (PosedMeshCollider, the evaluator's test) over placed
//                         instances, and the walkable floor grid
//   layout.cpp            the bounded search per object and the scene it returns
//
// Search per object: draw proposals, drop those failing cheap tests (room, overhang,
// clearance, reserved floor), score the rest, then validate the best first with the mesh test
// and the walkable floor until one passes. The whole layout has an iteration and a time budget.
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "generate/furniture_roles.h"
#include "generate/layout.h"
#include "generate/mesh_collision.h"
#include "generate/relations.h"
#include "generate/relpos_index.h"
#include "generate/scene_geometry.h"
#include "kb/priors.h"

namespace generate::layout_detail {

using kb::kPi;
/// Layout's mesh tolerance: a little stricter than the evaluator's 0.01 m.
constexpr double kMeshTolerance = 0.008;
/// Floor coverings are flattened to at most this, so nothing standing on the floor can reach
/// into one by more than the evaluator's tolerance. [m]
constexpr double kCoveringThickness = 0.008;
/// Footprints reaching into each other further than this are not tested mesh by mesh unless one
/// fits under the other's raised surface: no tuck goes this deep. [m]
constexpr double kDeepOverlap = 0.35;

struct Wall {
  kb::Vec2 a, b, inward, along;
  double length = 0;
};

struct Surface {
  kb::Polygon2 world;  ///< Outline in the world.
  double z = 0;        ///< World height.
  double clearance = 1e9;
  bool interior = false;
  int index = -1;  ///< Model surface index, -1 for a box top.
};

struct Placement {
  kb::OrientedBox box;
  int surface = -1;
  int wall = -1;
};

enum class ZoneKind { Sleep, Seating, Dining, Work };

/// Objects that belong together, laid out as a unit: the anchor first, then the members.
struct Zone {
  ZoneKind kind = ZoneKind::Seating;
  int anchor = -1;   ///< Bed, focus (tv stand, fireplace) or main seat, table, desk.
  int focus = -1;    ///< Seating: what the seats face (tv stand, television, fireplace), or -1.
  int main_seat = -1;  ///< Seating: the largest sofa (or armchair).
  int centre = -1;   ///< Seating: the coffee table, or -1.
  std::vector<int> members;  ///< In placement order, the anchor excluded.
};

/// How an object uses the floor, for the walkable grid (walkable.h's roles).
enum class FloorUse { None, Front, LongSides, Seat, Table, Nightstand, Door };

/// Layout's own view of one planned object.
struct Item {
  FurnitureRole role = FurnitureRole::Other;
  kb::Vec3 size;             ///< The plan's size; floor coverings flattened.
  bool has_front = true;
  bool wall_affine = false;  ///< Prefers its back to a wall.
  bool wall_strict = false;  ///< Only against a wall (wardrobes, tv stands, doors...).
  int zone = -1;
  int slot = 0, slots = 1;   ///< Its place among the zone members of its kind.
  int shape = -1;            ///< PosedMeshCollider shape.
  FloorUse use = FloorUse::None;
};

/// A region of the floor kept free of obstacles: a door's swing, the floor in front of a
/// window (only for objects rising above `max_top_m`).
struct Reserve {
  kb::OrientedBox box;
  double max_top_m = 0;  ///< Objects whose top stays at or below this may stand in it.
  int owner = -1;
};

struct Candidate {
  Placement placement;
  double score = 0;
};

/// The walkable floor at a coarse raster, updated as objects are placed: walkable.h's rules
/// (room eroded by the walker's radius, obstacle footprints grown by it, flat coverings walked
/// on, access strips 0.05-0.25 m out, seats at tables and nightstands by beds exempt).
class FloorGrid {
 public:
  void build(const kb::Polygon2& room, double cell_m, double walker_radius_m);
  /// Adds (+1) or removes (-1) an obstacle footprint.
  void cover(const kb::OrientedBox& box, int delta);
  struct Judgement {
    double navigability = 1;
    bool door_reached = true;
    std::vector<double> access;  ///< Per object asked about: usable share of its strip.
  };
  /// Labels the free floor and judges the access strips of `users` (boxes with their use;
  /// `exempt(a, b)` says whether b may stand at a's strip) and whether some door's
  /// surroundings (box grown 0.35 m) touch the largest region.
  struct User {
    kb::OrientedBox box;
    FloorUse use = FloorUse::None;
    int id = -1;
  };
  Judgement judge(const std::vector<User>& users, const std::vector<kb::OrientedBox>& doors,
                  const std::vector<std::pair<int, kb::OrientedBox>>& obstacles,
                  const std::function<bool(int, int)>& exempt);

 private:
  double x0_ = 0, y0_ = 0, cell_ = 0.03, radius_ = 0.1;
  int nx_ = 0, ny_ = 0;
  std::vector<unsigned char> room_;
  std::vector<unsigned short> covered_;
  std::vector<int> label_;
  std::vector<size_t> stack_;
  size_t at(int i, int j) const { return static_cast<size_t>(j) * nx_ + i; }
  double cx(int i) const { return x0_ + (i + 0.5) * cell_; }
  double cy(int j) const { return y0_ + (j + 0.5) * cell_; }
  template <typename F>
  void forCells(const kb::OrientedBox& b, double radius, F f) const;
  double stripShare(const User& u, int side, int largest,
                    const std::vector<std::pair<int, kb::OrientedBox>>& obstacles,
                    const std::function<bool(int, int)>& exempt) const;
};

/// One cached relative-position prior with its k-d tree.
struct RelPosPrior {
  kb::RelPosAnswer answer;
  std::shared_ptr<const RelPosIndex> index;
};

class Layout {
 public:
  Layout(const ScenePlan& plan, const kb::KnowledgeBase& kb, const LayoutOptions& options,
         std::mt19937_64& rng);
  Scene run();

  // --- layout.cpp: search and output ----------------------------------------------------------
  void placeTree(int i, std::vector<std::string>& warnings);
  bool rehomeChildren(int i, std::vector<std::string>& warnings);
  bool placeWithoutInferredParent(int i, std::vector<std::string>& warnings);
  void reportUnreached(std::vector<std::string>& warnings) const;
  bool place(int i);
  bool overBudget() const;
  double spentMs() const;
  void commit(int i, const Placement& p);
  Scene output(std::vector<std::string> warnings) const;
  void unmetWarnings(std::vector<std::string>& warnings) const;

  // --- layout_room.cpp ------------------------------------------------------------------------
  Room fitRoom() const;
  void buildWalls();
  int nearestWall(kb::Vec2 p) const;
  bool insideRoom(const kb::OrientedBox& box) const;
  bool inReserve(int i, const kb::OrientedBox& box) const;
  /// Something placed rises above the window's sill within 0.55 m in front of it.
  bool windowBlocked(const kb::OrientedBox& window) const;
  void addReserves(int i, const Placement& p);
  double cornerDistance(const kb::OrientedBox& box) const;

  // --- layout_zones.cpp -----------------------------------------------------------------------
  void classify();
  void keepHeadRoomUnderCeilingObjects();
  void planZones();
  std::vector<int> rootOrder() const;
  bool hasFront(const PlannedObject& o) const;

  // --- layout_proposals.cpp -------------------------------------------------------------------
  std::optional<Placement> propose(int i, const std::vector<Surface>& surfaces);
  std::optional<kb::OrientedBox> floorProposal(int i);
  std::optional<Placement> wallProposal(int i);
  void fitAcross(kb::OrientedBox& box, const Surface& s) const;
  std::optional<kb::OrientedBox> constraintProposal(int i, double z);
  std::optional<kb::OrientedBox> inverseProposal(int i, double z);
  std::optional<kb::OrientedBox> priorProposal(int i, double z);
  std::optional<kb::OrientedBox> zoneProposal(int i);
  std::optional<kb::OrientedBox> againstWall(int i, double z);
  kb::OrientedBox againstWallBox(int i, int wall, double u, double bottom) const;
  kb::OrientedBox uniformFloorBox(int i);
  std::optional<kb::OrientedBox> surfaceProposal(int i, const Surface& s);
  int randomWall();
  kb::Vec2 randomFloorPoint();
  double uniform(double lo, double hi);
  std::vector<Surface> surfacesOf(int p) const;
  const Surface* drawSurface(int i, const std::vector<Surface>& surfaces);
  // Zone rules: where a member goes about its anchor.
  std::optional<kb::OrientedBox> nightstandBox(int i, const Zone& z, int side) const;
  std::optional<kb::OrientedBox> seatAtTableBox(int i, int table, int slot, int slots, double tuck) const;
  std::optional<kb::OrientedBox> deskChairBox(int i, int desk, double tuck, double shift) const;
  std::optional<kb::OrientedBox> seatingBox(int i, const Zone& z);
  std::optional<kb::OrientedBox> coveringBox(int i, const Zone& z);

  // --- layout_score.cpp -----------------------------------------------------------------------
  double score(int i, const Placement& p, const Surface* surface);
  double relationScore(int i, const Placement& p, const Surface* surface, int& count);
  double priorScore(int i, const kb::OrientedBox& box, int ref, const char* relation);
  double functionalScore(int i, const Placement& p);
  double memberRoom(int i, const Placement& p) const;
  const RelPosPrior& relpos(int i, int ref, const char* relation);
  bool holds(const PlannedConstraint& c, int i, const kb::OrientedBox& box) const;
  char role(const PlannedConstraint& c, int i) const;
  bool descendantOf(int d, int i) const;
  int nearestSibling(int i, const kb::OrientedBox& box) const;
  std::optional<kb::OrientedBox> besideBox(Relation relation, const kb::Vec3& size,
                                           const kb::OrientedBox& b) const;
  bool roomBeside(const PlannedConstraint& c, int i, const Placement& p, const Surface* surface) const;
  bool roomAround(const PlannedConstraint& c, const Placement& p) const;
  bool proxyFits(const kb::OrientedBox& proxy, int except) const;

  // --- layout_world.cpp -----------------------------------------------------------------------
  void loadShapes();
  bool meshFree(int i, const kb::OrientedBox& box);
  /// a's box fits below b's lowest support surface more than 0.3 m up (a bin under a desk).
  bool fitsUnderRaised(int a, const kb::OrientedBox& a_box, int b, const kb::OrientedBox& b_box) const;
  std::optional<IgnoredLayer> contactLayer(int child, const kb::OrientedBox& child_box) const;
  bool floorObstacle(int i, const kb::OrientedBox& box) const;
  /// 2 when the walkable floor takes the candidate as it is, 1 when only by the relaxed rule
  /// (navigability may drop to 0.85, access strips to half free), 0 when not at all.
  int floorVerdict(int i, const kb::OrientedBox& box);
  FloorUse floorUse(FurnitureRole role) const;
  bool mayStandAt(int a, const kb::OrientedBox& a_box, int b, const kb::OrientedBox& b_box) const;

  // --- state ------------------------------------------------------------------------------------
  ScenePlan plan_;  ///< A copy: a child of an inferred support that found no room is re-parented.
  const kb::KnowledgeBase& kb_;
  const LayoutOptions& options_;
  std::mt19937_64& rng_;
  const kb::Priors* priors_ = nullptr;
  bool functional_ = false;  ///< Zones and functional rules (placement-prior conditions).
  bool debug_ = false;  ///< SCENESEER_LAYOUT_DEBUG: say on stderr why candidates fail.
  Room room_;
  std::vector<Wall> walls_;
  Camera camera_;
  ViewAxes view_;
  std::vector<Item> items_;
  std::vector<Zone> zones_;
  std::vector<std::optional<Placement>> placed_;
  std::vector<std::vector<int>> children_;
  std::set<int> reached_;  ///< Objects a support tree reached, placed or reported.
  std::vector<Reserve> reserves_;
  std::vector<double> p_interior_;  ///< Per object: P_surf_sup(up-interior), -1 until read.
  std::map<std::string, RelPosPrior> relpos_;
  PosedMeshCollider collider_;
  FloorGrid floor_;
  double room_scale_ = 1;  ///< Growth of the fitted room's area on a retry.
  double floor_nav_ = 1;  ///< Navigability of the floor as placed so far.
  std::vector<double> floor_access_;  ///< Per object: access share as placed so far (-1 none).
  // Budget.
  double start_ms_ = 0;  ///< CPU time at the start. [ms]
  long proposals_used_ = 0;
  int objects_left_ = 0;
  int left_out_ = 0;  ///< Floor objects that found no room (not for lack of time).
  double time_shapes_ = 0, time_propose_ = 0, time_mesh_ = 0, time_floor_ = 0;  ///< [ms] for debugging
  std::map<std::string, std::pair<int, double>> mesh_pairs_;  ///< debug: tests and [ms] by category pair
};

}  // namespace generate::layout_detail
