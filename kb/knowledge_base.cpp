// KnowledgeBase: opening, the schema check, the taxonomy, and model records read from SQLite.
#include "kb/knowledge_base.h"

#include <cstdint>
#include <filesystem>
#include <limits>

#include "kb/json_lists.h"
#include "kb/priors.h"
#include "kb/schema.h"
#include "kb/sqlite_db.h"

namespace kb {

namespace {
constexpr const char* kModelColumns =
    "id, name, category, category_how, catalog_category, tags, creator, license, source, "
    "source_path, content_hash, width_m, depth_m, height_m, elevation_m, door_or_window, "
    "wall_piece, attachment, colours, materials, mesh_path, bbox_min_x, bbox_min_y, bbox_min_z, "
    "bbox_max_x, bbox_max_y, bbox_max_z, triangle_count, named_category, fit, fit_note, "
    "source_triangle_count, vertices_welded, faces_dropped, faces_flipped, nonmanifold_faces, "
    "collision_mesh_path, collision_triangle_count";

ModelSource sourceFromName(const std::string& name) {
  if (name == "folder") return ModelSource::Folder;
  if (name == "procedural") return ModelSource::Procedural;
  return ModelSource::Sh3fCatalog;
}

ModelRecord modelFromRow(const Statement& s) {
  ModelRecord m;
  int c = 0;
  m.id = s.text(c++);
  m.name = s.text(c++);
  m.category = s.text(c++);
  m.category_how = s.text(c++);
  m.catalog_category = s.text(c++);
  m.tags = wordsFromJson(s.text(c++));
  m.creator = s.text(c++);
  m.license = s.text(c++);
  m.source = sourceFromName(s.text(c++));
  m.source_path = s.text(c++);
  m.content_hash = s.text(c++);
  m.size_m.x = s.real(c++);
  m.size_m.y = s.real(c++);
  m.size_m.z = s.real(c++);
  m.elevation_m = s.real(c++);
  m.door_or_window = s.integer(c++) != 0;
  m.wall_piece = s.integer(c++) != 0;
  m.attachment = sideFromName(s.text(c++)).value_or(Side::Bottom);
  m.colours = wordsFromJson(s.text(c++));
  m.materials = wordsFromJson(s.text(c++));
  m.mesh_path = s.text(c++);
  m.bbox.min.x = s.real(c++);
  m.bbox.min.y = s.real(c++);
  m.bbox.min.z = s.real(c++);
  m.bbox.max.x = s.real(c++);
  m.bbox.max.y = s.real(c++);
  m.bbox.max.z = s.real(c++);
  m.triangle_count = static_cast<int>(s.integer(c++));
  m.named_category = s.text(c++);
  m.fit = s.text(c++);
  m.fit_note = s.text(c++);
  m.source_triangle_count = static_cast<int>(s.integer(c++));
  m.vertices_welded = static_cast<int>(s.integer(c++));
  m.faces_dropped = static_cast<int>(s.integer(c++));
  m.faces_flipped = static_cast<int>(s.integer(c++));
  m.nonmanifold_faces = static_cast<int>(s.integer(c++));
  m.collision_mesh_path = s.text(c++);
  m.collision_triangle_count = static_cast<int>(s.integer(c++));
  return m;
}
// The rows of a PRAGMA or query whose first column is text, at most `limit` of them.
Result<std::vector<std::string>> textRows(Database& db, const std::string& sql, size_t limit) {
  auto stmt = db.prepare(sql);
  if (!stmt) return stmt.error();
  std::vector<std::string> rows;
  for (auto row = stmt->step(); rows.size() < limit; row = stmt->step()) {
    if (!row) return row.error();
    if (!row.value()) break;
    rows.push_back(stmt->text(0));
  }
  return rows;
}

// SQLite's quick_check: b-tree structure, page and record formats (not index contents).
Status quickCheck(Database& db, const std::string& path) {
  auto rows = textRows(db, "PRAGMA quick_check(5)", 5);
  std::string problems;
  if (!rows) {
    problems = rows.error().message;
  } else if (rows->size() != 1 || rows->front() != "ok") {
    for (const std::string& r : *rows) problems += (problems.empty() ? "" : "; ") + r;
  }
  if (problems.empty()) return ok();
  return fail(path + ": the KB file is corrupted (SQLite: " + problems +
              "); rebuild it with `kbuild models --kb " + path + "` and `kbuild build --kb " + path +
              "`, or restore a copy (`kb check` lists every problem)");
}

// The KB's own rules, as queries that return one problem a row.
constexpr const char* kRuleQueries[] = {
    "SELECT 'model ' || id || ': category ''' || category || ''' is not in the taxonomy' FROM models "
    "WHERE category NOT IN (SELECT name FROM categories)",
    "SELECT 'surface ' || surface_order || ' of model ' || model_id || ': no such model' FROM model_surfaces "
    "WHERE model_id NOT IN (SELECT id FROM models)",
    "SELECT 'search row ' || id || ': no such model' FROM model_search WHERE id NOT IN (SELECT id FROM models)",
    "SELECT 'model ' || id || ': not in the search index' FROM models WHERE id NOT IN (SELECT id FROM model_search)",
};

}  // namespace

KnowledgeBase::KnowledgeBase(std::string path, std::unique_ptr<Database> db)
    : path_(std::move(path)), db_(std::move(db)) {}

KnowledgeBase::~KnowledgeBase() = default;

Result<std::unique_ptr<KnowledgeBase>> KnowledgeBase::open(const std::string& path) {
  auto db = Database::open(path, Database::Mode::ReadOnly);
  if (!db) return db.error();
  auto version = (*db)->userVersion();
  if (!version) return fail(path + ": not a readable KB: " + version.error().message);
  if (version.value() != kSchemaVersion) {
    return fail(path + ": KB schema version " + std::to_string(version.value()) +
                " but this program reads version " + std::to_string(kSchemaVersion) +
                "; rebuild the KB with `kbuild models --kb " + path + "`");
  }
  if (Status s = quickCheck(**db, path); !s) return s.error();
  std::unique_ptr<KnowledgeBase> kb(new KnowledgeBase(path, std::move(db).value()));
  if (Status s = kb->loadTaxonomy(); !s) return s.error();
  return kb;
}

std::string KnowledgeBase::folder() const {
  return std::filesystem::absolute(path_).parent_path().string();
}

Status KnowledgeBase::loadTaxonomy() {
  // Rows come ordered by depth so that every parent is added before its children.
  auto stmt = db_->prepare("SELECT name, parent, wordnet, origin FROM categories ORDER BY depth, name");
  if (!stmt) return stmt.error();
  std::unordered_map<std::string, std::vector<std::string>> synonyms;
  {
    auto syn = db_->prepare("SELECT synonym, category FROM category_synonyms ORDER BY synonym");
    if (!syn) return syn.error();
    for (auto row = syn->step(); ; row = syn->step()) {
      if (!row) return row.error();
      if (!row.value()) break;
      synonyms[syn->text(1)].push_back(syn->text(0));
    }
  }
  for (auto row = stmt->step(); ; row = stmt->step()) {
    if (!row) return row.error();
    if (!row.value()) break;
    CategoryInfo info{stmt->text(0), stmt->text(1), synonyms[stmt->text(0)], stmt->text(2),
                      stmt->text(3)};
    if (Status s = taxonomy_.add(std::move(info)); !s) {
      return fail(path_ + ": broken taxonomy: " + s.error().message);
    }
  }
  return ok();
}

std::string KnowledgeBase::meta(const std::string& key) const {
  auto stmt = db_->prepare("SELECT value FROM meta WHERE key = ?");
  if (!stmt) return {};
  stmt->bind(1, key);
  auto row = stmt->step();
  return (row && row.value()) ? stmt->text(0) : std::string();
}

Result<ModelRecord> KnowledgeBase::readModel(const std::string& id) const {
  auto stmt = db_->prepare(std::string("SELECT ") + kModelColumns + " FROM models WHERE id = ?");
  if (!stmt) return stmt.error();
  stmt->bind(1, id);
  auto row = stmt->step();
  if (!row) return row.error();
  if (!row.value()) return fail("no model with id '" + id + "'");
  ModelRecord m = modelFromRow(*stmt);

  auto surf = db_->prepare(
      "SELECT surface_order, height_m, area_m2, clearance_m, interior, polygon "
      "FROM model_surfaces WHERE model_id = ? ORDER BY surface_order");
  if (!surf) return surf.error();
  surf->bind(1, id);
  for (auto srow = surf->step(); ; srow = surf->step()) {
    if (!srow) return srow.error();
    if (!srow.value()) break;
    SupportSurface s;
    s.order = static_cast<int>(surf->integer(0));
    s.height_m = surf->real(1);
    s.area_m2 = surf->real(2);
    s.clearance_m = surf->isNull(3) ? std::numeric_limits<double>::infinity() : surf->real(3);
    s.interior = surf->integer(4) != 0;
    s.polygon = polygonFromJson(surf->text(5));
    m.surfaces.push_back(std::move(s));
  }
  return m;
}

Result<std::shared_ptr<const ModelSnapshot>> KnowledgeBase::snapshot() const {
  std::lock_guard<std::mutex> lock(snapshot_mutex_);
  if (snapshot_) return snapshot_;
  auto stmt = db_->prepare("SELECT id FROM models ORDER BY id");
  if (!stmt) return stmt.error();
  auto built = std::make_shared<ModelSnapshot>();
  for (auto row = stmt->step(); ; row = stmt->step()) {
    if (!row) return row.error();
    if (!row.value()) break;
    auto m = readModel(stmt->text(0));
    if (!m) return m.error();
    built->by_id.emplace(m->id, built->records.size());
    built->records.push_back(std::move(m).value());
  }
  snapshot_ = std::move(built);
  return snapshot_;
}

Result<std::optional<ModelRecord>> KnowledgeBase::model(const std::string& id) const {
  auto all = snapshot();
  if (!all) return all.error();
  const auto it = (*all)->by_id.find(id);
  if (it == (*all)->by_id.end()) return std::optional<ModelRecord>();
  return std::optional<ModelRecord>((*all)->records[it->second]);
}

Result<std::vector<ModelRecord>> KnowledgeBase::models() const {
  auto all = snapshot();
  if (!all) return all.error();
  return (*all)->records;
}

Result<std::vector<ModelRecord>> KnowledgeBase::modelsOfCategory(const std::string& category) const {
  auto all = snapshot();
  if (!all) return all.error();
  std::vector<ModelRecord> out;
  for (const ModelRecord& m : (*all)->records) {
    if (!m.keptOut() && taxonomy_.isA(m.category, category)) out.push_back(m);
  }
  return out;
}

Result<int> KnowledgeBase::modelCount() const {
  auto stmt = db_->prepare("SELECT COUNT(*) FROM models");
  if (!stmt) return stmt.error();
  auto row = stmt->step();
  if (!row) return row.error();
  return row.value() ? static_cast<int>(stmt->integer(0)) : 0;
}

Result<std::vector<std::string>> KnowledgeBase::checkFile(const std::string& path) {
  std::vector<std::string> problems;
  {
    auto db = Database::open(path, Database::Mode::ReadOnly);
    if (!db) return db.error();
    auto integrity = textRows(**db, "PRAGMA integrity_check(100)", 100);
    if (!integrity) return std::vector<std::string>{"SQLite: " + integrity.error().message};
    if (!(integrity->size() == 1 && integrity->front() == "ok")) {
      for (const std::string& r : *integrity) problems.push_back("SQLite: " + r);
      return problems;  // the rules would read broken pages
    }
  }
  auto kb = open(path);
  if (!kb) return kb.error();
  return (*kb)->checkRules();
}

Result<std::vector<std::string>> KnowledgeBase::checkRules() const {
  constexpr size_t kLimit = 100;
  std::vector<std::string> problems;
  for (const char* sql : kRuleQueries) {
    auto rows = textRows(*db_, sql, kLimit);
    if (!rows) return rows.error();
    problems.insert(problems.end(), rows->begin(), rows->end());
  }
  auto meshes = textRows(
      *db_,
      "SELECT id || char(9) || mesh_path FROM models WHERE mesh_path != '' UNION ALL "
      "SELECT id || char(9) || collision_mesh_path FROM models WHERE collision_mesh_path != ''",
      SIZE_MAX);
  if (!meshes) return meshes.error();
  const std::filesystem::path here = folder();
  for (const std::string& row : *meshes) {
    const size_t tab = row.find('\t');
    const std::filesystem::path mesh = row.substr(tab + 1);
    std::error_code ec;
    if (!std::filesystem::exists(mesh.is_absolute() ? mesh : here / mesh, ec) && problems.size() < kLimit) {
      problems.push_back("model " + row.substr(0, tab) + ": mesh file " + mesh.string() +
                         " is missing (the model store beside the KB; rerun `kbuild models`)");
    }
  }
  return problems;
}

Result<std::vector<CategoryCount>> KnowledgeBase::categoryCounts() const {
  auto stmt = db_->prepare("SELECT category, COUNT(*) FROM models WHERE fit != 'kept out' GROUP BY category");
  if (!stmt) return stmt.error();
  std::unordered_map<std::string, int> direct;
  for (auto row = stmt->step(); ; row = stmt->step()) {
    if (!row) return row.error();
    if (!row.value()) break;
    direct[stmt->text(0)] = static_cast<int>(stmt->integer(1));
  }
  std::unordered_map<std::string, int> total;
  for (const auto& [category, n] : direct) {
    for (const std::string& up : taxonomy_.lineage(category)) total[up] += n;
  }
  std::vector<CategoryCount> out;
  for (const CategoryInfo* info : taxonomy_.topologicalOrder()) {
    CategoryCount c;
    c.name = info->name;
    c.parent = info->parent;
    c.depth = static_cast<int>(taxonomy_.lineage(info->name).size()) - 1;
    c.direct_models = direct.count(info->name) ? direct[info->name] : 0;
    c.total_models = total.count(info->name) ? total[info->name] : 0;
    out.push_back(std::move(c));
  }
  return out;
}

Result<std::vector<RecordedIssue>> KnowledgeBase::importIssues() const {
  auto stmt = db_->prepare(
      "SELECT file, entry, line, message, skipped, stage FROM import_issues ORDER BY rowid");
  if (!stmt) return stmt.error();
  std::vector<RecordedIssue> out;
  for (auto row = stmt->step(); ; row = stmt->step()) {
    if (!row) return row.error();
    if (!row.value()) break;
    out.push_back({stmt->text(0), stmt->text(1), stmt->text(3),
                   static_cast<int>(stmt->integer(2)), stmt->integer(4) != 0});
  }
  return out;
}

Result<const Priors*> KnowledgeBase::priors(int k) const {
  if (!priors_) {
    auto loaded = Priors::load(*db_, taxonomy_, k);
    if (!loaded) return loaded.error();
    priors_ = std::move(loaded).value();
  }
  return static_cast<const Priors*>(priors_.get());
}

}  // namespace kb
