// meanTextureColour over stb_image (the Debian libstb library holds the implementation), and
// the PNG/JPEG signature check the loaders use to label embedded textures.
#include "kbuild/texture_colour.h"

#include <stb/stb_image.h>

#include <algorithm>
#include <climits>

namespace kbuild {

namespace {
constexpr int kMaxSamplesPerSide = 128;
}

std::optional<std::array<float, 3>> meanTextureColour(const std::vector<unsigned char>& encoded) {
  if (encoded.empty() || encoded.size() > static_cast<size_t>(INT_MAX)) return std::nullopt;
  int width = 0, height = 0, channels = 0;
  unsigned char* pixels = stbi_load_from_memory(encoded.data(), static_cast<int>(encoded.size()),
                                                &width, &height, &channels, 4);
  if (pixels == nullptr) return std::nullopt;
  if (width <= 0 || height <= 0) {
    stbi_image_free(pixels);
    return std::nullopt;
  }

  // Sample a grid; weight by alpha, falling back to plain weights if all is transparent.
  const int step_x = std::max(1, width / kMaxSamplesPerSide);
  const int step_y = std::max(1, height / kMaxSamplesPerSide);
  double sum[3] = {0, 0, 0}, weight = 0;
  double plain[3] = {0, 0, 0};
  size_t plain_count = 0;
  for (int y = step_y / 2; y < height; y += step_y) {
    const unsigned char* row = pixels + static_cast<size_t>(y) * static_cast<size_t>(width) * 4;
    for (int x = step_x / 2; x < width; x += step_x) {
      const unsigned char* p = row + static_cast<size_t>(x) * 4;
      const double a = p[3] / 255.0;
      for (int c = 0; c < 3; ++c) {
        sum[c] += a * p[c];
        plain[c] += p[c];
      }
      weight += a;
      ++plain_count;
    }
  }
  stbi_image_free(pixels);
  std::array<float, 3> mean{};
  for (int c = 0; c < 3; ++c) {
    const double value = weight > 1e-6 ? sum[c] / weight : plain[c] / double(plain_count);
    mean[c] = static_cast<float>(std::clamp(value / 255.0, 0.0, 1.0));
  }
  return mean;
}

std::string textureMimeType(const std::vector<unsigned char>& encoded) {
  static constexpr unsigned char kPng[] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  if (encoded.size() >= 8 && std::equal(kPng, kPng + 8, encoded.begin())) return "image/png";
  if (encoded.size() >= 3 && encoded[0] == 0xFF && encoded[1] == 0xD8 && encoded[2] == 0xFF) {
    return "image/jpeg";
  }
  return "";
}

}  // namespace kbuild
