// Scene operations: what an edit command asks for, following SceneSeer's table of verbs.
//
// select, look at, insert (add, insert, place, put + "a X"), remove (delete, remove), replace,
// move (move, place, put + "the X"), scale (enlarge, shrink, make bigger/smaller). An operation
// names its targets as object specifications (category, attributes, definite or new) and the
// constraints that describe or place them; resolving "the lamp" to an instance of a scene is
// the editor's job, since only it knows the scene.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "generate/scene_template.h"

namespace generate {

enum class OperationKind { Select, LookAt, Insert, Remove, Replace, Move, Scale };

/// "select", "look_at", "insert", "remove", "replace", "move", "scale".
const char* operationName(OperationKind kind);
std::optional<OperationKind> operationFromName(const std::string& name);

/// One operation. Object ids are shared with the template of the same parse and with earlier
/// operations of the same text ("add a rug. move it to the left" names one rug).
struct Operation {
  OperationKind kind = OperationKind::Select;
  /// The objects acted on. Indefinite targets of insert are new; definite ones refer to the
  /// scene (or to an object named earlier in the same text).
  std::vector<ObjectSpec> targets;
  /// Other objects the constraints mention ("the desk" in "put a lamp on the desk").
  std::vector<ObjectSpec> references;
  /// For select, look at, remove, replace and scale: constraints that describe which targets
  /// are meant ("the chair on the right of the table"). For insert and move: where the
  /// targets must end up.
  std::vector<Constraint> constraints;
  /// replace: the new object.
  std::optional<ObjectSpec> replacement;
  /// move: "left", "right", "forward", "back", "up", "down", "closer", "away", or empty.
  std::string direction;
  /// move: the object of "closer to X" / "away from X", by id, or empty.
  std::string direction_reference;
  /// move: a distance when one is said ("by 50 cm" -> 0.5), else nullopt. [Units: m]
  std::optional<double> distance_m;
  /// scale: the factor (enlarge 1.5, shrink 1/1.5, "twice as big" 2). 1 for other kinds.
  double factor = 1.0;
  /// insert and move: the id of the supporting object when the command names one ("on the
  /// desk"), else empty.
  std::string support;
  /// The words of the command this came from, as written.
  std::string text;
};

}  // namespace generate
