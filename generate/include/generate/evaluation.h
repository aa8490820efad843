// `generate eval`: runs gold cases (../shared/design/metrics.md) under each generation
// condition and averages the figures, as the table the paper's ablation is compared with.
#pragma once

#include <string>
#include <vector>

#include "generate/conditions.h"
#include "generate/metrics.h"
#include "generate/text_parser.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

struct EvalOptions {
  std::vector<Condition> conditions{Condition::Full};
  long long seed = 1;
  std::string out_dir;  ///< When set, every case's scene files are kept in <out_dir>/<condition>/<id>/.
  std::string kb_label;
  bool previews = false;  ///< Render a PNG per kept case (slower).
};

struct EvalCaseResult {
  std::string id;
  Condition condition = Condition::Full;
  std::string scene_path;  ///< Empty when no scene was kept or none could be made.
  bool generated = false;
  std::string error;       ///< Why no scene was made.
  CaseFigures figures;
  double ms = 0;           ///< Parse, generate and judge, without writing files.
};

/// Averages over the cases of one condition; each average is over the cases where the figure
/// has something to count.
struct ConditionSummary {
  Condition condition = Condition::Full;
  int cases = 0;
  double object_recall = 0, count_accuracy = 0, attribute_accuracy = 0, relation_satisfaction = 0,
         absent_accuracy = 0, collision_rate = 0, unsupported_rate = 0, out_of_room_rate = 0,
         overhang_rate = 0, ms_per_scene = 0;
};

struct EvalReport {
  std::vector<ConditionSummary> conditions;
  std::vector<EvalCaseResult> cases;
  std::vector<std::string> notes;  ///< Cases skipped and why.
};

/// Runs every case under every condition. Errors only for KB failures; a case whose text
/// cannot be parsed or generated counts with zero figures and its error.
kb::Result<EvalReport> evaluateCases(const std::vector<GoldCase>& cases, const TextParser& parser,
                                     const kb::KnowledgeBase& kb, const EvalOptions& options);

/// The table of metrics.md: conditions as rows in the paper's order, figures as columns.
std::string formatEvalTable(const EvalReport& report);
/// The --json contract of `generate eval`.
std::string evalReportJson(const EvalReport& report);

}  // namespace generate
