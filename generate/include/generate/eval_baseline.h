// The quality floor: an evaluation's figures recorded per gold file and condition
// (tests/data/eval/baseline.json), and the check that a new evaluation is no worse than them
// by more than a tolerance. Which way is worse is fixed per figure (object recall up, collision
// rate down); box overlaps and milliseconds are informative and never gate.
#pragma once

#include <string>
#include <vector>

#include "generate/evaluation.h"
#include "kb/result.h"

namespace generate {

struct Regression {
  std::string file;       ///< Gold file name (no folder), or "total".
  std::string condition;  ///< basic, +sup, ...
  std::string figure;     ///< A metrics.md key.
  double baseline = 0, now = 0;
};

/// The baseline JSON of a report: {"files": {NAME: {CONDITION: {KEY: value}}}}, names without
/// folders, values rounded to 4 places.
std::string baselineJson(const EvalReport& report);

/// Figures of `report` worse than `baseline_json` by more than `tolerance`. Files or
/// conditions missing from either side are skipped. Errors: malformed baseline JSON.
kb::Result<std::vector<Regression>> regressionsAgainst(const EvalReport& report, const std::string& baseline_json,
                                                       double tolerance);

}  // namespace generate
