// What the editor's files share beyond the public headers: the geometry helpers of
// edit_operations.cpp (what rests on an object, carrying it along, whether a box is a free and
// supported place) and the in-place edits of edit_in_place.cpp (turn, face, recolour, put at a
// named place of the room or of a surface), which move an object only as far as is needed.
// Internal to the generate library; not installed.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "generate/editor.h"
#include "generate/scene_geometry.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate::edit_detail {

/// Ids resting on `id`, directly or through others, parents before children.
std::vector<std::string> descendantsOf(const Scene& scene, const std::string& id);
/// Moves and turns what rests on `id` along with it from `old_box` to its current box.
void carryChildrenOf(Scene& scene, const std::string& id, const kb::OrientedBox& old_box);
/// True when `box` is inside the room, over the object's current support and collides with
/// nothing (floor layers only with each other). `g` is the geometry of `scene`.
bool freePlace(const Scene& scene, const SceneGeometry& g, const std::string& id,
               const kb::OrientedBox& box);
/// What `box` would collide with, for object `self`.
std::vector<std::string> collidersOf(const Scene& scene, const SceneGeometry& g,
                                     const std::string& self, const kb::OrientedBox& box);

/// Where to put an object: a box and the support it would rest on.
struct Spot {
  kb::OrientedBox box;
  std::string parent = "floor";
  int surface = -1;
};

/// Puts object `id` at the first free spot of `goals` (tried in order), or failing that at the
/// free place nearest to the first goal within `reach_m` (same yaw and support). What rests on
/// it moves with it. Returns how far from the first goal it ended up [m]; errors name what the
/// goal collides with. `state` is unchanged on error.
kb::Result<double> putAt(EditState& state, const kb::KnowledgeBase& kb, const std::string& id,
                         const std::vector<Spot>& goals, double reach_m);

/// Turns `id` by `turn_rad` (counter-clockwise seen from above) about its own centre, keeping
/// its support; if the turned box collides, it moves the least distance (up to 0.5 m) that
/// frees it, and the message says so; else the error names what it would hit.
kb::Status turnObject(EditState& state, const kb::KnowledgeBase& kb, const std::string& id,
                      double turn_rad, EditStep& step);
/// Turns `id` in place so that its front points at `target`'s centre (as turnObject).
kb::Status faceObject(EditState& state, const kb::KnowledgeBase& kb, const std::string& id,
                      const std::string& target, EditStep& step);
/// Gives `id` a colour or material word: a KB model of the same category showing it, within
/// 15% of the current size on each axis, when one fits the same place; else the current model
/// tinted as generation tints (appearance.h). The message says which.
kb::Status recolourObject(EditState& state, const kb::KnowledgeBase& kb, const std::string& id,
                          const std::string& colour, const std::string& material, EditStep& step);
/// Puts a floor object at a place of the room: "center", "corner" (the nearest free corner,
/// back to a wall), "wall" (back to the nearest wall) or "far wall" (back to the wall farthest
/// from the viewer).
kb::Status moveToRoomPlace(EditState& state, const kb::KnowledgeBase& kb, const std::string& id,
                           const std::string& place, EditStep& step);
/// Puts `id` on `parent`'s top support surface at the centre of that surface.
kb::Status moveToSurfaceCentre(EditState& state, const kb::KnowledgeBase& kb, const std::string& id,
                               const std::string& parent, EditStep& step);

}  // namespace generate::edit_detail
