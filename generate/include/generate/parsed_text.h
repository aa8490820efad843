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

struct ParsedText {
  SceneTemplate scene;
  std::vector<Operation> operations;
  std::vector<UnusedWord> unused;  ///< Words it could not use, in text order.
  std::vector<std::string> notes;  ///< Non-fatal remarks: truncated input, guessed attachments.
  int sentences = 0;               ///< Number of sentences read.
  int words = 0;                   ///< Number of words read (after the caps).

  /// True when the text was a command (or several) rather than a description.
  bool isCommand() const { return !operations.empty(); }
  /// Looks an id up among template objects, operation targets, references and replacements.
  const ObjectSpec* findObject(const std::string& id) const;
};

}  // namespace generate
