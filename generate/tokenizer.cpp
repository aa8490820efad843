// Sentence and word splitting (see tokenizer.h). One pass over the bytes; the caps are
// applied while splitting so a huge input costs only a scan. A parenthesis opens a sentence of
// its own that is put after the one it interrupts ("two sofas (one is large) with a vase":
// "two sofas with a vase" and "one is large"), so each reads as plain English.
#include "generate/tokenizer.h"

#include <cctype>

namespace generate {

namespace {

bool isWordByte(unsigned char c) { return std::isalnum(c) || c == '\'' || c == '-'; }

class Splitter {
 public:
  TokenizedText run(const std::string& text) {
    const size_t n = text.size();
    for (size_t i = 0; i < n; ++i) {
      const unsigned char c = static_cast<unsigned char>(text[i]);
      const bool digit_dot = c == '.' && !word_.empty() &&
                             std::isdigit(static_cast<unsigned char>(word_.back())) && i + 1 < n &&
                             std::isdigit(static_cast<unsigned char>(text[i + 1]));
      if (isWordByte(c) || digit_dot) {
        word_ += static_cast<char>(c);
        current().text += static_cast<char>(c);
        continue;
      }
      finishWord();
      const bool line_break = c == '\n' && i + 1 < n && text[i + 1] == '\n';
      if (c == '.' || c == '!' || c == '?' || c == ';' || line_break) {
        if (!outer_.empty()) closeParenthesis();
        finishSentence();
        continue;
      }
      if (c == '(' || c == '[') {
        if (outer_.empty()) {
          outer_.push_back(std::move(sentence_));
          sentence_ = TokenizedSentence{};
        }
        continue;
      }
      if (c == ')' || c == ']') {
        if (!outer_.empty()) closeParenthesis();
        continue;
      }
      if (c == ',' || c == ':') comma();
      if (c >= 32 && c < 127) {
        current().text += static_cast<char>(c);
      } else if (!current().text.empty() && current().text.back() != ' ') {
        current().text += ' ';
      }
    }
    finishWord();
    if (!outer_.empty()) closeParenthesis();
    finishSentence();
    return std::move(out_);
  }

 private:
  TokenizedSentence& current() { return sentence_; }

  void finishWord() {
    std::string word = std::move(word_);
    word_.clear();
    // Trim apostrophes and hyphens at the ends; drop a possessive 's.
    while (!word.empty() && (word.back() == '\'' || word.back() == '-')) word.pop_back();
    while (!word.empty() && (word.front() == '\'' || word.front() == '-')) word.erase(word.begin());
    if (word.size() > 2 && word.compare(word.size() - 2, 2, "'s") == 0 && word != "let's")
      word.resize(word.size() - 2);
    if (word.empty()) return;
    if (static_cast<int>(sentence_.tokens.size()) >= kMaxWordsPerSentence || total_ >= kMaxWords) {
      drop(word);
      return;
    }
    std::string lower;
    for (unsigned char c : word) lower += static_cast<char>(std::tolower(c));
    sentence_.tokens.push_back(Token{lower, word});
    ++total_;
  }

  void comma() {
    if (static_cast<int>(sentence_.tokens.size()) >= kMaxWordsPerSentence || total_ >= kMaxWords)
      return;
    if (sentence_.tokens.empty() || sentence_.tokens.back().text != ",")
      sentence_.tokens.push_back(Token{",", ","});
  }

  void drop(const std::string& word) {
    if (out_.dropped_words < 6)
      out_.first_dropped += (out_.first_dropped.empty() ? "" : " ") + word;
    ++out_.dropped_words;
  }

  // The parenthetical becomes a sentence to read after the interrupted one.
  void closeParenthesis() {
    pending_.push_back(std::move(sentence_));
    sentence_ = std::move(outer_.back());
    outer_.pop_back();
  }

  void finishSentence() {
    emit(std::move(sentence_));
    sentence_ = TokenizedSentence{};
    for (auto& p : pending_) emit(std::move(p));
    pending_.clear();
  }

  void emit(TokenizedSentence sentence) {
    auto& tokens = sentence.tokens;
    while (!tokens.empty() && tokens.front().text == ",")
      tokens.erase(tokens.begin());  // leading commas mean nothing
    while (!tokens.empty() && tokens.back().text == ",") tokens.pop_back();
    if (tokens.empty()) return;
    if (static_cast<int>(out_.sentences.size()) >= kMaxSentences) {
      for (const auto& t : tokens) {
        if (t.text != ",") drop(t.original);
      }
      return;
    }
    size_t b = sentence.text.find_first_not_of(" \t\r\n,");
    size_t e = sentence.text.find_last_not_of(" \t\r\n,");
    sentence.text = b == std::string::npos ? "" : sentence.text.substr(b, e - b + 1);
    out_.sentences.push_back(std::move(sentence));
  }

  TokenizedText out_;
  TokenizedSentence sentence_;
  std::vector<TokenizedSentence> outer_;    // the sentence a parenthesis interrupted
  std::vector<TokenizedSentence> pending_;  // parentheticals, read after their sentence
  std::string word_;
  int total_ = 0;
};

}  // namespace

TokenizedText tokenize(const std::string& text) { return Splitter().run(text); }

}  // namespace generate
