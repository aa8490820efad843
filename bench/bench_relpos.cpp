// Benchmark of the relative-position prior as layout scores it: the brute-force scan over every
// sample (what layout.cpp did) against RelPosIndex (a FLANN k-d tree per category pair), on the
// KB's category pairs with the most samples. Queries are drawn near the samples (where layout
// proposes) and uniformly around them; both answers are checked to agree.
//   bench_relpos --kb KB [--pairs N] [--queries Q]
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "generate/relpos_index.h"
#include "kb/knowledge_base.h"
#include "kb/priors.h"
#include "kb/sqlite_db.h"

using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  std::string kb_path;
  int pairs = 8, queries = 20000;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--kb") && i + 1 < argc) kb_path = argv[++i];
    else if (!std::strcmp(argv[i], "--pairs") && i + 1 < argc) pairs = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--queries") && i + 1 < argc) queries = std::atoi(argv[++i]);
  }
  if (kb_path.empty()) {
    std::fprintf(stderr, "usage: bench_relpos --kb KB [--pairs N] [--queries Q]\n");
    return 2;
  }
  auto kb = kb::KnowledgeBase::open(kb_path);
  if (!kb) {
    std::fprintf(stderr, "%s\n", kb.error().message.c_str());
    return 1;
  }
  auto priors = (*kb)->priors();
  if (!priors || (*priors)->empty()) {
    std::fprintf(stderr, "the KB has no priors\n");
    return 1;
  }
  // The pairs with the most samples.
  auto db = kb::Database::open(kb_path, kb::Database::Mode::ReadOnly);
  if (!db) return 1;
  auto st = (*db)->prepare(
      "SELECT obj, ref, relation, COUNT(*) AS n FROM relpos_samples GROUP BY obj, ref, relation ORDER BY n DESC LIMIT ?");
  if (!st) return 1;
  st->bind(1, pairs);
  struct Pair {
    std::string obj, ref, relation;
  };
  std::vector<Pair> list;
  for (auto row = st->step(); row && *row; row = st->step()) list.push_back({st->text(0), st->text(1), st->text(2)});

  std::printf("%-34s %7s %11s %11s %8s %10s\n", "pair", "samples", "brute us/q", "flann us/q", "speed-up", "max diff");
  std::mt19937_64 rng(1);
  double total_brute = 0, total_flann = 0;
  for (const Pair& p : list) {
    auto answer = (*priors)->relativePositions(p.obj, p.ref, p.relation);
    if (!answer || answer->samples.empty()) continue;
    const kb::RelPosAnswer& a = *answer;
    // Queries: half near a sample (within two bandwidths), half anywhere around them.
    std::vector<std::array<double, 3>> qs;
    std::normal_distribution<double> near(0, 2 * a.bandwidth_m), turn(0, 2 * a.bandwidth_rad);
    std::uniform_real_distribution<double> wide(-3, 3), any_turn(-kb::kPi, kb::kPi);
    std::uniform_int_distribution<size_t> pick(0, a.samples.size() - 1);
    for (int q = 0; q < queries; ++q) {
      if (q % 2 == 0) {
        const kb::RelPos& s = a.samples[pick(rng)];
        qs.push_back({s.x_m + near(rng), s.y_m + near(rng), s.theta_rad + turn(rng)});
      } else {
        qs.push_back({wide(rng), wide(rng), any_turn(rng)});
      }
    }
    const auto t0 = Clock::now();
    generate::RelPosIndex index(a);
    const auto t1 = Clock::now();
    std::vector<double> brute(qs.size()), tree(qs.size());
    for (size_t q = 0; q < qs.size(); ++q) brute[q] = generate::relposKernelBruteForce(a, qs[q][0], qs[q][1], qs[q][2]);
    const auto t2 = Clock::now();
    for (size_t q = 0; q < qs.size(); ++q) tree[q] = index.kernel(qs[q][0], qs[q][1], qs[q][2]);
    const auto t3 = Clock::now();
    double max_diff = 0;
    for (size_t q = 0; q < qs.size(); ++q) {
      if (brute[q] >= generate::kRelPosFloor) max_diff = std::max(max_diff, std::abs(brute[q] - tree[q]));
    }
    const double us_brute = std::chrono::duration<double, std::micro>(t2 - t1).count() / qs.size();
    const double us_flann = std::chrono::duration<double, std::micro>(t3 - t2).count() / qs.size();
    total_brute += us_brute;
    total_flann += us_flann;
    const std::string name = p.obj + " | " + p.ref + " (" + (p.relation == "sibling" ? "sib" : "c-p") + ")";
    std::printf("%-34.34s %7zu %11.2f %11.2f %7.1fx %10.1e   (tree built in %.2f ms)\n", name.c_str(),
                a.samples.size(), us_brute, us_flann, us_brute / us_flann, max_diff,
                std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  if (total_flann > 0) std::printf("mean over pairs: brute %.2f us, flann %.2f us, speed-up %.1fx\n",
                                   total_brute / list.size(), total_flann / list.size(), total_brute / total_flann);
  return 0;
}
