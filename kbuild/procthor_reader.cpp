// ProcTHOR reader: zlib inflates the .jsonl.gz in one go, nlohmann::json parses one house per
// line, and each room becomes a scene (conversion rules in procthor_reader.h).
//
// The whole decompressed file (about 6 MB for procthor-1k's train split) is held as one
// string and split into lines; each line is parsed without exceptions (a bad line becomes an
// ImportIssue), and the house walk checks every member's type itself, so nlohmann's
// exceptions stay inside this file (a last catch turns any into an issue for the house).
#include "kbuild/procthor_reader.h"

#include <zlib.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "kb/polygon.h"
#include "kbuild/corpus_geometry.h"
#include "kbuild/scene_type_inference.h"
#include "kbuild/support_inference.h"

namespace kbuild {

namespace {

using nlohmann::json;

using kb::kPi;
/// Objects outside every room polygon still join the nearest room within this distance. [m]
constexpr double kRoomSlackM = 0.5;

std::optional<double> numberAt(const json& j, const char* key) {
  if (!j.is_object()) return std::nullopt;
  auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return std::nullopt;
  const double v = it->get<double>();
  return std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

/// A {x, y, z} member as it is in the file (Unity frame).
std::optional<kb::Vec3> vec3At(const json& j, const char* key) {
  if (!j.is_object()) return std::nullopt;
  auto it = j.find(key);
  if (it == j.end()) return std::nullopt;
  const auto x = numberAt(*it, "x"), y = numberAt(*it, "y"), z = numberAt(*it, "z");
  if (!x || !y || !z) return std::nullopt;
  return kb::Vec3{*x, *y, *z};
}

std::string stringAt(const json& j, const char* key) {
  if (!j.is_object()) return {};
  auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

/// "dir/train.jsonl.gz" -> "train".
std::string fileStem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.find('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

std::string roomSceneType(const std::string& room_type) {
  if (room_type == "Kitchen") return "kitchen";
  if (room_type == "LivingRoom") return "living room";
  if (room_type == "Bedroom") return "bedroom";
  if (room_type == "Bathroom") return "bathroom";
  return {};
}

kb::Result<std::string> inflateFile(const std::string& path) {
  gzFile file = gzopen(path.c_str(), "rb");
  if (file == nullptr) return kb::fail("cannot open ProcTHOR file '" + path + "'");
  gzbuffer(file, 1 << 17);
  std::string text;
  std::vector<char> chunk(1 << 18);
  while (true) {
    const int n = gzread(file, chunk.data(), static_cast<unsigned>(chunk.size()));
    if (n < 0) {
      int code = 0;
      const std::string message = gzerror(file, &code);
      gzclose(file);
      return kb::fail("cannot decompress ProcTHOR file '" + path + "': " + message);
    }
    if (n == 0) break;
    text.append(chunk.data(), static_cast<size_t>(n));
  }
  int code = 0;
  const std::string message = gzerror(file, &code);
  gzclose(file);
  if (code != Z_OK) {
    return kb::fail("cannot decompress ProcTHOR file '" + path + "': " +
                    (code == Z_BUF_ERROR ? std::string("the gzip stream is truncated") : message));
  }
  return text;
}

class HouseReader {
 public:
  HouseReader(const std::string& file, int line, const ProcthorAssets& assets, ImportIssues& issues)
      : file_(file), line_(line), assets_(assets), issues_(issues) {}

  /// The scenes of one house, appended to `out`; false (with an issue) when the house is
  /// unusable.
  bool read(const json& house, std::vector<CorpusScene>& out);

 private:
  void issue(std::string entry, std::string message, bool skipped) {
    issues_.push_back({file_, std::move(entry), line_, std::move(message), skipped});
  }
  /// Adds `object` (and its children) to `scene`; parent is the output index or -1.
  void addObject(const json& object, CorpusScene& scene, int parent);

  const std::string& file_;
  int line_;
  const ProcthorAssets& assets_;
  ImportIssues& issues_;
};

void HouseReader::addObject(const json& object, CorpusScene& scene, int parent) {
  const std::string id = stringAt(object, "id");
  const std::string asset_id = stringAt(object, "assetId");
  const ProcthorAsset* asset = assets_.find(asset_id);
  const auto position = vec3At(object, "position");
  const auto rotation = vec3At(object, "rotation");
  int index = -1;
  if (asset == nullptr) {
    issue(asset_id.empty() ? id : asset_id,
          "unknown assetId '" + asset_id + "' (object " + id +
              ") is not in the asset database; object skipped",
          true);
  } else if (!position || !rotation) {
    issue(id, "object without a numeric position and rotation; object skipped", true);
  } else {
    CorpusObject o;
    o.label = asset->object_type;
    o.model_id = asset_id;
    o.line = line_;
    const kb::Vec3 bb = asset->box_size_m;
    o.position_m = {position->x, position->z, position->y - bb.y / 2};
    o.yaw_rad = wrapAngle(kPi - rotation->y * kPi / 180);
    o.size_m = {bb.x, bb.z, bb.y};
    if (parent >= 0) {
      o.support = SupportKind::Object;
      o.support_parent = parent;
    }
    index = static_cast<int>(scene.objects.size());
    scene.objects.push_back(std::move(o));
  }
  auto children = object.find("children");
  if (children != object.end() && children->is_array()) {
    // Children of a skipped object get parent -1: Unknown, for inferSupport to decide.
    for (const json& child : *children) addObject(child, scene, index);
  }
}

bool HouseReader::read(const json& house, std::vector<CorpusScene>& out) {
  if (!house.is_object() || !house.contains("rooms") || !house["rooms"].is_array()) {
    issue("", "not a ProcTHOR house (no 'rooms' array); house skipped", true);
    return false;
  }
  const std::string stem = fileStem(file_);

  // Rooms.
  std::vector<CorpusScene> scenes;
  std::vector<std::string> room_ids;
  for (const json& room : house["rooms"]) {
    CorpusScene scene;
    const std::string room_id = stringAt(room, "id");
    scene.id = stem + "/" + std::to_string(line_) + "/" + room_id;
    scene.source_path = file_;
    scene.corpus = "procthor";
    scene.room_name = stringAt(room, "roomType");
    auto floor = room.find("floorPolygon");
    if (room.is_object() && floor != room.end() && floor->is_array()) {
      for (const json& p : *floor) {
        const auto x = numberAt(p, "x"), z = numberAt(p, "z");
        if (x && z) scene.room_polygon.push_back({*x, *z});
      }
    }
    kb::makeCounterClockwise(scene.room_polygon);
    if (scene.room_polygon.size() < 3) {
      issue(room_id, "room without a usable floorPolygon; objects cannot be placed in it", false);
    }
    room_ids.push_back(room_id);
    scenes.push_back(std::move(scene));
  }
  if (scenes.empty()) {
    issue("", "house without rooms; skipped", true);
    return false;
  }

  // Room heights from the walls.
  if (house.contains("walls") && house["walls"].is_array()) {
    for (const json& wall : house["walls"]) {
      const std::string room_id = stringAt(wall, "roomId");
      for (size_t r = 0; r < room_ids.size(); ++r) {
        if (room_ids[r] != room_id || !wall.contains("polygon") || !wall["polygon"].is_array())
          continue;
        for (const json& p : wall["polygon"]) {
          if (auto y = numberAt(p, "y"))
            scenes[r].room_height_m = std::max(scenes[r].room_height_m, *y);
        }
      }
    }
  }

  // Objects, by the room holding their centre.
  if (house.contains("objects") && house["objects"].is_array()) {
    for (const json& object : house["objects"]) {
      const auto position = vec3At(object, "position");
      int room = -1;
      if (position) {
        const kb::Vec2 centre{position->x, position->z};
        double nearest = kRoomSlackM;
        for (size_t r = 0; r < scenes.size(); ++r) {
          if (kb::contains(scenes[r].room_polygon, centre)) {
            room = static_cast<int>(r);
            break;
          }
          const double d = kb::boundaryDistance(scenes[r].room_polygon, centre);
          if (d <= nearest) {
            nearest = d;
            room = static_cast<int>(r);
          }
        }
      }
      if (room < 0) {
        issue(stringAt(object, "id"),
              position ? "object outside every room; skipped with its children"
                       : "object without a numeric position; skipped with its children",
              true);
        continue;
      }
      addObject(object, scenes[room], -1);
    }
  }

  // Support and scene types.
  for (CorpusScene& scene : scenes) {
    inferSupport(scene);
    scene.scene_type = roomSceneType(scene.room_name);
    if (scene.scene_type.empty()) {
      std::vector<std::string> labels;
      for (const CorpusObject& o : scene.objects) labels.push_back(o.label);
      scene.scene_type = inferSceneType(labels);
      scene.scene_type_inferred = true;
    }
    out.push_back(std::move(scene));
  }
  return true;
}

}  // namespace

kb::Result<ProcthorAssets> ProcthorAssets::parse(const std::string& json_text,
                                                 const std::string& file) {
  const json db = json::parse(json_text, nullptr, /*allow_exceptions=*/false);
  if (db.is_discarded()) return kb::fail(file + ": the ProcTHOR asset database is not valid JSON");
  if (!db.is_object()) {
    return kb::fail(file +
                    ": the ProcTHOR asset database should be an object of objectType -> "
                    "asset list");
  }
  ProcthorAssets assets;
  for (const auto& [object_type, list] : db.items()) {
    if (!list.is_array()) {
      ++assets.skipped_;
      continue;
    }
    for (const json& entry : list) {
      const std::string id = stringAt(entry, "assetId");
      const auto box = vec3At(entry, "boundingBox");
      if (id.empty() || !box || box->x < 0 || box->y < 0 || box->z < 0) {
        ++assets.skipped_;
        continue;
      }
      const std::string type = stringAt(entry, "objectType");
      assets.assets_[id] = {type.empty() ? object_type : type, *box};
    }
  }
  return assets;
}

kb::Result<ProcthorAssets> ProcthorAssets::load(const std::string& asset_database_json) {
  std::ifstream in(asset_database_json, std::ios::binary);
  if (!in) return kb::fail("cannot open ProcTHOR asset database '" + asset_database_json + "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse(buffer.str(), asset_database_json);
}

const ProcthorAsset* ProcthorAssets::find(const std::string& asset_id) const {
  auto it = assets_.find(asset_id);
  return it == assets_.end() ? nullptr : &it->second;
}

std::vector<CorpusScene> readProcthorJsonl(const std::string& text, const std::string& file,
                                           const ProcthorAssets& assets, ImportIssues& issues) {
  std::vector<CorpusScene> scenes;
  int line = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    const size_t nl = text.find('\n', pos);
    const size_t end = nl == std::string::npos ? text.size() : nl;
    ++line;
    const std::string_view body(text.data() + pos, end - pos);
    pos = end + 1;
    if (body.find_first_not_of(" \t\r") == std::string_view::npos) continue;

    const json house = json::parse(body, nullptr, /*allow_exceptions=*/false);
    if (house.is_discarded()) {
      issues.push_back({file, "", line, "not valid JSON; house skipped", true});
      continue;
    }
    HouseReader reader(file, line, assets, issues);
    try {
      reader.read(house, scenes);
    } catch (const json::exception& e) {
      issues.push_back({file, "", line,
                        std::string("unexpected house layout (") + e.what() + "); house skipped",
                        true});
    }
  }
  return scenes;
}

kb::Result<std::vector<CorpusScene>> readProcthorHouses(const std::string& jsonl_gz_path,
                                                        const ProcthorAssets& assets,
                                                        ImportIssues& issues) {
  kb::Result<std::string> text = inflateFile(jsonl_gz_path);
  if (!text) return text.error();
  return readProcthorJsonl(*text, jsonl_gz_path, assets, issues);
}

}  // namespace kbuild
