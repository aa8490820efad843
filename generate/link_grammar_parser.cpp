// The Link Grammar wrapper: the only file that includes <link-grammar/...>.
//
// One Dictionary for the process (created on first use, kept until exit); per call a
// Parse_Options and a Sentence, freed before returning. The first linkage is read back word
// by word and each word's subscript (".n", ".v", ".a"...) becomes a WordTag. Link Grammar may
// split or join words differently from our tokenizer ("next_to" idioms), so its words are
// aligned to ours by their spelling.
#include <link-grammar/link-includes.h>

#include <cstring>
#include <mutex>

#include "generate/syntax_tagger.h"

namespace generate {

namespace {

void silentHandler(lg_errinfo*, void*) {}

// "chairs.n" -> ("chairs", Noun); "flurb[?].n" -> ("flurb", Noun); "[foo]" -> ("foo", Unknown).
struct LinkWord {
  std::string text;
  WordInfo info;
};

LinkWord splitLinkWord(const std::string& word) {
  std::string text = word;
  bool unlinked = false;
  bool guessed = false;
  if (text.size() > 2 && text.front() == '[' && text.back() == ']') {
    text = text.substr(1, text.size() - 2);
    unlinked = true;
  }
  std::string subscript;
  const size_t dot = text.rfind('.');
  if (dot != std::string::npos && dot > 0 && dot + 1 < text.size()) {
    subscript = text.substr(dot + 1);
    text = text.substr(0, dot);
  }
  for (const char* marker : {"[?]", "[~]", "[!]", "[&]"}) {
    const size_t at = text.find(marker);
    if (at != std::string::npos) {
      text.erase(at, std::strlen(marker));
      guessed = true;
    }
  }
  if (unlinked) return {text, WordInfo{WordTag::Unknown, false}};
  WordTag tag = WordTag::Other;
  const auto starts = [&](const char* prefix) { return subscript.rfind(prefix, 0) == 0; };
  if (starts("n") || starts("p") || starts("s") || starts("m") || starts("f") || starts("t")) {
    tag = WordTag::Noun;  // n noun, p plural, s singular, m mass, f/t titles
  } else if (starts("v") || starts("w") || starts("q")) {
    tag = WordTag::Verb;
  } else if (starts("a") || starts("g")) {
    tag = WordTag::Adjective;  // g: gerund modifier "dining"
  } else if (starts("e")) {
    tag = WordTag::Adverb;
  } else if (starts("r") || starts("j-r")) {
    tag = WordTag::Preposition;
  } else if (starts("j")) {
    tag = WordTag::Conjunction;
  } else if (subscript.empty()) {
    // Function words have no subscript: a, the, on, with...
    static const char* kDeterminers[] = {"a", "an", "the", "this", "that", "these", "those", "some", "each", "every"};
    for (const char* d : kDeterminers) {
      if (text == d) tag = WordTag::Determiner;
    }
    if (tag == WordTag::Other) tag = WordTag::Preposition;
  }
  return {text, WordInfo{tag, !guessed}};
}

}  // namespace

const char* wordTagName(WordTag tag) {
  switch (tag) {
    case WordTag::Unknown: return "unknown";
    case WordTag::Noun: return "noun";
    case WordTag::Verb: return "verb";
    case WordTag::Adjective: return "adjective";
    case WordTag::Adverb: return "adverb";
    case WordTag::Preposition: return "preposition";
    case WordTag::Determiner: return "determiner";
    case WordTag::Conjunction: return "conjunction";
    case WordTag::Other: return "other";
  }
  return "other";
}

kb::Result<const SyntaxTagger*> SyntaxTagger::instance() {
  static std::once_flag once;
  static SyntaxTagger* tagger = nullptr;
  std::call_once(once, [] {
    lg_error_set_handler(silentHandler, nullptr);
    Dictionary dictionary = dictionary_create_lang("en");
    if (dictionary) {
      tagger = new SyntaxTagger();
      tagger->dictionary_ = dictionary;
    }
  });
  if (!tagger) return kb::fail("Link Grammar: cannot load the English dictionary (install link-grammar-dictionaries-en)");
  return const_cast<const SyntaxTagger*>(tagger);
}

SyntaxTagger::~SyntaxTagger() {
  if (dictionary_) dictionary_delete(static_cast<Dictionary>(dictionary_));
}

std::vector<WordInfo> SyntaxTagger::tag(const std::vector<std::string>& words) const {
  std::vector<WordInfo> tags(words.size());
  if (words.empty() || static_cast<int>(words.size()) > kMaxSyntaxWords || !dictionary_) return tags;
  std::string text;
  for (const auto& word : words) {
    if (!text.empty()) text += ' ';
    text += word;
  }
  // A final period: without it the English dictionary often finds no complete linkage and
  // the retry with unlinked words costs several times more.
  text += " .";
  Parse_Options options = parse_options_create();
  parse_options_set_spell_guess(options, 0);
  parse_options_set_linkage_limit(options, 1);
  parse_options_set_max_parse_time(options, 1);
  parse_options_set_verbosity(options, 0);
  parse_options_set_display_morphology(options, 0);
  Sentence sentence = sentence_create(text.c_str(), static_cast<Dictionary>(dictionary_));
  if (!sentence) {
    parse_options_delete(options);
    return tags;
  }
  int found = sentence_parse(sentence, options);
  if (found <= 0) {
    // Allow unlinked words (null links) and try again.
    parse_options_set_min_null_count(options, 1);
    parse_options_set_max_null_count(options, sentence_length(sentence));
    found = sentence_parse(sentence, options);
  }
  if (found > 0) {
    Linkage linkage = linkage_create(0, sentence, options);
    if (linkage) {
      size_t next = 0;  // our next word to align
      const size_t count = linkage_get_num_words(linkage);
      for (size_t w = 0; w < count && next < words.size(); ++w) {
        const char* raw = linkage_get_word(linkage, w);
        if (!raw) continue;
        auto [spelling, tag] = splitLinkWord(raw);
        if (spelling == "LEFT-WALL" || spelling == "RIGHT-WALL" || spelling.empty()) continue;
        // Idioms come as "next_to": each part is one of our words.
        size_t start = 0;
        while (start <= spelling.size() && next < words.size()) {
          size_t end = spelling.find('_', start);
          std::string part = spelling.substr(start, end == std::string::npos ? std::string::npos : end - start);
          if (part == words[next]) {
            tags[next++] = tag;
          } else if (!part.empty() && words[next].rfind(part, 0) == 0) {
            // Link Grammar split our word ("don't"): the first piece tags it.
            tags[next] = tag;
          } else if (!part.empty() && next + 1 < words.size() && words[next + 1] == part) {
            ++next;  // a word it dropped
            tags[next++] = tag;
          }
          if (end == std::string::npos) break;
          start = end + 1;
        }
      }
      linkage_delete(linkage);
    }
  }
  sentence_delete(sentence);
  parse_options_delete(options);
  return tags;
}

}  // namespace generate
