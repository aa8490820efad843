// `generate eval` (gold files -> the metrics tables, JSON, an HTML report) and `generate check`
// (one scene file -> its plausibility figures and every offence, in words).
#pragma once

#include <string>
#include <vector>

struct EvalSettings {
  std::vector<std::string> cases;  ///< Gold files, JSON Lines.
  std::string kb_path;
  std::string condition = "full";
  std::string out_dir;
  std::string report_dir;
  std::string baseline;        ///< Compare with this baseline file; regressions exit 5.
  std::string write_baseline;  ///< Record this run's figures as a baseline file.
  double tolerance = 0.02;
  long long seed = 1;
  bool json = false;
  bool previews = false;
};

/// Exit codes: 0 done; 1 the KB, lexicon, a gold file or the baseline could not be read, or
/// files not written; 2 an unknown condition; 5 a figure is worse than the baseline by more
/// than the tolerance (each is printed on stderr).
int runEval(EvalSettings settings);

struct CheckSettings {
  std::string scene_path;
  std::string kb_path;
  bool json = false;
};

/// Exit codes: 0 the scene has no defect; 1 it could not be read (or the KB); 4 it has defects
/// (collisions, floating objects, ...), each printed.
int runCheck(CheckSettings settings);
