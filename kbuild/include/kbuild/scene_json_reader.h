// Reader of the project's own scene files (format "sceneseer-scene", version 1: the format
// `generate` writes and the embedded corpus in data/scenes/ uses) into the common corpus model.
//
// The format is defined by schema/scene.schema.json and explained in docs/scene_format.md. It
// is already in the corpus frame (metres, +Z up, front towards local -Y), so reading is
// validation and a mapping of support parent ids to object indices. Validation is by hand,
// strict per object and lenient per scene: an object with any bad field is skipped with an
// ImportIssue naming the file, its line, its index and id and the field; the rest of the
// scene is kept. Only a scene that cannot be used as a whole fails.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "kb/result.h"
#include "kbuild/corpus.h"
#include "kbuild/import_issue.h"

namespace kbuild {

/// The value of "format" and the only "version" this reader reads.
inline constexpr const char* kSceneJsonFormat = "sceneseer-scene";
inline constexpr int kSceneJsonVersion = 1;
/// CorpusScene::corpus of every scene this reader returns.
inline constexpr const char* kSceneJsonCorpus = "scene-json";

/// Reads one scene file's text. `file` names it in messages and becomes source_path.
/// Returns the scene with corpus "scene-json", id, scene_type, room name, polygon (made
/// counter-clockwise) and height, and the usable objects in file order: label ("label", else
/// the category), category, model_id, attributes, position_m, yaw_rad, size_m,
/// has_orientation ("has_front"), support kind, support_parent (an index into the returned
/// objects), attachment (default bottom, back for walls, top for the ceiling) and line (the
/// object's line in the text). Every returned object's support is resolved (never Unknown).
/// Issues (skipped = true, the object is left out): an element that is not an object; a
/// missing, empty, reserved ("floor", "wall", "ceiling") or duplicate id; a missing or wrongly
/// typed field; a non-finite number or a size <= 0; an unknown attachment side; a wall index
/// outside the room polygon; a support parent id that names no object, or an object that was
/// skipped; objects whose support parents form a cycle. Issues (not skipped): unknown fields
/// (ignored), a clockwise room polygon (reversed), a surface index given for a floor, wall or
/// ceiling parent (ignored), a malformed camera, provenance or warnings (ignored).
/// Errors ("file:line:col: ..." where a position is known): malformed JSON (with line,
/// column and byte offset), a top level that is not an object, a wrong or missing format or
/// version, a missing or malformed id, scene_type or room (polygon of >= 3 finite points with
/// non-zero area and no crossing edges, height_m > 0), a missing "objects" array, and a scene
/// with no usable object.
kb::Result<CorpusScene> readSceneJson(std::string_view text, const std::string& file,
                                      ImportIssues& issues);

/// Reads every regular file ending in ".json" (any case) directly inside `dir`, in byte order
/// of the file names, with readSceneJson. A file that cannot be read or fails as a whole
/// becomes one ImportIssue (skipped = true) and the others go on. A scene whose id an earlier
/// file already used is kept with id "<file stem>/<id>" and a non-skipping issue.
/// Errors: `dir` does not exist, is not a folder or cannot be listed.
kb::Result<std::vector<CorpusScene>> readSceneJsonFolder(const std::string& dir,
                                                         ImportIssues& issues);

}  // namespace kbuild
