// Stanford scene graph (.ssg) reader: a line-oriented parse into raw model records and node
// tables, then one conversion pass into the corpus frame (rules in ssg_reader.h).
//
// The parse never stops at a bad line: it records an ImportIssue, marks the model it belongs
// to as broken and goes on, so that one corrupt number costs one object, not the scene. Only
// a broken header (first line, modelCount) fails the whole file. Numbers are read with
// std::from_chars (locale-independent, no allocation); a 100 kB file parses in well under a
// millisecond.
#include "kbuild/ssg_reader.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>

#include "kb/polygon.h"
#include "kbuild/corpus_geometry.h"
#include "kbuild/scene_type_inference.h"

namespace kbuild {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// R * upDir within about 8 degrees of +Z counts as upright.
constexpr double kUprightCos = 0.99;

// ---- Text helpers -------------------------------------------------------------------------

std::string_view trim(std::string_view s) {
  const char* ws = " \t\r\n";
  const size_t b = s.find_first_not_of(ws);
  if (b == std::string_view::npos) return {};
  const size_t e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::vector<std::string_view> splitWhitespace(std::string_view s) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < s.size()) {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
    const size_t b = i;
    while (i < s.size() && s[i] != ' ' && s[i] != '\t') ++i;
    if (i > b) out.push_back(s.substr(b, i - b));
  }
  return out;
}

std::vector<std::string_view> splitCommas(std::string_view s) {
  std::vector<std::string_view> out;
  size_t b = 0;
  while (true) {
    const size_t c = s.find(',', b);
    out.push_back(trim(s.substr(b, c == std::string_view::npos ? std::string_view::npos : c - b)));
    if (c == std::string_view::npos) break;
    b = c + 1;
  }
  return out;
}

std::optional<double> parseDouble(std::string_view s) {
  double v = 0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return v;
}

std::optional<int> parseInt(std::string_view s) {
  int v = 0;
  const char* end = s.data() + s.size();
  auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return v;
}

std::string fileStem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

// ---- Raw records --------------------------------------------------------------------------

struct RawModel {
  int index = -1;
  std::string model_id;
  int line = 0;
  std::array<double, 16> transform{};
  kb::Vec3 position, front, up;
  std::array<kb::Vec3, 4> top{};
  int parent = -2;
  bool has_transform = false, has_position = false, has_front = false, has_up = false,
       has_top = false, has_parent = false;
  bool broken = false;  ///< A malformed line already reported (and the model skipped).
};

struct Relation {
  int a = 0, b = 0, line = 0;
  std::string kind;  ///< Only for RawScene::pairs.
};

struct RawScene {
  int model_count = 0;
  std::vector<RawModel> models;
  std::unordered_map<int, std::string> categories;               // node id -> category
  std::unordered_map<int, std::vector<std::string>> attributes;  // object id -> words
  std::vector<Relation> vertsupport, horizonsupport;
  std::vector<Relation> pairs;  ///< Every pair relation, in file order.
};

class Parser {
 public:
  Parser(const std::string& file, ImportIssues& issues) : file_(file), issues_(issues) {}

  kb::Result<RawScene> parse(std::string_view text);

 private:
  void issue(int line, std::string entry, std::string message, bool skipped) {
    issues_.push_back({file_, std::move(entry), line, std::move(message), skipped});
  }
  void modelLine(std::string_view key, const std::vector<std::string_view>& tokens, int line);
  void nodeLine(std::string_view text, int line);
  bool readNumbers(const std::vector<std::string_view>& tokens, size_t count, double* out, int line,
                   std::string_view key);

  const std::string& file_;
  ImportIssues& issues_;
  RawScene scene_;
};

std::string modelEntry(const RawModel& m) {
  return "model " + std::to_string(m.index) + (m.model_id.empty() ? "" : " " + m.model_id);
}

bool Parser::readNumbers(const std::vector<std::string_view>& tokens, size_t count, double* out,
                         int line, std::string_view key) {
  RawModel& m = scene_.models.back();
  if (tokens.size() != count + 1) {
    issue(line, modelEntry(m),
          "malformed '" + std::string(key) + "' line: expected " + std::to_string(count) +
              " numbers, found " + std::to_string(tokens.size() - 1),
          !m.broken);
    m.broken = true;
    return false;
  }
  for (size_t i = 0; i < count; ++i) {
    const std::optional<double> v = parseDouble(tokens[i + 1]);
    if (!v) {
      issue(line, modelEntry(m),
            "malformed '" + std::string(key) + "' line: '" + std::string(tokens[i + 1]) +
                "' is not a number",
            !m.broken);
      m.broken = true;
      return false;
    }
    out[i] = *v;
  }
  return true;
}

void Parser::modelLine(std::string_view key, const std::vector<std::string_view>& tokens,
                       int line) {
  if (key == "newModel") {
    RawModel m;
    m.line = line;
    std::optional<int> index = tokens.size() == 3 ? parseInt(tokens[1]) : std::nullopt;
    if (!index) {
      m.index = static_cast<int>(scene_.models.size());
      scene_.models.push_back(m);
      issue(line, modelEntry(scene_.models.back()),
            "malformed 'newModel' line: expected 'newModel <index> <modelId>'", true);
      scene_.models.back().broken = true;
      return;
    }
    m.index = *index;
    m.model_id = std::string(tokens[2]);
    scene_.models.push_back(std::move(m));
    return;
  }
  if (scene_.models.empty()) {
    issue(line, "", "'" + std::string(key) + "' line before any 'newModel'; ignored", false);
    return;
  }
  RawModel& m = scene_.models.back();
  double v[16];
  if (key == "transform") {
    m.has_transform = readNumbers(tokens, 16, m.transform.data(), line, key);
  } else if (key == "position" || key == "frontDir" || key == "upDir") {
    if (!readNumbers(tokens, 3, v, line, key)) return;
    kb::Vec3& out = key == "position" ? m.position : key == "frontDir" ? m.front : m.up;
    out = {v[0], v[1], v[2]};
    (key == "position" ? m.has_position : key == "frontDir" ? m.has_front : m.has_up) = true;
  } else if (key == "bbTopPlane") {
    if (!readNumbers(tokens, 12, v, line, key)) return;
    for (int i = 0; i < 4; ++i) m.top[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
    m.has_top = true;
  } else if (key == "parentId") {
    std::optional<int> parent = tokens.size() == 2 ? parseInt(tokens[1]) : std::nullopt;
    if (!parent) {
      issue(line, modelEntry(m), "malformed 'parentId' line: expected one integer", !m.broken);
      m.broken = true;
      return;
    }
    m.parent = *parent;
    m.has_parent = true;
  } else if (key == "parentPlaneUVH") {
    readNumbers(tokens, 3, v, line, key);  // Checked, not used.
  } else {
    issue(line, modelEntry(m), "unknown keyword '" + std::string(key) + "'; line ignored", false);
  }
}

void Parser::nodeLine(std::string_view text, int line) {
  const std::vector<std::string_view> f = splitCommas(text);
  const std::optional<int> id = f.size() >= 3 ? parseInt(f[0]) : std::nullopt;
  if (!id) {
    issue(line, "", "malformed node line (expected 'id,kind,...'); ignored", false);
    return;
  }
  const std::string_view kind = f[1];
  if (kind == "object") {
    if (f[2].empty()) {
      issue(line, "node " + std::to_string(*id), "object node without a category; ignored", false);
      return;
    }
    scene_.categories[*id] = std::string(f[2]);
  } else if (kind == "attribute") {
    const std::optional<int> object = f.size() >= 5 ? parseInt(f[4]) : std::nullopt;
    if (!object || f[2].empty()) {
      issue(line, "node " + std::to_string(*id),
            "malformed attribute node (expected 'id,attribute,<word>,,<object id>'); ignored",
            false);
      return;
    }
    scene_.attributes[*object].push_back(std::string(f[2]));
  } else if (kind == "pair_relation") {
    const std::optional<int> a = f.size() >= 5 ? parseInt(f[3]) : std::nullopt;
    const std::optional<int> b = f.size() >= 5 ? parseInt(f[4]) : std::nullopt;
    if (!a || !b) {
      issue(line, "node " + std::to_string(*id),
            "malformed pair_relation node (expected 'id,pair_relation,<kind>,<a>,<b>'); ignored",
            false);
      return;
    }
    if (f[2] == "vertsupport") scene_.vertsupport.push_back({*a, *b, line, {}});
    if (f[2] == "horizonsupport") scene_.horizonsupport.push_back({*a, *b, line, {}});
    scene_.pairs.push_back({*a, *b, line, std::string(f[2])});
  }
  // group_relation_anno and unknown kinds: not used.
}

kb::Result<RawScene> Parser::parse(std::string_view text) {
  enum class State { kMagic, kCount, kModels, kNodes, kEdges } state = State::kMagic;
  int line = 0;
  size_t pos = 0;
  while (pos <= text.size()) {
    const size_t nl = text.find('\n', pos);
    const std::string_view raw =
        text.substr(pos, nl == std::string_view::npos ? std::string_view::npos : nl - pos);
    pos = nl == std::string_view::npos ? text.size() + 1 : nl + 1;
    ++line;
    const std::string_view body = trim(raw);
    if (body.empty()) continue;

    switch (state) {
      case State::kMagic:
        if (body != "StanfordSceneDatabase") {
          return kb::fail(
              file_ + ":" + std::to_string(line) +
              ": not a Stanford scene graph: expected 'StanfordSceneDatabase', found '" +
              std::string(body.substr(0, 40)) + "'");
        }
        state = State::kCount;
        break;
      case State::kCount: {
        const auto tokens = splitWhitespace(body);
        const std::optional<int> count =
            tokens.size() == 2 && tokens[0] == "modelCount" ? parseInt(tokens[1]) : std::nullopt;
        if (!count || *count < 0) {
          return kb::fail(file_ + ":" + std::to_string(line) +
                          ": broken header: expected 'modelCount <N>', found '" +
                          std::string(body.substr(0, 40)) + "'");
        }
        scene_.model_count = *count;
        state = State::kModels;
        break;
      }
      case State::kModels: {
        const auto tokens = splitWhitespace(body);
        if (tokens[0] == "nodeNum") {
          state = State::kNodes;
          break;
        }
        modelLine(tokens[0], tokens, line);
        break;
      }
      case State::kNodes:
        if (body.rfind("edgeNum", 0) == 0) {
          state = State::kEdges;
          break;
        }
        nodeLine(body, line);
        break;
      case State::kEdges:
        break;  // The edge list repeats the node lines' in/out lists; not needed.
    }
  }
  if (state == State::kMagic) return kb::fail(file_ + ": empty file, not a Stanford scene graph");
  if (state == State::kCount) return kb::fail(file_ + ": broken header: no 'modelCount' line");
  return std::move(scene_);
}

// ---- Conversion ---------------------------------------------------------------------------

bool finite(const kb::Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

double determinant3(const std::array<double, 16>& t) {
  // Column-major: R[r][c] = t[c * 4 + r].
  auto r = [&](int row, int col) { return t[col * 4 + row]; };
  return r(0, 0) * (r(1, 1) * r(2, 2) - r(1, 2) * r(2, 1)) -
         r(0, 1) * (r(1, 0) * r(2, 2) - r(1, 2) * r(2, 0)) +
         r(0, 2) * (r(1, 0) * r(2, 1) - r(1, 1) * r(2, 0));
}

kb::Vec3 rotate(const std::array<double, 16>& t, kb::Vec3 v) {
  return {t[0] * v.x + t[4] * v.y + t[8] * v.z, t[1] * v.x + t[5] * v.y + t[9] * v.z,
          t[2] * v.x + t[6] * v.y + t[10] * v.z};
}

double median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

/// Why a model cannot become an object, or empty when it can.
std::string modelProblem(const RawModel& m) {
  if (!m.has_transform) return "no 'transform' line";
  if (!m.has_position) return "no 'position' line";
  if (!m.has_front) return "no 'frontDir' line";
  if (!m.has_up) return "no 'upDir' line";
  if (!m.has_top) return "no 'bbTopPlane' line (the box is unknown)";
  if (!m.has_parent) return "no 'parentId' line";
  for (double v : m.transform) {
    if (!std::isfinite(v)) return "transform has a non-finite number";
  }
  if (!finite(m.position) || !finite(m.front) || !finite(m.up)) {
    return "position, frontDir or upDir has a non-finite number";
  }
  for (const kb::Vec3& c : m.top) {
    if (!finite(c)) return "bbTopPlane has a non-finite number";
  }
  const double det = determinant3(m.transform);
  if (!(std::abs(det) > 1e-12)) return "degenerate transform (singular rotation/scale part)";
  return {};
}

/// The oriented box of an accepted model, in file units, z not yet shifted to the floor.
CorpusObject modelBox(const RawModel& m) {
  CorpusObject o;
  const kb::Vec3 up = rotate(m.transform, m.up);
  const kb::Vec3 front = rotate(m.transform, m.front);
  const double up_len = kb::length(up), front_len = kb::length(front);
  const double front_h = std::hypot(front.x, front.y);
  const bool upright = up_len > 0 && up.z / up_len >= kUprightCos;
  double top_z = -std::numeric_limits<double>::infinity();
  for (const kb::Vec3& c : m.top) top_z = std::max(top_z, c.z);

  if (upright) {
    o.has_orientation = front_len > 0 && front_h >= 0.5 * front_len;
    o.yaw_rad = o.has_orientation ? std::atan2(front.x, -front.y) : 0;
    // Extent of the top corners along the model's own axes.
    const double c = std::cos(o.yaw_rad), s = std::sin(o.yaw_rad);
    double u_min = std::numeric_limits<double>::infinity(), u_max = -u_min;
    double v_min = u_min, v_max = -u_min;
    for (const kb::Vec3& p : m.top) {
      const double dx = p.x - m.position.x, dy = p.y - m.position.y;
      const double u = c * dx + s * dy, v = -s * dx + c * dy;
      u_min = std::min(u_min, u), u_max = std::max(u_max, u);
      v_min = std::min(v_min, v), v_max = std::max(v_max, v);
    }
    const double uc = (u_min + u_max) / 2, vc = (v_min + v_max) / 2;
    o.position_m = {m.position.x + c * uc - s * vc, m.position.y + s * uc + c * vc, m.position.z};
    o.size_m = {u_max - u_min, v_max - v_min, std::max(0.0, top_z - m.position.z)};
  } else {
    // Lying on a side: the axis-aligned box of what the file gives.
    kb::Box3 box;
    for (const kb::Vec3& p : m.top) box.grow(p);
    box.grow(m.position);
    o.has_orientation = false;
    o.yaw_rad = 0;
    const kb::Vec3 centre = box.centre();
    o.position_m = {centre.x, centre.y, box.min.z};
    o.size_m = box.size();
  }
  o.model_id = m.model_id;
  o.line = m.line;
  return o;
}

/// The project's word for an SSG pair relation, or nullptr when it has none. Checked on the
/// corpus (positions of a in b's frame): "front" puts a at b's -Y (3104 of 3123), "back" at
/// +Y, "under" below b; "leftside" puts a at b's +X (2844 of 3213), i.e. on b's own left as
/// b itself would see it, which is its right side as the project names sides (seen by a
/// viewer in front of it: right = +X); "rightside" the mirror. onleft/onright/oncenter
/// (where on b's top a sits) have no consistent side and are left out with pairaround and
/// pairaligned; horizonsupport (hanging on b's side) becomes "on" like vertsupport.
const char* projectRelation(const std::string& kind) {
  static const std::pair<const char*, const char*> kTable[] = {
      {"vertsupport", "on"},    {"horizonsupport", "on"}, {"leftside", "right_of"},
      {"rightside", "left_of"}, {"front", "in_front_of"}, {"back", "behind"},
      {"near", "near"},         {"under", "under"},
  };
  for (const auto& [from, to] : kTable) {
    if (kind == from) return to;
  }
  return nullptr;
}

}  // namespace

kb::Result<CorpusScene> readSsgScene(std::string_view text, const std::string& file,
                                     double metres_per_unit, ImportIssues& issues) {
  if (!(metres_per_unit > 0) || !std::isfinite(metres_per_unit)) {
    return kb::fail(file + ": metres_per_unit must be a positive number");
  }
  Parser parser(file, issues);
  kb::Result<RawScene> parsed = parser.parse(text);
  if (!parsed) return parsed.error();
  RawScene& raw = parsed.value();
  auto issue = [&](int line, std::string entry, std::string message, bool skipped) {
    issues.push_back({file, std::move(entry), line, std::move(message), skipped});
  };

  if (static_cast<int>(raw.models.size()) != raw.model_count) {
    issue(0, "",
          "modelCount says " + std::to_string(raw.model_count) + " but " +
              std::to_string(raw.models.size()) + " models follow",
          false);
  }

  // Models by index; the room is the model with parentId -1.
  std::unordered_map<int, size_t> by_index;
  for (size_t i = 0; i < raw.models.size(); ++i) {
    RawModel& m = raw.models[i];
    if (!by_index.emplace(m.index, i).second) {
      if (!m.broken) issue(m.line, modelEntry(m), "duplicate model index; model skipped", true);
      m.broken = true;
    }
  }
  int room_index = -1;
  for (const RawModel& m : raw.models) {
    if (!m.broken && m.has_parent && m.parent == -1) {
      room_index = m.index;
      break;
    }
  }
  if (room_index < 0)
    issue(0, "", "no room model (parentId -1); the room outline is unknown", false);

  std::unordered_map<int, int> horizon;  // child -> what it hangs on
  for (const Relation& r : raw.horizonsupport) horizon.emplace(r.a, r.b);

  // Floor height: the median bottom of what stands on the room.
  std::vector<double> floor_bottoms;
  for (const RawModel& m : raw.models) {
    if (m.broken || !m.has_parent || !m.has_position || m.parent != room_index || room_index < 0)
      continue;
    if (horizon.count(m.index) || !std::isfinite(m.position.z)) continue;
    floor_bottoms.push_back(m.position.z);
  }
  double floor_z = median(floor_bottoms);
  if (!std::isfinite(floor_z)) {
    floor_z = 0;
    if (room_index >= 0) {
      const RawModel& room = raw.models[by_index[room_index]];
      if (room.has_position && std::isfinite(room.position.z)) floor_z = room.position.z;
    }
  }
  const double s = metres_per_unit;

  CorpusScene scene;
  scene.id = fileStem(file);
  scene.source_path = file;
  scene.corpus = "stanford-ssg";

  // Room outline.
  if (room_index >= 0) {
    const RawModel& room = raw.models[by_index[room_index]];
    if (room.has_top && std::all_of(room.top.begin(), room.top.end(), finite)) {
      double top_z = -std::numeric_limits<double>::infinity();
      for (const kb::Vec3& c : room.top) {
        scene.room_polygon.push_back({c.x * s, c.y * s});
        top_z = std::max(top_z, c.z);
      }
      kb::makeCounterClockwise(scene.room_polygon);
      scene.room_height_m = std::max(0.0, (top_z - floor_z) * s);
    } else {
      issue(room.line, modelEntry(room), "room model has no usable bbTopPlane; outline unknown",
            false);
    }
  }

  // Objects.
  std::unordered_map<int, int> output_index;  // model index -> index in scene.objects
  std::vector<int> parent_model;              // per output object
  std::vector<size_t> source_model;           // per output object: index into raw.models
  for (size_t k = 0; k < raw.models.size(); ++k) {
    const RawModel& m = raw.models[k];
    if (m.broken || m.index == room_index) continue;
    const std::string problem = modelProblem(m);
    if (!problem.empty()) {
      issue(m.line, modelEntry(m), problem + "; model skipped", true);
      continue;
    }
    auto category = raw.categories.find(m.index);
    if (category == raw.categories.end()) {
      issue(m.line, modelEntry(m), "no object node names this model's category; model skipped",
            true);
      continue;
    }
    CorpusObject o = modelBox(m);
    o.label = category->second;
    if (auto a = raw.attributes.find(m.index); a != raw.attributes.end()) o.attributes = a->second;
    o.position_m = {o.position_m.x * s, o.position_m.y * s, (o.position_m.z - floor_z) * s};
    o.size_m = o.size_m * s;
    output_index[m.index] = static_cast<int>(scene.objects.size());
    parent_model.push_back(m.parent);
    source_model.push_back(k);
    scene.objects.push_back(std::move(o));
  }

  // Support from parentId, attachment from horizonsupport.
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    CorpusObject& o = scene.objects[i];
    const RawModel& m = raw.models[source_model[i]];
    const int parent = parent_model[i];
    const bool hangs = horizon.count(m.index) > 0;
    if (room_index >= 0 && parent == room_index) {
      o.support = hangs ? SupportKind::Wall : SupportKind::Floor;
    } else if (auto p = output_index.find(parent); p != output_index.end() && parent != m.index) {
      o.support = SupportKind::Object;
      o.support_parent = p->second;
    } else if (!by_index.count(parent) || parent == m.index) {
      issue(m.line, modelEntry(m),
            "parentId " + std::to_string(parent) + " names no model; support left unknown", false);
    }
    o.attachment = hangs ? kb::Side::Back : kb::Side::Bottom;
  }

  // Cross-check the support relations against parentId.
  auto check = [&](const std::vector<Relation>& relations, const char* kind) {
    for (const Relation& r : relations) {
      auto m = by_index.find(r.a);
      if (m == by_index.end()) continue;
      const RawModel& model = raw.models[m->second];
      if (model.has_parent && model.parent != r.b) {
        issue(r.line, modelEntry(model),
              std::string(kind) + " says " + std::to_string(r.b) + " but parentId is " +
                  std::to_string(model.parent) + "; parentId used",
              false);
      }
    }
  };
  check(raw.vertsupport, "vertsupport");
  check(raw.horizonsupport, "horizonsupport");

  // Parent cycles would make the support forest a graph: cut them.
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    int at = static_cast<int>(i);
    for (size_t steps = 0; at >= 0 && steps <= scene.objects.size(); ++steps) {
      const CorpusObject& o = scene.objects[at];
      at = o.support == SupportKind::Object ? o.support_parent : -1;
      if (at == static_cast<int>(i)) {
        issue(scene.objects[i].line, "model " + scene.objects[i].model_id,
              "support parents form a cycle; support left unknown", false);
        scene.objects[i].support = SupportKind::Unknown;
        scene.objects[i].support_parent = -1;
        break;
      }
    }
  }

  // Annotated relations between two kept objects, in the project's words.
  for (const Relation& r : raw.pairs) {
    const char* relation = projectRelation(r.kind);
    auto a = output_index.find(r.a), b = output_index.find(r.b);
    if (relation == nullptr || a == output_index.end() || b == output_index.end()) continue;
    scene.relations.push_back({relation, a->second, b->second});
  }

  // Scene type from "<attributes> <label>".
  std::vector<std::string> labels;
  labels.reserve(scene.objects.size());
  for (const CorpusObject& o : scene.objects) {
    std::string text;
    for (const std::string& a : o.attributes) text += a + " ";
    labels.push_back(text + o.label);
  }
  scene.scene_type = inferSceneType(labels);
  scene.scene_type_inferred = true;
  return scene;
}

kb::Result<CorpusScene> readSsgFile(const std::string& path, double metres_per_unit,
                                    ImportIssues& issues) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return kb::fail("cannot open Stanford scene file '" + path + "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) return kb::fail("cannot read Stanford scene file '" + path + "'");
  return readSsgScene(buffer.str(), path, metres_per_unit, issues);
}

SsgScaleEstimate estimateSsgUnitScaleDetailed(const std::vector<std::string>& paths) {
  struct Reference {
    const char* what;
    double real_top_m;
    bool (*matches)(const CorpusObject&);
  };
  static const Reference kReferences[] = {
      {"desk", 0.75, [](const CorpusObject& o) { return o.label == "desk"; }},
      {"dining table", 0.74,
       [](const CorpusObject& o) {
         return o.label == "table" &&
                std::find(o.attributes.begin(), o.attributes.end(), "dining") != o.attributes.end();
       }},
      {"kitchen counter", 0.91, [](const CorpusObject& o) { return o.label == "counter"; }},
  };
  constexpr int kMinInstances = 5;

  // Box tops above the floor, in file units, of upright floor-standing instances.
  std::vector<std::vector<double>> tops(std::size(kReferences));
  SsgScaleEstimate estimate;
  for (const std::string& path : paths) {
    ImportIssues ignored;
    kb::Result<CorpusScene> scene = readSsgFile(path, 1.0, ignored);
    if (!scene) continue;
    ++estimate.files_read;
    for (const CorpusObject& o : scene->objects) {
      if (o.support != SupportKind::Floor || !o.has_orientation || o.size_m.z <= 0) continue;
      for (size_t r = 0; r < std::size(kReferences); ++r) {
        if (kReferences[r].matches(o)) tops[r].push_back(o.position_m.z + o.size_m.z);
      }
    }
  }

  std::vector<double> factors;
  for (size_t r = 0; r < std::size(kReferences); ++r) {
    SsgScaleReference ref;
    ref.what = kReferences[r].what;
    ref.real_top_m = kReferences[r].real_top_m;
    ref.count = static_cast<int>(tops[r].size());
    ref.median_top_units = tops[r].empty() ? 0 : median(tops[r]);
    if (ref.count >= kMinInstances && ref.median_top_units > 0) {
      ref.metres_per_unit = ref.real_top_m / ref.median_top_units;
      factors.push_back(ref.metres_per_unit);
    }
    estimate.references.push_back(ref);
  }
  estimate.metres_per_unit = factors.empty() ? kNaN : median(factors);
  return estimate;
}

double estimateSsgUnitScale(const std::vector<std::string>& paths) {
  return estimateSsgUnitScaleDetailed(paths).metres_per_unit;
}

}  // namespace kbuild
