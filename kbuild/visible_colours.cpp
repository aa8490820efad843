// Colours as seen from around the model (see nameVisibleColours in colour_naming.h): a few
// thousand orthographic rays through the Embree wrapper, each hit's colour named once per
// 5-bit colour cell.
#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_map>

#include "kbuild/colour_naming.h"
#include "kb/raycast.h"
#include "kb/texture.h"

namespace kbuild {

namespace {

constexpr int kRaysPerSide = 48;
using kb::kPi;

bool neutralBase(const kb::Material& m) {
  const auto& b = m.base_colour;
  return std::max({b[0], b[1], b[2]}) - std::min({b[0], b[1], b[2]}) < 0.02f && b[0] >= 0.5f;
}

kb::Vec3 normalised(kb::Vec3 v) {
  const double l = kb::length(v);
  return l > 0 ? v * (1 / l) : v;
}

}  // namespace

std::vector<std::string> nameVisibleColours(const kb::Mesh& mesh, const ColourVocabulary& vocabulary,
                                            const ColourNamingOptions& options) {
  if (mesh.materials.empty() || mesh.triangleCount() == 0) return {};
  kb::Result<kb::RayCaster> caster = kb::RayCaster::build(mesh);
  if (!caster) return nameColours(mesh, vocabulary, options);
  const kb::Box3 box = mesh.bounds();
  const kb::Vec3 centre = box.centre();
  const double radius = std::max(1e-3, 0.5 * kb::length(box.size()));
  const size_t vertex_count = mesh.vertexCount();
  const bool have_uvs = mesh.uvs.size() == 2 * vertex_count;

  std::vector<std::optional<kb::DecodedTexture>> textures(mesh.materials.size());
  for (size_t m = 0; m < mesh.materials.size(); ++m) {
    if (have_uvs && !mesh.materials[m].texture_bytes.empty()) textures[m] = kb::decodeTexture(mesh.materials[m].texture_bytes);
  }
  // The colour of triangle t at point p (mesh frame).
  auto colourAt = [&](uint32_t t, kb::Vec3 p) -> std::array<float, 3> {
    const uint32_t m = t < mesh.triangle_material.size() ? mesh.triangle_material[t] : 0;
    const kb::Material& material = mesh.materials[m];
    std::array<float, 3> colour = material.base_colour;
    if (textures[m]) {
      const uint32_t i0 = mesh.indices[3 * t], i1 = mesh.indices[3 * t + 1], i2 = mesh.indices[3 * t + 2];
      const kb::Vec3 a = mesh.vertex(i0), e1 = mesh.vertex(i1) - a, e2 = mesh.vertex(i2) - a, q = p - a;
      const double d00 = kb::dot(e1, e1), d01 = kb::dot(e1, e2), d11 = kb::dot(e2, e2);
      const double d20 = kb::dot(q, e1), d21 = kb::dot(q, e2), det = d00 * d11 - d01 * d01;
      double b1 = 1.0 / 3, b2 = 1.0 / 3;
      if (std::abs(det) > 1e-18) {
        b1 = std::clamp((d11 * d20 - d01 * d21) / det, 0.0, 1.0);
        b2 = std::clamp((d00 * d21 - d01 * d20) / det, 0.0, 1.0 - b1);
      }
      const double b0 = 1 - b1 - b2;
      const std::array<float, 4> texel =
          textures[m]->at(b0 * mesh.uvs[2 * i0] + b1 * mesh.uvs[2 * i1] + b2 * mesh.uvs[2 * i2],
                          b0 * mesh.uvs[2 * i0 + 1] + b1 * mesh.uvs[2 * i1 + 1] + b2 * mesh.uvs[2 * i2 + 1]);
      const bool neutral = neutralBase(material);
      for (int c = 0; c < 3; ++c) colour[c] = neutral ? texel[c] : colour[c] * texel[c];
    } else if (material.has_texture_mean) {
      for (int c = 0; c < 3; ++c) colour[c] = neutralBase(material) ? material.texture_mean[c] : colour[c] * material.texture_mean[c];
    }
    return colour;
  };

  // Views: eight around at 30 degrees up, one from above.
  std::vector<kb::Vec3> views;
  for (int k = 0; k < 8; ++k) {
    const double azimuth = 2 * kPi * k / 8, elevation = kPi / 6;
    views.push_back({std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)});
  }
  views.push_back({0, 0, 1});

  std::vector<std::pair<std::string, double>> word_count;
  std::unordered_map<int, size_t> word_of_cell;
  double total = 0;
  std::vector<kb::RayHit> hits;
  for (const kb::Vec3& view : views) {
    const kb::Vec3 towards = view * -1.0;  // rays travel from the viewer to the model
    kb::Vec3 right = normalised(kb::cross(towards, {0, 0, 1}));
    if (kb::length(right) < 1e-6) right = {1, 0, 0};
    const kb::Vec3 up = kb::cross(right, towards);
    for (int i = 0; i < kRaysPerSide; ++i) {
      for (int j = 0; j < kRaysPerSide; ++j) {
        const double x = (2 * (i + 0.5) / kRaysPerSide - 1) * radius, y = (2 * (j + 0.5) / kRaysPerSide - 1) * radius;
        const kb::Vec3 origin = centre + view * (2 * radius) + right * x + up * y;
        caster->allHits(origin, towards, 4 * radius, hits);
        const kb::RayHit* seen = nullptr;
        for (const kb::RayHit& h : hits) {
          const uint32_t m = h.triangle < mesh.triangle_material.size() ? mesh.triangle_material[h.triangle] : 0;
          if (m >= mesh.materials.size()) continue;
          if (seen == nullptr) seen = &h;  // glass counts when there is nothing behind it
          if (mesh.materials[m].opacity >= options.min_opacity) {
            seen = &h;
            break;
          }
        }
        if (seen == nullptr) continue;
        const std::array<float, 3> colour = colourAt(seen->triangle, origin + towards * seen->distance_m);
        const auto cell = [](float v) { return std::clamp(static_cast<int>(v * 31.99f), 0, 31); };
        const int key = cell(colour[0]) << 10 | cell(colour[1]) << 5 | cell(colour[2]);
        auto found = word_of_cell.find(key);
        if (found == word_of_cell.end()) {
          const std::string word = vocabulary.nearest(colour);
          auto it = std::find_if(word_count.begin(), word_count.end(), [&](const auto& e) { return e.first == word; });
          const size_t index = static_cast<size_t>(it - word_count.begin());
          if (it == word_count.end()) word_count.emplace_back(word, 0.0);
          found = word_of_cell.emplace(key, index).first;
        }
        word_count[found->second].second += 1;
        total += 1;
      }
    }
  }
  if (total <= 0) return nameColours(mesh, vocabulary, options);
  std::stable_sort(word_count.begin(), word_count.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  std::vector<std::string> words;
  for (size_t k = 0; k < word_count.size() && words.size() < options.max_words; ++k) {
    if (k > 0 && word_count[k].second / total < options.min_share) break;
    words.push_back(word_count[k].first);
  }
  return words;
}

}  // namespace kbuild
