// `generate eval`: runs gold cases (../shared/design/metrics.md) under each generation
// condition and averages the figures, one table per gold file plus the total, as the table
// the paper's ablation is compared with.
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
  bool walkable = true;   ///< Navigability and accessibility (a 1 cm raster per scene).
};

struct EvalCaseResult {
  std::string id;
  std::string file;  ///< The gold file of the case.
  std::string text;
  Condition condition = Condition::Full;
  std::string scene_path;    ///< Empty when no scene was kept or none could be made.
  std::string preview_path;  ///< Empty unless previews were rendered.
  bool generated = false;
  std::string error;  ///< Why no scene was made.
  CaseFigures figures;
  double ms = 0;  ///< Parse, generate and judge, without writing files.
};

/// Averages over the cases of one condition; each average is over the cases where the figure
/// has something to count (a case without a scene counts 0 on every gold figure and is left
/// out of the plausibility figures, which judge scenes).
struct ConditionSummary {
  Condition condition = Condition::Full;
  int cases = 0;
  double object_recall = 0, count_accuracy = 0, attribute_accuracy = 0, relation_satisfaction = 0,
         absent_accuracy = 0, command_rate = 0, no_scene_rate = 0, placed_rate = 0,
         collision_rate = 0, box_overlap_rate = 0, unsupported_rate = 0, out_of_room_rate = 0,
         overhang_rate = 0, wall_misuse_rate = 0, odd_support_rate = 0, size_outlier_rate = 0,
         stand_in_rate = 0, navigability = 0, accessibility_rate = 0, ms_per_scene = 0;
  /// The functional checks pooled over the generated scenes, in functionalFigureKeys() order:
  /// met and total summed over the scenes (a share of the instances each check applies to).
  std::vector<Figure> functional;
};

/// One table: a gold file's cases, or all cases ("total").
struct EvalTable {
  std::string name;
  std::vector<ConditionSummary> conditions;
};

struct EvalReport {
  std::vector<ConditionSummary> conditions;  ///< Over all cases (the "total" table).
  std::vector<EvalTable> files;              ///< One per gold file, in the order given.
  std::vector<EvalCaseResult> cases;
  std::vector<std::string> notes;  ///< Cases skipped and why.
};

/// Runs every case under every condition. Errors only for KB failures; a case whose text
/// cannot be parsed or generated counts with zero figures and its error.
kb::Result<EvalReport> evaluateCases(const std::vector<GoldCase>& cases, const TextParser& parser,
                                     const kb::KnowledgeBase& kb, const EvalOptions& options);

/// Averages of the given cases of one condition.
ConditionSummary summarise(const std::vector<const EvalCaseResult*>& cases, Condition condition);

/// The tables of metrics.md: per file (when more than one) and the total, conditions as rows in
/// the paper's order, figures as columns.
std::string formatEvalTable(const EvalReport& report);
/// The --json contract of `generate eval`: "conditions" (total), "files", "cases", "notes".
std::string evalReportJson(const EvalReport& report);
/// The figures of one condition as the metrics.md keys (for baselines).
std::string summaryJson(const ConditionSummary& summary);

}  // namespace generate
