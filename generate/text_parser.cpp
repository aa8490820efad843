// The text parser's pipeline (see text_parser.h): tokenize, tag each sentence with Link
// Grammar's word classes, chunk it into items, and let one Extractor (extractor.h) read every
// sentence into the result; then decide whether the text gave anything usable.
#include "generate/text_parser.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cctype>
#include <cstdlib>
#include <set>
#include <sstream>

#include "chunker.h"
#include "extractor.h"
#include "generate/syntax_tagger.h"
#include "generate/tokenizer.h"

namespace generate {

namespace {

// Link Grammar's word classes for one sentence. It does not need the commas, and a long
// sentence is given to it in pieces of at most kMaxSyntaxWords words cut at list and clause
// boundaries (commas, then "and"), so a long list is tagged like several short ones.
std::vector<WordInfo> tagSentence(const SyntaxTagger& tagger, const std::vector<Token>& tokens) {
  std::vector<WordInfo> tags(tokens.size());
  std::vector<int> piece;  // token indices
  const auto flush = [&] {
    std::vector<std::string> words;
    for (int k : piece) words.push_back(tokens[k].text);
    const auto piece_tags = tagger.tag(words);
    for (size_t k = 0; k < piece_tags.size(); ++k) tags[piece[k]] = piece_tags[k];
    piece.clear();
  };
  // Segments: runs between commas.
  std::vector<std::vector<int>> segments(1);
  for (int k = 0; k < static_cast<int>(tokens.size()); ++k) {
    if (tokens[k].text == ",") {
      if (!segments.back().empty()) segments.emplace_back();
      continue;
    }
    segments.back().push_back(k);
  }
  for (const auto& segment : segments) {
    if (piece.size() + segment.size() > static_cast<size_t>(kMaxSyntaxWords)) flush();
    for (int k : segment) {
      // A segment too long by itself is cut before an "and", else where it must be.
      if (piece.size() >= static_cast<size_t>(kMaxSyntaxWords) ||
          (piece.size() > static_cast<size_t>(kMaxSyntaxWords) / 2 && tokens[k].text == "and"))
        flush();
      piece.push_back(k);
    }
  }
  if (!piece.empty()) flush();
  return tags;
}

// Is this word one nobody knows, so perhaps misspelt? Not a grammar word, number, lexicon
// word, taxonomy word or WordNet noun, and unknown to Link Grammar's dictionary when it tagged
// the sentence ("center", "sleek" and "tucked" are English: never corrected).
bool mayBeMisspelt(const std::string& word, const WordInfo& tag, bool tagged, const Lexicon& lexicon) {
  if (word.size() < 3 || word == "," || std::isdigit(static_cast<unsigned char>(word[0])) || isFunctionWord(word))
    return false;
  if ((tagged && tag.known) || lexicon.isCategoryWord(word) || lexicon.isNoun(word)) return false;
  return !lexicon.phraseAt({word}, 0);
}

// An English word that is a typo here: "dinning table" is no name, "dining table" is one. Only
// for words the lexicon does not know, corrected to make a name with the next word.
bool misspeltInName(const std::vector<Token>& tokens, size_t k, const Lexicon& lexicon) {
  const std::string& word = tokens[k].text;
  if (k + 1 >= tokens.size() || word.size() < 4 || isFunctionWord(word) || lexicon.isCategoryWord(word) ||
      lexicon.phraseAt({word}, 0) || lexicon.category({word, tokens[k + 1].text}, 0, 2)) {
    return false;
  }
  auto fixed = lexicon.correction(word);
  if (!fixed) return false;
  auto name = lexicon.category({*fixed, tokens[k + 1].text}, 0, 2);
  return name && name->length == 2;
}

// Corrects the words of a sentence that are within reach of exactly one lexicon noun or
// adjective ("tabel" -> "table"), with a note for each. Returns whether any was corrected.
bool correctSpelling(std::vector<Token>& tokens, const std::vector<WordInfo>& tags, bool tagged,
                     const Lexicon& lexicon, std::vector<std::string>& notes) {
  bool any = false;
  for (size_t k = 0; k < tokens.size(); ++k) {
    if (!mayBeMisspelt(tokens[k].text, tags[k], tagged, lexicon) && !misspeltInName(tokens, k, lexicon)) continue;
    if (auto fixed = lexicon.correction(tokens[k].text)) {
      notes.push_back("read '" + tokens[k].original + "' as '" + *fixed + "' (spelling)");
      tokens[k].text = *fixed;
      any = true;
    }
  }
  return any;
}

}  // namespace

TextParser::TextParser(const Lexicon& lexicon, ParserOptions options)
    : lexicon_(lexicon), options_(options) {
  if (options_.use_syntax) {
    auto tagger = SyntaxTagger::instance();
    if (tagger) tagger_ = *tagger;
  }
}

kb::Result<ParsedText> TextParser::parse(const std::string& text) const {
  const TokenizedText tokenized = tokenize(text);
  if (tokenized.sentences.empty()) return kb::fail("empty text: there is nothing to parse");
  ParsedText out;
  if (options_.use_syntax && !tagger_)
    out.notes.push_back("Link Grammar is not available; parsed with the lexicon only");
  if (tokenized.dropped_words > 0) {
    out.notes.push_back(
        "input too long: " + std::to_string(tokenized.dropped_words) + " words past the limits (" +
        std::to_string(kMaxWordsPerSentence) + " a sentence, " + std::to_string(kMaxWords) +
        " in all, " + std::to_string(kMaxSentences) + " sentences) were not read, from '" +
        tokenized.first_dropped + (tokenized.dropped_words > 6 ? " ..." : "") + "'");
  }
  Extractor extractor(lexicon_, out);
  std::string error;
  int index = 0;
  for (auto sentence : tokenized.sentences) {
    std::vector<WordInfo> tags(sentence.tokens.size());
    const auto* tagger = static_cast<const SyntaxTagger*>(tagger_);
    if (tagger) tags = tagSentence(*tagger, sentence.tokens);
    if (correctSpelling(sentence.tokens, tags, tagger != nullptr, lexicon_, out.notes) && tagger)
      tags = tagSentence(*tagger, sentence.tokens);
    auto items = chunkSentence(sentence.tokens, tags, lexicon_);
    if (std::getenv("SCENESEER_DEBUG_ITEMS")) {
      for (const auto& item : items)
        std::fprintf(stderr, "[%d %s '%s' cat=%s]\n", static_cast<int>(item.kind),
                     item.np.scene_type.c_str(), item.text.c_str(), item.np.category.c_str());
    }
    std::string message = extractor.sentence(sentence.tokens, std::move(items), index);
    if (!message.empty() && error.empty()) error = message;
    out.words += static_cast<int>(sentence.tokens.size());
    ++index;
  }
  out.sentences = index;
  extractor.finish();
  if (!error.empty()) return kb::fail(error);
  if (out.scene.objects.empty() && out.scene.scene_type.empty() && out.operations.empty()) {
    std::string message = "no object found in the text";
    if (!out.unused.empty()) {
      message += "; words it could not use:";
      for (size_t k = 0; k < out.unused.size(); ++k) {
        const auto& u = out.unused[k];
        message += (k ? ", '" : " '") + u.word + "'";
        if (!u.suggestions.empty()) {
          message += " (did you mean ";
          for (size_t s = 0; s < u.suggestions.size(); ++s)
            message += (s ? " or " : "") + u.suggestions[s];
          message += "?)";
        }
      }
    }
    return kb::fail(message);
  }
  return out;
}

std::string describeObject(const ObjectSpec& object) {
  std::string out = (object.count.at_least ? ">=" : "") + std::to_string(object.count.n);
  for (const std::string* part :
       {&object.attributes.size, &object.attributes.colour, &object.attributes.material}) {
    if (!part->empty()) out += " " + *part;
  }
  out += " " + (object.category.empty() ? "(selection)" : object.category);
  if (!object.attributes.modifiers.empty()) {
    out += " (";
    for (size_t k = 0; k < object.attributes.modifiers.size(); ++k)
      out += (k ? ", " : "") + object.attributes.modifiers[k];
    out += ")";
  }
  if (!object.contents.empty()) out += " of " + object.contents;
  if (!object.region.empty()) out += " @" + object.region;
  return out;
}

}  // namespace generate
