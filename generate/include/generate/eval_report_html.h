// The evaluation as one HTML page to look at: the tables, then every case (worst first) with
// its text, its preview, its figures and every failed check in words.
#pragma once

#include <string>

#include "generate/evaluation.h"

namespace generate {

/// How bad a case is, for ordering (higher is worse): missed gold figures, then defects.
double caseBadness(const EvalCaseResult& c);

/// The page. Preview paths are written relative to `page_dir` when they lie under it.
std::string evalReportHtml(const EvalReport& report, const std::string& page_dir);

}  // namespace generate
