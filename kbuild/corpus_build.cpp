// The KB builder pipeline: mine the corpora (corpus_mining.h), check nothing was lost, turn
// the accumulated state into tables and write them with the model library carried over.
#include "kbuild/corpus_build.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "kb/default_paths.h"
#include "kb/knowledge_base.h"
#include "kb/sqlite_db.h"
#include "kbuild/corpus_mining.h"
#include "kbuild/kb_lock.h"
#include "kbuild/kb_writer.h"
#include "kbuild/partial_file.h"
#include "kbuild/prior_miner.h"

namespace kbuild {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// The rule that nothing is lost: a failed input, or fewer scenes than the priors being
// replaced were mined from, stops the build unless allow_shrink.
kb::Status checkNothingLost(const CorpusBuildSummary& summary, const CorpusBuildOptions& options,
                            int scenes) {
  if (scenes == 0) {
    return kb::fail("no scene could be read from the corpus inputs; the problems:" +
                    listIssues(summary.issues, options.problems_listed));
  }
  if (options.allow_shrink) return kb::ok();
  std::string why;
  for (const FailedInput& f : summary.failed_inputs) why += "\n  " + f.path + ": " + f.reason;
  const bool shrinks = summary.previous_scenes > 0 && scenes < summary.previous_scenes;
  if (why.empty() && !shrinks) return kb::ok();
  std::string message = "not written: ";
  if (shrinks) {
    message += "the new priors would come from " + std::to_string(scenes) + " scenes, those in " +
               options.kb_path + " from " + std::to_string(summary.previous_scenes);
  } else {
    message += "an input failed, so the priors would miss its scenes";
  }
  if (!why.empty()) message += "; inputs that failed:" + why;
  return kb::fail(message + "\nFix the inputs, or pass --allow-shrink to replace the priors anyway.");
}

// What the KB's previous priors were mined from, and its taxonomy.
kb::Result<kb::Taxonomy> openTarget(const CorpusBuildOptions& options,
                                    CorpusBuildSummary& summary) {
  auto opened = kb::KnowledgeBase::open(options.kb_path);
  if (!opened) {
    return kb::fail(opened.error().message + " (run `kbuild models` first: priors are added to a KB that holds the model library)");
  }
  kb::Taxonomy taxonomy = (*opened)->taxonomy();
  std::string built_from = (*opened)->meta("corpus_scenes_read");
  if (built_from.empty()) built_from = (*opened)->meta("corpus_built_at_scenes");
  summary.previous_scenes = built_from.empty() ? 0 : std::atoi(built_from.c_str());
  return taxonomy;
}

// The KB's taxonomy with the categories mining added.
kb::Result<kb::Taxonomy> runTaxonomy(const MiningRun& run, const kb::Taxonomy& base) {
  kb::Taxonomy taxonomy = base;
  for (const kb::CategoryInfo& c : run.added_categories) {
    if (taxonomy.contains(c.name)) continue;
    if (kb::Status s = taxonomy.add(c); !s)
      return kb::fail("category '" + c.name + "' from mining: " + s.error().message);
  }
  return taxonomy;
}

}  // namespace

std::vector<std::string> inputsOf(const CorpusBuildOptions& options) {
  if (!options.inputs.empty()) return options.inputs;
  return {(fs::path(options.data_dir.empty() ? kb::dataDir() : options.data_dir) / "scenes")
              .string()};
}

kb::Result<CorpusBuildSummary> writeMinedRun(MiningRun run, const CorpusBuildOptions& options,
                                             const kb::Taxonomy& base_taxonomy,
                                             CorpusBuildSummary summary) {
  failEmptyInputs(run, inputsOf(options));
  summary.issues = run.issues;
  summary.failed_inputs = run.failed_inputs;
  for (const auto& [label, n] : run.unmapped_labels)
    summary.unmapped_labels[label] = static_cast<int>(n);
  summary.ssg_metres_per_unit = run.ssg_metres_per_unit;
  const int scenes_read = static_cast<int>(run.scenes_read);
  if (kb::Status s = checkNothingLost(summary, options, scenes_read); !s) return s.error();

  // Phase: the tables.
  const auto finish_start = Clock::now();
  auto grown = runTaxonomy(run, base_taxonomy);
  if (!grown) return grown.error();
  kb::Taxonomy taxonomy = std::move(grown).value();
  run.priors.setTaxonomy(&taxonomy);
  const MiningOptions mining = run.priors.options();
  summary.scenes = static_cast<int>(run.priors.scenes());
  // The samples are streamed from the reservoirs into the KB, not copied.
  MinedPriors priors = run.priors.finish(RelPosOutput::Streamed);
  summary.mine_seconds += secondsSince(finish_start);
  summary.objects = static_cast<int>(run.objects);
  summary.support_relations = priors.support_relations;
  summary.relpos_samples = static_cast<int>(priors.relpos_count);
  for (auto& [name, rc] : run.counts) summary.readers.push_back(rc);

  // Phase: write, carrying the model library over.
  const auto write_start = Clock::now();
  KbContents contents;
  contents.taxonomy = &taxonomy;
  contents.priors = &priors;
  contents.corpus_inputs = run.provenance;
  contents.carry_models = true;
  contents.check_counts = &summary.check;
  contents.carry_from = options.kb_path;
  contents.issues = summary.issues;
  contents.issue_stage = "corpus";
  char scale_text[32];
  std::snprintf(scale_text, sizeof scale_text, "%.6f", summary.ssg_metres_per_unit);
  contents.meta = {{"corpus_ssg_metres_per_unit", scale_text},
                   {"corpus_backoff_k", "5"},
                   {"corpus_built_at_scenes", std::to_string(summary.scenes)},
                   {"corpus_scenes_read", std::to_string(scenes_read)},
                   {"corpus_relpos_cap", std::to_string(mining.relpos_cap)},
                   {"corpus_stats_cap", std::to_string(mining.stats_cap)},
                   {"corpus_sample_seed", std::to_string(mining.seed)}};
  // The merge state, so that `--add` can extend these priors exactly.
  const PartialHeader state{1, 1, inputsOf(options), std::max(1, options.replicate), mining};
  contents.corpus_state = [&state, &run](const std::function<kb::Status(const std::string&)>& line) {
    return encodePartialLines(state, run, line);
  };
  contents.relpos_file = options.relpos_file;
  if (kb::Status s = writeKb(options.kb_path, contents); !s) return s.error();
  summary.write_seconds = secondsSince(write_start);
  return summary;
}

kb::Result<CorpusBuildSummary> buildPriors(const CorpusBuildOptions& options) {
  if (options.kb_path.empty()) return kb::fail("no KB path given (--kb)");
  auto lock = KbLock::acquire(options.kb_path);
  if (!lock) return lock.error();
  CorpusBuildSummary summary;
  auto taxonomy = openTarget(options, summary);
  if (!taxonomy) return taxonomy.error();

  // Phase: read and mine, file by file.
  const auto read_start = Clock::now();
  auto run = mineCorpora(options, taxonomy.value());
  if (!run) return run.error();
  summary.read_seconds = secondsSince(read_start);
  return writeMinedRun(std::move(run).value(), options, taxonomy.value(), std::move(summary));
}

kb::Status writeRunRelPos(MiningRun run, const kb::Taxonomy& base_taxonomy,
                          const std::string& path) {
  auto taxonomy = runTaxonomy(run, base_taxonomy);
  if (!taxonomy) return taxonomy.error();
  run.priors.setTaxonomy(&taxonomy.value());
  MinedPriors priors = run.priors.finish(RelPosOutput::Streamed);
  return writeRelPosFile(path, priors);
}

kb::Status buildPartial(const CorpusBuildOptions& options, const std::string& partial_path) {
  if (partial_path.empty()) return kb::fail("no partial file given (--partial FILE)");
  CorpusBuildSummary ignored;
  auto taxonomy = openTarget(options, ignored);
  if (!taxonomy) return taxonomy.error();
  auto run = mineCorpora(options, taxonomy.value());
  if (!run) return run.error();
  PartialHeader header{options.shard_index, options.shard_count, options.inputs,
                       std::max(1, options.replicate), options.mining};
  const std::string text = encodePartial(header, run.value());
  // Written beside the target and renamed, so a killed shard leaves no half partial.
  const std::string temporary = partial_path + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out.flush()) return kb::fail(temporary + ": cannot write the partial");
  }
  std::error_code ec;
  fs::rename(temporary, partial_path, ec);
  if (ec) return kb::fail(partial_path + ": cannot write the partial: " + ec.message());
  return kb::ok();
}

kb::Result<CorpusBuildSummary> mergeDecodedPartials(std::vector<PartialRun> parts,
                                                    CorpusBuildOptions options) {
  if (parts.empty()) return kb::fail("no partials to merge");
  const PartialHeader& first = parts.front().header;
  std::vector<int> seen(static_cast<size_t>(std::max(1, first.shard_count)), 0);
  for (const PartialRun& p : parts) {
    const PartialHeader& h = p.header;
    if (h.shard_count != first.shard_count || h.inputs != first.inputs ||
        h.replicate != first.replicate || h.mining.relpos_cap != first.mining.relpos_cap ||
        h.mining.stats_cap != first.mining.stats_cap || h.mining.seed != first.mining.seed ||
        h.mining.max_sibling_gap_m != first.mining.max_sibling_gap_m) {
      return kb::fail("partials of different builds: shard " + std::to_string(h.shard_index) + "/" +
                      std::to_string(h.shard_count) +
                      " differs from the first in its inputs, shard count, "
                      "replication or mining options; build every shard with the same command");
    }
    if (h.shard_index < 1 || h.shard_index > h.shard_count)
      return kb::fail("a partial names shard " + std::to_string(h.shard_index) + " of " +
                      std::to_string(h.shard_count));
    if (seen[static_cast<size_t>(h.shard_index - 1)]++)
      return kb::fail("shard " + std::to_string(h.shard_index) + " is given twice");
  }
  for (size_t k = 0; k < seen.size(); ++k) {
    if (!seen[k])
      return kb::fail("shard " + std::to_string(k + 1) + " of " + std::to_string(seen.size()) +
                      " is missing: merge needs every shard");
  }
  options.inputs = first.inputs;
  options.mining = first.mining;
  options.replicate = first.replicate;
  if (options.kb_path.empty()) return kb::fail("no KB path given (--kb)");
  auto lock = KbLock::acquire(options.kb_path);
  if (!lock) return lock.error();
  CorpusBuildSummary summary;
  auto taxonomy = openTarget(options, summary);
  if (!taxonomy) return taxonomy.error();
  const auto merge_start = Clock::now();
  MiningRun run = std::move(parts.front().run);
  for (size_t i = 1; i < parts.size(); ++i) {
    if (kb::Status s = mergeRuns(run, parts[i].run); !s) return s.error();
    parts[i].run = MiningRun{PriorAccumulator{}};
  }
  summary.read_seconds = secondsSince(merge_start);
  return writeMinedRun(std::move(run), options, taxonomy.value(), std::move(summary));
}

kb::Result<CorpusBuildSummary> mergePartials(const std::vector<std::string>& partial_paths,
                                             const CorpusBuildOptions& options) {
  std::vector<PartialRun> parts;
  for (const std::string& path : partial_paths) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return kb::fail(path + ": cannot read the partial");
    std::ostringstream text;
    text << in.rdbuf();
    auto part = decodePartial(text.str(), path);
    if (!part) return part.error();
    parts.push_back(std::move(part).value());
  }
  return mergeDecodedPartials(std::move(parts), options);
}

}  // namespace kbuild

namespace kbuild {

namespace {

// The merge state the KB keeps (the corpus_state table), decoded.
kb::Result<PartialRun> readMergeState(const std::string& kb_path) {
  auto db = kb::Database::open(kb_path, kb::Database::Mode::ReadOnly);
  if (!db) return db.error();
  const std::string none =
      kb_path +
      ": holds no merge state to add to (its priors were built before KBs kept it, or it has "
      "none); build it again with `kbuild build` over all its corpora, then --add works";
  auto has_table = (*db)->prepare(
      "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'corpus_state'");
  if (!has_table) return has_table.error();
  auto found = has_table->step();
  if (!found) return found.error();
  if (!found.value()) return kb::fail(none);  // a KB written before the table existed
  auto st = (*db)->prepare("SELECT text FROM corpus_state ORDER BY line");
  if (!st) return st.error();
  kb::Status failed = kb::ok();
  bool any = false;
  auto next = [&](std::string& line) {
    auto row = st->step();
    if (!row) failed = kb::Status(row.error());
    if (!row || !row.value()) return false;
    line = st->text(0);
    any = true;
    return true;
  };
  auto state = decodePartialLines(next, kb_path + " (its merge state, table corpus_state)");
  if (!failed) return failed.error();
  if (!any) return kb::fail(none);
  return state;
}

}  // namespace

kb::Result<CorpusBuildSummary> addCorpora(const std::vector<std::string>& corpora,
                                          const CorpusBuildOptions& options) {
  if (corpora.empty()) return kb::fail("no corpus to add (--add CORPUS)");
  if (options.kb_path.empty()) return kb::fail("no KB path given (--kb)");
  auto lock = KbLock::acquire(options.kb_path);
  if (!lock) return lock.error();
  CorpusBuildSummary summary;
  auto taxonomy = openTarget(options, summary);
  if (!taxonomy) return taxonomy.error();
  auto state = readMergeState(options.kb_path);
  if (!state) return state.error();
  PartialRun& earlier = state.value();
  for (const std::string& corpus : corpora) {
    for (const std::string& input : earlier.header.inputs) {
      if (fs::path(corpus).lexically_normal() == fs::path(input).lexically_normal())
        return kb::fail(corpus + ": already one of the corpora of " + options.kb_path +
                        " (--add takes new corpora only)");
    }
  }
  // Mine the new corpora as a full build would, after the earlier inputs' files.
  CorpusBuildOptions added = options;
  added.inputs = corpora;
  added.replicate = earlier.header.replicate;
  added.mining = earlier.header.mining;
  added.shard_index = added.shard_count = 1;
  added.first_file_ordinal = 0;
  for (uint32_t ordinal : earlier.run.file_ordinals)
    added.first_file_ordinal = std::max(added.first_file_ordinal, ordinal + 1);
  const auto read_start = Clock::now();
  auto run = mineCorpora(added, taxonomy.value());
  if (!run) return run.error();
  summary.read_seconds = secondsSince(read_start);
  // Both runs over the whole input list: the earlier inputs, then the new ones.
  const size_t before = earlier.run.input_scenes.size();
  earlier.run.input_scenes.resize(before + corpora.size(), -1);
  run->input_scenes.insert(run->input_scenes.begin(), before, -1);
  if (kb::Status s = mergeRuns(earlier.run, run.value()); !s) return s.error();
  CorpusBuildOptions whole = added;
  whole.inputs = earlier.header.inputs;
  whole.inputs.insert(whole.inputs.end(), corpora.begin(), corpora.end());
  return writeMinedRun(std::move(earlier.run), whole, taxonomy.value(), std::move(summary));
}

}  // namespace kbuild
