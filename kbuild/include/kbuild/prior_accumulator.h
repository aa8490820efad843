// The mergeable state of prior mining: scenes go in one at a time, and what is kept is
// bounded by the number of categories and the sample caps, never by the number of scenes.
//
// Strings (categories, scene types, surfaces, relations) are interned once; count priors are
// exact integer tables keyed by interned ids; everything that needs the values themselves
// (relative positions, sizes, room areas, gaps) is a column of numbers in a seeded bottom-k
// reservoir per key (sample_reservoir.h) with an exact total. Two accumulators merge into
// the one a single pass over both inputs would give, whatever the split, so threads, shards
// and MPI ranks each fill one and the results are reduced. finish() turns the state into the
// string-keyed tables the KB writer stores (prior_miner.h), sorted as a single pass gives.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "kbuild/corpus.h"
#include "kbuild/prior_miner.h"
#include "kbuild/sample_reservoir.h"

namespace kbuild {

/// Strings to dense ids, in first-seen order.
class StringTable {
 public:
  int id(const std::string& s);
  const std::string& name(int id) const { return names_[static_cast<size_t>(id)]; }
  size_t size() const { return names_.size(); }

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, int> ids_;
};

struct RelPosRow {
  uint64_t priority = 0;
  SampleOrder order;
  int scene_type = 0;  ///< interned
  double x_m = 0, y_m = 0, z_m = 0, theta_rad = 0;
};
struct SizeRow {
  uint64_t priority = 0;
  SampleOrder order;
  int category = 0;  ///< the category observed (a size key may pool a subtree)
  double x_m = 0, y_m = 0, z_m = 0;
};
struct ValueRow {  ///< one to three numbers: a gap, or a room's area, coverage and density
  uint64_t priority = 0;
  SampleOrder order;
  double v[3] = {0, 0, 0};
};

/// Where a scene sits in the build: its replica, file ordinal and index in the file.
struct SceneOrdinal {
  uint32_t replica = 0, file = 0, scene = 0;
};

/// Whether finish() copies the relative-position samples or leaves them to be streamed.
enum class RelPosOutput { Copied, Streamed };

class PriorAccumulator {
 public:
  /// Reservoir caps and seed are fixed for the accumulator's life; accumulators merge only
  /// with ones of the same options (merge() checks).
  explicit PriorAccumulator(const MiningOptions& options = {});

  /// Mines one scene (categories already assigned; empty ones are ignored).
  void addScene(const CorpusScene& scene, const SceneOrdinal& at);
  /// Adds everything `other` holds. Errors: different caps, seed or sibling gap.
  kb::Status merge(const PriorAccumulator& other);
  /// The tables to write. With options.taxonomy, size rows cover each category's subtree.
  /// Sorts the kept samples in corpus order in place (what is kept does not change). With
  /// RelPosOutput::Streamed the samples are not copied into MinedPriors::relpos but streamed
  /// from this accumulator by MinedPriors::relpos_stream, valid while it lives unchanged.
  MinedPriors finish(RelPosOutput output = RelPosOutput::Copied);
  /// Calls f on every kept relative-position sample in corpus order (after finish()), until
  /// f fails.
  kb::Status forEachRelPos(const std::function<kb::Status(const RelPosSample&)>& f) const;
  /// finish(), freeing the samples as they are copied out (the accumulator is left empty
  /// but for its options): the tables of a large build are held about once.
  MinedPriors takeFinished();

  /// The taxonomy finish() pools sizes over (null: per category); it must outlive the calls.
  void setTaxonomy(const kb::Taxonomy* taxonomy) { options_.taxonomy = taxonomy; }

  int64_t scenes() const { return s_.scenes; }
  const MiningOptions& options() const { return options_; }

  // The state, for the partial-file codec (partial_file.cpp).
  using Key2 = std::pair<int, int>;
  using Key3 = std::tuple<int, int, int>;
  using Key5 = std::tuple<int, int, int, int, int>;
  struct State {
    StringTable strings;
    int64_t scenes = 0, support_relations = 0;
    std::map<int, int64_t> scene_types;
    std::map<Key2, std::pair<int64_t, int64_t>> occurrence;  ///< (type, category)
    std::map<Key3, int64_t> object_counts;                   ///< (type, category, n)
    std::map<Key5, int64_t> support;       ///< (child, parent, surface, attachment, type)
    std::map<Key3, int64_t> child_counts;  ///< (parent, child, n >= 1)
    std::map<int, int64_t> instances;      ///< category -> objects, over all scenes
    std::map<Key2, int64_t> cooccurrence;  ///< (a, b), a < b as strings
    std::map<Key3, SampleReservoir<RelPosRow>> relpos;  ///< (obj, ref, relation)
    std::map<int, SampleReservoir<SizeRow>> sizes;      ///< observed category
    std::map<int, SampleReservoir<ValueRow>> gaps;      ///< relation word
    std::map<int, SampleReservoir<ValueRow>> rooms;     ///< scene type
  };
  const State& state() const { return s_; }
  State& mutableState() { return s_; }

 private:
  void addCounts(const CorpusScene& scene, int type);
  void addSupport(const CorpusScene& scene, int type, const SceneOrdinal& at, uint32_t& item);
  void addSiblings(const CorpusScene& scene, int type, const SceneOrdinal& at, uint32_t& item);
  void addRoom(const CorpusScene& scene, int type, const SceneOrdinal& at);
  void addGap(const std::string& relation, double gap, const SceneOrdinal& at, uint32_t& item);
  void addRelPos(const CorpusObject& obj, const CorpusObject& ref, int type, int relation,
                 const SceneOrdinal& at, uint32_t& item);

  MiningOptions options_;
  State s_;
};

}  // namespace kbuild
