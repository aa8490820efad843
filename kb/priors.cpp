// Prior queries with taxonomy backoff over the observation tables of a KB.
#include "kb/priors.h"

#include <algorithm>
#include <cmath>

#include "kb/sqlite_db.h"

namespace kb {

namespace {

// The categories to try, from the requested one up to the root.
std::vector<std::string> backoffChain(const Taxonomy& taxonomy, const std::string& category) {
  std::vector<std::string> chain = taxonomy.lineage(category);
  if (chain.empty()) chain = {category, Taxonomy::kRoot};
  return chain;
}

PriorAnswer normalised(std::map<std::string, int> counts, Backoff backoff) {
  PriorAnswer answer;
  int total = 0;
  for (const auto& [name, n] : counts) total += n;
  for (const auto& [name, n] : counts) {
    answer.items.push_back({name, total > 0 ? static_cast<double>(n) / total : 0.0, n});
  }
  std::stable_sort(answer.items.begin(), answer.items.end(),
                   [](const WeightedItem& a, const WeightedItem& b) { return a.count > b.count; });
  backoff.observations = total;
  answer.backoff = std::move(backoff);
  return answer;
}

}  // namespace

Priors::~Priors() = default;

Result<std::unique_ptr<Priors>> Priors::load(Database& db, const Taxonomy& taxonomy, int k) {
  std::unique_ptr<Priors> p(new Priors(db, taxonomy, k));
  auto each = [&db](const char* sql, auto&& fn) -> Status {
    auto st = db.prepare(sql);
    if (!st) return st.error();
    for (auto row = st->step(); ; row = st->step()) {
      if (!row) return row.error();
      if (!row.value()) return ok();
      fn(*st);
    }
  };
  Status s = each("SELECT child, parent, surface, attachment, scene_type, count FROM support_observations",
                  [&](Statement& r) {
                    p->support_.push_back({r.text(0), r.text(1), r.text(2), r.text(3), r.text(4),
                                           static_cast<int>(r.integer(5))});
                  });
  if (!s) return s.error();
  s = each("SELECT name, scenes FROM scene_types", [&](Statement& r) {
    p->scene_types_[r.text(0)] = static_cast<int>(r.integer(1));
  });
  if (!s) return s.error();
  s = each("SELECT scene_type, category, scenes, instances FROM occurrence", [&](Statement& r) {
    p->occurrence_[{r.text(0), r.text(1)}] = {static_cast<int>(r.integer(2)), static_cast<int>(r.integer(3))};
  });
  if (!s) return s.error();
  s = each("SELECT scene_type, category, n, scenes FROM object_counts", [&](Statement& r) {
    p->object_counts_[{r.text(0), r.text(1), static_cast<int>(r.integer(2))}] = static_cast<int>(r.integer(3));
  });
  if (!s) return s.error();
  s = each("SELECT parent, child, n, parents FROM child_counts", [&](Statement& r) {
    p->child_counts_[{r.text(0), r.text(1), static_cast<int>(r.integer(2))}] = static_cast<int>(r.integer(3));
  });
  if (!s) return s.error();
  s = each("SELECT category, source, n, width_m, depth_m, height_m, largest_p10, largest_p40, "
           "largest_p50, largest_p60, largest_p90 FROM sizes",
           [&](Statement& r) {
             SizePrior z;
             z.n = static_cast<int>(r.integer(2));
             z.width_m = r.real(3);
             z.depth_m = r.real(4);
             z.height_m = r.real(5);
             z.p10 = r.real(6);
             z.p40 = r.real(7);
             z.p50 = r.real(8);
             z.p60 = r.real(9);
             z.p90 = r.real(10);
             z.source = r.text(1);
             p->sizes_[{r.text(0), r.text(1)}] = z;
           });
  if (!s) return s.error();
  s = each("SELECT a, b, scenes FROM cooccurrence", [&](Statement& r) {
    p->cooccurrence_[{r.text(0), r.text(1)}] = static_cast<int>(r.integer(2));
  });
  if (!s) return s.error();
  s = each("SELECT relation, pairs, gap_p10_m, gap_p50_m, gap_p90_m FROM relation_stats ORDER BY relation",
           [&](Statement& r) {
             p->gaps_.push_back({r.text(0), static_cast<int>(r.integer(1)), r.real(2), r.real(3), r.real(4)});
           });
  if (!s) return s.error();
  // Room statistics are optional: KBs built before the table have none.
  bool has_rooms = false;
  s = each("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = 'room_stats'",
           [&](Statement&) { has_rooms = true; });
  if (!s) return s.error();
  if (has_rooms) {
    s = each("SELECT scene_type, rooms, area_p10_m2, area_p50_m2, area_p90_m2, coverage_p50, objects_per_m2_p50 "
             "FROM room_stats",
             [&](Statement& r) {
               RoomPrior room;
               room.rooms = static_cast<int>(r.integer(1));
               room.area_p10_m2 = r.real(2);
               room.area_p50_m2 = r.real(3);
               room.area_p90_m2 = r.real(4);
               room.coverage_p50 = r.real(5);
               room.objects_per_m2_p50 = r.real(6);
               p->rooms_[r.text(0)] = room;
             });
    if (!s) return s.error();
  }
  return p;
}

std::optional<RoomPrior> Priors::room(const std::string& scene_type) const {
  auto it = rooms_.find(scene_type);
  if (it == rooms_.end()) return std::nullopt;
  return it->second;
}

bool Priors::empty() const { return support_.empty() && scene_types_.empty(); }

template <typename Accept, typename Key>
PriorAnswer Priors::supportQuery(const std::string& child, Accept accept, Key key) const {
  std::vector<std::string> chain = backoffChain(taxonomy_, child);
  std::map<std::string, int> counts;
  Backoff backoff{child, chain.front(), 0, 0};
  for (size_t level = 0; level < chain.size(); ++level) {
    counts.clear();
    int n = 0;
    for (const SupportRow& row : support_) {
      if (!accept(row) || !taxonomy_.isA(row.child, chain[level])) continue;
      counts[key(row)] += row.count;
      n += row.count;
    }
    backoff.used = chain[level];
    backoff.level = static_cast<int>(level);
    if (n >= k_) break;
  }
  return normalised(std::move(counts), backoff);
}

PriorAnswer Priors::supportParents(const std::string& child, const std::string& scene_type) const {
  return supportQuery(
      child, [&](const SupportRow& r) { return scene_type.empty() || r.scene_type == scene_type; },
      [](const SupportRow& r) { return r.parent; });
}

PriorAnswer Priors::ownSupportParents(const std::string& child) const {
  std::map<std::string, int> counts;
  for (const SupportRow& row : support_) {
    if (row.child == child) counts[row.parent] += row.count;
  }
  return normalised(std::move(counts), {child, child, 0, 0});
}

std::map<std::string, int> Priors::kindsOn(const std::string& parent, const std::string& ancestor,
                                           const std::string& scene_type) const {
  std::map<std::string, int> out;
  const bool reserved = parent == "floor" || parent == "wall" || parent == "ceiling";
  for (const SupportRow& row : support_) {
    if (!scene_type.empty() && row.scene_type != scene_type) continue;
    if (!taxonomy_.isA(row.child, ancestor) || row.parent == Taxonomy::kRoot) continue;
    const bool match = reserved ? row.parent == parent
                                : row.parent == parent || (taxonomy_.contains(row.parent) &&
                                                           (taxonomy_.isA(parent, row.parent) || taxonomy_.isA(row.parent, parent)));
    if (match) out[row.child] += row.count;
  }
  return out;
}

PriorAnswer Priors::supportSurfaces(const std::string& child) const {
  return supportQuery(child, [](const SupportRow&) { return true; },
                      [](const SupportRow& r) { return r.surface; });
}

PriorAnswer Priors::attachmentSides(const std::string& child) const {
  return supportQuery(child, [](const SupportRow&) { return true; },
                      [](const SupportRow& r) { return r.attachment; });
}

PriorAnswer Priors::occurrence(const std::string& scene_type) const {
  PriorAnswer answer;
  auto scenes = scene_types_.find(scene_type);
  int total = scenes == scene_types_.end() ? 0 : scenes->second;
  for (const auto& [key, value] : occurrence_) {
    if (key.first != scene_type) continue;
    answer.items.push_back({key.second, total > 0 ? static_cast<double>(value.first) / total : 0, value.first});
  }
  std::stable_sort(answer.items.begin(), answer.items.end(),
                   [](const WeightedItem& a, const WeightedItem& b) { return a.count > b.count; });
  answer.backoff = {scene_type, scene_type, 0, total};
  return answer;
}

PriorAnswer Priors::occurrenceByType(const std::string& category) const {
  PriorAnswer answer;
  for (const auto& [type, scenes] : scene_types_) {
    // A scene holds the category when it holds it or any subcategory; the stored rows are per
    // leaf, so the count of scenes is bounded by the largest leaf count (an under-estimate
    // when leaves occur in different scenes) -- exact per-scene sets are not stored.
    int with = 0, instances = 0;
    for (const auto& [key, value] : occurrence_) {
      if (key.first == type && taxonomy_.isA(key.second, category)) {
        with = std::max(with, value.first);
        instances += value.second;
      }
    }
    if (with > 0) answer.items.push_back({type, static_cast<double>(with) / scenes, instances});
  }
  std::stable_sort(answer.items.begin(), answer.items.end(), [](const WeightedItem& a, const WeightedItem& b) {
    return a.probability > b.probability;
  });
  answer.backoff = {category, category, 0, 0};
  for (const auto& item : answer.items) answer.backoff.observations += item.count;
  return answer;
}

namespace {
template <typename Map, typename Match>
CountPrior countQuery(const Map& table, const Taxonomy& taxonomy, const std::string& category, int k,
                      Match match) {
  CountPrior prior;
  std::vector<std::string> chain = backoffChain(taxonomy, category);
  for (size_t level = 0; level < chain.size(); ++level) {
    prior.histogram.clear();
    int n = 0;
    for (const auto& [key, count] : table) {
      if (!match(key, chain[level])) continue;
      prior.histogram[std::get<2>(key)] += count;
      n += count;
    }
    prior.backoff = {category, chain[level], static_cast<int>(level), n};
    if (n >= k) break;
  }
  double sum = 0, total = 0;
  int best = 0;
  for (const auto& [value, count] : prior.histogram) {
    sum += static_cast<double>(value) * count;
    total += count;
    if (count > best) {
      best = count;
      prior.most_common = value;
    }
  }
  prior.mean = total > 0 ? sum / total : 0;
  return prior;
}
}  // namespace

CountPrior Priors::objectCounts(const std::string& category, const std::string& scene_type) const {
  return countQuery(object_counts_, taxonomy_, category, k_, [&](const auto& key, const std::string& c) {
    return std::get<0>(key) == scene_type && taxonomy_.isA(std::get<1>(key), c);
  });
}

CountPrior Priors::childCounts(const std::string& parent, const std::string& child) const {
  return countQuery(child_counts_, taxonomy_, child, k_, [&](const auto& key, const std::string& c) {
    return taxonomy_.isA(std::get<0>(key), parent) && taxonomy_.isA(std::get<1>(key), c);
  });
}

std::optional<SizePrior> Priors::size(const std::string& category) const {
  // Rows cover a category and everything below it (kbuild aggregates them). A top-level group
  // ("furniture", "household item") mixes things of every size, so a backoff stops below it
  // and tries the model library first; only then are the groups and the root used.
  std::vector<std::string> chain = backoffChain(taxonomy_, category);
  const size_t below_groups = chain.size() >= 2 ? chain.size() - 2 : chain.size();
  auto find = [&](const char* source, size_t level, int min_n) -> std::optional<SizePrior> {
    auto it = sizes_.find({chain[level], source});
    if (it == sizes_.end() || it->second.n < min_n) return std::nullopt;
    SizePrior s = it->second;
    s.backoff = {category, chain[level], static_cast<int>(level), s.n};
    return s;
  };
  for (const char* source : {"corpus", "models"}) {
    for (size_t level = 0; level < std::max<size_t>(below_groups, 1); ++level) {
      const int min_n = std::string(source) == "models" && level == 0 ? 1 : k_;
      if (auto s = find(source, level, min_n)) return s;
    }
  }
  for (const char* source : {"corpus", "models"}) {
    for (size_t level = below_groups; level < chain.size(); ++level) {
      if (auto s = find(source, level, level + 1 == chain.size() ? 1 : k_)) return s;
    }
  }
  return std::nullopt;
}

PriorAnswer Priors::cooccurring(const std::string& category, int limit) const {
  std::map<std::string, int> counts;
  for (const auto& [key, scenes] : cooccurrence_) {
    if (key.first == category) counts[key.second] += scenes;
    else if (key.second == category) counts[key.first] += scenes;
  }
  PriorAnswer answer = normalised(std::move(counts), {category, category, 0, 0});
  if (static_cast<int>(answer.items.size()) > limit) answer.items.resize(limit);
  return answer;
}

std::vector<SceneTypeCount> Priors::sceneTypes() const {
  std::vector<SceneTypeCount> out;
  for (const auto& [name, scenes] : scene_types_) out.push_back({name, scenes});
  std::stable_sort(out.begin(), out.end(), [](const SceneTypeCount& a, const SceneTypeCount& b) {
    return a.scenes > b.scenes;
  });
  return out;
}

std::vector<GapPrior> Priors::relationGaps() const { return gaps_; }

namespace {
// The category and every category below it.
std::vector<std::string> descendants(const Taxonomy& taxonomy, const std::string& category) {
  if (!taxonomy.contains(category)) return {category};
  std::vector<std::string> out{category};
  for (size_t i = 0; i < out.size(); ++i) {
    for (std::string& child : taxonomy.children(out[i])) out.push_back(std::move(child));
  }
  return out;
}

std::string inList(const std::vector<std::string>& names) {
  std::string sql = "(";
  for (size_t i = 0; i < names.size(); ++i) sql += (i ? ", ?" : "?");
  return sql + ")";
}
}  // namespace

Result<RelPosAnswer> Priors::relativePositions(const std::string& obj, const std::string& ref,
                                               const std::string& relation,
                                               const std::string& scene_type) const {
  const std::string key = obj + '\t' + ref + '\t' + relation + '\t' + scene_type;
  {
    std::lock_guard<std::mutex> lock(relpos_mutex_);
    if (auto hit = relpos_cache_.find(key); hit != relpos_cache_.end()) return hit->second;
  }
  auto answer = queryRelativePositions(obj, ref, relation, scene_type);
  if (answer) {
    std::lock_guard<std::mutex> lock(relpos_mutex_);
    relpos_cache_.emplace(key, answer.value());
  }
  return answer;
}

Result<RelPosAnswer> Priors::queryRelativePositions(const std::string& obj, const std::string& ref,
                                                    const std::string& relation,
                                                    const std::string& scene_type) const {
  std::vector<std::string> obj_chain = backoffChain(taxonomy_, obj);
  std::vector<std::string> ref_chain = backoffChain(taxonomy_, ref);
  // Try obj's chain with ref fixed, then ref's chain with obj at the root.
  std::vector<std::pair<size_t, size_t>> steps;
  for (size_t i = 0; i < obj_chain.size(); ++i) steps.push_back({i, 0});
  for (size_t j = 1; j < ref_chain.size(); ++j) steps.push_back({obj_chain.size() - 1, j});

  RelPosAnswer answer;
  for (const auto& [oi, ri] : steps) {
    std::vector<std::string> objs = descendants(taxonomy_, obj_chain[oi]);
    std::vector<std::string> refs = descendants(taxonomy_, ref_chain[ri]);
    std::string sql = "SELECT x_m, y_m, z_m, theta_rad, scene_type FROM relpos_samples WHERE relation = ? AND obj IN " +
                      inList(objs) + " AND ref IN " + inList(refs);
    if (!scene_type.empty()) sql += " AND scene_type = ?";
    auto st = db_.prepare(sql);
    if (!st) return st.error();
    int i = 1;
    st->bind(i++, relation);
    for (const auto& o : objs) st->bind(i++, o);
    for (const auto& r : refs) st->bind(i++, r);
    if (!scene_type.empty()) st->bind(i++, scene_type);
    answer.samples.clear();
    for (auto row = st->step(); ; row = st->step()) {
      if (!row) return row.error();
      if (!row.value()) break;
      answer.samples.push_back({st->real(0), st->real(1), st->real(2), st->real(3), st->text(4)});
    }
    answer.obj_backoff = {obj, obj_chain[oi], static_cast<int>(oi), static_cast<int>(answer.samples.size())};
    answer.ref_backoff = {ref, ref_chain[ri], static_cast<int>(ri), static_cast<int>(answer.samples.size())};
    if (static_cast<int>(answer.samples.size()) >= k_) {
      // The stored bandwidth when the exact key has one, else Scott's rule on these samples.
      auto bw = db_.prepare("SELECT bandwidth_m, bandwidth_rad FROM relpos_bandwidth WHERE obj = ? AND ref = ? AND relation = ?");
      if (!bw) return bw.error();
      bw->bind(1, obj_chain[oi]).bind(2, ref_chain[ri]).bind(3, relation);
      auto row = bw->step();
      if (!row) return row.error();
      if (row.value()) {
        answer.bandwidth_m = bw->real(0);
        answer.bandwidth_rad = bw->real(1);
      } else {
        double mx = 0, my = 0;
        for (const RelPos& s : answer.samples) { mx += s.x_m; my += s.y_m; }
        double n = static_cast<double>(answer.samples.size());
        mx /= n;
        my /= n;
        double var = 0;
        for (const RelPos& s : answer.samples) var += (s.x_m - mx) * (s.x_m - mx) + (s.y_m - my) * (s.y_m - my);
        answer.bandwidth_m = std::max(0.05, std::sqrt(var / (2 * n)) * std::pow(n, -1.0 / 6.0));
        answer.bandwidth_rad = 0.3;
      }
      break;
    }
  }
  return answer;
}

Result<PriorAnswer> Priors::relposReferences(const std::string& obj, int limit) const {
  std::vector<std::string> objs = descendants(taxonomy_, obj);
  auto st = db_.prepare("SELECT ref, COUNT(*) FROM relpos_samples WHERE obj IN " + inList(objs) +
                        " GROUP BY ref");
  if (!st) return st.error();
  int i = 1;
  for (const auto& o : objs) st->bind(i++, o);
  std::map<std::string, int> counts;
  for (auto row = st->step(); ; row = st->step()) {
    if (!row) return row.error();
    if (!row.value()) break;
    counts[st->text(0)] = static_cast<int>(st->integer(1));
  }
  PriorAnswer answer = normalised(std::move(counts), {obj, obj, 0, 0});
  if (static_cast<int>(answer.items.size()) > limit) answer.items.resize(limit);
  return answer;
}

}  // namespace kb
