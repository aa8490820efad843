// generate's scene files: the one codec of kb/scene_json.h under ReadPolicy::Strict (a scene a
// person opens to edit should hear about its mistakes, and writing it back must not drop what
// it said), plus reading from and writing to a path.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "generate/atomic_file.h"
#include "generate/scene.h"
#include "kb/result.h"
#include "kb/scene_json.h"

namespace generate {

/// kb::writeScene: the scene as pretty, deterministic JSON text ending in a newline.
std::string sceneToJson(const Scene& scene);

/// kb::readScene with ReadPolicy::Strict: anything the schema forbids (an unknown field
/// included) is an error naming the file, line, object and field. `notes`, when given,
/// receives the repairs made ("file: room: room.polygon is clockwise; read reversed ...",
/// a malformed camera dropped), one formatted line each.
kb::Result<Scene> sceneFromJson(std::string_view text, const std::string& file,
                                std::vector<std::string>* notes = nullptr);

/// Reads and parses a scene file. Errors: unreadable file, or those of sceneFromJson.
kb::Result<Scene> readSceneFile(const std::string& path, std::vector<std::string>* notes = nullptr);

/// Writes sceneToJson(scene) to `path` atomically.
kb::Status writeSceneFile(const Scene& scene, const std::string& path);

}  // namespace generate
