// JSON encodings of word lists and polygons, via nlohmann_json.
#include "kb/json_lists.h"

#include <nlohmann/json.hpp>

namespace kb {

std::string wordsToJson(const std::vector<std::string>& words) {
  return nlohmann::json(words).dump();
}

std::vector<std::string> wordsFromJson(const std::string& text) {
  auto parsed = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  std::vector<std::string> words;
  if (!parsed.is_array()) return words;
  for (const auto& item : parsed) {
    if (item.is_string()) words.push_back(item.get<std::string>());
  }
  return words;
}

std::string polygonToJson(const Polygon2& polygon) {
  nlohmann::json points = nlohmann::json::array();
  for (const Vec2& p : polygon) {
    // Millimetre precision keeps the KB small and the text stable across runs.
    points.push_back({std::round(p.x * 1000.0) / 1000.0, std::round(p.y * 1000.0) / 1000.0});
  }
  return points.dump();
}

Polygon2 polygonFromJson(const std::string& text) {
  auto parsed = nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
  Polygon2 polygon;
  if (!parsed.is_array()) return polygon;
  for (const auto& point : parsed) {
    if (point.is_array() && point.size() == 2 && point[0].is_number() && point[1].is_number()) {
      polygon.push_back({point[0].get<double>(), point[1].get<double>()});
    }
  }
  return polygon;
}

}  // namespace kb
