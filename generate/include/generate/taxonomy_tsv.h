// Reading a taxonomy table (the format of data/taxonomy.tsv) for when no KB is at hand.
//
// The KB's taxonomy is the normal source (kb::KnowledgeBase::taxonomy(), which also holds
// the WordNet-derived categories of the import); this reader lets `generate parse` and the
// tests work from the curated table alone. generate does not depend on kbuild, whose loader
// checks more (duplicate synonyms); this one is lenient: a synonym that names another
// category is skipped.
#pragma once

#include <string>

#include "kb/result.h"
#include "kb/taxonomy.h"

namespace generate {

/// Parses `category<TAB>parent<TAB>synonyms<TAB>wordnet` lines (# comments and blank lines
/// ignored; parents before children; "object" is implicit). Errors name "path:line".
kb::Result<kb::Taxonomy> readTaxonomyTsv(const std::string& path);

}  // namespace generate
