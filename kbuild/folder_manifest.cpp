// readFolderManifest(): nlohmann_json parses and validates models.json; a second, tiny scan of
// the (already valid) text finds the line of each element of the "models" array, because the
// JSON library keeps no source positions.
#include "kbuild/folder_manifest.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "kbuild/canonical_frame.h"
#include "kbuild/folder_source.h"

namespace kbuild {

namespace {

using nlohmann::json;

/// Line (1-based) of each element of the top-level "models" array: the line of the first key
/// of an object element, else of the element's first character. Precondition: valid JSON.
std::vector<int> modelElementLines(std::string_view text) {
  std::vector<int> lines;
  int line = 1, depth = 0, models_depth = -1;
  bool models_key = false, want_element = false, want_first_key = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') continue;
    if (c == '"') {
      const int start_line = line;
      size_t j = i + 1;
      std::string content;
      for (; j < text.size() && text[j] != '"'; ++j) {
        if (text[j] == '\\')
          ++j;
        else
          content += text[j];
      }
      i = j;
      if (depth == models_depth && want_element) {
        lines.push_back(start_line);
        want_element = false;
      } else if (want_first_key && depth == models_depth + 1) {
        lines.back() = start_line;
        want_first_key = false;
      }
      if (depth == 1) {
        size_t k = i + 1;
        while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
        models_key = k < text.size() && text[k] == ':' && content == "models";
      }
      continue;
    }
    if (c == ':') continue;
    if (c == '{' || c == '[') {
      if (depth == models_depth && want_element) {
        lines.push_back(line);
        want_element = false;
        want_first_key = c == '{';
      }
      if (c == '[' && depth == 1 && models_key) {
        models_depth = 2;
        want_element = true;
      }
      models_key = false;
      ++depth;
      continue;
    }
    if (c == '}' || c == ']') {
      if (depth == models_depth + 1) want_first_key = false;
      --depth;
      if (depth < models_depth) {
        models_depth = -1;
        want_element = false;
      }
      continue;
    }
    if (c == ',') {
      if (depth == models_depth) want_element = true;
      continue;
    }
    // A number or literal.
    if (depth == models_depth && want_element) {
      lines.push_back(line);
      want_element = false;
    }
    if (depth == 1) models_key = false;
  }
  return lines;
}

std::string lowerExtension(const std::string& path) {
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return {};
  std::string ext = path.substr(dot + 1);
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return ext;
}

const std::set<std::string>& knownFields() {
  static const std::set<std::string> fields = {"id",    "file",    "name",        "category",
                                               "tags",  "size_m",  "elevation_m", "up",
                                               "front", "creator", "license"};
  return fields;
}

}  // namespace

kb::Result<std::vector<CatalogEntry>> readFolderManifest(const std::string& dir,
                                                         ImportIssues& issues) {
  const FolderSource folder(dir);
  const std::string manifest_path = joinSourcePath(dir, kFolderManifestName);
  kb::Result<std::vector<unsigned char>> bytes = folder.read(kFolderManifestName);
  if (!bytes) {
    return kb::fail("cannot read the model folder manifest '" + manifest_path +
                    "': " + bytes.error().message + " (see docs/model_folders.md)");
  }
  const std::string_view text(reinterpret_cast<const char*>(bytes->data()), bytes->size());

  // Parse.
  json root;
  try {
    root = json::parse(text);
  } catch (const json::parse_error& e) {
    const size_t offset = std::min<size_t>(e.byte == 0 ? 0 : e.byte - 1, text.size());
    int line = 1;
    size_t line_start = 0;
    for (size_t i = 0; i < offset; ++i) {
      if (text[i] == '\n') {
        ++line;
        line_start = i + 1;
      }
    }
    std::string what = e.what();
    const size_t colon = what.find(": ", what.find("parse error"));
    if (colon != std::string::npos) what = what.substr(colon + 2);
    return kb::fail(manifest_path + ":" + std::to_string(line) + ":" +
                    std::to_string(offset - line_start + 1) + ": malformed JSON: " + what);
  } catch (const json::out_of_range&) {
    // nlohmann reports a number too large for a double (1e400) as out of range, not a parse error.
    return kb::fail(manifest_path + ": malformed JSON: a number is too large; give sizes in metres");
  }
  if (!root.is_object() || !root.contains("models") || !root["models"].is_array()) {
    return kb::fail(manifest_path + ": the top level must be an object with a \"models\" array");
  }
  const json& models = root["models"];
  const std::vector<int> lines = modelElementLines(text);

  // One entry per element.
  std::vector<CatalogEntry> entries;
  std::set<std::string> ids;
  for (size_t index = 0; index < models.size(); ++index) {
    const json& model = models[index];
    const int line = index < lines.size() ? lines[index] : 0;
    std::string label = "models[" + std::to_string(index) + "]";
    bool skip = false;
    auto report = [&](const std::string& message, bool skipped) {
      issues.push_back({manifest_path, label, line, message, skipped});
      skip = skip || skipped;
    };
    if (!model.is_object()) {
      report("entry " + std::to_string(index) + " is not an object; skipped", true);
      continue;
    }
    CatalogEntry entry;
    entry.source = kb::ModelSource::Folder;
    entry.source_path = dir;
    entry.line = line;

    auto text_field = [&](const char* field, std::string& out, bool required) {
      const auto it = model.find(field);
      if (it == model.end()) {
        if (required)
          report("entry " + std::to_string(index) + ": field '" + field + "' is missing; skipped",
                 true);
        return;
      }
      if (!it->is_string() || (required && it->get_ref<const std::string&>().empty())) {
        report("entry " + std::to_string(index) + ": field '" + field + "' must be a " +
                   (required ? "non-empty " : "") + "string; skipped",
               true);
        return;
      }
      out = it->get<std::string>();
    };
    text_field("id", entry.id, true);
    if (!entry.id.empty()) label += " \"" + entry.id + "\"";
    text_field("file", entry.model_entry, true);
    text_field("name", entry.name, false);
    text_field("category", entry.category, false);
    text_field("creator", entry.creator, false);
    text_field("license", entry.license, false);
    if (entry.name.empty()) entry.name = entry.id;

    if (!entry.id.empty() && !ids.insert(entry.id).second) {
      report("entry " + std::to_string(index) + ": id '" + entry.id +
                 "' is used by an earlier entry; skipped",
             true);
    }
    if (!entry.model_entry.empty()) {
      std::optional<std::string> normal = normaliseSourcePath(entry.model_entry);
      const std::string ext = lowerExtension(entry.model_entry);
      if (!normal) {
        report("entry " + std::to_string(index) + ": field 'file' (\"" + entry.model_entry +
                   "\") points outside the folder; skipped",
               true);
      } else if (ext != "obj" && ext != "gltf" && ext != "glb") {
        report("entry " + std::to_string(index) + ": field 'file' (\"" + entry.model_entry +
                   "\") must name a .obj, .gltf or .glb file; skipped",
               true);
      } else if (!folder.exists(*normal)) {
        report("entry " + std::to_string(index) + ": field 'file': \"" + entry.model_entry +
                   "\" not found in '" + dir + "'; skipped",
               true);
      } else {
        entry.model_entry = *normal;
      }
    }

    if (const auto it = model.find("tags"); it != model.end()) {
      const bool strings = it->is_array() && std::all_of(it->begin(), it->end(), [](const json& t) {
                             return t.is_string();
                           });
      if (!strings) {
        report("entry " + std::to_string(index) +
                   ": field 'tags' must be an array of strings; skipped",
               true);
      } else {
        for (const json& tag : *it) {
          if (!tag.get_ref<const std::string&>().empty())
            entry.tags.push_back(tag.get<std::string>());
        }
      }
    }
    if (const auto it = model.find("size_m"); it != model.end()) {
      const bool valid =
          it->is_array() && it->size() == 3 &&
          std::all_of(it->begin(), it->end(), [](const json& v) {
            return v.is_number() && std::isfinite(v.get<double>()) && v.get<double>() > 0;
          });
      if (!valid) {
        report("entry " + std::to_string(index) +
                   ": field 'size_m' must be [width, depth, height], three numbers > 0 in "
                   "metres; skipped",
               true);
      } else {
        entry.width_m = (*it)[0].get<double>();
        entry.depth_m = (*it)[1].get<double>();
        entry.height_m = (*it)[2].get<double>();
      }
    }
    if (const auto it = model.find("elevation_m"); it != model.end()) {
      if (!it->is_number() || !std::isfinite(it->get<double>()) || it->get<double>() < 0) {
        report("entry " + std::to_string(index) +
                   ": field 'elevation_m' must be a number >= 0 (metres); skipped",
               true);
      } else {
        entry.elevation_m = it->get<double>();
      }
    }
    bool axes_given = true;
    if (const auto it = model.find("up"); it != model.end()) {
      const std::string up = it->is_string() ? it->get<std::string>() : "";
      if (up != "y" && up != "z" && up != "+y" && up != "+z") {
        report("entry " + std::to_string(index) + ": field 'up' must be \"y\" or \"z\"; skipped",
               true);
        axes_given = false;
      } else {
        entry.up_axis = up.back() == 'z' ? "z" : "y";
      }
    }
    entry.front_axis = entry.up_axis == "z" ? "-y" : "+z";
    if (const auto it = model.find("front"); it != model.end()) {
      const std::string front = it->is_string() ? it->get<std::string>() : "";
      static const std::set<std::string> kFronts = {"+x", "-x", "+y", "-y", "+z", "-z"};
      if (!kFronts.count(front)) {
        report("entry " + std::to_string(index) +
                   ": field 'front' must be one of \"+x\", \"-x\", \"+y\", \"-y\", \"+z\", \"-z\"; "
                   "skipped",
               true);
        axes_given = false;
      } else {
        entry.front_axis = front;
      }
    }
    if (axes_given && !axisChange(entry.up_axis, entry.front_axis)) {
      report("entry " + std::to_string(index) + ": fields 'up' (\"" + entry.up_axis +
                 "\") and 'front' (\"" + entry.front_axis + "\") must be perpendicular; skipped",
             true);
    }
    for (const auto& [key, value] : model.items()) {
      if (!knownFields().count(key)) {
        report("entry " + std::to_string(index) + ": unknown field '" + key + "' ignored", false);
      }
    }
    if (!skip) entries.push_back(std::move(entry));
  }
  return entries;
}

}  // namespace kbuild
