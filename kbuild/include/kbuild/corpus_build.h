// `kbuild build`: the KB builder proper. Reads scene corpora (Stanford SSG, Sweet Home 3D
// homes, ProcTHOR houses, the project's scene JSON), maps their labels to the KB's taxonomy,
// fills in support and scene types the corpora leave out, mines the priors, and rewrites
// the KB atomically with the new priors and the model library carried over unchanged (so
// re-mining never redoes mesh analysis).
#pragma once

#include <functional>
#include <map>
#include <string>
#include <vector>

#include "kb/result.h"
#include "kbuild/corpus.h"
#include "kbuild/import_issue.h"
#include "kbuild/model_check.h"
#include "kbuild/prior_miner.h"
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
  /// Write the KB even when an input failed or fewer scenes were read than the priors being
  /// replaced were mined from.
  bool allow_shrink = false;
  /// Mining threads; 0 means one per core. The KB is the same whatever the count.
  int threads = 0;
  /// Mine only the files whose ordinal in the input list is shard_index-1 modulo shard_count
  /// (1-based K of N); see buildPartial().
  int shard_index = 1, shard_count = 1;
  /// Shards split every file's scenes instead (scene u of a file, counting replica by
  /// replica, goes to shard u mod N + 1), so that one large file does not fall to one shard;
  /// every shard reads every file, and the file's own shard (as above) reports it. MPI ranks
  /// split so; the partials merge to the same KB either way.
  bool split_scenes = false;
  /// The first file's ordinal in the build: `--add` continues the numbering of the build it
  /// extends, so that samples are drawn as a full rebuild draws them.
  uint32_t first_file_ordinal = 0;
  /// Reservoir caps and seed (relpos_cap is --relpos-cap); the taxonomy field is ignored.
  MiningOptions mining;
  /// How many problems an error lists when nothing could be imported (the rest are counted).
  size_t problems_listed = 20;
  /// Optional: called as corpus files are mined (files done, files of this shard), from
  /// worker threads.
  ProgressFn on_progress;
  /// Optional (MPI): the relative-position rows come from this file, written by
  /// writeRunRelPos() from the same run in another process (KbContents::relpos_file).
  std::function<kb::Result<std::string>()> relpos_file;
};

struct CorpusBuildSummary {
  std::vector<ReaderCounts> readers;
  std::vector<FailedInput> failed_inputs;
  int previous_scenes = 0;  ///< Scenes the replaced priors were mined from (0: none).
  ImportIssues issues;  ///< Problems, with file and line.
  std::map<std::string, int> unmapped_labels;  ///< Corpus labels no rule mapped, with counts.
  int scenes = 0, objects = 0, support_relations = 0, relpos_samples = 0;
  double ssg_metres_per_unit = 0;
  double read_seconds = 0, mine_seconds = 0, write_seconds = 0;
  ModelCheckCounts check;  ///< The library's models against the new priors.
};

/// Runs the build. Errors: no KB at kb_path (or another schema version, or a corrupted one);
/// no scene at all; unless allow_shrink, an input that failed (missing, unreadable, a Stanford
/// folder whose unit cannot be estimated) or fewer scenes than the priors being replaced came
/// from (the message names each failed input and the problems); unreadable curated data;
/// another kbuild writing the same KB; a KB that cannot be written. The previous KB stays as
/// it was in every error case.
kb::Result<CorpusBuildSummary> buildPriors(const CorpusBuildOptions& options);

struct MiningRun;
struct PartialRun;

/// `kbuild build --add CORPUS... --kb KB`: mines `corpora` and adds them to the priors of the
/// KB, whose merge state (the corpus_state table) holds the earlier build exactly: the KB is
/// the one a full build over the earlier inputs followed by `corpora` writes. The caps, seed
/// and replication are the earlier build's; threads, data_dir, ssg_metres_per_unit,
/// allow_shrink and problems_listed come from `options` (its inputs are ignored). Errors: a KB
/// with no merge state (built before it was kept; rebuild it), a corpus already in the KB's
/// inputs, no corpus given, and the errors of buildPriors().
kb::Result<CorpusBuildSummary> addCorpora(const std::vector<std::string>& corpora,
                                          const CorpusBuildOptions& options);

/// The inputs a build reads: options.inputs, or the embedded corpus when none are given.
std::vector<std::string> inputsOf(const CorpusBuildOptions& options);

/// `kbuild build --shard K/N --partial FILE`: mines this shard's files (options.shard_index
/// of shard_count) and writes the run to `partial_path` (partial_file.h), atomically. The KB
/// at kb_path is only read (its taxonomy). Errors: as buildPriors() for the KB and curated
/// data; a bad shard; an unwritable partial.
kb::Status buildPartial(const CorpusBuildOptions& options, const std::string& partial_path);

/// `kbuild merge PARTIAL... --kb KB`: reads every shard's partial, checks they are the N
/// shards of one build (same inputs, replication and mining options; each shard once), adds
/// them up and writes the KB as buildPriors() would have. Only kb_path, allow_shrink and
/// problems_listed of `options` are used. Errors: unreadable or malformed partials (named
/// with file and line), a missing or repeated shard, partials of different builds, and the
/// errors of buildPriors().
kb::Result<CorpusBuildSummary> mergePartials(const std::vector<std::string>& partial_paths,
                                             const CorpusBuildOptions& options);
/// mergePartials() on partials already decoded (the MPI reduction).
kb::Result<CorpusBuildSummary> mergeDecodedPartials(std::vector<PartialRun> parts,
                                                    CorpusBuildOptions options);
/// Writes the priors of a finished mining run (whole, or merged from shards or ranks) into
/// options.kb_path, with the checks and summary of buildPriors(). `base_taxonomy` is the
/// KB's own, before label mapping added to it (the run carries those additions). The caller
/// holds the KB lock.
kb::Result<CorpusBuildSummary> writeMinedRun(MiningRun run, const CorpusBuildOptions& options,
                                             const kb::Taxonomy& base_taxonomy,
                                             CorpusBuildSummary summary);
/// Writes the relative-position rows of a finished run, as writeMinedRun() would, into a file
/// of their own at `path` (see CorpusBuildOptions::relpos_file): an MPI rank writes them while
/// rank 0 writes the other tables.
kb::Status writeRunRelPos(MiningRun run, const kb::Taxonomy& base_taxonomy,
                          const std::string& path);

}  // namespace kbuild
