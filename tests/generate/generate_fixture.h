// Shared set-up of the generate tests: one lexicon over data/taxonomy.tsv and one parser for
// the whole test binary (Link Grammar's dictionary and WordNet load once per process).
#pragma once

#include "generate/lexicon.h"
#include "generate/text_parser.h"

namespace generate_test {

/// The lexicon over data/taxonomy.tsv and data/lexicon/. Aborts the test binary (a broken
/// fixture is a bug) when the data files cannot be read.
const generate::Lexicon& lexicon();
/// A parser over lexicon(), with Link Grammar.
const generate::TextParser& parser();
/// Parses and returns the regression summary (generate::summarize), or "ERROR: message".
std::string summary(const std::string& text);
/// The same for the text read as a description, as `generate TEXT` reads it: commands fold
/// into the template (generate::foldOperations).
std::string describedSummary(const std::string& text);

}  // namespace generate_test
