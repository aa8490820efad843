// The prior miner's statistics (percentiles, sizes, kernel bandwidths) and minePriors(), a
// single pass of a PriorAccumulator over a list of scenes.
#include "kbuild/prior_miner.h"

#include <algorithm>
#include <cmath>

#include "kbuild/prior_accumulator.h"

namespace kbuild {

namespace {

// Scott's rule on the pooled spread, with floors so that a handful of identical samples still
// gives a usable kernel.
std::tuple<int, double, double> bandwidthOf(const std::vector<const RelPosSample*>& samples,
                                            int64_t total) {
  const double n = static_cast<double>(samples.size());
  double mx = 0, my = 0, sin_sum = 0, cos_sum = 0;
  for (const RelPosSample* s : samples) {
    mx += s->x_m;
    my += s->y_m;
    sin_sum += std::sin(s->theta_rad);
    cos_sum += std::cos(s->theta_rad);
  }
  mx /= n;
  my /= n;
  double var = 0;
  for (const RelPosSample* s : samples) var += (s->x_m - mx) * (s->x_m - mx) + (s->y_m - my) * (s->y_m - my);
  double sigma = std::sqrt(var / (2 * n));
  double r = std::min(1.0, std::hypot(sin_sum, cos_sum) / n);
  double circular_sd = r > 1e-9 ? std::sqrt(-2 * std::log(std::max(r, 1e-9))) : M_PI;
  const double n_total = static_cast<double>(total);
  double h_m = std::max(0.05, sigma * std::pow(n_total, -1.0 / 6.0));
  double h_rad = std::max(0.1, std::min(M_PI, circular_sd * std::pow(n_total, -1.0 / 5.0)));
  return {static_cast<int>(total), h_m, h_rad};
}

}  // namespace

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  double position = q * (v.size() - 1);
  size_t lo = static_cast<size_t>(std::floor(position));
  size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (position - lo) * (v[hi] - v[lo]);
}

std::tuple<int, double, double> relPosBandwidth(const std::vector<const RelPosSample*>& samples,
                                                int64_t total) {
  if (samples.empty()) return {static_cast<int>(total), 0.05, M_PI};
  return bandwidthOf(samples, total);
}

SizeStats sizeStats(const std::vector<kb::Vec3>& extents) {
  SizeStats s;
  s.n = static_cast<int>(extents.size());
  if (extents.empty()) return s;
  std::vector<double> largest;
  for (const kb::Vec3& e : extents) {
    s.width_m += e.x;
    s.depth_m += e.y;
    s.height_m += e.z;
    largest.push_back(std::max({e.x, e.y, e.z}));
  }
  s.width_m /= s.n;
  s.depth_m /= s.n;
  s.height_m /= s.n;
  s.p10 = percentile(largest, 0.1);
  s.p40 = percentile(largest, 0.4);
  s.p50 = percentile(largest, 0.5);
  s.p60 = percentile(largest, 0.6);
  s.p90 = percentile(largest, 0.9);
  return s;
}

std::map<std::string, SizeStats> subtreeSizes(const std::map<std::string, std::vector<kb::Vec3>>& extents,
                                              const kb::Taxonomy& taxonomy) {
  std::map<std::string, std::vector<kb::Vec3>> pooled;
  for (const auto& [category, list] : extents) {
    std::vector<std::string> lineage = taxonomy.contains(category) ? taxonomy.lineage(category)
                                                                   : std::vector<std::string>{category};
    for (const std::string& level : lineage) {
      std::vector<kb::Vec3>& into = pooled[level];
      into.insert(into.end(), list.begin(), list.end());
    }
  }
  std::map<std::string, SizeStats> out;
  for (const auto& [category, list] : pooled) out[category] = sizeStats(list);
  return out;
}

MinedPriors minePriors(const std::vector<CorpusScene>& scenes, const MiningOptions& options) {
  PriorAccumulator accumulator(options);
  for (size_t i = 0; i < scenes.size(); ++i) {
    accumulator.addScene(scenes[i], {0, 0, static_cast<uint32_t>(i)});
  }
  return accumulator.finish();
}

}  // namespace kbuild
