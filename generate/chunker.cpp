// Chunking one sentence into items (see chunker.h).
//
// Phases per position: fixed grammar words (commas, "and", "there is", copulas, "with",
// "of", pronouns), then the lexicon's longest phrase (verbs at the start of a clause, spatial
// phrases, directions, comparatives, fillers), then a noun phrase (determiner, quantity,
// ordinal, a span of attribute and noun words), else a word it reports.
#include "chunker.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <unordered_set>

namespace generate {

namespace {

const std::unordered_set<std::string>& functionWords() {
  static const std::unordered_set<std::string> kWords = {
      "a",     "an",      "the",   "this", "that",  "these", "those",  "is",         "are",
      "was",   "were",    "be",    "been", "being", "am",    "and",    "or",         "with",
      "of",    "it",      "its",   "them", "they",  "their", "there",  "here",       "to",
      "for",   "by",      "as",    "than", "so",    "which", "who",    "where",      "when",
      "while", "if",      "do",    "does", "can",   "could", "should", "would",      "will",
      "must",  "need",    "needs", "want", "like",  "i",     "me",     "we",         "you",
      "us",    "let",     "my",    "your", "our",   "some",  "any",    "all",        "each",
      "every", "another", "other", "no",   "not",   "has",   "have",   "having",     "times",
      "into",  "also",    "at",    "from", "one",   "ones",  "itself", "themselves", "both",
      "too",   "way",     "same",  "up",   "out",   "over",  "then",   "please",     "just",
      "more",  "less",    "much",  "kind", "sort",  "what",  "how",    "his",        "her",
      "make",  "made",    "get",   "got",  "see",   "put",   "s",      "'s",         "e",
      "g",     "etc",   "plus",  "&"};
  return kWords;
}

const std::unordered_set<std::string>& determiners() {
  static const std::unordered_set<std::string> kWords = {
      "the",  "this", "that", "these", "those", "each", "every", "all", "another", "my",
      "your", "our",  "its",  "their", "his",   "her",  "no",    "any", "other", "both"};
  return kWords;
}

bool isDigits(const std::string& word) {
  if (word.empty()) return false;
  bool dot = false;
  for (char c : word) {
    if (c == '.') {
      if (dot) return false;
      dot = true;
    } else if (!std::isdigit(static_cast<unsigned char>(c))) {
      return false;
    }
  }
  return std::isdigit(static_cast<unsigned char>(word.front()));
}

bool hasKind(const std::vector<PhraseEntry>& entries, PhraseKind kind) {
  return std::any_of(entries.begin(), entries.end(),
                     [&](const PhraseEntry& e) { return e.kind == kind; });
}

const PhraseEntry* entryOf(const std::vector<PhraseEntry>& entries, PhraseKind kind) {
  for (const auto& e : entries) {
    if (e.kind == kind) return &e;
  }
  return nullptr;
}

bool isAttributeKind(PhraseKind kind) {
  return kind == PhraseKind::Colour || kind == PhraseKind::Material || kind == PhraseKind::Size ||
         kind == PhraseKind::Modifier;
}

class Chunker {
 public:
  Chunker(const std::vector<Token>& tokens, const std::vector<WordInfo>& tags,
          const Lexicon& lexicon)
      : tokens_(tokens), tags_(tags), lexicon_(lexicon) {
    for (const auto& t : tokens_) words_.push_back(t.text);
  }

  std::vector<Item> run() {
    int i = 0;
    const int n = static_cast<int>(words_.size());
    while (i < n) i = step(i);
    return std::move(items_);
  }

 private:
  const std::string& w(int i) const {
    static const std::string kEmpty;
    return i >= 0 && i < static_cast<int>(words_.size()) ? words_[i] : kEmpty;
  }

  void push(ItemKind kind, int begin, int end) {
    Item item;
    item.kind = kind;
    item.begin = begin;
    item.end = end;
    for (int k = begin; k < end; ++k) item.text += (k > begin ? " " : "") + words_[k];
    items_.push_back(std::move(item));
  }

  bool atClauseStart() const {
    if (items_.empty()) return true;
    const ItemKind last = items_.back().kind;
    return last == ItemKind::And || last == ItemKind::Comma;
  }

  bool isCopula(const std::string& word) const {
    return word == "is" || word == "are" || word == "was" || word == "were" || word == "be" ||
           word == "am" || word == "'s" || word == "being" || word == "been";
  }

  // Modal + be ("should be", "must be", "needs to be"): the number of words, or 0.
  int modalBe(int i) const {
    if ((w(i) == "should" || w(i) == "must" || w(i) == "will" || w(i) == "would" || w(i) == "can" ||
         w(i) == "could" || w(i) == "might" || w(i) == "may") &&
        w(i + 1) == "be")
      return 2;
    if ((w(i) == "needs" || w(i) == "need" || w(i) == "has" || w(i) == "have") &&
        w(i + 1) == "to" && w(i + 2) == "be")
      return 3;
    return 0;
  }

  int step(int i) {
    const std::string& word = w(i);
    if (word == ",") {
      push(ItemKind::Comma, i, i + 1);
      return i + 1;
    }
    if (word == "and" || word == "&" || word == "plus" || word == "or") {
      push(ItemKind::And, i, i + 1);
      return i + 1;
    }
    if (word == "as" && w(i + 1) == "well" && w(i + 2) == "as") {
      push(ItemKind::And, i, i + 3);
      return i + 3;
    }
    if ((word == "along" || word == "together") && w(i + 1) == "with") {
      push(ItemKind::And, i, i + 2);
      return i + 2;
    }
    if (word == "in" && w(i + 1) == "addition" && w(i + 2) == "to") {
      push(ItemKind::And, i, i + 3);
      return i + 3;
    }
    if (word == "there" || word == "here") {
      if (isCopula(w(i + 1))) {
        push(ItemKind::There, i, i + 2);
        return i + 2;
      }
      if (int m = modalBe(i + 1)) {
        push(ItemKind::There, i, i + 1 + m);
        return i + 1 + m;
      }
      if (w(i + 1) == "stands" || w(i + 1) == "stand" || w(i + 1) == "sits" ||
          w(i + 1) == "hangs") {
        push(ItemKind::There, i, i + 2);
        return i + 2;
      }
      return i + 1;  // "here" alone: nothing
    }
    if (word == "that" || word == "which" || word == "who") {
      // Relative clauses: "that is on the table", "which has a lamp".
      if (w(i + 1) == "has" || w(i + 1) == "have" || w(i + 1) == "holds" ||
          w(i + 1) == "contains") {
        push(ItemKind::With, i, i + 2);
        return i + 2;
      }
      // "that is on the table", "which stands next to the bed", "that is placed under",
      // "that is red": the relation or the attributes follow.
      int n = 1;
      if (isCopula(w(i + 1))) ++n;
      if (auto pose = lexicon_.phraseAt(words_, i + n);
          pose && hasKind(pose->entries, PhraseKind::Pose))
        n += pose->length;
      if (n > 1) {
        push(ItemKind::Relative, i, i + n);
        return i + n;
      }
    }
    auto phrase = lexicon_.phraseAt(words_, i);
    // Pose verbs ("stands", "is placed") before copulas: the longer phrase wins.
    // ("Hang a painting" at the start of a clause is the command.)
    // ("stacked" after a noun is a pose, before one a modifier: "stacked books".)
    if (phrase && hasKind(phrase->entries, PhraseKind::Pose) && !participleModifier(i) &&
        !(hasKind(phrase->entries, PhraseKind::Verb) && atClauseStart()) &&
        !(std::any_of(phrase->entries.begin(), phrase->entries.end(),
                      [](const PhraseEntry& x) { return isAttributeKind(x.kind); }) &&
          !afterMention())) {
      push(ItemKind::Pose, i, i + phrase->length);
      return i + phrase->length;
    }
    if (int m = modalBe(i)) {
      push(ItemKind::Copula, i, i + m);
      return i + m;
    }
    if (isCopula(word)) {
      push(ItemKind::Copula, i, i + 1);
      return i + 1;
    }
    if (word == "with" || word == "having" || word == "holding" || word == "containing" ||
        word == "featuring" || word == "including" ||
        ((word == "has" || word == "have") && !atClauseStart())) {
      push(ItemKind::With, i, i + 1);
      return i + 1;
    }
    // "full of", "covered with", "stacked with": a "with" that says there are many.
    if (phrase && !items_.empty()) {
      const PhraseEntry* q = entryOf(phrase->entries, PhraseKind::Quantity);
      const std::string& last = w(i + phrase->length - 1);
      if (q && phrase->length > 1 && (word == "full" || last == "with" || last == "in")) {
        push(ItemKind::With, i, i + phrase->length);
        items_.back().entry = *q;
        return i + phrase->length;
      }
    }
    if (word == "of") {
      push(ItemKind::Of, i, i + 1);
      return i + 1;
    }
    if (word == "it" || word == "them" || word == "they" || word == "itself" ||
        word == "themselves") {
      push(ItemKind::Pronoun, i, i + 1);
      return i + 1;
    }
    if (int n = pronounPhrase(i)) {
      push(ItemKind::Pronoun, i, i + n);
      return i + n;
    }
    if ((word == "this" || word == "that") && !npAble(i + 1, false) &&
        !(phrase && phrase->length > 1)) {
      push(ItemKind::Pronoun, i, i + 1);
      return i + 1;
    }
    if (phrase) {
      const auto& entries = phrase->entries;
      const int end = i + phrase->length;
      if (const PhraseEntry* verb = entryOf(entries, PhraseKind::Verb);
          verb && (atClauseStart() || lastIsVerbFiller())) {
        Item item;
        push(ItemKind::Verb, i, end);
        items_.back().entry = *verb;
        return end;
      }
      // "can you add ...": a filler of several words is no noun phrase ("can").
      if (phrase->length > 1 && hasKind(entries, PhraseKind::Filler) && !hasKind(entries, PhraseKind::Quantity))
        return end;
      const bool starts_np = hasKind(entries, PhraseKind::Quantity) || npAble(i, false);
      if (!starts_np) {
        if (const PhraseEntry* e = entryOf(entries, PhraseKind::Spatial)) {
          push(ItemKind::Spatial, i, end);
          items_.back().entry = *e;
          // A direction with the same words ("to the left") travels along for commands.
          if (const PhraseEntry* d = entryOf(entries, PhraseKind::Direction))
            items_.back().np.word = d->value;
          return end;
        }
        if (const PhraseEntry* e = entryOf(entries, PhraseKind::Direction)) {
          push(ItemKind::Direction, i, end);
          items_.back().entry = *e;
          return end;
        }
        if (const PhraseEntry* e = entryOf(entries, PhraseKind::Comparative)) {
          push(ItemKind::Comparative, i, end);
          items_.back().entry = *e;
          return end;
        }
        if (hasKind(entries, PhraseKind::Filler)) return end;
        if (const PhraseEntry* verb = entryOf(entries, PhraseKind::Verb)) {
          push(ItemKind::Verb, i, end);
          items_.back().entry = *verb;
          return end;
        }
      }
    }
    if (isDigits(word) && !npAble(i + 1, false)) {
      push(ItemKind::Number, i, i + 1);
      items_.back().number = std::atof(word.c_str());
      return i + 1;
    }
    if (determiners().count(word) || isDigits(word) || npAble(i, false) ||
        (phrase && hasKind(phrase->entries, PhraseKind::Quantity))) {
      return nounPhrase(i);
    }
    push(functionWords().count(word) ? ItemKind::Word : ItemKind::Unknown, i, i + 1);
    return i + 1;
  }

  bool lastIsVerbFiller() const { return false; }

  // A colour, material, size, modifier or ordinal that names nothing alone ("large" is in
  // "large pan" but is still an attribute).
  WordTag tagOf(int i) const {
    return i >= 0 && i < static_cast<int>(tags_.size()) ? tags_[i].tag : WordTag::Unknown;
  }

  bool attributeOnly(int i) const {
    auto phrase = lexicon_.phraseAt(words_, i);
    return phrase && !lexicon_.category(words_, i, i + 1) &&
           std::all_of(phrase->entries.begin(), phrase->entries.end(), [](const PhraseEntry& e) {
             return isAttributeKind(e.kind) || e.kind == PhraseKind::Ordinal;
           });
  }

  // A participle between a determiner and a noun modifies the noun: "a tucked chair", "the
  // mounted tv" (after the noun it is a pose: "a tv mounted on the wall").
  bool participleModifier(int i) const {
    const std::string& word = w(i);
    if (i == 0 || word.size() < 4 || word.compare(word.size() - 2, 2, "ed") != 0) return false;
    if (i + 1 >= static_cast<int>(words_.size())) return false;
    auto before = lexicon_.phraseAt(words_, i - 1);
    const bool quantity = isDigits(w(i - 1)) || (before && before->length == 1 && hasKind(before->entries, PhraseKind::Quantity));
    if (!determiners().count(w(i - 1)) && !quantity) return false;
    if (lexicon_.category(words_, i + 1, i + 2)) return true;
    return i + 1 < static_cast<int>(tags_.size()) && tags_[i + 1].tag == WordTag::Noun;
  }

  bool afterMention() const {
    return !items_.empty() &&
           (items_.back().kind == ItemKind::NounPhrase || items_.back().kind == ItemKind::Pronoun);
  }

  // Words standing for objects named before: "both", "each one", "the other one", "all of
  // them", "these" (when no noun follows). The number of words, or 0.
  int pronounPhrase(int i) const {
    static const std::vector<std::vector<std::string>> kPhrases = {{"each", "other"},
                                                                   {"one", "another"},
                                                                   {"each", "of", "them"},
                                                                   {"each", "of", "these"},
                                                                   {"each", "of", "those"},
                                                                   {"all", "of", "them"},
                                                                   {"both", "of", "them"},
                                                                   {"either", "of", "them"},
                                                                   {"one", "of", "them"},
                                                                   {"the", "other", "one"},
                                                                   {"the", "other", "two"},
                                                                   {"each", "one"},
                                                                   {"either", "one"},
                                                                   {"the", "others"},
                                                                   {"the", "other"},
                                                                   {"both"},
                                                                   {"either"},
                                                                   {"these"},
                                                                   {"those"}};
    for (const auto& phrase : kPhrases) {
      const int n = static_cast<int>(phrase.size());
      bool match = true;
      for (int k = 0; k < n && match; ++k) match = w(i + k) == phrase[k];
      // "both of the lamps" is a noun phrase; "both of them" is matched by its own entry.
      const bool of_phrase = w(i + n) == "of" && determiners().count(w(i + n + 1)) > 0;
      if (match && !npAble(i + n, false) && !isDigits(w(i + n)) && !of_phrase) return n;
    }
    return 0;
  }

  bool isAttributeWord(int i) const {
    auto phrase = lexicon_.phraseAt(words_, i);
    return phrase && std::any_of(phrase->entries.begin(), phrase->entries.end(),
                                 [](const PhraseEntry& x) { return isAttributeKind(x.kind); });
  }

  // Can token i be part of a noun phrase's span? `after_noun`: a noun was already taken, so
  // attribute-only words (and spatial look-alikes such as "round") end the span.
  bool npAble(int i, bool after_noun) const {
    if (i >= static_cast<int>(words_.size())) return false;
    const std::string& word = words_[i];
    if (word == "," || isDigits(word)) return false;
    if (functionWords().count(word) && !lexicon_.isCategoryWord(word)) return false;
    const bool category_word = lexicon_.isCategoryWord(word);
    auto phrase = lexicon_.phraseAt(words_, i);
    if (phrase) {
      const auto& entries = phrase->entries;
      // A multi-word fixed phrase starting here ("on top of", "look at") is not a noun.
      const bool attribute = std::any_of(entries.begin(), entries.end(), [](const PhraseEntry& e) {
        return isAttributeKind(e.kind) || e.kind == PhraseKind::SceneType ||
               e.kind == PhraseKind::Part || e.kind == PhraseKind::Ordinal;
      });
      const bool only_attribute =
          std::all_of(entries.begin(), entries.end(), [](const PhraseEntry& e) {
            return isAttributeKind(e.kind) || e.kind == PhraseKind::Ordinal;
          });
      const bool grammar = std::any_of(entries.begin(), entries.end(), [](const PhraseEntry& e) {
        return e.kind == PhraseKind::Pose || e.kind == PhraseKind::Verb ||
               e.kind == PhraseKind::Spatial || e.kind == PhraseKind::Direction ||
               e.kind == PhraseKind::Comparative || e.kind == PhraseKind::Filler;
      });
      // "stands" after a noun is the verb, unless the two words name a category ("tv stand").
      if (category_word && grammar && after_noun)
        return i > 0 && lexicon_.category(words_, i - 1, i + 1).has_value();
      if (category_word) return true;
      if (after_noun && hasKind(entries, PhraseKind::Pose)) return false;  // "books scattered on"
      if (!after_noun && hasKind(entries, PhraseKind::Pose) && participleModifier(i)) return true;
      if (attribute) {
        if (after_noun && only_attribute) return false;
        if (after_noun && hasKind(entries, PhraseKind::Spatial)) return false;
        return true;
      }
      return false;  // spatial, verb, direction, filler...
    }
    if (category_word) return true;
    const WordInfo info = i < static_cast<int>(tags_.size()) ? tags_[i] : WordInfo{};
    switch (info.tag) {
      case WordTag::Noun:
        return true;
      case WordTag::Adjective:
        return !after_noun;
      case WordTag::Unknown:
        return lexicon_.isNoun(word) || !info.known;
      default:
        return false;
    }
  }

  int nounPhrase(int i) {
    const int begin = i;
    NounPhrase np;
    // Determiners.
    while (i < static_cast<int>(words_.size()) && determiners().count(w(i))) {
      const std::string& d = w(i);
      if (d == "the" || d == "this" || d == "that" || d == "these" || d == "those" || d == "my" ||
          d == "your" || d == "our" || d == "its" || d == "their" || d == "his" || d == "her")
        np.definite = true;
      if (d == "all" || d == "each" || d == "every") {
        np.all = true;
        np.definite = true;
        np.each = d != "all";
      }
      if (d == "another" || d == "other") np.definite = false;
      // "each of the two tables", "both of the lamps", "all of the chairs": "of" is no relation.
      if ((d == "each" || d == "both" || d == "all" || d == "every") && w(i + 1) == "of" &&
          determiners().count(w(i + 2)) && w(i + 2) != "of") {
        ++i;
      }
      // "both desks": the two named before, each on its own.
      if (d == "both") {
        np.all = np.definite = np.each = true;
        np.explicit_count = true;
        np.count = Count{2, false};
      }
      ++i;
    }
    // Quantity: words of the lexicon or digits.
    if (isDigits(w(i))) {
      np.explicit_count = true;
      np.count = Count{std::max(1, std::atoi(w(i).c_str())), false};
      ++i;
    } else if (auto phrase = lexicon_.phraseAt(words_, i)) {
      if (const PhraseEntry* q = entryOf(phrase->entries, PhraseKind::Quantity)) {
        // "a" before a non-noun is still the article; "one" alone is a pronoun-like use.
        np.explicit_count = true;
        np.count = q->count;
        i += phrase->length;
      }
    }
    // Span of attribute and noun words.
    const int span_begin = i;
    bool seen_noun = false;
    while (true) {
      while (npAble(i, seen_noun)) {
        if (!attributeOnly(i)) seen_noun = true;
        ++i;
      }
      // "a dark wood, rectangular coffee table", "two sleek, white laptops", "a sleek and white
      // laptop": attributes listed before one noun.
      if (!seen_noun && i > span_begin && (w(i) == "," || w(i) == "and") &&
          (attributeOnly(i + 1) || tagOf(i + 1) == WordTag::Adjective) && npAble(i + 1, false)) {
        ++i;
        continue;
      }
      break;
    }
    const int span_end = i;
    Item item;
    item.kind = ItemKind::NounPhrase;
    item.begin = begin;
    item.end = span_end;
    for (int k = begin; k < span_end; ++k) item.text += (k > begin ? " " : "") + words_[k];
    findHead(span_begin, span_end, np);
    if (!np.explicit_count) {
      if (np.plural) np.count = Count{2, true};
      // "each armchair" with no armchairs named before: at least two of them.
      if (np.each) np.count = Count{2, true};
      // "full of books": many.
      if (!items_.empty() && items_.back().kind == ItemKind::With &&
          items_.back().entry.kind == PhraseKind::Quantity)
        np.count = items_.back().entry.count;
      // "stacked books", "scattered papers": a pile.
      for (const auto& m : np.attributes.modifiers) {
        if ((m == "stacked" || m == "scattered" || m == "piled") && np.count.n < 3)
          np.count = Count{3, true};
      }
    }
    item.np = std::move(np);
    if (span_begin == span_end) {
      // A determiner with nothing after it ("one", "the"): a function word.
      item.kind = ItemKind::Word;
      if (item.np.explicit_count && item.np.count.n == 1 && (w(begin) == "one"))
        item.kind = ItemKind::Pronoun;
    }
    items_.push_back(std::move(item));
    return std::max(span_end, begin + 1);
  }

  // The head: the longest category name ending at the span's end, else a scene-type phrase,
  // else a part noun, wall or floor, else WordNet's hypernyms, else an unknown head.
  void findHead(int b, int e, NounPhrase& np) {
    np.span_begin = b;
    np.head_begin = e;
    if (b >= e) return;
    int head_begin = e;
    for (int start = b; start < e; ++start) {
      if (auto match = lexicon_.category(words_, start, e)) {
        np.category = match->category;
        np.plural = match->plural;
        head_begin = start;
        break;
      }
      // A scene phrase covering [start, e): "living room".
      if (auto phrase = lexicon_.phraseAt(words_, start); phrase && start + phrase->length == e) {
        if (const PhraseEntry* scene = entryOf(phrase->entries, PhraseKind::SceneType)) {
          np.scene_type = scene->value;
          head_begin = start;
          break;
        }
      }
    }
    const std::string& last = w(e - 1);
    if (np.category.empty() && np.scene_type.empty()) {
      head_begin = e - 1;
      if (last == "wall" || last == "walls") {
        np.wall = true;
      } else if (last == "floor" || last == "ground") {
        np.floor = true;
      } else if (auto phrase = lexicon_.phraseAt(words_, e - 1);
                 phrase && hasKind(phrase->entries, PhraseKind::Part)) {
        np.part = true;
      } else if (isAttributeWord(e - 1)) {
        // "red", "dark wood": a colour or material word is no object of its own.
        head_begin = e;
        np.attributes_only = true;
      } else if (auto match = lexicon_.categoryByHypernym(last)) {
        np.category = match->category;
        np.plural = match->plural;
        np.via_hypernym = true;
      } else {
        np.unknown_head = last;
      }
    }
    // The part noun may also be a category ("shelf"): keep the flag for "the X of the Y".
    if (!np.part && head_begin == e - 1) {
      if (auto phrase = lexicon_.phraseAt(words_, e - 1);
          phrase && phrase->length == 1 && hasKind(phrase->entries, PhraseKind::Part))
        np.part = true;
    }
    np.head_begin = head_begin;
    for (int k = head_begin; k < e; ++k)
      np.word += (k > head_begin ? " " : "") + tokens_[k].original;
    // Words before the head: attributes, ordinals, other modifiers.
    for (int k = b; k < head_begin; ++k) {
      if (w(k) == "," || w(k) == "and") continue;
      auto phrase = lexicon_.phraseAt(words_, k);
      bool used = false;
      if (phrase && phrase->length == 1) {
        for (const auto& entry : phrase->entries) {
          if (used) break;
          used = true;
          switch (entry.kind) {
            case PhraseKind::Colour:
              if (np.attributes.colour.empty()) np.attributes.colour = entry.value;
              break;
            case PhraseKind::Material:
              if (np.attributes.material.empty()) np.attributes.material = entry.value;
              break;
            case PhraseKind::Size:
              if (np.attributes.size.empty()) {
                np.attributes.size = entry.value;
                np.attributes.size_word = words_[k];
              }
              break;
            case PhraseKind::Modifier:
              np.attributes.modifiers.push_back(entry.value);
              break;
            case PhraseKind::Ordinal:
              np.ordinal = entry.value;
              break;
            default:
              used = false;
          }
        }
      }
      if (used) continue;
      const WordInfo info = k < static_cast<int>(tags_.size()) ? tags_[k] : WordInfo{};
      if (lexicon_.isCategoryWord(w(k)) || lexicon_.isNoun(w(k)) || info.known) {
        np.attributes.modifiers.push_back(w(k));
      } else {
        np.unknown_modifiers.push_back(k);
      }
    }
  }

  const std::vector<Token>& tokens_;
  const std::vector<WordInfo>& tags_;
  const Lexicon& lexicon_;
  std::vector<std::string> words_;
  std::vector<Item> items_;
};

}  // namespace

bool isFunctionWord(const std::string& word) { return functionWords().count(word) > 0; }

std::vector<Item> chunkSentence(const std::vector<Token>& tokens, const std::vector<WordInfo>& tags,
                                const Lexicon& lexicon) {
  return Chunker(tokens, tags, lexicon).run();
}

}  // namespace generate
