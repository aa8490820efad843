// The prior miner: one pass over each scene, counting into ordered maps.
#include "kbuild/prior_miner.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "kb/model_record.h"
#include "kb/oriented_box.h"

namespace kbuild {

namespace {

kb::OrientedBox boxOf(const CorpusObject& o) { return {o.position_m, o.yaw_rad, o.size_m}; }

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  double position = q * (v.size() - 1);
  size_t lo = static_cast<size_t>(std::floor(position));
  size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (position - lo) * (v[hi] - v[lo]);
}

// The parent surface an object rests on, as the priors featurise it.
std::string surfaceFeature(const CorpusObject& child, const CorpusObject* parent) {
  switch (child.support) {
    case SupportKind::Floor: return "up-exterior";
    case SupportKind::Wall: return "vertical";
    case SupportKind::Ceiling: return "down";
    case SupportKind::Object: {
      double top = parent->position_m.z + parent->size_m.z;
      // Resting at (or above) the parent's top is its exterior; lower is a shelf inside it.
      return child.position_m.z >= top - std::max(0.03, 0.05 * parent->size_m.z) ? "up-exterior"
                                                                                   : "up-interior";
    }
    case SupportKind::Unknown: break;
  }
  return "";
}

std::string parentName(const CorpusObject& child, const CorpusScene& scene) {
  switch (child.support) {
    case SupportKind::Floor: return "floor";
    case SupportKind::Wall: return "wall";
    case SupportKind::Ceiling: return "ceiling";
    case SupportKind::Object: {
      const std::string& c = scene.objects[child.support_parent].category;
      return c.empty() ? "object" : c;
    }
    case SupportKind::Unknown: break;
  }
  return "";
}

bool validParent(const CorpusObject& o, const CorpusScene& scene) {
  return o.support != SupportKind::Object ||
         (o.support_parent >= 0 && o.support_parent < static_cast<int>(scene.objects.size()));
}

RelPosSample relative(const CorpusObject& obj, const CorpusObject& ref, const std::string& scene_type,
                      const char* relation) {
  kb::Vec3 local = boxOf(ref).toLocal(obj.position_m);
  return {obj.category, ref.category, scene_type, relation, local.x, local.y, local.z,
          kb::wrapAngle(obj.yaw_rad - ref.yaw_rad)};
}

// Scott's rule on the pooled spread, with floors so that a handful of identical samples still
// gives a usable kernel.
std::tuple<int, double, double> bandwidth(const std::vector<const RelPosSample*>& samples) {
  const double n = static_cast<double>(samples.size());
  double mx = 0, my = 0, sin_sum = 0, cos_sum = 0;
  for (const RelPosSample* s : samples) {
    mx += s->x_m;
    my += s->y_m;
    sin_sum += std::sin(s->theta_rad);
    cos_sum += std::cos(s->theta_rad);
  }
  mx /= n;
  my /= n;
  double var = 0;
  for (const RelPosSample* s : samples) var += (s->x_m - mx) * (s->x_m - mx) + (s->y_m - my) * (s->y_m - my);
  double sigma = std::sqrt(var / (2 * n));
  double r = std::min(1.0, std::hypot(sin_sum, cos_sum) / n);
  double circular_sd = r > 1e-9 ? std::sqrt(-2 * std::log(std::max(r, 1e-9))) : M_PI;
  double h_m = std::max(0.05, sigma * std::pow(n, -1.0 / 6.0));
  double h_rad = std::max(0.1, std::min(M_PI, circular_sd * std::pow(n, -1.0 / 5.0)));
  return {static_cast<int>(samples.size()), h_m, h_rad};
}

}  // namespace

SizeStats sizeStats(const std::vector<kb::Vec3>& extents) {
  SizeStats s;
  s.n = static_cast<int>(extents.size());
  if (extents.empty()) return s;
  std::vector<double> largest;
  for (const kb::Vec3& e : extents) {
    s.width_m += e.x;
    s.depth_m += e.y;
    s.height_m += e.z;
    largest.push_back(std::max({e.x, e.y, e.z}));
  }
  s.width_m /= s.n;
  s.depth_m /= s.n;
  s.height_m /= s.n;
  s.p10 = percentile(largest, 0.1);
  s.p40 = percentile(largest, 0.4);
  s.p50 = percentile(largest, 0.5);
  s.p60 = percentile(largest, 0.6);
  s.p90 = percentile(largest, 0.9);
  return s;
}

std::map<std::string, SizeStats> subtreeSizes(const std::map<std::string, std::vector<kb::Vec3>>& extents,
                                              const kb::Taxonomy& taxonomy) {
  std::map<std::string, std::vector<kb::Vec3>> pooled;
  for (const auto& [category, list] : extents) {
    std::vector<std::string> lineage = taxonomy.contains(category) ? taxonomy.lineage(category)
                                                                   : std::vector<std::string>{category};
    for (const std::string& level : lineage) {
      std::vector<kb::Vec3>& into = pooled[level];
      into.insert(into.end(), list.begin(), list.end());
    }
  }
  std::map<std::string, SizeStats> out;
  for (const auto& [category, list] : pooled) out[category] = sizeStats(list);
  return out;
}

MinedPriors minePriors(const std::vector<CorpusScene>& scenes, const MiningOptions& options) {
  MinedPriors p;
  std::map<std::string, std::vector<kb::Vec3>> extents;
  std::map<std::string, std::vector<double>> gaps;
  std::map<std::string, std::vector<double>> room_areas, room_coverage, room_density;
  // Parent categories and the child categories ever seen on them.
  std::map<std::string, std::set<std::string>> children_seen;
  for (const CorpusScene& scene : scenes) {
    for (const CorpusObject& o : scene.objects) {
      if (o.category.empty() || o.support != SupportKind::Object || !validParent(o, scene)) continue;
      const std::string& parent = scene.objects[o.support_parent].category;
      if (!parent.empty()) children_seen[parent].insert(o.category);
    }
  }

  for (const CorpusScene& scene : scenes) {
    const std::string& type = scene.scene_type.empty() ? std::string("unknown") : scene.scene_type;
    ++p.scene_types[type];

    // Room size and how much of it the furniture takes.
    if (scene.room_polygon.size() >= 3) {
      double area = 0;
      for (size_t k = 0; k < scene.room_polygon.size(); ++k) {
        const kb::Vec2 a = scene.room_polygon[k], b = scene.room_polygon[(k + 1) % scene.room_polygon.size()];
        area += a.x * b.y - b.x * a.y;
      }
      area = std::abs(area) / 2;
      if (area >= 2 && area <= 200) {
        double footprint = 0;
        int standing = 0;
        for (const CorpusObject& o : scene.objects) {
          if (o.support != SupportKind::Floor || o.size_m.z <= 0.03) continue;
          footprint += o.size_m.x * o.size_m.y;
          ++standing;
        }
        room_areas[type].push_back(area);
        room_coverage[type].push_back(footprint / area);
        room_density[type].push_back(standing / area);
      }
    }

    // Occurrence, counts, co-occurrence.
    std::map<std::string, int> instances;
    for (const CorpusObject& o : scene.objects) {
      if (!o.category.empty()) ++instances[o.category];
    }
    for (const auto& [category, n] : instances) {
      auto& occ = p.occurrence[{type, category}];
      occ.first += 1;
      occ.second += n;
      ++p.object_counts[{type, category, n}];
      for (auto it = instances.upper_bound(category); it != instances.end(); ++it) {
        ++p.cooccurrence[{category, it->first}];
      }
    }

    // Support, surfaces, attachment, child-parent positions, sizes.
    std::vector<std::map<std::string, int>> children(scene.objects.size());
    for (const CorpusObject& o : scene.objects) {
      if (o.category.empty()) continue;
      extents[o.category].push_back(o.size_m);
      if (o.support == SupportKind::Unknown || !validParent(o, scene)) continue;
      const CorpusObject* parent = o.support == SupportKind::Object ? &scene.objects[o.support_parent] : nullptr;
      ++p.support[{o.category, parentName(o, scene), surfaceFeature(o, parent), kb::sideName(o.attachment), type}];
      ++p.support_relations;
      if (parent) {
        ++children[o.support_parent][o.category];
        if (!parent->category.empty() && o.has_orientation && parent->has_orientation) {
          p.relpos.push_back(relative(o, *parent, type, "child_parent"));
        }
      }
    }
    for (size_t i = 0; i < scene.objects.size(); ++i) {
      const std::string& parent = scene.objects[i].category;
      auto seen = children_seen.find(parent);
      if (parent.empty() || seen == children_seen.end()) continue;
      for (const std::string& child : seen->second) {
        auto n = children[i].find(child);
        ++p.child_counts[{parent, child, n == children[i].end() ? 0 : n->second}];
      }
    }

    // Sibling positions: objects on the same support, within the gap limit.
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
        if (gap <= options.max_sibling_gap_m) p.relpos.push_back(relative(a, b, type, "sibling"));
      }
      if (nearest < 1e299) gaps["nearest_sibling"].push_back(nearest);
    }
    // Annotated relations: how far apart are things the corpus calls "near", "left of"...?
    for (const CorpusRelation& r : scene.relations) {
      if (r.a < 0 || r.b < 0 || r.a >= static_cast<int>(scene.objects.size()) ||
          r.b >= static_cast<int>(scene.objects.size())) continue;
      gaps[r.relation].push_back(kb::footprintGap(boxOf(scene.objects[r.a]), boxOf(scene.objects[r.b])));
    }
  }

  // Bandwidths per (obj, ref, relation) over all scene types.
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<const RelPosSample*>> grouped;
  for (const RelPosSample& s : p.relpos) grouped[{s.obj, s.ref, s.relation}].push_back(&s);
  for (const auto& [key, samples] : grouped) p.bandwidths[key] = bandwidth(samples);

  if (options.taxonomy != nullptr) {
    p.sizes = subtreeSizes(extents, *options.taxonomy);
  } else {
    for (const auto& [category, list] : extents) p.sizes[category] = sizeStats(list);
  }
  for (const auto& [type, areas] : room_areas) {
    RoomStats& r = p.rooms[type];
    r.rooms = static_cast<int>(areas.size());
    r.area_p10 = percentile(areas, 0.1);
    r.area_p50 = percentile(areas, 0.5);
    r.area_p90 = percentile(areas, 0.9);
    r.coverage_p50 = percentile(room_coverage[type], 0.5);
    r.objects_per_m2_p50 = percentile(room_density[type], 0.5);
  }
  for (const auto& [relation, list] : gaps) {
    p.relation_gaps[relation] = {static_cast<int>(list.size()), percentile(list, 0.1),
                                 percentile(list, 0.5), percentile(list, 0.9)};
  }
  return p;
}

}  // namespace kbuild
