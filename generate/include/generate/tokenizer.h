// Splitting text into sentences and lower-case words, with the caps that bound parse time.
//
// Sentences end at . ! ? ; and at line breaks between non-empty lines; a period between
// digits ("1.5") is part of a number. Words are runs of letters, digits, apostrophes and
// hyphens; a comma (or colon) is a word of its own (coordination needs it); "'s" is dropped;
// every other character separates words. A parenthesis is a sentence of its own, read after
// the sentence it interrupts. Caps: at most kMaxWordsPerSentence words a sentence, kMaxWords
// a text and kMaxSentences sentences; what lies beyond is not read and the result says so,
// naming the first words dropped. (Long sentences are read whole; the parser splits them at
// list and clause boundaries where it needs shorter pieces.)
#pragma once

#include <string>
#include <vector>

namespace generate {

inline constexpr int kMaxWordsPerSentence = 200;
inline constexpr int kMaxWords = 1000;
inline constexpr int kMaxSentences = 100;

struct Token {
  std::string text;      ///< Lower case.
  std::string original;  ///< As written.
};

struct TokenizedSentence {
  std::vector<Token> tokens;
  std::string text;  ///< The sentence as written (trimmed).
};

struct TokenizedText {
  std::vector<TokenizedSentence> sentences;
  int dropped_words = 0;      ///< Words past the caps, not read.
  std::string first_dropped;  ///< The first of them (up to six), as written.
};

/// Splits `text` (any bytes; non-ASCII bytes separate words) into sentences of tokens,
/// applying the caps. Never fails; empty text gives no sentences.
TokenizedText tokenize(const std::string& text);

}  // namespace generate
