// Sweet Home 3D home reader: Home.xml from the .sh3d zip (through ZipArchive), parsed with
// pugixml (this file is pugixml's only user among the corpus readers), then levels, rooms,
// walls and pieces turned into per-room scenes (rules in sh3d_reader.h).
//
// The DOM is walked once to collect plain records (levels, rooms, wall faces, pieces with
// their Home.xml line); scenes are then assembled from those records, so nothing of pugixml
// outlives this file. pugixml reports no exceptions; attributes are read as text and
// converted with std::from_chars so that a malformed number is caught, not read as 0.
#include "kbuild/sh3d_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <pugixml.hpp>
#include <set>

#include "kb/polygon.h"
#include "kbuild/corpus_geometry.h"
#include "kbuild/scene_type_inference.h"
#include "kbuild/support_inference.h"
#include "kbuild/zip_archive.h"

namespace kbuild {

namespace {

constexpr double kCm = 0.01;
/// Doors and windows join the rooms within this distance (plus half their depth). [m]
constexpr double kOpeningReachM = 0.25;

struct Level {
  double height_m = 0;
};

struct Room {
  std::string name;  ///< Trimmed; empty when unnamed.
  std::string level;
  kb::Polygon2 polygon;  ///< Ours, metres, CCW.
  double area_m2 = 0;
  int line = 0;
};

struct Piece {
  CorpusObject object;
  std::string level;
  bool door_or_window = false;
  double drop_on_top_m = std::numeric_limits<double>::quiet_NaN();
};

struct Wall {
  std::string level;
  Segment2 faces[2];
};

std::string fileStem(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

std::string trimmed(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

/// The attribute as a number: nullopt when present but not a finite number; `fallback` when
/// absent.
std::optional<double> number(const pugi::xml_node& node, const char* name,
                             std::optional<double> fallback) {
  const pugi::xml_attribute attr = node.attribute(name);
  if (!attr) return fallback;
  const char* text = attr.value();
  const char* end = text + std::char_traits<char>::length(text);
  double v = 0;
  auto [ptr, ec] = std::from_chars(text, end, v);
  if (ec != std::errc() || ptr != end || !std::isfinite(v)) return std::nullopt;
  return v;
}

/// 1-based line of a byte offset, from the sorted offsets of the newlines.
int lineOf(const std::vector<size_t>& newlines, ptrdiff_t offset) {
  if (offset < 0) return 0;
  return static_cast<int>(
             std::upper_bound(newlines.begin(), newlines.end(), static_cast<size_t>(offset)) -
             newlines.begin()) +
         1;
}

class HomeReader {
 public:
  HomeReader(std::string_view xml, const std::string& file, ImportIssues& issues)
      : xml_(xml), file_(file), issues_(issues) {
    for (size_t i = 0; i < xml.size(); ++i) {
      if (xml[i] == '\n') newlines_.push_back(i);
    }
  }

  kb::Result<std::vector<CorpusScene>> read();

 private:
  void issue(int line, std::string entry, std::string message, bool skipped) {
    issues_.push_back({file_, std::move(entry), line, std::move(message), skipped});
  }
  int line(const pugi::xml_node& node) const { return lineOf(newlines_, node.offset_debug()); }
  void collect(const pugi::xml_node& parent, const std::string& inherited_level);
  void readRoom(const pugi::xml_node& node);
  void readWall(const pugi::xml_node& node);
  void readPiece(const pugi::xml_node& node, const std::string& inherited_level);
  std::vector<CorpusScene> assemble();

  std::string_view xml_;
  const std::string& file_;
  ImportIssues& issues_;
  std::vector<size_t> newlines_;
  double wall_height_m_ = 0;
  std::map<std::string, Level> levels_;
  std::vector<Room> rooms_;
  std::vector<Wall> walls_;
  std::vector<Piece> pieces_;
};

void HomeReader::readRoom(const pugi::xml_node& node) {
  Room room;
  room.name = trimmed(node.attribute("name").value());
  room.level = node.attribute("level").value();
  room.line = line(node);
  for (const pugi::xml_node& point : node.children("point")) {
    const std::optional<double> x = number(point, "x", std::nullopt);
    const std::optional<double> y = number(point, "y", std::nullopt);
    if (!x || !y) {
      issue(lineOf(newlines_, point.offset_debug()), "room '" + room.name + "'",
            "room point without numeric x and y; point ignored", false);
      continue;
    }
    room.polygon.push_back({*x * kCm, -*y * kCm});
  }
  kb::makeCounterClockwise(room.polygon);
  room.area_m2 = kb::signedArea(room.polygon);
  if (room.polygon.size() < 3) {
    issue(room.line, "room '" + room.name + "'",
          "room with fewer than 3 points; nothing can be placed in it", false);
  }
  rooms_.push_back(std::move(room));
}

void HomeReader::readWall(const pugi::xml_node& node) {
  const auto xs = number(node, "xStart", std::nullopt), ys = number(node, "yStart", std::nullopt);
  const auto xe = number(node, "xEnd", std::nullopt), ye = number(node, "yEnd", std::nullopt);
  const auto thickness = number(node, "thickness", 0.0);
  if (!xs || !ys || !xe || !ye || !thickness) {
    issue(line(node), node.attribute("id").value(), "wall without numeric ends; ignored", false);
    return;
  }
  const kb::Vec2 a{*xs * kCm, -*ys * kCm}, b{*xe * kCm, -*ye * kCm};
  const double len = std::hypot(b.x - a.x, b.y - a.y);
  if (len <= 0) return;
  const double half = *thickness * kCm / 2;
  const kb::Vec2 n{-(b.y - a.y) / len * half, (b.x - a.x) / len * half};
  Wall wall;
  wall.level = node.attribute("level").value();
  wall.faces[0] = {{a.x + n.x, a.y + n.y}, {b.x + n.x, b.y + n.y}};
  wall.faces[1] = {{a.x - n.x, a.y - n.y}, {b.x - n.x, b.y - n.y}};
  walls_.push_back(wall);
}

void HomeReader::readPiece(const pugi::xml_node& node, const std::string& inherited_level) {
  Piece piece;
  CorpusObject& o = piece.object;
  const std::string id = node.attribute("id").value();
  o.label = node.attribute("name").value();
  o.model_id = node.attribute("catalogId").value();
  if (o.label.empty()) o.label = o.model_id.empty() ? std::string(node.name()) : o.model_id;
  o.line = line(node);
  const std::string entry = "'" + o.label + "'" + (id.empty() ? "" : " (" + id + ")");
  piece.level = node.attribute("level") ? node.attribute("level").value() : inherited_level;
  piece.door_or_window = std::string_view(node.name()) == "doorOrWindow";

  if (std::string_view(node.attribute("visible").value()) == "false") {
    issue(o.line, entry, "invisible piece; skipped", true);
    return;
  }
  const auto x = number(node, "x", std::nullopt), y = number(node, "y", std::nullopt);
  const auto elevation = number(node, "elevation", 0.0), angle = number(node, "angle", 0.0);
  const auto width = number(node, "width", std::nullopt),
             depth = number(node, "depth", std::nullopt);
  const auto height = number(node, "height", std::nullopt);
  const auto drop = number(node, "dropOnTopElevation", 1.0);
  if (!x || !y || !elevation || !angle || !width || !depth || !height) {
    issue(o.line, entry,
          "piece without numeric x, y, elevation, angle, width, depth and height; skipped", true);
    return;
  }
  if (*width < 0 || *depth < 0 || *height < 0) {
    issue(o.line, entry, "piece with a negative size; skipped", true);
    return;
  }
  o.position_m = {*x * kCm, -*y * kCm, *elevation * kCm};
  o.yaw_rad = wrapAngle(-*angle);
  o.size_m = {*width * kCm, *depth * kCm, *height * kCm};
  if (drop && *drop > 0 && *drop <= 1) piece.drop_on_top_m = *drop * o.size_m.z;
  if (piece.door_or_window) {
    o.support = SupportKind::Wall;
    o.attachment = kb::Side::Back;
  }
  pieces_.push_back(std::move(piece));
}

void HomeReader::collect(const pugi::xml_node& parent, const std::string& inherited_level) {
  for (const pugi::xml_node& node : parent.children()) {
    const std::string_view tag = node.name();
    if (tag == "pieceOfFurniture" || tag == "light" || tag == "doorOrWindow") {
      readPiece(node, inherited_level);
    } else if (tag == "furnitureGroup") {
      const std::string level =
          node.attribute("level") ? node.attribute("level").value() : inherited_level;
      collect(node, level);
    }
  }
}

kb::Result<std::vector<CorpusScene>> HomeReader::read() {
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed =
      doc.load_buffer(xml_.data(), xml_.size(), pugi::parse_default, pugi::encoding_auto);
  if (!parsed) {
    return kb::fail(file_ + ": Home.xml is not well-formed XML: " + parsed.description() +
                    " at offset " + std::to_string(parsed.offset) + " (line " +
                    std::to_string(lineOf(newlines_, parsed.offset)) + ")");
  }
  const pugi::xml_node home = doc.child("home");
  if (!home) return kb::fail(file_ + ": Home.xml has no <home> element");

  // Records.
  wall_height_m_ = number(home, "wallHeight", 0.0).value_or(0) * kCm;
  for (const pugi::xml_node& node : home.children("level")) {
    Level level;
    level.height_m = number(node, "height", 0.0).value_or(0) * kCm;
    levels_[node.attribute("id").value()] = level;
  }
  for (const pugi::xml_node& node : home.children("room")) readRoom(node);
  for (const pugi::xml_node& node : home.children("wall")) readWall(node);
  collect(home, "");
  return assemble();
}

std::vector<CorpusScene> HomeReader::assemble() {
  // Rooms of each piece: the smallest containing room; openings join every room nearby.
  std::vector<std::vector<size_t>> room_pieces(rooms_.size());
  std::vector<std::string> unplaced;
  for (size_t p = 0; p < pieces_.size(); ++p) {
    const Piece& piece = pieces_[p];
    const kb::Vec2 centre{piece.object.position_m.x, piece.object.position_m.y};
    bool placed = false;
    if (piece.door_or_window) {
      const double reach = kOpeningReachM + piece.object.size_m.y / 2;
      for (size_t r = 0; r < rooms_.size(); ++r) {
        if (rooms_[r].level != piece.level || rooms_[r].polygon.size() < 3) continue;
        if (kb::contains(rooms_[r].polygon, centre) ||
            kb::boundaryDistance(rooms_[r].polygon, centre) <= reach) {
          room_pieces[r].push_back(p);
          placed = true;
        }
      }
    } else {
      int best = -1;
      for (size_t r = 0; r < rooms_.size(); ++r) {
        if (rooms_[r].level != piece.level || !kb::contains(rooms_[r].polygon, centre)) continue;
        if (best < 0 || rooms_[r].area_m2 < rooms_[best].area_m2) best = static_cast<int>(r);
      }
      if (best >= 0) {
        room_pieces[best].push_back(p);
        placed = true;
      }
    }
    if (!placed) unplaced.push_back(piece.object.label);
  }
  if (!unplaced.empty()) {
    std::string examples;
    for (size_t i = 0; i < unplaced.size() && i < 5; ++i) {
      examples += (i ? ", '" : "'") + unplaced[i] + "'";
    }
    issue(0, "",
          std::to_string(unplaced.size()) + " of " + std::to_string(pieces_.size()) +
              " pieces stand in no room and were left out (" + examples +
              (unplaced.size() > 5 ? ", ...)" : ")"),
          false);
  }

  // One scene per named room, and per unnamed room with furniture.
  const std::string stem = fileStem(file_);
  std::vector<CorpusScene> scenes;
  std::map<std::string, int> name_uses;
  for (size_t r = 0; r < rooms_.size(); ++r) {
    const Room& room = rooms_[r];
    const bool furnished = std::any_of(room_pieces[r].begin(), room_pieces[r].end(),
                                       [&](size_t p) { return !pieces_[p].door_or_window; });
    if (room.name.empty() && !furnished) continue;
    CorpusScene scene;
    if (room.name.empty()) {
      scene.id = stem + "/room" + std::to_string(r + 1);
    } else {
      const int uses = ++name_uses[room.name];
      scene.id = stem + "/" + room.name + (uses > 1 ? "#" + std::to_string(uses) : "");
    }
    scene.source_path = file_;
    scene.corpus = "sh3d";
    scene.room_name = room.name;
    scene.room_polygon = room.polygon;
    auto level = levels_.find(room.level);
    scene.room_height_m = level != levels_.end() && level->second.height_m > 0
                              ? level->second.height_m
                              : wall_height_m_;

    SupportInferenceOptions options;
    for (size_t p : room_pieces[r]) {
      scene.objects.push_back(pieces_[p].object);
      options.drop_on_top_m.push_back(pieces_[p].drop_on_top_m);
    }
    for (const Wall& wall : walls_) {
      if (wall.level != room.level) continue;
      options.extra_walls.push_back(wall.faces[0]);
      options.extra_walls.push_back(wall.faces[1]);
    }
    inferSupport(scene, options);

    scene.scene_type = sh3dRoomType(room.name);
    if (scene.scene_type.empty()) {
      std::vector<std::string> labels;
      for (const CorpusObject& o : scene.objects) labels.push_back(o.label);
      scene.scene_type = inferSceneType(labels);
      scene.scene_type_inferred = true;
    }
    scenes.push_back(std::move(scene));
  }
  return scenes;
}

}  // namespace

std::string sh3dRoomType(const std::string& room_name) {
  const std::vector<std::string> words = labelWords(room_name);
  auto starts = [](const std::string& word, const char* prefix) {
    return word.rfind(prefix, 0) == 0;
  };
  struct Rule {
    const char* prefix;
    const char* type;
  };
  // Prefixes of words, in priority order ("Bedrom" is a typo seen in the demo homes).
  static const Rule kRules[] = {
      {"bed", "bedroom"},        {"living", "living room"}, {"salon", "living room"},
      {"lounge", "living room"}, {"kitchen", "kitchen"},    {"bath", "bathroom"},
      {"toilet", "bathroom"},    {"wc", "bathroom"},        {"shower", "bathroom"},
      {"office", "office"},      {"study", "office"},       {"dining", "dining room"},
      {"corridor", "hallway"},   {"hall", "hallway"},       {"entrance", "hallway"},
      {"entry", "hallway"},      {"laundry", "laundry"},    {"garage", "garage"},
      {"dressing", "closet"},    {"closet", "closet"},      {"terrace", "balcony"},
      {"balcony", "balcony"},    {"attic", "attic"},        {"basement", "basement"},
      {"cellar", "basement"},
  };
  for (const Rule& rule : kRules) {
    for (const std::string& word : words) {
      if (starts(word, rule.prefix)) return rule.type;
    }
  }
  return {};
}

kb::Result<std::vector<CorpusScene>> readSh3dHomeXml(std::string_view xml, const std::string& file,
                                                     ImportIssues& issues) {
  HomeReader reader(xml, file, issues);
  return reader.read();
}

kb::Result<std::vector<CorpusScene>> readSh3dHome(const std::string& path, ImportIssues& issues) {
  kb::Result<std::unique_ptr<ZipArchive>> archive = ZipArchive::open(path);
  if (!archive) return kb::fail("cannot read Sweet Home 3D home: " + archive.error().message);
  if (!(*archive)->exists("Home.xml")) {
    return kb::fail(path +
                    ": no Home.xml in the archive (homes saved by Sweet Home 3D before "
                    "5.3 hold only the serialized 'Home' entry, which is not read)");
  }
  kb::Result<std::vector<unsigned char>> bytes = (*archive)->read("Home.xml");
  if (!bytes) return kb::fail("cannot read Sweet Home 3D home: " + bytes.error().message);
  const std::string_view xml(reinterpret_cast<const char*>(bytes->data()), bytes->size());
  return readSh3dHomeXml(xml, path, issues);
}

}  // namespace kbuild
