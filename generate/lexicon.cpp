// The standard Lexicon: the taxonomy's names and synonyms, WordNet behind them, and the
// curated word lists of data/lexicon/ (see lexicon.h).
//
// Everything is loaded once into hash maps keyed by the phrase (words joined by spaces), so
// a lookup is a few string joins and hashes; phrases are at most a handful of words, so
// "longest match" tries each length from the longest known down. WordNet answers are cached
// by kb::WordNet itself.
#include "generate/lexicon.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "generate/edit_distance.h"
#include "kb/default_paths.h"
#include "kb/wordnet.h"

namespace generate {

namespace {

std::string lowerTrim(const std::string& text) {
  std::string out;
  bool space = false;
  for (unsigned char c : text) {
    if (std::isspace(c)) {
      space = !out.empty();
      continue;
    }
    if (space) out += ' ';
    space = false;
    out += static_cast<char>(std::tolower(c));
  }
  return out;
}

std::vector<std::string> splitOn(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.push_back("");
  return parts;
}

std::string join(const std::vector<std::string>& words, int begin, int end) {
  std::string out;
  for (int i = begin; i < end; ++i) {
    if (i > begin) out += ' ';
    out += words[i];
  }
  return out;
}

int wordCount(const std::string& phrase) {
  return phrase.empty() ? 0 : static_cast<int>(std::count(phrase.begin(), phrase.end(), ' ')) + 1;
}

// One data line: its columns and where it came from, for messages.
struct TsvLine {
  std::vector<std::string> columns;
  int line = 0;
};

kb::Result<std::vector<TsvLine>> readTsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) return kb::fail(path + ": cannot read the lexicon file (is the data folder complete?)");
  std::vector<TsvLine> lines;
  std::string text;
  int number = 0;
  while (std::getline(in, text)) {
    ++number;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.empty() || text[0] == '#') continue;
    TsvLine line{splitOn(text, '\t'), number};
    for (auto& column : line.columns) column = lowerTrim(column);
    lines.push_back(std::move(line));
  }
  return lines;
}

// Plural to singular by spelling alone, for when WordNet is absent or lacks the word.
std::vector<std::string> singularCandidates(const std::string& word) {
  std::vector<std::string> out;
  const auto ends = [&](const char* suffix) {
    const std::string s(suffix);
    return word.size() > s.size() + 1 && word.compare(word.size() - s.size(), s.size(), s) == 0;
  };
  if (ends("ies")) out.push_back(word.substr(0, word.size() - 3) + "y");
  if (ends("ves")) {
    out.push_back(word.substr(0, word.size() - 3) + "f");
    out.push_back(word.substr(0, word.size() - 3) + "fe");
  }
  if (ends("ches") || ends("shes") || ends("sses") || ends("xes") || ends("zes")) out.push_back(word.substr(0, word.size() - 2));
  if (ends("s") && !ends("ss")) out.push_back(word.substr(0, word.size() - 1));
  if (word == "mice") out.push_back("mouse");
  if (word == "people") out.push_back("person");
  if (word == "children") out.push_back("child");
  if (word == "men") out.push_back("man");
  if (word == "women") out.push_back("woman");
  return out;
}

class StandardLexicon final : public Lexicon {
 public:
  StandardLexicon(const kb::Taxonomy& taxonomy, const kb::WordNet* wordnet) : taxonomy_(taxonomy), wordnet_(wordnet) {
    for (const kb::CategoryInfo* info : taxonomy_.topologicalOrder()) {
      if (info->name == kb::Taxonomy::kRoot) continue;
      addCategoryName(info->name, info->name);
      for (const auto& synonym : info->synonyms) addCategoryName(lowerTrim(synonym), info->name);
    }
  }

  kb::Status load(const LexiconPaths& paths) {
    // Colours: first column of data/colours.tsv.
    auto colours = readTsv(paths.data_dir + "/colours.tsv");
    if (!colours) return colours.error();
    for (const auto& line : *colours) {
      if (line.columns.empty() || line.columns[0].empty()) continue;
      addPhrase(line.columns[0], PhraseEntry{PhraseKind::Colour, line.columns[0]});
    }
    // Materials: canonical word and its keywords, single words only.
    auto materials = readTsv(paths.data_dir + "/materials.tsv");
    if (!materials) return materials.error();
    for (const auto& line : *materials) {
      if (line.columns.empty() || line.columns[0].empty()) continue;
      const std::string canonical = line.columns[0];
      addPhrase(canonical, PhraseEntry{PhraseKind::Material, canonical});
      if (line.columns.size() > 1) {
        for (auto keyword : splitOn(line.columns[1], ',')) {
          keyword = lowerTrim(keyword);
          // Keywords that are also object names (cushion, pottery, bamboo) stay objects.
          if (keyword.empty() || categories_.count(keyword)) continue;
          addPhrase(keyword, PhraseEntry{PhraseKind::Material, canonical});
        }
      }
    }
    const std::string dir = paths.lexicon_dir;
    if (auto status = loadSpatial(dir + "/spatial_phrases.tsv"); !status) return status;
    if (auto status = loadVerbs(dir + "/command_verbs.tsv"); !status) return status;
    if (auto status = loadSimple(dir + "/scene_types.tsv"); !status) return status;
    if (auto status = loadAttributes(dir + "/attribute_words.tsv"); !status) return status;
    if (auto status = loadQuantities(dir + "/quantity_words.tsv"); !status) return status;
    if (auto status = loadOther(dir + "/other_words.tsv"); !status) return status;
    buildSuggestionList();
    return kb::ok();
  }

  std::optional<PhraseMatch> phraseAt(const std::vector<std::string>& words, int begin) const override {
    const int available = static_cast<int>(words.size()) - begin;
    for (int length = std::min(max_phrase_words_, available); length >= 1; --length) {
      auto it = phrases_.find(join(words, begin, begin + length));
      if (it != phrases_.end()) return PhraseMatch{length, it->second};
    }
    return std::nullopt;
  }

  std::optional<CategoryMatch> category(const std::vector<std::string>& words, int begin, int end) const override {
    if (begin >= end || end > static_cast<int>(words.size())) return std::nullopt;
    const std::string last = words[end - 1];
    const std::string prefix = join(words, begin, end - 1);
    const auto withLast = [&](const std::string& word) { return prefix.empty() ? word : prefix + " " + word; };
    const std::vector<std::string> lemmas = singulars(last);
    // Written form first; it is plural when a singular of the last word also names it.
    if (auto it = categories_.find(withLast(last)); it != categories_.end()) {
      bool plural = false;
      for (const auto& lemma : lemmas) {
        auto other = categories_.find(withLast(lemma));
        if (other != categories_.end() && other->second == it->second) plural = true;
      }
      return CategoryMatch{it->second, end - begin, plural, false};
    }
    for (const auto& lemma : lemmas) {
      if (auto it = categories_.find(withLast(lemma)); it != categories_.end()) return CategoryMatch{it->second, end - begin, true, false};
    }
    return std::nullopt;
  }

  std::optional<CategoryMatch> categoryByHypernym(const std::string& word) const override {
    if (!wordnet_) return std::nullopt;
    const auto synsets = wordnet_->hypernymSynsets(word);
    if (synsets.empty()) return std::nullopt;
    static const std::unordered_set<std::string> kPhysical = {"noun.artifact", "noun.food", "noun.plant", "noun.object",
                                                              "noun.substance"};
    if (!kPhysical.count(synsets.front().lexicographer_file)) return std::nullopt;
    const bool plural = [&] {
      auto lemma = wordnet_->lemma(word);
      return lemma && *lemma != word;
    }();
    for (const auto& synset : synsets) {
      for (const auto& lemma : synset.words) {
        auto it = categories_.find(lowerTrim(lemma));
        if (it == categories_.end() || it->second == kb::Taxonomy::kRoot) continue;
        return CategoryMatch{it->second, 1, plural, true};
      }
    }
    return std::nullopt;
  }

  bool isNoun(const std::string& word) const override {
    if (category_words_.count(word)) return true;
    return wordnet_ && wordnet_->isNoun(word);
  }
  bool isCategoryWord(const std::string& word) const override {
    if (category_words_.count(word)) return true;
    for (const auto& lemma : singulars(word)) {
      if (category_words_.count(lemma)) return true;
    }
    return false;
  }
  bool isA(const std::string& category, const std::string& ancestor) const override {
    return taxonomy_.isA(category, ancestor);
  }

  std::vector<std::string> suggestions(const std::string& word, int max) const override {
    std::vector<std::pair<int, std::string>> scored = nearWords(word, false);
    std::vector<std::string> out;
    for (const auto& [distance, candidate] : scored) {
      if (static_cast<int>(out.size()) >= max) break;
      if (std::find(out.begin(), out.end(), candidate) == out.end()) out.push_back(candidate);
    }
    return out;
  }

  std::optional<std::string> correction(const std::string& word) const override {
    const auto scored = nearWords(word, true);
    if (scored.empty() || (scored.size() > 1 && scored[1].first == scored[0].first)) return std::nullopt;
    return scored.front().second;
  }

 private:
  // Lexicon nouns and adjectives within the edit bound of `word`, nearest first, then most
  // frequent first. `single_words`: one-word candidates only.
  std::vector<std::pair<int, std::string>> nearWords(const std::string& word, bool single_words) const {
    if (word.size() < 3) return {};
    const int bound = word.size() <= 4 ? 1 : 2;
    std::vector<std::pair<int, std::string>> scored;
    for (const auto& candidate : suggestion_words_) {
      if (single_words && candidate.find(' ') != std::string::npos) continue;
      const int distance = editDistance(word, candidate, bound);
      if (distance >= 1 && distance <= bound) scored.emplace_back(distance, candidate);
    }
    std::stable_sort(scored.begin(), scored.end(), [&](const auto& a, const auto& b) {
      if (a.first != b.first) return a.first < b.first;
      return frequency(a.second) > frequency(b.second);
    });
    return scored;
  }

  int frequency(const std::string& word) const {
    auto it = frequency_.find(word);
    return it == frequency_.end() ? 0 : it->second;
  }

 public:
  // Sense-tagged counts of WordNet (cntlist.rev: "lemma%key sense count"), summed per word.
  void loadFrequencies(const std::string& path) {
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
      const size_t percent = line.find('%');
      const size_t space = line.rfind(' ');
      if (percent == std::string::npos || space == std::string::npos) continue;
      std::string lemma = line.substr(0, percent);
      std::replace(lemma.begin(), lemma.end(), '_', ' ');
      frequency_[lemma] += std::atoi(line.c_str() + space + 1);
    }
  }

 private:
  void addCategoryName(const std::string& name, const std::string& category) {
    if (name.empty()) return;
    categories_.emplace(name, category);
    // Grammar words inside names ("table on trestles") do not make a word a noun.
    static const std::unordered_set<std::string> kGrammar = {"on", "of", "the", "a", "an", "and", "for", "with",
                                                              "to", "in", "at", "by", "from", "s"};
    for (const auto& word : splitOn(name, ' ')) {
      if (!kGrammar.count(word)) category_words_.insert(word);
    }
  }

  void addPhrase(const std::string& phrase, PhraseEntry entry) {
    if (phrase.empty()) return;
    phrases_[phrase].push_back(std::move(entry));
    max_phrase_words_ = std::max(max_phrase_words_, wordCount(phrase));
  }

  std::vector<std::string> singulars(const std::string& word) const {
    std::vector<std::string> out;
    if (wordnet_) {
      if (auto lemma = wordnet_->lemma(word); lemma && *lemma != word) out.push_back(*lemma);
    }
    for (auto& candidate : singularCandidates(word)) {
      if (std::find(out.begin(), out.end(), candidate) == out.end()) out.push_back(candidate);
    }
    return out;
  }

  static kb::Error lineError(const std::string& path, int line, const std::string& what) {
    return kb::fail(path + ":" + std::to_string(line) + ": " + what);
  }

  kb::Status loadSpatial(const std::string& path) {
    auto lines = readTsv(path);
    if (!lines) return lines.error();
    for (const auto& line : *lines) {
      if (line.columns.size() < 2) return lineError(path, line.line, "expected phrase<TAB>relation<TAB>flags");
      PhraseEntry entry{PhraseKind::Spatial};
      if (line.columns[1] != "-") {
        entry.relation = relationFromName(line.columns[1]);
        if (!entry.relation) return lineError(path, line.line, "unknown relation '" + line.columns[1] + "'");
      }
      if (line.columns.size() > 2) {
        for (auto flag : splitOn(line.columns[2], ',')) {
          flag = lowerTrim(flag);
          if (flag == "noobj") {
            entry.needs_object = false;
          } else if (!flag.empty()) {
            entry.special = flag;
          }
        }
      }
      addPhrase(line.columns[0], entry);
    }
    return kb::ok();
  }

  kb::Status loadVerbs(const std::string& path) {
    auto lines = readTsv(path);
    if (!lines) return lines.error();
    for (const auto& line : *lines) {
      if (line.columns.size() < 2) return lineError(path, line.line, "expected verb<TAB>operation<TAB>flags");
      PhraseEntry entry{PhraseKind::Verb};
      entry.operation = operationFromName(line.columns[1]);
      if (!entry.operation) return lineError(path, line.line, "unknown operation '" + line.columns[1] + "'");
      if (line.columns.size() > 2) {
        for (auto flag : splitOn(line.columns[2], ',')) {
          flag = lowerTrim(flag);
          if (flag.rfind("factor=", 0) == 0) {
            entry.factor = std::atof(flag.c_str() + 7);
          } else if (!flag.empty()) {
            entry.special = flag;
          }
        }
      }
      addPhrase(line.columns[0], entry);
    }
    return kb::ok();
  }

  kb::Status loadSimple(const std::string& path) {
    auto lines = readTsv(path);
    if (!lines) return lines.error();
    for (const auto& line : *lines) {
      if (line.columns.size() < 2) return lineError(path, line.line, "expected phrase<TAB>scene type");
      addPhrase(line.columns[0], PhraseEntry{PhraseKind::SceneType, line.columns[1]});
      scene_words_.push_back(line.columns[0]);
    }
    return kb::ok();
  }

  kb::Status loadAttributes(const std::string& path) {
    auto lines = readTsv(path);
    if (!lines) return lines.error();
    for (const auto& line : *lines) {
      if (line.columns.size() < 3) return lineError(path, line.line, "expected word<TAB>kind<TAB>value");
      const std::string& kind = line.columns[1];
      PhraseEntry entry;
      if (kind == "colour") {
        entry.kind = PhraseKind::Colour;
      } else if (kind == "material") {
        entry.kind = PhraseKind::Material;
      } else if (kind == "size") {
        entry.kind = PhraseKind::Size;
      } else if (kind == "modifier") {
        entry.kind = PhraseKind::Modifier;
      } else {
        return lineError(path, line.line, "unknown attribute kind '" + kind + "' (colour, material, size, modifier)");
      }
      entry.value = line.columns[2];
      // The curated files may repeat a word of colours.tsv/materials.tsv: keep one entry.
      auto& existing = phrases_[line.columns[0]];
      bool duplicate = false;
      for (const auto& other : existing) duplicate = duplicate || (other.kind == entry.kind);
      if (!duplicate) addPhrase(line.columns[0], entry);
    }
    return kb::ok();
  }

  kb::Status loadQuantities(const std::string& path) {
    auto lines = readTsv(path);
    if (!lines) return lines.error();
    for (const auto& line : *lines) {
      if (line.columns.size() < 3) return lineError(path, line.line, "expected phrase<TAB>count<TAB>at_least");
      PhraseEntry entry{PhraseKind::Quantity};
      entry.count.n = std::atoi(line.columns[1].c_str());
      entry.count.at_least = line.columns[2] == "1";
      if (entry.count.n < 1) return lineError(path, line.line, "count must be a positive number");
      addPhrase(line.columns[0], entry);
    }
    return kb::ok();
  }

  kb::Status loadOther(const std::string& path) {
    auto lines = readTsv(path);
    if (!lines) return lines.error();
    for (const auto& line : *lines) {
      if (line.columns.size() < 2) return lineError(path, line.line, "expected phrase<TAB>kind<TAB>value");
      const std::string& kind = line.columns[1];
      PhraseEntry entry;
      entry.value = line.columns.size() > 2 ? line.columns[2] : "";
      if (kind == "direction") {
        entry.kind = PhraseKind::Direction;
      } else if (kind == "comparative") {
        entry.kind = PhraseKind::Comparative;
        entry.factor = std::atof(entry.value.c_str());
        if (entry.factor <= 0) return lineError(path, line.line, "a comparative needs a positive factor");
      } else if (kind == "pose") {
        entry.kind = PhraseKind::Pose;
      } else if (kind == "part") {
        entry.kind = PhraseKind::Part;
      } else if (kind == "ordinal") {
        entry.kind = PhraseKind::Ordinal;
      } else if (kind == "filler") {
        entry.kind = PhraseKind::Filler;
      } else {
        return lineError(path, line.line, "unknown kind '" + kind + "'");
      }
      addPhrase(line.columns[0], entry);
    }
    return kb::ok();
  }

  void buildSuggestionList() {
    std::unordered_set<std::string> seen;
    const auto add = [&](const std::string& word) {
      if (word.size() >= 3 && seen.insert(word).second) suggestion_words_.push_back(word);
    };
    // Category names first so that ties prefer them, then synonyms, then the other words.
    for (const kb::CategoryInfo* info : taxonomy_.topologicalOrder()) {
      if (info->name != kb::Taxonomy::kRoot) add(info->name);
    }
    for (const auto& [name, category] : categories_) add(name);
    for (const auto& word : scene_words_) add(word);
    // Nouns and adjectives only: a misspelt object is not suggested a verb or a preposition.
    for (const auto& [phrase, entries] : phrases_) {
      for (const auto& entry : entries) {
        if (entry.kind == PhraseKind::Colour || entry.kind == PhraseKind::Material || entry.kind == PhraseKind::Size ||
            entry.kind == PhraseKind::Modifier) {
          add(phrase);
        }
      }
    }
    // The words of many-word names last, so that "cofee table" reads as "coffee table".
    const auto addParts = [&](const std::string& name) {
      if (name.find(' ') == std::string::npos) return;
      std::istringstream words(name);
      for (std::string word; words >> word;) add(word);
    };
    for (const kb::CategoryInfo* info : taxonomy_.topologicalOrder()) addParts(info->name);
    for (const auto& [name, category] : categories_) addParts(name);
  }

  kb::Taxonomy taxonomy_;
  const kb::WordNet* wordnet_ = nullptr;
  std::unordered_map<std::string, std::string> categories_;  // name or synonym -> category
  std::unordered_set<std::string> category_words_;
  std::unordered_map<std::string, std::vector<PhraseEntry>> phrases_;
  std::vector<std::string> scene_words_;
  std::vector<std::string> suggestion_words_;
  std::unordered_map<std::string, int> frequency_;
  int max_phrase_words_ = 1;
};

}  // namespace

kb::Result<std::unique_ptr<Lexicon>> makeStandardLexicon(const kb::Taxonomy& taxonomy, const LexiconPaths& paths,
                                                         bool use_wordnet) {
  const kb::WordNet* wordnet = nullptr;
  if (use_wordnet) {
    auto instance = kb::WordNet::instance();
    if (instance) wordnet = *instance;
  }
  auto lexicon = std::make_unique<StandardLexicon>(taxonomy, wordnet);
  if (auto status = lexicon->load(paths); !status) return status.error();
  if (wordnet) {
    const char* dir = std::getenv("WNSEARCHDIR");
    lexicon->loadFrequencies(std::string(dir ? dir : "/usr/share/wordnet") + "/cntlist.rev");
  }
  return std::unique_ptr<Lexicon>(std::move(lexicon));
}

LexiconPaths defaultLexiconPaths() {
  const std::string data = kb::dataDir();
  return LexiconPaths{data, data + "/lexicon"};
}

}  // namespace generate
