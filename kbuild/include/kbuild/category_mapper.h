// Giving every imported model a category of the project taxonomy, and saying how it was found.
//
// Catalog names are short English noun phrases ("Desk lamp", "Bowl with salad", "Sofa 3
// seats") whose head noun is usually the last word; tags and the catalog's own category add
// hints. The mapper tries, in order: the exact-name override table (data/model_names.tsv),
// the curated taxonomy on the name, then on the tags, then WordNet hypernyms of the head noun
// (adding the noun as a new category under the first curated ancestor), then the catalog
// category; failing all, "object". The answer says which rule fired, so the importer can
// report every name the curated data does not know.
#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "kb/result.h"
#include "kb/taxonomy.h"
#include "kb/wordnet.h"

namespace kbuild {

using kb::WordNet;
using kb::WordNetSynset;

struct CategoryMatch {
  std::string category;  ///< A category of the taxonomy (after the call), "object" if unknown.
  enum class How {
    Override,         ///< The name is in the override table.
    Curated,          ///< A phrase of the name, or a specific tag, names a curated category.
    WordNet,          ///< Through WordNet hypernyms; the category may have been added.
    CatalogFallback,  ///< Only a group-level tag or the catalog's category said anything.
    Unknown           ///< Nothing matched; category is the root.
  } how = How::Unknown;
  /// For a person: which word or rule matched ("name 'desk lamp'", "WordNet: xylophone is a
  /// percussion instrument ..."), or why nothing did. Never empty.
  std::string note;
};

/// "override", "curated", "wordnet", "catalog", "unknown".
const char* howName(CategoryMatch::How how);

class CategoryMapper {
 public:
  /// `taxonomy` must outlive the mapper; map() adds WordNet-derived categories to it (origin
  /// "wordnet"). Override keys are model names as loadNameOverrides() returns them (lower
  /// case); values are category names or synonyms. `wordnet` may be null: then plurals are
  /// reduced by spelling rules and the WordNet step is skipped.
  CategoryMapper(kb::Taxonomy& taxonomy,
                 std::unordered_map<std::string, std::string> name_overrides,
                 const WordNet* wordnet);

  /// The category for one catalog model. Rules, first match wins:
  /// 1. override: the whole name, case-insensitive, is in the override table;
  /// 2. curated: the name normalised (lower case; digits and punctuation removed; text after
  ///    ",", " with " or " and " dropped; the last word of a phrase may be a plural) contains a
  ///    phrase naming a category or synonym: the longest phrase wins, ties to the rightmost
  ///    (the English head noun). A tag or catalog-category word that, put before the phrase,
  ///    names a more specific category refines it ("Table" + tag "Dining" -> dining table);
  /// 3. curated: the first tag that names a category without curated subcategories;
  /// 4. WordNet: the hypernym chain of the rightmost noun phrase WordNet knows, up to the
  ///    first synset that is a category's WordNet sense or has a word naming a category (of
  ///    the same lexicographer file as that category's sense, when the table gives one); the
  ///    noun is added as a category under it (a hit on the noun's own synset maps to that
  ///    category directly);
  /// 5. catalog fallback: a tag naming a group category ("Toy"), else the catalog category
  ///    ("Lights" -> lamp, "Vehicles" -> vehicle, "Exterior" -> exterior, ...);
  /// 6. WordNet again, when its chain reached only the root: the noun is added under "object";
  /// 7. unknown: "object".
  /// Rules 2-4 look only at curated categories (origin other than "wordnet"): a name reaches
  /// a category added from WordNet only through WordNet, so results do not depend on the
  /// order in which names are mapped.
  /// Calls are serialised, so threads may share a mapper; but since a call may add to the
  /// taxonomy, nothing else may read the taxonomy while calls are running. Deterministic for
  /// a given taxonomy, override table and WordNet.
  CategoryMatch map(const std::string& model_name, const std::vector<std::string>& tags,
                    const std::string& catalog_category);

 private:
  struct PhraseMatch {
    std::string category;
    std::string phrase;  // the normalised words that matched
    size_t begin = 0, end = 0;
  };
  void refreshIndex();
  std::optional<std::string> lookupPhrase(const std::vector<std::string>& words, size_t begin,
                                          size_t end) const;
  std::optional<PhraseMatch> findPhrase(const std::vector<std::string>& words) const;
  std::optional<std::string> refine(const PhraseMatch& match, const std::vector<std::string>& tags,
                                    const std::string& catalog_category, std::string& how) const;
  bool hasCuratedChildren(const std::string& category) const;
  std::vector<std::string> singulars(const std::string& word) const;

  kb::Taxonomy& taxonomy_;
  std::unordered_map<std::string, std::string> overrides_;
  const WordNet* wordnet_;
  std::unordered_map<std::string, std::string> phrase_index_;      // normalised phrase -> category
  std::unordered_map<std::string, std::string> sense_index_;       // WordNet synset -> category
  std::unordered_map<std::string, std::string> category_lexfile_;  // category -> "noun.artifact"
  size_t indexed_size_ = 0;
  std::unique_ptr<std::mutex> mutex_;
};

/// Reads data/model_names.tsv: `model name<TAB>category` per line, '#' comments. Keys are
/// returned lower-cased with inner whitespace collapsed. Errors name file:line (wrong column
/// count, empty field, the same name twice).
kb::Result<std::unordered_map<std::string, std::string>> loadNameOverrides(
    const std::string& tsv_path);

/// Checks that every override names a category of `taxonomy`; the error lists the ones that
/// do not.
kb::Status checkNameOverrides(const std::unordered_map<std::string, std::string>& overrides,
                              const kb::Taxonomy& taxonomy);

/// True for models the importer leaves out unless asked to keep them: people and animals
/// (catalog category "Characters", or under "person" or "animal"), vehicles ("Vehicles", or under
/// "vehicle") and exterior pieces ("Exterior", or under "exterior": trees, fences, street
/// lamps, pools...). Plants (under "plant") are kept whatever their catalog category.
bool isExcludedByDefault(const CategoryMatch& match, const std::string& catalog_category,
                         const kb::Taxonomy& taxonomy);

}  // namespace kbuild
