// Model selection: FTS candidates, attribute re-ranking, a seeded draw among the best.
#include "generate/model_selection.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "kb/priors.h"

namespace generate {

namespace {

bool contains(const std::vector<std::string>& words, const std::string& w) {
  return !w.empty() && std::find(words.begin(), words.end(), w) != words.end();
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

double largestExtent(const kb::Vec3& s) { return std::max({s.x, s.y, s.z}); }

// No extent below 5 mm: a flat model of an older KB would otherwise give a scene the scene
// format refuses (sizes must be > 0). kbuild gives flat meshes this thickness too.
kb::Vec3 withThickness(kb::Vec3 s) {
  constexpr double kMinExtentM = 0.005;
  return {std::max(s.x, kMinExtentM), std::max(s.y, kMinExtentM), std::max(s.z, kMinExtentM)};
}

// Models of a category and below, best keyword matches first; falls back to a scan of the
// whole library when the keyword query finds none of them. Errors: the KB cannot be read (a
// corrupted file is an error, never an empty library).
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
  const kb::Priors* priors = loaded.value();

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

  // One choice per template object (or per inferred category), shared by its instances.
  std::map<std::string, std::pair<kb::ModelRecord, bool>> chosen;  // key -> (model, is stand-in)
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
    const std::string key = o.spec_id.empty() ? "inferred:" + o.category : o.spec_id;
    auto done = chosen.find(key);
    if (done == chosen.end()) {
      // Phase: candidates of the category, else of the nearest ancestor with models.
      // Only the category itself and its parent, and never a top-level group: a chair is
      // no stand-in for a sofa just because both are furniture.
      std::vector<kb::ModelRecord> models;
      std::string used = o.category;
      const std::vector<std::string> lineage = kb.taxonomy().lineage(o.category);
      for (size_t level = 0; level < lineage.size() && level < 2; ++level) {
        if (level > 0 && lineage.size() - level <= 2) break;  // the root and its children are too broad
        auto found = candidates(lineage[level], o.attributes, kb);
        if (!found) return found.error();
        models = std::move(found).value();
        used = lineage[level];
        if (!models.empty()) break;
      }
      if (!models.empty() && used != o.category) {
        plan.warnings.push_back("no model of '" + o.category + "' in the library; used a model of '" + used + "'");
      }
      // Phase: rank by attributes, then by what suits the support (wall pieces on walls).
      std::vector<std::pair<double, size_t>> ranked;
      for (size_t i = 0; i < models.size(); ++i) {
        double s = attributeScore(models[i], o.attributes, kb);
        if ((o.support == PlannedSupport::Wall) == models[i].wall_piece) s += 0.5;
        if (models[i].category == o.category) s += 0.5;
        if (need_a > 0 && !canHold(models[i], need_a, need_b, need_area)) s -= 5;
        if (room_a > 0) {
          double a = std::max(models[i].size_m.x, models[i].size_m.y), b = std::min(models[i].size_m.x, models[i].size_m.y);
          if (a > 0.8 * room_a || b > 0.8 * room_b) s -= 4;  // a floor lamp on a nightstand
        }
        // Under a table or desk there is about 0.65 m of room.
        if (goes_under[index] && models[i].size_m.z > 0.6) s -= 5;
        ranked.push_back({s, i});
      }
      std::stable_sort(ranked.begin(), ranked.end(), [](auto& a, auto& b) { return a.first > b.first; });
      // Draw among the best, but never below the best score's attribute matches.
      size_t pool = std::min<size_t>(ranked.size(), static_cast<size_t>(options.top_k));
      while (pool > 1 && ranked[pool - 1].first < ranked[0].first - 1.0) --pool;
      if (pool > 0) {
        std::uniform_int_distribution<size_t> pick(0, pool - 1);
        chosen[key] = {models[ranked[pick(rng)].second], false};
      } else {
        kb::ModelRecord box;
        box.category = o.category;
        box.size_m = {0.3, 0.3, 0.3};
        if (priors) {
          if (auto size = priors->size(o.category)) box.size_m = {size->width_m, size->depth_m, size->height_m};
        }
        box.bbox.grow({-box.size_m.x / 2, -box.size_m.y / 2, 0});
        box.bbox.grow({box.size_m.x / 2, box.size_m.y / 2, box.size_m.z});
        chosen[key] = {box, true};
        plan.warnings.push_back("no model of '" + o.category + "' or of a broader category; a plain box stands in");
      }
      done = chosen.find(key);
    }
    const kb::ModelRecord& m = done->second.first;
    o.model = m;
    o.model_id = done->second.second ? std::string() : m.id;
    o.size_m = m.size_m;
    o.scale = 1;
    // Size words the model does not meet are honoured by scaling within reason.
    if (!o.attributes.size.empty() && priors) {
      if (auto size = priors->size(o.category)) {
        double largest = largestExtent(m.size_m);
        if (largest > 0 && o.attributes.size == "big" && largest < size->p60) o.scale = std::min(1.6, size->p60 * 1.05 / largest);
        if (largest > 0 && o.attributes.size == "small" && largest > size->p40) o.scale = std::max(0.6, size->p40 * 0.95 / largest);
        o.size_m = m.size_m * o.scale;
      }
    }
    o.size_m = withThickness(o.size_m);
  }
  return kb::ok();
}

}  // namespace generate
