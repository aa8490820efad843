// The check of every library model against what the corpora say about its category.
//
// A name is weak evidence: "Lamp" may be a 5 cm ceiling disc, "TV stand" a 3.3 m wall unit,
// a "washbasin" one that hangs 0.45 m up a wall. Once a KB holds both the model library and
// priors mined from corpora, each model is compared with its category:
//   - size: its largest extent must lie in [0.5 x p10, 2 x p90] of the category's corpus size
//     prior (kb::Priors::size, with its backoff), and, for a leaf category the corpus knows
//     itself, its height within [0.2, 5] x the mean height (or 0.1 m of it);
//   - hanging: a model that hangs (a wall piece, or a catalog elevation of 0.3 m or more)
//     needs a category seen on walls or ceilings in at least 20% of its own observations, and
//     a standing one a category seen standing in at least 10% (not checked when the category
//     has fewer than k observations of its own);
//   - side: a standing model whose attachment side the category shows in under 5% of its
//     observations takes the category's usual side.
// A model that fails in the category its name gave is moved to a curated descendant category
// the corpora know whose middle 80% of sizes holds it (the nearest in median size), else kept out: it stays in the KB with
// its verdict but is never selected. Without a corpus prior a model is left unchecked.
#pragma once

#include <string>

#include "kb/model_record.h"
#include "kb/priors.h"
#include "kb/result.h"
#include "kb/taxonomy.h"

namespace kb {
class Database;
}

namespace kbuild {

struct ModelFit {
  std::string category;  ///< The category to use (the named one unless recategorised).
  std::string fit;       ///< "", "ok", "recategorised" or "kept out".
  std::string note;      ///< Why, in words; empty for "ok".
  kb::Side attachment = kb::Side::Bottom;  ///< The side to record (corrected when needed).
};

/// Checks one model (its named_category, or category when that is empty) against the priors.
ModelFit checkModel(const kb::ModelRecord& model, const kb::Priors& priors, const kb::Taxonomy& taxonomy);

struct ModelCheckCounts {
  int ok = 0, recategorised = 0, kept_out = 0, unchecked = 0;
};

/// Runs checkModel over every model of an open KB being written (models and prior tables
/// filled) and stores the verdicts: models.category, fit, fit_note, attachment and the
/// search index's category and lineage. Errors: SQLite failures.
kb::Result<ModelCheckCounts> applyModelChecks(kb::Database& db, const kb::Taxonomy& taxonomy);

}  // namespace kbuild
