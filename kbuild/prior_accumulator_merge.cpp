// Merging two prior accumulators (ids remapped through the strings, counts added, reservoirs
// re-chosen) and turning one into the string-keyed tables the KB writer stores. Both are
// exact: merge(a, b) then finish() gives what one pass over a's and b's scenes gives.
#include <algorithm>
#include <functional>
#include <queue>

#include "kbuild/prior_accumulator.h"

namespace kbuild {

namespace {

using State = PriorAccumulator::State;

std::vector<int> remapping(StringTable& into, const StringTable& from) {
  std::vector<int> to(from.size());
  for (size_t i = 0; i < from.size(); ++i) to[i] = into.id(from.name(static_cast<int>(i)));
  return to;
}

}  // namespace

kb::Status PriorAccumulator::merge(const PriorAccumulator& other) {
  const MiningOptions& a = options_;
  const MiningOptions& b = other.options_;
  if (a.relpos_cap != b.relpos_cap || a.stats_cap != b.stats_cap || a.seed != b.seed ||
      a.max_sibling_gap_m != b.max_sibling_gap_m) {
    return kb::fail("cannot merge priors mined with different options (relpos cap " +
                    std::to_string(a.relpos_cap) + " and " + std::to_string(b.relpos_cap) +
                    ", stats cap " + std::to_string(a.stats_cap) + " and " +
                    std::to_string(b.stats_cap) + ", seed " + std::to_string(a.seed) + " and " +
                    std::to_string(b.seed) + ")");
  }
  const State& o = other.s_;
  const std::vector<int> to = remapping(s_.strings, o.strings);
  auto m = [&to](int id) { return to[static_cast<size_t>(id)]; };
  s_.scenes += o.scenes;
  s_.support_relations += o.support_relations;
  for (const auto& [k, n] : o.scene_types) s_.scene_types[m(k)] += n;
  for (const auto& [k, v] : o.occurrence) {
    auto& into = s_.occurrence[{m(k.first), m(k.second)}];
    into.first += v.first;
    into.second += v.second;
  }
  for (const auto& [k, n] : o.object_counts)
    s_.object_counts[{m(std::get<0>(k)), m(std::get<1>(k)), std::get<2>(k)}] += n;
  for (const auto& [k, n] : o.support) {
    auto [c, p, sf, at, t] = k;
    s_.support[{m(c), m(p), m(sf), m(at), m(t)}] += n;
  }
  for (const auto& [k, n] : o.child_counts)
    s_.child_counts[{m(std::get<0>(k)), m(std::get<1>(k)), std::get<2>(k)}] += n;
  for (const auto& [k, n] : o.instances) s_.instances[m(k)] += n;
  for (const auto& [k, n] : o.cooccurrence) s_.cooccurrence[{m(k.first), m(k.second)}] += n;
  for (const auto& [k, r] : o.relpos) {
    SampleReservoir<RelPosRow> remapped;
    std::vector<RelPosRow> rows = r.rows();
    for (RelPosRow& row : rows) row.scene_type = m(row.scene_type);
    remapped.restore(std::move(rows), r.total(), options_.relpos_cap);
    s_.relpos[{m(std::get<0>(k)), m(std::get<1>(k)), m(std::get<2>(k))}].merge(remapped,
                                                                               options_.relpos_cap);
  }
  for (const auto& [k, r] : o.sizes) {
    SampleReservoir<SizeRow> remapped;
    std::vector<SizeRow> rows = r.rows();
    for (SizeRow& row : rows) row.category = m(row.category);
    remapped.restore(std::move(rows), r.total(), options_.stats_cap);
    s_.sizes[m(k)].merge(remapped, options_.stats_cap);
  }
  for (const auto& [k, r] : o.gaps) s_.gaps[m(k)].merge(r, options_.stats_cap);
  for (const auto& [k, r] : o.rooms) s_.rooms[m(k)].merge(r, options_.stats_cap);
  return kb::ok();
}

namespace {

RelPosSample sampleOf(const PriorAccumulator::Key3& key, const RelPosRow& row) {
  return {std::get<0>(key), std::get<1>(key), row.scene_type, std::get<2>(key),
          row.x_m,          row.y_m,          row.z_m,        row.theta_rad};
}

// Bandwidths per (obj, ref, relation) over all scene types, from the kept samples in corpus
// order with the exact total; the samples themselves copied only when asked.
void finishRelPos(PriorAccumulator& acc, RelPosOutput output, MinedPriors& p) {
  const State& s = acc.state();
  for (size_t i = 0; i < s.strings.size(); ++i)
    p.relpos_names.push_back(s.strings.name(static_cast<int>(i)));
  std::vector<RelPosSample> samples;
  std::vector<const RelPosSample*> group;
  for (const auto& [key, r] : s.relpos) {
    samples.clear();
    group.clear();
    for (const RelPosRow& row : r.rows()) samples.push_back(sampleOf(key, row));  // sorted
    for (const RelPosSample& sample : samples) group.push_back(&sample);
    p.bandwidths[{s.strings.name(std::get<0>(key)), s.strings.name(std::get<1>(key)),
                  s.strings.name(std::get<2>(key))}] = relPosBandwidth(group, r.total());
    p.relpos_count += static_cast<int64_t>(samples.size());
  }
  if (output == RelPosOutput::Streamed) {
    p.relpos_stream = [&acc](const std::function<kb::Status(const RelPosSample&)>& f) {
      return acc.forEachRelPos(f);
    };
    return;
  }
  p.relpos.reserve(static_cast<size_t>(p.relpos_count));
  (void)acc.forEachRelPos([&p](const RelPosSample& sample) {
    p.relpos.push_back(sample);
    return kb::ok();
  });
}

// Size rows: per category, or per subtree with a taxonomy; the kept extents in the order the
// whole-corpus miner pooled them (by observed category name, then corpus order). One pooled
// level at a time, so only one pooled reservoir is held beside the categories' own.
void finishSizes(const State& s, const MiningOptions& options, MinedPriors& p) {
  std::map<std::string, std::vector<int>> members;  // level -> observed categories under it
  for (const auto& [c, r] : s.sizes) {
    const std::string& category = s.strings.name(c);
    std::vector<std::string> lineage = options.taxonomy && options.taxonomy->contains(category)
                                           ? options.taxonomy->lineage(category)
                                           : std::vector<std::string>{category};
    for (const std::string& level : lineage) members[level].push_back(c);
  }
  for (const auto& [level, categories] : members) {
    SampleReservoir<SizeRow> pooled;
    for (int c : categories) pooled.merge(s.sizes.at(c), options.stats_cap);
    std::vector<SizeRow> rows = pooled.rows();
    std::sort(rows.begin(), rows.end(), [&s](const SizeRow& a, const SizeRow& b) {
      const std::string &na = s.strings.name(a.category), &nb = s.strings.name(b.category);
      return na != nb ? na < nb : a.order < b.order;
    });
    std::vector<kb::Vec3> extents;
    extents.reserve(rows.size());
    for (const SizeRow& row : rows) extents.push_back({row.x_m, row.y_m, row.z_m});
    SizeStats stats = sizeStats(extents);
    stats.n = static_cast<int>(pooled.total());
    p.sizes[level] = stats;
  }
}

std::vector<double> column(const SampleReservoir<ValueRow>& r, int k) {
  std::vector<double> v;
  for (const ValueRow& row : r.sorted()) v.push_back(row.v[k]);
  return v;
}

}  // namespace

kb::Status PriorAccumulator::forEachRelPos(
    const std::function<kb::Status(const RelPosSample&)>& f) const {
  // A k-way merge of the reservoirs, each sorted by finish(): (next order, reservoir, row).
  struct Next {
    SampleOrder order;
    size_t reservoir = 0, row = 0;
    bool operator>(const Next& o) const { return o.order < order; }
  };
  std::vector<std::pair<const Key3*, const std::vector<RelPosRow>*>> reservoirs;
  std::priority_queue<Next, std::vector<Next>, std::greater<Next>> heads;
  for (const auto& [key, r] : s_.relpos) {
    if (r.rows().empty()) continue;
    heads.push({r.rows().front().order, reservoirs.size(), 0});
    reservoirs.push_back({&key, &r.rows()});
  }
  while (!heads.empty()) {
    Next next = heads.top();
    heads.pop();
    const auto& [key, rows] = reservoirs[next.reservoir];
    if (kb::Status s = f(sampleOf(*key, (*rows)[next.row])); !s) return s;
    if (++next.row < rows->size()) {
      next.order = (*rows)[next.row].order;
      heads.push(next);
    }
  }
  return kb::ok();
}

MinedPriors PriorAccumulator::finish(RelPosOutput output) {
  for (auto& [key, r] : s_.relpos) r.sortRows();
  MinedPriors p;
  const State& s = s_;
  auto name = [&s](int id) { return s.strings.name(id); };
  for (const auto& [t, n] : s.scene_types) p.scene_types[name(t)] = static_cast<int>(n);
  for (const auto& [k, v] : s.occurrence) {
    p.occurrence[{name(k.first), name(k.second)}] = {static_cast<int>(v.first),
                                                     static_cast<int>(v.second)};
  }
  for (const auto& [k, n] : s.object_counts) {
    p.object_counts[{name(std::get<0>(k)), name(std::get<1>(k)), std::get<2>(k)}] =
        static_cast<int>(n);
  }
  for (const auto& [k, n] : s.support) {
    auto [c, par, sf, at, t] = k;
    p.support[{name(c), name(par), name(sf), name(at), name(t)}] = static_cast<int>(n);
  }
  // Child counts, with the parents that had none of a child they are seen with elsewhere.
  std::map<std::pair<int, int>, int64_t> with_some;
  for (const auto& [k, n] : s.child_counts) {
    p.child_counts[{name(std::get<0>(k)), name(std::get<1>(k)), std::get<2>(k)}] =
        static_cast<int>(n);
    with_some[{std::get<0>(k), std::get<1>(k)}] += n;
  }
  for (const auto& [k, n] : with_some) {
    auto found = s.instances.find(k.first);
    const int64_t none = (found == s.instances.end() ? 0 : found->second) - n;
    if (none > 0) p.child_counts[{name(k.first), name(k.second), 0}] = static_cast<int>(none);
  }
  for (const auto& [k, n] : s.cooccurrence)
    p.cooccurrence[{name(k.first), name(k.second)}] = static_cast<int>(n);
  p.support_relations = static_cast<int>(s.support_relations);
  finishRelPos(*this, output, p);
  finishSizes(s, options_, p);
  for (const auto& [t, r] : s.rooms) {
    RoomStats& room = p.rooms[name(t)];
    room.rooms = static_cast<int>(r.total());
    std::vector<double> areas = column(r, 0);
    room.area_p10 = percentile(areas, 0.1);
    room.area_p50 = percentile(areas, 0.5);
    room.area_p90 = percentile(areas, 0.9);
    room.coverage_p50 = percentile(column(r, 1), 0.5);
    room.objects_per_m2_p50 = percentile(column(r, 2), 0.5);
  }
  for (const auto& [relation, r] : s.gaps) {
    std::vector<double> list = column(r, 0);
    p.relation_gaps[name(relation)] = {static_cast<int>(r.total()), percentile(list, 0.1),
                                       percentile(list, 0.5), percentile(list, 0.9)};
  }
  return p;
}

}  // namespace kbuild
