// kbuild: the offline KB builder. This file only parses flags into an options struct, calls
// the library, and prints the summary. Exit codes: 0 success; 1 the KB was not written (the
// message says why: nothing usable, an input failed or the library would shrink without
// --allow-shrink, another kbuild on the same KB, an unwritable KB); 2 bad flags; 3 written,
// but --strict and some model or input was skipped.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <cstdio>
#include <iostream>

#include "dash_arguments.h"
#include "kb/default_paths.h"
#include "kb/utf8.h"
#include "kbuild/corpus_build.h"
#include "kbuild/kb_dump.h"
#include "kbuild/model_import.h"
#include "summary_json.h"

namespace {

void printFailedInputs(const std::vector<kbuild::FailedInput>& failed) {
  if (failed.empty()) return;
  std::printf("inputs that failed (%zu):\n", failed.size());
  for (const kbuild::FailedInput& f : failed) std::printf("  %s: %s\n", f.path.c_str(), f.reason.c_str());
}

void printRepair(const kbuild::ModelImportSummary& s, bool verbose) {
  const kbuild::MeshRepairTotals& t = s.repair;
  if (t.models == 0) return;
  std::printf(
      "  mesh repair of %d models (%d changed): %lld -> %lld triangles, %lld vertices welded, "
      "%lld faces dropped, %lld flipped, %lld non-manifold kept apart%s\n",
      t.models, t.changed, static_cast<long long>(t.triangles_before),
      static_cast<long long>(t.triangles_after), static_cast<long long>(t.vertices_welded),
      static_cast<long long>(t.faces_dropped), static_cast<long long>(t.faces_flipped),
      static_cast<long long>(t.nonmanifold_faces), verbose ? ":" : "; --verbose lists them");
  if (verbose) {
    for (const kbuild::ImportIssue& r : s.repairs)
      std::printf("    %s\n", kbuild::formatIssue(r).c_str());
  }
  if (t.decimated > 0) {
    std::printf("  collision meshes for %d heavy models: %lld -> %lld triangles\n", t.decimated,
                static_cast<long long>(t.decimated_before),
                static_cast<long long>(t.decimated_after));
  }
}

void printSummary(const kbuild::ModelImportSummary& s, const std::string& kb_path, bool verbose) {
  std::printf("kbuild models: %d models in %s (%d analysed, %d reused, %d procedural), "
              "%d skipped, %d excluded (people, vehicles, exterior), %.1f s\n",
              s.imported, kb_path.c_str(), s.analysed, s.reused, s.procedural, s.skipped,
              s.excluded, s.seconds);
  if (s.check.ok + s.check.recategorised + s.check.kept_out > 0) {
    std::printf("  model check against the priors: %d ok, %d recategorised, %d kept out, %d unchecked\n",
                s.check.ok, s.check.recategorised, s.check.kept_out, s.check.unchecked);
  }
  printRepair(s, verbose);
  for (const kbuild::InputSummary& in : s.inputs) {
    std::printf("  %-60s %4d entries, %4d imported, %4d reused, %3d excluded, %3d skipped\n",
                in.path.c_str(), in.entries, in.imported, in.reused, in.excluded, in.skipped);
  }
  printFailedInputs(s.failed_inputs);
  size_t skipped = 0, warnings = 0;
  for (const kbuild::ImportIssue& issue : s.issues) (issue.skipped ? skipped : warnings)++;
  if (skipped > 0) {
    std::printf("skipped (%zu):\n", skipped);
    for (const kbuild::ImportIssue& issue : s.issues) {
      if (issue.skipped) std::printf("  %s\n", kbuild::formatIssue(issue).c_str());
    }
  }
  if (warnings > 0) {
    std::printf("warnings (%zu: imported anyway, e.g. a missing texture%s)%s\n", warnings,
                verbose ? "" : "; --verbose lists them", verbose ? ":" : "");
    for (const kbuild::ImportIssue& issue : s.issues) {
      if (verbose && !issue.skipped) std::printf("  %s\n", kbuild::formatIssue(issue).c_str());
    }
  }
  if (!s.notes.empty()) {
    std::printf("category notes (%zu names not in the curated table%s):\n", s.notes.size(),
                verbose ? "" : "; --verbose lists them all");
    size_t shown = 0;
    for (const kbuild::ImportIssue& note : s.notes) {
      if (!verbose && ++shown > 15) break;
      std::printf("  %s\n", kbuild::formatIssue(note).c_str());
    }
  }
}

void printBuildSummary(const kbuild::CorpusBuildSummary& s, const std::string& kb_path, bool verbose) {
  std::printf("kbuild build: %d scenes, %d objects, %d support relations, %d relative-position samples -> %s\n",
              s.scenes, s.objects, s.support_relations, s.relpos_samples, kb_path.c_str());
  std::printf("  %-14s %6s %7s %8s %8s %8s\n", "reader", "files", "scenes", "objects", "support", "skipped");
  for (const kbuild::ReaderCounts& r : s.readers) {
    std::printf("  %-14s %6d %7d %8d %8d %8d\n", r.reader.c_str(), r.files, r.scenes, r.objects,
                r.support_relations, r.skipped);
  }
  if (s.ssg_metres_per_unit > 0) std::printf("  Stanford SSG unit: %.5f m\n", s.ssg_metres_per_unit);
  std::printf("  model check: %d ok, %d recategorised, %d kept out, %d unchecked (kb model ID shows why)\n",
              s.check.ok, s.check.recategorised, s.check.kept_out, s.check.unchecked);
  std::printf("  time: read %.2f s, mine %.2f s, write %.2f s\n", s.read_seconds, s.mine_seconds, s.write_seconds);
  printFailedInputs(s.failed_inputs);
  if (!s.issues.empty()) {
    std::printf("problems (%zu%s):\n", s.issues.size(), verbose ? "" : "; --verbose lists them all");
    size_t shown = 0;
    for (const kbuild::ImportIssue& issue : s.issues) {
      if (!verbose && ++shown > 20) break;
      std::printf("  %s\n", kbuild::formatIssue(issue).c_str());
    }
  }
  if (!s.unmapped_labels.empty()) {
    std::printf("labels with no category (%zu; add them to data/corpus_labels.tsv):", s.unmapped_labels.size());
    size_t shown = 0;
    for (const auto& [label, n] : s.unmapped_labels) {
      if (!verbose && ++shown > 30) { std::printf(" ..."); break; }
      std::printf(" %s(%d)", label.c_str(), n);
    }
    std::printf("\n");
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"kbuild: builds a SceneSeer knowledge base (KB) from model catalogs and scene corpora"};
  app.require_subcommand(1);
  app.set_version_flag("--version", kb::versionText("kbuild"), "Print the version, the data folder and the default KB");
  app.footer(kb::defaultKbHelp());

  kbuild::ModelImportOptions options;
  options.kb_path = kb::defaultKbPath();
  bool quiet = false, strict = false, verbose = false, no_reuse = false, no_procedural = false;
  CLI::App* models = app.add_subcommand(
      "models", "Import furniture catalogs (.sh3f) and model folders (models.json) into the KB");
  models->add_option("inputs", options.inputs,
                     "Catalogs, folders of catalogs, or model folders (default: " +
                         kb::defaultCatalogDir() + ")");
  models->add_option("--kb", options.kb_path, "KB file to write")->capture_default_str();
  models->add_option("--store", options.store_dir, "Model store folder for GLB files (default: models/ beside the KB)");
  models->add_option("--data", options.data_dir, "Curated data folder (default: " + kb::dataDir() + ")");
  models->add_option("--threads", options.threads, "Worker threads (default: one per core)");
  models->add_flag("--keep-excluded", options.keep_excluded, "Keep people, vehicles and exterior pieces");
  models->add_flag("--no-procedural", no_procedural, "Leave out the project's procedural models");
  models->add_flag("--no-reuse", no_reuse, "Analyse every model again even when unchanged");
  models->add_flag("--strict", strict, "Exit with status 3 when any model or input was skipped");
  models->add_flag("--allow-shrink", options.allow_shrink,
                   "Write the KB even when an input failed or it would hold fewer models than before");
  models->add_flag("--quiet,-q", quiet, "No progress meter");
  models->add_flag("--verbose,-v", verbose, "List every category note");
  bool json = false;
  models->add_flag("--json", json, "Print the summary as JSON (counts, failed inputs, problems)");

  kbuild::CorpusBuildOptions build_options;
  build_options.kb_path = kb::defaultKbPath();
  bool build_strict = false, build_verbose = false;
  CLI::App* build = app.add_subcommand(
      "build", "Mine spatial priors from scene corpora into a KB that holds the model library");
  build->add_option("corpora", build_options.inputs,
                    "Corpus folders or files: Stanford SSG, .sh3d homes, ProcTHOR, scene JSON "
                    "(default: the embedded corpus " + kb::dataDir() + "/scenes)");
  build->add_option("--kb", build_options.kb_path, "KB file to update")->capture_default_str();
  build->add_option("--data", build_options.data_dir, "Curated data folder");
  build->add_option("--ssg-unit", build_options.ssg_metres_per_unit,
                    "Metres per Stanford SSG unit (default: estimated from the scenes)");
  build->add_option("--replicate", build_options.replicate, "Repeat every scene N times (benchmarks)");
  build->add_flag("--strict", build_strict, "Exit with status 3 when anything was skipped");
  build->add_flag("--allow-shrink", build_options.allow_shrink,
                  "Write the KB even when an input failed or fewer scenes were read than before");
  build->add_flag("--verbose,-v", build_verbose, "List every problem and unmapped label");
  bool build_json = false, build_quiet = false;
  build->add_flag("--json", build_json, "Print the summary as JSON (counts, failed inputs, problems)");
  build->add_flag("--quiet,-q", build_quiet, "No progress meter (it is also off when stderr is not a terminal)");
  build->add_option("--threads", build_options.threads, "Mining threads (default: one per core)");
  build
      ->add_option(
          "--relpos-cap", build_options.mining.relpos_cap,
          "Relative-position samples kept per (object, reference, relation); totals stay exact")
      ->capture_default_str();

  std::vector<std::string> add;
  build->add_option("--add", add,
                    "Add these corpora to the KB's priors (as a full build over all its corpora "
                    "would give), without mining its earlier ones again");
  std::string shard, partial;
  build->add_option("--shard", shard,
                    "Mine only shard K of N of the input files (K/N, 1-based); needs --partial");
  build->add_option("--partial", partial,
                    "With --shard: write the shard's partial result here for `kbuild merge`");

  std::vector<std::string> partials;
  kbuild::CorpusBuildOptions merge_options;
  merge_options.kb_path = kb::defaultKbPath();
  CLI::App* merge = app.add_subcommand(
      "merge", "Combine the partials of every shard into the KB (kbuild build --shard)");
  merge->add_option("partials", partials, "Partial files, one per shard")->required();
  merge->add_option("--kb", merge_options.kb_path, "KB file to update")->capture_default_str();
  merge->add_flag("--allow-shrink", merge_options.allow_shrink,
                  "Write the KB even when an input failed or fewer scenes were read than before");
  bool merge_json = false;
  merge->add_flag("--json", merge_json, "Print the summary as JSON (as kbuild build --json)");

  std::string dump_kb;
  CLI::App* dump =
      app.add_subcommand("dump", "Print a KB's tables as sorted text lines (to compare builds)");
  dump->add_option("kb", dump_kb, "KB file")->required();

  if (kb::Status s = kb::checkArgumentsUtf8(argc, argv); !s) {
    std::fprintf(stderr, "kbuild: %s\n", s.error().message.c_str());
    return 2;
  }
  sceneseer_cli::refuseDash(app, {});  // kbuild reads and writes files only
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  if (build_verbose) build_options.problems_listed = SIZE_MAX;
  if (verbose) options.problems_listed = SIZE_MAX;
  if (*dump) {
    auto text = kbuild::canonicalDump(dump_kb);
    if (!text) {
      std::fprintf(stderr, "kbuild: %s\n", text.error().message.c_str());
      return 1;
    }
    std::fwrite(text->data(), 1, text->size(), stdout);
    return 0;
  }
  if (*merge) {
    auto merged = kbuild::mergePartials(partials, merge_options);
    if (!merged) {
      if (merge_json) std::fputs(errorJson(merged.error().message).c_str(), stdout);
      std::fprintf(stderr, "kbuild: %s\n", merged.error().message.c_str());
      return 1;
    }
    if (merge_json)
      std::fputs(corpusBuildJson(merged.value(), merge_options.kb_path).c_str(), stdout);
    else
      printBuildSummary(merged.value(), merge_options.kb_path, false);
    return 0;
  }
  if (*build && (!shard.empty() || !partial.empty())) {
    int k = 0, n = 0;
    char extra = 0;
    if (shard.empty() || partial.empty() ||
        std::sscanf(shard.c_str(), "%d/%d%c", &k, &n, &extra) != 2 || k < 1 || n < 1 || k > n) {
      std::fprintf(
          stderr,
          "kbuild: --shard K/N (1 <= K <= N) and --partial FILE go together (got --shard '%s')\n",
          shard.c_str());
      return 2;
    }
    if (build_json) {
      std::fprintf(stderr, "kbuild: --json does not go with --shard (a shard writes a partial; "
                           "`kbuild merge --json` prints the summary)\n");
      return 2;
    }
    build_options.shard_index = k;
    build_options.shard_count = n;
    if (kb::Status s = kbuild::buildPartial(build_options, partial); !s) {
      std::fprintf(stderr, "kbuild: %s\n", s.error().message.c_str());
      return 1;
    }
    std::printf("kbuild build: shard %d/%d -> %s\n", k, n, partial.c_str());
    return 0;
  }
  if (*build && !add.empty() && !build_options.inputs.empty()) {
    std::fprintf(stderr, "kbuild: with --add, name the corpora to add after --add only\n");
    return 2;
  }
  if (*build) {
    kbuild::ProgressMeter meter("mining corpus files", build_quiet);
    build_options.on_progress = meter.callback();
    auto built = add.empty() ? kbuild::buildPriors(build_options)
                             : kbuild::addCorpora(add, build_options);
    meter.finish();
    if (!built) {
      if (build_json) std::fputs(errorJson(built.error().message).c_str(), stdout);
      std::fprintf(stderr, "kbuild: %s\n", built.error().message.c_str());
      return 1;
    }
    if (build_json)
      std::fputs(corpusBuildJson(built.value(), build_options.kb_path).c_str(), stdout);
    else
      printBuildSummary(built.value(), build_options.kb_path, build_verbose);
    int skipped = 0;
    for (const auto& issue : built->issues) skipped += issue.skipped ? 1 : 0;
    if (build_strict && skipped > 0) {
      std::fprintf(stderr, "kbuild: --strict: %d items were skipped\n", skipped);
      return 3;
    }
    return 0;
  }

  options.reuse = !no_reuse;
  options.procedural = !no_procedural;
  kbuild::ProgressMeter meter("importing models", quiet);
  options.on_progress = meter.callback();
  auto summary = kbuild::importModels(options);
  meter.finish();
  if (!summary) {
    if (json) std::fputs(errorJson(summary.error().message).c_str(), stdout);
    std::fprintf(stderr, "kbuild: %s\n", summary.error().message.c_str());
    return 1;
  }
  if (json)
    std::fputs(modelImportJson(summary.value(), options.kb_path).c_str(), stdout);
  else
    printSummary(summary.value(), options.kb_path, verbose);
  if (strict && (summary->skipped > 0 || !summary->failed_inputs.empty())) {
    std::fprintf(stderr, "kbuild: --strict: %d models and %zu inputs were skipped\n", summary->skipped,
                 summary->failed_inputs.size());
    return 3;
  }
  return 0;
}
