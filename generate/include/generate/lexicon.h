// The words the parser knows: object categories, attribute words, spatial phrases, scene
// types, command verbs and quantity words, behind one interface.
//
// The parser never reads a file or calls WordNet itself; it asks a Lexicon. The standard one
// (makeStandardLexicon) takes categories and synonyms from any kb::Taxonomy, lemmas and
// hypernyms from WordNet (kb::WordNet) when it is available, and the curated word lists of
// data/lexicon/ plus data/colours.tsv and data/materials.tsv. Tests may implement the
// interface with a handful of words. All words are lower case; phrases are words joined by
// single spaces.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "generate/operation.h"
#include "generate/scene_template.h"
#include "kb/result.h"
#include "kb/taxonomy.h"

namespace generate {

/// What a fixed phrase of the curated lists means. One phrase may have several entries
/// ("glass" is a material and, via the taxonomy, an object; the parser chooses by position).
enum class PhraseKind {
  Colour,      ///< value: canonical colour ("grey" -> "gray")
  Material,    ///< value: canonical material ("wooden" -> "wood")
  Size,        ///< value: "big" or "small"
  Modifier,    ///< value: the modifier ("round")
  Spatial,     ///< relation + flags: a spatial phrase ("in front of")
  SceneType,   ///< value: scene type ("living room")
  Verb,        ///< a command verb: operation + flags
  Quantity,    ///< count: a quantity word ("a few" -> >= 2)
  Direction,   ///< value: move direction ("to the left" -> "left")
  Comparative, ///< factor: "bigger" 1.5, "smaller" 1/1.5
  Pose,        ///< a verb of being somewhere ("stands", "hangs", "is placed")
  Part,        ///< a part noun ("shelf", "top", "side") in "the X of the Y"
  Filler,      ///< words with no meaning for a scene ("please", "also", "really")
  Ordinal,     ///< value: "second" -> "2"
};

/// Flags of spatial phrases and verbs, as written in the lexicon files.
struct PhraseEntry {
  PhraseKind kind = PhraseKind::Filler;
  std::string value;
  std::optional<Relation> relation;        ///< Spatial: the relation (none for "between"...)
  bool needs_object = true;                ///< Spatial: takes an object ("next to X")
  std::string special;                     ///< Spatial/verb: "between", "each_side", "top",
                                           ///< "corner", "center", "from", "to", "make",
                                           ///< "insert_or_move", "face", "wall"...
  std::optional<OperationKind> operation;  ///< Verb
  Count count;                             ///< Quantity
  double factor = 1.0;                     ///< Comparative / verb scale factor
};

/// A phrase matched at a position of a word sequence.
struct PhraseMatch {
  int length = 0;  ///< Number of words matched.
  std::vector<PhraseEntry> entries;
};

/// A category found for a noun phrase.
struct CategoryMatch {
  std::string category;
  int length = 0;       ///< Words consumed.
  bool plural = false;  ///< The last word was a plural form.
  bool via_hypernym = false;  ///< Found through WordNet's hypernyms, not the taxonomy's names.
};

class Lexicon {
 public:
  virtual ~Lexicon() = default;

  /// The longest fixed phrase (curated lists) starting at words[begin], or nullopt.
  virtual std::optional<PhraseMatch> phraseAt(const std::vector<std::string>& words, int begin) const = 0;

  /// The category of the phrase words[begin, end) read as a noun phrase head: exact names and
  /// synonyms of the taxonomy, then with the last word lemmatised ("coffee tables"). nullopt
  /// when none. Does not consult hypernyms.
  virtual std::optional<CategoryMatch> category(const std::vector<std::string>& words, int begin, int end) const = 0;

  /// For a single noun the taxonomy lacks: the first category up its WordNet hypernym chain
  /// ("ottoman" -> "footstool"...), never the root. nullopt when none or without WordNet.
  virtual std::optional<CategoryMatch> categoryByHypernym(const std::string& word) const = 0;

  /// True when the word is a noun (WordNet, else the taxonomy's words).
  virtual bool isNoun(const std::string& word) const = 0;
  /// True when a word appears anywhere in a category name or synonym ("coffee").
  virtual bool isCategoryWord(const std::string& word) const = 0;
  /// The taxonomy's isA.
  virtual bool isA(const std::string& category, const std::string& ancestor) const = 0;

  /// Up to `max` nouns and adjectives of the lexicon (categories, synonyms, scene words,
  /// colour, material, size and modifier words) closest to a misspelt word by edit distance
  /// (at most 1 for words of up to 4 letters, 2 for longer), nearest first, then the most
  /// frequent in English first (WordNet's sense-tagged counts).
  virtual std::vector<std::string> suggestions(const std::string& word, int max = 3) const = 0;

  /// The correction of a misspelt word: the one single-word noun or adjective of the lexicon
  /// nearest to it, when exactly one is nearest within the bound of suggestions() ("tabel" ->
  /// "table"); nullopt otherwise. The caller decides which words may be misspelt.
  virtual std::optional<std::string> correction(const std::string& word) const = 0;
};

/// Where the standard lexicon reads its curated lists: lexicon_dir holds spatial_phrases.tsv,
/// command_verbs.tsv, scene_types.tsv, attribute_words.tsv, quantity_words.tsv,
/// other_words.tsv; colours.tsv and materials.tsv are read from data_dir.
struct LexiconPaths {
  std::string data_dir;     ///< e.g. kb::dataDir()
  std::string lexicon_dir;  ///< e.g. data_dir + "/lexicon"
};

/// The lexicon over a taxonomy (copied) and the curated files. `use_wordnet` asks WordNet
/// for lemmas and hypernyms; when WordNet's data is missing the lexicon falls back to simple
/// English plural rules and no hypernyms. Errors: a missing or malformed file, named with
/// its line.
kb::Result<std::unique_ptr<Lexicon>> makeStandardLexicon(const kb::Taxonomy& taxonomy, const LexiconPaths& paths,
                                                         bool use_wordnet = true);

/// The default paths: kb::dataDir() and kb::dataDir() + "/lexicon".
LexiconPaths defaultLexiconPaths();

}  // namespace generate
