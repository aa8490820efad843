// Reading the curated taxonomy table (data/taxonomy.tsv) into a kb::Taxonomy.
//
// The file is the project's hand-made category tree. kbuild loads it before any import and
// adds WordNet-derived categories below it; generate falls back on it when there is no KB. One category a line, so that an error can name
// the line and a reviewer can read a change as a diff.
#pragma once

#include <string>

#include "kb/result.h"
#include "kb/taxonomy.h"

namespace kb {

/// Parses taxonomy TSV text. Each non-empty line that does not start with '#' is
/// `category<TAB>parent<TAB>synonyms<TAB>wordnet`: synonyms comma-separated and possibly empty,
/// the WordNet column (lemma.n.N) optional. The root "object" (empty parent) is implicit and
/// may also be listed; parents must come before their children. Every category gets origin
/// "curated". `source_name` names the text in messages. Errors, each as "source:line: ...":
/// a wrong number of columns, an empty name, a duplicate category, an unknown parent, a
/// synonym that already names another category.
kb::Result<kb::Taxonomy> parseTaxonomy(const std::string& text, const std::string& source_name);

/// Reads and parses the file at `tsv_path` (see parseTaxonomy). Error when it cannot be read.
kb::Result<kb::Taxonomy> loadTaxonomyFile(const std::string& tsv_path);

}  // namespace kb
