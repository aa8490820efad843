// Inference: from what the text says to the completed template (the paper's
// P(completed template | template)). Expands counts into instances, resolves the scene type
// (stated, else the type under which the objects are most likely), gives every object without
// a stated support a supporting parent sampled from P_support among categories that make
// sense in the scene, adding the parent when it is missing (cake -> plate -> table), and, with
// the infer condition, adds the objects the scene type implies (a bedroom gets a bed). Rugs,
// doors and fireplaces always stand on the floor; parents the prior gives a child under 5%,
// or smaller than it, are never drawn.
#pragma once

#include <random>

#include "generate/conditions.h"
#include "generate/scene_plan.h"
#include "generate/scene_template.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

struct InferenceOptions {
  Condition condition = Condition::Full;
  /// "some", "a few": how many to make when the text gives only a lower bound and the KB has no
  /// count prior.
  int at_least_default_extra = 1;
  /// Objects the scene type implies are added when P_occ(C | type) reaches this.
  double implied_occurrence = 0.6;
  /// At most this many inferred parents in a chain (cake -> plate -> table).
  int max_chain = 3;
  /// A room type alone ("a cozy bedroom"): the categories found in at least this share of the
  /// KB's scenes of the type furnish it, at most `furnish_max` of them, each with its most
  /// common count, under every condition.
  double furnish_occurrence = 0.5;
  int furnish_max = 10;
};

/// Errors only for KB failures; an object that cannot be supported as asked gets a warning. A
/// template with a scene type and no object is furnished from the KB's statistics for that
/// type (or, when the KB has no scene of it, for the living room), with a warning that says
/// what was chosen and why.
kb::Result<ScenePlan> inferPlan(const SceneTemplate& scene_template, const kb::KnowledgeBase& kb,
                                const InferenceOptions& options, std::mt19937_64& rng);

}  // namespace generate
