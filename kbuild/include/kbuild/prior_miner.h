// Mines the spatial priors of the paper's appendix from a corpus whose objects already carry
// project categories: occurrence, counts, support, surfaces, attachment, relative positions
// with KDE bandwidths, sizes, co-occurrence and the gap statistics that ground spatial words.
//
// Observations are kept at the category the corpus gave; aggregation over the taxonomy and
// backoff happen at query time (kb/priors.h), so the tables stay exact counts. Sizes are the
// exception: percentiles cannot be merged later, so with a taxonomy each size row already
// covers the category's whole subtree. The output is
// deterministic: the same scenes in the same order give the same rows in the same order.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "kb/taxonomy.h"
#include "kbuild/corpus.h"

namespace kbuild {

/// One relative-position sample; the names are indices into MinedPriors::relpos_names (a
/// sample is 48 bytes, not four strings: a KB's samples may number millions).
struct RelPosSample {
  int obj = 0, ref = 0, scene_type = 0, relation = 0;  ///< relation: "child_parent" or "sibling"
  double x_m = 0, y_m = 0, z_m = 0, theta_rad = 0;
};

struct SizeStats {
  int n = 0;
  double width_m = 0, depth_m = 0, height_m = 0;  ///< means
  double p10 = 0, p40 = 0, p50 = 0, p60 = 0, p90 = 0;  ///< of the largest extent
};

struct GapStats {
  int pairs = 0;
  double p10 = 0, p50 = 0, p90 = 0;
};

struct RoomStats {
  int rooms = 0;
  double area_p10 = 0, area_p50 = 0, area_p90 = 0;  ///< [m2]
  double coverage_p50 = 0;        ///< share of the floor under floor-standing objects
  double objects_per_m2_p50 = 0;  ///< floor-standing objects per m2
};

struct MinedPriors {
  std::map<std::string, int> scene_types;  ///< scene type -> scenes
  /// (scene type, category) -> (scenes with it, instances)
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> occurrence;
  /// (scene type, category, n) -> scenes with exactly n
  std::map<std::tuple<std::string, std::string, int>, int> object_counts;
  /// (child, parent, surface, attachment, scene type) -> count
  std::map<std::tuple<std::string, std::string, std::string, std::string, std::string>, int> support;
  /// (parent, child, n) -> parents with exactly n such children
  std::map<std::tuple<std::string, std::string, int>, int> child_counts;
  std::vector<RelPosSample> relpos;
  std::vector<std::string> relpos_names;  ///< the names RelPosSample's indices refer to
  /// When set, the samples are not in `relpos`: it calls its argument on each in corpus order
  /// (a large build streams them from its reservoirs rather than hold them twice).
  std::function<kb::Status(const std::function<kb::Status(const RelPosSample&)>&)> relpos_stream;
  int64_t relpos_count = 0;  ///< samples kept, in `relpos` or streamed
  /// (obj, ref, relation) -> (n, bandwidth_m, bandwidth_rad)
  std::map<std::tuple<std::string, std::string, std::string>, std::tuple<int, double, double>> bandwidths;
  std::map<std::string, SizeStats> sizes;  ///< from corpus objects
  std::map<std::pair<std::string, std::string>, int> cooccurrence;  ///< a < b
  std::map<std::string, GapStats> relation_gaps;  ///< relation word -> gaps where it holds
  std::map<std::string, RoomStats> rooms;  ///< scene type -> rooms with an outline
  int support_relations = 0;
};

struct MiningOptions {
  /// Sibling pairs farther apart than this (footprint gap) give no relative-position sample.
  double max_sibling_gap_m = 2.0;
  /// When given, each size row describes a category and everything below it (a "lamp" row
  /// holds desk, floor and ceiling lamps too), so that a query backing off to a parent sees
  /// the whole kind; without it, only objects labelled exactly that category.
  const kb::Taxonomy* taxonomy = nullptr;
  /// Relative-position samples kept per (obj, ref, relation) by a seeded reservoir; counts and
  /// bandwidth totals stay exact above it. The default keeps every sample of today's corpora
  /// (the largest key, book-book siblings of the embedded corpus, has 2,988 samples; of
  /// the three real corpora, 2,488). Corpora of 100x theirs and more want a smaller cap
  /// (512 keeps a 1000x build under 450 MB; docs/tools.md has the figures and its cost).
  size_t relpos_cap = kDefaultRelPosCap;
  /// Observations kept per key for the statistics that need values (sizes per category, room
  /// areas per scene type, gaps per relation word); totals stay exact. The default is above
  /// the largest key of the real corpora (18,245 sizes of "object").
  size_t stats_cap = kDefaultStatsCap;
  /// Seed of the reservoirs' priorities.
  uint64_t seed = 1;
  static constexpr size_t kDefaultRelPosCap = 4096;
  static constexpr size_t kDefaultStatsCap = 20000;
};

/// Mines every scene (through PriorAccumulator, the scenes numbered in order); objects with an
/// empty category are ignored (and so are their relations), objects whose parent has no category
/// count as supported by "object".
MinedPriors minePriors(const std::vector<CorpusScene>& scenes, const MiningOptions& options = {});

/// Scott's-rule kernel bandwidths of relative-position samples for a key observed `total`
/// times (the samples may be a reservoir of them): (total, bandwidth_m, bandwidth_rad).
std::tuple<int, double, double> relPosBandwidth(const std::vector<const RelPosSample*>& samples,
                                                int64_t total);

/// The q-quantile (0..1) of `v` by linear interpolation; 0 when empty.
double percentile(std::vector<double> v, double q);

/// Size statistics of a list of extents (width, depth, height), for the model library.
SizeStats sizeStats(const std::vector<kb::Vec3>& extents);

/// Size statistics per category over the category and all its descendants, from extents
/// listed by the category they were observed at. Categories the taxonomy lacks count for
/// themselves only.
std::map<std::string, SizeStats> subtreeSizes(const std::map<std::string, std::vector<kb::Vec3>>& extents,
                                              const kb::Taxonomy& taxonomy);

}  // namespace kbuild
