// The geometry the relation predicates and plausibility rates look at: every instance as a
// world-space oriented box with its support surfaces in world coordinates, the room outline and
// the viewpoint; plus the polygon triangulation the renderer and GLB writer share (the other
// polygon routines are kb/polygon.h's).
//
// Built once per scene (one KB read per distinct model) and then queried many times; during
// layout a generator may also build BoxObjects by hand and call the predicates directly.
#pragma once

#include <string>
#include <vector>

#include "generate/scene.h"
#include "kb/geometry.h"
#include "kb/knowledge_base.h"
#include "kb/oriented_box.h"
#include "kb/polygon.h"
#include "kb/result.h"

namespace generate {

/// One support surface of an instance, in the world. [m]
struct SupportLevel {
  double z_m = 0;                 ///< World height of the surface.
  std::vector<kb::Vec2> polygon;  ///< World outline, counter-clockwise.
  bool interior = false;          ///< Covered by the object's own geometry (a shelf).
};

/// An instance as the predicates see it.
struct BoxObject {
  std::string id;
  std::string category;
  std::string model_id;
  /// The KB's category of the model instanced (what the evaluator matches), or `category`
  /// when there is no model or no KB.
  std::string model_category;
  /// No real model: no model id, a model the KB does not have, or a procedural stand-in.
  bool stand_in = true;
  kb::OrientedBox box;
  bool has_front = true;
  std::string support_parent = "floor";  ///< "floor", "wall", "ceiling" or an object id.
  int parent_index = -1;                 ///< Index of the parent in SceneGeometry::objects.
  int support_surface = -1;              ///< Index into the parent's surfaces, or -1.
  /// The instance's own support surfaces (its model's, scaled to the instance), bottom to top.
  /// Without a model: none (the box top still counts as a resting place).
  std::vector<SupportLevel> surfaces;
};

struct SceneGeometry {
  std::vector<BoxObject> objects;  ///< Same order as Scene::objects.
  kb::Polygon2 room;               ///< Counter-clockwise. [m]
  double room_height_m = 2.6;
  Camera camera;  ///< The scene's camera, or Camera{} when it has none.

  /// Index of the object with this id, or -1.
  int indexOf(const std::string& id) const;
  /// True when `ancestor` is a (transitive) support parent of `index`.
  bool supportedBy(int index, int ancestor) const;
};

/// Builds the geometry of a scene. With a KB, each instance's support surfaces come from its
/// model (heights scaled by size_m.z / model height, outlines by the horizontal ratios, then
/// placed by the instance's yaw and position); models missing from the KB leave the instance
/// without surfaces. kb may be null. Errors: a KB read failure.
kb::Result<SceneGeometry> sceneGeometry(const Scene& scene, const kb::KnowledgeBase* kb);

/// The object's front direction on the floor: (sin yaw, -cos yaw).
kb::Vec2 frontDirection(const kb::OrientedBox& box);
/// Centre of the box (its middle, not its bottom). [m]
kb::Vec3 boxCentre(const kb::OrientedBox& box);

/// Triangles of a simple counter-clockwise polygon by ear clipping: index triples into it.
/// Returns fewer triangles for a degenerate polygon, never out-of-range indices.
std::vector<int> triangulatePolygon(const kb::Polygon2& polygon);

}  // namespace generate
