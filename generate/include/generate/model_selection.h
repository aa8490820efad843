// Model selection: a model from the KB's library for every planned object.
//
// Candidates come from a keyword query of the library (FTS5 over names, tags, categories,
// colours and materials) restricted to the object's category and everything below it
// (kept-out models never), then ranked by how well they honour the object's colour,
// material, size and other words, and by context: a hung model only for walls and ceilings,
// the model category's own support prior for where the object goes (a table lamp on a
// nightstand, a floor lamp on the floor), how usual its category is in the scene type (a
// kitchen sink in a kitchen), whether it holds its children and fits its parent, and a small
// preference for the catalogue of related objects (table and chairs of one set). One is
// drawn at random among the best ten, never more than a point below the best, with the
// seed. Objects of one category, attributes and support share one model in a scene (four
// matching chairs). A category the library lacks uses its parent's models of the category's
// size, or a plain stand-in box sized from the KB's size prior; both are warnings.
//
// Afterwards: a colour or material no candidate shows is applied as a tint; a size word the
// model misses scales the axes it means ("long": the length; "tall": the height; "big":
// all, or only the footprint where the height serves a use) within the corpus range; and
// the object records only the attributes it really shows.
#pragma once

#include <random>

#include "generate/scene_plan.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

struct ModelSelectionOptions {
  int top_k = 10;  ///< Draw among this many best candidates.
};

kb::Status selectModels(ScenePlan& plan, const kb::KnowledgeBase& kb, const ModelSelectionOptions& options,
                        std::mt19937_64& rng);

/// How well a model honours the attributes (higher is better; 0 for nothing in particular).
double attributeScore(const kb::ModelRecord& model, const Attributes& attributes, const kb::KnowledgeBase& kb);

}  // namespace generate
