// The operations of the editor, one function per kind of SceneSeer's table: select, look at,
// insert, remove, replace, move, scale. Each works on a copy of the state and returns an error
// (leaving the caller's state as it was) when the operation cannot be carried out.
//
// Re-placement goes through the generation layout with every other object fixed (planFromScene),
// so what is not involved stays where it was; objects that would collide with a replaced or
// enlarged object are the only others released to make room, and what an object supports
// moves with it keeping its offset. Rule for removal: what rests on a removed object is
// removed with it (a lamp on a removed table goes too), and the step says so.
#pragma once
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "generate/editor.h"
#include "generate/operation.h"
#include "generate/parsed_text.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

/// What an operation needs besides the state.
struct OperationContext {
  const kb::KnowledgeBase& kb;
  const ParsedText& parsed;
  std::mt19937_64& rng;
  int samples = 240;
  bool ray_visibility = true;
  /// Parse ids bound to scene ids by earlier operations of the command; updated.
  std::map<std::string, std::vector<std::string>>& bound;
};

/// Applies one operation to `state`. On error `state` may be partly changed: callers apply
/// operations to a copy. Appends what it did to step.messages.
kb::Status applyOperation(const Operation& operation, OperationContext& context, EditState& state,
                          EditStep& step);

/// A direct placement, what the studio's drag and rotate handle ask for: object `id` with its
/// bottom centre over (x_m, y_m) and turned to yaw_rad. World frame, metres and radians.
struct Placement {
  std::string id;
  double x_m = 0, y_m = 0, yaw_rad = 0;
};

/// The command text of a placement, "@place ID X Y YAW" (numbers to 1e-4), which the editor
/// applies and the journal keeps like any other command. The '@' keeps it apart from English.
std::string placementCommand(const Placement& placement);
/// The placement a command text states, or nullopt when the text is not "@place ..." at all.
/// Errors: "@place" with a malformed id or numbers (the message says which).
std::optional<kb::Result<Placement>> parsePlacementCommand(const std::string& command);

/// The command text that makes `ids` the selection, "@select ID..." (none clears it). The studio
/// journals clicks this way, so that "it" in a later command replays the same. It is not an
/// undoable step: undo goes back over edits, not clicks.
std::string selectionCommand(const std::vector<std::string>& ids);
/// The ids a "@select ..." text names, or nullopt when the text is not one.
std::optional<std::vector<std::string>> parseSelectionCommand(const std::string& command);

/// Applies a placement to `state`. Support: an object on the floor stays on the floor; an
/// object on another object goes to the highest exterior support surface under (x, y) of the
/// objects that do not rest on it (its own parent's first), else to the floor. The height
/// follows the support; what rests on the object moves and turns with it. Refused, with the
/// reason, when the object hangs on a wall or the ceiling, or the new place would leave the
/// room, overhang its surface by more than 10% of its footprint, or collide (the message names
/// what it would hit). On error `state` may be partly changed: callers apply it to a copy.
kb::Status placeObject(const Placement& placement, const kb::KnowledgeBase& kb, EditState& state,
                       EditStep& step);

}  // namespace generate
