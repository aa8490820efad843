// Queries of the spatial priors in a KB, with taxonomy backoff.
//
// The KB stores observations at the categories the corpora gave. A query for category C
// aggregates the observations of C and everything below it; when they number fewer than k
// (5 by default), it backs off to C's parent, and so on up to the root. Every answer says
// which category it used, how many levels up that is, and how many observations it rests on.
// Tables are read into memory on first use (they are small); relative-position samples are
// read per query through their index.
#pragma once

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "kb/result.h"
#include "kb/taxonomy.h"

namespace kb {

class Database;

struct Backoff {
  std::string requested;  ///< The category asked about.
  std::string used;       ///< The category whose observations answered.
  int level = 0;          ///< 0 when used == requested, 1 for its parent, ...
  int observations = 0;   ///< Observations behind the answer.
};

struct WeightedItem {
  std::string name;
  double probability = 0;
  int count = 0;
};

/// A categorical distribution, most probable first.
struct PriorAnswer {
  std::vector<WeightedItem> items;
  Backoff backoff;
};

struct RelPos {
  double x_m, y_m, z_m, theta_rad;
  std::string scene_type;
};

struct RelPosAnswer {
  std::vector<RelPos> samples;
  double bandwidth_m = 0.1, bandwidth_rad = 0.3;
  Backoff obj_backoff, ref_backoff;
};

struct SizePrior {
  int n = 0;
  double width_m = 0, depth_m = 0, height_m = 0;
  double p10 = 0, p40 = 0, p50 = 0, p60 = 0, p90 = 0;  ///< of the largest extent
  std::string source;  ///< corpus or models
  Backoff backoff;
};

struct CountPrior {
  std::map<int, int> histogram;  ///< n -> scenes (or parents)
  double mean = 0;
  int most_common = 0;
  Backoff backoff;
};

/// Rooms of one scene type in the corpora (room_stats).
struct RoomPrior {
  int rooms = 0;
  double area_p10_m2 = 0, area_p50_m2 = 0, area_p90_m2 = 0;
  double coverage_p50 = 0;        ///< Share of the floor under floor-standing objects.
  double objects_per_m2_p50 = 0;  ///< Floor-standing objects per m2.
};

struct SceneTypeCount {
  std::string name;
  int scenes = 0;
};

struct GapPrior {
  std::string relation;
  int pairs = 0;
  double p10_m = 0, p50_m = 0, p90_m = 0;
};

class Priors {
 public:
  /// Reads the small prior tables. `k` is the backoff threshold.
  static Result<std::unique_ptr<Priors>> load(Database& db, const Taxonomy& taxonomy, int k = 5);
  ~Priors();

  int k() const { return k_; }
  bool empty() const;

  /// P_support(parent | child): parents are categories or floor, wall, ceiling. With a scene
  /// type, only observations from scenes of that type count (backoff still applies).
  PriorAnswer supportParents(const std::string& child, const std::string& scene_type = "") const;
  /// P_support(parent | child) from the observations of exactly this category (not its
  /// subcategories), without any threshold or backoff: what little the corpora say of it.
  PriorAnswer ownSupportParents(const std::string& child) const;
  /// Which kinds of `ancestor` the corpora put on `parent`: support observations whose child
  /// is `ancestor` or below it and whose parent is `parent` (or a category above or below
  /// it; "floor", "wall", "ceiling" match themselves), counted by the child category exactly
  /// as observed. With a scene type, only scenes of that type. "Of the computers on the
  /// floor, which are towers?" No backoff.
  std::map<std::string, int> kindsOn(const std::string& parent, const std::string& ancestor,
                                     const std::string& scene_type = "") const;
  /// P_surf_sup(s | child): s in up-exterior, up-interior, vertical, down.
  PriorAnswer supportSurfaces(const std::string& child) const;
  /// P_surf_att(s | child): the child's side that touches its support.
  PriorAnswer attachmentSides(const std::string& child) const;
  /// P_occ(C | scene type) for every C with a non-zero value, most likely first (no backoff:
  /// the answer is over the scenes of that type).
  PriorAnswer occurrence(const std::string& scene_type) const;
  /// P_occ of one category (aggregating its subcategories) in each scene type.
  PriorAnswer occurrenceByType(const std::string& category) const;
  /// How many instances of a category a scene of the type holds when it holds any.
  CountPrior objectCounts(const std::string& category, const std::string& scene_type) const;
  /// How many children of a category one parent instance carries.
  CountPrior childCounts(const std::string& parent, const std::string& child) const;
  /// Size distribution of a category and everything below it: from the corpora with at
  /// least k objects, backing off to parents but not into a top-level group (whose members
  /// differ too much in size); else from the model library (the category's own models, then
  /// its parents'); else from the groups and the root. nullopt when nothing is known.
  std::optional<SizePrior> size(const std::string& category) const;
  /// Categories that occur in the same scenes, most often first.
  PriorAnswer cooccurring(const std::string& category, int limit = 10) const;
  std::vector<SceneTypeCount> sceneTypes() const;
  /// Room statistics of a scene type; nullopt when the corpora had no room of that type with
  /// an outline (or the KB predates the table).
  std::optional<RoomPrior> room(const std::string& scene_type) const;
  std::vector<GapPrior> relationGaps() const;

  /// Relative-position samples of obj about ref ("child_parent" or "sibling"), optionally in
  /// one scene type, backing off obj then ref when there are fewer than k. Answers are
  /// remembered per process (the KB is read-only once built), so repeated layouts are cheap.
  Result<RelPosAnswer> relativePositions(const std::string& obj, const std::string& ref,
                                         const std::string& relation,
                                         const std::string& scene_type = "") const;
  /// Reference categories with the most samples for obj, most first.
  Result<PriorAnswer> relposReferences(const std::string& obj, int limit = 5) const;

 private:
  Priors(Database& db, const Taxonomy& taxonomy, int k) : db_(db), taxonomy_(taxonomy), k_(k) {}
  struct SupportRow {
    std::string child, parent, surface, attachment, scene_type;
    int count;
  };
  template <typename Accept, typename Key>
  PriorAnswer supportQuery(const std::string& child, Accept accept, Key key) const;

  Result<RelPosAnswer> queryRelativePositions(const std::string& obj, const std::string& ref,
                                              const std::string& relation, const std::string& scene_type) const;

  Database& db_;
  const Taxonomy& taxonomy_;
  mutable std::mutex relpos_mutex_;
  mutable std::map<std::string, RelPosAnswer> relpos_cache_;  // obj \t ref \t relation \t scene type
  int k_;
  std::vector<SupportRow> support_;
  std::map<std::string, int> scene_types_;
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> occurrence_;  // (type, cat)
  std::map<std::tuple<std::string, std::string, int>, int> object_counts_;
  std::map<std::tuple<std::string, std::string, int>, int> child_counts_;
  std::map<std::pair<std::string, std::string>, SizePrior> sizes_;  // (cat, source)
  std::map<std::pair<std::string, std::string>, int> cooccurrence_;
  std::vector<GapPrior> gaps_;
  std::map<std::string, RoomPrior> rooms_;
};

}  // namespace kb
