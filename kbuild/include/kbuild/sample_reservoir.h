// A bounded, mergeable, seeded random sample: bottom-k sampling. Every observation carries
// a place in the corpus (SampleOrder) and a pseudo-random priority hashed from that place and
// a seed; a reservoir keeps the `cap` observations of smallest priority and counts all of
// them. Because the kept set is a function of the observations alone (not of the order they
// arrive in, nor of how they were split), reservoirs filled by different threads, shards or
// MPI ranks merge into exactly the reservoir one pass would have filled: the bottom k of a
// union is the bottom k of the parts' bottom k's. Below the cap nothing is dropped.
#pragma once

#include <algorithm>
#include <cstdint>
#include <tuple>
#include <vector>

namespace kbuild {

/// Where an observation came from: replica (scale benchmarks), file ordinal in the build's
/// input list, scene within the file, item within the scene. Ordered lexicographically, in
/// the order a single-process build meets them.
struct SampleOrder {
  uint32_t replica = 0, file = 0, scene = 0, item = 0;
  friend bool operator<(const SampleOrder& a, const SampleOrder& b) {
    return std::tie(a.replica, a.file, a.scene, a.item) <
           std::tie(b.replica, b.file, b.scene, b.item);
  }
  friend bool operator==(const SampleOrder& a, const SampleOrder& b) {
    return std::tie(a.replica, a.file, a.scene, a.item) ==
           std::tie(b.replica, b.file, b.scene, b.item);
  }
};

/// The priority of the observation at `order` under `seed`: a 64-bit mix (splitmix64).
inline uint64_t samplePriority(uint64_t seed, const SampleOrder& order) {
  auto mix = [](uint64_t z) {
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  };
  uint64_t h = mix(seed);
  h = mix(h ^ ((uint64_t{order.replica} << 32) | order.file));
  return mix(h ^ ((uint64_t{order.scene} << 32) | order.item));
}

/// Row: any struct with `uint64_t priority` and `SampleOrder order` members.
template <typename Row>
class SampleReservoir {
 public:
  /// Offers one observation; `cap` is the most rows kept (the same for every call).
  void add(const Row& row, size_t cap) {
    ++total_;
    offer(row, cap);
  }
  /// Adds another reservoir of the same cap: totals add, the kept rows are re-chosen.
  void merge(const SampleReservoir& other, size_t cap) {
    total_ += other.total_;
    for (const Row& row : other.rows_) offer(row, cap);
  }
  /// Restores a reservoir read back from a partial (rows as kept, total as counted).
  void restore(std::vector<Row> rows, int64_t total, size_t cap) {
    rows_.clear();
    heap_ = false;
    total_ = total;
    for (const Row& row : rows) offer(row, cap);
  }
  /// Observations offered in all, kept or not.
  int64_t total() const { return total_; }
  /// The kept rows, in corpus order.
  std::vector<Row> sorted() const {
    std::vector<Row> out = rows_;
    std::sort(out.begin(), out.end(), [](const Row& a, const Row& b) { return a.order < b.order; });
    return out;
  }
  const std::vector<Row>& rows() const { return rows_; }
  /// Puts the kept rows in corpus order (rows() then lists them so); later offers still work.
  void sortRows() {
    std::sort(rows_.begin(), rows_.end(), [](const Row& a, const Row& b) { return a.order < b.order; });
    heap_ = false;
  }

 private:
  static bool before(const Row& a, const Row& b) {
    return a.priority != b.priority ? a.priority < b.priority : a.order < b.order;
  }
  void offer(const Row& row, size_t cap) {
    if (rows_.size() < cap) {
      if (rows_.size() == rows_.capacity())
        rows_.reserve(std::min(cap, std::max<size_t>(4, 2 * rows_.size())));
      rows_.push_back(row);
      return;
    }
    if (cap == 0) return;
    if (!heap_) {
      std::make_heap(rows_.begin(), rows_.end(), before);  // largest priority on top
      heap_ = true;
    }
    if (!before(row, rows_.front())) return;
    std::pop_heap(rows_.begin(), rows_.end(), before);
    rows_.back() = row;
    std::push_heap(rows_.begin(), rows_.end(), before);
  }

  std::vector<Row> rows_;
  int64_t total_ = 0;
  bool heap_ = false;
};

}  // namespace kbuild
