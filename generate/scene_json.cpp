// generate's scene files over kb's codec: Strict reading, notes as formatted lines, and
// atomic writing.
#include "generate/scene_json.h"

#include <fstream>
#include <sstream>

namespace generate {

std::string sceneToJson(const Scene& scene) { return kb::writeScene(scene); }

kb::Result<Scene> sceneFromJson(std::string_view text, const std::string& file,
                                std::vector<std::string>* notes) {
  kb::SceneIssues issues;
  kb::Result<Scene> scene = kb::readScene(text, file, kb::ReadPolicy::Strict, issues);
  if (notes != nullptr) {
    for (const kb::SceneIssue& issue : issues) notes->push_back(kb::formatSceneIssue(file, issue));
  }
  return scene;
}

kb::Result<Scene> readSceneFile(const std::string& path, std::vector<std::string>* notes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return kb::fail("cannot read scene file '" + path + "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return sceneFromJson(buffer.str(), path, notes);
}

kb::Status writeSceneFile(const Scene& scene, const std::string& path) {
  return writeFileAtomically(path, sceneToJson(scene));
}

}  // namespace generate
