// The scene model: one furnished room with its object instances, the paper's semantic layout
// attributes of each (support parent, support surface, attachment side, position, orientation,
// scale), a camera and where the scene came from. generate builds and edits it, kbuild mines it
// (through an adapter to its corpus model), and kb/scene_json.h reads and writes it.
//
// This is the in-memory form of schema/scene.schema.json (docs/scene_format.md): metres,
// +Z up, an object's position is the world position of the centre of its bottom face, its
// yaw turns its canonical frame (front towards -Y) counter-clockwise seen from above, and
// size_m is its extent along its own X, Y, Z after scaling. A support parent is named by its
// id, as in the file ("floor", "wall", "ceiling" or another object's id), never by an index,
// so that inserting or removing objects leaves the other references valid.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "kb/geometry.h"
#include "kb/model_record.h"
#include "kb/oriented_box.h"

namespace kb {

struct SceneObject {
  std::string id;        ///< Unique in the scene: "<category>-<n>" ("chair-2").
  std::string category;  ///< Project taxonomy category.
  std::string label;     ///< The word the user wrote when it is not the category ("couch").
  std::string model_id;  ///< KB model instanced here; empty for a plain stand-in box.
  std::vector<std::string> attributes;  ///< Colour, material, size and other modifiers.

  Vec3 position_m;     ///< World position of the bottom-face centre. [m]
  double yaw_rad = 0;  ///< Rotation about +Z; 0 = front facing -Y. [rad]
  Vec3 size_m;         ///< Extent along own X, Y, Z after scaling. [m]
  double scale = 1;    ///< Uniform scale applied to the model's own size.
  bool has_front = true;

  /// A tint over the model's materials ("" for none): the colour word and its RGB (sRGB in
  /// [0, 1]), and/or a material word whose typical colour was applied.
  std::string tint_colour;
  std::array<double, 3> tint_rgb{0, 0, 0};
  std::string tint_material;
  /// Who made the model and under which licence (empty for stand-ins and unknown models).
  std::string model_name, creator, license;

  std::string support_parent = "floor";  ///< "floor", "wall", "ceiling" or an object id.
  int support_surface = -1;              ///< Index into the parent model's support surfaces, or -1.
  int wall_index = -1;                   ///< Room polygon edge for wall objects, or -1.
  Side attachment = Side::Bottom;

  /// Line of the object in the text it was read from (0 when not read from text), for
  /// messages. Not written.
  int line = 0;

  OrientedBox box() const { return {position_m, yaw_rad, size_m}; }
};

struct Room {
  std::string name;
  Polygon2 polygon;  ///< Floor outline, counter-clockwise. [m]
  double height_m = 2.6;
};

struct Camera {
  Vec3 position{0, -4, 1.6};
  Vec3 target{0, 0, 0.8};
  Vec3 up{0, 0, 1};
  double fov_deg = 60;
};

struct Provenance {
  std::string text;
  std::vector<std::string> commands;
  std::string kb;
  long long seed = 0;
  std::string condition;
  std::string generator;
};

struct Scene {
  std::string id;
  std::string scene_type = "unknown";
  Room room;
  std::vector<SceneObject> objects;
  std::optional<Camera> camera;
  Provenance provenance;
  std::vector<std::string> warnings;

  /// The object with this id, or null.
  const SceneObject* find(const std::string& id) const;
  SceneObject* find(const std::string& id);
};

}  // namespace kb
