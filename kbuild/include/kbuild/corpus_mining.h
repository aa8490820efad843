// The reading and mining half of `kbuild build`: corpus inputs become a list of files, each
// file is read, checked, given categories, completed (support, scene type) and mined scene by
// scene into a PriorAccumulator, then dropped; so memory holds one file's scenes per worker
// thread plus the run's accumulator, never the corpus. Worker threads take files in turn,
// mine 64 scenes at a time into a small accumulator and add it to the run's one; accumulators
// merge exactly, so the result does not depend on the thread count. With a shard (K of N), only the files whose ordinal is K-1 modulo N
// are mined, and the run is what `kbuild merge` adds up (partial_file.h).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "kb/result.h"
#include "kb/taxonomy.h"
#include "kbuild/corpus.h"
#include "kbuild/import_issue.h"
#include "kbuild/kb_writer.h"
#include "kbuild/prior_accumulator.h"

namespace kbuild {

struct CorpusBuildOptions;

/// Everything one mining run (a whole build, a shard or an MPI rank) found.
struct MiningRun {
  PriorAccumulator priors;
  std::vector<CorpusInputRecord> provenance;   ///< Files mined, in input order.
  std::vector<uint32_t> file_ordinals;         ///< Of each provenance record, in the whole build.
  std::map<std::string, ReaderCounts> counts;  ///< By reader.
  ImportIssues issues;  ///< Input-level ones (only in shard 1) and per file, in input order.
  std::vector<FailedInput> failed_inputs;  ///< Inputs that could not be opened (shard 1 only).
  std::map<std::string, int64_t> unmapped_labels;
  /// Per input (as given): scenes read from its files by this run, or -1 when the input
  /// failed before its files were read. An input with 0 over all runs has failed.
  std::vector<int64_t> input_scenes;
  /// Categories label mapping added to the KB's taxonomy (from WordNet), parents first.
  std::vector<kb::CategoryInfo> added_categories;
  double ssg_metres_per_unit = 0;
  int64_t scenes_read = 0;  ///< Before replication.
  int64_t objects = 0;      ///< Mined, replicas included.
};

/// Reads and mines the inputs of `options` (its inputs, data_dir, ssg unit, replicate,
/// threads, shard, caps). `taxonomy` may gain WordNet categories from label mapping.
/// Errors: unreadable curated data; a bad shard. Bad corpus input is reported in the run.
kb::Result<MiningRun> mineCorpora(const CorpusBuildOptions& options, kb::Taxonomy& taxonomy);

/// Adds `other` to `into` (runs of the same inputs and options, other shards). Errors: runs
/// of different inputs or mining options.
kb::Status mergeRuns(MiningRun& into, const MiningRun& other);

/// The inputs no run read any scene from, recorded as failed ("no scene could be read from
/// it"), once all runs are merged.
void failEmptyInputs(MiningRun& run, const std::vector<std::string>& inputs);

}  // namespace kbuild
