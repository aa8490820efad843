// Reader for a user's model folder: a directory with a models.json manifest that lists the
// OBJ/glTF files in it and says what each one is (docs/model_folders.md is the user's guide).
//
// Its output is the same CatalogEntry list the Sweet Home 3D reader gives, so the importer
// treats both alike. A bad entry is skipped with an ImportIssue naming its index and field;
// only an unreadable or malformed manifest fails the whole folder.
#pragma once

#include <string>
#include <vector>

#include "kb/result.h"
#include "kbuild/catalog_entry.h"
#include "kbuild/import_issue.h"

namespace kbuild {

/// The manifest's file name inside a model folder.
inline constexpr const char* kFolderManifestName = "models.json";

/// Reads `dir`/models.json: {"models": [{"id", "file", "name", "category", "tags", "size_m",
/// "elevation_m", "up", "front", "creator", "license"}, ...]}. Entries come back in file order
/// with source = Folder, source_path = `dir`, model_entry = the normalised "file", line = the
/// line of the entry's first key, sizes in metres (0 when size_m is absent: keep the mesh's
/// own size, read as metres) and up/front axes (default up "y"; front "+z" for up "y", "-y"
/// for up "z"). Missing optional fields take their defaults; name defaults to the id.
/// Issues (skipped): an entry that is not an object, a missing or empty id or file, a
/// duplicate id, a file that is not .obj/.gltf/.glb or does not exist in `dir`, a field of the
/// wrong type or out of range, axes that are not perpendicular. Unknown fields give a
/// non-skipping issue.
/// Errors: no readable models.json, malformed JSON (with line and column), a top level that
/// is not an object with a "models" array.
kb::Result<std::vector<CatalogEntry>> readFolderManifest(const std::string& dir,
                                                         ImportIssues& issues);

}  // namespace kbuild
