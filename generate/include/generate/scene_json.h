// The scene file (schema/scene.schema.json, docs/scene_format.md): writing a Scene as
// "sceneseer-scene" version 1 JSON and reading it back.
//
// The writer's output is meant to be diffed and committed: keys in a fixed order (the order of
// the schema), two-space indentation with short numeric arrays on one line, every number
// rounded to 1e-4 (0.1 mm, 0.0001 rad), defaults left out. The reader is strict, since the
// files are ours or edited by people who want to hear about their mistakes: anything the
// schema forbids is an error naming the file, the object and the field.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "generate/atomic_file.h"
#include "generate/scene.h"
#include "kb/result.h"

namespace generate {

/// The scene as pretty JSON text, ending in a newline. Numbers rounded to 1e-4; keys in schema
/// order; fields equal to their defaults (label = category, has_front = true, the default
/// attachment of the parent, no surface or wall index) are omitted. Deterministic: the same
/// scene gives the same bytes.
std::string sceneToJson(const Scene& scene);

/// Parses a scene file's text. `file` only names the source in messages. Accepts exactly what
/// schema/scene.schema.json accepts, plus: a clockwise polygon is reversed (wall indices are
/// remapped) with a note. Errors: malformed JSON ("file:line:col: ..."), another format or
/// version, a missing or mistyped field, an unknown field, sizes <= 0, a self-crossing or
/// degenerate polygon, duplicate or reserved object ids, a support parent naming no object, a
/// support cycle. A malformed camera is dropped with a note, as docs/scene_format.md says.
/// `notes`, when given, receives such messages for a person.
kb::Result<Scene> sceneFromJson(std::string_view text, const std::string& file,
                                std::vector<std::string>* notes = nullptr);

/// Reads and parses a scene file. Errors: unreadable file, or those of sceneFromJson.
kb::Result<Scene> readSceneFile(const std::string& path, std::vector<std::string>* notes = nullptr);

/// Writes sceneToJson(scene) to `path` atomically.
kb::Status writeSceneFile(const Scene& scene, const std::string& path);

}  // namespace generate
