// Edit commands as people say them, before the parser: one line split into its commands
// ("add a lamp and move the chair to the left"), everyday phrasings rewritten to the command
// language's ("30 cm to the right" -> "to the right by 30 cm", "one of the chairs" -> "a
// chair", "the left lamp" -> "the lamp on the left", "a round one" -> "a round coffee table"),
// and the commands the parser has no operation for read here: turning by an angle ("rotate the
// table by 90 degrees", "a quarter turn", "turn it around"), colour and material ("paint the
// sofa blue", "make the table wooden") and clearing a surface ("remove everything on the
// desk"). Pure text functions: no scene, no KB.
#pragma once
#include <optional>
#include <string>
#include <vector>

namespace generate {

/// One command of a line.
struct EditClause {
  enum class Kind {
    Parsed,    ///< For the parser (after rewriting).
    Turn,      ///< Turn `object` by turn_deg (counter-clockwise from above).
    Recolour,  ///< Give `object` the colour or material `word` (checked by the caller).
    ClearOn,   ///< Remove what rests on `object`.
    Refused,   ///< Cannot be done as said; `message` says what would work.
  };
  Kind kind = Kind::Parsed;
  std::string text;    ///< The command, rewritten for the parser when Parsed.
  std::string object;  ///< The object phrase ("the coffee table") for the other kinds.
  double turn_deg = 0;
  std::string word;     ///< Recolour: the colour or material word as written ("wooden").
  std::string message;  ///< Refused: why, and a phrasing that works.
};

/// Splits a line at ". ", "; ", ", then", "and then", "then" and at "and" or "," followed by a
/// command verb ("add a lamp and move the chair" is two; "between the sofa and the wall" is
/// one). Lower-cased and trimmed; "please" and "can you" dropped.
std::vector<std::string> splitCommands(const std::string& line);

/// Rewrites everyday phrasings of one command to the command language (see the file comment).
std::string rewritePhrasing(const std::string& command);

/// Reads one command (already split, lower case): a Turn, Recolour, ClearOn or Refused clause
/// when it is one of those, else a Parsed clause holding rewritePhrasing(command).
EditClause readClause(const std::string& command);

}  // namespace generate
