// Chunking one sentence: lower-case words into noun phrases and the small closed set of
// other items the extractor reads (spatial phrases, verbs, "with", "and"...).
//
// Private to the generate library. The lexicon decides fixed phrases (longest match) and
// noun-phrase heads (longest category name ending at the phrase's last word); Link Grammar's
// word classes decide the rest (an unknown word used as a noun is a noun phrase head the
// parser must report; an unknown verb ends a noun phrase). Linear in the number of words
// times the longest phrase of the lexicon.
#pragma once

#include <string>
#include <vector>

#include "generate/lexicon.h"
#include "generate/syntax_tagger.h"
#include "generate/tokenizer.h"

namespace generate {

enum class ItemKind {
  NounPhrase,
  Pronoun,
  Spatial,
  With,
  Of,
  And,
  Comma,
  Copula,
  There,
  Pose,
  Verb,
  Direction,
  Comparative,
  Number,
  Relative,  ///< "that is", "which stands": a relative clause about the noun before.
  Word,      ///< A known function word with no role of its own ("for", "by", "than").
  Unknown,   ///< A word the parser does not know.
};

struct NounPhrase {
  std::string category;      ///< Empty when the head is not a known object.
  std::string word;          ///< The head's words as written.
  std::string unknown_head;  ///< The head word when it is no known object.
  int span_begin = 0;        ///< First token after determiners and quantity.
  int head_begin = 0;        ///< First token of the head (== end when there is none).
  bool plural = false;
  bool definite = false;
  bool explicit_count = false;
  bool all = false;   ///< "all the chairs", "each chair"
  bool each = false;  ///< "each chair", "every chair": distributive
  Count count;
  Attributes attributes;
  std::string scene_type;  ///< When the phrase names a room ("the living room").
  bool wall = false;
  bool floor = false;
  bool part = false;    ///< Its head is a part noun ("shelf", "top").
  std::string ordinal;  ///< "2" in "the second shelf".
  bool via_hypernym = false;
  bool attributes_only = false;        ///< Only attribute words ("red" in "the chair is red").
  std::vector<int> unknown_modifiers;  ///< Token indices of modifier words not understood.
};

struct Item {
  ItemKind kind = ItemKind::Word;
  int begin = 0;  ///< First token.
  int end = 0;    ///< One past the last token.
  std::string text;
  PhraseEntry entry;  ///< Spatial, Verb, Direction, Comparative.
  NounPhrase np;      ///< NounPhrase.
  double number = 0;  ///< Number.
};

/// Chunks one sentence. `tags` has one entry per token (all Unknown when there is no parse).
std::vector<Item> chunkSentence(const std::vector<Token>& tokens, const std::vector<WordInfo>& tags,
                                const Lexicon& lexicon);

/// True for words the chunker treats as grammar (determiners, copulas...), never reported.
bool isFunctionWord(const std::string& word);

}  // namespace generate
