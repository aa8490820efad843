// kb: queries a knowledge base. Flags become a query, the kb library answers, this file
// prints a table (or JSON with --json). Exit codes: 0 answered; 1 the KB could not be read,
// is corrupted (`kb check` found problems) or the query failed; 2 bad flags (arguments that
// are not UTF-8 among them); 4 nothing found (an unknown model id).
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "dash_arguments.h"
#include "kb/default_paths.h"
#include "kb/knowledge_base.h"
#include "kb/priors.h"
#include "kb/utf8.h"

namespace {

using nlohmann::json;

// JSON output. Strings come from the KB; one written by an older kbuild may hold bytes that
// are not UTF-8, which are shown as U+FFFD rather than aborting the dump.
std::string dumped(const json& j) { return j.dump(2, ' ', false, json::error_handler_t::replace); }

// `kb check`: the full integrity check. 0 when sound, 1 with the problems listed.
int runCheck(const std::string& kb_path, bool as_json) {
  auto problems = kb::KnowledgeBase::checkFile(kb_path);
  if (!problems) {
    std::fprintf(stderr, "kb: %s\n", problems.error().message.c_str());
    return 1;
  }
  if (as_json) {
    std::cout << dumped({{"ok", problems->empty()}, {"problems", *problems}}) << "\n";
  } else if (problems->empty()) {
    std::printf("%s: ok\n", kb_path.c_str());
  } else {
    for (const std::string& p : *problems) std::printf("%s\n", p.c_str());
    std::fprintf(stderr, "kb: %s: %zu problems; rebuild it with `kbuild models` and `kbuild build`, "
                 "or restore a copy\n", kb_path.c_str(), problems->size());
  }
  return problems->empty() ? 0 : 1;
}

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
          {"named_category", m.named_category},
          {"fit", m.fit},
          {"fit_note", m.fit_note},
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
          {"source_triangle_count", m.source_triangle_count},
          {"repair",
           {{"vertices_welded", m.vertices_welded},
            {"faces_dropped", m.faces_dropped},
            {"faces_flipped", m.faces_flipped},
            {"nonmanifold_faces", m.nonmanifold_faces}}},
          {"collision_mesh_path", m.collision_mesh_path},
          {"collision_triangle_count", m.collision_triangle_count},
          {"content_hash", m.content_hash},
          {"surfaces", surfaces}};
}

void printModel(const kb::ModelRecord& m, const kb::KnowledgeBase& kb) {
  std::printf("%s  \"%s\"\n", m.id.c_str(), m.name.c_str());
  std::printf("  category     %s  (%s; found by %s)\n", m.category.c_str(),
              joined(kb.taxonomy().lineage(m.category), " > ").c_str(), m.category_how.c_str());
  if (!m.fit.empty()) {
    std::printf("  check        %s%s%s\n", m.fit.c_str(), m.fit_note.empty() ? "" : ": ", m.fit_note.c_str());
  }
  std::printf("  catalog      %s, %s\n", m.catalog_category.c_str(), m.source_path.c_str());
  std::printf("  tags         %s\n", joined(m.tags).c_str());
  std::printf("  creator      %s; licence: %s\n", m.creator.c_str(), m.license.c_str());
  std::printf("  size         %s (width x depth x height), elevation %.2f m\n",
              sizeText(m.size_m).c_str(), m.elevation_m);
  std::printf("  attachment   %s%s%s\n", kb::sideName(m.attachment), m.wall_piece ? ", wall piece" : "",
              m.door_or_window ? ", door or window" : "");
  std::printf("  colours      %s\n", joined(m.colours).c_str());
  std::printf("  materials    %s\n", joined(m.materials).c_str());
  std::printf(
      "  mesh         %s, %d triangles (%d before repair: %d faces dropped, %d flipped, "
      "%d non-manifold kept apart, %d vertices welded)\n",
      m.mesh_path.c_str(), m.triangle_count, m.source_triangle_count, m.faces_dropped,
      m.faces_flipped, m.nonmanifold_faces, m.vertices_welded);
  if (m.collision_mesh_path.empty()) {
    std::printf("  collision    the mesh itself, %d triangles\n", m.collision_triangle_count);
  } else {
    std::printf("  collision    %s, %d triangles (decimated)\n", m.collision_mesh_path.c_str(),
                m.collision_triangle_count);
  }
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

json backoffJson(const kb::Backoff& b) {
  return {{"requested", b.requested}, {"used", b.used}, {"level", b.level}, {"observations", b.observations}};
}

json answerJson(const kb::PriorAnswer& a) {
  json items = json::array();
  for (const auto& i : a.items) items.push_back({{"name", i.name}, {"probability", i.probability}, {"count", i.count}});
  return {{"items", items}, {"backoff", backoffJson(a.backoff)}};
}

std::string backoffText(const kb::Backoff& b) {
  char text[160];
  if (b.level == 0) {
    std::snprintf(text, sizeof text, "%d observations of %s", b.observations, b.used.c_str());
  } else {
    std::snprintf(text, sizeof text, "backed off %d level%s to %s: %d observations", b.level,
                  b.level > 1 ? "s" : "", b.used.c_str(), b.observations);
  }
  return text;
}

void printAnswer(const char* title, const kb::PriorAnswer& a, size_t limit = 8) {
  std::printf("%s (%s)\n", title, backoffText(a.backoff).c_str());
  if (a.items.empty()) std::printf("    none\n");
  for (size_t i = 0; i < a.items.size() && i < limit; ++i) {
    std::printf("    %-24s %5.3f  (%d)\n", a.items[i].name.c_str(), a.items[i].probability, a.items[i].count);
  }
}

json countJson(const kb::CountPrior& c) {
  json histogram = json::object();
  for (const auto& [n, count] : c.histogram) histogram[std::to_string(n)] = count;
  return {{"histogram", histogram}, {"mean", c.mean}, {"most_common", c.most_common}, {"backoff", backoffJson(c.backoff)}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"kb: queries a SceneSeer knowledge base (KB)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", kb::versionText("kb"), "Print the version, the data folder and the default KB");
  std::string kb_path = kb::defaultKbPath();
  bool as_json = false;
  app.add_option("--kb", kb_path, "KB file")->capture_default_str();
  app.add_flag("--json", as_json, "Print JSON for scripts");
  app.footer(kb::defaultKbHelp());

  std::string query, id;
  int limit = 10;
  CLI::App* models = app.add_subcommand("models", "Search models by keywords (\"red lamp\")");
  models->add_option("query", query, "Keywords")->required();
  models->add_option("--limit,-n", limit, "How many results")->capture_default_str();
  CLI::App* model = app.add_subcommand("model", "Everything known about one model");
  model->add_option("id", id, "Model id (from `kb models`)")->required();
  CLI::App* categories = app.add_subcommand("categories", "The taxonomy with model counts");
  std::string category, scene_type, obj, ref, relation = "";
  CLI::App* stats = app.add_subcommand("stats", "Prior statistics of one category");
  stats->add_option("category", category, "Category (or synonym)")->required();
  stats->add_option("--scene-type", scene_type, "Restrict to one scene type where that applies");
  CLI::App* support = app.add_subcommand("support", "P_support(parent | child) with backoff");
  support->add_option("child", category, "Child category")->required();
  support->add_option("--scene-type", scene_type, "Only scenes of this type");
  CLI::App* relpos = app.add_subcommand("relpos", "Relative-position samples of OBJ about REF");
  relpos->add_option("obj", obj, "Object category")->required();
  relpos->add_option("ref", ref, "Reference category")->required();
  relpos->add_option("--scene-type", scene_type, "Only scenes of this type");
  relpos->add_option("--relation", relation, "child_parent or sibling (default: both)");
  CLI::App* scene_types = app.add_subcommand("scene-types", "Scene types and how many scenes of each");
  CLI::App* check = app.add_subcommand("check", "Full integrity check of the KB file (exit 1 when corrupted)");
  for (CLI::App* sub : {models, model, categories, stats, support, relpos, scene_types, check}) {
    sub->add_option("--kb", kb_path, "KB file");
    sub->add_flag("--json", as_json, "Print JSON for scripts");
  }

  if (kb::Status s = kb::checkArgumentsUtf8(argc, argv); !s) {
    std::fprintf(stderr, "kb: %s\n", s.error().message.c_str());
    return 2;
  }
  sceneseer_cli::refuseDash(app, {});  // the KB is a file; words are not read from stdin
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  if (*check) return runCheck(kb_path, as_json);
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
      std::cout << dumped(out) << "\n";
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
    if (as_json) std::cout << dumped(modelJson(*m.value(), kb)) << "\n";
    else printModel(*m.value(), kb);
    return 0;
  }
  // Prior queries: resolve synonyms first, and say so when a word is not a category.
  auto resolve = [&](const std::string& word) {
    auto c = kb.taxonomy().resolve(word);
    if (!c) std::fprintf(stderr, "kb: note: '%s' is not a category of this KB; answering from the root\n", word.c_str());
    return c.value_or(word);
  };
  if (*stats || *support || *relpos || *scene_types) {
    auto loaded = kb.priors();
    if (!loaded) {
      std::fprintf(stderr, "kb: %s\n", loaded.error().message.c_str());
      return 1;
    }
    const kb::Priors& p = *loaded.value();
    if (p.empty()) {
      std::fprintf(stderr, "kb: %s holds no priors yet; mine some with `kbuild build`\n", kb_path.c_str());
      return 1;
    }
    if (*scene_types) {
      auto types = p.sceneTypes();
      if (as_json) {
        json out = json::array();
        for (const auto& t : types) out.push_back({{"name", t.name}, {"scenes", t.scenes}});
        std::cout << dumped(out) << "\n";
      } else {
        std::printf("%-20s %s\n", "scene type", "scenes");
        for (const auto& t : types) std::printf("%-20s %d\n", t.name.c_str(), t.scenes);
      }
      return 0;
    }
    if (*support) {
      std::string c = resolve(category);
      auto a = p.supportParents(c, scene_type);
      if (as_json) std::cout << dumped(answerJson(a)) << "\n";
      else printAnswer(("P_support(parent | " + c + ")").c_str(), a, 20);
      return 0;
    }
    if (*relpos) {
      std::string o = resolve(obj), r = resolve(ref);
      json out = json::object();
      for (const char* rel : {"child_parent", "sibling"}) {
        if (!relation.empty() && relation != rel) continue;
        auto a = p.relativePositions(o, r, rel, scene_type);
        if (!a) {
          std::fprintf(stderr, "kb: %s\n", a.error().message.c_str());
          return 1;
        }
        if (as_json) {
          json samples = json::array();
          for (const auto& x : a->samples) samples.push_back({x.x_m, x.y_m, x.z_m, x.theta_rad});
          out[rel] = {{"samples", samples}, {"bandwidth_m", a->bandwidth_m}, {"bandwidth_rad", a->bandwidth_rad},
                      {"obj_backoff", backoffJson(a->obj_backoff)}, {"ref_backoff", backoffJson(a->ref_backoff)}};
          continue;
        }
        std::printf("%s of %s about %s: %zu samples (obj: %s; ref: %s), bandwidth %.2f m, %.2f rad\n", rel,
                    o.c_str(), r.c_str(), a->samples.size(), backoffText(a->obj_backoff).c_str(),
                    backoffText(a->ref_backoff).c_str(), a->bandwidth_m, a->bandwidth_rad);
        for (size_t i = 0; i < a->samples.size() && i < 8; ++i) {
          const auto& x = a->samples[i];
          std::printf("    x %6.2f  y %6.2f  z %5.2f  theta %5.2f  (%s)\n", x.x_m, x.y_m, x.z_m, x.theta_rad, x.scene_type.c_str());
        }
        if (a->samples.size() > 8) std::printf("    ...\n");
      }
      if (as_json) std::cout << dumped(out) << "\n";
      return 0;
    }
    // stats
    std::string c = resolve(category);
    auto occurrence = p.occurrenceByType(c);
    auto parents = p.supportParents(c, scene_type);
    auto surfaces = p.supportSurfaces(c);
    auto sides = p.attachmentSides(c);
    auto size = p.size(c);
    auto refs = p.relposReferences(c);
    if (!refs) {
      std::fprintf(stderr, "kb: %s\n", refs.error().message.c_str());
      return 1;
    }
    int samples = 0;
    for (const auto& item : refs->items) samples += item.count;
    auto co = p.cooccurring(c, 8);
    std::vector<std::pair<std::string, kb::CountPrior>> counts;
    for (const auto& t : p.sceneTypes()) {
      if (!scene_type.empty() && t.name != scene_type) continue;
      auto cp = p.objectCounts(c, t.name);
      if (cp.backoff.level == 0 && cp.backoff.observations > 0) counts.push_back({t.name, cp});
    }
    std::vector<std::pair<std::string, kb::CountPrior>> child_counts;
    if (!parents.items.empty() && parents.items[0].name != "floor" && parents.items[0].name != "wall") {
      child_counts.push_back({parents.items[0].name, p.childCounts(parents.items[0].name, c)});
    }
    if (as_json) {
      json out = {{"category", c}, {"lineage", kb.taxonomy().lineage(c)},
                  {"occurrence", answerJson(occurrence)}, {"support_parents", answerJson(parents)},
                  {"support_surfaces", answerJson(surfaces)}, {"attachment", answerJson(sides)},
                  {"relpos_samples", samples}, {"relpos_references", answerJson(refs.value())},
                  {"cooccurring", answerJson(co)}};
      if (size) {
        out["size"] = {{"n", size->n}, {"source", size->source}, {"width_m", size->width_m}, {"depth_m", size->depth_m},
                       {"height_m", size->height_m}, {"largest_p10", size->p10}, {"largest_p50", size->p50},
                       {"largest_p90", size->p90}, {"backoff", backoffJson(size->backoff)}};
      }
      json cj = json::object();
      for (const auto& [t, cp] : counts) cj[t] = countJson(cp);
      out["counts_per_scene"] = cj;
      json pj = json::object();
      for (const auto& [parent, cp] : child_counts) pj[parent] = countJson(cp);
      out["counts_per_parent"] = pj;
      std::cout << dumped(out) << "\n";
      return 0;
    }
    std::printf("%s  (%s)\n", c.c_str(), joined(kb.taxonomy().lineage(c), " > ").c_str());
    std::printf("  occurrence P_occ(%s | scene type):\n", c.c_str());
    if (occurrence.items.empty()) std::printf("    none observed\n");
    for (const auto& i : occurrence.items) std::printf("    %-24s %5.3f  (%d instances)\n", i.name.c_str(), i.probability, i.count);
    printAnswer("  support parents", parents);
    printAnswer("  support surfaces", surfaces);
    printAnswer("  attachment sides", sides);
    if (size) {
      std::printf("  size (%s, %s): mean %.2f x %.2f x %.2f m; largest extent p10 %.2f, p50 %.2f, p90 %.2f m\n",
                  size->source.c_str(), backoffText(size->backoff).c_str(), size->width_m, size->depth_m,
                  size->height_m, size->p10, size->p50, size->p90);
    } else {
      std::printf("  size: no observations\n");
    }
    for (const auto& [t, cp] : counts) {
      std::printf("  count per %s scene holding any: mean %.2f, most often %d\n", t.c_str(), cp.mean, cp.most_common);
    }
    for (const auto& [parent, cp] : child_counts) {
      std::printf("  count per %s (%s): mean %.2f, most often %d\n", parent.c_str(), backoffText(cp.backoff).c_str(),
                  cp.mean, cp.most_common);
    }
    std::printf("  relative-position samples: %d; top references:", samples);
    for (const auto& item : refs->items) std::printf(" %s (%d)", item.name.c_str(), item.count);
    std::printf("\n  occurs with:");
    for (const auto& item : co.items) std::printf(" %s (%d)", item.name.c_str(), item.count);
    std::printf("\n");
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
      std::cout << dumped(out) << "\n";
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
