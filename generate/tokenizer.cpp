// Sentence and word splitting (see tokenizer.h). One pass over the bytes; the caps are
// applied while splitting so a huge input costs only a scan.
#include "generate/tokenizer.h"

#include <cctype>

namespace generate {

namespace {

bool isWordByte(unsigned char c) { return std::isalnum(c) || c == '\'' || c == '-'; }

void finishWord(std::string& word, TokenizedSentence& sentence, TokenizedText& out, int& total) {
  if (word.empty()) return;
  // Trim apostrophes and hyphens at the ends; drop a possessive 's.
  while (!word.empty() && (word.back() == '\'' || word.back() == '-')) word.pop_back();
  while (!word.empty() && (word.front() == '\'' || word.front() == '-')) word.erase(word.begin());
  if (word.size() > 2 && word.compare(word.size() - 2, 2, "'s") == 0 && word != "let's") word.resize(word.size() - 2);
  if (word.empty()) return;
  if (static_cast<int>(sentence.tokens.size()) >= kMaxWordsPerSentence || total >= kMaxWords) {
    ++out.dropped_words;
  } else {
    std::string lower;
    for (unsigned char c : word) lower += static_cast<char>(std::tolower(c));
    sentence.tokens.push_back(Token{lower, word});
    ++total;
  }
  word.clear();
}

void finishSentence(TokenizedSentence& sentence, TokenizedText& out) {
  // Leading commas mean nothing.
  while (!sentence.tokens.empty() && sentence.tokens.front().text == ",") sentence.tokens.erase(sentence.tokens.begin());
  while (!sentence.tokens.empty() && sentence.tokens.back().text == ",") sentence.tokens.pop_back();
  if (!sentence.tokens.empty()) {
    if (static_cast<int>(out.sentences.size()) < kMaxSentences) {
      out.sentences.push_back(std::move(sentence));
    } else {
      out.dropped_words += static_cast<int>(sentence.tokens.size());
    }
  }
  sentence = TokenizedSentence{};
}

}  // namespace

TokenizedText tokenize(const std::string& text) {
  TokenizedText out;
  TokenizedSentence sentence;
  std::string word;
  std::string raw;
  int total = 0;
  const size_t n = text.size();
  for (size_t i = 0; i < n; ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const bool digit_dot = c == '.' && !word.empty() && std::isdigit(static_cast<unsigned char>(word.back())) &&
                           i + 1 < n && std::isdigit(static_cast<unsigned char>(text[i + 1]));
    if (isWordByte(c) || digit_dot) {
      word += static_cast<char>(c);
      raw += static_cast<char>(c);
      continue;
    }
    finishWord(word, sentence, out, total);
    const bool line_break = c == '\n' && i + 1 < n && text[i + 1] == '\n';
    if (c == '.' || c == '!' || c == '?' || c == ';' || line_break) {
      sentence.text = raw;
      finishSentence(sentence, out);
      raw.clear();
      continue;
    }
    if (c == ',') {
      if (static_cast<int>(sentence.tokens.size()) < kMaxWordsPerSentence && total < kMaxWords) {
        if (sentence.tokens.empty() || sentence.tokens.back().text != ",") sentence.tokens.push_back(Token{",", ","});
      }
    }
    if (c >= 32 && c < 127) {
      raw += static_cast<char>(c);
    } else if (!raw.empty() && raw.back() != ' ') {
      raw += ' ';
    }
  }
  finishWord(word, sentence, out, total);
  sentence.text = raw;
  finishSentence(sentence, out);
  // Trim the recorded sentence texts.
  for (auto& s : out.sentences) {
    size_t b = s.text.find_first_not_of(" \t\r\n");
    size_t e = s.text.find_last_not_of(" \t\r\n");
    s.text = b == std::string::npos ? "" : s.text.substr(b, e - b + 1);
  }
  return out;
}

}  // namespace generate
