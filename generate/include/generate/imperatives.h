// Imperatives read as a description: what "Put a lamp on the desk" asks for, stated about the
// scene to be made, so that `generate TEXT` takes commands, alone or mixed with declarative
// sentences ("There is a desk with two monitors. Put a mouse on the desk."), while the editor
// keeps them as operations on an existing scene.
//
// The parser reads a command the same way in both places (an Operation, docs/command_language.md);
// this step folds the operations of one parse into its template, in text order.
#pragma once

#include "generate/parsed_text.h"

namespace generate {

/// Folds every operation of `parsed` into its template and returns the result, which has no
/// operations:
/// - insert adds its targets, the objects its constraints name and the constraints;
/// - move adds its targets when they are new, and its constraints replace what the template
///   said about where they stand (a direction alone, "to the left", says nothing and is noted);
/// - scale sets the size word (bigger: big, smaller: small); replace changes the object into
///   the replacement; remove takes the object and its constraints out;
/// - select and look_at add their targets when the template lacks them.
/// One note names each command so read. Objects keep their ids; the template stays in order of
/// first mention.
ParsedText foldOperations(ParsedText parsed);

}  // namespace generate
