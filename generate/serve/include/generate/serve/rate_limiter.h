// Requests per client: one token bucket per client key (the peer address). A bucket holds up
// to `burst` tokens and refills at `per_second`; a request costs tokens and is refused when the
// bucket has too few. Thread-safe; buckets idle long enough to be full again are dropped, so
// memory stays bounded by the clients of the last minute or so.
#pragma once

#include <chrono>
#include <map>
#include <mutex>
#include <string>

namespace generate::serve {

class RateLimiter {
 public:
  using Clock = std::chrono::steady_clock;

  /// `per_second` <= 0 turns the limit off. [tokens/s, tokens]
  RateLimiter(double per_second, double burst) : per_second_(per_second), burst_(burst) {}

  /// Takes `cost` tokens from the client's bucket. Returns 0 when allowed, else the seconds to
  /// wait before a request of that cost would be (for Retry-After).
  double take(const std::string& client, double cost = 1, Clock::time_point now = Clock::now());

 private:
  struct Bucket {
    double tokens = 0;
    Clock::time_point at;
  };
  double per_second_, burst_;
  std::mutex mutex_;
  std::map<std::string, Bucket> buckets_;
};

}  // namespace generate::serve
