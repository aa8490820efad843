// The room's own elements: every generated room gets a door, and a window where the KB has a
// fitting model, when the text names none. They are architecture, not furniture the text left
// out, so they are added in every condition, after model selection (their models are chosen
// for the job: an ordinary door 0.7-1.1 m wide and 1.9-2.3 m high, a window 0.6-1.6 m wide
// and at most 1.5 m high), and layout puts them in walls (layout.h): the door on the floor
// with its swing kept free, the window at sill height with nothing tall in front of it.
#pragma once

#include <random>

#include "generate/scene_plan.h"
#include "kb/knowledge_base.h"

namespace generate {

struct RoomElementOptions {
  bool door = true;
  bool window = true;
};

/// Adds a door (support floor) and a window (support wall) to the plan unless it has one of
/// each already or the KB has no model that fits; bathrooms get no window. Never fails: a KB
/// read error simply adds nothing.
void addRoomElements(ScenePlan& plan, const kb::KnowledgeBase& kb, std::mt19937_64& rng,
                     const RoomElementOptions& options = {});

}  // namespace generate
