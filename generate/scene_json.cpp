// Scene JSON writer and reader over nlohmann_json (ordered_json keeps the schema's key order).
//
// The writer builds an ordered_json tree and prints it with its own small printer, so that
// vectors and polygon points stay on one line and integral numbers print without ".0". The
// reader walks the parsed tree by hand with one helper per JSON type, each of which knows the
// path of the value it reads ("objects[3] \"lamp-1\": field 'size_m'") for its messages.
#include "generate/scene_json.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace generate {

namespace {

using Json = nlohmann::ordered_json;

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

Json vec3(kb::Vec3 v) { return Json::array({number(v.x), number(v.y), number(v.z)}); }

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
  if (j.is_object()) {
    if (j.empty()) {
      out += "{}";
      return;
    }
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

kb::Side defaultAttachment(const std::string& parent) {
  if (parent == "wall") return kb::Side::Back;
  if (parent == "ceiling") return kb::Side::Top;
  return kb::Side::Bottom;
}

bool isReservedParent(const std::string& parent) {
  return parent == "floor" || parent == "wall" || parent == "ceiling";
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
    tint["rgb"] = Json::array({number(object.tint_rgb[0]), number(object.tint_rgb[1]), number(object.tint_rgb[2])});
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
  Json support;
  support["parent"] = object.support_parent;
  if (!isReservedParent(object.support_parent) && object.support_surface >= 0) {
    support["surface"] = object.support_surface;
  }
  if (object.attachment != defaultAttachment(object.support_parent)) {
    support["attachment"] = kb::sideName(object.attachment);
  }
  if (object.support_parent == "wall" && object.wall_index >= 0)
    support["wall"] = object.wall_index;
  j["support"] = std::move(support);
  return j;
}

// ---------------------------------------------------------------------------------------------
// Reading

/// Reads one JSON value with the path that names it in messages.
class Reader {
 public:
  Reader(std::string file) : file_(std::move(file)) {}

  kb::Error error(const std::string& where, const std::string& what) const {
    return kb::fail(file_ + ": " + where + ": " + what);
  }

  kb::Status checkKeys(const Json& j, const std::string& where,
                       std::initializer_list<const char*> allowed) const {
    for (auto it = j.begin(); it != j.end(); ++it) {
      bool known = false;
      for (const char* a : allowed) known = known || it.key() == a;
      if (!known) return error(where, "unknown field '" + it.key() + "'");
    }
    return kb::ok();
  }

  kb::Result<std::string> string(const Json& j, const std::string& where, const char* key,
                                 bool required, bool non_empty) const {
    if (!j.contains(key)) {
      if (required) return error(where, "missing field '" + std::string(key) + "'");
      return std::string();
    }
    const Json& v = j.at(key);
    if (!v.is_string()) return error(where, "field '" + std::string(key) + "' must be a string");
    std::string s = v.get<std::string>();
    if (non_empty && s.empty()) {
      return error(where, "field '" + std::string(key) + "' must not be empty");
    }
    return s;
  }

  kb::Result<double> real(const Json& v, const std::string& where, const std::string& key) const {
    if (!v.is_number()) return error(where, "field '" + key + "' must be a number");
    const double d = v.get<double>();
    if (!std::isfinite(d)) return error(where, "field '" + key + "' must be finite");
    return d;
  }

  kb::Result<kb::Vec3> vec3(const Json& j, const std::string& where, const char* key) const {
    if (!j.contains(key)) return error(where, "missing field '" + std::string(key) + "'");
    const Json& v = j.at(key);
    if (!v.is_array() || v.size() != 3) {
      return error(where, "field '" + std::string(key) + "' must be an array of 3 numbers");
    }
    double c[3];
    for (size_t i = 0; i < 3; ++i) {
      kb::Result<double> d = real(v[i], where, key);
      if (!d) return d.error();
      c[i] = *d;
    }
    return kb::Vec3{c[0], c[1], c[2]};
  }

  /// An optional non-negative integer or null; -1 when absent or null.
  kb::Result<int> index(const Json& j, const std::string& where, const char* key) const {
    if (!j.contains(key) || j.at(key).is_null()) return -1;
    const Json& v = j.at(key);
    if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 1000000) {
      return error(where, "field '" + std::string(key) + "' must be a non-negative integer");
    }
    return static_cast<int>(v.get<long long>());
  }

 private:
  std::string file_;
};

double signedArea(const kb::Polygon2& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const kb::Vec2 u = p[i], v = p[(i + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return a / 2;
}

double orient(kb::Vec2 a, kb::Vec2 b, kb::Vec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

bool segmentsCross(kb::Vec2 a, kb::Vec2 b, kb::Vec2 c, kb::Vec2 d) {
  const double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c),
               d4 = orient(a, b, d);
  return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

bool selfCrossing(const kb::Polygon2& p) {
  const size_t n = p.size();
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // neighbours through the closing edge
      if (segmentsCross(p[i], p[(i + 1) % n], p[j], p[(j + 1) % n])) return true;
    }
  }
  return false;
}

kb::Result<Room> readRoom(const Reader& r, const Json& j, std::vector<std::string>& notes,
                          std::vector<int>& wall_remap) {
  const std::string where = "room";
  if (!j.is_object()) return r.error(where, "must be an object");
  if (kb::Status s = r.checkKeys(j, where, {"name", "polygon", "height_m"}); !s) return s.error();
  Room room;
  kb::Result<std::string> name = r.string(j, where, "name", false, false);
  if (!name) return name.error();
  room.name = *name;
  if (!j.contains("polygon")) return r.error(where, "missing field 'polygon'");
  const Json& poly = j.at("polygon");
  if (!poly.is_array() || poly.size() < 3) {
    return r.error(where, "field 'polygon' must be an array of at least 3 [x, y] points");
  }
  for (size_t i = 0; i < poly.size(); ++i) {
    const Json& p = poly[i];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number()) {
      return r.error(where, "polygon point " + std::to_string(i) + " must be [x, y]");
    }
    room.polygon.push_back({p[0].get<double>(), p[1].get<double>()});
  }
  if (!j.contains("height_m")) return r.error(where, "missing field 'height_m'");
  kb::Result<double> height = r.real(j.at("height_m"), where, "height_m");
  if (!height) return height.error();
  if (*height <= 0) return r.error(where, "field 'height_m' must be > 0");
  room.height_m = *height;

  // Orientation and simplicity.
  const double area = signedArea(room.polygon);
  if (std::abs(area) < 1e-9) return r.error(where, "the polygon has no area");
  if (selfCrossing(room.polygon)) return r.error(where, "the polygon crosses itself");
  const int n = static_cast<int>(room.polygon.size());
  wall_remap.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) wall_remap[static_cast<size_t>(i)] = i;
  if (area < 0) {
    // Reversed order p[n-1] ... p[0]; old edge i (p[i] -> p[i+1]) becomes new edge n-2-i mod n.
    std::reverse(room.polygon.begin(), room.polygon.end());
    for (int i = 0; i < n; ++i) wall_remap[static_cast<size_t>(i)] = ((n - 2 - i) % n + n) % n;
    notes.push_back("room polygon was clockwise; reversed (wall indices remapped)");
  }
  return room;
}

kb::Result<SceneObject> readObject(const Reader& r, const Json& j, size_t index,
                                   const std::vector<int>& wall_remap) {
  std::string where = "objects[" + std::to_string(index) + "]";
  if (!j.is_object()) return r.error(where, "must be an object");
  if (j.contains("id") && j.at("id").is_string()) {
    where += " \"" + j.at("id").get<std::string>() + "\"";
  }
  if (kb::Status s = r.checkKeys(j, where,
                                 {"id", "category", "label", "model_id", "attributes", "tint", "credit",
                                  "position_m", "yaw_rad", "size_m", "has_front", "support"});
      !s) {
    return s.error();
  }
  SceneObject o;
  kb::Result<std::string> id = r.string(j, where, "id", true, true);
  if (!id) return id.error();
  o.id = *id;
  if (isReservedParent(o.id)) return r.error(where, "id '" + o.id + "' is reserved");
  kb::Result<std::string> category = r.string(j, where, "category", true, true);
  if (!category) return category.error();
  o.category = *category;
  kb::Result<std::string> label = r.string(j, where, "label", false, false);
  if (!label) return label.error();
  o.label = *label == o.category ? "" : *label;
  if (j.contains("model_id") && !j.at("model_id").is_null()) {
    kb::Result<std::string> model = r.string(j, where, "model_id", true, true);
    if (!model) return model.error();
    o.model_id = *model;
  }
  if (j.contains("attributes")) {
    const Json& a = j.at("attributes");
    if (!a.is_array()) return r.error(where, "field 'attributes' must be an array of strings");
    for (const Json& w : a) {
      if (!w.is_string()) return r.error(where, "field 'attributes' must be an array of strings");
      o.attributes.push_back(w.get<std::string>());
    }
  }
  if (j.contains("tint")) {
    const Json& t = j.at("tint");
    const std::string twhere = where + ": tint";
    if (!t.is_object()) return r.error(twhere, "must be an object");
    if (kb::Status s = r.checkKeys(t, twhere, {"colour", "material", "rgb"}); !s) return s.error();
    kb::Result<std::string> colour = r.string(t, twhere, "colour", false, false);
    if (!colour) return colour.error();
    o.tint_colour = *colour;
    kb::Result<std::string> material = r.string(t, twhere, "material", false, false);
    if (!material) return material.error();
    o.tint_material = *material;
    if (t.contains("rgb")) {
      kb::Result<kb::Vec3> rgb = r.vec3(t, twhere, "rgb");
      if (!rgb) return rgb.error();
      o.tint_rgb = {std::clamp(rgb->x, 0.0, 1.0), std::clamp(rgb->y, 0.0, 1.0), std::clamp(rgb->z, 0.0, 1.0)};
    }
  }
  if (j.contains("credit")) {
    const Json& c = j.at("credit");
    const std::string cwhere = where + ": credit";
    if (!c.is_object()) return r.error(cwhere, "must be an object");
    if (kb::Status s = r.checkKeys(c, cwhere, {"model", "creator", "license"}); !s) return s.error();
    kb::Result<std::string> model = r.string(c, cwhere, "model", false, false);
    if (!model) return model.error();
    kb::Result<std::string> creator = r.string(c, cwhere, "creator", false, false);
    if (!creator) return creator.error();
    kb::Result<std::string> license = r.string(c, cwhere, "license", false, false);
    if (!license) return license.error();
    o.model_name = *model;
    o.creator = *creator;
    o.license = *license;
  }
  kb::Result<kb::Vec3> position = r.vec3(j, where, "position_m");
  if (!position) return position.error();
  o.position_m = *position;
  if (!j.contains("yaw_rad")) return r.error(where, "missing field 'yaw_rad'");
  kb::Result<double> yaw = r.real(j.at("yaw_rad"), where, "yaw_rad");
  if (!yaw) return yaw.error();
  o.yaw_rad = *yaw;
  kb::Result<kb::Vec3> size = r.vec3(j, where, "size_m");
  if (!size) return size.error();
  if (size->x <= 0 || size->y <= 0 || size->z <= 0) {
    return r.error(where, "field 'size_m' must be > 0 in every dimension");
  }
  o.size_m = *size;
  if (j.contains("has_front")) {
    if (!j.at("has_front").is_boolean())
      return r.error(where, "field 'has_front' must be a boolean");
    o.has_front = j.at("has_front").get<bool>();
  }

  // Support.
  if (!j.contains("support")) return r.error(where, "missing field 'support'");
  const Json& s = j.at("support");
  const std::string swhere = where + ": support";
  if (!s.is_object()) return r.error(swhere, "must be an object");
  if (kb::Status st = r.checkKeys(s, swhere, {"parent", "surface", "attachment", "wall"}); !st) {
    return st.error();
  }
  kb::Result<std::string> parent = r.string(s, swhere, "parent", true, true);
  if (!parent) return parent.error();
  o.support_parent = *parent;
  kb::Result<int> surface = r.index(s, swhere, "surface");
  if (!surface) return surface.error();
  o.support_surface = isReservedParent(o.support_parent) ? -1 : *surface;
  kb::Result<int> wall = r.index(s, swhere, "wall");
  if (!wall) return wall.error();
  if (o.support_parent == "wall" && *wall >= 0) {
    if (*wall >= static_cast<int>(wall_remap.size())) {
      return r.error(swhere, "field 'wall' names edge " + std::to_string(*wall) +
                                 " but the room has " + std::to_string(wall_remap.size()));
    }
    o.wall_index = wall_remap[static_cast<size_t>(*wall)];
  }
  o.attachment = defaultAttachment(o.support_parent);
  if (s.contains("attachment")) {
    kb::Result<std::string> side = r.string(s, swhere, "attachment", true, true);
    if (!side) return side.error();
    std::optional<kb::Side> parsed = kb::sideFromName(*side);
    if (!parsed) {
      return r.error(swhere, "field 'attachment' must be bottom, top, front, back, left or right");
    }
    o.attachment = *parsed;
  }
  return o;
}

std::optional<Camera> readCamera(const Json& j, std::vector<std::string>& notes) {
  auto vec = [](const Json& v, kb::Vec3& out) {
    if (!v.is_array() || v.size() != 3) return false;
    for (const Json& c : v)
      if (!c.is_number()) return false;
    out = {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()};
    return true;
  };
  Camera c;
  bool good = j.is_object() && j.contains("position") && j.contains("target") &&
              vec(j.at("position"), c.position) && vec(j.at("target"), c.target);
  if (good && j.contains("up")) good = vec(j.at("up"), c.up) && kb::length(c.up) > 0;
  if (good && j.contains("fov_deg")) {
    good = j.at("fov_deg").is_number();
    if (good) c.fov_deg = j.at("fov_deg").get<double>();
    good = good && c.fov_deg > 0 && c.fov_deg < 180;
  }
  good = good && kb::length(c.target - c.position) > 0;
  if (!good) {
    notes.push_back("malformed camera ignored");
    return std::nullopt;
  }
  return c;
}

/// Line and column (1-based) of a byte offset.
std::string lineColumn(std::string_view text, size_t byte) {
  int line = 1, column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return std::to_string(line) + ":" + std::to_string(column);
}

}  // namespace

std::string sceneToJson(const Scene& scene) {
  Json j;
  j["format"] = "sceneseer-scene";
  j["version"] = 1;
  j["id"] = scene.id;
  j["scene_type"] = scene.scene_type.empty() ? "unknown" : scene.scene_type;
  Json room;
  if (!scene.room.name.empty()) room["name"] = scene.room.name;
  Json polygon = Json::array();
  for (const kb::Vec2& p : scene.room.polygon) polygon.push_back({number(p.x), number(p.y)});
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
  const Provenance& p = scene.provenance;
  Json provenance;
  if (!p.text.empty()) provenance["text"] = p.text;
  if (!p.commands.empty()) provenance["commands"] = p.commands;
  if (!p.kb.empty()) provenance["kb"] = p.kb;
  provenance["seed"] = p.seed;
  if (!p.condition.empty()) provenance["condition"] = p.condition;
  if (!p.generator.empty()) provenance["generator"] = p.generator;
  j["provenance"] = std::move(provenance);
  if (!scene.warnings.empty()) j["warnings"] = scene.warnings;
  std::string out;
  print(j, 0, out);
  out += "\n";
  return out;
}

kb::Result<Scene> sceneFromJson(std::string_view text, const std::string& file,
                                std::vector<std::string>* notes_out) {
  // Parse.
  Json j;
  try {
    j = Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    std::string what = e.what();
    const size_t colon = what.find("]: ");
    if (colon != std::string::npos) what = what.substr(colon + 3);
    const size_t at = e.byte > 0 ? e.byte - 1 : 0;
    return kb::fail(file + ":" + lineColumn(text, at) + ": malformed JSON (byte " +
                    std::to_string(e.byte) + "): " + what);
  }
  const Reader r(file);
  std::vector<std::string> notes;
  if (!j.is_object()) return r.error("top level", "must be a JSON object");
  if (kb::Status s = r.checkKeys(j, "top level",
                                 {"format", "version", "id", "scene_type", "room", "objects",
                                  "camera", "provenance", "warnings"});
      !s) {
    return s.error();
  }
  if (!j.contains("format") || j.at("format") != "sceneseer-scene") {
    return r.error("top level", "field 'format' must be \"sceneseer-scene\"");
  }
  if (!j.contains("version") || !j.at("version").is_number_integer() || j.at("version") != 1) {
    return r.error("top level", "field 'version' must be 1 (this program reads version 1)");
  }

  Scene scene;
  kb::Result<std::string> id = r.string(j, "top level", "id", true, true);
  if (!id) return id.error();
  scene.id = *id;
  kb::Result<std::string> type = r.string(j, "top level", "scene_type", true, true);
  if (!type) return type.error();
  scene.scene_type = *type;
  if (!j.contains("room")) return r.error("top level", "missing field 'room'");
  std::vector<int> wall_remap;
  kb::Result<Room> room = readRoom(r, j.at("room"), notes, wall_remap);
  if (!room) return room.error();
  scene.room = std::move(*room);

  // Objects, then their references.
  if (!j.contains("objects") || !j.at("objects").is_array()) {
    return r.error("top level", "field 'objects' must be an array");
  }
  std::set<std::string> ids;
  const Json& objects = j.at("objects");
  for (size_t i = 0; i < objects.size(); ++i) {
    kb::Result<SceneObject> o = readObject(r, objects[i], i, wall_remap);
    if (!o) return o.error();
    if (!ids.insert(o->id).second) {
      return r.error("objects[" + std::to_string(i) + "]", "duplicate id '" + o->id + "'");
    }
    scene.objects.push_back(std::move(*o));
  }
  std::map<std::string, std::string> parent_of;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    if (isReservedParent(o.support_parent)) continue;
    if (ids.count(o.support_parent) == 0) {
      return r.error("objects[" + std::to_string(i) + "] \"" + o.id + "\"",
                     "support parent '" + o.support_parent + "' names no object");
    }
    if (o.support_parent == o.id) {
      return r.error("objects[" + std::to_string(i) + "] \"" + o.id + "\"",
                     "an object cannot support itself");
    }
    parent_of[o.id] = o.support_parent;
  }
  for (const auto& [start, unused] : parent_of) {
    std::string at = start;
    for (size_t steps = 0; parent_of.count(at) > 0; ++steps) {
      at = parent_of[at];
      if (at == start || steps > parent_of.size()) {
        return r.error("objects", "support cycle through '" + start + "'");
      }
    }
  }

  // Optional parts.
  if (j.contains("camera")) scene.camera = readCamera(j.at("camera"), notes);
  if (j.contains("provenance")) {
    const Json& p = j.at("provenance");
    if (!p.is_object()) return r.error("provenance", "must be an object");
    auto str = [&](const char* key, std::string& out) {
      if (p.contains(key) && p.at(key).is_string()) out = p.at(key).get<std::string>();
    };
    str("text", scene.provenance.text);
    str("kb", scene.provenance.kb);
    str("condition", scene.provenance.condition);
    str("generator", scene.provenance.generator);
    if (p.contains("seed") && p.at("seed").is_number_integer()) {
      scene.provenance.seed = p.at("seed").get<long long>();
    }
    if (p.contains("commands") && p.at("commands").is_array()) {
      for (const Json& c : p.at("commands"))
        if (c.is_string()) scene.provenance.commands.push_back(c.get<std::string>());
    }
  }
  if (j.contains("warnings")) {
    const Json& w = j.at("warnings");
    if (!w.is_array()) return r.error("warnings", "must be an array of strings");
    for (const Json& m : w) {
      if (!m.is_string()) return r.error("warnings", "must be an array of strings");
      scene.warnings.push_back(m.get<std::string>());
    }
  }
  if (notes_out != nullptr) {
    for (std::string& n : notes) notes_out->push_back(file + ": " + n);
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
