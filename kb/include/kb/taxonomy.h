// The project's category taxonomy: a tree of category names with synonyms, used by every
// query that backs off to a parent category and by every match of a word to a category.
//
// Built by kbuild from the curated table in data/ (plus WordNet hypernyms) and stored in the
// KB's categories table; readers rebuild it from there. Names are lower-case English noun
// phrases with spaces ("coffee table"); the root is "object". Lookups are by exact name or
// synonym after lower-casing; nothing here knows about plurals or spelling (that is the
// lexicon's job).
#pragma once

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "kb/result.h"

namespace kb {

struct CategoryInfo {
  std::string name;
  std::string parent;                 ///< Empty only for the root.
  std::vector<std::string> synonyms;  ///< Other names for the same category ("couch").
  std::string wordnet;                ///< WordNet sense key or lemma.n.N where known, or empty.
  std::string origin;                 ///< "curated" or "wordnet".
};

class Taxonomy {
 public:
  static constexpr const char* kRoot = "object";

  /// Adds or replaces a category. Fails when the parent is unknown (add parents first), when
  /// the name is empty, or when adding it would make a cycle.
  Status add(CategoryInfo info);

  bool contains(const std::string& name) const;
  /// The category a name or synonym denotes, or nullopt.
  std::optional<std::string> resolve(const std::string& name_or_synonym) const;
  const CategoryInfo* find(const std::string& name) const;

  /// The parent of a category, or nullopt for the root and unknown names.
  std::optional<std::string> parent(const std::string& name) const;
  /// The category itself, then its parent, ..., up to the root.
  std::vector<std::string> lineage(const std::string& name) const;
  /// True when `name` is `ancestor` or lies below it.
  bool isA(const std::string& name, const std::string& ancestor) const;
  /// The direct children of a category, sorted by name.
  std::vector<std::string> children(const std::string& name) const;

  /// Every category, parents before children, siblings by name (a stable order for writing).
  std::vector<const CategoryInfo*> topologicalOrder() const;
  size_t size() const { return categories_.size(); }

 private:
  /// The category a name or synonym denotes, or null.
  const CategoryInfo* lookup(const std::string& name_or_synonym) const;

  std::unordered_map<std::string, CategoryInfo> categories_;
  std::unordered_map<std::string, std::string> synonyms_;  // synonym -> category
};

}  // namespace kb
