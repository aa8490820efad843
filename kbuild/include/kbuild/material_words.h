// Material words for a model (wood, metal, glass...), read off its name, tags and the names
// of its mesh materials.
//
// The vocabulary is a curated table (data/materials.tsv) from keywords ("oak", "chrome") to a
// few canonical words the scene generator understands ("a wooden table" asks for "wood").
// Matching is by whole words, so "Glass table" gives glass but "Sunglasses" gives nothing.
#pragma once

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "kb/result.h"
#include "kb/mesh.h"

namespace kbuild {

class MaterialVocabulary {
 public:
  /// Reads data/materials.tsv (see parse).
  static kb::Result<MaterialVocabulary> load(const std::string& tsv_path);
  /// Parses `canonical<TAB>keyword, keyword, ...` lines; '#' starts a comment line. Keywords
  /// are single words, lower-cased. Errors name "source:line": a wrong column count, an empty
  /// or multi-word canonical word or keyword, a keyword listed under two materials.
  static kb::Result<MaterialVocabulary> parse(const std::string& text,
                                              const std::string& source_name);

  /// The canonical material a single word denotes ("Oak" -> "wood"; plurals in -s or -es
  /// count too), or nullopt.
  std::optional<std::string> canonical(const std::string& word) const;
  /// The canonical materials in file order.
  const std::vector<std::string>& materials() const { return materials_; }

 private:
  std::unordered_map<std::string, std::string> keywords_;  // keyword -> canonical
  std::vector<std::string> materials_;
};

/// The words of a name or material name: runs of letters, lower-cased, also split where a
/// lower-case letter meets an upper-case one ("DarkWood_01" -> {"dark", "wood"}).
std::vector<std::string> splitMaterialName(const std::string& text);

/// The canonical materials mentioned by the model's name, then its tags, then its material
/// names (MTL "newmtl" or glTF names such as "Wood_Oak_1", "metal_chrome"), each once, in
/// order of first appearance.
std::vector<std::string> materialWords(const MaterialVocabulary& vocabulary,
                                       const std::string& name,
                                       const std::vector<std::string>& tags,
                                       const std::vector<std::string>& material_names);

/// The materials a model shows, from evidence cross-checked against the mesh:
///   - words of the name and tags, unless `living` (a plant or food: "Copper beech" is no
///     metal, "Bamboo" no wood);
///   - words of the mesh's material names, each counting with the area of the triangles of
///     its materials, kept when they cover at least 3% of the area, most area first;
///   - "glass" only when some material of the mesh is see-through (opacity < 0.9) over at
///     least 1% of the area: a bookcase whose MTL names a "glass" shelf that is opaque is not
///     of glass.
/// Each word once; name and tag words first.
std::vector<std::string> materialWords(const MaterialVocabulary& vocabulary, const std::string& name,
                                       const std::vector<std::string>& tags, const kb::Mesh& mesh, bool living);

}  // namespace kbuild
