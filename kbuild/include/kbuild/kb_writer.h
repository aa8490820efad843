// Writes a complete KB file atomically: schema/kb.sql into a temporary file beside the
// target, every table in one transaction, then a rename over the target. A failure at any
// point (bad contents, full disk, a killed process) leaves the previous KB untouched; the
// temporary is removed on failure and stale ones from killed runs are removed next time.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "kb/model_record.h"
#include "kb/result.h"
#include "kb/taxonomy.h"
#include "kbuild/import_issue.h"
#include "kbuild/model_check.h"
#include "kbuild/prior_miner.h"

namespace kbuild {

/// Provenance of one input (a catalog, a folder, the procedural set).
struct InputRecord {
  std::string path;
  std::string kind;  ///< sh3f, folder, procedural
  std::string content_hash;
  int models = 0;
  int skipped = 0;
};

/// Provenance of one corpus input.
struct CorpusInputRecord {
  std::string path, reader, content_hash;
  int scenes = 0, objects = 0, support_relations = 0, skipped = 0;
};

struct KbContents {
  const kb::Taxonomy* taxonomy = nullptr;  ///< Required.
  std::vector<kb::ModelRecord> models;
  std::vector<InputRecord> inputs;
  ImportIssues issues;  ///< Problems and notes, stored in import_issues.
  std::string issue_stage = "models";  ///< "models" or "corpus": which step reported them.
  std::vector<std::pair<std::string, std::string>> meta;  ///< Extra meta rows.

  /// The priors to write, or null to carry them over from `carry_from` (or to write none).
  const MinedPriors* priors = nullptr;
  std::vector<CorpusInputRecord> corpus_inputs;
  /// When set, called once with a writer of lines: the priors' merge state, stored in
  /// corpus_state in the order written (`kbuild build --add` reads it back).
  std::function<kb::Status(const std::function<kb::Status(const std::string&)>&)> corpus_state;
  /// When set (with `priors`), the relative-position rows are not written from the priors but
  /// copied from the file whose path this returns (made by writeRelPosFile() from the same
  /// priors, in another process); it is called once the other prior tables are written.
  std::function<kb::Result<std::string>()> relpos_file;
  /// When set, the model tables (models, surfaces, search, inputs, import issues, model
  /// sizes) are copied from this KB instead of being written from `models`.
  bool carry_models = false;
  /// A KB of the current schema whose model or prior tables are carried over (see above and
  /// `priors`); empty for none.
  std::string carry_from;

  /// Filled with the outcome of the model check (model_check.h), which runs on every write
  /// once models and priors are both in the KB; may be null.
  ModelCheckCounts* check_counts = nullptr;
};

/// Writes `contents` to `kb_path`. Errors: a model whose category is not in the taxonomy or
/// whose id repeats, an unwritable folder, any SQLite failure. On error the file at kb_path
/// is exactly as it was before the call.
kb::Status writeKb(const std::string& kb_path, const KbContents& contents);

/// Writes a file of the KB schema holding only the priors' relative-position rows (replacing
/// any file at `path`), for a KB written elsewhere with KbContents::relpos_file.
kb::Status writeRelPosFile(const std::string& path, const MinedPriors& priors);

}  // namespace kbuild
