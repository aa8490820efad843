// Model selection: FTS candidates, scored by attributes and by context (support, scene type,
// the parent to fit), one model per kind of object in a scene, a seeded draw among the best;
// then tints for what no model shows, sizes by axis, and the attributes the object shows.
#include "generate/model_selection.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>

#include "generate/appearance.h"
#include "kb/priors.h"

namespace generate {

namespace {

// Weights of the context terms, in units of the attribute score (a first colour match is 4).
constexpr double kSupportWeight = 1.5;  // x log P_support(parent | model category)
constexpr double kSceneWeight = 1.0;    // x log of P_occ(model category | scene type), relative
constexpr double kWrongHanging = 6.0;   // a hung model on the floor, a standing one on the ceiling
constexpr double kSameCatalogRelated = 0.6;  // table and chairs from one catalogue
constexpr double kSameCatalogScene = 0.2;
constexpr double kHungElevation_m = 0.3;

bool contains(const std::vector<std::string>& words, const std::string& w) {
  return !w.empty() && std::find(words.begin(), words.end(), w) != words.end();
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

double largestExtent(const kb::Vec3& s) { return std::max({s.x, s.y, s.z}); }

bool hangs(const kb::ModelRecord& m) {
  return m.wall_piece || (m.elevation_m >= kHungElevation_m && !m.door_or_window);
}

// Categories that stand on the floor even when fixed to a wall (a door, a radiator).
bool floorStanding(const std::string& category, const kb::Taxonomy& t) {
  for (const char* group : {"door", "radiator", "fireplace", "staircase"}) {
    if (t.contains(group) && t.isA(category, group)) return true;
  }
  return false;
}

// Depth of a category below the root (1 for the top-level groups such as "furniture").
int depthOf(const std::string& category, const kb::Taxonomy& t) {
  return static_cast<int>(t.lineage(category).size()) - 1;
}

// No extent below 5 mm: a flat model of an older KB would otherwise give a scene the scene
// format refuses (sizes must be > 0). kbuild gives flat meshes this thickness too.
kb::Vec3 withThickness(kb::Vec3 s) {
  constexpr double kMinExtentM = 0.005;
  return {std::max(s.x, kMinExtentM), std::max(s.y, kMinExtentM), std::max(s.z, kMinExtentM)};
}

// Models of a category and below, best keyword matches first; falls back to a scan of the
// whole library when the keyword query finds none of them. Kept-out models never come back.
// Errors: the KB cannot be read (a corrupted file is an error, never an empty library).
kb::Result<std::vector<kb::ModelRecord>> candidates(const std::string& category, const Attributes& attributes,
                                                    const kb::KnowledgeBase& kb) {
  std::string query = category;
  for (const std::string& w : {attributes.colour, attributes.material}) {
    if (!w.empty()) query = w + " " + query;
  }
  for (const std::string& m : attributes.modifiers) query = m + " " + query;
  std::vector<kb::ModelRecord> out;
  auto hits = kb.searchModels(query, 200);
  if (!hits) return hits.error();
  for (auto& h : hits.value()) {
    if (kb.taxonomy().isA(h.model.category, category)) out.push_back(std::move(h.model));
  }
  if (out.empty()) {
    auto all = kb.modelsOfCategory(category);
    if (!all) return all.error();
    out = std::move(all).value();
  }
  return out;
}

// True when one of the model's surfaces (or its top, without surfaces) can hold a footprint of
// the given extents, in either orientation.
bool canHold(const kb::ModelRecord& m, double a, double b, double total_area) {
  auto fits = [&](double w, double d) {
    return (w >= 0.9 * a && d >= 0.9 * b) || (w >= 0.9 * b && d >= 0.9 * a);
  };
  if (m.surfaces.empty()) return fits(m.size_m.x, m.size_m.y) && total_area <= 0.8 * m.size_m.x * m.size_m.y;
  double area = 0;
  for (const kb::SupportSurface& s : m.surfaces) area += s.area_m2;
  if (total_area > 0.8 * area) return false;
  for (const kb::SupportSurface& s : m.surfaces) {
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    for (const kb::Vec2& v : s.polygon) {
      min_x = std::min(min_x, v.x); max_x = std::max(max_x, v.x);
      min_y = std::min(min_y, v.y); max_y = std::max(max_y, v.y);
    }
    if (fits(max_x - min_x, max_y - min_y)) return true;
  }
  return false;
}

// A top surface whose outline has many corners and about equal width and depth: a round
// table top. (Hulls of rectangular tops have 4 to 6 corners.)
bool hasRoundTop(const kb::ModelRecord& m) {
  if (m.surfaces.empty()) return false;
  const kb::SupportSurface& top = m.surfaces.back();
  if (top.polygon.size() < 12) return false;
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (const kb::Vec2& v : top.polygon) {
    min_x = std::min(min_x, v.x); max_x = std::max(max_x, v.x);
    min_y = std::min(min_y, v.y); max_y = std::max(max_y, v.y);
  }
  double w = max_x - min_x, d = max_y - min_y;
  return w > 0 && d > 0 && std::min(w, d) / std::max(w, d) > 0.85;
}

// Whether the model shows a modifier word: in its name or tags, or by its top's outline.
bool showsModifier(const kb::ModelRecord& m, const std::string& modifier) {
  if (lower(m.name).find(modifier) != std::string::npos) return true;
  for (const std::string& t : m.tags) {
    if (lower(t) == modifier) return true;
  }
  if ((modifier == "round" || modifier == "circular") && hasRoundTop(m)) return true;
  if ((modifier == "square" || modifier == "rectangular") && !m.surfaces.empty() && !hasRoundTop(m)) return true;
  return false;
}

// The name of what the object rests on, as the support prior names parents.
std::string parentName(const PlannedObject& o, const ScenePlan& plan) {
  switch (o.support) {
    case PlannedSupport::Floor: return "floor";
    case PlannedSupport::Wall: return "wall";
    case PlannedSupport::Ceiling: return "ceiling";
    case PlannedSupport::Object: return o.parent >= 0 ? plan.objects[o.parent].category : "floor";
  }
  return "floor";
}

// Which kinds of the object's category the corpora put where it goes ("of the computers on
// the floor, 16 of 16 are towers"): per candidate category, 1.5 x log of its smoothed share
// of those observations, counting for a category only the observations not of a more
// specific candidate category (a tower is no evidence for the all-in-one iMac above it in the
// taxonomy). Empty when the corpora hold fewer than k such observations.
class KindFit {
 public:
  KindFit(const PlannedObject& o, const ScenePlan& plan, const std::vector<kb::ModelRecord>& models,
          const kb::Priors* priors, const kb::Taxonomy& t)
      : taxonomy_(t) {
    if (priors == nullptr) return;
    const std::string parent = parentName(o, plan);
    counts_ = priors->kindsOn(parent, o.category, plan.scene_type);
    if (total() < priors->k()) counts_ = priors->kindsOn(parent, o.category);
    if (total() < priors->k()) {
      counts_.clear();
      return;
    }
    for (const kb::ModelRecord& m : models) categories_.insert(m.category);
  }
  bool known() const { return !counts_.empty(); }
  double score(const std::string& category) const {
    if (!known()) return 0;
    double n = 0;
    for (const auto& [child, count] : counts_) {
      if (!taxonomy_.isA(child, category)) continue;
      bool more_specific = false;
      for (const std::string& other : categories_) {
        more_specific = more_specific || (other != category && taxonomy_.isA(other, category) && taxonomy_.isA(child, other));
      }
      if (!more_specific) n += count;
    }
    return kSupportWeight * std::log((n + 0.5) / (total() + 0.5 * std::max<size_t>(1, categories_.size())));
  }

 private:
  double total() const {
    double n = 0;
    for (const auto& [child, count] : counts_) n += count;
    return n;
  }
  const kb::Taxonomy& taxonomy_;
  std::map<std::string, int> counts_;
  std::set<std::string> categories_;
};

// How well a model suits where the object goes: hung models on walls and ceilings, standing
// ones on floors and furniture, and the model category's own support prior for the parent.
double supportFit(const kb::ModelRecord& m, const PlannedObject& o, const ScenePlan& plan,
                  const kb::Priors* priors, const kb::Taxonomy& t, const KindFit* kinds = nullptr) {
  double score = 0;
  const bool hung = hangs(m);
  switch (o.support) {
    case PlannedSupport::Wall:
      if (!hung && !m.door_or_window && !floorStanding(m.category, t)) score -= kWrongHanging;
      break;
    case PlannedSupport::Ceiling:
      if (!(m.elevation_m >= 1.2 && !m.wall_piece)) score -= kWrongHanging;
      break;
    case PlannedSupport::Floor:
    case PlannedSupport::Object:
      if (hung && !floorStanding(m.category, t)) score -= kWrongHanging;
      break;
  }
  if (kinds != nullptr && kinds->known()) return score + kinds->score(m.category);
  if (priors == nullptr) return score;
  kb::PriorAnswer parents = priors->supportParents(m.category, plan.scene_type);
  if (parents.backoff.observations < priors->k()) parents = priors->supportParents(m.category);
  if (parents.backoff.observations < priors->k() || depthOf(parents.backoff.used, t) < 2) return score;
  const std::string parent = parentName(o, plan);
  const bool object_parent = o.support == PlannedSupport::Object;
  double p = 0, on_things = 0;
  for (const kb::WeightedItem& item : parents.items) {
    if (item.name == parent || (object_parent && t.contains(item.name) && t.isA(parent, item.name))) {
      p += item.probability;
    }
    if (item.name != "floor" && item.name != "wall" && item.name != "ceiling") on_things += item.probability;
  }
  // A parent the prior does not name: how often the kind stands on furniture at all (a table
  // lamp on a sideboard rather than a floor lamp), at a third of the weight of a named one.
  if (object_parent && p == 0) p = on_things / 3;
  return score + kSupportWeight * std::log(p + 0.03);
}

// How usual the model's category is in this scene type, relative to the type where it is
// most usual (0 there; about -3 where it never occurs). 0 without occurrence data.
double sceneFit(const kb::ModelRecord& m, const std::string& scene_type, const kb::Priors* priors) {
  if (priors == nullptr || scene_type.empty() || scene_type == "unknown") return 0;
  kb::PriorAnswer by_type = priors->occurrenceByType(m.category);
  double here = 0, best = 0;
  for (const kb::WeightedItem& item : by_type.items) {
    best = std::max(best, item.probability);
    if (item.name == scene_type) here = item.probability;
  }
  if (best <= 0) return 0;
  return kSceneWeight * std::log((here + 0.05) / (best + 0.05));
}

// The key under which instances share a model: the category, the attributes and where it
// goes (a lamp on a nightstand and one beside the sofa are different kinds of lamp). A rug,
// mat or carpet on the floor is floor here: a chair on the rug matches the one beside it.
std::string styleKey(const PlannedObject& o, const ScenePlan& plan, const kb::Taxonomy& taxonomy) {
  std::string key = o.category + "|" + o.attributes.colour + "|" + o.attributes.material + "|" + o.attributes.size;
  for (const std::string& m : o.attributes.modifiers) key += "|" + m;
  if (o.support == PlannedSupport::Object && o.parent >= 0) {
    const PlannedObject& p = plan.objects[o.parent];
    const bool layer = p.support == PlannedSupport::Floor && taxonomy.contains("floor covering") &&
                       taxonomy.isA(p.category, "floor covering");
    const bool rug = p.support == PlannedSupport::Floor && taxonomy.contains("rug") && taxonomy.isA(p.category, "rug");
    if (layer || rug) return key + "|floor";
  }
  return key + "|" + parentName(o, plan);
}

// Objects related to i (parent, children, constraint partners): their models should match.
std::set<int> relatedObjects(int i, const ScenePlan& plan) {
  std::set<int> out;
  const PlannedObject& o = plan.objects[i];
  if (o.support == PlannedSupport::Object && o.parent >= 0) out.insert(o.parent);
  for (size_t j = 0; j < plan.objects.size(); ++j) {
    if (plan.objects[j].support == PlannedSupport::Object && plan.objects[j].parent == i) out.insert(static_cast<int>(j));
  }
  for (const PlannedConstraint& c : plan.constraints) {
    if (c.a == i && c.b >= 0) out.insert(c.b);
    if (c.b == i && c.a >= 0) out.insert(c.a);
  }
  out.erase(i);
  return out;
}

// Scale factors per axis for a size word the chosen model does not meet, within the
// category's corpus range. "long", "wide", "narrow" act on the horizontal axes, "tall",
// "high", "short", "low" on the height, and big/small on all three, or only the horizontal
// ones for categories whose height serves a use (a big table is not a tall one).
kb::Vec3 sizeFactors(const PlannedObject& o, const kb::ModelRecord& m, const kb::Priors* priors,
                     const kb::Taxonomy& t) {
  kb::Vec3 f{1, 1, 1};
  if (o.attributes.size.empty() || priors == nullptr) return f;
  auto size = priors->size(o.category);
  if (!size) return f;
  const bool big = o.attributes.size == "big";
  const std::string word = lower(o.attributes.size_word);
  bool ax = true, ay = true, az = !functionalHeight(o.category, t);
  if (word == "long") {
    ax = m.size_m.x >= m.size_m.y, ay = !ax, az = false;
  } else if (word == "wide" || word == "narrow") {
    ax = true, ay = false, az = false;
  } else if (word == "tall" || word == "high" || word == "short" || word == "low") {
    ax = ay = false, az = true;
  }
  const double largest = largestExtent(m.size_m);
  if (largest <= 0) return f;
  double factor = 1;
  if (big && largest < size->p60) factor = std::min(1.6, size->p60 * 1.05 / largest);
  if (!big && largest > size->p40) factor = std::max(0.6, size->p40 * 0.95 / largest);
  // An axis that is not the largest cannot reach the percentile: a fixed step instead.
  const bool largest_meant = (ax && m.size_m.x >= largest) || (ay && m.size_m.y >= largest) || (az && m.size_m.z >= largest);
  if (!largest_meant) factor = big ? 1.3 : 0.75;
  if (factor == 1) return f;
  f = {ax ? factor : 1, ay ? factor : 1, az ? factor : 1};
  // Within the corpus range of the largest extent.
  const kb::Vec3 scaled{m.size_m.x * f.x, m.size_m.y * f.y, m.size_m.z * f.z};
  const double grown = largestExtent(scaled);
  const double hi = 2 * size->p90 * 0.97, lo = 0.5 * size->p10 * 1.03;
  double fix = 1;
  if (grown > hi) fix = hi / grown;
  if (grown < lo) fix = lo / grown;
  if (fix != 1) {
    f.x = ax ? std::max(std::min(f.x * fix, 1.6), 0.6) : 1;
    f.y = ay ? std::max(std::min(f.y * fix, 1.6), 0.6) : 1;
    f.z = az ? std::max(std::min(f.z * fix, 1.6), 0.6) : 1;
  }
  return f;
}

// The attribute words the object shows, and warnings for those it cannot.
void settleAttributes(PlannedObject& o, const kb::Priors* priors, std::vector<std::string>& all_warnings) {
  o.shown_attributes.clear();
  std::vector<std::string> warnings;
  const kb::ModelRecord& m = o.model;
  const bool stand_in = o.model_id.empty();
  if (!o.attributes.colour.empty()) {
    if (contains(m.colours, o.attributes.colour) || o.tint_colour == o.attributes.colour) {
      o.shown_attributes.push_back(o.attributes.colour);
    } else {
      warnings.push_back("no model of '" + o.category + "' is " + o.attributes.colour);
    }
  }
  if (!o.attributes.material.empty()) {
    if (contains(m.materials, o.attributes.material) || o.tint_material == o.attributes.material) {
      o.shown_attributes.push_back(o.attributes.material);
    } else {
      warnings.push_back("no model of '" + o.category + "' is of " + o.attributes.material);
    }
  }
  if (!o.attributes.size.empty() && priors != nullptr) {
    if (auto size = priors->size(o.category)) {
      const double largest = largestExtent(o.size_m);
      const bool met = o.attributes.size == "big" ? largest >= size->p60 : largest <= size->p40;
      const bool axis_met = o.scale != 1;  // scaled along the axes the word means
      if (met || axis_met) {
        o.shown_attributes.push_back(o.attributes.size_word.empty() ? o.attributes.size : lower(o.attributes.size_word));
      }
    }
  }
  for (const std::string& word : o.attributes.modifiers) {
    if (!stand_in && showsModifier(m, word)) o.shown_attributes.push_back(word);
  }
  for (const std::string& w : warnings) {
    if (std::find(all_warnings.begin(), all_warnings.end(), w) == all_warnings.end()) all_warnings.push_back(w);
  }
}

}  // namespace

double attributeScore(const kb::ModelRecord& model, const Attributes& attributes, const kb::KnowledgeBase& kb) {
  double score = 0;
  if (!attributes.colour.empty()) {
    if (!model.colours.empty() && model.colours.front() == attributes.colour) score += 4;
    else if (contains(model.colours, attributes.colour)) score += 2.5;
  }
  if (!attributes.material.empty() && contains(model.materials, attributes.material)) score += 3;
  if (!attributes.size.empty()) {
    auto priors = kb.priors();
    if (priors) {
      if (auto size = priors.value()->size(model.category)) {
        double largest = largestExtent(model.size_m);
        if (attributes.size == "big" && largest >= size->p60) score += 2;
        if (attributes.size == "small" && largest <= size->p40) score += 2;
      }
    }
  }
  const std::string name = lower(model.name);
  for (const std::string& m : attributes.modifiers) {
    if (name.find(m) != std::string::npos) score += 1.5;
    for (const std::string& t : model.tags) {
      if (lower(t) == m) score += 1;
    }
    // Shape words the geometry can answer: the outline of the model's top surface.
    if ((m == "round" || m == "circular") && hasRoundTop(model)) score += 2;
    if ((m == "square" || m == "rectangular") && !model.surfaces.empty() && !hasRoundTop(model)) score += 1;
  }
  return score;
}

kb::Status selectModels(ScenePlan& plan, const kb::KnowledgeBase& kb, const ModelSelectionOptions& options,
                        std::mt19937_64& rng) {
  auto loaded = kb.priors();
  if (!loaded) return loaded.error();
  const kb::Priors* priors = loaded.value()->empty() ? nullptr : loaded.value();
  const kb::Taxonomy& taxonomy = kb.taxonomy();

  // Children are chosen before their parents so that a parent can be asked to hold them.
  std::vector<int> order;
  std::vector<int> depth(plan.objects.size(), 0);
  for (size_t i = 0; i < plan.objects.size(); ++i) {
    for (int p = plan.objects[i].parent, d = 1; p >= 0 && plan.objects[i].support == PlannedSupport::Object && d < 16;
         p = plan.objects[p].support == PlannedSupport::Object ? plan.objects[p].parent : -1, ++d) {
      depth[i] = d;
    }
    order.push_back(static_cast<int>(i));
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return depth[a] > depth[b]; });

  // One choice per kind of object in the scene, shared by its instances (matching chairs).
  struct Choice {
    kb::ModelRecord model;
    bool stand_in = false;
    std::string tint_colour, tint_material;
  };
  std::map<std::string, Choice> chosen;
  std::vector<const kb::ModelRecord*> model_of(plan.objects.size(), nullptr);
  std::vector<char> goes_under(plan.objects.size(), 0);
  for (const PlannedConstraint& c : plan.constraints) {
    if (c.relation == Relation::Under && c.a >= 0) goes_under[c.a] = 1;
  }
  for (int index : order) {
    PlannedObject& o = plan.objects[index];
    // The largest child footprint this object must hold.
    double need_a = 0, need_b = 0, need_area = 0;
    for (const PlannedObject& c : plan.objects) {
      if (c.support == PlannedSupport::Object && &plan.objects[c.parent] == &o && c.size_m.x > 0) {
        need_a = std::max(need_a, std::max(c.size_m.x, c.size_m.y));
        need_b = std::max(need_b, std::min(c.size_m.x, c.size_m.y));
        need_area += c.size_m.x * c.size_m.y;
      }
    }
    // What a typical parent of this object offers, from the size prior of its category.
    double room_a = 0, room_b = 0;
    if (o.support == PlannedSupport::Object && o.parent >= 0 && priors) {
      if (auto size = priors->size(plan.objects[o.parent].category)) {
        room_a = std::max(size->width_m, size->depth_m);
        room_b = std::min(size->width_m, size->depth_m);
      }
    }
    const std::string key = styleKey(o, plan, kb.taxonomy());
    auto done = chosen.find(key);
    if (done == chosen.end()) {
      // Phase: candidates of the category, else of its parent (never a top-level group: a
      // chair is no stand-in for a sofa), keeping only those of the category's size.
      std::vector<kb::ModelRecord> models;
      std::string used = o.category;
      const std::vector<std::string> lineage = taxonomy.lineage(o.category);
      for (size_t level = 0; level < lineage.size() && level < 2; ++level) {
        if (level > 0 && lineage.size() - level <= 2) break;  // the root and its children are too broad
        auto found = candidates(lineage[level], o.attributes, kb);
        if (!found) return found.error();
        models = std::move(found).value();
        used = lineage[level];
        if (level > 0 && priors) {
          auto size = priors->size(o.category);
          if (size && size->source == "corpus") {
            // Within the evaluator's outlier bounds, and where some are, within the usual
            // range of the category itself (a side table is no 1.6 m table).
            auto outside = [&](double lo, double hi) {
              return [&, lo, hi](const kb::ModelRecord& m) {
                const double l = largestExtent(m.size_m);
                return l < lo * size->p10 || l > hi * size->p90;
              };
            };
            std::erase_if(models, outside(0.5, 2));
            auto usual = outside(0.8, 1.25);
            if (std::any_of(models.begin(), models.end(), [&](const kb::ModelRecord& m) { return !usual(m); }))
              std::erase_if(models, usual);
          }
        }
        if (!models.empty()) break;
      }
      if (!models.empty() && used != o.category) {
        plan.warnings.push_back("no model of '" + o.category + "' in the library; used a model of '" + used + "'");
      }
      // Phase: catalogues already used by related objects and by the scene.
      std::set<std::string> related_catalogues, scene_catalogues;
      const std::set<int> related = relatedObjects(index, plan);
      for (size_t j = 0; j < plan.objects.size(); ++j) {
        if (model_of[j] == nullptr) continue;
        scene_catalogues.insert(model_of[j]->source_path);
        if (related.count(static_cast<int>(j))) related_catalogues.insert(model_of[j]->source_path);
      }
      // Phase: rank by attributes, context and fit.
      const KindFit kinds(o, plan, models, priors, taxonomy);
      std::vector<std::pair<double, size_t>> ranked;
      for (size_t i = 0; i < models.size(); ++i) {
        const kb::ModelRecord& m = models[i];
        double s = attributeScore(m, o.attributes, kb);
        s += supportFit(m, o, plan, priors, taxonomy, &kinds) + sceneFit(m, plan.scene_type, priors);
        if (m.category == o.category) s += 0.5;
        if (related_catalogues.count(m.source_path)) s += kSameCatalogRelated;
        else if (scene_catalogues.count(m.source_path)) s += kSameCatalogScene;
        if (need_a > 0 && !canHold(m, need_a, need_b, need_area)) s -= 5;
        if (room_a > 0) {
          double a = std::max(m.size_m.x, m.size_m.y), b = std::min(m.size_m.x, m.size_m.y);
          if (a > 0.8 * room_a || b > 0.8 * room_b) s -= 4;  // a floor lamp on a nightstand
        }
        // Under a table or desk there is about 0.65 m of room.
        if (goes_under[index] && m.size_m.z > 0.6) s -= 5;
        ranked.push_back({s, i});
      }
      std::stable_sort(ranked.begin(), ranked.end(), [](auto& a, auto& b) { return a.first > b.first; });
      // Draw among the best, but never more than one point below the best.
      size_t pool = std::min<size_t>(ranked.size(), static_cast<size_t>(options.top_k));
      while (pool > 1 && ranked[pool - 1].first < ranked[0].first - 1.0) --pool;
      Choice choice;
      if (pool > 0) {
        std::uniform_int_distribution<size_t> pick(0, pool - 1);
        choice.model = models[ranked[pick(rng)].second];
        // Phase: tints for what no candidate shows.
        if (!o.attributes.colour.empty() && !contains(choice.model.colours, o.attributes.colour) &&
            colourRgb(o.attributes.colour)) {
          choice.tint_colour = o.attributes.colour;
        }
        // A material tint only colours the model: over an asked colour it would hide it.
        if (!o.attributes.material.empty() && o.attributes.colour.empty() &&
            !contains(choice.model.materials, o.attributes.material) && materialRgb(o.attributes.material)) {
          choice.tint_material = o.attributes.material;
        }
      } else {
        kb::ModelRecord box;
        box.category = o.category;
        box.size_m = {0.3, 0.3, 0.3};
        if (priors) {
          if (auto size = priors->size(o.category)) box.size_m = {size->width_m, size->depth_m, size->height_m};
        }
        box.bbox.grow({-box.size_m.x / 2, -box.size_m.y / 2, 0});
        box.bbox.grow({box.size_m.x / 2, box.size_m.y / 2, box.size_m.z});
        choice.model = box;
        choice.stand_in = true;
        plan.warnings.push_back("no model of '" + o.category + "' or of a broader category; a plain box stands in");
      }
      done = chosen.emplace(key, std::move(choice)).first;
    }
    const Choice& c = done->second;
    const kb::ModelRecord& m = c.model;
    o.model = m;
    o.model_id = c.stand_in ? std::string() : m.id;
    model_of[index] = c.stand_in ? nullptr : &done->second.model;
    o.tint_colour = c.tint_colour;
    o.tint_material = c.tint_material;
    // Phase: size words the model does not meet, along the axes they mean.
    const kb::Vec3 f = sizeFactors(o, m, priors, taxonomy);
    o.size_m = {m.size_m.x * f.x, m.size_m.y * f.y, m.size_m.z * f.z};
    o.scale = std::cbrt(f.x * f.y * f.z);
    o.size_m = withThickness(o.size_m);
    settleAttributes(o, priors, plan.warnings);
  }
  return kb::ok();
}

}  // namespace generate
