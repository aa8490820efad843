// The relative-position prior P_relpos(x, y, theta | C_obj, C_ref, R) as layout scores it: the
// kernel similarity of a placement to the nearest corpus sample, max over samples of
// exp(-d^2 / (2 h^2) - dtheta^2 / (2 t^2)) with the KB's bandwidths h (metres) and t (radians).
//
// RelPosIndex answers it from a FLANN k-d tree over the samples embedded as
// (x, y) / (sqrt 2 h) and (cos theta, sin theta) / (sqrt 2 t): the embedded squared distance
// never exceeds the kernel's exponent (a chord is no longer than its arc), so the k nearest
// give a first answer b and a radius search of -ln b finds every sample that could beat it;
// the answer equals the brute-force maximum (relposKernelBruteForce) whenever it is above
// kRelPosFloor. FLANN stays inside relpos_index_flann.cpp.
#pragma once

#include <memory>
#include <vector>

#include "kb/priors.h"

namespace generate {

/// Kernel values below this are answered as they come (anything this small scores as none).
inline constexpr double kRelPosFloor = 1e-4;

class RelPosIndex {
 public:
  /// Builds the tree over the answer's samples with its bandwidths (> 0).
  explicit RelPosIndex(const kb::RelPosAnswer& answer);
  RelPosIndex(RelPosIndex&&) noexcept;
  RelPosIndex& operator=(RelPosIndex&&) noexcept;
  ~RelPosIndex();

  size_t size() const;
  /// The kernel score of a placement at (x_m, y_m) turned by theta_rad in the reference's
  /// frame; 0 without samples.
  double kernel(double x_m, double y_m, double theta_rad) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The same score by a scan over every sample (what layout did before the index).
double relposKernelBruteForce(const kb::RelPosAnswer& answer, double x_m, double y_m, double theta_rad);

}  // namespace generate
