// The KB routes of the API (docs/api.md): model search and records, the taxonomy with counts,
// and a category's priors (the "query the KB" use of the paper, for the page's KB panel).
#include <cmath>
#include <filesystem>

#include "api_impl.h"
#include "kb/priors.h"

namespace generate::serve {

namespace fs = std::filesystem;

namespace {

Json backoffJson(const kb::Backoff& b) {
  return {{"requested", b.requested}, {"used", b.used}, {"level", b.level}, {"observations", b.observations}};
}

Json answerJson(const kb::PriorAnswer& a, size_t limit = 12) {
  Json items = Json::array();
  for (size_t i = 0; i < a.items.size() && i < limit; ++i)
    items.push_back({{"name", a.items[i].name}, {"probability", a.items[i].probability}, {"count", a.items[i].count}});
  return {{"items", items}, {"backoff", backoffJson(a.backoff)}};
}

Json countJson(const kb::CountPrior& c) {
  Json histogram = Json::object();
  for (const auto& [n, count] : c.histogram) histogram[std::to_string(n)] = count;
  return {{"histogram", histogram}, {"mean", c.mean}, {"most_common", c.most_common}, {"backoff", backoffJson(c.backoff)}};
}

Json vec3(const kb::Vec3& v) { return Json::array({v.x, v.y, v.z}); }

}  // namespace

std::string StudioApi::Impl::meshUrl(const std::string& mesh_path) const {
  if (mesh_path.empty() || model_store.empty()) return "";
  Engine& e = engines.engine(0);  // folder() is a string operation; no lock needed
  std::error_code ec;
  const fs::path file = fs::weakly_canonical(fs::path(e.kb->folder()) / mesh_path, ec);
  if (ec) return "";
  const fs::path relative = file.lexically_relative(model_store);
  if (relative.empty() || *relative.begin() == "..") return "";
  return "/models/" + relative.generic_string();
}

HttpResponse StudioApi::Impl::searchModels(const HttpRequest& request) {
  const std::string q = request.param("q");
  if (q.size() > 200) return errorResponse(413, "the query is " + std::to_string(q.size()) + " bytes; at most 200");
  int n = 10;
  if (const std::string v = request.param("n"); !v.empty()) {
    char* end = nullptr;
    const long x = std::strtol(v.c_str(), &end, 10);
    if (*end != '\0' || x < 1 || x > 100) return errorResponse(400, "'n' must be a whole number from 1 to 100");
    n = static_cast<int>(x);
  }
  if (q.empty()) return errorResponse(400, "give words to search for as ?q=, e.g. /api/models?q=red+lamp");
  Engine& e = engines.next();
  std::lock_guard<std::mutex> lock(e.mutex);
  auto hits = e.kb->searchModels(q, n);
  if (!hits) return errorResponse(500, hits.error().message);
  Json models = Json::array();
  for (const kb::ModelHit& h : *hits) {
    const kb::ModelRecord& m = h.model;
    models.push_back({{"id", m.id},
                      {"name", m.name},
                      {"category", m.category},
                      {"score", h.score},
                      {"size_m", vec3(m.size_m)},
                      {"colours", m.colours},
                      {"materials", m.materials},
                      {"creator", m.creator},
                      {"license", m.license},
                      {"mesh_url", meshUrl(m.mesh_path)}});
  }
  return jsonResponse(200, Json{{"query", q}, {"models", models}});
}

HttpResponse StudioApi::Impl::model(const std::string& id) {
  if (id.size() > 300) return errorResponse(404, "no such model");
  Engine& e = engines.next();
  std::lock_guard<std::mutex> lock(e.mutex);
  auto found = e.kb->model(id);
  if (!found) return errorResponse(500, found.error().message);
  if (!*found) return errorResponse(404, "no model '" + id + "' in the KB");
  const kb::ModelRecord& m = **found;
  Json surfaces = Json::array();
  for (const kb::SupportSurface& s : m.surfaces) {
    surfaces.push_back({{"order", s.order},
                        {"height_m", s.height_m},
                        {"area_m2", s.area_m2},
                        {"clearance_m", std::isfinite(s.clearance_m) ? Json(s.clearance_m) : Json(nullptr)},
                        {"interior", s.interior}});
  }
  return jsonResponse(200, Json{{"id", m.id},
                                {"name", m.name},
                                {"category", m.category},
                                {"lineage", e.kb->taxonomy().lineage(m.category)},
                                {"tags", m.tags},
                                {"creator", m.creator},
                                {"license", m.license},
                                {"source", kb::modelSourceName(m.source)},
                                {"size_m", vec3(m.size_m)},
                                {"attachment", kb::sideName(m.attachment)},
                                {"colours", m.colours},
                                {"materials", m.materials},
                                {"triangle_count", m.triangle_count},
                                {"surfaces", surfaces},
                                {"mesh_url", meshUrl(m.mesh_path)}});
}

HttpResponse StudioApi::Impl::categories() {
  Engine& e = engines.next();
  std::lock_guard<std::mutex> lock(e.mutex);
  auto counts = e.kb->categoryCounts();
  if (!counts) return errorResponse(500, counts.error().message);
  Json out = Json::array();
  for (const kb::CategoryCount& c : *counts) {
    out.push_back({{"name", c.name}, {"parent", c.parent}, {"depth", c.depth}, {"models", c.total_models}});
  }
  return jsonResponse(200, Json{{"categories", out}});
}

HttpResponse StudioApi::Impl::stats(const HttpRequest& request, const std::string& word) {
  if (word.empty() || word.size() > 100) return errorResponse(400, "give a category, e.g. /api/stats/lamp");
  const std::string scene_type = request.param("scene_type");
  Engine& e = engines.next();
  std::lock_guard<std::mutex> lock(e.mutex);
  auto resolved = e.kb->taxonomy().resolve(word);
  if (!resolved) return errorResponse(404, "'" + word + "' is not a category of this KB");
  const std::string c = *resolved;
  auto loaded = e.kb->priors();
  if (!loaded) return errorResponse(500, loaded.error().message);
  const kb::Priors& p = **loaded;
  if (p.empty()) return errorResponse(404, "this KB holds no priors; mine some with `kbuild build`");

  const kb::PriorAnswer parents = p.supportParents(c, scene_type);
  Json out = {{"category", c},
              {"lineage", e.kb->taxonomy().lineage(c)},
              {"scene_type", scene_type},
              {"occurrence", answerJson(p.occurrenceByType(c))},
              {"support_parents", answerJson(parents)},
              {"support_surfaces", answerJson(p.supportSurfaces(c))},
              {"attachment", answerJson(p.attachmentSides(c))},
              {"cooccurring", answerJson(p.cooccurring(c, 8))}};
  if (auto size = p.size(c)) {
    out["size"] = {{"n", size->n}, {"source", size->source}, {"width_m", size->width_m}, {"depth_m", size->depth_m},
                   {"height_m", size->height_m}, {"largest_p10", size->p10}, {"largest_p50", size->p50},
                   {"largest_p90", size->p90}, {"backoff", backoffJson(size->backoff)}};
  }
  Json counts = Json::object();
  for (const kb::SceneTypeCount& t : p.sceneTypes()) {
    if (!scene_type.empty() && t.name != scene_type) continue;
    const kb::CountPrior cp = p.objectCounts(c, t.name);
    if (cp.backoff.level == 0 && cp.backoff.observations > 0) counts[t.name] = countJson(cp);
  }
  out["counts_per_scene"] = counts;
  // Position priors: samples about the most frequent reference categories (capped for the page);
  // without samples of its own, about its likeliest support parents, through the backoff.
  Json positions = Json::array();
  auto refs = p.relposReferences(c, 3);
  if (refs && refs->items.empty()) {
    for (const kb::WeightedItem& parent : parents.items) {
      if (parent.name != "floor" && parent.name != "wall" && parent.name != "ceiling" && refs->items.size() < 2)
        refs->items.push_back(parent);
    }
  }
  if (refs) {
    for (const kb::WeightedItem& ref : refs->items) {
      for (const char* relation : {"child_parent", "sibling"}) {
        auto a = p.relativePositions(c, ref.name, relation, scene_type);
        if (!a || a->samples.empty()) continue;
        Json samples = Json::array();
        const size_t stride = std::max<size_t>(1, a->samples.size() / 300);
        for (size_t i = 0; i < a->samples.size(); i += stride) {
          const kb::RelPos& s = a->samples[i];
          samples.push_back({s.x_m, s.y_m, s.theta_rad});
        }
        positions.push_back({{"reference", ref.name},
                             {"relation", relation},
                             {"count", a->samples.size()},
                             {"samples", samples},
                             {"obj_backoff", backoffJson(a->obj_backoff)},
                             {"ref_backoff", backoffJson(a->ref_backoff)}});
        break;
      }
    }
  }
  out["positions"] = positions;
  return jsonResponse(200, out);
}

}  // namespace generate::serve
