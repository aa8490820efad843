// Colour words for a model: a fixed vocabulary (red, orange, yellow, green, blue, purple,
// pink, brown, beige, black, white, gray) and the area-weighted colours of a mesh named with
// it, most area first.
//
// Colours are compared in CIELAB (sRGB, D65) with the CIEDE2000 difference, which separates
// navy from purple and wood tones from orange better than plain Lab distance. The vocabulary
// is a list of reference points, several per word (dark red, light gray...): a colour takes
// the word of its nearest reference point. The list lives in data/colours.tsv; builtin() is
// the same list compiled in, for tests and for running without the data folder.
#pragma once

#include <array>
#include <string>
#include <string_view>
#include <vector>

#include "kb/result.h"
#include "kb/mesh.h"

namespace kbuild {

class ColourVocabulary {
 public:
  /// Reads a vocabulary file: one reference point per line, word<TAB>r<TAB>g<TAB>b with r, g,
  /// b integers in 0..255 (sRGB); blank lines and lines starting with '#' are skipped; a word
  /// may appear on several lines. Errors: unreadable file; "path:line: ..." for a malformed
  /// line; a file without any reference point.
  static kb::Result<ColourVocabulary> load(const std::string& tsv_path);
  /// As load(), from text already in memory; source_name prefixes error locations.
  static kb::Result<ColourVocabulary> parse(std::string_view text, const std::string& source_name);
  /// The project's vocabulary, identical to data/colours.tsv.
  static ColourVocabulary builtin();

  /// The word of the reference point nearest to rgb (sRGB-encoded, each in [0, 1]; values
  /// outside are clamped), by CIEDE2000.
  std::string nearest(std::array<float, 3> rgb) const;
  /// Distinct words, in the order they first appear.
  std::vector<std::string> words() const;
  size_t referenceCount() const { return references_.size(); }

 private:
  struct Reference {
    std::string word;
    std::array<double, 3> lab;
  };
  ColourVocabulary() = default;
  std::vector<Reference> references_;
};

struct ColourNamingOptions {
  /// A word is reported when its share of the weighted area is at least this. [Range: 0..1]
  double min_share = 0.2;
  /// At most this many words.
  size_t max_words = 3;
  /// Materials less opaque than this (glass) are left out, unless nothing else has area.
  float min_opacity = 0.3f;
};

/// The colour words of mesh, most area first. Each triangle counts with its area and the
/// colour of its material, read as sRGB: for a textured material with UVs, the texels its UVs
/// cover, each sample named on its own and given its share of the triangle's area (so the
/// unused parts of a texture atlas do not count, and an atlas of an orange top and grey
/// drawers names both); else base_colour times texture_mean. A neutral grey base of 0.5 or
/// more beside a texture (what exporters write) counts as white.
/// Words with at least options.min_share of the total area are returned, largest first, at most
/// options.max_words; when no word reaches the share, the largest one alone. Nearly transparent
/// materials (opacity < options.min_opacity) are skipped unless they are all there is.
/// Triangles without a triangle_material entry use material 0; triangles whose material index
/// is out of range are skipped; a mesh without materials or without area gives no words.
std::vector<std::string> nameColours(const kb::Mesh& mesh, const ColourVocabulary& vocabulary,
                                     const ColourNamingOptions& options = {});

/// The colour words of mesh as someone walking around it sees them: orthographic views from
/// eight directions 30 degrees above the horizon and one from above (48 x 48 rays each over
/// the model's bounding sphere), each ray's first opaque hit named by its material's colour
/// at the hit (the texel at its UV for textured materials, as in nameColours), each ray
/// counting equally. Hidden faces (the underside of a table top, inner walls) do not count,
/// so an orange desk top over black legs is orange. Falls back to nameColours when no ray
/// hits (or the mesh cannot be ray cast). Same options and result as nameColours.
std::vector<std::string> nameVisibleColours(const kb::Mesh& mesh, const ColourVocabulary& vocabulary,
                                            const ColourNamingOptions& options = {});

}  // namespace kbuild
