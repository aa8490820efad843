// RelPosIndex on FLANN's single k-d tree (exact search in four dimensions): the only file of
// generate that includes FLANN.
#include "generate/relpos_index.h"

#include <flann/flann.hpp>

#include <algorithm>
#include <cmath>

#include "kb/oriented_box.h"

namespace generate {

namespace {
constexpr int kNeighbours = 4;
}  // namespace

struct RelPosIndex::Impl {
  kb::RelPosAnswer answer;
  double sx = 1, st = 1;  // embedding scales
  std::vector<float> data;
  std::unique_ptr<flann::Index<flann::L2_Simple<float>>> index;

  void embed(double x, double y, double theta, float* out) const {
    out[0] = static_cast<float>(x * sx);
    out[1] = static_cast<float>(y * sx);
    out[2] = static_cast<float>(std::cos(theta) * st);
    out[3] = static_cast<float>(std::sin(theta) * st);
  }
  double exact(size_t k, double x, double y, double theta) const {
    const kb::RelPos& s = answer.samples[k];
    const double h2 = 2 * answer.bandwidth_m * answer.bandwidth_m;
    const double t2 = 2 * answer.bandwidth_rad * answer.bandwidth_rad;
    const double d2 = (x - s.x_m) * (x - s.x_m) + (y - s.y_m) * (y - s.y_m);
    const double dt = kb::wrapAngle(theta - s.theta_rad);
    return std::exp(-d2 / h2 - dt * dt / t2);
  }
};

RelPosIndex::RelPosIndex(const kb::RelPosAnswer& answer) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.answer = answer;
  m.sx = 1.0 / (std::sqrt(2.0) * std::max(answer.bandwidth_m, 1e-6));
  m.st = 1.0 / (std::sqrt(2.0) * std::max(answer.bandwidth_rad, 1e-6));
  const size_t n = answer.samples.size();
  if (n == 0) return;
  m.data.resize(4 * n);
  for (size_t k = 0; k < n; ++k) {
    const kb::RelPos& s = answer.samples[k];
    m.embed(s.x_m, s.y_m, s.theta_rad, &m.data[4 * k]);
  }
  flann::Matrix<float> points(m.data.data(), n, 4);
  m.index = std::make_unique<flann::Index<flann::L2_Simple<float>>>(points, flann::KDTreeSingleIndexParams(8));
  m.index->buildIndex();
}

RelPosIndex::RelPosIndex(RelPosIndex&&) noexcept = default;
RelPosIndex& RelPosIndex::operator=(RelPosIndex&&) noexcept = default;
RelPosIndex::~RelPosIndex() = default;

size_t RelPosIndex::size() const { return impl_->answer.samples.size(); }

double RelPosIndex::kernel(double x, double y, double theta) const {
  const Impl& m = *impl_;
  if (!m.index) return 0;
  float q[4];
  m.embed(x, y, theta, q);
  flann::Matrix<float> query(q, 1, 4);
  const int k = static_cast<int>(std::min<size_t>(kNeighbours, m.answer.samples.size()));
  std::vector<size_t> idx(static_cast<size_t>(k));
  std::vector<float> dist(static_cast<size_t>(k));
  flann::Matrix<size_t> indices(idx.data(), 1, static_cast<size_t>(k));
  flann::Matrix<float> dists(dist.data(), 1, static_cast<size_t>(k));
  flann::SearchParams params(flann::FLANN_CHECKS_UNLIMITED);
  m.index->knnSearch(query, indices, dists, k, params);
  double best = 0;
  for (int j = 0; j < k; ++j) best = std::max(best, m.exact(idx[static_cast<size_t>(j)], x, y, theta));
  if (best < kRelPosFloor) return best;
  // Every sample that could beat `best` lies within -ln(best) (squared) in the embedding.
  const float radius = static_cast<float>(-std::log(best)) + 1e-6f;
  std::vector<std::vector<size_t>> within;
  std::vector<std::vector<float>> within_d;
  m.index->radiusSearch(query, within, within_d, radius, params);
  for (size_t j : within[0]) best = std::max(best, m.exact(j, x, y, theta));
  return best;
}

double relposKernelBruteForce(const kb::RelPosAnswer& a, double x, double y, double theta) {
  const double h2 = 2 * a.bandwidth_m * a.bandwidth_m, t2 = 2 * a.bandwidth_rad * a.bandwidth_rad;
  double best = 0;
  for (const kb::RelPos& s : a.samples) {
    const double d2 = (x - s.x_m) * (x - s.x_m) + (y - s.y_m) * (y - s.y_m);
    const double dt = kb::wrapAngle(theta - s.theta_rad);
    best = std::max(best, std::exp(-d2 / h2 - dt * dt / t2));
  }
  return best;
}

}  // namespace generate
