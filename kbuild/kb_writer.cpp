// The atomic KB writer: temporary file, one transaction, rename.
#include "kbuild/kb_writer.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <unordered_set>

#include "kb/default_paths.h"
#include "kb/schema.h"
#include "kb/sqlite_db.h"
#include "kb/json_lists.h"

namespace kbuild {

namespace fs = std::filesystem;

namespace {

std::string utcNow() {
  std::time_t now = std::time(nullptr);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return text;
}

// Temporaries are "<kb>.tmp-<pid>"; remove those whose process is gone.
void removeStaleTemporaries(const fs::path& target) {
  std::error_code ec;
  const std::string prefix = target.filename().string() + ".tmp-";
  for (const auto& entry : fs::directory_iterator(target.parent_path(), ec)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    pid_t pid = static_cast<pid_t>(std::atol(name.c_str() + prefix.size()));
    if (pid > 0 && pid != getpid() && kill(pid, 0) == 0) continue;  // still running
    fs::remove(entry.path(), ec);
  }
}

kb::Status validate(const KbContents& c) {
  if (!c.taxonomy) return kb::fail("internal: KB contents without a taxonomy");
  std::unordered_set<std::string> ids;
  for (const kb::ModelRecord& m : c.models) {
    if (!ids.insert(m.id).second) return kb::fail("model id '" + m.id + "' appears twice");
    if (!c.taxonomy->contains(m.category)) {
      return kb::fail("model '" + m.id + "' has category '" + m.category +
                      "', which is not in the taxonomy");
    }
  }
  return kb::ok();
}

kb::Status writeTaxonomy(kb::Database& db, const kb::Taxonomy& taxonomy) {
  auto cat = db.prepare(
      "INSERT INTO categories(name, parent, wordnet, origin, depth) VALUES (?, ?, ?, ?, ?)");
  if (!cat) return cat.error();
  auto syn = db.prepare("INSERT OR IGNORE INTO category_synonyms(synonym, category) VALUES (?, ?)");
  if (!syn) return syn.error();
  for (const kb::CategoryInfo* info : taxonomy.topologicalOrder()) {
    cat->bind(1, info->name);
    if (info->parent.empty()) cat->bindNull(2); else cat->bind(2, info->parent);
    cat->bind(3, info->wordnet).bind(4, info->origin.empty() ? "curated" : info->origin);
    cat->bind(5, static_cast<int64_t>(taxonomy.lineage(info->name).size()) - 1);
    if (kb::Status s = cat->run(); !s) return s;
    for (const std::string& synonym : info->synonyms) {
      syn->bind(1, synonym).bind(2, info->name);
      if (kb::Status s = syn->run(); !s) return s;
    }
  }
  return kb::ok();
}

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& w : words) text += (text.empty() ? "" : " ") + w;
  return text;
}

kb::Status writeModels(kb::Database& db, const KbContents& c) {
  auto model = db.prepare(
      "INSERT INTO models(id, name, category, category_how, catalog_category, tags, creator, "
      "license, source, source_path, content_hash, width_m, depth_m, height_m, elevation_m, "
      "door_or_window, wall_piece, attachment, colours, materials, mesh_path, bbox_min_x, "
      "bbox_min_y, bbox_min_z, bbox_max_x, bbox_max_y, bbox_max_z, triangle_count) VALUES "
      "(?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!model) return model.error();
  auto surface = db.prepare(
      "INSERT INTO model_surfaces(model_id, surface_order, height_m, area_m2, clearance_m, "
      "interior, polygon) VALUES (?, ?, ?, ?, ?, ?, ?)");
  if (!surface) return surface.error();
  auto search = db.prepare(
      "INSERT INTO model_search(id, name, category, lineage, tags, colours, materials) "
      "VALUES (?, ?, ?, ?, ?, ?, ?)");
  if (!search) return search.error();

  for (const kb::ModelRecord& m : c.models) {
    int i = 1;
    model->bind(i++, m.id).bind(i++, m.name).bind(i++, m.category);
    model->bind(i++, m.category_how.empty() ? "curated" : m.category_how);
    model->bind(i++, m.catalog_category).bind(i++, kb::wordsToJson(m.tags));
    model->bind(i++, m.creator).bind(i++, m.license);
    model->bind(i++, std::string(kb::modelSourceName(m.source))).bind(i++, m.source_path);
    model->bind(i++, m.content_hash);
    model->bind(i++, m.size_m.x).bind(i++, m.size_m.y).bind(i++, m.size_m.z);
    model->bind(i++, m.elevation_m);
    model->bind(i++, m.door_or_window ? 1 : 0).bind(i++, m.wall_piece ? 1 : 0);
    model->bind(i++, std::string(kb::sideName(m.attachment)));
    model->bind(i++, kb::wordsToJson(m.colours)).bind(i++, kb::wordsToJson(m.materials));
    model->bind(i++, m.mesh_path);
    model->bind(i++, m.bbox.min.x).bind(i++, m.bbox.min.y).bind(i++, m.bbox.min.z);
    model->bind(i++, m.bbox.max.x).bind(i++, m.bbox.max.y).bind(i++, m.bbox.max.z);
    model->bind(i++, m.triangle_count);
    if (kb::Status s = model->run(); !s) return s;

    for (const kb::SupportSurface& sf : m.surfaces) {
      surface->bind(1, m.id).bind(2, sf.order).bind(3, sf.height_m).bind(4, sf.area_m2);
      surface->bindOptional(5, std::isfinite(sf.clearance_m) ? std::optional<double>(sf.clearance_m)
                                                             : std::nullopt);
      surface->bind(6, sf.interior ? 1 : 0).bind(7, kb::polygonToJson(sf.polygon));
      if (kb::Status s = surface->run(); !s) return s;
    }

    search->bind(1, m.id).bind(2, m.name).bind(3, m.category);
    search->bind(4, joined(c.taxonomy->lineage(m.category))).bind(5, joined(m.tags));
    search->bind(6, joined(m.colours)).bind(7, joined(m.materials));
    if (kb::Status s = search->run(); !s) return s;
  }
  return kb::ok();
}

kb::Status writeProvenance(kb::Database& db, const KbContents& c) {
  auto meta = db.prepare("INSERT OR REPLACE INTO meta(key, value) VALUES (?, ?)");
  if (!meta) return meta.error();
  std::vector<std::pair<std::string, std::string>> rows = {
      {"project_version", kb::projectVersion()},
      {"schema_version", std::to_string(kb::kSchemaVersion)},
      {"built_at", utcNow()}};
  rows.insert(rows.end(), c.meta.begin(), c.meta.end());
  for (const auto& [key, value] : rows) {
    meta->bind(1, key).bind(2, value);
    if (kb::Status s = meta->run(); !s) return s;
  }
  auto input = db.prepare(
      "INSERT OR REPLACE INTO inputs(path, kind, content_hash, models, skipped) VALUES (?, ?, ?, ?, ?)");
  if (!input) return input.error();
  for (const InputRecord& r : c.inputs) {
    input->bind(1, r.path).bind(2, r.kind).bind(3, r.content_hash).bind(4, r.models).bind(5, r.skipped);
    if (kb::Status s = input->run(); !s) return s;
  }
  auto issue = db.prepare(
      "INSERT INTO import_issues(file, entry, line, message, skipped) VALUES (?, ?, ?, ?, ?)");
  if (!issue) return issue.error();
  for (const ImportIssue& r : c.issues) {
    issue->bind(1, r.file).bind(2, r.entry).bind(3, r.line).bind(4, r.message).bind(5, r.skipped ? 1 : 0);
    if (kb::Status s = issue->run(); !s) return s;
  }
  return kb::ok();
}

kb::Status writeAll(const std::string& path, const KbContents& contents) {
  auto db = kb::Database::open(path, kb::Database::Mode::Create);
  if (!db) return db.error();
  kb::Database& d = **db;
  if (kb::Status s = d.exec("PRAGMA journal_mode = OFF; PRAGMA synchronous = OFF;"); !s) return s;
  if (kb::Status s = d.exec(kb::schemaSql()); !s) return s;
  if (kb::Status s = d.exec("BEGIN"); !s) return s;
  if (kb::Status s = writeTaxonomy(d, *contents.taxonomy); !s) return s;
  if (kb::Status s = writeModels(d, contents); !s) return s;
  if (kb::Status s = writeProvenance(d, contents); !s) return s;
  return d.exec("COMMIT");
}

}  // namespace

kb::Status writeKb(const std::string& kb_path, const KbContents& contents) {
  if (kb::Status s = validate(contents); !s) return kb::fail(kb_path + ": not written: " + s.error().message);
  const fs::path target = fs::absolute(kb_path);
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  if (ec) return kb::fail(target.parent_path().string() + ": cannot create folder: " + ec.message());
  removeStaleTemporaries(target);

  const fs::path temporary = target.string() + ".tmp-" + std::to_string(getpid());
  fs::remove(temporary, ec);
  kb::Status written = writeAll(temporary.string(), contents);
  if (!written) {
    fs::remove(temporary, ec);
    return kb::fail(kb_path + ": not written: " + written.error().message);
  }
  // The data reached the file when the connection closed; make it durable before the rename.
  if (FILE* f = std::fopen(temporary.c_str(), "rb")) {
    fsync(fileno(f));
    std::fclose(f);
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    fs::remove(temporary, ec);
    return kb::fail(kb_path + ": cannot replace the KB: " + ec.message());
  }
  return kb::ok();
}

}  // namespace kbuild
