// Colour vocabulary (parsing, sRGB -> CIELAB, CIEDE2000 nearest reference) and the
// area-weighted naming of a mesh's colours (see colour_naming.h).
//
// Naming works per material: triangle areas are summed per material first, each material is
// named once, and the areas are summed per word; a model has few materials, so the cost is
// one pass over the triangles.
#include "kbuild/colour_naming.h"

#include <optional>
#include <unordered_map>

#include "kb/texture.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace kbuild {

namespace {

using kb::kPi;

struct BuiltinReference {
  const char* word;
  int r, g, b;
};

// Keep in step with data/colours.tsv (a test compares them).
constexpr BuiltinReference kBuiltin[] = {
    {"red", 200, 30, 35},     {"red", 140, 20, 25},      {"red", 255, 0, 0},
    {"orange", 240, 130, 30}, {"orange", 255, 165, 0},   {"yellow", 250, 220, 40},
    {"yellow", 255, 255, 0},  {"yellow", 240, 230, 140}, {"green", 40, 150, 60},
    {"green", 20, 90, 35},    {"green", 0, 255, 0},      {"green", 150, 210, 110},
    {"green", 110, 140, 40},  {"blue", 40, 80, 200},     {"blue", 20, 25, 120},
    {"blue", 0, 0, 255},      {"blue", 120, 170, 230},   {"blue", 30, 120, 150},
    {"purple", 130, 50, 160}, {"purple", 75, 10, 125},   {"purple", 180, 120, 210},
    {"pink", 245, 165, 190},  {"pink", 230, 60, 150},    {"brown", 120, 70, 30},
    {"brown", 75, 45, 25},    {"brown", 165, 110, 60},   {"brown", 180, 80, 30},
    {"brown", 105, 45, 30},   {"beige", 225, 205, 165},  {"beige", 205, 180, 135},
    {"beige", 240, 228, 190}, {"black", 20, 20, 20},     {"white", 245, 245, 245},
    {"white", 220, 220, 220}, {"gray", 128, 128, 128},   {"gray", 70, 70, 70},
    {"gray", 170, 170, 170},
};

double srgbToLinear(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// sRGB in [0, 1] to CIELAB, D65 white.
std::array<double, 3> srgbToLab(double r8, double g8, double b8) {
  double r = srgbToLinear(r8), g = srgbToLinear(g8), b = srgbToLinear(b8);
  double x = 0.4124564 * r + 0.3575761 * g + 0.1804375 * b;
  double y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  double z = 0.0193339 * r + 0.1191920 * g + 0.9503041 * b;
  auto f = [](double t) {
    constexpr double kDelta = 6.0 / 29.0;
    return t > kDelta * kDelta * kDelta ? std::cbrt(t) : t / (3 * kDelta * kDelta) + 4.0 / 29.0;
  };
  double fx = f(x / 0.95047), fy = f(y / 1.0), fz = f(z / 1.08883);
  return {116 * fy - 16, 500 * (fx - fy), 200 * (fy - fz)};
}

double degrees(double rad) { return rad * 180.0 / kPi; }
double radians(double deg) { return deg * kPi / 180.0; }

// CIEDE2000 colour difference (Sharma, Wu, Dalal 2005), kL = kC = kH = 1.
double deltaE2000(const std::array<double, 3>& lab1, const std::array<double, 3>& lab2) {
  const double l1 = lab1[0], a1 = lab1[1], b1 = lab1[2];
  const double l2 = lab2[0], a2 = lab2[1], b2 = lab2[2];
  const double c_bar = 0.5 * (std::hypot(a1, b1) + std::hypot(a2, b2));
  const double c_bar7 = std::pow(c_bar, 7);
  const double g = 0.5 * (1 - std::sqrt(c_bar7 / (c_bar7 + std::pow(25.0, 7))));
  const double a1p = (1 + g) * a1, a2p = (1 + g) * a2;
  const double c1p = std::hypot(a1p, b1), c2p = std::hypot(a2p, b2);
  auto hue = [](double b, double ap) {
    if (b == 0 && ap == 0) return 0.0;
    double h = degrees(std::atan2(b, ap));
    return h < 0 ? h + 360 : h;
  };
  const double h1p = hue(b1, a1p), h2p = hue(b2, a2p);
  const double dl = l2 - l1, dc = c2p - c1p;
  double dh = 0;
  if (c1p * c2p != 0) {
    dh = h2p - h1p;
    if (dh > 180) dh -= 360;
    if (dh < -180) dh += 360;
  }
  const double d_big_h = 2 * std::sqrt(c1p * c2p) * std::sin(radians(dh / 2));
  const double l_bar = 0.5 * (l1 + l2), cp_bar = 0.5 * (c1p + c2p);
  double h_bar = h1p + h2p;
  if (c1p * c2p != 0) {
    if (std::abs(h1p - h2p) <= 180) {
      h_bar = 0.5 * (h1p + h2p);
    } else {
      h_bar = h1p + h2p < 360 ? 0.5 * (h1p + h2p + 360) : 0.5 * (h1p + h2p - 360);
    }
  }
  const double t = 1 - 0.17 * std::cos(radians(h_bar - 30)) + 0.24 * std::cos(radians(2 * h_bar)) +
                   0.32 * std::cos(radians(3 * h_bar + 6)) -
                   0.20 * std::cos(radians(4 * h_bar - 63));
  const double d_theta = 30 * std::exp(-std::pow((h_bar - 275) / 25, 2));
  const double cp_bar7 = std::pow(cp_bar, 7);
  const double r_c = 2 * std::sqrt(cp_bar7 / (cp_bar7 + std::pow(25.0, 7)));
  const double s_l =
      1 + 0.015 * (l_bar - 50) * (l_bar - 50) / std::sqrt(20 + (l_bar - 50) * (l_bar - 50));
  const double s_c = 1 + 0.045 * cp_bar;
  const double s_h = 1 + 0.015 * cp_bar * t;
  const double r_t = -std::sin(radians(2 * d_theta)) * r_c;
  const double tl = dl / s_l, tc = dc / s_c, th = d_big_h / s_h;
  return std::sqrt(tl * tl + tc * tc + th * th + r_t * tc * th);
}

std::string_view trimRight(std::string_view s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.remove_suffix(1);
  return s;
}

bool parseByte(std::string_view field, int& value) {
  auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
  return error == std::errc() && end == field.data() + field.size() && value >= 0 && value <= 255;
}

double triangleArea(const kb::Mesh& mesh, size_t t) {
  kb::Vec3 a = mesh.vertex(mesh.indices[3 * t]), b = mesh.vertex(mesh.indices[3 * t + 1]),
           c = mesh.vertex(mesh.indices[3 * t + 2]);
  return 0.5 * kb::length(kb::cross(b - a, c - a));
}

// Exporters write a neutral grey Kd (0.64, 0.8) beside a texture: the texture is the colour
// one sees. A coloured Kd tints it.
bool neutralBase(const kb::Material& m) {
  const auto& b = m.base_colour;
  return std::max({b[0], b[1], b[2]}) - std::min({b[0], b[1], b[2]}) < 0.02f && b[0] >= 0.5f;
}

// The colour words a textured material shows, with the area each covers: every triangle is
// sampled on a barycentric grid at its UVs (more points for triangles covering more texels),
// each sample named (names cached per 5-bit colour cell) and given its share of the
// triangle's 3D area. A texture atlas thus counts only where it is used, and an atlas holding
// an orange top and grey drawers names both. Empty when the material has no decodable
// texture or the mesh no UVs.
std::vector<std::pair<std::string, double>> texturedWordAreas(const kb::Mesh& mesh, size_t m,
                                                              const ColourVocabulary& vocabulary) {
  std::vector<std::pair<std::string, double>> out;
  const size_t vertex_count = mesh.vertexCount();
  const kb::Material& material = mesh.materials[m];
  if (mesh.uvs.size() != 2 * vertex_count || material.texture_bytes.empty()) return out;
  std::optional<kb::DecodedTexture> texture = kb::decodeTexture(material.texture_bytes);
  if (!texture) return out;
  const bool neutral = neutralBase(material);
  std::unordered_map<int, size_t> word_of_cell;  // 5-bit colour cell -> index into out
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const uint32_t tm = t < mesh.triangle_material.size() ? mesh.triangle_material[t] : 0;
    if (tm != m) continue;
    const uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
    if (i0 >= vertex_count || i1 >= vertex_count || i2 >= vertex_count) continue;
    const double area = triangleArea(mesh, t);
    if (!(area > 0) || !std::isfinite(area)) continue;
    const double u[3] = {mesh.uvs[2 * i0], mesh.uvs[2 * i1], mesh.uvs[2 * i2]};
    const double v[3] = {mesh.uvs[2 * i0 + 1], mesh.uvs[2 * i1 + 1], mesh.uvs[2 * i2 + 1]};
    const double uv_area = 0.5 * std::abs((u[1] - u[0]) * (v[2] - v[0]) - (u[2] - u[0]) * (v[1] - v[0]));
    const double texels = uv_area * texture->width * texture->height;
    const int n = std::clamp(static_cast<int>(std::sqrt(std::max(0.0, texels) / 16)), 2, 12);
    std::vector<std::pair<size_t, double>> samples;  // word index, alpha
    double alpha_sum = 0;
    for (int a = 0; a < n; ++a) {
      for (int b = 0; a + b < n; ++b) {
        const double wa = (a + 1.0 / 3) / n, wb = (b + 1.0 / 3) / n, wc = 1 - wa - wb;
        const std::array<float, 4> texel =
            texture->at(wa * u[0] + wb * u[1] + wc * u[2], wa * v[0] + wb * v[1] + wc * v[2]);
        if (texel[3] <= 0) continue;
        std::array<float, 3> colour{texel[0], texel[1], texel[2]};
        if (!neutral) {
          for (int c = 0; c < 3; ++c) colour[c] *= material.base_colour[c];
        }
        const auto cell = [](float x) { return std::clamp(static_cast<int>(x * 31.99f), 0, 31); };
        const int key = cell(colour[0]) << 10 | cell(colour[1]) << 5 | cell(colour[2]);
        auto found = word_of_cell.find(key);
        if (found == word_of_cell.end()) {
          const std::string word = vocabulary.nearest(colour);
          auto it = std::find_if(out.begin(), out.end(), [&](const auto& e) { return e.first == word; });
          size_t index = static_cast<size_t>(it - out.begin());
          if (it == out.end()) out.emplace_back(word, 0.0);
          found = word_of_cell.emplace(key, index).first;
        }
        samples.push_back({found->second, texel[3]});
        alpha_sum += texel[3];
      }
    }
    for (const auto& [index, alpha] : samples) out[index].second += area * alpha / alpha_sum;
  }
  return out;
}

}  // namespace

kb::Result<ColourVocabulary> ColourVocabulary::parse(std::string_view text,
                                                     const std::string& source_name) {
  ColourVocabulary vocabulary;
  int line_number = 0;
  while (!text.empty()) {
    size_t newline = text.find('\n');
    std::string_view line = trimRight(text.substr(0, newline));
    text = newline == std::string_view::npos ? std::string_view() : text.substr(newline + 1);
    ++line_number;
    size_t first = line.find_first_not_of(" \t");
    if (first == std::string_view::npos || line[first] == '#') continue;

    std::string_view fields[4];
    size_t field_count = 0;
    bool too_many = false;
    for (std::string_view rest = line;;) {
      size_t tab = rest.find('\t');
      if (field_count == 4) {
        too_many = true;
        break;
      }
      fields[field_count++] = rest.substr(0, tab);
      if (tab == std::string_view::npos) break;
      rest = rest.substr(tab + 1);
    }
    int rgb[3] = {0, 0, 0};
    bool ok = !too_many && field_count == 4 && !fields[0].empty() && parseByte(fields[1], rgb[0]) &&
              parseByte(fields[2], rgb[1]) && parseByte(fields[3], rgb[2]);
    if (!ok) {
      return kb::fail(source_name + ":" + std::to_string(line_number) +
                      ": expected word<TAB>r<TAB>g<TAB>b with r, g, b integers in 0..255, got '" +
                      std::string(line) + "'");
    }
    vocabulary.references_.push_back(Reference{
        std::string(fields[0]), srgbToLab(rgb[0] / 255.0, rgb[1] / 255.0, rgb[2] / 255.0)});
  }
  if (vocabulary.references_.empty()) {
    return kb::fail(source_name +
                    ": no colour reference points (expected word<TAB>r<TAB>g<TAB>b lines)");
  }
  return vocabulary;
}

kb::Result<ColourVocabulary> ColourVocabulary::load(const std::string& tsv_path) {
  std::ifstream in(tsv_path, std::ios::binary);
  if (!in) return kb::fail(tsv_path + ": cannot open the colour vocabulary");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return kb::fail(tsv_path + ": cannot read the colour vocabulary");
  return parse(text.str(), tsv_path);
}

ColourVocabulary ColourVocabulary::builtin() {
  ColourVocabulary vocabulary;
  for (const BuiltinReference& ref : kBuiltin) {
    vocabulary.references_.push_back(
        Reference{ref.word, srgbToLab(ref.r / 255.0, ref.g / 255.0, ref.b / 255.0)});
  }
  return vocabulary;
}

std::string ColourVocabulary::nearest(std::array<float, 3> rgb) const {
  const std::array<double, 3> lab =
      srgbToLab(std::isfinite(rgb[0]) ? rgb[0] : 0, std::isfinite(rgb[1]) ? rgb[1] : 0,
                std::isfinite(rgb[2]) ? rgb[2] : 0);
  const Reference* best = nullptr;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const Reference& ref : references_) {
    double d = deltaE2000(lab, ref.lab);
    if (d < best_distance) {
      best_distance = d;
      best = &ref;
    }
  }
  return best != nullptr ? best->word : std::string();
}

std::vector<std::string> ColourVocabulary::words() const {
  std::vector<std::string> words;
  for (const Reference& ref : references_) {
    if (std::find(words.begin(), words.end(), ref.word) == words.end()) words.push_back(ref.word);
  }
  return words;
}

std::vector<std::string> nameColours(const kb::Mesh& mesh, const ColourVocabulary& vocabulary,
                                     const ColourNamingOptions& options) {
  if (mesh.materials.empty()) return {};

  // Area per material.
  std::vector<double> material_area(mesh.materials.size(), 0.0);
  const size_t vertex_count = mesh.vertexCount();
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    uint32_t material = t < mesh.triangle_material.size() ? mesh.triangle_material[t] : 0;
    if (material >= mesh.materials.size()) continue;
    if (mesh.indices[3 * t] >= vertex_count || mesh.indices[3 * t + 1] >= vertex_count ||
        mesh.indices[3 * t + 2] >= vertex_count) {
      continue;
    }
    double area = triangleArea(mesh, t);
    if (std::isfinite(area)) material_area[material] += area;
  }

  // Opaque materials only, unless they have no area.
  double opaque_area = 0;
  for (size_t m = 0; m < mesh.materials.size(); ++m) {
    if (mesh.materials[m].opacity >= options.min_opacity) opaque_area += material_area[m];
  }
  const bool skip_transparent = opaque_area > 0;

  // Area per word, in order of first appearance for stable ties.
  std::vector<std::pair<std::string, double>> word_area;
  double total = 0;
  for (size_t m = 0; m < mesh.materials.size(); ++m) {
    const kb::Material& material = mesh.materials[m];
    if (material_area[m] <= 0) continue;
    if (skip_transparent && material.opacity < options.min_opacity) continue;
    auto add = [&](const std::string& word, double area) {
      auto it = std::find_if(word_area.begin(), word_area.end(),
                             [&](const auto& entry) { return entry.first == word; });
      if (it == word_area.end()) {
        word_area.emplace_back(word, area);
      } else {
        it->second += area;
      }
      total += area;
    };
    // A texture with UVs: named where it is used (texturedWordAreas).
    std::vector<std::pair<std::string, double>> textured = texturedWordAreas(mesh, m, vocabulary);
    if (!textured.empty()) {
      for (const auto& [word, area] : textured) add(word, area);
      continue;
    }
    std::array<float, 3> colour = material.base_colour;
    if (material.has_texture_mean) {
      for (int c = 0; c < 3; ++c) colour[c] = neutralBase(material) ? material.texture_mean[c] : colour[c] * material.texture_mean[c];
    }
    add(vocabulary.nearest(colour), material_area[m]);
  }
  if (!(total > 0)) return {};

  // The words with enough share, largest first.
  std::stable_sort(word_area.begin(), word_area.end(),
                   [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::string> words;
  for (size_t k = 0; k < word_area.size() && words.size() < options.max_words; ++k) {
    if (k > 0 && word_area[k].second / total < options.min_share) break;
    words.push_back(word_area[k].first);
  }
  return words;
}

}  // namespace kbuild
