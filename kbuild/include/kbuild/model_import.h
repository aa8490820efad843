// `kbuild models`: the model-library import. Reads Sweet Home 3D catalogs and user folders,
// gives every model a category, repairs its mesh (mesh_repair.h), analyses its geometry,
// converts its mesh to GLB in the model store (with a decimated collision GLB when it is
// heavy), adds the project's procedural models, and writes the KB atomically.
//
// Work is spread over threads, one model at a time. A model whose inputs (catalog entry, mesh,
// material and texture bytes, analysis vocabularies and version) hash as before reuses the
// previous KB's analysis and GLB instead of being loaded again. Problems with one model are
// recorded and the import goes on. Nothing is lost silently: an input that cannot be read at
// all, or a library smaller than the one it replaces, stops the import with the KB untouched
// unless allow_shrink says to go ahead.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "kb/result.h"
#include "kbuild/import_issue.h"
#include "kbuild/model_check.h"
#include "kbuild/progress.h"

namespace kbuild {

struct ModelImportOptions {
  /// .sh3f files, folders of .sh3f files, or folders with a models.json manifest. Empty means
  /// every catalog in kb::defaultCatalogDir().
  std::vector<std::string> inputs;
  std::string kb_path;       ///< Required: the KB to write (replaced atomically).
  std::string store_dir;     ///< GLB folder; empty means "models" beside the KB.
  std::string data_dir;      ///< Curated tables; empty means kb::dataDir().
  bool keep_excluded = false;///< Keep people, vehicles and exterior pieces.
  bool procedural = true;    ///< Add the project's procedural models.
  bool reuse = true;         ///< Reuse the previous KB's analysis when inputs are unchanged.
  int threads = 0;           ///< 0: one per core.
  /// Write the KB even when an input failed or the library would hold fewer models than the
  /// KB it replaces.
  bool allow_shrink = false;
  /// How many problems an error lists when nothing could be imported (the rest are counted).
  size_t problems_listed = 20;
  ProgressFn on_progress;    ///< Optional.
};

struct InputSummary {
  std::string path;
  int entries = 0, imported = 0, reused = 0, excluded = 0, skipped = 0;
};

/// The mesh repair and collision meshes of the models analysed in one run (reused models
/// keep what their earlier run recorded in the KB).
struct MeshRepairTotals {
  int models = 0;   ///< Analysed, so repaired.
  int changed = 0;  ///< Whose mesh the repair changed.
  int64_t triangles_before = 0, triangles_after = 0;
  int64_t vertices_welded = 0, faces_dropped = 0, faces_flipped = 0, nonmanifold_faces = 0;
  int decimated = 0;                                  ///< Models given a collision mesh.
  int64_t decimated_before = 0, decimated_after = 0;  ///< Their triangles, full and collision.
};

struct ModelImportSummary {
  int imported = 0;    ///< Models in the KB (including reused and procedural).
  int analysed = 0;    ///< Loaded and analysed this run.
  int reused = 0;      ///< Taken from the previous KB unchanged.
  int excluded = 0;    ///< People, vehicles and exterior pieces left out by default.
  int skipped = 0;     ///< Left out because of a problem (see issues).
  int procedural = 0;
  int previous_models = -1;  ///< Models in the KB replaced; -1 when there was none.
  std::vector<InputSummary> inputs;
  std::vector<FailedInput> failed_inputs;
  ImportIssues issues;  ///< Problems (skipped = true when a model was left out).
  ImportIssues notes;   ///< Category reports: names the curated table does not know.
  /// One per analysed model the mesh repair changed or gave a collision mesh: the counts.
  ImportIssues repairs;
  MeshRepairTotals repair;
  ModelCheckCounts check;  ///< Models against the priors carried over (none: all unchecked).
  double seconds = 0;
};

/// Runs the import. Errors: no model at all; unless allow_shrink, an input that failed or a
/// library with fewer models than the KB at kb_path (the message names each failed input and
/// both counts); unreadable curated data; another kbuild writing the same KB; a KB that cannot
/// be written. In every error case the previous KB is left as it was.
kb::Result<ModelImportSummary> importModels(const ModelImportOptions& options);

}  // namespace kbuild
