// Condition names as the command line and the evaluation table spell them.
#include "generate/conditions.h"

namespace generate {

namespace {
constexpr const char* kNames[] = {"basic", "+sup", "+sup+spat", "+sup+prior", "full", "full+infer"};
}

const char* conditionName(Condition condition) { return kNames[static_cast<int>(condition)]; }

std::optional<Condition> conditionFromName(const std::string& name) {
  for (int i = 0; i < 6; ++i) {
    if (name == kNames[i]) return static_cast<Condition>(i);
  }
  return std::nullopt;
}

std::vector<Condition> allConditions() {
  return {Condition::Basic, Condition::Sup, Condition::SupSpat, Condition::SupPrior, Condition::Full,
          Condition::FullInfer};
}

}  // namespace generate
