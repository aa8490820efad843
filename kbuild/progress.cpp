// The terminal progress meter. It writes to stderr only when stderr is a terminal; this is
// the one place in the libraries that touches a stream, and only when a tool asked for it.
#include "kbuild/progress.h"

#include <unistd.h>

#include <cstdio>

namespace kbuild {

ProgressMeter::ProgressMeter(std::string label, bool quiet)
    : label_(std::move(label)),
      enabled_(!quiet && isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_ - std::chrono::seconds(1)) {}

void ProgressMeter::update(size_t done, size_t total) {
  if (!enabled_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  auto now = std::chrono::steady_clock::now();
  if (done < total && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  double elapsed = std::chrono::duration<double>(now - start_).count();
  double rate = elapsed > 0 ? done / elapsed : 0;
  double left = rate > 0 ? (total - done) / rate : 0;
  std::fprintf(stderr, "\r%s [%zu/%zu] %.1f/s, %.0f s left   ", label_.c_str(), done, total,
               rate, left);
  std::fflush(stderr);
  drawn_ = true;
}

void ProgressMeter::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (drawn_) std::fputc('\n', stderr);
  drawn_ = false;
}

ProgressFn ProgressMeter::callback() {
  return [this](size_t done, size_t total) { update(done, total); };
}

}  // namespace kbuild
