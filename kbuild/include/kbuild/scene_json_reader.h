// Reader of the project's own scene files (format "sceneseer-scene", version 1: the format
// `generate` writes and the embedded corpus in data/scenes/ uses) into the common corpus model.
//
// The reading is kb's one scene codec (kb/scene_json.h) under ReadPolicy::Lenient, kbuild's
// stated policy (docs/scene_format.md): an object with a bad field is skipped with an
// ImportIssue naming the file, its line, its index and id and the field, an unknown field is
// ignored with an ImportIssue, and the rest of the scene is kept. This file only adapts the
// kb::Scene to the corpus model (the format is already in the corpus frame: metres, +Z up,
// front towards local -Y): support parent ids become object indices.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "kb/result.h"
#include "kbuild/corpus.h"
#include "kbuild/import_issue.h"

namespace kbuild {

/// CorpusScene::corpus of every scene this reader returns.
inline constexpr const char* kSceneJsonCorpus = "scene-json";

/// Reads one scene file's text with kb::readScene (ReadPolicy::Lenient). `file` names it in
/// messages and becomes source_path. Returns the scene with corpus "scene-json", id,
/// scene_type, room name, polygon (counter-clockwise) and height, and the kept objects in file
/// order: label (the category when the file gives none), category, model_id, attributes
/// (empty words dropped), position_m, yaw_rad, size_m, has_orientation ("has_front"), support
/// kind, support_parent (an index into the returned objects), attachment and line (the
/// object's line in the text). Every returned object's support is resolved (never Unknown).
/// Every kb::SceneIssue becomes an ImportIssue of this file (skipped = true when an object
/// was left out). Errors: those of kb::readScene, and a scene with no objects.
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
