// Judging a scene against its description (../shared/design/metrics.md): the per-case figures
// against a gold annotation (object recall, count, attribute and relation accuracy, absent
// accuracy, command and placed rates) with the physical plausibility of plausibility.h and
// the list of what was not met, in words.
//
// Instances match a gold category by their model's category in the KB (a hob model labelled
// "dishwasher" is not a dishwasher); stand-ins match by their label and count in the stand-in
// rate. Each figure is kept as met / total so that an evaluation can average over cases that
// have that kind of annotation only.
#pragma once

#include <string>
#include <vector>

#include "generate/functional_checks.h"
#include "generate/gold_case.h"
#include "generate/plausibility.h"
#include "generate/scene.h"
#include "generate/scene_template.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

struct CaseFigures {
  Figure object_recall;
  Figure count_accuracy;
  Figure attribute_accuracy;
  Figure relation_satisfaction;
  Figure absent_accuracy;
  Figure command_rate;  ///< Commands applied / commands (edit cases).
  Figure placed;        ///< Instances the parse names that are in the scene / named.
  bool no_scene = false;
  Plausibility plausibility;
  FunctionalFigures functional;  ///< How the room is arranged (functional_checks.h).
  /// What was not met, in words ("no instance of lamp", "on(cake, table) does not hold").
  std::vector<std::string> failed;
};

/// What the evaluator knows beyond the scene: the parse of the text (for the placed rate and
/// the supports the text asked for) and how the edit commands went.
struct CaseInputs {
  const SceneTemplate* parsed = nullptr;
  /// For an edit case, the scene as generated from the text, before its commands: the placed
  /// rate is judged on it (what a command removed or replaced was placed all the same).
  const Scene* generated = nullptr;
  /// Supports the case's edit commands ask for, (child category, parent category), besides
  /// those of `parsed`: "put the printer on the cabinet" makes that support no odd one.
  std::vector<std::pair<std::string, std::string>> commanded_supports;
  int commands_applied = 0;
  std::vector<std::string> command_failures;  ///< One line per refused command.
  bool walkable = true;  ///< Compute navigability and accessibility.
};

/// Judges a scene against a gold case. Colour and material come from the instance's model
/// record, or for a tinted instance from its tint's RGB (scene.objects must be in the order
/// sceneGeometry gives, as it does); big and small from the KB's size prior of the gold category (p60 and p40 of the
/// largest extent). Errors: a KB read failure.
kb::Result<CaseFigures> evaluateCase(const GoldCase& gold, const Scene& scene,
                                     const kb::KnowledgeBase& kb, const CaseInputs& inputs = {});

/// The figures of a case for which no scene was made: zero on every gold figure (attributes
/// and absent included), the placed rate over what the parse named (or the gold objects).
CaseFigures noSceneFigures(const GoldCase& gold, const SceneTemplate* parsed,
                           const std::string& why);

}  // namespace generate
