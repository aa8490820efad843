// The relation predicates of ../shared/design/metrics.md, exactly as defined there: on, under,
// above, inside, next_to, near, left_of, right_of, in_front_of, behind, facing, around,
// against_wall, on_wall. All lengths in metres, in the scene frame (+Z up).
//
// Two levels: box functions that need only the boxes involved (cheap enough for a layout
// sampler to call on every candidate), and scene functions over a SceneGeometry that add what
// the definitions need from the rest of the scene (the chain of on, the walls, the camera).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "generate/scene.h"
#include "generate/scene_geometry.h"
#include "kb/oriented_box.h"

namespace generate {

/// Tolerances of metrics.md. [m, degrees]
struct RelationTolerances {
  static constexpr double kRest = 0.03;        ///< on: bottom(A) to B's top or surface
  static constexpr double kUnderSlack = 0.02;  ///< under
  static constexpr double kAboveSlack = 0.02;  ///< above
  static constexpr double kAboveGrow = 0.25;   ///< above: footprint grown by 25%
  static constexpr double kNextTo = 0.5;
  static constexpr double kNear = 1.5;
  static constexpr double kDirectional = 2.0;  ///< left/right/front/behind gap limit
  static constexpr double kFrontAngleDeg = 45;
  static constexpr double kFacingAngleDeg = 30;
  static constexpr double kWallDistance = 0.05;
  static constexpr double kWallAngleDeg = 10;
  static constexpr double kOnWallMinBottom = 0.1;
};

/// The camera's horizontal viewing direction and right axis (unit vectors on the floor).
struct ViewAxes {
  kb::Vec2 forward{0, 1};
  kb::Vec2 right{1, 0};
};
ViewAxes viewAxes(const Camera& camera);

// --- Box-level predicates (A first, B second) -------------------------------------------------

/// A rests directly on B: bottom(A) within 0.03 of top(B) or of one of `b_surfaces`' heights,
/// and A's footprint centre inside footprint(B).
bool restsOnBox(const kb::OrientedBox& a, const kb::OrientedBox& b,
                const std::vector<SupportLevel>& b_surfaces = {});
/// under without the "not on" clause: top(A) <= (B's lowest surface above bottom(A)) + 0.02,
/// or <= top(B) + 0.02 when B has none above it; A's footprint centre inside footprint(B).
bool underBox(const kb::OrientedBox& a, const kb::OrientedBox& b,
              const std::vector<SupportLevel>& b_surfaces = {});
bool aboveBox(const kb::OrientedBox& a, const kb::OrientedBox& b);
bool insideBox(const kb::OrientedBox& a, const kb::OrientedBox& b);
bool nextToBox(const kb::OrientedBox& a, const kb::OrientedBox& b);
bool nearBox(const kb::OrientedBox& a, const kb::OrientedBox& b);
bool leftOfBox(const kb::OrientedBox& a, const kb::OrientedBox& b, const ViewAxes& view);
bool rightOfBox(const kb::OrientedBox& a, const kb::OrientedBox& b, const ViewAxes& view);
/// B's front is used when b_has_front; otherwise the view decides.
bool inFrontOfBox(const kb::OrientedBox& a, const kb::OrientedBox& b, bool b_has_front,
                  const ViewAxes& view);
bool behindBox(const kb::OrientedBox& a, const kb::OrientedBox& b, bool b_has_front,
               const ViewAxes& view);
/// A's front axis points at B's centre within 30 degrees (false when A has no front).
bool facingBox(const kb::OrientedBox& a, bool a_has_front, const kb::OrientedBox& b);
/// At least two of `a` next_to B: with two, opposite within 45 degrees; with three or more,
/// every gap between consecutive directions around B's centre below 180 degrees.
bool aroundBoxes(const std::vector<kb::OrientedBox>& a, const kb::OrientedBox& b);
/// A's back face (any side face when it has no front) within 0.05 of a wall of the
/// counter-clockwise room polygon and parallel to it within 10 degrees. Returns the wall
/// (edge) index, or -1.
int againstWallIndex(const kb::OrientedBox& a, bool a_has_front, const kb::Polygon2& room);

// --- Scene-level predicates (indices into SceneGeometry::objects) ----------------------------

/// on, with the chain: A rests on B, or on some C that is on B.
bool onRelation(const SceneGeometry& g, int a, int b);
bool underRelation(const SceneGeometry& g, int a, int b);
bool againstWall(const SceneGeometry& g, int a);
/// Attached to a wall (support parent "wall", or against a wall) with bottom(A) > 0.1.
bool onWall(const SceneGeometry& g, int a);

/// The relation by its metrics.md name for instances `a` (several only matter for around) and
/// `b` (ignored, may be -1, for against_wall and on_wall). True when some instance of a (some
/// pair, for binary relations) satisfies it; nullopt for an unknown relation name.
std::optional<bool> relationHolds(const SceneGeometry& g, const std::string& relation,
                                  const std::vector<int>& a, const std::vector<int>& b);
/// True for the relations that take no b (against_wall, on_wall).
bool isUnaryRelation(const std::string& relation);

}  // namespace generate
