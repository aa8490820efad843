// The texture functions over stb_image (the Debian libstb library holds the implementation),
// the only file that includes it, and the PNG/JPEG signature check the loaders use to label
// embedded textures; decodeTextures() of mesh.h too.
#include "kb/texture.h"

#include <stb/stb_image.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <memory>

#include "kb/mesh.h"

namespace kb {

namespace {
constexpr int kMaxSamplesPerSide = 128;

/// Decodes `encoded` as 8-bit RGBA into `image` (freed by stb); false when stb_image cannot.
bool decodeRgba(const std::vector<unsigned char>& encoded,
                std::unique_ptr<unsigned char, void (*)(void*)>& image, int& width, int& height) {
  if (encoded.empty() || encoded.size() > static_cast<size_t>(INT_MAX)) return false;
  int channels = 0;
  image.reset(stbi_load_from_memory(encoded.data(), static_cast<int>(encoded.size()), &width,
                                    &height, &channels, 4));
  return image != nullptr && width > 0 && height > 0;
}
}

std::optional<std::array<float, 3>> meanTextureColour(const std::vector<unsigned char>& encoded) {
  std::unique_ptr<unsigned char, void (*)(void*)> image(nullptr, stbi_image_free);
  int width = 0, height = 0;
  if (!decodeRgba(encoded, image, width, height)) return std::nullopt;
  const unsigned char* pixels = image.get();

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
  std::array<float, 3> mean{};
  for (int c = 0; c < 3; ++c) {
    const double value = weight > 1e-6 ? sum[c] / weight : plain[c] / double(plain_count);
    mean[c] = static_cast<float>(std::clamp(value / 255.0, 0.0, 1.0));
  }
  return mean;
}

std::optional<DecodedTexture> decodeTexture(const std::vector<unsigned char>& encoded,
                                            int max_side) {
  std::unique_ptr<unsigned char, void (*)(void*)> image(nullptr, stbi_image_free);
  int width = 0, height = 0;
  if (!decodeRgba(encoded, image, width, height)) return std::nullopt;
  const unsigned char* pixels = image.get();
  // Box-filter down to at most kMaxSide a side.
  const int step = std::max(1, (std::max(width, height) + max_side - 1) / max_side);
  DecodedTexture t;
  t.width = std::max(1, width / step);
  t.height = std::max(1, height / step);
  t.rgba.resize(static_cast<size_t>(t.width) * t.height * 4);
  for (int y = 0; y < t.height; ++y) {
    for (int x = 0; x < t.width; ++x) {
      unsigned sum[4] = {0, 0, 0, 0}, n = 0;
      for (int dy = 0; dy < step && y * step + dy < height; ++dy) {
        for (int dx = 0; dx < step && x * step + dx < width; ++dx) {
          const unsigned char* p = pixels + (static_cast<size_t>(y * step + dy) * width + (x * step + dx)) * 4;
          for (int c = 0; c < 4; ++c) sum[c] += p[c];
          ++n;
        }
      }
      for (int c = 0; c < 4; ++c) t.rgba[(static_cast<size_t>(y) * t.width + x) * 4 + c] = static_cast<unsigned char>(sum[c] / std::max(1u, n));
    }
  }
  return t;
}

std::array<float, 4> DecodedTexture::at(double u, double v) const {
  if (width <= 0 || height <= 0 || !std::isfinite(u) || !std::isfinite(v)) return {1, 1, 1, 1};
  u -= std::floor(u);
  v -= std::floor(v);
  const int x = std::clamp(static_cast<int>(u * width), 0, width - 1);
  const int y = std::clamp(static_cast<int>(v * height), 0, height - 1);  // v = 0: the top row
  const unsigned char* p = rgba.data() + (static_cast<size_t>(y) * width + x) * 4;
  return {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f, p[3] / 255.0f};
}

void decodeTextures(Mesh& mesh, int max_side) {
  for (Material& m : mesh.materials) {
    m.decoded.reset();
    if (m.texture_bytes.empty()) continue;
    if (std::optional<DecodedTexture> t = decodeTexture(m.texture_bytes, max_side)) {
      m.decoded = std::make_shared<const DecodedTexture>(std::move(*t));
    }
  }
}

std::string textureMimeType(const std::vector<unsigned char>& encoded) {
  static constexpr unsigned char kPng[] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
  if (encoded.size() >= 8 && std::equal(kPng, kPng + 8, encoded.begin())) return "image/png";
  if (encoded.size() >= 3 && encoded[0] == 0xFF && encoded[1] == 0xD8 && encoded[2] == 0xFF) {
    return "image/jpeg";
  }
  return "";
}

}  // namespace kb
