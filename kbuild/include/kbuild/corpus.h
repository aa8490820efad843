// The common in-memory corpus model: scenes that people (or procedures) made, as every corpus
// reader produces them and as the prior miners consume them.
//
// All readers convert to this one frame: metres, +Z up, world XY the floor plane. An object
// is an oriented box: the centre of its bottom face, a yaw about +Z, and its extent in its own
// frame (front towards its local -Y, as for models; see docs/conventions.md). Support is an
// index into the scene's objects, or the floor/wall/ceiling of the room.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "kb/geometry.h"
#include "kb/model_record.h"

namespace kbuild {

enum class SupportKind { Floor, Object, Wall, Ceiling, Unknown };

struct CorpusObject {
  std::string label;     ///< The corpus's own name for it ("wallart", "DiningTable", "Desk lamp").
  std::string category;  ///< Project taxonomy category; filled by the category step, may be empty.
  std::string model_id;  ///< The corpus's model or asset id, for messages and provenance.
  std::vector<std::string> attributes;  ///< Attribute words where the corpus gives them.

  kb::Vec3 position_m;   ///< World position of the centre of the bottom face. [m]
  double yaw_rad = 0;    ///< Rotation about +Z from the canonical frame (front -Y). [rad]
  kb::Vec3 size_m;       ///< Extent along the object's own X, Y, Z. [m]
  bool has_orientation = true;  ///< False when the corpus gives no usable front.

  SupportKind support = SupportKind::Unknown;
  int support_parent = -1;       ///< Index of the supporting object when support == Object.
  bool support_derived = false;  ///< True when found geometrically, not given by the corpus.
  kb::Side attachment = kb::Side::Bottom;  ///< The side touching the support (back for walls).

  int line = 0;  ///< Line (or object index) in the source, for messages.
};

/// A relation the corpus itself annotates between two objects (the Stanford scenes carry
/// "near", "leftside", "front"...), in the project's relation vocabulary where it maps.
struct CorpusRelation {
  std::string relation;  ///< near, next_to, left_of, right_of, in_front_of, behind, under, on...
  int a = -1, b = -1;    ///< Object indices: relation(a, b).
};

struct CorpusScene {
  std::string id;           ///< Unique within the corpus: "<file stem>" or "<file stem>/<room>".
  std::string source_path;  ///< The file it came from.
  std::string corpus;       ///< "stanford-ssg", "sh3d", "procthor", "scene-json".
  std::string scene_type;   ///< bedroom, living room, kitchen, bathroom, office, dining room...; "unknown".
  bool scene_type_inferred = false;  ///< True when guessed from the furniture.
  std::string room_name;    ///< The corpus's own room name, if any.
  kb::Polygon2 room_polygon;  ///< Floor outline, CCW, metres; empty when unknown.
  double room_height_m = 0;   ///< 0 when unknown.
  std::vector<CorpusObject> objects;
  std::vector<CorpusRelation> relations;  ///< Annotated relations, where the corpus has them.
};

/// Counts of what a reader read and what it skipped, per reader, for the summary.
struct ReaderCounts {
  std::string reader;
  int files = 0, scenes = 0, objects = 0, support_relations = 0, skipped = 0;
};

}  // namespace kbuild
