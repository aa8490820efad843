// `kbuild build`: the KB builder proper. Reads scene corpora (Stanford SSG, Sweet Home 3D
// homes, ProcTHOR houses, the project's scene JSON), maps their labels to the KB's taxonomy,
// fills in support and scene types the corpora leave out, mines the priors, and rewrites
// the KB atomically with the new priors and the model library carried over unchanged (so
// re-mining never redoes mesh analysis).
#pragma once

#include <map>
#include <string>
#include <vector>

#include "kb/result.h"
#include "kbuild/corpus.h"
#include "kbuild/import_issue.h"
#include "kbuild/model_check.h"
#include "kbuild/progress.h"

namespace kbuild {

struct CorpusBuildOptions {
  /// Corpus folders or files: a folder of .ssg files, .sh3d files or a folder of them, a
  /// ProcTHOR folder (asset-database.json plus *.jsonl.gz), a folder of scene JSON files.
  /// Empty means the embedded default corpus, data/scenes.
  std::vector<std::string> inputs;
  std::string kb_path;   ///< Required; must already hold the model library (kbuild models).
  std::string data_dir;  ///< Curated tables; empty means kb::dataDir().
  /// Metres per Stanford SSG unit; 0 estimates it from the corpus (see docs).
  double ssg_metres_per_unit = 0;
  /// Repeat every scene this many times (scale benchmarks only).
  int replicate = 1;
};

struct CorpusBuildSummary {
  std::vector<ReaderCounts> readers;
  ImportIssues issues;  ///< Problems, with file and line.
  std::map<std::string, int> unmapped_labels;  ///< Corpus labels no rule mapped, with counts.
  int scenes = 0, objects = 0, support_relations = 0, relpos_samples = 0;
  double ssg_metres_per_unit = 0;
  double read_seconds = 0, mine_seconds = 0, write_seconds = 0;
  ModelCheckCounts check;  ///< The library's models against the new priors.
};

/// Runs the build. Errors: no KB at kb_path (or another schema version), no readable input,
/// unreadable curated data, or a KB that cannot be written; the previous KB stays as it was.
kb::Result<CorpusBuildSummary> buildPriors(const CorpusBuildOptions& options);

}  // namespace kbuild
