// The mean colour of an encoded texture image, for naming a textured material's colour.
//
// Decoding goes through stb_image (PNG, JPEG, BMP, GIF, TGA...). Only the decode touches every
// pixel; the mean reads a grid of at most about 128 x 128 samples, weighted by alpha so the
// transparent background of a leaf or a decal does not tint the result.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace kbuild {

/// Mean RGB of the image in `encoded`, each channel in [0, 1] (plain 8-bit values / 255, no
/// gamma conversion). nullopt when the bytes are not an image stb_image can decode.
std::optional<std::array<float, 3>> meanTextureColour(const std::vector<unsigned char>& encoded);

/// A decoded texture, at most kMaxSide pixels a side (larger images are sampled down), RGBA.
struct DecodedTexture {
  static constexpr int kMaxSide = 256;
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  /// The texel at texture coordinates (u, v), wrapped (REPEAT), in the glTF convention the
  /// loaders store (v = 0 is the image's top row); RGBA in [0, 1].
  std::array<float, 4> at(double u, double v) const;
};

/// The image in `encoded`, or nullopt when stb_image cannot decode it.
std::optional<DecodedTexture> decodeTexture(const std::vector<unsigned char>& encoded);

/// "image/png" or "image/jpeg" from the leading bytes, else "" (glTF allows only these two).
std::string textureMimeType(const std::vector<unsigned char>& encoded);

}  // namespace kbuild
