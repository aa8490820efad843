// kbuild-mpi: `kbuild build` divided across MPI ranks (`mpirun -np N kbuild-mpi build ...`).
// Parses the same build flags, then calls mpiBuildPriors(); rank 0 prints the summary and
// every rank exits 0 on success, 1 on a build error, 2 on bad flags.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <string>

#include "dash_arguments.h"
#include "kb/default_paths.h"
#include "kbuild/mpi_build.h"

int main(int argc, char** argv) {
  // --version needs no MPI runtime (and works outside mpirun).
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--version") {
      std::printf("%s\n", kb::versionText("kbuild-mpi").c_str());
      return 0;
    }
  }
  auto place = kbuild::startMpi(&argc, &argv);
  if (!place) {
    std::fprintf(stderr, "kbuild-mpi: %s\n", place.error().message.c_str());
    return 1;
  }
  CLI::App app{
      "kbuild-mpi: mines scene corpora into a KB across MPI ranks (mpirun -np N kbuild-mpi build "
      "...)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", kb::versionText("kbuild-mpi"), "Print the version, the data folder and the default KB");
  kbuild::CorpusBuildOptions options;
  options.kb_path = kb::defaultKbPath();
  options.threads = 1;  // one rank per core is the MPI way
  CLI::App* build = app.add_subcommand(
      "build", "Mine spatial priors; rank r mines shard r+1 of N, rank 0 writes the KB");
  build->add_option("corpora", options.inputs,
                    "Corpus folders or files (default: the embedded corpus)");
  build->add_option("--kb", options.kb_path, "KB file to update")->capture_default_str();
  build->add_option("--data", options.data_dir, "Curated data folder");
  build->add_option("--ssg-unit", options.ssg_metres_per_unit, "Metres per Stanford SSG unit");
  build->add_option("--replicate", options.replicate, "Repeat every scene N times (benchmarks)");
  build->add_option("--threads", options.threads, "Mining threads per rank (default 1)");
  build
      ->add_option("--relpos-cap", options.mining.relpos_cap,
                   "Relative-position samples kept per key")
      ->capture_default_str();
  build->add_flag("--allow-shrink", options.allow_shrink, "Write the KB even when an input failed");
  sceneseer_cli::refuseDash(app, {});
  int code = 0;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    code = app.exit(e) == 0 ? 0 : 2;
    kbuild::finishMpi();
    return code;
  }
  auto built = kbuild::mpiBuildPriors(place.value(), options);
  if (!built) {
    std::fprintf(stderr, "kbuild-mpi: rank %d: %s\n", place->rank, built.error().message.c_str());
    code = 1;
  } else if (built->has_value()) {
    const kbuild::CorpusBuildSummary& s = **built;
    std::printf(
        "kbuild-mpi build: %d ranks, %d scenes, %d objects, %d relative-position samples -> %s\n",
        place->ranks, s.scenes, s.objects, s.relpos_samples, options.kb_path.c_str());
  }
  kbuild::finishMpi();
  return code;
}
