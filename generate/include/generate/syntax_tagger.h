// Word classes from Link Grammar, for the words the curated lexicon does not decide.
//
// The extractor reads phrases with the lexicon; Link Grammar (wrapped in
// link_grammar_parser.cpp, the only file that includes its headers) tells it, for the other
// words, whether each is used as a noun, verb, adjective... in this sentence, so that an
// unknown noun ("flurb", "tabel") is reported as a noun it could not use, and a verb it does
// not know ends a noun phrase. The English dictionary is loaded once per process (about
// 150-300 ms) and shared; each call makes its own parse options and sentence, so calls may
// come from several threads. Spell guessing is off and the library's messages are silenced.
#pragma once

#include <string>
#include <vector>

#include "kb/result.h"

namespace generate {

enum class WordTag { Unknown, Noun, Verb, Adjective, Adverb, Preposition, Determiner, Conjunction, Other };

const char* wordTagName(WordTag tag);

/// A word's class in one sentence, and whether the dictionary knows the word (false when
/// Link Grammar only guessed its class from its position, as for "flurb" or "tabel").
struct WordInfo {
  WordTag tag = WordTag::Unknown;
  bool known = false;
};

/// Sentences longer than this are not given to Link Grammar (its cost grows steeply); their
/// words are all Unknown and the extractor relies on the lexicon and WordNet alone.
inline constexpr int kMaxSyntaxWords = 30;

class SyntaxTagger {
 public:
  /// The process-wide tagger; loads the English dictionary on first use. Error (every time)
  /// when the dictionary cannot be loaded: install link-grammar-dictionaries-en.
  static kb::Result<const SyntaxTagger*> instance();

  /// One WordInfo per word of `words` (lower-case words without punctuation other than commas).
  /// Words Link Grammar left unlinked, and all words when there is no linkage within the
  /// time limit (1 s) or the sentence is longer than kMaxSyntaxWords, are Unknown.
  std::vector<WordInfo> tag(const std::vector<std::string>& words) const;

  SyntaxTagger(const SyntaxTagger&) = delete;
  SyntaxTagger& operator=(const SyntaxTagger&) = delete;
  ~SyntaxTagger();

 private:
  SyntaxTagger() = default;
  void* dictionary_ = nullptr;  // Dictionary, opaque here
};

}  // namespace generate
