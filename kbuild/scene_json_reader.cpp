// readSceneJson(), readSceneJsonFolder(): the scene codec of kb/scene_json.h under
// ReadPolicy::Lenient, and an adapter from kb::Scene to the corpus model: support parents from
// ids to indices, the label defaulting to the category, empty attribute words dropped.
#include "kbuild/scene_json_reader.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <system_error>

#include "kb/scene_json.h"

namespace kbuild {

namespace {

CorpusObject corpusObject(const kb::SceneObject& o, const std::map<std::string, int>& index_of) {
  CorpusObject c;
  c.label = o.label.empty() ? o.category : o.label;
  c.category = o.category;
  c.model_id = o.model_id;
  for (const std::string& a : o.attributes)
    if (!a.empty()) c.attributes.push_back(a);
  c.position_m = o.position_m;
  c.yaw_rad = o.yaw_rad;
  c.size_m = o.size_m;
  c.has_orientation = o.has_front;
  if (o.support_parent == "floor") {
    c.support = SupportKind::Floor;
  } else if (o.support_parent == "wall") {
    c.support = SupportKind::Wall;
  } else if (o.support_parent == "ceiling") {
    c.support = SupportKind::Ceiling;
  } else {
    c.support = SupportKind::Object;
    c.support_parent = index_of.at(o.support_parent);  // the codec keeps only resolved parents
  }
  c.attachment = o.attachment;
  c.line = o.line;
  return c;
}

/// The message of a failed read without the "file:line: " the codec puts in front; `line`
/// receives the line (0 when none).
std::string withoutLocation(const std::string& message, const std::string& file, int& line) {
  line = 0;
  if (message.rfind(file + ":", 0) != 0) return message;
  size_t at = file.size() + 1;
  size_t digits = at;
  while (digits < message.size() && std::isdigit(static_cast<unsigned char>(message[digits])))
    ++digits;
  if (digits > at && digits < message.size() && message[digits] == ':') {
    line = std::stoi(message.substr(at, digits - at));
    at = digits + 1;
  }
  if (at < message.size() && message[at] == ' ') ++at;
  return message.substr(at);
}

std::string lowerCase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

kb::Result<CorpusScene> readSceneJson(std::string_view text, const std::string& file,
                                      ImportIssues& issues) {
  kb::SceneIssues found;
  kb::Result<kb::Scene> scene = kb::readScene(text, file, kb::ReadPolicy::Lenient, found);
  for (const kb::SceneIssue& issue : found) {
    issues.push_back({file, issue.where, issue.line, issue.message, issue.skipped});
  }
  if (!scene) return scene.error();
  if (scene->objects.empty()) {
    return kb::fail(file + ": field 'objects' is empty; a scene needs at least one object");
  }
  CorpusScene corpus;
  corpus.id = scene->id;
  corpus.source_path = file;
  corpus.corpus = kSceneJsonCorpus;
  corpus.scene_type = scene->scene_type;
  corpus.room_name = scene->room.name;
  corpus.room_polygon = scene->room.polygon;
  corpus.room_height_m = scene->room.height_m;
  std::map<std::string, int> index_of;
  for (size_t i = 0; i < scene->objects.size(); ++i)
    index_of[scene->objects[i].id] = static_cast<int>(i);
  for (const kb::SceneObject& o : scene->objects)
    corpus.objects.push_back(corpusObject(o, index_of));
  return corpus;
}

kb::Result<std::vector<CorpusScene>> readSceneJsonFolder(const std::string& dir,
                                                         ImportIssues& issues) {
  namespace fs = std::filesystem;
  std::error_code error;
  if (!fs::is_directory(dir, error)) {
    return kb::fail("'" + dir + "' is not a folder of scene files (*.json)");
  }
  std::vector<fs::path> files;
  for (fs::directory_iterator it(dir, error), end; !error && it != end; it.increment(error)) {
    std::error_code type_error;
    if (it->is_regular_file(type_error) && lowerCase(it->path().extension().string()) == ".json") {
      files.push_back(it->path());
    }
  }
  if (error) return kb::fail("cannot list the scene folder '" + dir + "': " + error.message());
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return a.filename().string() < b.filename().string();
  });

  std::vector<CorpusScene> scenes;
  std::set<std::string> ids;
  for (const fs::path& path : files) {
    const std::string file = path.string();
    std::ifstream in(path, std::ios::binary);
    std::ostringstream bytes;
    if (in) bytes << in.rdbuf();
    if (!in) {
      issues.push_back({file, "", 0, "cannot read the file; scene skipped", true});
      continue;
    }
    const std::string text = bytes.str();
    {
      kb::Result<CorpusScene> result = readSceneJson(text, file, issues);
      if (!result) {
        int line = 0;
        const std::string message = withoutLocation(result.error().message, file, line);
        issues.push_back({file, "", line, message, true});
        continue;
      }
      CorpusScene scene = std::move(*result);
      if (!ids.insert(scene.id).second) {
        const std::string renamed = path.stem().string() + "/" + scene.id;
        issues.push_back({file, "", 0,
                          "scene id \"" + scene.id + "\" is used by an earlier file; read as \"" +
                              renamed + "\"",
                          false});
        scene.id = renamed;
        ids.insert(scene.id);
      }
      scenes.push_back(std::move(scene));
    }
  }
  return scenes;
}

}  // namespace kbuild
