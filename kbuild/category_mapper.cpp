// Category mapping for catalog models: normalised name phrases looked up in a phrase index of
// the taxonomy, with WordNet for what the curated table does not know.
//
// The mapper keeps its own index from normalised phrase (the same normalisation as names:
// lower case, no punctuation or digits) to category, built from the names and synonyms of the
// curated categories and rebuilt whenever the taxonomy's size changes, so that "double-hung
// window" in the table matches "Double-hung window" in a catalog. Categories added from
// WordNet stay out of the index: a later name reaches them through WordNet again, so that both
// the category and the report of a name do not depend on the order of the models ("Key chain"
// is keys whether or not a "chain" was added before).
#include "kbuild/category_mapper.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <sstream>

#include "kb/wordnet.h"

namespace kbuild {

namespace {

std::string toLower(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string trim(const std::string& text) {
  size_t begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return {};
  size_t end = text.find_last_not_of(" \t\r\n");
  return text.substr(begin, end - begin + 1);
}

std::string join(const std::vector<std::string>& words, size_t begin, size_t end) {
  std::string out;
  for (size_t i = begin; i < end; ++i) {
    if (i > begin) out += ' ';
    out += words[i];
  }
  return out;
}

std::string join(const std::vector<std::string>& words) { return join(words, 0, words.size()); }

// Words of a phrase: lower case, apostrophes dropped ("captain's" -> "captains"), other ASCII
// punctuation and digits as separators. Bytes of UTF-8 letters are kept in their word.
std::vector<std::string> phraseWords(const std::string& text) {
  std::vector<std::string> out;
  std::string word;
  auto flush = [&] {
    if (!word.empty()) out.push_back(std::move(word));
    word.clear();
  };
  for (size_t i = 0; i < text.size(); ++i) {
    unsigned char c = static_cast<unsigned char>(text[i]);
    if (c == '\'') continue;
    if (c == 0xE2 && i + 2 < text.size() && static_cast<unsigned char>(text[i + 1]) == 0x80 &&
        static_cast<unsigned char>(text[i + 2]) == 0x99) {  // U+2019, the typographic apostrophe
      i += 2;
      continue;
    }
    if (c >= 0x80 || std::isalpha(c)) {
      word += static_cast<char>(std::tolower(c));
    } else {
      flush();
    }
  }
  flush();
  return out;
}

// A catalog name's words: what follows ",", " with " or " and " is a complement, not the head
// ("Bowl with salad", "Plate, glasses and cutlery", "Shower head and faucet").
std::vector<std::string> nameWords(const std::string& name) {
  std::string text = " " + toLower(name) + " ";
  size_t cut = text.size();
  for (const char* marker : {",", " with ", " and "}) {
    size_t at = text.find(marker);
    if (at != std::string::npos && !phraseWords(text.substr(0, at)).empty())
      cut = std::min(cut, at);
  }
  return phraseWords(text.substr(0, cut));
}

std::string quoted(const std::string& text) { return "'" + text + "'"; }

// Sweet Home 3D catalog categories that imply a category of ours.
const std::unordered_map<std::string, std::string>& catalogFallbacks() {
  static const std::unordered_map<std::string, std::string> table = {
      {"lights", "lamp"},       {"doors and windows", "opening"}, {"staircases", "staircase"},
      {"characters", "person"}, {"vehicles", "vehicle"},          {"exterior", "exterior"},
  };
  return table;
}

// Override keys: the whole name, lower case, whitespace runs as one space.
std::string overrideKey(const std::string& name) {
  std::string out;
  for (char c : toLower(trim(name))) {
    if (std::isspace(static_cast<unsigned char>(c))) {
      if (!out.empty() && out.back() != ' ') out += ' ';
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

CategoryMapper::CategoryMapper(kb::Taxonomy& taxonomy,
                               std::unordered_map<std::string, std::string> name_overrides,
                               const WordNet* wordnet)
    : taxonomy_(taxonomy), wordnet_(wordnet), mutex_(std::make_unique<std::mutex>()) {
  for (auto& [name, category] : name_overrides) overrides_[overrideKey(name)] = category;
}

void CategoryMapper::refreshIndex() {
  if (indexed_size_ == taxonomy_.size() && !phrase_index_.empty()) return;
  phrase_index_.clear();
  // In topological order, so that when two entries normalise alike the winner does not
  // depend on hash order.
  for (const kb::CategoryInfo* info : taxonomy_.topologicalOrder()) {
    if (info->origin == "wordnet") continue;  // see the file comment
    phrase_index_.emplace(join(phraseWords(info->name)), info->name);
    for (const std::string& synonym : info->synonyms) {
      phrase_index_.emplace(join(phraseWords(synonym)), info->name);
    }
  }
  phrase_index_.erase("");
  // The curated WordNet senses, where the table gives them.
  sense_index_.clear();
  category_lexfile_.clear();
  if (wordnet_ != nullptr) {
    for (const kb::CategoryInfo* info : taxonomy_.topologicalOrder()) {
      if (info->wordnet.empty() || info->origin == "wordnet") continue;
      if (auto synset = wordnet_->synset(info->wordnet)) {
        sense_index_.emplace(synset->name, info->name);
        category_lexfile_.emplace(info->name, synset->lexicographer_file);
      }
    }
  }
  indexed_size_ = taxonomy_.size();
}

std::vector<std::string> CategoryMapper::singulars(const std::string& word) const {
  std::vector<std::string> out;
  // WordNet knows the word: trust it alone (the spelling rules would make "panes" a "pan").
  if (wordnet_ != nullptr) {
    if (auto lemma = wordnet_->lemma(word)) {
      if (*lemma != word) out.push_back(*lemma);
      return out;
    }
  }
  auto ends = [&](const char* suffix) {
    size_t n = std::char_traits<char>::length(suffix);
    return word.size() > n + 1 && word.compare(word.size() - n, n, suffix) == 0;
  };
  if (ends("ies")) out.push_back(word.substr(0, word.size() - 3) + "y");
  if (ends("ves")) {
    out.push_back(word.substr(0, word.size() - 3) + "f");
    out.push_back(word.substr(0, word.size() - 3) + "fe");
  }
  for (const char* sibilant : {"ses", "xes", "zes", "ches", "shes", "oes"}) {
    if (ends(sibilant)) out.push_back(word.substr(0, word.size() - 2));
  }
  if (ends("s") && !ends("ss")) out.push_back(word.substr(0, word.size() - 1));
  return out;
}

std::optional<std::string> CategoryMapper::lookupPhrase(const std::vector<std::string>& words,
                                                        size_t begin, size_t end) const {
  std::string phrase = join(words, begin, end);
  if (auto found = phrase_index_.find(phrase); found != phrase_index_.end()) return found->second;
  // The head (last) word may be a plural.
  std::string prefix = join(words, begin, end - 1);
  for (const std::string& singular : singulars(words[end - 1])) {
    std::string candidate = prefix.empty() ? singular : prefix + " " + singular;
    if (auto found = phrase_index_.find(candidate); found != phrase_index_.end()) {
      return found->second;
    }
  }
  return std::nullopt;
}

std::optional<CategoryMapper::PhraseMatch> CategoryMapper::findPhrase(
    const std::vector<std::string>& words) const {
  for (size_t length = words.size(); length >= 1; --length) {
    for (size_t begin = words.size() - length + 1; begin-- > 0;) {
      if (auto category = lookupPhrase(words, begin, begin + length)) {
        return PhraseMatch{*category, join(words, begin, begin + length), begin, begin + length};
      }
    }
  }
  return std::nullopt;
}

std::optional<std::string> CategoryMapper::refine(const PhraseMatch& match,
                                                  const std::vector<std::string>& tags,
                                                  const std::string& catalog_category,
                                                  std::string& how) const {
  std::vector<std::string> head = phraseWords(match.phrase);
  auto better = [&](const std::optional<std::string>& candidate) {
    return candidate && *candidate != match.category && taxonomy_.isA(*candidate, match.category);
  };
  // A tag that names a subcategory itself, or a tag word before the matched phrase. Tags
  // that point at different subcategories ("Shirt, Jeans, Trousers") refine nothing.
  std::optional<std::string> from_tags;
  std::string from_tag;
  bool ambiguous = false;
  for (const std::string& tag : tags) {
    std::vector<std::string> tag_words = phraseWords(tag);
    if (tag_words.empty()) continue;
    std::optional<std::string> candidate = lookupPhrase(tag_words, 0, tag_words.size());
    if (!better(candidate)) {
      candidate.reset();
      for (const std::string& word : tag_words) {
        std::vector<std::string> words{word};
        words.insert(words.end(), head.begin(), head.end());
        if (auto specific = lookupPhrase(words, 0, words.size()); better(specific)) {
          candidate = specific;
          break;
        }
      }
    }
    if (!candidate) continue;
    if (from_tags && *from_tags != *candidate) ambiguous = true;
    if (!from_tags) {
      from_tags = candidate;
      from_tag = trim(tag);
    }
  }
  if (from_tags && !ambiguous) {
    how = "tag " + quoted(from_tag);
    return from_tags;
  }
  // A catalog-category word before it ("Kitchen" + "sink", "Office" + "chair").
  for (const std::string& word : phraseWords(catalog_category)) {
    std::vector<std::string> words{word};
    words.insert(words.end(), head.begin(), head.end());
    if (auto specific = lookupPhrase(words, 0, words.size()); better(specific)) {
      how = "catalog category " + quoted(catalog_category);
      return specific;
    }
  }
  return std::nullopt;
}

bool CategoryMapper::hasCuratedChildren(const std::string& category) const {
  for (const std::string& child : taxonomy_.children(category)) {
    const kb::CategoryInfo* info = taxonomy_.find(child);
    if (info != nullptr && info->origin != "wordnet") return true;
  }
  return false;
}

CategoryMatch CategoryMapper::map(const std::string& model_name,
                                  const std::vector<std::string>& tags,
                                  const std::string& catalog_category) {
  std::lock_guard<std::mutex> lock(*mutex_);
  refreshIndex();
  const std::string root = kb::Taxonomy::kRoot;
  std::string override_problem;

  // 1. The override table.
  if (auto found = overrides_.find(overrideKey(model_name)); found != overrides_.end()) {
    if (auto category = taxonomy_.resolve(found->second)) {
      return {*category, CategoryMatch::How::Override, "override for " + quoted(trim(model_name))};
    }
    override_problem =
        "; the override category " + quoted(found->second) + " is not in the taxonomy";
  }

  // 2. A phrase of the name, refined by tags or the catalog category.
  std::vector<std::string> words = nameWords(model_name);
  if (auto match = findPhrase(words)) {
    std::string refined_by;
    std::string category = match->category;
    if (auto specific = refine(*match, tags, catalog_category, refined_by)) category = *specific;
    std::string note = "name " + quoted(match->phrase);
    if (!refined_by.empty()) note += ", made specific by " + refined_by;
    return {category, CategoryMatch::How::Curated, note + override_problem};
  }

  // 3. A tag naming a specific category; group-level tags wait until step 5.
  std::optional<std::pair<std::string, std::string>> group_tag;  // category, tag
  for (const std::string& tag : tags) {
    std::vector<std::string> tag_words = nameWords(tag);
    auto match = findPhrase(tag_words);
    if (!match) continue;
    if (!hasCuratedChildren(match->category)) {
      return {match->category, CategoryMatch::How::Curated,
              "tag " + quoted(trim(tag)) + " (the name " + quoted(trim(model_name)) +
                  " names no category)" + override_problem};
    }
    if (!group_tag) group_tag = std::make_pair(match->category, trim(tag));
  }

  // 4. WordNet: the rightmost noun phrase it knows, up its hypernyms to a known category. A
  // synset that is a category's own WordNet sense is the surest hit; a word that merely
  // spells a category counts only when that category's sense (if known) comes from the same
  // lexicographer file ("chessman" is a kind of "man" the game piece, not the person).
  struct WordNetFind {
    std::string noun, ancestor, via, sense;
    bool synonym = false;
  };
  std::optional<WordNetFind> wordnet_find;
  bool head_found = false;
  if (wordnet_ != nullptr) {
    for (size_t end = words.size(); end >= 1 && !head_found; --end) {
      for (size_t begin = 0; begin < end && !head_found; ++begin) {
        std::string phrase = join(words, begin, end);
        if (!wordnet_->isNoun(phrase)) continue;
        head_found = true;  // the head noun; if its senses lead nowhere, neither do modifiers
        std::string noun = wordnet_->lemma(phrase).value_or(phrase);
        std::string sense = wordnet_->senseName(phrase).value_or("");
        std::vector<WordNetSynset> chain = wordnet_->hypernymSynsets(phrase);
        for (size_t level = 0; level < chain.size() && !wordnet_find; ++level) {
          const WordNetSynset& synset = chain[level];
          if (auto exact = sense_index_.find(synset.name); exact != sense_index_.end()) {
            wordnet_find = WordNetFind{noun, exact->second, synset.name, sense, level == 0};
            break;
          }
          for (const std::string& word : synset.words) {
            if (level == 0 && word == noun) continue;
            auto found = phrase_index_.find(join(phraseWords(word)));
            if (found == phrase_index_.end()) continue;
            auto file = category_lexfile_.find(found->second);
            if (file != category_lexfile_.end() && file->second != synset.lexicographer_file) {
              continue;
            }
            wordnet_find = WordNetFind{noun, found->second, word, sense, level == 0};
            break;
          }
        }
      }
    }
  }
  auto addFromWordNet = [&](const WordNetFind& find) -> CategoryMatch {
    std::string sense = find.sense.empty() ? "" : " (" + find.sense + ")";
    if (find.synonym) {
      return {find.ancestor, CategoryMatch::How::WordNet,
              "WordNet: " + quoted(find.noun) + sense + " is a synonym of " + quoted(find.via) +
                  override_problem};
    }
    std::string chain = find.via == find.ancestor
                            ? quoted(find.via)
                            : quoted(find.via) + " = " + quoted(find.ancestor);
    std::string category = join(phraseWords(find.noun));
    if (auto existing = taxonomy_.resolve(category)) category = *existing;
    if (!taxonomy_.contains(category)) {
      kb::Status added = taxonomy_.add({category, find.ancestor, {}, find.sense, "wordnet"});
      if (!added) {
        return {find.ancestor, CategoryMatch::How::WordNet,
                "WordNet: " + quoted(find.noun) + sense + " is a kind of " + chain +
                    "; could not add it: " + added.error().message + override_problem};
      }
      indexed_size_ = taxonomy_.size();  // WordNet's categories stay out of the index
    }
    return {category, CategoryMatch::How::WordNet,
            "WordNet: " + quoted(find.noun) + sense + " is a kind of " + chain + "; category " +
                quoted(category) + " under " + quoted(taxonomy_.parent(category).value_or(root)) +
                override_problem};
  };
  if (wordnet_find && wordnet_find->ancestor != root) return addFromWordNet(*wordnet_find);

  // 5. A group-level tag, then the catalog's own category.
  if (group_tag) {
    return {group_tag->first, CategoryMatch::How::CatalogFallback,
            "only the tag " + quoted(group_tag->second) + " names a category, the group " +
                quoted(group_tag->first) + override_problem};
  }
  if (auto found = catalogFallbacks().find(toLower(trim(catalog_category)));
      found != catalogFallbacks().end() && taxonomy_.contains(found->second)) {
    return {found->second, CategoryMatch::How::CatalogFallback,
            "only the catalog category " + quoted(trim(catalog_category)) + " says what " +
                quoted(trim(model_name)) + " is" + override_problem};
  }

  // 6. WordNet reached only the root.
  if (wordnet_find) return addFromWordNet(*wordnet_find);

  // 7. Nothing.
  std::string note = "no category for " + quoted(trim(model_name));
  note +=
      words.empty() ? " (no words left after normalising)" : " (words " + quoted(join(words)) + ")";
  if (!tags.empty()) {
    std::string tag_list;
    for (const std::string& tag : tags) tag_list += (tag_list.empty() ? "" : ", ") + trim(tag);
    note += ", tags " + quoted(tag_list);
  }
  if (wordnet_ == nullptr) note += ", WordNet not available";
  note += "; add the name to data/model_names.tsv or a synonym to data/taxonomy.tsv";
  return {root, CategoryMatch::How::Unknown, note + override_problem};
}

kb::Result<std::unordered_map<std::string, std::string>> loadNameOverrides(
    const std::string& tsv_path) {
  std::ifstream file(tsv_path, std::ios::binary);
  if (!file) return kb::fail(tsv_path + ": cannot read the model name overrides");
  std::unordered_map<std::string, std::string> out;
  std::unordered_map<std::string, int> first_line;
  std::string line;
  int line_number = 0;
  while (std::getline(file, line)) {
    ++line_number;
    std::string where = tsv_path + ":" + std::to_string(line_number) + ": ";
    if (trim(line).empty() || trim(line)[0] == '#') continue;
    size_t tab = line.find('\t');
    if (tab == std::string::npos || line.find('\t', tab + 1) != std::string::npos) {
      return kb::fail(where + "expected 2 tab-separated columns (model name, category)");
    }
    std::string name = overrideKey(line.substr(0, tab));
    std::string category = toLower(trim(line.substr(tab + 1)));
    if (name.empty() || category.empty()) return kb::fail(where + "empty model name or category");
    if (auto seen = first_line.find(name); seen != first_line.end()) {
      return kb::fail(where + "the name " + quoted(name) + " is already on line " +
                      std::to_string(seen->second));
    }
    first_line[name] = line_number;
    out[name] = category;
  }
  return out;
}

kb::Status checkNameOverrides(const std::unordered_map<std::string, std::string>& overrides,
                              const kb::Taxonomy& taxonomy) {
  std::vector<std::string> bad;
  for (const auto& [name, category] : overrides) {
    if (!taxonomy.resolve(category)) bad.push_back(quoted(name) + " -> " + quoted(category));
  }
  if (bad.empty()) return kb::ok();
  std::sort(bad.begin(), bad.end());
  std::string message = "model name overrides name categories the taxonomy lacks:";
  for (const std::string& entry : bad) message += " " + entry + ";";
  message.pop_back();
  return kb::fail(message);
}

bool isExcludedByDefault(const CategoryMatch& match, const std::string& catalog_category,
                         const kb::Taxonomy& taxonomy) {
  if (taxonomy.isA(match.category, "plant")) return false;
  std::string catalog = toLower(trim(catalog_category));
  if (catalog == "characters" || catalog == "vehicles" || catalog == "exterior") return true;
  for (const char* group : {"person", "animal", "vehicle", "exterior"}) {
    if (taxonomy.isA(match.category, group)) return true;
  }
  return false;
}

const char* howName(CategoryMatch::How how) {
  switch (how) {
    case CategoryMatch::How::Override:
      return "override";
    case CategoryMatch::How::Curated:
      return "curated";
    case CategoryMatch::How::WordNet:
      return "wordnet";
    case CategoryMatch::How::CatalogFallback:
      return "catalog";
    case CategoryMatch::How::Unknown:
      return "unknown";
  }
  return "unknown";
}

}  // namespace kbuild
