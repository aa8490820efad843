// Progress of a long step, reported by the libraries through a callback and drawn by the
// tools. The meter draws "label [done/total] rate/s, ETA" on one terminal line, and stays
// silent when stderr is not a terminal (CI, pipes) or when asked to be quiet.
#pragma once

#include <chrono>
#include <cstddef>
#include <functional>
#include <mutex>
#include <string>

namespace kbuild {

/// Called with the number of items done and the total; may be called from worker threads.
using ProgressFn = std::function<void(size_t done, size_t total)>;

class ProgressMeter {
 public:
  /// quiet forces silence; otherwise the meter draws only when stderr is a terminal.
  ProgressMeter(std::string label, bool quiet);
  /// Thread-safe; redraws at most ten times a second and always on the last item.
  void update(size_t done, size_t total);
  /// Ends the line if anything was drawn.
  void finish();
  ProgressFn callback();

 private:
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  std::mutex mutex_;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace kbuild
