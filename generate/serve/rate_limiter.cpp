// Token buckets, refilled lazily on each take().
#include "generate/serve/rate_limiter.h"

#include <algorithm>

namespace generate::serve {

double RateLimiter::take(const std::string& client, double cost, Clock::time_point now) {
  if (per_second_ <= 0) return 0;
  std::lock_guard<std::mutex> lock(mutex_);
  if (buckets_.size() > 4096) {
    // Drop buckets that have refilled completely: they carry no state worth keeping.
    std::erase_if(buckets_, [&](const auto& entry) {
      const double idle = std::chrono::duration<double>(now - entry.second.at).count();
      return entry.second.tokens + idle * per_second_ >= burst_;
    });
  }
  auto [it, fresh] = buckets_.try_emplace(client, Bucket{burst_, now});
  Bucket& b = it->second;
  if (!fresh) {
    const double elapsed = std::max(0.0, std::chrono::duration<double>(now - b.at).count());
    b.tokens = std::min(burst_, b.tokens + elapsed * per_second_);
    b.at = now;
  }
  if (b.tokens >= cost) {
    b.tokens -= cost;
    return 0;
  }
  return (cost - b.tokens) / per_second_;
}

}  // namespace generate::serve
