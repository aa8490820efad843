// Colour words to RGB from data/colours.tsv (read once, first reference point per word), a
// small table of material colours, and the functional-height groups.
#include "generate/appearance.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <vector>

#include "kb/default_paths.h"

namespace generate {

namespace {

using Rgb = std::array<double, 3>;

/// Every reference point of data/colours.tsv, in file order.
const std::vector<std::pair<std::string, Rgb>>& referencePoints() {
  static const std::vector<std::pair<std::string, Rgb>> points = [] {
    std::vector<std::pair<std::string, Rgb>> out;
    std::ifstream in(kb::dataDir() + "/colours.tsv");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == '#') continue;
      std::istringstream fields(line);
      std::string word;
      int r = 0, g = 0, b = 0;
      if (!std::getline(fields, word, '\t') || !(fields >> r >> g >> b)) continue;
      out.emplace_back(word, Rgb{r / 255.0, g / 255.0, b / 255.0});
    }
    return out;
  }();
  return points;
}

const std::map<std::string, Rgb>& colourTable() {
  static const std::map<std::string, Rgb> table = [] {
    std::map<std::string, Rgb> out;
    for (const auto& [word, rgb] : referencePoints()) out.emplace(word, rgb);  // first wins
    return out;
  }();
  return table;
}

/// sRGB in [0, 1] to CIELAB (D65).
Rgb lab(const Rgb& srgb) {
  auto linear = [](double c) {
    c = std::clamp(c, 0.0, 1.0);
    return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
  };
  const double r = linear(srgb[0]), g = linear(srgb[1]), b = linear(srgb[2]);
  const double x = (0.4124 * r + 0.3576 * g + 0.1805 * b) / 0.95047;
  const double y = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  const double z = (0.0193 * r + 0.1192 * g + 0.9505 * b) / 1.08883;
  auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116; };
  return {116 * f(y) - 16, 500 * (f(x) - f(y)), 200 * (f(y) - f(z))};
}

}  // namespace

std::optional<std::array<double, 3>> colourRgb(const std::string& word) {
  const auto& table = colourTable();
  std::string key = word == "grey" ? "gray" : word;
  if (auto it = table.find(key); it != table.end()) return it->second;
  return std::nullopt;
}

std::string colourWordOf(const std::array<double, 3>& rgb) {
  const Rgb target = lab(rgb);
  std::string best;
  double best_d = 1e300;
  for (const auto& [word, point] : referencePoints()) {
    const Rgb l = lab(point);
    const double d = std::pow(l[0] - target[0], 2) + std::pow(l[1] - target[1], 2) + std::pow(l[2] - target[2], 2);
    if (d < best_d) best_d = d, best = word;
  }
  return best;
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
                            "bathroom fixture", "tv stand", "nightstand", "dresser", "sideboard", "rug", "mat"}) {
    if (taxonomy.contains(group) && taxonomy.isA(category, group)) return true;
  }
  return false;
}

}  // namespace generate
