// readSceneJson(), readSceneJsonFolder(): nlohmann_json parses the text; validation is by hand
// in three passes over the "objects" array: each object's own fields, then the support
// references (ids to indices, unknown ids, cycles, parents that were skipped), then the output
// with indices renumbered over the kept objects. The JSON library keeps no source positions,
// so a second, tiny scan of the (already valid) text finds the line of each object, and a SAX
// pass over a malformed text finds the byte offset of the error.
#include "kbuild/scene_json_reader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>
#include <utility>
#include <variant>

namespace kbuild {

namespace {

using nlohmann::json;

constexpr const char* kFloor = "floor";
constexpr const char* kWall = "wall";
constexpr const char* kCeiling = "ceiling";

// ---------------------------------------------------------------------------------------------
// Positions in the text.

/// 1-based line and column of a 0-based byte offset.
std::pair<int, int> lineAndColumn(std::string_view text, size_t offset) {
  offset = std::min(offset, text.size());
  int line = 1;
  size_t line_start = 0;
  for (size_t i = 0; i < offset; ++i) {
    if (text[i] == '\n') {
      ++line;
      line_start = i + 1;
    }
  }
  return {line, static_cast<int>(offset - line_start) + 1};
}

/// Line (1-based) of the first character of each element of the array that is the value of
/// `key` in the top-level object (the last such key, as the parser keeps the last).
/// Precondition: `text` is valid JSON.
std::vector<int> topLevelArrayElementLines(std::string_view text, std::string_view key) {
  std::vector<int> lines;
  int line = 1, depth = 0;
  bool in_target = false, want_element = false, key_matches = false;
  std::string last_string;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      continue;
    }
    if (c == ' ' || c == '\t' || c == '\r') continue;
    if (in_target && depth == 2 && want_element && c != ']') {
      lines.push_back(line);
      want_element = false;
    }
    switch (c) {
      case '"': {
        std::string content;
        size_t j = i + 1;
        for (; j < text.size() && text[j] != '"'; ++j) {
          if (text[j] == '\\') {
            ++j;
            continue;
          }
          content += text[j];
        }
        i = j;
        if (depth == 1) last_string = std::move(content);
        break;
      }
      case ':':
        if (depth == 1) key_matches = last_string == key;
        break;
      case '{':
      case '[':
        ++depth;
        if (c == '[' && depth == 2 && key_matches) {
          in_target = true;
          want_element = true;
          lines.clear();
        }
        key_matches = false;
        break;
      case '}':
      case ']':
        --depth;
        if (depth < 2) in_target = false;
        break;
      case ',':
        if (in_target && depth == 2) want_element = true;
        if (depth == 1) key_matches = false;
        break;
      default:
        break;  // numbers and literals
    }
  }
  return lines;
}

/// A SAX consumer that only records where and why parsing failed.
class ErrorLocator : public nlohmann::json_sax<json> {
 public:
  bool null() override { return true; }
  bool boolean(bool) override { return true; }
  bool number_integer(number_integer_t) override { return true; }
  bool number_unsigned(number_unsigned_t) override { return true; }
  bool number_float(number_float_t, const string_t&) override { return true; }
  bool string(string_t&) override { return true; }
  bool binary(binary_t&) override { return true; }
  bool start_object(std::size_t) override { return true; }
  bool key(string_t&) override { return true; }
  bool end_object() override { return true; }
  bool start_array(std::size_t) override { return true; }
  bool end_array() override { return true; }
  bool parse_error(std::size_t position, const std::string&, const json::exception& ex) override {
    position_ = position;
    message_ = ex.what();
    return false;
  }

  /// Characters read when the error was found (1-based position of the offending one).
  size_t position() const { return position_; }
  /// The library's message without its "[json.exception...] parse error at ...: " prefix.
  std::string message() const {
    std::string what = message_;
    const size_t bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    const size_t colon = what.find(": ", what.find("column"));
    if (what.rfind("parse error", 0) == 0 && colon != std::string::npos)
      what = what.substr(colon + 2);
    return what;
  }

 private:
  size_t position_ = 0;
  std::string message_;
};

// ---------------------------------------------------------------------------------------------
// Field readers: each returns an empty string on success, else what the field must be.

std::string readFiniteNumber(const json& value, double& out) {
  if (!value.is_number()) return "must be a number";
  out = value.get<double>();
  if (!std::isfinite(out)) return "must be a finite number";
  return {};
}

/// An array of exactly `n` finite numbers.
std::string readNumbers(const json& value, size_t n, double* out) {
  if (!value.is_array() || value.size() != n) {
    return "must be an array of " + std::to_string(n) + " numbers";
  }
  for (size_t i = 0; i < n; ++i) {
    if (std::string why = readFiniteNumber(value[i], out[i]); !why.empty()) {
      return "element " + std::to_string(i) + " " + why;
    }
  }
  return {};
}

/// A non-negative integer no larger than `max`.
std::string readIndex(const json& value, long long max, int& out) {
  if (!value.is_number_integer()) return "must be an integer >= 0";
  if (!value.is_number_unsigned()) return "must be >= 0";
  const auto n = value.get<unsigned long long>();
  if (n > static_cast<unsigned long long>(max)) {
    return "must be at most " + std::to_string(max) + " (got " + std::to_string(n) + ")";
  }
  out = static_cast<int>(n);
  return {};
}

std::string readNonEmptyString(const json& value, std::string& out) {
  if (!value.is_string()) return "must be a string";
  out = value.get<std::string>();
  if (out.empty()) return "must not be empty";
  return {};
}

const json* findField(const json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

const std::set<std::string>& topLevelFields() {
  static const std::set<std::string> fields = {"format",     "version",    "id",
                                               "scene_type", "room",       "objects",
                                               "camera",     "provenance", "warnings"};
  return fields;
}
const std::set<std::string>& roomFields() {
  static const std::set<std::string> fields = {"name", "polygon", "height_m"};
  return fields;
}
const std::set<std::string>& objectFields() {
  static const std::set<std::string> fields = {"id",         "category",   "label",   "model_id",
                                               "attributes", "position_m", "yaw_rad", "size_m",
                                               "has_front",  "support",    "tint",    "credit"};
  return fields;
}
const std::set<std::string>& supportFields() {
  static const std::set<std::string> fields = {"parent", "surface", "attachment", "wall"};
  return fields;
}
const std::set<std::string>& cameraFields() {
  static const std::set<std::string> fields = {"position", "target", "up", "fov_deg"};
  return fields;
}

// ---------------------------------------------------------------------------------------------
// The room.

double signedArea(const kb::Polygon2& polygon) {
  double twice = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const kb::Vec2& a = polygon[i];
    const kb::Vec2& b = polygon[(i + 1) % polygon.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return twice / 2;
}

double orient(kb::Vec2 a, kb::Vec2 b, kb::Vec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

/// True when the closed segments ab and cd share a point.
bool segmentsTouch(kb::Vec2 a, kb::Vec2 b, kb::Vec2 c, kb::Vec2 d) {
  const double o1 = orient(a, b, c), o2 = orient(a, b, d), o3 = orient(c, d, a),
               o4 = orient(c, d, b);
  auto within = [](kb::Vec2 p, kb::Vec2 q, kb::Vec2 r) {  // r on the line pq: inside its box?
    return std::min(p.x, q.x) <= r.x && r.x <= std::max(p.x, q.x) && std::min(p.y, q.y) <= r.y &&
           r.y <= std::max(p.y, q.y);
  };
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) {
    return true;
  }
  return (o1 == 0 && within(a, b, c)) || (o2 == 0 && within(a, b, d)) ||
         (o3 == 0 && within(c, d, a)) || (o4 == 0 && within(c, d, b));
}

/// Reads "room" into the scene; returns what is wrong, or empty.
std::string readRoom(const json& room, CorpusScene& scene, bool& reversed,
                     std::vector<std::string>& unknown) {
  if (!room.is_object()) return "field 'room' must be an object with \"polygon\" and \"height_m\"";
  for (const auto& [key, value] : room.items()) {
    if (!roomFields().count(key)) unknown.push_back("room." + key);
  }
  if (const json* name = findField(room, "name")) {
    if (!name->is_string()) return "field 'room.name' must be a string";
    scene.room_name = name->get<std::string>();
  }
  const json* polygon = findField(room, "polygon");
  if (!polygon) return "field 'room.polygon' is missing; give the floor outline as [[x, y], ...]";
  if (!polygon->is_array() || polygon->size() < 3) {
    return "field 'room.polygon' must be an array of at least 3 points [x, y] (metres)";
  }
  for (size_t i = 0; i < polygon->size(); ++i) {
    double xy[2];
    if (std::string why = readNumbers((*polygon)[i], 2, xy); !why.empty()) {
      return "field 'room.polygon[" + std::to_string(i) + "]' " + why;
    }
    scene.room_polygon.push_back({xy[0], xy[1]});
  }
  const kb::Polygon2& points = scene.room_polygon;
  const size_t n = points.size();
  for (size_t i = 0; i < n; ++i) {
    const kb::Vec2 a = points[i], b = points[(i + 1) % n];
    if (std::hypot(b.x - a.x, b.y - a.y) < 1e-6) {
      return "field 'room.polygon': points " + std::to_string(i) + " and " +
             std::to_string((i + 1) % n) + " are the same point";
    }
  }
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segmentsTouch(points[i], points[(i + 1) % n], points[j], points[(j + 1) % n])) {
        return "field 'room.polygon': edges " + std::to_string(i) + " and " + std::to_string(j) +
               " cross; the outline must be a simple polygon";
      }
    }
  }
  const double area = signedArea(points);
  if (std::abs(area) < 1e-6) return "field 'room.polygon' encloses no area";
  reversed = area < 0;
  if (reversed) std::reverse(scene.room_polygon.begin(), scene.room_polygon.end());

  const json* height = findField(room, "height_m");
  if (!height) return "field 'room.height_m' is missing; give the ceiling height in metres";
  if (std::string why = readFiniteNumber(*height, scene.room_height_m); !why.empty()) {
    return "field 'room.height_m' " + why + " (metres)";
  }
  if (scene.room_height_m <= 0) return "field 'room.height_m' must be > 0 (metres)";
  return {};
}

/// What is wrong with a camera, or empty.
std::string checkCamera(const json& camera, std::vector<std::string>& unknown) {
  if (!camera.is_object()) return "must be an object with \"position\" and \"target\"";
  for (const auto& [key, value] : camera.items()) {
    if (!cameraFields().count(key)) unknown.push_back("camera." + key);
  }
  double position[3], target[3], up[3] = {0, 0, 1};
  const json* p = findField(camera, "position");
  const json* t = findField(camera, "target");
  if (!p) return "field 'camera.position' is missing";
  if (!t) return "field 'camera.target' is missing";
  if (std::string why = readNumbers(*p, 3, position); !why.empty())
    return "field 'camera.position' " + why;
  if (std::string why = readNumbers(*t, 3, target); !why.empty())
    return "field 'camera.target' " + why;
  if (position[0] == target[0] && position[1] == target[1] && position[2] == target[2]) {
    return "fields 'camera.position' and 'camera.target' are the same point";
  }
  if (const json* u = findField(camera, "up")) {
    if (std::string why = readNumbers(*u, 3, up); !why.empty()) return "field 'camera.up' " + why;
    if (up[0] == 0 && up[1] == 0 && up[2] == 0) return "field 'camera.up' must not be zero";
  }
  if (const json* fov = findField(camera, "fov_deg")) {
    double degrees = 0;
    if (std::string why = readFiniteNumber(*fov, degrees); !why.empty())
      return "field 'camera.fov_deg' " + why;
    if (degrees <= 0 || degrees >= 180) return "field 'camera.fov_deg' must be in (0, 180) degrees";
  }
  return {};
}

// ---------------------------------------------------------------------------------------------
// Objects.

struct ParsedObject {
  CorpusObject object;
  std::string entry;    ///< "objects[3] \"desk-1\"" for messages.
  std::string id;       ///< Empty when unreadable.
  std::string parent;   ///< Support parent as written; empty when unreadable.
  bool usable = false;  ///< All own fields are valid.
  bool object_parent = false;
};

/// Reads one element of "objects". Reports through `report(message, skipped)`.
template <typename Report>
ParsedObject readObject(const json& element, size_t index, int line, size_t wall_count,
                        Report&& report_issue) {
  ParsedObject parsed;
  parsed.entry = "objects[" + std::to_string(index) + "]";
  parsed.object.line = line;
  bool bad = false;
  auto report = [&](const std::string& message, bool skipped) {
    report_issue(parsed.entry, line, message, skipped);
    bad = bad || skipped;
  };
  auto field_problem = [&](const std::string& field, const std::string& why) {
    report("field '" + field + "' " + why, true);
  };
  if (!element.is_object()) {
    report("is not an object", true);
    return parsed;
  }

  // Identity.
  if (const json* id = findField(element, "id")) {
    if (std::string why = readNonEmptyString(*id, parsed.id); !why.empty()) {
      parsed.id.clear();
      field_problem("id", why);
    } else {
      parsed.entry += " \"" + parsed.id + "\"";
      if (parsed.id == kFloor || parsed.id == kWall || parsed.id == kCeiling) {
        field_problem("id", "must not be \"" + parsed.id + "\", which names a room support");
      }
    }
  } else {
    field_problem("id", "is missing");
  }
  for (const auto& [key, value] : element.items()) {
    if (!objectFields().count(key)) report("unknown field '" + key + "' ignored", false);
  }
  CorpusObject& object = parsed.object;
  if (const json* category = findField(element, "category")) {
    if (std::string why = readNonEmptyString(*category, object.category); !why.empty()) {
      field_problem("category", why);
    }
  } else {
    field_problem("category", "is missing");
  }
  object.label = object.category;
  if (const json* label = findField(element, "label")) {
    if (std::string why = readNonEmptyString(*label, object.label); !why.empty()) {
      field_problem("label", why);
    }
  }
  if (const json* model = findField(element, "model_id"); model && !model->is_null()) {
    if (std::string why = readNonEmptyString(*model, object.model_id); !why.empty()) {
      field_problem("model_id", why + " or null");
    }
  }
  if (const json* attributes = findField(element, "attributes")) {
    const bool strings =
        attributes->is_array() && std::all_of(attributes->begin(), attributes->end(),
                                              [](const json& a) { return a.is_string(); });
    if (!strings) {
      field_problem("attributes", "must be an array of strings");
    } else {
      for (const json& a : *attributes) {
        if (!a.get_ref<const std::string&>().empty())
          object.attributes.push_back(a.get<std::string>());
      }
    }
  }

  // Pose and extent.
  if (const json* position = findField(element, "position_m")) {
    double xyz[3];
    if (std::string why = readNumbers(*position, 3, xyz); !why.empty()) {
      field_problem("position_m", why + " [x, y, z] (metres, world frame)");
    } else {
      object.position_m = {xyz[0], xyz[1], xyz[2]};
    }
  } else {
    field_problem("position_m", "is missing");
  }
  if (const json* yaw = findField(element, "yaw_rad")) {
    if (std::string why = readFiniteNumber(*yaw, object.yaw_rad); !why.empty()) {
      field_problem("yaw_rad", why + " (radians about +Z)");
    }
  } else {
    field_problem("yaw_rad", "is missing");
  }
  if (const json* size = findField(element, "size_m")) {
    double whd[3];
    if (std::string why = readNumbers(*size, 3, whd); !why.empty()) {
      field_problem("size_m", why + " [width, depth, height] (metres)");
    } else if (whd[0] <= 0 || whd[1] <= 0 || whd[2] <= 0) {
      field_problem("size_m", "must be > 0 in every dimension");
    } else {
      object.size_m = {whd[0], whd[1], whd[2]};
    }
  } else {
    field_problem("size_m", "is missing");
  }
  if (const json* front = findField(element, "has_front")) {
    if (!front->is_boolean()) {
      field_problem("has_front", "must be true or false");
    } else {
      object.has_orientation = front->get<bool>();
    }
  }

  // Support.
  const json* support = findField(element, "support");
  if (!support) {
    field_problem("support", "is missing");
  } else if (!support->is_object()) {
    field_problem("support", "must be an object with a \"parent\"");
  } else {
    for (const auto& [key, value] : support->items()) {
      if (!supportFields().count(key)) report("unknown field 'support." + key + "' ignored", false);
    }
    if (const json* parent = findField(*support, "parent")) {
      if (std::string why = readNonEmptyString(*parent, parsed.parent); !why.empty()) {
        field_problem("support.parent", why + ": \"floor\", \"wall\", \"ceiling\" or an object id");
        parsed.parent.clear();
      }
    } else {
      field_problem("support.parent", "is missing");
    }
    const std::string& parent = parsed.parent;
    if (parent == kFloor) {
      object.support = SupportKind::Floor;
    } else if (parent == kWall) {
      object.support = SupportKind::Wall;
      object.attachment = kb::Side::Back;
    } else if (parent == kCeiling) {
      object.support = SupportKind::Ceiling;
      object.attachment = kb::Side::Top;
    } else if (!parent.empty()) {
      object.support = SupportKind::Object;
      parsed.object_parent = true;
    }
    if (const json* surface = findField(*support, "surface"); surface && !surface->is_null()) {
      int index = 0;
      if (std::string why = readIndex(*surface, 1000, index); !why.empty()) {
        field_problem("support.surface", why + " or null");
      } else if (!parent.empty() && !parsed.object_parent) {
        report("field 'support.surface' ignored: only an object parent has support surfaces",
               false);
      }
    }
    if (const json* attachment = findField(*support, "attachment")) {
      const std::optional<kb::Side> side =
          attachment->is_string() ? kb::sideFromName(attachment->get<std::string>()) : std::nullopt;
      if (!side) {
        field_problem(
            "support.attachment",
            "must be one of \"bottom\", \"top\", \"front\", \"back\", \"left\", \"right\"");
      } else {
        object.attachment = *side;
      }
    }
    if (const json* wall = findField(*support, "wall"); wall && !wall->is_null()) {
      int index = 0;
      if (parent != kWall) {
        field_problem("support.wall", "is only allowed with parent \"wall\"");
      } else if (std::string why = readIndex(*wall, static_cast<long long>(wall_count) - 1, index);
                 !why.empty()) {
        field_problem("support.wall", why + " (an edge of room.polygon, from point i to i + 1)");
      }
    }
  }
  parsed.usable = !bad;
  return parsed;
}

struct SceneFailure {
  int line = 0;
  std::string message;
};

using SceneOrFailure = std::variant<CorpusScene, SceneFailure>;

SceneOrFailure readScene(std::string_view text, const std::string& file, ImportIssues& issues) {
  // Parse.
  json root = json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (root.is_discarded()) {
    ErrorLocator locator;
    json::sax_parse(text.begin(), text.end(), &locator);
    const size_t offset = locator.position() == 0 ? 0 : locator.position() - 1;
    const auto [line, column] = lineAndColumn(text, offset);
    return SceneFailure{line, "malformed JSON at column " + std::to_string(column) + " (byte " +
                                  std::to_string(offset) + "): " + locator.message()};
  }
  if (!root.is_object()) return SceneFailure{0, "the top level must be a JSON object"};

  // Scene fields.
  const json* format = findField(root, "format");
  if (!format || !format->is_string() || format->get<std::string>() != kSceneJsonFormat) {
    return SceneFailure{0, std::string("field 'format' must be \"") + kSceneJsonFormat +
                               "\"; this is not a scene file of this project"};
  }
  const json* version = findField(root, "version");
  if (!version) return SceneFailure{0, "field 'version' is missing; this reader reads version 1"};
  if (!version->is_number_integer() || version->get<long long>() != kSceneJsonVersion) {
    return SceneFailure{0, "field 'version' is " + version->dump() +
                               "; this reader reads only version " +
                               std::to_string(kSceneJsonVersion)};
  }
  CorpusScene scene;
  scene.source_path = file;
  scene.corpus = kSceneJsonCorpus;
  auto scene_string = [&](const char* key, std::string& out) -> std::string {
    const json* value = findField(root, key);
    if (!value) return std::string("field '") + key + "' is missing";
    if (std::string why = readNonEmptyString(*value, out); !why.empty()) {
      return std::string("field '") + key + "' " + why;
    }
    return {};
  };
  if (std::string why = scene_string("id", scene.id); !why.empty()) return SceneFailure{0, why};
  if (std::string why = scene_string("scene_type", scene.scene_type); !why.empty()) {
    return SceneFailure{0, why + " (office, bedroom, ... or \"unknown\")"};
  }
  auto report = [&](const std::string& entry, int line, const std::string& message, bool skipped) {
    issues.push_back({file, entry, line, message, skipped});
  };
  std::vector<std::string> unknown;
  for (const auto& [key, value] : root.items()) {
    if (!topLevelFields().count(key)) unknown.push_back(key);
  }
  const json* room = findField(root, "room");
  if (!room) return SceneFailure{0, "field 'room' is missing"};
  bool reversed = false;
  if (std::string why = readRoom(*room, scene, reversed, unknown); !why.empty()) {
    return SceneFailure{0, why};
  }
  if (reversed) report("room", 0, "room.polygon is clockwise; read reversed", false);
  if (const json* camera = findField(root, "camera")) {
    if (std::string why = checkCamera(*camera, unknown); !why.empty()) {
      report("camera", 0, why + "; camera ignored", false);
    }
  }
  if (const json* provenance = findField(root, "provenance");
      provenance && !provenance->is_object()) {
    report("provenance", 0, "must be an object; ignored", false);
  }
  if (const json* warnings = findField(root, "warnings")) {
    const bool strings =
        warnings->is_array() && std::all_of(warnings->begin(), warnings->end(),
                                            [](const json& w) { return w.is_string(); });
    if (!strings) report("warnings", 0, "must be an array of strings; ignored", false);
  }
  for (const std::string& key : unknown) {
    report("", 0, "unknown field '" + key + "' ignored", false);
  }
  const json* objects = findField(root, "objects");
  if (!objects || !objects->is_array()) {
    return SceneFailure{0, "field 'objects' must be an array of objects"};
  }

  // Pass 1: each object's own fields.
  const std::vector<int> lines = topLevelArrayElementLines(text, "objects");
  std::vector<ParsedObject> parsed;
  parsed.reserve(objects->size());
  for (size_t i = 0; i < objects->size(); ++i) {
    const int line = i < lines.size() ? lines[i] : 0;
    parsed.push_back(readObject((*objects)[i], i, line, scene.room_polygon.size(), report));
  }

  // Pass 2: ids to indices, then the support references.
  const size_t n = parsed.size();
  std::map<std::string, size_t> index_of;
  for (size_t i = 0; i < n; ++i) {
    ParsedObject& object = parsed[i];
    if (object.id.empty()) continue;
    const auto [it, inserted] = index_of.emplace(object.id, i);
    if (!inserted && object.usable) {
      report(object.entry, object.object.line,
             "field 'id': \"" + object.id + "\" is already used by objects[" +
                 std::to_string(it->second) + "]",
             true);
      object.usable = false;
    }
  }
  std::vector<int> parent_of(n, -1);
  for (size_t i = 0; i < n; ++i) {
    ParsedObject& object = parsed[i];
    if (!object.object_parent) continue;
    const auto it = index_of.find(object.parent);
    if (it != index_of.end()) {
      parent_of[i] = static_cast<int>(it->second);
    } else if (object.usable) {
      report(object.entry, object.object.line,
             "field 'support.parent': \"" + object.parent +
                 "\" names no object in this scene; use \"floor\", \"wall\", \"ceiling\" or an "
                 "object id",
             true);
      object.usable = false;
    }
  }
  // Cycles: every object has at most one parent, so walking up from each object either ends or
  // comes back to an object on the current walk.
  std::vector<char> state(n, 0);  // 0 unseen, 1 on the current walk, 2 finished
  std::vector<char> in_cycle(n, 0);
  for (size_t start = 0; start < n; ++start) {
    std::vector<int> walk;
    int current = static_cast<int>(start);
    while (current >= 0 && state[current] == 0) {
      state[current] = 1;
      walk.push_back(current);
      current = parent_of[current];
    }
    if (current >= 0 && state[current] == 1) {
      const auto first = std::find(walk.begin(), walk.end(), current);
      std::string chain;
      for (auto it = first; it != walk.end(); ++it) chain += "\"" + parsed[*it].id + "\" -> ";
      chain += "\"" + parsed[current].id + "\"";
      for (auto it = first; it != walk.end(); ++it) {
        in_cycle[*it] = 1;
        if (parsed[*it].usable) {
          report(parsed[*it].entry, parsed[*it].object.line,
                 "field 'support.parent': support cycle " + chain +
                     "; an object cannot rest on itself or on its own children",
                 true);
          parsed[*it].usable = false;
        }
      }
    }
    for (int visited : walk) state[visited] = 2;
  }
  // An object is kept when it is usable and its parent, if an object, is kept. Parents are
  // decided first (the graph is acyclic now), by walking up and deciding on the way back.
  std::vector<int> kept(n, -1);  // -1 undecided, 0 no, 1 yes
  for (size_t start = 0; start < n; ++start) {
    std::vector<int> walk;
    int current = static_cast<int>(start);
    while (current >= 0 && kept[current] < 0) {
      walk.push_back(current);
      if (!parsed[current].usable || in_cycle[current]) break;
      current = parent_of[current];
    }
    for (auto it = walk.rbegin(); it != walk.rend(); ++it) {
      ParsedObject& object = parsed[*it];
      const int parent = parent_of[*it];
      const bool parent_ok = !object.object_parent || (parent >= 0 && kept[parent] == 1);
      if (object.usable && !in_cycle[*it] && !parent_ok) {
        report(object.entry, object.object.line,
               "field 'support.parent': \"" + object.parent +
                   "\" was skipped, so this object "
                   "has no support",
               true);
        object.usable = false;
      }
      kept[*it] = object.usable && !in_cycle[*it] && parent_ok ? 1 : 0;
    }
  }

  // Pass 3: the kept objects, parents renumbered.
  std::vector<int> new_index(n, -1);
  int next_index = 0;
  for (size_t i = 0; i < n; ++i) {
    if (kept[i] == 1) new_index[i] = next_index++;
  }
  for (size_t i = 0; i < n; ++i) {
    if (kept[i] != 1) continue;
    CorpusObject object = std::move(parsed[i].object);
    if (object.support == SupportKind::Object) object.support_parent = new_index[parent_of[i]];
    scene.objects.push_back(std::move(object));
  }
  if (n == 0) return SceneFailure{0, "field 'objects' is empty; a scene needs at least one object"};
  if (scene.objects.empty()) {
    return SceneFailure{0, "none of its " + std::to_string(n) +
                               " objects is usable (see the issues about them); scene skipped"};
  }
  return scene;
}

std::string withLocation(const std::string& file, int line, const std::string& message) {
  return file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message;
}

std::string lowerCase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

kb::Result<CorpusScene> readSceneJson(std::string_view text, const std::string& file,
                                      ImportIssues& issues) {
  try {
    SceneOrFailure result = readScene(text, file, issues);
    if (auto* failure = std::get_if<SceneFailure>(&result)) {
      return kb::fail(withLocation(file, failure->line, failure->message));
    }
    return std::get<CorpusScene>(std::move(result));
  } catch (const std::exception& e) {
    return kb::fail(file + ": cannot read the scene: " + e.what());
  }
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
    try {
      SceneOrFailure result = readScene(text, file, issues);
      if (auto* failure = std::get_if<SceneFailure>(&result)) {
        issues.push_back({file, "", failure->line, failure->message, true});
        continue;
      }
      CorpusScene scene = std::get<CorpusScene>(std::move(result));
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
    } catch (const std::exception& e) {
      issues.push_back({file, "", 0, std::string("cannot read the scene: ") + e.what(), true});
    }
  }
  return scenes;
}

}  // namespace kbuild
