// Benchmark of `kbuild build` (reading, mining and writing priors; model analysis excluded):
// the corpora as given and replicated 10x and 100x, each in its own process so that peak
// memory (max RSS) is per run. Prints the median wall time of the repeats and the cost per
// scene, which should stay flat as the corpus grows. Usage:
//   bench_kb_build --kb MODELS.kb [--runs N] [--scales 1,10,100] [--threads N] [--relpos-cap N]
//   CORPUS...
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "kbuild/corpus_build.h"

namespace fs = std::filesystem;

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct RunResult {
  double seconds = 0, read = 0, mine = 0, write = 0;
  int scenes = 0;
  long max_rss_kb = 0;
  bool ok = false;
};

// Runs one build in a child process; the child reports its timings through a pipe.
RunResult runOnce(const kbuild::CorpusBuildOptions& options) {
  int fds[2];
  if (pipe(fds) != 0) return {};
  pid_t child = fork();
  if (child == 0) {
    close(fds[0]);
    auto start = std::chrono::steady_clock::now();
    auto summary = kbuild::buildPriors(options);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    char text[256];
    int n = summary ? std::snprintf(text, sizeof text, "%f %f %f %f %d\n", seconds, summary->read_seconds,
                                    summary->mine_seconds, summary->write_seconds, summary->scenes)
                    : std::snprintf(text, sizeof text, "error %s\n", summary.error().message.c_str());
    if (write(fds[1], text, n) < 0) _exit(2);
    _exit(summary ? 0 : 1);
  }
  close(fds[1]);
  char buffer[512] = {0};
  ssize_t got = read(fds[0], buffer, sizeof buffer - 1);
  close(fds[0]);
  int status = 0;
  struct rusage usage{};
  wait4(child, &status, 0, &usage);
  RunResult r;
  if (got <= 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    std::fprintf(stderr, "bench_kb_build: run failed: %s\n", buffer);
    return r;
  }
  std::istringstream in(buffer);
  in >> r.seconds >> r.read >> r.mine >> r.write >> r.scenes;
  r.max_rss_kb = usage.ru_maxrss;
  r.ok = true;
  return r;
}
}  // namespace

int main(int argc, char** argv) {
  std::string kb_path;
  int runs = 3;
  std::vector<int> scales = {1, 10, 100};
  std::vector<std::string> corpora;
  int threads = 0;
  size_t relpos_cap = kbuild::MiningOptions::kDefaultRelPosCap;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--kb") && i + 1 < argc) kb_path = argv[++i];
    else if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc)
      threads = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--relpos-cap") && i + 1 < argc)
      relpos_cap = std::strtoul(argv[++i], nullptr, 10);
    else if (!std::strcmp(argv[i], "--scales") && i + 1 < argc) {
      scales.clear();
      std::stringstream list(argv[++i]);
      for (std::string item; std::getline(list, item, ',');) scales.push_back(std::atoi(item.c_str()));
    } else corpora.push_back(argv[i]);
  }
  if (kb_path.empty()) {
    std::fprintf(stderr,
                 "usage: bench_kb_build --kb MODELS.kb [--runs N] [--scales 1,10,100] [--threads "
                 "N] [--relpos-cap N] CORPUS...\n");
    return 2;
  }
  // Work on a copy so that the given KB is never changed.
  const fs::path dir = fs::temp_directory_path() / ("bench-kb-build-" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path copy = dir / "bench.kb";
  fs::copy_file(kb_path, copy, fs::copy_options::overwrite_existing);

  std::printf("%-8s %8s %10s %10s %10s %10s %12s %12s\n", "scale", "scenes", "median s", "read s",
              "mine s", "write s", "ms/scene", "max RSS MB");
  for (int scale : scales) {
    kbuild::CorpusBuildOptions options;
    options.inputs = corpora;
    options.kb_path = copy.string();
    options.replicate = scale;
    options.threads = threads;
    options.mining.relpos_cap = relpos_cap;
    options.allow_shrink = true;  // a copy: its priors may come from another corpus
    std::vector<double> total, read, mine, written;
    long rss = 0;
    int scenes = 0;
    for (int r = 0; r < runs; ++r) {
      RunResult result = runOnce(options);
      if (!result.ok) return 1;
      total.push_back(result.seconds);
      read.push_back(result.read);
      mine.push_back(result.mine);
      written.push_back(result.write);
      rss = std::max(rss, result.max_rss_kb);
      scenes = result.scenes;
    }
    std::printf("%-8d %8d %10.2f %10.2f %10.2f %10.2f %12.3f %12.1f\n", scale, scenes, median(total),
                median(read), median(mine), median(written), 1000.0 * median(total) / std::max(1, scenes),
                rss / 1024.0);
    std::fflush(stdout);
  }
  fs::remove_all(dir);
  return 0;
}
