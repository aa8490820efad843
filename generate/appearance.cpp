// Colour words to RGB from data/colours.tsv (read once, first reference point per word), a
// small table of material colours, and the functional-height groups.
#include "generate/appearance.h"

#include <fstream>
#include <map>
#include <mutex>
#include <sstream>

#include "kb/default_paths.h"

namespace generate {

namespace {

const std::map<std::string, std::array<double, 3>>& colourTable() {
  static const std::map<std::string, std::array<double, 3>> table = [] {
    std::map<std::string, std::array<double, 3>> out;
    std::ifstream in(kb::dataDir() + "/colours.tsv");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream fields(line);
      std::string word;
      int r = 0, g = 0, b = 0;
      if (!std::getline(fields, word, '\t') || !(fields >> r >> g >> b)) continue;
      out.emplace(word, std::array<double, 3>{r / 255.0, g / 255.0, b / 255.0});  // first wins
    }
    return out;
  }();
  return table;
}

}  // namespace

std::optional<std::array<double, 3>> colourRgb(const std::string& word) {
  const auto& table = colourTable();
  std::string key = word == "grey" ? "gray" : word;
  if (auto it = table.find(key); it != table.end()) return it->second;
  return std::nullopt;
}

std::optional<std::array<double, 3>> materialRgb(const std::string& word) {
  static const std::map<std::string, std::array<double, 3>> table = {
      {"wood", {0.60, 0.40, 0.22}},    {"metal", {0.70, 0.70, 0.72}}, {"glass", {0.80, 0.88, 0.92}},
      {"stone", {0.72, 0.70, 0.66}},   {"leather", {0.36, 0.22, 0.14}}, {"fabric", {0.55, 0.52, 0.48}},
      {"plastic", {0.85, 0.85, 0.85}}, {"ceramic", {0.93, 0.92, 0.90}}, {"wicker", {0.75, 0.60, 0.36}},
      {"paper", {0.94, 0.92, 0.86}}};
  if (auto it = table.find(word); it != table.end()) return it->second;
  return std::nullopt;
}

bool functionalHeight(const std::string& category, const kb::Taxonomy& taxonomy) {
  for (const char* group : {"table", "counter", "seating", "bed", "kitchen appliance", "washing machine",
                            "bathroom fixture", "tv stand", "nightstand", "dresser", "sideboard"}) {
    if (taxonomy.contains(group) && taxonomy.isA(category, group)) return true;
  }
  return false;
}

}  // namespace generate
