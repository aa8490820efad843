// Prior mining, one scene at a time, into interned count tables and seeded reservoirs; the
// merge of two accumulators; and the conversion to the string-keyed tables the writer stores.
// The per-scene rules are those the miner always had (prior_miner.h documents them).
#include "kbuild/prior_accumulator.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "kb/model_record.h"
#include "kb/oriented_box.h"
#include "kb/polygon.h"

namespace kbuild {

namespace {

kb::OrientedBox boxOf(const CorpusObject& o) { return {o.position_m, o.yaw_rad, o.size_m}; }

// The parent surface an object rests on, as the priors featurise it.
std::string surfaceFeature(const CorpusObject& child, const CorpusObject* parent) {
  switch (child.support) {
    case SupportKind::Floor:
      return "up-exterior";
    case SupportKind::Wall:
      return "vertical";
    case SupportKind::Ceiling:
      return "down";
    case SupportKind::Object: {
      double top = parent->position_m.z + parent->size_m.z;
      // Resting at (or above) the parent's top is its exterior; lower is a shelf inside it.
      return child.position_m.z >= top - std::max(0.03, 0.05 * parent->size_m.z) ? "up-exterior"
                                                                                 : "up-interior";
    }
    case SupportKind::Unknown:
      break;
  }
  return "";
}

std::string parentName(const CorpusObject& child, const CorpusScene& scene) {
  switch (child.support) {
    case SupportKind::Floor:
      return "floor";
    case SupportKind::Wall:
      return "wall";
    case SupportKind::Ceiling:
      return "ceiling";
    case SupportKind::Object: {
      const std::string& c = scene.objects[child.support_parent].category;
      return c.empty() ? "object" : c;
    }
    case SupportKind::Unknown:
      break;
  }
  return "";
}

bool validParent(const CorpusObject& o, const CorpusScene& scene) {
  return o.support != SupportKind::Object ||
         (o.support_parent >= 0 && o.support_parent < static_cast<int>(scene.objects.size()));
}

SampleOrder orderOf(const SceneOrdinal& at, uint32_t item) {
  return {at.replica, at.file, at.scene, item};
}

template <typename Row>
Row placed(Row row, uint64_t seed, const SceneOrdinal& at, uint32_t item) {
  row.order = orderOf(at, item);
  row.priority = samplePriority(seed, row.order);
  return row;
}

}  // namespace

int StringTable::id(const std::string& s) {
  auto found = ids_.find(s);
  if (found != ids_.end()) return found->second;
  const int id = static_cast<int>(names_.size());
  names_.push_back(s);
  ids_.emplace(s, id);
  return id;
}

PriorAccumulator::PriorAccumulator(const MiningOptions& options) : options_(options) {}

void PriorAccumulator::addScene(const CorpusScene& scene, const SceneOrdinal& at) {
  const int type =
      s_.strings.id(scene.scene_type.empty() ? std::string("unknown") : scene.scene_type);
  ++s_.scenes;
  ++s_.scene_types[type];
  addRoom(scene, type, at);
  addCounts(scene, type);
  uint32_t relpos_item = 0, gap_item = 0;
  addSupport(scene, type, at, relpos_item);
  addSiblings(scene, type, at, relpos_item);
  // Annotated relations: how far apart are things the corpus calls "near", "left of"...?
  const int n = static_cast<int>(scene.objects.size());
  for (const CorpusRelation& r : scene.relations) {
    if (r.a < 0 || r.b < 0 || r.a >= n || r.b >= n) continue;
    addGap(r.relation, kb::footprintGap(boxOf(scene.objects[r.a]), boxOf(scene.objects[r.b])), at,
           gap_item);
  }
  // Nearest-sibling gaps were added by addSiblings under their own item numbers.
}

// Room size and how much of it the furniture takes.
void PriorAccumulator::addRoom(const CorpusScene& scene, int type, const SceneOrdinal& at) {
  if (scene.room_polygon.size() < 3) return;
  const double area = kb::polygonArea(scene.room_polygon);
  if (area < 2 || area > 200) return;
  double footprint = 0;
  int standing = 0;
  for (const CorpusObject& o : scene.objects) {
    if (o.support != SupportKind::Floor || o.size_m.z <= 0.03) continue;
    footprint += o.size_m.x * o.size_m.y;
    ++standing;
  }
  ValueRow row;
  row.v[0] = area;
  row.v[1] = footprint / area;
  row.v[2] = standing / area;
  s_.rooms[type].add(placed(row, options_.seed, at, 0), options_.stats_cap);
}

// Occurrence, counts, co-occurrence, instances of each category.
void PriorAccumulator::addCounts(const CorpusScene& scene, int type) {
  std::map<std::string, int> instances;  // by name: co-occurrence pairs are ordered a < b
  for (const CorpusObject& o : scene.objects) {
    if (!o.category.empty()) ++instances[o.category];
  }
  std::vector<int> ids;
  for (const auto& [category, n] : instances) ids.push_back(s_.strings.id(category));
  size_t i = 0;
  for (const auto& [category, n] : instances) {
    const int c = ids[i++];
    auto& occ = s_.occurrence[{type, c}];
    occ.first += 1;
    occ.second += n;
    s_.instances[c] += n;
    ++s_.object_counts[{type, c, n}];
    for (size_t j = i; j < ids.size(); ++j) ++s_.cooccurrence[{c, ids[j]}];
  }
}

// Support, surfaces, attachment, child-parent positions, sizes, children per parent.
void PriorAccumulator::addSupport(const CorpusScene& scene, int type, const SceneOrdinal& at,
                                  uint32_t& item) {
  const int child_parent = s_.strings.id("child_parent");
  std::vector<std::map<int, int>> children(scene.objects.size());
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const CorpusObject& o = scene.objects[i];
    if (o.category.empty()) continue;
    const int c = s_.strings.id(o.category);
    SizeRow size;
    size.category = c;
    size.x_m = o.size_m.x;
    size.y_m = o.size_m.y;
    size.z_m = o.size_m.z;
    s_.sizes[c].add(placed(size, options_.seed, at, static_cast<uint32_t>(i)), options_.stats_cap);
    if (o.support == SupportKind::Unknown || !validParent(o, scene)) continue;
    const CorpusObject* parent =
        o.support == SupportKind::Object ? &scene.objects[o.support_parent] : nullptr;
    ++s_.support[{c, s_.strings.id(parentName(o, scene)), s_.strings.id(surfaceFeature(o, parent)),
                  s_.strings.id(kb::sideName(o.attachment)), type}];
    ++s_.support_relations;
    if (!parent) continue;
    ++children[o.support_parent][c];
    if (!parent->category.empty() && o.has_orientation && parent->has_orientation) {
      addRelPos(o, *parent, type, child_parent, at, item);
    }
  }
  // Parents with n >= 1 of a child; those with none are the rest of the parent's instances.
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].category.empty() || children[i].empty()) continue;
    const int p = s_.strings.id(scene.objects[i].category);
    for (const auto& [child, n] : children[i]) ++s_.child_counts[{p, child, n}];
  }
}

// Sibling positions: objects on the same support, within the gap limit.
void PriorAccumulator::addSiblings(const CorpusScene& scene, int type, const SceneOrdinal& at,
                                   uint32_t& item) {
  const int sibling = s_.strings.id("sibling");
  uint32_t gap_item = 1u << 31;  // after the annotated relations' gaps
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const CorpusObject& a = scene.objects[i];
    if (a.category.empty() || a.support == SupportKind::Unknown || !a.has_orientation) continue;
    double nearest = 1e300;
    for (size_t j = 0; j < scene.objects.size(); ++j) {
      const CorpusObject& b = scene.objects[j];
      if (i == j || b.category.empty() || b.support != a.support || !b.has_orientation) continue;
      if (a.support == SupportKind::Object && a.support_parent != b.support_parent) continue;
      double gap = kb::footprintGap(boxOf(a), boxOf(b));
      nearest = std::min(nearest, gap);
      if (gap <= options_.max_sibling_gap_m) addRelPos(a, b, type, sibling, at, item);
    }
    if (nearest < 1e299) addGap("nearest_sibling", nearest, at, gap_item);
  }
}

void PriorAccumulator::addGap(const std::string& relation, double gap, const SceneOrdinal& at,
                              uint32_t& item) {
  ValueRow row;
  row.v[0] = gap;
  s_.gaps[s_.strings.id(relation)].add(placed(row, options_.seed, at, item++), options_.stats_cap);
}

void PriorAccumulator::addRelPos(const CorpusObject& obj, const CorpusObject& ref, int type,
                                 int relation, const SceneOrdinal& at, uint32_t& item) {
  kb::Vec3 local = boxOf(ref).toLocal(obj.position_m);
  RelPosRow row;
  row.scene_type = type;
  row.x_m = local.x;
  row.y_m = local.y;
  row.z_m = local.z;
  row.theta_rad = kb::wrapAngle(obj.yaw_rad - ref.yaw_rad);
  const Key3 key{s_.strings.id(obj.category), s_.strings.id(ref.category), relation};
  s_.relpos[key].add(placed(row, options_.seed, at, item++), options_.relpos_cap);
}

}  // namespace kbuild
