// Benchmark of `kbuild models` on the Debian catalogs: a cold import (every model loaded,
// analysed and converted) and a warm one (unchanged inputs, analysis reused), each repeated
// and reported as the median, with the ratio. Usage:
//   bench_model_import [--runs N] [--threads T] [CATALOG...]
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "kb/default_paths.h"
#include "kbuild/model_import.h"

namespace fs = std::filesystem;

namespace {
double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

int main(int argc, char** argv) {
  int runs = 3, threads = 0;
  std::vector<std::string> inputs;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc) runs = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--threads") && i + 1 < argc) threads = std::atoi(argv[++i]);
    else inputs.push_back(argv[i]);
  }
  const fs::path dir = fs::temp_directory_path() / ("bench-import-" + std::to_string(getpid()));
  fs::create_directories(dir);
  kbuild::ModelImportOptions options;
  options.inputs = inputs;
  options.kb_path = (dir / "bench.kb").string();
  options.threads = threads;

  std::vector<double> cold, warm;
  kbuild::ModelImportSummary last;
  for (int r = 0; r < runs; ++r) {
    fs::remove_all(dir / "models");
    fs::remove(options.kb_path);
    options.reuse = false;
    auto s = kbuild::importModels(options);
    if (!s) {
      std::fprintf(stderr, "bench_model_import: %s\n", s.error().message.c_str());
      return 1;
    }
    cold.push_back(s->seconds);
    last = s.value();
    std::printf("cold run %d: %.2f s, %d models (%d analysed, %d skipped)\n", r + 1, s->seconds,
                s->imported, s->analysed, s->skipped);
  }
  for (int r = 0; r < runs; ++r) {
    options.reuse = true;
    auto s = kbuild::importModels(options);
    if (!s) return 1;
    warm.push_back(s->seconds);
    std::printf("warm run %d: %.2f s, %d models (%d reused)\n", r + 1, s->seconds, s->imported, s->reused);
  }
  unsigned cores = threads > 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
  std::printf("\nmodel import, %d models, %u threads, median of %d runs:\n", last.imported, cores, runs);
  std::printf("  cold (load + analyse + GLB): %.2f s  (%.1f ms per model)\n", median(cold),
              1000.0 * median(cold) / std::max(1, last.imported));
  std::printf("  warm (unchanged inputs):     %.2f s  (%.1fx faster)\n", median(warm),
              median(cold) / std::max(1e-9, median(warm)));
  fs::remove_all(dir);
  return 0;
}
