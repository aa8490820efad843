// The text parser: English descriptions and edit commands into a scene template and scene
// operations (SceneSeer's semantic parsing and command parsing steps).
//
// Pipeline per text: tokenize (with caps on words), per sentence Link Grammar word classes
// (syntax_tagger.h), chunking into noun phrases and phrase items with the Lexicon, then a
// deterministic extractor over the items: clauses ("there is X", "X is on Y", fronted "To
// the left of the bed, ..."; imperatives for commands), attachment of spatial phrases (to
// the noun just before; "with" to the phrase's head noun), discourse ("the X" and "it" refer
// back; repeated mentions are one object) and the verb-to-operation table. Deterministic:
// the same text gives the same result. See docs/parser.md.
#pragma once

#include <memory>
#include <string>

#include "generate/lexicon.h"
#include "generate/parsed_text.h"
#include "kb/result.h"

namespace generate {

struct ParserOptions {
  /// Ask Link Grammar for word classes. Without it the parser relies on the lexicon and
  /// WordNet alone (faster, worse at unknown words).
  bool use_syntax = true;
};

class TextParser {
 public:
  /// `lexicon` must outlive the parser. Loads Link Grammar's dictionary on first use (once
  /// per process); when it cannot be loaded the parser works as with use_syntax = false and
  /// says so in every result's notes.
  explicit TextParser(const Lexicon& lexicon, ParserOptions options = {});

  /// Parses a description, commands, or both. Success when at least one object, scene type
  /// or operation was found; the result lists the words it could not use (with near-miss
  /// suggestions) and notes for truncated input. Errors: empty text; text from which nothing
  /// could be used (the message names the words and suggests categories for near misses);
  /// a command that cannot be carried out as asked ("make the chair red": attribute changes
  /// are not operations). Bounded time: see the caps in tokenizer.h. Thread-safe.
  kb::Result<ParsedText> parse(const std::string& text) const;

 private:
  const Lexicon& lexicon_;
  ParserOptions options_;
  const void* tagger_ = nullptr;  // SyntaxTagger, when loaded
};

/// A one-line summary of an object spec: "2 red chair", ">=2 book", "1 small wood table
/// (round)".
std::string describeObject(const ObjectSpec& object);

}  // namespace generate
