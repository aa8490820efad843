// The atomic KB writer: temporary file, one transaction, rename.
#include "kbuild/kb_writer.h"

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <filesystem>
#include <map>
#include <unordered_set>

#include "kb/default_paths.h"
#include "kb/schema.h"
#include "kb/sqlite_db.h"
#include "kb/json_lists.h"
#include "kbuild/kb_lock.h"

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
  if (c.carry_models && c.carry_from.empty()) return kb::fail("internal: carry_models without carry_from");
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
      "bbox_min_y, bbox_min_z, bbox_max_x, bbox_max_y, bbox_max_z, triangle_count, named_category, "
      "source_triangle_count, vertices_welded, faces_dropped, faces_flipped, nonmanifold_faces, "
      "collision_mesh_path, collision_triangle_count) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, "
      "?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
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
    int i = 0;
    auto text = [&](const std::string& v) { model->bind(++i, v); };
    auto real = [&](double v) { model->bind(++i, v); };
    text(m.id);
    text(m.name);
    text(m.category);
    text(m.category_how.empty() ? "curated" : m.category_how);
    text(m.catalog_category);
    text(kb::wordsToJson(m.tags));
    text(m.creator);
    text(m.license);
    text(kb::modelSourceName(m.source));
    text(m.source_path);
    text(m.content_hash);
    real(m.size_m.x);
    real(m.size_m.y);
    real(m.size_m.z);
    real(m.elevation_m);
    model->bind(++i, m.door_or_window ? 1 : 0);
    model->bind(++i, m.wall_piece ? 1 : 0);
    text(kb::sideName(m.attachment));
    text(kb::wordsToJson(m.colours));
    text(kb::wordsToJson(m.materials));
    text(m.mesh_path);
    real(m.bbox.min.x);
    real(m.bbox.min.y);
    real(m.bbox.min.z);
    real(m.bbox.max.x);
    real(m.bbox.max.y);
    real(m.bbox.max.z);
    model->bind(++i, m.triangle_count);
    text(m.category);  // what the name gave; the check may change `category` later
    for (int count : {m.source_triangle_count, m.vertices_welded, m.faces_dropped, m.faces_flipped,
                      m.nonmanifold_faces}) {
      model->bind(++i, count);
    }
    text(m.collision_mesh_path);
    model->bind(++i, m.collision_triangle_count);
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
      "INSERT INTO import_issues(stage, file, entry, line, message, skipped) VALUES (?, ?, ?, ?, ?, ?)");
  if (!issue) return issue.error();
  for (const ImportIssue& r : c.issues) {
    issue->bind(1, c.issue_stage).bind(2, r.file).bind(3, r.entry).bind(4, r.line).bind(5, r.message);
    issue->bind(6, r.skipped ? 1 : 0);
    if (kb::Status s = issue->run(); !s) return s;
  }
  return kb::ok();
}

kb::Status writeSizes(kb::Database& db, const std::string& source,
                      const std::map<std::string, SizeStats>& sizes) {
  auto st = db.prepare(
      "INSERT INTO sizes(category, source, n, width_m, depth_m, height_m, largest_p10, largest_p40, "
      "largest_p50, largest_p60, largest_p90) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!st) return st.error();
  for (const auto& [category, z] : sizes) {
    st->bind(1, category).bind(2, source).bind(3, z.n);
    st->bind(4, z.width_m).bind(5, z.depth_m).bind(6, z.height_m);
    st->bind(7, z.p10).bind(8, z.p40).bind(9, z.p50).bind(10, z.p60).bind(11, z.p90);
    if (kb::Status s = st->run(); !s) return s;
  }
  return kb::ok();
}

kb::Status writeModelSizes(kb::Database& db, const KbContents& c) {
  std::map<std::string, std::vector<kb::Vec3>> extents;
  for (const kb::ModelRecord& m : c.models) extents[m.category].push_back(m.size_m);
  return writeSizes(db, "models", subtreeSizes(extents, *c.taxonomy));
}

// The relative-position rows, streamed from the priors' reservoirs.
kb::Status insertRelPos(kb::Database& db, const MinedPriors& p) {
  auto st = db.prepare("INSERT INTO relpos_samples(obj, ref, scene_type, relation, x_m, y_m, z_m, theta_rad) VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
  if (!st) return st.error();
  auto insert = [&st, &p](const RelPosSample& r) {
    const std::vector<std::string>& name = p.relpos_names;
    st->bind(1, name[r.obj])
        .bind(2, name[r.ref])
        .bind(3, name[r.scene_type])
        .bind(4, name[r.relation]);
    st->bind(5, r.x_m).bind(6, r.y_m).bind(7, r.z_m).bind(8, r.theta_rad);
    return st->run();
  };
  if (p.relpos_stream) {
    if (kb::Status s = p.relpos_stream(insert); !s) return s;
  }
  for (const RelPosSample& r : p.relpos) {
    if (kb::Status s = insert(r); !s) return s;
  }
  return kb::ok();
}

// Drops the indexes of relpos_samples and gives their definitions: its rows come in corpus
// order, not key order, and an index built after them (a sort) costs a fraction of its
// upkeep row by row (0.9 s against 2.2 s for 900,000 rows).
kb::Result<std::vector<std::string>> dropRelPosIndexes(kb::Database& db) {
  auto st = db.prepare(
      "SELECT name, sql FROM main.sqlite_master WHERE type = 'index' AND "
      "tbl_name = 'relpos_samples' AND sql IS NOT NULL ORDER BY name");
  if (!st) return st.error();
  std::vector<std::string> names, definitions;
  for (;;) {
    auto row = st->step();
    if (!row) return row.error();
    if (!row.value()) break;
    names.push_back(st->text(0));
    definitions.push_back(st->text(1));
  }
  for (const std::string& name : names) {
    if (kb::Status s = db.exec("DROP INDEX main.\"" + name + "\""); !s) return s.error();
  }
  return definitions;
}

kb::Status createIndexes(kb::Database& db, const std::vector<std::string>& definitions) {
  for (const std::string& sql : definitions) {
    if (kb::Status s = db.exec(sql); !s) return s;
  }
  return kb::ok();
}

// The relative-position rows another process wrote (writeRelPosFile()), copied as stored
// (SQLite copies rows between tables of one definition without decoding them); the count
// must be the priors'.
kb::Status copyRelPos(kb::Database& db, const std::string& path, int64_t expected) {
  auto attach = db.prepare("ATTACH DATABASE ? AS part");
  if (!attach) return attach.error();
  attach->bind(1, path);
  if (kb::Status s = attach->run(); !s) return s;
  if (kb::Status s = db.exec("INSERT INTO relpos_samples SELECT * FROM part.relpos_samples"); !s)
    return s;
  auto count = db.prepare("SELECT count(*) FROM relpos_samples");
  if (!count) return count.error();
  auto row = count->step();
  if (!row) return row.error();
  if (count->integer(0) != expected) {
    return kb::fail(path + ": holds " + std::to_string(count->integer(0)) +
                    " relative-position rows, the priors " + std::to_string(expected));
  }
  return kb::ok();
}

kb::Status writePriors(kb::Database& db, const MinedPriors& p, const std::vector<CorpusInputRecord>& inputs,
                       bool relpos_elsewhere) {
  auto prepare = [&db](const char* sql) { return db.prepare(sql); };
  {
    auto st = prepare("INSERT INTO corpus_inputs(path, reader, content_hash, scenes, objects, support_relations, skipped) VALUES (?, ?, ?, ?, ?, ?, ?)");
    if (!st) return st.error();
    for (const CorpusInputRecord& r : inputs) {
      st->bind(1, r.path).bind(2, r.reader).bind(3, r.content_hash).bind(4, r.scenes);
      st->bind(5, r.objects).bind(6, r.support_relations).bind(7, r.skipped);
      if (kb::Status s = st->run(); !s) return s;
    }
  }
  {
    auto st = prepare("INSERT INTO scene_types(name, scenes) VALUES (?, ?)");
    if (!st) return st.error();
    for (const auto& [name, n] : p.scene_types) {
      st->bind(1, name).bind(2, n);
      if (kb::Status s = st->run(); !s) return s;
    }
  }
  {
    auto st = prepare("INSERT INTO occurrence(scene_type, category, scenes, instances) VALUES (?, ?, ?, ?)");
    if (!st) return st.error();
    for (const auto& [key, value] : p.occurrence) {
      st->bind(1, key.first).bind(2, key.second).bind(3, value.first).bind(4, value.second);
      if (kb::Status s = st->run(); !s) return s;
    }
  }
  {
    auto st = prepare("INSERT INTO object_counts(scene_type, category, n, scenes) VALUES (?, ?, ?, ?)");
    if (!st) return st.error();
    for (const auto& [key, n] : p.object_counts) {
      st->bind(1, std::get<0>(key)).bind(2, std::get<1>(key)).bind(3, std::get<2>(key)).bind(4, n);
      if (kb::Status s = st->run(); !s) return s;
    }
  }
  {
    auto st = prepare("INSERT INTO support_observations(child, parent, surface, attachment, scene_type, count) VALUES (?, ?, ?, ?, ?, ?)");
    if (!st) return st.error();
    for (const auto& [key, n] : p.support) {
      st->bind(1, std::get<0>(key)).bind(2, std::get<1>(key)).bind(3, std::get<2>(key));
      st->bind(4, std::get<3>(key)).bind(5, std::get<4>(key)).bind(6, n);
      if (kb::Status s = st->run(); !s) return s;
    }
  }
  {
    auto st = prepare("INSERT INTO child_counts(parent, child, n, parents) VALUES (?, ?, ?, ?)");
    if (!st) return st.error();
    for (const auto& [key, n] : p.child_counts) {
      st->bind(1, std::get<0>(key)).bind(2, std::get<1>(key)).bind(3, std::get<2>(key)).bind(4, n);
      if (kb::Status s = st->run(); !s) return s;
    }
  }
  if (!relpos_elsewhere) {
    if (kb::Status s = insertRelPos(db, p); !s) return s;
  }
  {
    auto st = prepare("INSERT INTO relpos_bandwidth(obj, ref, relation, n, bandwidth_m, bandwidth_rad) VALUES (?, ?, ?, ?, ?, ?)");
    if (!st) return st.error();
    for (const auto& [key, value] : p.bandwidths) {
      st->bind(1, std::get<0>(key)).bind(2, std::get<1>(key)).bind(3, std::get<2>(key));
      st->bind(4, std::get<0>(value)).bind(5, std::get<1>(value)).bind(6, std::get<2>(value));
      if (kb::Status s = st->run(); !s) return s;
    }
  }
  if (kb::Status s = writeSizes(db, "corpus", p.sizes); !s) return s;
  {
    auto st = prepare("INSERT INTO cooccurrence(a, b, scenes) VALUES (?, ?, ?)");
    if (!st) return st.error();
    for (const auto& [key, n] : p.cooccurrence) {
      st->bind(1, key.first).bind(2, key.second).bind(3, n);
      if (kb::Status s = st->run(); !s) return s;
    }
  }
  {
    auto st = prepare("INSERT INTO room_stats(scene_type, rooms, area_p10_m2, area_p50_m2, area_p90_m2, coverage_p50, "
                      "objects_per_m2_p50) VALUES (?, ?, ?, ?, ?, ?, ?)");
    if (!st) return st.error();
    for (const auto& [type, r] : p.rooms) {
      st->bind(1, type).bind(2, r.rooms).bind(3, r.area_p10).bind(4, r.area_p50).bind(5, r.area_p90);
      st->bind(6, r.coverage_p50).bind(7, r.objects_per_m2_p50);
      if (kb::Status s = st->run(); !s) return s;
    }
  }
  {
    auto st = prepare("INSERT INTO relation_stats(relation, pairs, gap_p10_m, gap_p50_m, gap_p90_m) VALUES (?, ?, ?, ?, ?)");
    if (!st) return st.error();
    for (const auto& [relation, g] : p.relation_gaps) {
      st->bind(1, relation).bind(2, g.pairs).bind(3, g.p10).bind(4, g.p50).bind(5, g.p90);
      if (kb::Status s = st->run(); !s) return s;
    }
  }
  return kb::ok();
}

// Copies tables of another KB of the same schema version, through ATTACH.
kb::Status carryTables(kb::Database& db, const std::string& from, bool models) {
  auto version = kb::Database::open(from, kb::Database::Mode::ReadOnly);
  if (!version) return version.error();
  auto v = (*version)->userVersion();
  if (!v) return v.error();
  if (v.value() != kb::kSchemaVersion) {
    return kb::fail(from + ": schema version " + std::to_string(v.value()) + ", cannot carry its tables over; rebuild it");
  }
  auto attach = db.prepare("ATTACH DATABASE ? AS old");
  if (!attach) return attach.error();
  attach->bind(1, from);
  if (kb::Status s = attach->run(); !s) return s;
  std::string sql;
  if (models) {
    sql = "INSERT INTO models SELECT * FROM old.models;"
          "INSERT INTO model_surfaces SELECT * FROM old.model_surfaces;"
          "INSERT INTO model_search(id, name, category, lineage, tags, colours, materials) "
          "SELECT id, name, category, lineage, tags, colours, materials FROM old.model_search;"
          "INSERT INTO inputs SELECT * FROM old.inputs;"
          "INSERT INTO import_issues SELECT * FROM old.import_issues WHERE stage = 'models';"
          "INSERT INTO sizes SELECT * FROM old.sizes WHERE source = 'models';"
          "INSERT OR IGNORE INTO meta SELECT * FROM old.meta "
          "WHERE key IN ('model_store', 'data_dir', 'options');";
  } else {
    sql = "INSERT INTO corpus_inputs SELECT * FROM old.corpus_inputs;"
          "INSERT INTO scene_types SELECT * FROM old.scene_types;"
          "INSERT INTO occurrence SELECT * FROM old.occurrence;"
          "INSERT INTO object_counts SELECT * FROM old.object_counts;"
          "INSERT INTO support_observations SELECT * FROM old.support_observations;"
          "INSERT INTO child_counts SELECT * FROM old.child_counts;"
          "INSERT INTO relpos_samples SELECT * FROM old.relpos_samples;"
          "INSERT INTO relpos_bandwidth SELECT * FROM old.relpos_bandwidth;"
          "INSERT INTO sizes SELECT * FROM old.sizes WHERE source = 'corpus';"
          "INSERT INTO cooccurrence SELECT * FROM old.cooccurrence;"
          "INSERT INTO relation_stats SELECT * FROM old.relation_stats;"
          "INSERT INTO import_issues SELECT * FROM old.import_issues WHERE stage = 'corpus';"
          "INSERT OR IGNORE INTO meta SELECT * FROM old.meta WHERE key LIKE 'corpus_%';";
    // Room statistics came later: a KB built before them has none to carry.
    bool has_rooms = false;
    {
      auto st = db.prepare("SELECT 1 FROM old.sqlite_master WHERE type = 'table' AND name = 'room_stats'");
      if (!st) return st.error();
      auto row = st->step();
      if (!row) return row.error();
      has_rooms = row.value();
    }
    if (has_rooms) sql += "INSERT INTO room_stats SELECT * FROM old.room_stats;";
    // So did the merge state.
    {
      auto st = db.prepare("SELECT 1 FROM old.sqlite_master WHERE type = 'table' AND name = 'corpus_state'");
      if (!st) return st.error();
      auto row = st->step();
      if (!row) return row.error();
      if (row.value()) sql += "INSERT INTO corpus_state SELECT * FROM old.corpus_state;";
    }
  }
  return db.exec(sql);
}

kb::Status writeAll(const std::string& path, const KbContents& contents) {
  auto db = kb::Database::open(path, kb::Database::Mode::Create);
  if (!db) return db.error();
  kb::Database& d = **db;
  if (kb::Status s = d.exec("PRAGMA journal_mode = OFF; PRAGMA synchronous = OFF;"); !s) return s;
  if (kb::Status s = d.exec(kb::schemaSql()); !s) return s;
  if (kb::Status s = d.exec("BEGIN"); !s) return s;
  if (kb::Status s = writeTaxonomy(d, *contents.taxonomy); !s) return s;
  if (contents.carry_models) {
    if (kb::Status s = carryTables(d, contents.carry_from, /*models=*/true); !s) return s;
  } else {
    if (kb::Status s = writeModels(d, contents); !s) return s;
    if (kb::Status s = writeModelSizes(d, contents); !s) return s;
  }
  std::vector<std::string> relpos_indexes;
  if (contents.priors) {
    auto dropped = dropRelPosIndexes(d);
    if (!dropped) return dropped.error();
    relpos_indexes = std::move(dropped).value();
    if (kb::Status s = writePriors(d, *contents.priors, contents.corpus_inputs,
                                       bool(contents.relpos_file)); !s) return s;
  } else if (!contents.carry_models && !contents.carry_from.empty()) {
    if (kb::Status s = carryTables(d, contents.carry_from, /*models=*/false); !s) return s;
  }
  if (contents.corpus_state) {
    auto st = d.prepare("INSERT INTO corpus_state(text) VALUES (?)");
    if (!st) return st.error();
    if (kb::Status s = contents.corpus_state([&st](const std::string& line) {
          st->bind(1, line);
          return st->run();
        });
        !s)
      return s;
  }
  if (contents.priors && contents.relpos_file) {
    auto path = contents.relpos_file();
    if (!path) return path.error();
    if (kb::Status s = copyRelPos(d, path.value(), contents.priors->relpos_count); !s) return s;
  }
  if (kb::Status s = createIndexes(d, relpos_indexes); !s) return s;
  auto checked = applyModelChecks(d, *contents.taxonomy);
  if (!checked) return checked.error();
  if (contents.check_counts != nullptr) *contents.check_counts = *checked;
  if (kb::Status s = writeProvenance(d, contents); !s) return s;
  if (kb::Status s = d.exec("COMMIT"); !s) return s;
  if (contents.priors && contents.relpos_file) {
    if (kb::Status s = d.exec("DETACH DATABASE part"); !s) return s;
  }
  if (!contents.carry_from.empty()) return d.exec("DETACH DATABASE old");
  return kb::ok();
}

// The permission bits the new file takes: those of the KB it replaces, else the default.
void keepPermissions(const fs::path& target, const fs::path& temporary) {
  std::error_code ec;
  const fs::file_status old = fs::status(target, ec);
  if (ec || !fs::exists(old)) return;
  fs::permissions(temporary, old.permissions(), fs::perm_options::replace, ec);
}

}  // namespace

kb::Status writeRelPosFile(const std::string& path, const MinedPriors& priors) {
  std::error_code ec;
  fs::remove(path, ec);
  auto db = kb::Database::open(path, kb::Database::Mode::Create);
  if (!db) return db.error();
  kb::Database& d = **db;
  if (kb::Status s = d.exec("PRAGMA journal_mode = OFF; PRAGMA synchronous = OFF;"); !s) return s;
  if (kb::Status s = d.exec(kb::schemaSql()); !s) return s;  // the KB's definition: rows copy as stored
  if (kb::Status s = d.exec("BEGIN"); !s) return s;
  if (auto dropped = dropRelPosIndexes(d); !dropped) return dropped.error();  // built by the KB
  if (kb::Status s = insertRelPos(d, priors); !s) return s;
  return d.exec("COMMIT");
}

kb::Status writeKb(const std::string& kb_path, const KbContents& contents) {
  if (kb::Status s = validate(contents); !s) return kb::fail(kb_path + ": not written: " + s.error().message);
  const fs::path target = kbFileTarget(kb_path);  // a symlink is replaced where it points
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
  keepPermissions(target, temporary);
  fs::rename(temporary, target, ec);
  if (ec) {
    fs::remove(temporary, ec);
    return kb::fail(kb_path + ": cannot replace the KB: " + ec.message());
  }
  return kb::ok();
}

}  // namespace kbuild
