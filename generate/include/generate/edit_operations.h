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

}  // namespace generate
