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
#include "kbuild/mesh.h"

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
/// colour of its material, read as sRGB: base_colour times, for a textured material with
/// UVs, the mean of the texels its triangles' UVs cover (weighted by the triangles' area, so
/// the unused parts of a texture atlas do not count), else times texture_mean.
/// Words with at least options.min_share of the total area are returned, largest first, at most
/// options.max_words; when no word reaches the share, the largest one alone. Nearly transparent
/// materials (opacity < options.min_opacity) are skipped unless they are all there is.
/// Triangles without a triangle_material entry use material 0; triangles whose material index
/// is out of range are skipped; a mesh without materials or without area gives no words.
std::vector<std::string> nameColours(const Mesh& mesh, const ColourVocabulary& vocabulary,
                                     const ColourNamingOptions& options = {});

}  // namespace kbuild
