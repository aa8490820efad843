// Layout: from a completed plan with models to a geometric scene (the paper's
// P(scene | completed template)).
//
// The room is fitted to the scene type and the floor its objects need (a rectangle, or an L
// for a living-dining room). Objects that belong together are grouped into zones (a bed with
// its nightstands, seats around a focus, chairs around a table, a desk and its chair) and
// laid out as units, doors first, then zones and large wall pieces by size, then the rest; each
// object's children follow it (a depth-first walk of the support hierarchy). For each object
// the sampler proposes placements on its support (the floor, a wall, a support surface of its
// parent chosen by P_surf_sup, the ceiling): from its stated constraints, its zone's rules,
// the relative-position priors of the KB, the walls, and uniformly. Proposals that leave the
// room, overhang their surface or stand in a door's swing are dropped; the rest are scored with
// L = 0.25 L_obj + 0.75 L_rel plus functional terms, and the best that passes the evaluator's
// mesh test (nothing through a solid; under a raised surface where the meshes are apart) and
// keeps the floor walkable is kept. The search is bounded (LayoutOptions).
// Left and right are the viewer's: the scene camera looks along +Y, its right is +X.
// Details: layout_internal.h and docs/generation.md.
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
  int samples = 240;            ///< Proposals per object, at most. [Limit: > 0]
  long max_proposals = 12000;   ///< Proposals (and validations) for the whole layout, shared out.
  double time_budget_ms = 4000; ///< CPU time; past it each object gets a few proposals, past 3x none.
  int max_validations = 40;     ///< Best candidates per object put through the mesh and floor tests.
};

/// Places every planned object it can; objects that fit nowhere (or not within the budget) are
/// left out with a warning in the scene (and so are the objects they would have supported),
/// and stated relations the layout could not meet are named in the warnings.
kb::Result<Scene> layoutScene(const ScenePlan& plan, const kb::KnowledgeBase& kb, const LayoutOptions& options,
                              std::mt19937_64& rng);

/// A rectangular room outline for a scene type and the floor area its objects need, from
/// built-in defaults (layout itself also uses the KB's room statistics). [m]
Room roomFor(const std::string& scene_type, double floor_footprint_m2);

/// The fixed generation camera for a room: outside the front (-Y) wall, raised, looking along
/// +Y and down at the room, so that the viewer's right is +X.
Camera generationCamera(const Room& room);

}  // namespace generate
