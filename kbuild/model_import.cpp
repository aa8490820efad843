// The model-library import pipeline: resolve inputs, read entries, map categories, reuse or
// analyse each model in parallel, write the KB.
#include "kbuild/model_import.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <thread>
#include <unordered_map>

#include "kb/default_paths.h"
#include "kb/knowledge_base.h"
#include "kb/taxonomy_file.h"
#include "kb/utf8.h"
#include "kb/wordnet.h"
#include "kbuild/attachment.h"
#include "kbuild/canonical_frame.h"
#include "kbuild/catalog_entry.h"
#include "kbuild/category_mapper.h"
#include "kbuild/category_shapes.h"
#include "kbuild/colour_naming.h"
#include "kbuild/content_hash.h"
#include "kbuild/file_source.h"
#include "kbuild/folder_manifest.h"
#include "kbuild/folder_source.h"
#include "kb/gltf.h"
#include "kb/gltf.h"
#include "kbuild/kb_lock.h"
#include "kbuild/kb_writer.h"
#include "kbuild/material_words.h"
#include "kbuild/mesh_repair.h"
#include "kbuild/obj_loader.h"
#include "kbuild/procedural_models.h"
#include "kbuild/properties.h"
#include "kbuild/support_surfaces.h"
#include "kbuild/zip_archive.h"

namespace kbuild {

namespace fs = std::filesystem;

namespace {

// Bump when the analysis changes so that cached results are recomputed.
// 2: colours by UV area, materials by evidence; 3: meshes repaired, collision meshes (OpenMesh).
constexpr const char* kAnalysisVersion = "analysis-3";

// The curated tables the import reads from the data folder.
struct Vocabularies {
  kb::Taxonomy taxonomy;
  std::unordered_map<std::string, std::string> name_overrides;
  ColourVocabulary colours = ColourVocabulary::builtin();
  std::optional<MaterialVocabulary> materials;
  ShapeRules shapes;
  std::string analysis_key;  // hash of what the analysis depends on besides the model
};

std::optional<std::string> readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

kb::Result<Vocabularies> loadVocabularies(const std::string& data_dir) {
  Vocabularies v;
  const fs::path dir(data_dir);
  auto taxonomy = kb::loadTaxonomyFile((dir / "taxonomy.tsv").string());
  if (!taxonomy) return taxonomy.error();
  v.taxonomy = std::move(taxonomy).value();
  auto overrides = loadNameOverrides((dir / "model_names.tsv").string());
  if (!overrides) return overrides.error();
  v.name_overrides = std::move(overrides).value();
  auto colours = ColourVocabulary::load((dir / "colours.tsv").string());
  if (!colours) return colours.error();
  v.colours = std::move(colours).value();
  auto materials = MaterialVocabulary::load((dir / "materials.tsv").string());
  if (!materials) return materials.error();
  v.materials = std::move(materials).value();
  auto shapes = ShapeRules::load((dir / "category_shapes.tsv").string());
  if (!shapes) return shapes.error();
  if (kb::Status s = shapes->check(v.taxonomy); !s) return s.error();
  v.shapes = std::move(shapes).value();

  ContentHash key;
  key.add(std::string_view(kAnalysisVersion));
  for (const char* file : {"colours.tsv", "materials.tsv"}) {
    key.add(std::string_view(readText(dir / file).value_or("")));
  }
  v.analysis_key = key.hex();
  return v;
}

// One model to import, with everything needed to analyse it on a worker thread.
struct WorkItem {
  CatalogEntry entry;
  std::string category;
  std::string category_how;
  std::shared_ptr<FileSource> files;  // null for procedural models
  std::optional<kb::Mesh> procedural_mesh;
  std::string content_hash;
  size_t input_index = 0;
};

struct WorkResult {
  std::optional<kb::ModelRecord> record;
  ImportIssues issues;
  std::optional<ImportIssue> repair;  ///< What the mesh repair did, when it did anything.
  MeshRepairCounts repair_counts;
  bool reused = false;
};

std::string safeFileName(const std::string& id) {
  std::string name;
  for (char c : id) {
    bool keep = std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.';
    name += keep ? c : '_';
  }
  return name;
}

// Ids are used on command lines: whitespace becomes '_' ("Kator Legaz#desk" -> "Kator_Legaz#desk").
std::string modelId(const CatalogEntry& e) {
  std::string id;
  switch (e.source) {
    case kb::ModelSource::Sh3fCatalog: id = "sh3f:" + e.id; break;
    case kb::ModelSource::Folder: id = "folder:" + e.id; break;
    case kb::ModelSource::Procedural: id = e.id; break;
  }
  for (char& c : id) {
    if (std::isspace(static_cast<unsigned char>(c))) c = '_';
  }
  return id;
}

// Wall pieces hang on or sit in a wall: openings, flat things high up, and categories that
// people hang (pictures, mirrors, wall lamps, switches).
bool isWallPiece(const CatalogEntry& e, const std::string& category, const kb::Taxonomy& taxonomy) {
  if (e.door_or_window) return true;
  // (Not picture frames: most stand on desks and shelves; a raised flat one is caught below.)
  for (const char* group : {"painting", "mirror", "wall lamp", "light switch",
                            "electrical fitting", "whiteboard", "radiator", "opening", "curtain",
                            "window blind", "wall cabinet"}) {
    auto resolved = taxonomy.resolve(group);
    if (resolved && taxonomy.isA(category, *resolved)) return true;
  }
  std::string lower;
  for (char c : e.name) lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.rfind("wall ", 0) == 0) return true;
  double largest = std::max({e.width_m, e.height_m});
  return e.elevation_m >= 0.5 && e.depth_m > 0 && e.depth_m <= 0.25 * largest;
}

// A broad category ("lamp") made specific by the entry's size and elevation (a 1.6 m lamp is
// a floor lamp). Returns true when a shape rule changed the category.
bool refineByShape(CategoryMatch& match, const CatalogEntry& e, const Vocabularies& vocab) {
  ShapeFacts facts;
  facts.size_m = {e.width_m, e.depth_m, e.height_m};
  facts.bottom_m = e.elevation_m;
  facts.on_wall = isWallPiece(e, match.category, vocab.taxonomy);
  facts.scene_type = e.category;
  auto specific = vocab.shapes.refine(match.category, facts);
  if (!specific || *specific == match.category) return false;
  match.note += "; made specific by its shape: '" + *specific + "'";
  match.category = *specific;
  return true;
}

// Archive members by normalised path (no leading '/'), sorted, with their CRCs: the cheap
// content hash of a catalog's files.
using MemberCrcs = std::vector<std::pair<std::string, uint32_t>>;

MemberCrcs memberCrcs(const ZipArchive& zip) {
  MemberCrcs members;
  for (const std::string& name : zip.entries()) {
    members.push_back({name.front() == '/' ? name.substr(1) : name, zip.crc(name)});
  }
  std::sort(members.begin(), members.end());
  return members;
}

std::string entryHash(const CatalogEntry& e, const std::string& analysis_key, const FileSource* files,
                      const MemberCrcs* members) {
  ContentHash h;
  h.add(std::string_view(analysis_key)).add(std::string_view(e.id)).add(std::string_view(e.name));
  for (const std::string& t : e.tags) h.add(std::string_view(t));
  h.add(e.width_m).add(e.depth_m).add(e.height_m).add(e.elevation_m).add(e.drop_on_top_m);
  if (e.model_rotation) for (double r : *e.model_rotation) h.add(r);
  h.add(std::string_view(e.up_axis)).add(std::string_view(e.front_axis));
  h.add(std::string_view(e.model_entry));
  // The model's folder holds its mesh, materials and textures: hash every member in it.
  std::string folder = e.model_entry.substr(0, e.model_entry.find_last_of('/') + 1);
  if (!folder.empty() && folder.front() == '/') folder = folder.substr(1);
  if (members) {
    auto it = std::lower_bound(members->begin(), members->end(), std::make_pair(folder, uint32_t{0}));
    for (; it != members->end() && it->first.compare(0, folder.size(), folder) == 0; ++it) {
      h.add(std::string_view(it->first)).add(uint64_t{it->second});
    }
  } else if (files) {
    auto bytes = files->read(e.model_entry);
    if (bytes) h.add(std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()));
  }
  return h.hex();
}

// A flat mesh (a picture, a rug given without size_m) is given this thickness, so that no
// extent of a model is 0: the scene format requires sizes > 0. [Units: m]
constexpr double kMinExtentM = 0.005;

void giveThickness(kb::ModelRecord& r) {
  double* lows[3] = {&r.bbox.min.x, &r.bbox.min.y, &r.bbox.min.z};
  double* highs[3] = {&r.bbox.max.x, &r.bbox.max.y, &r.bbox.max.z};
  for (int axis = 0; axis < 3; ++axis) {
    const double extent = *highs[axis] - *lows[axis];
    if (!(extent < kMinExtentM)) continue;
    const double grow = (kMinExtentM - std::max(0.0, extent)) / 2;
    if (axis == 2) {
      *highs[axis] += 2 * grow;  // the bottom stays where it rests
    } else {
      *lows[axis] -= grow;
      *highs[axis] += grow;
    }
  }
  r.size_m = r.bbox.size();
}

kb::ModelRecord recordFromEntry(const WorkItem& item) {
  const CatalogEntry& e = item.entry;
  kb::ModelRecord r;
  r.id = modelId(e);
  r.name = e.name;
  r.category = item.category;
  r.category_how = item.category_how;
  r.catalog_category = e.category;
  r.tags = e.tags;
  r.creator = e.creator;
  r.license = e.license;
  r.source = e.source;
  r.source_path = e.source_path;
  r.content_hash = item.content_hash;
  r.elevation_m = e.elevation_m;
  r.door_or_window = e.door_or_window;
  return r;
}

// The repair's counts in the record; the collision mesh is filled in by storeMeshes.
void recordRepair(const MeshRepairCounts& c, kb::ModelRecord& r) {
  r.source_triangle_count = c.triangles_before;
  r.triangle_count = c.triangles_after;
  r.vertices_welded = c.vertices_welded;
  r.faces_dropped = c.facesDropped();
  r.faces_flipped = c.faces_flipped;
  r.nonmanifold_faces = c.nonmanifold_faces;
  r.collision_triangle_count = c.triangles_after;
}

// A path in the model store as the KB records it: relative to the KB's folder when inside it.
std::string storePath(const fs::path& file, const fs::path& kb_folder) {
  std::error_code ec;
  fs::path relative = fs::relative(file, kb_folder, ec);
  return (!ec && !relative.empty() && relative.native().rfind("..", 0) != 0) ? relative.string()
                                                                             : file.string();
}

// Writes the model's GLB and, for a heavy mesh, its decimated collision GLB beside it. A
// collision mesh that cannot be made is a warning: the full mesh serves.
kb::Status storeMeshes(const kb::Mesh& mesh, kb::ModelRecord& r, const fs::path& store_dir,
                       const fs::path& kb_folder, ImportIssues& warnings) {
  const fs::path glb = store_dir / (safeFileName(r.id) + ".glb");
  if (kb::Status s = kb::writeModelGlb(mesh, glb.string()); !s) return s;
  r.mesh_path = storePath(glb, kb_folder);
  auto collision = collisionMesh(mesh);
  if (!collision) {
    warnings.push_back(
        {r.source_path, r.id, 0, collision.error().message + "; the full mesh serves", false});
    return kb::ok();
  }
  if (!collision->has_value()) return kb::ok();
  const fs::path collision_glb = store_dir / (safeFileName(r.id) + ".collision.glb");
  if (kb::Status s = kb::writeModelGlb(**collision, collision_glb.string()); !s) return s;
  r.collision_mesh_path = storePath(collision_glb, kb_folder);
  r.collision_triangle_count = static_cast<int>((*collision)->triangleCount());
  return kb::ok();
}

// "mesh repair: 1200 -> 1180 triangles (...); collision mesh 2000 triangles".
std::string repairNote(const MeshRepairCounts& c, const kb::ModelRecord& r) {
  std::string note =
      "mesh repair: " + std::to_string(c.triangles_before) + " -> " +
      std::to_string(c.triangles_after) + " triangles (" + std::to_string(c.degenerate_faces) +
      " degenerate and " + std::to_string(c.duplicate_faces) + " duplicate faces dropped), " +
      std::to_string(c.vertices_welded) + " vertices welded, " + std::to_string(c.faces_flipped) +
      " faces flipped, " + std::to_string(c.nonmanifold_faces) + " non-manifold faces kept apart";
  if (!r.collision_mesh_path.empty()) {
    note += "; collision mesh " + std::to_string(r.collision_triangle_count) + " triangles";
  }
  return note;
}

// Loads, canonicalises, repairs and analyses one model and writes its GLB (and collision
// GLB). Runs on a worker thread.
WorkResult analyse(const WorkItem& item, const Vocabularies& vocab, const kb::Taxonomy& taxonomy,
                   const fs::path& store_dir, const fs::path& kb_folder) {
  WorkResult result;
  const CatalogEntry& e = item.entry;
  auto issue = [&](const std::string& message) {
    result.issues.push_back({e.source_path, e.id + " (" + e.name + ")", e.line, message, true});
    return result;
  };

  kb::Mesh mesh;
  if (item.procedural_mesh) {
    mesh = *item.procedural_mesh;
  } else {
    std::vector<std::string> warnings;
    std::string lower = e.model_entry;
    std::transform(lower.begin(), lower.end(), lower.begin(), ::tolower);
    bool gltf = lower.ends_with(".gltf") || lower.ends_with(".glb");
    kb::Result<kb::Mesh> loaded = gltf ? kb::readGltf((fs::path(e.source_path) / e.model_entry).string())
                                   : loadObj(*item.files, e.model_entry, &warnings);
    if (!loaded) return issue(loaded.error().message);
    mesh = std::move(loaded).value();
    for (const std::string& w : warnings) {
      result.issues.push_back({e.source_path, e.id + " (" + e.name + ")", e.line, w, false});
    }
    if (kb::Status s = canonicalise(mesh, e); !s) return issue(s.error().message);
  }

  result.repair_counts = repairMesh(mesh);
  if (mesh.triangleCount() == 0) return issue("the mesh has only faces without area");
  kb::ModelRecord r = recordFromEntry(item);
  r.bbox = mesh.bounds();
  giveThickness(r);
  recordRepair(result.repair_counts, r);
  auto surfaces = findSupportSurfaces(mesh);
  if (!surfaces) return issue("geometry analysis failed: " + surfaces.error().message);
  r.surfaces = std::move(surfaces).value();
  r.wall_piece = isWallPiece(e, item.category, taxonomy);
  r.attachment = guessAttachment(r.size_m, r.wall_piece);
  r.colours = nameVisibleColours(mesh, vocab.colours);
  const bool living = taxonomy.isA(item.category, "plant") || taxonomy.isA(item.category, "food");
  r.materials = materialWords(*vocab.materials, e.name, e.tags, mesh, living);

  if (kb::Status s = storeMeshes(mesh, r, store_dir, kb_folder, result.issues); !s) {
    return issue(s.error().message);
  }
  if (result.repair_counts.anything() || !r.collision_mesh_path.empty()) {
    result.repair = ImportIssue{e.source_path, e.id + " (" + e.name + ")", e.line,
                                repairNote(result.repair_counts, r), false};
  }
  result.record = std::move(r);
  return result;
}

// An input as given on the command line, resolved to catalogs and folders.
struct ResolvedInput {
  std::string path;
  bool is_folder = false;  // a models.json folder
};

// Everything the phases share: the summary being filled, the work list, provenance.
struct ImportState {
  ModelImportSummary summary;
  std::vector<WorkItem> work;
  std::vector<InputRecord> provenance;
};

void failInput(ImportState& state, const std::string& path, const std::string& entry,
               const std::string& reason) {
  state.summary.issues.push_back({path, entry, 0, reason, false});
  state.summary.failed_inputs.push_back({path, reason});
}

std::vector<ResolvedInput> resolveInputs(const std::vector<std::string>& given, ImportState& state) {
  std::vector<ResolvedInput> out;
  for (const std::string& path : given) {
    if (kb::Status s = kb::checkUtf8(path, "the input path"); !s) {
      failInput(state, kb::printableUtf8(path), "", s.error().message + " (rename it)");
      continue;
    }
    std::error_code ec;
    if (fs::is_directory(path, ec)) {
      if (fs::exists(fs::path(path) / "models.json")) {
        out.push_back({path, true});
        continue;
      }
      std::vector<std::string> catalogs;
      for (const auto& f : fs::directory_iterator(path, ec)) {
        if (f.path().extension() != ".sh3f") continue;
        const std::string name = f.path().string();
        if (kb::Status s = kb::checkUtf8(name, "the catalog file name"); !s) {
          failInput(state, kb::printableUtf8(name), "", s.error().message + " (rename it)");
          continue;
        }
        catalogs.push_back(name);
      }
      std::sort(catalogs.begin(), catalogs.end());
      if (catalogs.empty()) failInput(state, path, "", "no .sh3f catalogs and no models.json in this folder");
      for (const std::string& c : catalogs) out.push_back({c, false});
    } else if (fs::exists(path, ec)) {
      out.push_back({path, false});
    } else {
      failInput(state, path, "", "no such file or folder");
    }
  }
  return out;
}

// Reads a models.json folder's entries; false (with the input failed) when it has none.
bool readFolderInput(const ResolvedInput& input, ImportState& state, std::vector<CatalogEntry>& entries,
                     std::shared_ptr<FileSource>& files, ContentHash& input_hash) {
  auto parsed = readFolderManifest(input.path, state.summary.issues);
  if (!parsed) {
    failInput(state, input.path, "models.json", parsed.error().message);
    return false;
  }
  entries = std::move(parsed).value();
  files = std::make_shared<FolderSource>(input.path);
  input_hash.add(std::string_view(readText(fs::path(input.path) / "models.json").value_or("")));
  return true;
}

// Reads a .sh3f catalog's entries; false (with the input failed) when it cannot be read.
bool readCatalogInput(const ResolvedInput& input, ImportState& state, std::vector<CatalogEntry>& entries,
                      std::shared_ptr<FileSource>& files, ContentHash& input_hash, MemberCrcs& members) {
  auto archive = ZipArchive::open(input.path);
  if (!archive) {
    failInput(state, input.path, "", archive.error().message + "; catalog skipped");
    return false;
  }
  std::shared_ptr<ZipArchive> shared = std::move(archive).value();
  members = memberCrcs(*shared);
  auto properties = shared->read("PluginFurnitureCatalog.properties");
  if (!properties) {
    failInput(state, input.path, "PluginFurnitureCatalog.properties",
              properties.error().message + "; catalog skipped");
    return false;
  }
  std::string_view text(reinterpret_cast<const char*>(properties->data()), properties->size());
  input_hash.add(text);
  for (const auto& [name, crc] : members) input_hash.add(std::string_view(name)).add(uint64_t{crc});
  auto parsed = parseCatalogProperties(text, input.path, state.summary.issues);
  if (!parsed) {
    failInput(state, input.path, "PluginFurnitureCatalog.properties",
              parsed.error().message + "; catalog skipped");
    return false;
  }
  entries = std::move(parsed).value();
  files = shared;
  return true;
}

// The category of an entry. A manifest's own category word comes first when the taxonomy
// knows it (or its words name a category); else the name is mapped like a catalog name.
CategoryMatch categorise(const CatalogEntry& e, CategoryMapper& mapper, const kb::Taxonomy& taxonomy) {
  if (e.source == kb::ModelSource::Folder && !e.category.empty()) {
    if (auto known = taxonomy.resolve(e.category)) {
      return {*known, CategoryMatch::How::Curated, "manifest category '" + e.category + "'"};
    }
    CategoryMatch by_category = mapper.map(e.category, e.tags, "");
    if (by_category.how != CategoryMatch::How::Unknown) {
      by_category.note = "manifest category '" + e.category + "': " + by_category.note;
      return by_category;
    }
  }
  return mapper.map(e.name, e.tags, e.category);
}

// Turns one input's entries into work items (category, exclusion, content hash).
void addEntries(std::vector<CatalogEntry>& entries, const ResolvedInput& input, InputSummary& in,
                const std::shared_ptr<FileSource>& files, const MemberCrcs& members,
                const ModelImportOptions& options, const Vocabularies& vocab, CategoryMapper& mapper,
                ImportState& state) {
  in.entries = static_cast<int>(entries.size());
  for (CatalogEntry& e : entries) {
    e.source_path = input.path;
    CategoryMatch match = categorise(e, mapper, vocab.taxonomy);
    if (!options.keep_excluded && isExcludedByDefault(match, e.category, vocab.taxonomy)) {
      ++in.excluded;
      continue;
    }
    const bool refined = refineByShape(match, e, vocab);
    if (match.how != CategoryMatch::How::Override && match.how != CategoryMatch::How::Curated) {
      state.summary.notes.push_back({input.path, e.id + " (" + e.name + ")", e.line,
                                     "category '" + match.category + "': " + match.note, false});
    }
    WorkItem item;
    item.category = match.category;
    const bool chosen = match.how == CategoryMatch::How::Override || match.how == CategoryMatch::How::Curated;
    item.category_how = refined && chosen ? "shape" : howName(match.how);
    item.content_hash = entryHash(e, vocab.analysis_key, files.get(), input.is_folder ? nullptr : &members);
    item.entry = std::move(e);
    item.files = files;
    item.input_index = state.summary.inputs.size();
    state.work.push_back(std::move(item));
  }
}

// Phase: read every input's entries and decide what to import.
void readInputs(const std::vector<ResolvedInput>& inputs, const ModelImportOptions& options,
                const Vocabularies& vocab, CategoryMapper& mapper, ImportState& state) {
  for (const ResolvedInput& input : inputs) {
    InputSummary in{input.path};
    InputRecord record{input.path, input.is_folder ? "folder" : "sh3f", "", 0, 0};
    std::shared_ptr<FileSource> files;
    std::vector<CatalogEntry> entries;
    ContentHash input_hash;
    MemberCrcs members;
    const bool read = input.is_folder ? readFolderInput(input, state, entries, files, input_hash)
                                      : readCatalogInput(input, state, entries, files, input_hash, members);
    if (read) {
      record.content_hash = input_hash.hex();
      addEntries(entries, input, in, files, members, options, vocab, mapper, state);
      state.provenance.push_back(record);
    }
    state.summary.inputs.push_back(in);
  }
}

// Phase: the project's procedural models, as one more input.
void addProcedural(Vocabularies& vocab, ImportState& state) {
  InputSummary in{"procedural"};
  for (ProceduralModel& p : proceduralModels()) {
    WorkItem item;
    item.category = vocab.taxonomy.resolve(p.category).value_or(p.category);
    if (!vocab.taxonomy.contains(item.category)) {
      state.summary.issues.push_back({"procedural", p.entry.id, 0,
                                      "category '" + p.category + "' is not in data/taxonomy.tsv", true});
      ++in.skipped;
      continue;
    }
    item.category_how = "curated";
    ContentHash h;
    h.add(std::string_view(vocab.analysis_key)).add(std::string_view(p.entry.id));
    for (float f : p.mesh.positions) h.add(static_cast<double>(f));
    for (const kb::Material& m : p.mesh.materials) for (float c : m.base_colour) h.add(static_cast<double>(c));
    item.content_hash = h.hex();
    p.entry.source_path = "procedural";
    item.entry = p.entry;
    item.procedural_mesh = std::move(p.mesh);
    item.input_index = state.summary.inputs.size();
    state.work.push_back(std::move(item));
    ++in.entries;
  }
  state.summary.inputs.push_back(in);
  state.provenance.push_back({"procedural", "procedural", kAnalysisVersion, 0, 0});
}

// What the KB being replaced knows: analyses by content hash, and the mesh-repair note of each
// entry (a reused model keeps the note its analysis made).
struct PreviousImport {
  std::unordered_map<std::string, kb::ModelRecord> by_hash;
  std::unordered_map<std::string, std::string> repair_notes;  ///< entry -> message
};

PreviousImport previousAnalyses(const std::string& kb_path, const fs::path& kb_folder) {
  PreviousImport previous;
  std::error_code ec;
  if (!fs::exists(kb_path, ec)) return previous;
  auto old = kb::KnowledgeBase::open(kb_path);
  if (!old) return previous;  // another schema version or a broken file: analyse afresh
  auto models = (*old)->models();
  if (!models) return previous;
  for (kb::ModelRecord& m : models.value()) {
    auto stored = [&](const std::string& path) {
      return fs::exists(fs::path(path).is_absolute() ? fs::path(path) : kb_folder / path, ec);
    };
    if (stored(m.mesh_path) && (m.collision_mesh_path.empty() || stored(m.collision_mesh_path))) {
      previous.by_hash.emplace(m.content_hash, std::move(m));
    }
  }
  if (auto issues = (*old)->importIssues()) {
    for (const kb::RecordedIssue& i : *issues) {
      if (i.message.rfind("mesh repair: ", 0) == 0) previous.repair_notes.emplace(i.entry, i.message);
    }
  }
  return previous;
}

// Phase: reuse or analyse every work item, in parallel.
std::vector<WorkResult> analyseAll(const ImportState& state, const ModelImportOptions& options,
                                   const Vocabularies& vocab, const fs::path& store_dir,
                                   const fs::path& kb_folder) {
  const std::vector<WorkItem>& work = state.work;
  PreviousImport previous;
  if (options.reuse) previous = previousAnalyses(options.kb_path, kb_folder);
  std::vector<WorkResult> results(work.size());
  std::atomic<size_t> next{0}, done{0};
  auto worker = [&] {
    for (size_t i = next++; i < work.size(); i = next++) {
      const WorkItem& item = work[i];
      auto cached = previous.by_hash.find(item.content_hash);
      if (cached != previous.by_hash.end()) {
        kb::ModelRecord r = cached->second;
        kb::ModelRecord fresh = recordFromEntry(item);
        r.category = fresh.category;
        r.category_how = fresh.category_how;
        r.source_path = fresh.source_path;
        r.wall_piece = isWallPiece(item.entry, item.category, vocab.taxonomy);
        giveThickness(r);
        r.attachment = guessAttachment(r.size_m, r.wall_piece);
        const std::string entry = item.entry.id + " (" + item.entry.name + ")";
        if (auto note = previous.repair_notes.find(entry); note != previous.repair_notes.end()) {
          results[i].repair = ImportIssue{item.entry.source_path, entry, item.entry.line, note->second, false};
        }
        results[i].record = std::move(r);
        results[i].reused = true;
      } else {
        results[i] = analyse(item, vocab, vocab.taxonomy, store_dir, kb_folder);
      }
      size_t n = ++done;
      if (options.on_progress) options.on_progress(n, work.size());
    }
  };
  unsigned threads = options.threads > 0 ? static_cast<unsigned>(options.threads)
                                         : std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return results;
}

void addRepair(MeshRepairTotals& t, const MeshRepairCounts& c, const kb::ModelRecord& r) {
  ++t.models;
  t.changed += c.anything() ? 1 : 0;
  t.triangles_before += c.triangles_before;
  t.triangles_after += c.triangles_after;
  t.vertices_welded += c.vertices_welded;
  t.faces_dropped += c.facesDropped();
  t.faces_flipped += c.faces_flipped;
  t.nonmanifold_faces += c.nonmanifold_faces;
  if (r.collision_mesh_path.empty()) return;
  ++t.decimated;
  t.decimated_before += r.triangle_count;
  t.decimated_after += r.collision_triangle_count;
}

// Phase: gather the results in input order; an input that gave entries but no model fails.
std::vector<kb::ModelRecord> gatherResults(std::vector<WorkResult>& results, ImportState& state) {
  ModelImportSummary& summary = state.summary;
  std::vector<kb::ModelRecord> models;
  for (size_t i = 0; i < state.work.size(); ++i) {
    WorkResult& r = results[i];
    InputSummary& in = summary.inputs[state.work[i].input_index];
    for (ImportIssue& issue : r.issues) summary.issues.push_back(std::move(issue));
    if (!r.record) {
      ++summary.skipped;
      ++in.skipped;
      continue;
    }
    if (r.repair) summary.repairs.push_back(std::move(*r.repair));
    if (!r.reused) addRepair(summary.repair, r.repair_counts, *r.record);
    if (r.reused) { ++summary.reused; ++in.reused; } else { ++summary.analysed; }
    if (r.record->source == kb::ModelSource::Procedural) ++summary.procedural;
    ++in.imported;
    models.push_back(std::move(*r.record));
  }
  for (const InputSummary& in : summary.inputs) {
    summary.excluded += in.excluded;
    if (in.entries > 0 && in.imported == 0 && in.excluded < in.entries) {
      summary.failed_inputs.push_back({in.path, "all " + std::to_string(in.entries - in.excluded) +
                                                    " of its models were skipped"});
    }
  }
  std::sort(models.begin(), models.end(),
            [](const kb::ModelRecord& a, const kb::ModelRecord& b) { return a.id < b.id; });
  for (InputRecord& p : state.provenance) {
    for (const InputSummary& in : summary.inputs) {
      if (in.path == p.path) { p.models = in.imported; p.skipped = in.skipped; }
    }
  }
  summary.imported = static_cast<int>(models.size());
  return models;
}

// How many models the KB being replaced holds, or -1 when there is no readable KB there (a
// file that is there but cannot be read is noted: nothing of it is carried over).
int previousModelCount(const std::string& kb_path, ImportIssues& notes) {
  std::error_code ec;
  if (!fs::exists(kb_path, ec)) return -1;
  auto old = kb::KnowledgeBase::open(kb_path);
  if (!old) {
    notes.push_back({kb_path, "", 0, old.error().message + "; it is replaced and none of its analyses or priors "
                     "are carried over", false});
    return -1;
  }
  auto counts = (*old)->modelCount();
  return counts ? *counts : -1;
}

// The rule that nothing is lost: a failed input, or a library smaller than the one it
// replaces, stops the import unless allow_shrink. The message names every failed input.
kb::Status checkNothingLost(const ModelImportSummary& summary, const ModelImportOptions& options) {
  if (summary.imported == 0) {
    return kb::fail("nothing to import: no model could be read from the inputs; the problems:" +
                    listIssues(summary.issues, options.problems_listed));
  }
  if (options.allow_shrink) return kb::ok();
  std::string why;
  for (const FailedInput& f : summary.failed_inputs) why += "\n  " + f.path + ": " + f.reason;
  const bool shrinks = summary.previous_models >= 0 && summary.imported < summary.previous_models;
  if (why.empty() && !shrinks) return kb::ok();
  std::string message = "not written: ";
  if (shrinks) {
    message += "the new library would hold " + std::to_string(summary.imported) + " models, the KB " +
               options.kb_path + " holds " + std::to_string(summary.previous_models);
  } else {
    message += "an input failed, so its models would be missing";
  }
  if (!why.empty()) message += "; inputs that failed:" + why;
  // What was skipped, and why: the reasons a smaller library would hold fewer models.
  if (!summary.issues.empty()) message += "\nThe problems met:" + listIssues(summary.issues, options.problems_listed);
  return kb::fail(message + "\nFix the inputs, or pass --allow-shrink to replace the library anyway.");
}

KbContents kbContents(std::vector<kb::ModelRecord> models, ImportState& state, Vocabularies& vocab,
                      const ModelImportOptions& options, const fs::path& store_dir, const std::string& data_dir) {
  KbContents contents;
  contents.taxonomy = &vocab.taxonomy;
  contents.models = std::move(models);
  contents.inputs = state.provenance;
  contents.check_counts = &state.summary.check;
  contents.issues = state.summary.issues;
  contents.issues.insert(contents.issues.end(), state.summary.notes.begin(), state.summary.notes.end());
  contents.issues.insert(contents.issues.end(), state.summary.repairs.begin(),
                         state.summary.repairs.end());
  contents.meta.push_back({"model_store", store_dir.string()});
  contents.meta.push_back({"data_dir", fs::absolute(data_dir).string()});
  contents.meta.push_back({"options", std::string("{\"keep_excluded\": ") +
                                          (options.keep_excluded ? "true" : "false") +
                                          ", \"procedural\": " + (options.procedural ? "true" : "false") +
                                          ", \"analysis\": \"" + kAnalysisVersion + "\"}"});
  // Priors mined earlier stay: carry them over, with the categories they name.
  if (auto old = kb::KnowledgeBase::open(options.kb_path)) {
    for (const kb::CategoryInfo* info : (*old)->taxonomy().topologicalOrder()) {
      if (!vocab.taxonomy.contains(info->name) && vocab.taxonomy.contains(info->parent)) {
        (void)vocab.taxonomy.add(*info);
      }
    }
    contents.carry_from = options.kb_path;
  }
  return contents;
}

}  // namespace

kb::Result<ModelImportSummary> importModels(const ModelImportOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  if (options.kb_path.empty()) return kb::fail("no KB path given (--kb)");
  auto lock = KbLock::acquire(options.kb_path);
  if (!lock) return lock.error();
  ImportState state;

  // Phase: curated data and WordNet.
  const std::string data_dir = options.data_dir.empty() ? kb::dataDir() : options.data_dir;
  auto loaded_vocab = loadVocabularies(data_dir);
  if (!loaded_vocab) return kb::fail(loaded_vocab.error().message + " (is --data the project's data/ folder?)");
  Vocabularies vocab = std::move(loaded_vocab).value();
  const WordNet* wordnet = nullptr;
  if (auto wn = WordNet::instance()) {
    wordnet = wn.value();
  } else {
    state.summary.notes.push_back({"WordNet", "", 0, wn.error().message + "; categories come from the curated table only", false});
  }
  CategoryMapper mapper(vocab.taxonomy, vocab.name_overrides, wordnet);

  const fs::path kb_folder = fs::absolute(options.kb_path).parent_path();
  const fs::path store_dir = options.store_dir.empty() ? kb_folder / "models" : fs::absolute(options.store_dir);
  std::error_code ec;
  fs::create_directories(store_dir, ec);
  if (ec) return kb::fail(store_dir.string() + ": cannot create the model store: " + ec.message());

  // Phase: inputs, then the models.
  std::vector<std::string> given = options.inputs;
  if (given.empty()) given.push_back(kb::defaultCatalogDir());
  readInputs(resolveInputs(given, state), options, vocab, mapper, state);
  if (options.procedural) addProcedural(vocab, state);
  std::vector<WorkResult> results = analyseAll(state, options, vocab, store_dir, kb_folder);
  std::vector<kb::ModelRecord> models = gatherResults(results, state);

  // Phase: the nothing-lost rule, then the write.
  state.summary.previous_models = previousModelCount(options.kb_path, state.summary.notes);
  if (kb::Status s = checkNothingLost(state.summary, options); !s) return s.error();
  KbContents contents = kbContents(std::move(models), state, vocab, options, store_dir, data_dir);
  if (kb::Status s = writeKb(options.kb_path, contents); !s) return s.error();
  state.summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return std::move(state.summary);
}

}  // namespace kbuild
