// Layout: from a completed plan with models to a geometric scene (the paper's
// P(scene | completed template)).
//
// The room is sized for its type and contents. Objects are placed by a depth-first walk of the
// support hierarchy, largest first among siblings. For each object the sampler proposes
// placements on its support (the floor, a wall, a support surface of its parent chosen by
// P_surf_sup, the ceiling): from its explicit constraints (next to, left of, in front of,
// facing, around, under, against the wall...), from the relative-position priors of the KB
// (child about parent, object about sibling), and uniformly. Proposals that leave the room,
// overhang their surface or collide with what is already placed are rejected; the rest are
// scored with L = 0.25 L_obj + 0.75 L_rel (L_obj: kernel density of the relative-position
// samples; L_rel: share of the object's explicit constraints that hold) and the best is kept.
// Left and right are the viewer's: the scene camera looks along +Y, its right is +X.
#pragma once

#include <random>

#include "generate/conditions.h"
#include "generate/scene.h"
#include "generate/scene_plan.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

struct LayoutOptions {
  Condition condition = Condition::Full;
  int samples = 240;  ///< Proposals per object.
};

/// Places every planned object it can; objects that fit nowhere are left out with a warning
/// in the scene (and so are the objects they would have supported).
kb::Result<Scene> layoutScene(const ScenePlan& plan, const kb::KnowledgeBase& kb, const LayoutOptions& options,
                              std::mt19937_64& rng);

/// The default room outline for a scene type and the floor area its objects need. [m]
Room roomFor(const std::string& scene_type, double floor_footprint_m2);

/// The fixed generation camera for a room: outside the front (-Y) wall, raised, looking along
/// +Y and down at the room, so that the viewer's right is +X.
Camera generationCamera(const Room& room);

}  // namespace generate
