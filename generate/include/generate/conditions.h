// The generation conditions of the paper's ablation, as a flag: which learned priors the
// pipeline may use.
//
//   basic       no learned priors: objects on the floor unless the text says otherwise,
//               uniform placement, explicit constraints only
//   +sup        support hierarchy priors (P_support, surfaces, attachment)
//   +sup+spat   and the spatial-relation grounding of explicit constraints (KDE of relative
//               positions used to place objects where "near", "next to"... are in the data)
//   +sup+prior  support priors and relative-position priors for every object
//   full        all of the above
//   full+infer  full, plus objects the scene type implies (a bedroom gets a bed)
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace generate {

enum class Condition { Basic, Sup, SupSpat, SupPrior, Full, FullInfer };

const char* conditionName(Condition condition);
std::optional<Condition> conditionFromName(const std::string& name);
/// All conditions in the paper's order.
std::vector<Condition> allConditions();

inline bool usesSupportPriors(Condition c) { return c != Condition::Basic; }
inline bool usesSpatialGrounding(Condition c) {
  return c == Condition::SupSpat || c == Condition::Full || c == Condition::FullInfer;
}
inline bool usesPlacementPriors(Condition c) {
  return c == Condition::SupPrior || c == Condition::Full || c == Condition::FullInfer;
}
inline bool infersObjects(Condition c) { return c == Condition::FullInfer; }

}  // namespace generate
