// The scene codec of scene_json.h over nlohmann_json.
//
// Writing builds an ordered_json tree (keys in schema order) and prints it with a small printer
// of its own, so that vectors and polygon points stay on one line. Reading parses the text,
// then walks the tree by hand in three passes over "objects": each object's own fields, then
// the support references (duplicate ids, unknown parents, cycles, parents left out), then the
// kept objects. Every problem goes through one Reporter, which applies the ReadPolicy. The JSON
// library keeps no source positions, so a tiny scan of the (valid) text finds each object's
// line, and a SAX pass over a malformed text finds where the error is.
#include "kb/scene_json.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <utility>

#include "kb/polygon.h"

namespace kb {

namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kFloor = "floor";
constexpr const char* kWall = "wall";
constexpr const char* kCeiling = "ceiling";

// ---------------------------------------------------------------------------------------------
// The field list: every key the format knows, per object kind.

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
  static const std::set<std::string> fields = {"id",         "category", "label",     "model_id",
                                               "attributes", "tint",     "credit",    "position_m",
                                               "yaw_rad",    "size_m",   "has_front", "support"};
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
const std::set<std::string>& tintFields() {
  static const std::set<std::string> fields = {"colour", "material", "rgb"};
  return fields;
}
const std::set<std::string>& creditFields() {
  static const std::set<std::string> fields = {"model", "creator", "license"};
  return fields;
}

bool isRoomSupport(const std::string& parent) {
  return parent == kFloor || parent == kWall || parent == kCeiling;
}

Side defaultAttachment(const std::string& parent) {
  if (parent == kWall) return Side::Back;
  if (parent == kCeiling) return Side::Top;
  return Side::Bottom;
}

// ---------------------------------------------------------------------------------------------
// Writing

double rounded(double v) {
  const double r = std::round(v * 1e4) / 1e4;
  return r == 0 ? 0.0 : r;  // no "-0"
}

Json number(double v) {
  const double r = rounded(v);
  if (std::abs(r) < 1e15 && r == std::floor(r)) return Json(static_cast<long long>(r));
  return Json(r);
}

Json vec3(Vec3 v) { return Json::array({number(v.x), number(v.y), number(v.z)}); }

bool isFlat(const Json& j) {
  if (!j.is_array()) return false;
  for (const Json& e : j) {
    if (e.is_object()) return false;
    if (e.is_array()) {
      for (const Json& f : e)
        if (f.is_structured()) return false;
    }
  }
  return true;
}

void print(const Json& j, int indent, std::string& out) {
  const std::string pad(static_cast<size_t>(indent), ' ');
  if (j.is_object() && j.empty()) {
    out += "{}";
  } else if (j.is_object()) {
    out += "{\n";
    size_t i = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++i) {
      out += pad + "  " + Json(it.key()).dump() + ": ";
      print(it.value(), indent + 2, out);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += pad + "}";
  } else if (j.is_array() && !isFlat(j)) {
    out += "[\n";
    for (size_t i = 0; i < j.size(); ++i) {
      out += pad + "  ";
      print(j[i], indent + 2, out);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += pad + "]";
  } else if (j.is_array()) {
    out += "[";
    for (size_t i = 0; i < j.size(); ++i) {
      if (i > 0) out += ", ";
      if (j[i].is_array()) {
        print(j[i], indent, out);
      } else {
        out += j[i].dump();
      }
    }
    out += "]";
  } else {
    out += j.dump(-1, ' ', false, Json::error_handler_t::replace);
  }
}

Json supportJson(const SceneObject& object) {
  Json support;
  support["parent"] = object.support_parent;
  if (!isRoomSupport(object.support_parent) && object.support_surface >= 0) {
    support["surface"] = object.support_surface;
  }
  if (object.attachment != defaultAttachment(object.support_parent)) {
    support["attachment"] = sideName(object.attachment);
  }
  if (object.support_parent == kWall && object.wall_index >= 0) support["wall"] = object.wall_index;
  return support;
}

Json objectJson(const SceneObject& object) {
  Json j;
  j["id"] = object.id;
  j["category"] = object.category;
  if (!object.label.empty() && object.label != object.category) j["label"] = object.label;
  if (!object.model_id.empty()) j["model_id"] = object.model_id;
  if (!object.attributes.empty()) j["attributes"] = object.attributes;
  if (!object.tint_colour.empty() || !object.tint_material.empty()) {
    Json tint;
    if (!object.tint_colour.empty()) tint["colour"] = object.tint_colour;
    if (!object.tint_material.empty()) tint["material"] = object.tint_material;
    tint["rgb"] = Json::array(
        {number(object.tint_rgb[0]), number(object.tint_rgb[1]), number(object.tint_rgb[2])});
    j["tint"] = std::move(tint);
  }
  if (!object.creator.empty() || !object.license.empty()) {
    Json credit;
    if (!object.model_name.empty()) credit["model"] = object.model_name;
    if (!object.creator.empty()) credit["creator"] = object.creator;
    if (!object.license.empty()) credit["license"] = object.license;
    j["credit"] = std::move(credit);
  }
  j["position_m"] = vec3(object.position_m);
  j["yaw_rad"] = number(object.yaw_rad);
  j["size_m"] = vec3(object.size_m);
  if (!object.has_front) j["has_front"] = false;
  j["support"] = supportJson(object);
  return j;
}

Json provenanceJson(const Provenance& p) {
  Json provenance;
  if (!p.text.empty()) provenance["text"] = p.text;
  if (!p.commands.empty()) provenance["commands"] = p.commands;
  if (!p.kb.empty()) provenance["kb"] = p.kb;
  provenance["seed"] = p.seed;
  if (!p.condition.empty()) provenance["condition"] = p.condition;
  if (!p.generator.empty()) provenance["generator"] = p.generator;
  return provenance;
}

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
    if (c == '"') {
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
    } else if (c == ':') {
      if (depth == 1) key_matches = last_string == key;
    } else if (c == '{' || c == '[') {
      ++depth;
      if (c == '[' && depth == 2 && key_matches) {
        in_target = true;
        want_element = true;
        lines.clear();
      }
      key_matches = false;
    } else if (c == '}' || c == ']') {
      --depth;
      if (depth < 2) in_target = false;
    } else if (c == ',') {
      if (in_target && depth == 2) want_element = true;
      if (depth == 1) key_matches = false;
    }
  }
  return lines;
}

/// A SAX consumer that only records where and why parsing failed.
class ErrorLocator : public nlohmann::json_sax<Json> {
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
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::json::exception& ex) override {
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
// Problems and the policy.

/// A scene that cannot be read at all: where in the text and why.
struct SceneFailure {
  int line = 0;
  std::string message;
};

/// Takes every problem the reader finds and applies the policy: notes are issues under both
/// policies; what Lenient ignores or skips is an issue there and the first such is the error
/// under Strict.
class Reporter {
 public:
  Reporter(ReadPolicy policy, SceneIssues& issues) : policy_(policy), issues_(issues) {}

  void note(const std::string& where, int line, const std::string& message) {
    issues_.push_back({where, line, message, false});
  }
  /// Something Lenient drops and goes on: `message` says what is wrong.
  void ignored(const std::string& where, int line, const std::string& message) {
    if (policy_ == ReadPolicy::Strict) return fail(where, line, message);
    issues_.push_back({where, line, message + "; ignored", false});
  }
  void unknownField(const std::string& where, int line, const std::string& field) {
    if (policy_ == ReadPolicy::Strict) {
      return fail(where, line,
                  "unknown field '" + field +
                      "'; the scene format has no such field (see docs/scene_format.md)");
    }
    issues_.push_back({where, line, "unknown field '" + field + "' ignored", false});
  }
  /// The object named by `where` cannot be used.
  void skip(const std::string& where, int line, const std::string& message) {
    if (policy_ == ReadPolicy::Strict) return fail(where, line, message);
    issues_.push_back({where, line, message, true});
  }
  /// The first problem Strict refuses the scene for.
  const std::optional<SceneIssue>& fatal() const { return fatal_; }

 private:
  void fail(const std::string& where, int line, const std::string& message) {
    if (!fatal_) fatal_ = SceneIssue{where, line, message, true};
  }

  ReadPolicy policy_;
  SceneIssues& issues_;
  std::optional<SceneIssue> fatal_;
};

// ---------------------------------------------------------------------------------------------
// Field readers: each returns an empty string on success, else what the field must be.

std::string readFiniteNumber(const Json& value, double& out) {
  if (!value.is_number()) return "must be a number";
  out = value.get<double>();
  if (!std::isfinite(out)) return "must be a finite number";
  return {};
}

/// An array of exactly `n` finite numbers.
std::string readNumbers(const Json& value, size_t n, double* out) {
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

std::string readVec3(const Json& value, Vec3& out) {
  double xyz[3];
  if (std::string why = readNumbers(value, 3, xyz); !why.empty()) return why;
  out = {xyz[0], xyz[1], xyz[2]};
  return {};
}

/// A non-negative integer no larger than `max`.
std::string readIndex(const Json& value, long long max, int& out) {
  if (!value.is_number_integer()) return "must be an integer >= 0";
  if (!value.is_number_unsigned()) return "must be >= 0";
  const auto n = value.get<unsigned long long>();
  if (n > static_cast<unsigned long long>(max)) {
    return "must be at most " + std::to_string(max) + " (got " + std::to_string(n) + ")";
  }
  out = static_cast<int>(n);
  return {};
}

std::string readString(const Json& value, std::string& out) {
  if (!value.is_string()) return "must be a string";
  out = value.get<std::string>();
  return {};
}

std::string readNonEmptyString(const Json& value, std::string& out) {
  if (std::string why = readString(value, out); !why.empty()) return why;
  if (out.empty()) return "must not be empty";
  return {};
}

std::string readStrings(const Json& value, std::vector<std::string>& out) {
  const bool strings = value.is_array() && std::all_of(value.begin(), value.end(),
                                                       [](const Json& s) { return s.is_string(); });
  if (!strings) return "must be an array of strings";
  for (const Json& s : value) out.push_back(s.get<std::string>());
  return {};
}

const Json* findField(const Json& object, const char* key) {
  const auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

/// Reports every key of `object` not in `known`, as "<prefix><key>".
void reportUnknown(const Json& object, const std::set<std::string>& known,
                   const std::string& prefix, const std::string& where, int line,
                   Reporter& report) {
  for (auto it = object.begin(); it != object.end(); ++it) {
    if (!known.count(it.key())) report.unknownField(where, line, prefix + it.key());
  }
}

// ---------------------------------------------------------------------------------------------
// The room and the optional parts.

std::string readPolygon(const Json* polygon, Polygon2& out) {
  if (!polygon) return "field 'room.polygon' is missing; give the floor outline as [[x, y], ...]";
  if (!polygon->is_array() || polygon->size() < 3) {
    return "field 'room.polygon' must be an array of at least 3 points [x, y] (metres)";
  }
  for (size_t i = 0; i < polygon->size(); ++i) {
    double xy[2];
    if (std::string why = readNumbers((*polygon)[i], 2, xy); !why.empty()) {
      return "field 'room.polygon[" + std::to_string(i) + "]' " + why;
    }
    out.push_back({xy[0], xy[1]});
  }
  if (std::optional<PolygonProblem> problem = simplicityProblem(out)) {
    return std::string("field 'room.polygon'") +
           (problem->kind == PolygonProblem::Kind::NoArea ? " " : ": ") + describe(*problem);
  }
  return {};
}

/// Reads "room"; returns what is wrong, or empty. `wall_remap` maps each edge index of the file
/// to the edge of the returned (counter-clockwise) polygon.
std::string readRoom(const Json& j, Room& room, std::vector<int>& wall_remap, Reporter& report) {
  if (!j.is_object()) return "field 'room' must be an object with \"polygon\" and \"height_m\"";
  reportUnknown(j, roomFields(), "room.", "", 0, report);
  if (const Json* name = findField(j, "name")) {
    if (!name->is_string()) return "field 'room.name' must be a string";
    room.name = name->get<std::string>();
  }
  if (std::string why = readPolygon(findField(j, "polygon"), room.polygon); !why.empty())
    return why;
  const Json* height = findField(j, "height_m");
  if (!height) return "field 'room.height_m' is missing; give the ceiling height in metres";
  if (std::string why = readFiniteNumber(*height, room.height_m); !why.empty()) {
    return "field 'room.height_m' " + why + " (metres)";
  }
  if (room.height_m <= 0) return "field 'room.height_m' must be > 0 (metres)";

  const int n = static_cast<int>(room.polygon.size());
  wall_remap.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) wall_remap[static_cast<size_t>(i)] = i;
  if (makeCounterClockwise(room.polygon)) {
    // Reversed order p[n-1] ... p[0]: old edge i (p[i] -> p[i+1]) becomes edge n-2-i mod n.
    for (int i = 0; i < n; ++i) wall_remap[static_cast<size_t>(i)] = ((n - 2 - i) % n + n) % n;
    report.note("room", 0, "room.polygon is clockwise; read reversed (wall indices remapped)");
  }
  return {};
}

/// The camera, or what is wrong with it.
std::string readCamera(const Json& j, Camera& camera, Reporter& report) {
  if (!j.is_object()) return "must be an object with \"position\" and \"target\"";
  reportUnknown(j, cameraFields(), "camera.", "camera", 0, report);
  const Json* p = findField(j, "position");
  const Json* t = findField(j, "target");
  if (!p) return "field 'camera.position' is missing";
  if (!t) return "field 'camera.target' is missing";
  if (std::string why = readVec3(*p, camera.position); !why.empty())
    return "field 'camera.position' " + why;
  if (std::string why = readVec3(*t, camera.target); !why.empty())
    return "field 'camera.target' " + why;
  if (length(camera.target - camera.position) == 0) {
    return "fields 'camera.position' and 'camera.target' are the same point";
  }
  if (const Json* u = findField(j, "up")) {
    if (std::string why = readVec3(*u, camera.up); !why.empty()) return "field 'camera.up' " + why;
    if (length(camera.up) == 0) return "field 'camera.up' must not be zero";
  }
  if (const Json* fov = findField(j, "fov_deg")) {
    if (std::string why = readFiniteNumber(*fov, camera.fov_deg); !why.empty()) {
      return "field 'camera.fov_deg' " + why;
    }
    if (camera.fov_deg <= 0 || camera.fov_deg >= 180)
      return "field 'camera.fov_deg' must be in (0, 180) degrees";
  }
  return {};
}

/// Provenance is free-form: known fields of the wrong type are left out.
void readProvenance(const Json& p, Provenance& out, Reporter& report) {
  if (!p.is_object()) return report.ignored("provenance", 0, "must be an object");
  auto text = [&](const char* key, std::string& field) {
    if (const Json* v = findField(p, key); v && v->is_string()) field = v->get<std::string>();
  };
  text("text", out.text);
  text("kb", out.kb);
  text("condition", out.condition);
  text("generator", out.generator);
  if (const Json* seed = findField(p, "seed"); seed && seed->is_number_integer()) {
    out.seed = seed->get<long long>();
  }
  if (const Json* commands = findField(p, "commands"); commands && commands->is_array()) {
    for (const Json& c : *commands)
      if (c.is_string()) out.commands.push_back(c.get<std::string>());
  }
}

/// The optional parts of the top level: camera, provenance, warnings and unknown fields.
void readOptionalParts(const Json& root, Scene& scene, Reporter& report) {
  if (const Json* camera = findField(root, "camera")) {
    Camera c;
    if (std::string why = readCamera(*camera, c, report); !why.empty()) {
      report.note("camera", 0, why + "; camera ignored");
    } else {
      scene.camera = c;
    }
  }
  if (const Json* provenance = findField(root, "provenance")) {
    readProvenance(*provenance, scene.provenance, report);
  }
  if (const Json* warnings = findField(root, "warnings")) {
    std::vector<std::string> messages;
    if (std::string why = readStrings(*warnings, messages); !why.empty()) {
      report.ignored("warnings", 0, why);
    } else {
      scene.warnings = std::move(messages);
    }
  }
  reportUnknown(root, topLevelFields(), "", "", 0, report);
}

// ---------------------------------------------------------------------------------------------
// Objects.

struct ParsedObject {
  SceneObject object;
  std::string entry;    ///< "objects[3] \"desk-1\"" for messages.
  bool usable = false;  ///< All own fields are valid.
  bool object_parent = false;
};

/// Reports a problem with one object's field and marks the object unusable.
class ObjectReport {
 public:
  ObjectReport(ParsedObject& parsed, Reporter& report) : parsed_(parsed), report_(report) {}
  void field(const std::string& name, const std::string& why) {
    problem("field '" + name + "' " + why);
  }
  void problem(const std::string& message) {
    report_.skip(parsed_.entry, parsed_.object.line, message);
    bad_ = true;
  }
  void note(const std::string& message) {
    report_.note(parsed_.entry, parsed_.object.line, message);
  }
  void unknown(const Json& j, const std::set<std::string>& known, const std::string& prefix) {
    reportUnknown(j, known, prefix, parsed_.entry, parsed_.object.line, report_);
  }
  bool bad() const { return bad_; }

 private:
  ParsedObject& parsed_;
  Reporter& report_;
  bool bad_ = false;
};

void readIdentity(const Json& element, ParsedObject& parsed, ObjectReport& report) {
  SceneObject& o = parsed.object;
  if (const Json* id = findField(element, "id")) {
    if (std::string why = readNonEmptyString(*id, o.id); !why.empty()) {
      o.id.clear();
      report.field("id", why);
    } else {
      parsed.entry += " \"" + o.id + "\"";
      if (isRoomSupport(o.id))
        report.field("id", "must not be \"" + o.id + "\", which names a room support");
    }
  } else {
    report.field("id", "is missing");
  }
  report.unknown(element, objectFields(), "");
  if (const Json* category = findField(element, "category")) {
    if (std::string why = readNonEmptyString(*category, o.category); !why.empty())
      report.field("category", why);
  } else {
    report.field("category", "is missing");
  }
  if (const Json* label = findField(element, "label")) {
    if (std::string why = readNonEmptyString(*label, o.label); !why.empty())
      report.field("label", why);
    if (o.label == o.category) o.label.clear();
  }
  if (const Json* model = findField(element, "model_id"); model && !model->is_null()) {
    if (std::string why = readNonEmptyString(*model, o.model_id); !why.empty()) {
      report.field("model_id", why + " or null");
    }
  }
  if (const Json* attributes = findField(element, "attributes")) {
    if (std::string why = readStrings(*attributes, o.attributes); !why.empty())
      report.field("attributes", why);
  }
}

void readTintAndCredit(const Json& element, SceneObject& o, ObjectReport& report) {
  if (const Json* tint = findField(element, "tint")) {
    if (!tint->is_object()) return report.field("tint", "must be an object");
    report.unknown(*tint, tintFields(), "tint.");
    if (const Json* c = findField(*tint, "colour")) {
      if (std::string why = readString(*c, o.tint_colour); !why.empty())
        report.field("tint.colour", why);
    }
    if (const Json* m = findField(*tint, "material")) {
      if (std::string why = readString(*m, o.tint_material); !why.empty())
        report.field("tint.material", why);
    }
    if (const Json* rgb = findField(*tint, "rgb")) {
      Vec3 v;
      if (std::string why = readVec3(*rgb, v); !why.empty()) report.field("tint.rgb", why);
      o.tint_rgb = {std::clamp(v.x, 0.0, 1.0), std::clamp(v.y, 0.0, 1.0),
                    std::clamp(v.z, 0.0, 1.0)};
    }
  }
  if (const Json* credit = findField(element, "credit")) {
    if (!credit->is_object()) return report.field("credit", "must be an object");
    report.unknown(*credit, creditFields(), "credit.");
    const std::pair<const char*, std::string*> parts[] = {
        {"model", &o.model_name}, {"creator", &o.creator}, {"license", &o.license}};
    for (const auto& [key, field] : parts) {
      if (const Json* v = findField(*credit, key)) {
        if (std::string why = readString(*v, *field); !why.empty())
          report.field(std::string("credit.") + key, why);
      }
    }
  }
}

void readPose(const Json& element, SceneObject& o, ObjectReport& report) {
  if (const Json* position = findField(element, "position_m")) {
    if (std::string why = readVec3(*position, o.position_m); !why.empty()) {
      report.field("position_m", why + " [x, y, z] (metres, world frame)");
    }
  } else {
    report.field("position_m", "is missing");
  }
  if (const Json* yaw = findField(element, "yaw_rad")) {
    if (std::string why = readFiniteNumber(*yaw, o.yaw_rad); !why.empty()) {
      report.field("yaw_rad", why + " (radians about +Z)");
    }
  } else {
    report.field("yaw_rad", "is missing");
  }
  if (const Json* size = findField(element, "size_m")) {
    if (std::string why = readVec3(*size, o.size_m); !why.empty()) {
      report.field("size_m", why + " [width, depth, height] (metres)");
    } else if (o.size_m.x <= 0 || o.size_m.y <= 0 || o.size_m.z <= 0) {
      report.field("size_m", "must be > 0 in every dimension");
    }
  } else {
    report.field("size_m", "is missing");
  }
  if (const Json* front = findField(element, "has_front")) {
    if (!front->is_boolean()) {
      report.field("has_front", "must be true or false");
    } else {
      o.has_front = front->get<bool>();
    }
  }
}

void readSupportIndices(const Json& support, ParsedObject& parsed,
                        const std::vector<int>& wall_remap, ObjectReport& report) {
  SceneObject& o = parsed.object;
  const std::string& parent = o.support_parent;
  if (const Json* surface = findField(support, "surface"); surface && !surface->is_null()) {
    int index = 0;
    if (std::string why = readIndex(*surface, 1000, index); !why.empty()) {
      report.field("support.surface", why + " or null");
    } else if (!parent.empty() && !parsed.object_parent) {
      report.note("field 'support.surface' ignored: only an object parent has support surfaces");
    } else {
      o.support_surface = index;
    }
  }
  if (const Json* wall = findField(support, "wall"); wall && !wall->is_null()) {
    int index = 0;
    if (parent != kWall) {
      report.field("support.wall", "is only allowed with parent \"wall\"");
    } else if (std::string why =
                   readIndex(*wall, static_cast<long long>(wall_remap.size()) - 1, index);
               !why.empty()) {
      report.field("support.wall", why + " (an edge of room.polygon, from point i to i + 1)");
    } else {
      o.wall_index = wall_remap[static_cast<size_t>(index)];
    }
  }
}

void readSupport(const Json& element, ParsedObject& parsed, const std::vector<int>& wall_remap,
                 ObjectReport& report) {
  SceneObject& o = parsed.object;
  const Json* support = findField(element, "support");
  if (!support) return report.field("support", "is missing");
  if (!support->is_object()) return report.field("support", "must be an object with a \"parent\"");
  report.unknown(*support, supportFields(), "support.");
  o.support_parent.clear();
  if (const Json* parent = findField(*support, "parent")) {
    if (std::string why = readNonEmptyString(*parent, o.support_parent); !why.empty()) {
      report.field("support.parent", why + ": \"floor\", \"wall\", \"ceiling\" or an object id");
      o.support_parent.clear();
    }
  } else {
    report.field("support.parent", "is missing");
  }
  parsed.object_parent = !o.support_parent.empty() && !isRoomSupport(o.support_parent);
  o.attachment = defaultAttachment(o.support_parent);
  readSupportIndices(*support, parsed, wall_remap, report);
  if (const Json* attachment = findField(*support, "attachment")) {
    const std::optional<Side> side =
        attachment->is_string() ? sideFromName(attachment->get<std::string>()) : std::nullopt;
    if (!side) {
      report.field("support.attachment",
                   "must be one of \"bottom\", \"top\", \"front\", \"back\", \"left\", \"right\"");
    } else {
      o.attachment = *side;
    }
  }
}

/// Reads one element of "objects".
ParsedObject readObject(const Json& element, size_t index, int line,
                        const std::vector<int>& wall_remap, Reporter& reporter) {
  ParsedObject parsed;
  parsed.entry = "objects[" + std::to_string(index) + "]";
  parsed.object.line = line;
  ObjectReport report(parsed, reporter);
  if (!element.is_object()) {
    report.problem("is not an object");
    return parsed;
  }
  readIdentity(element, parsed, report);
  readTintAndCredit(element, parsed.object, report);
  readPose(element, parsed.object, report);
  readSupport(element, parsed, wall_remap, report);
  parsed.usable = !report.bad();
  return parsed;
}

// ---------------------------------------------------------------------------------------------
// Support references.

/// Parent index of each object (-1 for a room support or an unknown parent); reports
/// duplicate ids and parents that name no object.
std::vector<int> resolveParents(std::vector<ParsedObject>& parsed, Reporter& report) {
  const size_t n = parsed.size();
  std::map<std::string, size_t> index_of;
  for (size_t i = 0; i < n; ++i) {
    ParsedObject& object = parsed[i];
    if (object.object.id.empty()) continue;
    const auto [it, inserted] = index_of.emplace(object.object.id, i);
    if (!inserted && object.usable) {
      report.skip(object.entry, object.object.line,
                  "field 'id': \"" + object.object.id + "\" is already used by objects[" +
                      std::to_string(it->second) + "]");
      object.usable = false;
    }
  }
  std::vector<int> parent_of(n, -1);
  for (size_t i = 0; i < n; ++i) {
    ParsedObject& object = parsed[i];
    if (!object.object_parent) continue;
    const auto it = index_of.find(object.object.support_parent);
    if (it != index_of.end()) {
      parent_of[i] = static_cast<int>(it->second);
    } else if (object.usable) {
      report.skip(object.entry, object.object.line,
                  "field 'support.parent': \"" + object.object.support_parent +
                      "\" names no object in this scene; use \"floor\", \"wall\", \"ceiling\" or "
                      "an object id");
      object.usable = false;
    }
  }
  return parent_of;
}

/// Marks the objects on support cycles. Every object has at most one parent, so walking up
/// from each object either ends or comes back to an object on the current walk.
std::vector<char> findCycles(std::vector<ParsedObject>& parsed, const std::vector<int>& parent_of,
                             Reporter& report) {
  const size_t n = parsed.size();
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
      for (auto it = first; it != walk.end(); ++it)
        chain += "\"" + parsed[*it].object.id + "\" -> ";
      chain += "\"" + parsed[current].object.id + "\"";
      for (auto it = first; it != walk.end(); ++it) {
        in_cycle[*it] = 1;
        if (parsed[*it].usable) {
          report.skip(parsed[*it].entry, parsed[*it].object.line,
                      "field 'support.parent': support cycle " + chain +
                          "; an object cannot rest on itself or on its own children");
          parsed[*it].usable = false;
        }
      }
    }
    for (int visited : walk) state[visited] = 2;
  }
  return in_cycle;
}

/// Which objects are kept: usable ones whose parent, if an object, is kept. Parents are decided
/// first (the graph is acyclic once cycles are out), walking up and deciding on the way back.
std::vector<char> keptObjects(std::vector<ParsedObject>& parsed, const std::vector<int>& parent_of,
                              const std::vector<char>& in_cycle, Reporter& report) {
  const size_t n = parsed.size();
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
        report.skip(object.entry, object.object.line,
                    "field 'support.parent': \"" + object.object.support_parent +
                        "\" was skipped, so this object has no support");
        object.usable = false;
      }
      kept[*it] = object.usable && !in_cycle[*it] && parent_ok ? 1 : 0;
    }
  }
  return std::vector<char>(kept.begin(), kept.end());
}

// ---------------------------------------------------------------------------------------------
// The scene.

std::optional<SceneFailure> parseText(std::string_view text, Json& root) {
  root = Json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
  if (!root.is_discarded()) return std::nullopt;
  ErrorLocator locator;
  Json::sax_parse(text.begin(), text.end(), &locator);
  const size_t offset = locator.position() == 0 ? 0 : locator.position() - 1;
  const auto [line, column] = lineAndColumn(text, offset);
  return SceneFailure{line, "malformed JSON at column " + std::to_string(column) + " (byte " +
                                std::to_string(offset) + "): " + locator.message()};
}

std::optional<SceneFailure> readHeader(const Json& root, Scene& scene) {
  if (!root.is_object()) return SceneFailure{0, "the top level must be a JSON object"};
  const Json* format = findField(root, "format");
  if (!format || !format->is_string() || format->get<std::string>() != kSceneFormat) {
    return SceneFailure{0, std::string("field 'format' must be \"") + kSceneFormat +
                               "\"; this is not a scene file of this project"};
  }
  const Json* version = findField(root, "version");
  if (!version) return SceneFailure{0, "field 'version' is missing; this reader reads version 1"};
  if (!version->is_number_integer() || version->get<long long>() != kSceneVersion) {
    return SceneFailure{0, "field 'version' is " + version->dump() +
                               "; this reader reads only version " + std::to_string(kSceneVersion)};
  }
  auto scene_string = [&](const char* key, std::string& out) -> std::optional<SceneFailure> {
    const Json* value = findField(root, key);
    if (!value) return SceneFailure{0, std::string("field '") + key + "' is missing"};
    if (std::string why = readNonEmptyString(*value, out); !why.empty()) {
      return SceneFailure{0, std::string("field '") + key + "' " + why};
    }
    return std::nullopt;
  };
  if (auto failure = scene_string("id", scene.id)) return failure;
  if (auto failure = scene_string("scene_type", scene.scene_type)) {
    failure->message += " (office, bedroom, ... or \"unknown\")";
    return failure;
  }
  return std::nullopt;
}

/// Reads "objects" into the scene: the three passes.
std::optional<SceneFailure> readObjects(std::string_view text, const Json& objects,
                                        const std::vector<int>& wall_remap, Scene& scene,
                                        ReadPolicy policy, Reporter& report) {
  const std::vector<int> lines = topLevelArrayElementLines(text, "objects");
  std::vector<ParsedObject> parsed;
  parsed.reserve(objects.size());
  for (size_t i = 0; i < objects.size(); ++i) {
    const int line = i < lines.size() ? lines[i] : 0;
    parsed.push_back(readObject(objects[i], i, line, wall_remap, report));
  }
  const std::vector<int> parent_of = resolveParents(parsed, report);
  const std::vector<char> in_cycle = findCycles(parsed, parent_of, report);
  const std::vector<char> kept = keptObjects(parsed, parent_of, in_cycle, report);
  for (size_t i = 0; i < parsed.size(); ++i) {
    if (kept[i]) scene.objects.push_back(std::move(parsed[i].object));
  }
  if (policy == ReadPolicy::Lenient && !parsed.empty() && scene.objects.empty()) {
    return SceneFailure{0, "none of its " + std::to_string(parsed.size()) +
                               " objects is usable (see the issues about them); scene skipped"};
  }
  return std::nullopt;
}

std::optional<SceneFailure> readSceneTree(std::string_view text, ReadPolicy policy, Scene& scene,
                                          Reporter& report) {
  Json root;
  if (auto failure = parseText(text, root)) return failure;
  if (auto failure = readHeader(root, scene)) return failure;
  const Json* room = findField(root, "room");
  if (!room) return SceneFailure{0, "field 'room' is missing"};
  std::vector<int> wall_remap;
  if (std::string why = readRoom(*room, scene.room, wall_remap, report); !why.empty()) {
    return SceneFailure{0, why};
  }
  readOptionalParts(root, scene, report);
  const Json* objects = findField(root, "objects");
  if (!objects || !objects->is_array())
    return SceneFailure{0, "field 'objects' must be an array of objects"};
  return readObjects(text, *objects, wall_remap, scene, policy, report);
}

std::string withLocation(const std::string& file, int line, const std::string& message) {
  return file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message;
}

}  // namespace

std::string formatSceneIssue(const std::string& file, const SceneIssue& issue) {
  return withLocation(file, issue.line,
                      issue.where.empty() ? issue.message : issue.where + ": " + issue.message);
}

Result<Scene> readScene(std::string_view text, const std::string& file, ReadPolicy policy,
                        SceneIssues& issues) {
  try {
    Scene scene;
    SceneIssues found;
    Reporter report(policy, found);
    const std::optional<SceneFailure> failure = readSceneTree(text, policy, scene, report);
    issues.insert(issues.end(), found.begin(), found.end());
    if (failure) return fail(withLocation(file, failure->line, failure->message));
    if (report.fatal()) return fail(formatSceneIssue(file, *report.fatal()));
    return scene;
  } catch (const std::exception& e) {
    return fail(file + ": cannot read the scene: " + e.what());
  }
}

std::string writeScene(const Scene& scene) {
  Json j;
  j["format"] = kSceneFormat;
  j["version"] = kSceneVersion;
  j["id"] = scene.id;
  j["scene_type"] = scene.scene_type.empty() ? "unknown" : scene.scene_type;
  Json room;
  if (!scene.room.name.empty()) room["name"] = scene.room.name;
  Json polygon = Json::array();
  for (const Vec2& p : scene.room.polygon) polygon.push_back({number(p.x), number(p.y)});
  room["polygon"] = std::move(polygon);
  room["height_m"] = number(scene.room.height_m);
  j["room"] = std::move(room);
  Json objects = Json::array();
  for (const SceneObject& o : scene.objects) objects.push_back(objectJson(o));
  j["objects"] = std::move(objects);
  if (scene.camera) {
    const Camera& c = *scene.camera;
    j["camera"] = {{"position", vec3(c.position)},
                   {"target", vec3(c.target)},
                   {"up", vec3(c.up)},
                   {"fov_deg", number(c.fov_deg)}};
  }
  j["provenance"] = provenanceJson(scene.provenance);
  if (!scene.warnings.empty()) j["warnings"] = scene.warnings;
  std::string out;
  print(j, 0, out);
  out += "\n";
  return out;
}

}  // namespace kb
