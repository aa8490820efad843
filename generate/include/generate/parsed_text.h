// The result of parsing one text: a scene template from its descriptive sentences, the
// operations of its command sentences, and the words it could not use.
//
// One text may hold both ("There is a desk. Put a lamp on it."): object ids are shared so an
// operation can point at an object the description introduced.
#pragma once

#include <string>
#include <vector>

#include "generate/operation.h"
#include "generate/scene_template.h"

namespace generate {

/// A noun phrase of the text that names a thing, and what became of it: the object it denotes
/// (in the template or in an operation), or nothing, when `unused` reports it.
struct MentionRecord {
  std::string words;  ///< The phrase as written.
  int sentence = 0;   ///< 0-based sentence index.
  int begin = 0;      ///< First word (0-based, within the sentence).
  int end = 0;        ///< One past the last word.
  std::string object_id;  ///< The object it denotes, or empty when reported in `unused`.
};

struct ParsedText {
  SceneTemplate scene;
  std::vector<Operation> operations;
  std::vector<UnusedWord> unused;  ///< Words it could not use, in text order.
  std::vector<std::string> notes;  ///< Non-fatal remarks: truncated input, guessed attachments.
  std::vector<MentionRecord> mentions;  ///< Every noun phrase naming a thing, in text order.
  int sentences = 0;               ///< Number of sentences read.
  int words = 0;                   ///< Number of words read (after the caps).

  /// True when the text was a command (or several) rather than a description.
  bool isCommand() const { return !operations.empty(); }
  /// Looks an id up among template objects, operation targets, references and replacements.
  const ObjectSpec* findObject(const std::string& id) const;
};

}  // namespace generate
