// kb: queries a knowledge base. Flags become a query, the kb library answers, this file
// prints a table (or JSON with --json). Exit codes: 0 answered; 1 the KB could not be read or
// the query failed; 2 bad flags; 4 nothing found (an unknown model id).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "kb/default_paths.h"
#include "kb/knowledge_base.h"

namespace {

using nlohmann::json;

std::string joined(const std::vector<std::string>& words, const char* separator = ", ") {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : separator) + w;
  return text;
}

std::string sizeText(const kb::Vec3& s) {
  char text[64];
  std::snprintf(text, sizeof text, "%.2f x %.2f x %.2f m", s.x, s.y, s.z);
  return text;
}

json surfaceJson(const kb::SupportSurface& s) {
  json polygon = json::array();
  for (const kb::Vec2& p : s.polygon) polygon.push_back({p.x, p.y});
  return {{"order", s.order},
          {"height_m", s.height_m},
          {"area_m2", s.area_m2},
          {"clearance_m", std::isfinite(s.clearance_m) ? json(s.clearance_m) : json(nullptr)},
          {"interior", s.interior},
          {"polygon", polygon}};
}

json modelJson(const kb::ModelRecord& m, const kb::KnowledgeBase& kb) {
  json surfaces = json::array();
  for (const auto& s : m.surfaces) surfaces.push_back(surfaceJson(s));
  return {{"id", m.id},
          {"name", m.name},
          {"category", m.category},
          {"lineage", kb.taxonomy().lineage(m.category)},
          {"category_how", m.category_how},
          {"catalog_category", m.catalog_category},
          {"tags", m.tags},
          {"creator", m.creator},
          {"license", m.license},
          {"source", kb::modelSourceName(m.source)},
          {"source_path", m.source_path},
          {"size_m", {m.size_m.x, m.size_m.y, m.size_m.z}},
          {"elevation_m", m.elevation_m},
          {"door_or_window", m.door_or_window},
          {"wall_piece", m.wall_piece},
          {"attachment", kb::sideName(m.attachment)},
          {"colours", m.colours},
          {"materials", m.materials},
          {"mesh_path", m.mesh_path},
          {"bbox_min", {m.bbox.min.x, m.bbox.min.y, m.bbox.min.z}},
          {"bbox_max", {m.bbox.max.x, m.bbox.max.y, m.bbox.max.z}},
          {"triangle_count", m.triangle_count},
          {"content_hash", m.content_hash},
          {"surfaces", surfaces}};
}

void printModel(const kb::ModelRecord& m, const kb::KnowledgeBase& kb) {
  std::printf("%s  \"%s\"\n", m.id.c_str(), m.name.c_str());
  std::printf("  category     %s  (%s; found by %s)\n", m.category.c_str(),
              joined(kb.taxonomy().lineage(m.category), " > ").c_str(), m.category_how.c_str());
  std::printf("  catalog      %s, %s\n", m.catalog_category.c_str(), m.source_path.c_str());
  std::printf("  tags         %s\n", joined(m.tags).c_str());
  std::printf("  creator      %s; licence: %s\n", m.creator.c_str(), m.license.c_str());
  std::printf("  size         %s (width x depth x height), elevation %.2f m\n",
              sizeText(m.size_m).c_str(), m.elevation_m);
  std::printf("  attachment   %s%s%s\n", kb::sideName(m.attachment), m.wall_piece ? ", wall piece" : "",
              m.door_or_window ? ", door or window" : "");
  std::printf("  colours      %s\n", joined(m.colours).c_str());
  std::printf("  materials    %s\n", joined(m.materials).c_str());
  std::printf("  mesh         %s, %d triangles\n", m.mesh_path.c_str(), m.triangle_count);
  std::printf("  surfaces     %zu (bottom to top)\n", m.surfaces.size());
  for (const auto& s : m.surfaces) {
    double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
    for (const auto& p : s.polygon) {
      min_x = std::min(min_x, p.x); max_x = std::max(max_x, p.x);
      min_y = std::min(min_y, p.y); max_y = std::max(max_y, p.y);
    }
    char clearance[32];
    if (std::isfinite(s.clearance_m)) std::snprintf(clearance, sizeof clearance, "%.2f m", s.clearance_m);
    else std::snprintf(clearance, sizeof clearance, "open");
    std::printf("    #%d  height %.2f m  area %.3f m2  clearance %-7s %s  extent x [%.2f, %.2f] y [%.2f, %.2f], %zu-gon\n",
                s.order, s.height_m, s.area_m2, clearance, s.interior ? "interior" : "exterior",
                min_x, max_x, min_y, max_y, s.polygon.size());
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"kb: queries a SceneSeer knowledge base (KB)"};
  app.require_subcommand(1);
  std::string kb_path = kb::defaultKbPath();
  bool as_json = false;
  app.add_option("--kb", kb_path, "KB file")->capture_default_str();
  app.add_flag("--json", as_json, "Print JSON for scripts");
  app.footer("Default KB: " + kb::defaultKbPath() + " (override with --kb or $SCENESEER_KB)");

  std::string query, id;
  int limit = 10;
  CLI::App* models = app.add_subcommand("models", "Search models by keywords (\"red lamp\")");
  models->add_option("query", query, "Keywords")->required();
  models->add_option("--limit,-n", limit, "How many results")->capture_default_str();
  CLI::App* model = app.add_subcommand("model", "Everything known about one model");
  model->add_option("id", id, "Model id (from `kb models`)")->required();
  CLI::App* categories = app.add_subcommand("categories", "The taxonomy with model counts");
  for (CLI::App* sub : {models, model, categories}) {
    sub->add_option("--kb", kb_path, "KB file");
    sub->add_flag("--json", as_json, "Print JSON for scripts");
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  auto opened = kb::KnowledgeBase::open(kb_path);
  if (!opened) {
    std::fprintf(stderr, "kb: %s\n", opened.error().message.c_str());
    return 1;
  }
  const kb::KnowledgeBase& kb = **opened;

  if (*models) {
    auto hits = kb.searchModels(query, limit);
    if (!hits) {
      std::fprintf(stderr, "kb: %s\n", hits.error().message.c_str());
      return 1;
    }
    if (as_json) {
      json out = json::array();
      for (const auto& h : hits.value()) {
        json j = modelJson(h.model, kb);
        j["score"] = h.score;
        out.push_back(j);
      }
      std::cout << out.dump(2) << "\n";
      return 0;
    }
    if (hits->empty()) std::printf("no model matches \"%s\"\n", query.c_str());
    std::printf("%-6s %-34s %-26s %-18s %-18s %s\n", "score", "id", "name", "category", "colours", "size (m)");
    for (const auto& h : hits.value()) {
      const auto& m = h.model;
      std::printf("%6.2f %-34s %-26s %-18s %-18s %s\n", h.score, m.id.substr(0, 34).c_str(),
                  m.name.substr(0, 26).c_str(), m.category.substr(0, 18).c_str(),
                  joined(m.colours, ",").substr(0, 18).c_str(), sizeText(m.size_m).c_str());
    }
    return 0;
  }
  if (*model) {
    auto m = kb.model(id);
    if (!m) {
      std::fprintf(stderr, "kb: %s\n", m.error().message.c_str());
      return 1;
    }
    if (!m.value()) {
      std::fprintf(stderr, "kb: no model with id '%s' in %s (find ids with `kb models WORDS`)\n",
                   id.c_str(), kb_path.c_str());
      return 4;
    }
    if (as_json) std::cout << modelJson(*m.value(), kb).dump(2) << "\n";
    else printModel(*m.value(), kb);
    return 0;
  }
  if (*categories) {
    auto counts = kb.categoryCounts();
    if (!counts) {
      std::fprintf(stderr, "kb: %s\n", counts.error().message.c_str());
      return 1;
    }
    if (as_json) {
      json out = json::array();
      for (const auto& c : counts.value()) {
        const kb::CategoryInfo* info = kb.taxonomy().find(c.name);
        out.push_back({{"name", c.name}, {"parent", c.parent}, {"depth", c.depth},
                       {"models", c.direct_models}, {"models_below", c.total_models},
                       {"synonyms", info ? info->synonyms : std::vector<std::string>()},
                       {"origin", info ? info->origin : ""}});
      }
      std::cout << out.dump(2) << "\n";
      return 0;
    }
    // Depth-first order so that the indentation reads as a tree.
    const kb::Taxonomy& t = kb.taxonomy();
    std::unordered_map<std::string, const kb::CategoryCount*> by_name;
    for (const auto& c : counts.value()) by_name[c.name] = &c;
    std::vector<std::string> stack{kb::Taxonomy::kRoot};
    std::printf("%-44s %8s %8s\n", "category", "models", "below");
    while (!stack.empty()) {
      std::string name = stack.back();
      stack.pop_back();
      const kb::CategoryCount* c = by_name[name];
      if (!c) continue;
      std::string label = std::string(2 * c->depth, ' ') + name;
      const kb::CategoryInfo* info = t.find(name);
      if (info && info->origin == "wordnet") label += " (wordnet)";
      std::printf("%-44s %8d %8d\n", label.c_str(), c->direct_models, c->total_models);
      auto kids = t.children(name);
      for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.push_back(*it);
    }
    return 0;
  }
  return 2;
}
