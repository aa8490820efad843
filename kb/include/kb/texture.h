// Encoded texture images (PNG, JPEG...) of mesh materials: their mean colour, for naming a
// textured material's colour and for flat shading, and a small decoded copy for sampling.
//
// Decoding goes through stb_image (PNG, JPEG, BMP, GIF, TGA...) in texture_stb.cpp, the only
// file that includes it. Only the decode touches every pixel; the mean reads a grid of at most
// about 128 x 128 samples, weighted by alpha so the transparent background of a leaf or a
// decal does not tint the result.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace kb {

/// Mean RGB of the image in `encoded`, each channel in [0, 1] (plain 8-bit values / 255, no
/// gamma conversion). nullopt when the bytes are not an image stb_image can decode.
std::optional<std::array<float, 3>> meanTextureColour(const std::vector<unsigned char>& encoded);

/// A decoded texture, box-filtered down to at most a given side, RGBA.
struct DecodedTexture {
  static constexpr int kDefaultMaxSide = 256;
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;
  /// The texel at texture coordinates (u, v), wrapped (REPEAT), in the glTF convention the
  /// loaders store (v = 0 is the image's top row); RGBA in [0, 1].
  std::array<float, 4> at(double u, double v) const;
};

/// The image in `encoded`, at most `max_side` pixels a side (larger images are box-filtered
/// down by a whole factor), or nullopt when stb_image cannot decode it. Precondition: max_side > 0.
std::optional<DecodedTexture> decodeTexture(const std::vector<unsigned char>& encoded,
                                            int max_side = DecodedTexture::kDefaultMaxSide);

/// "image/png" or "image/jpeg" from the leading bytes, else "" (glTF allows only these two).
std::string textureMimeType(const std::vector<unsigned char>& encoded);

}  // namespace kb
