// Model selection: a model from the KB's library for every planned object.
//
// Candidates come from a keyword query of the library (FTS5 over names, tags, categories,
// colours and materials) restricted to the object's category and everything below it, then
// ranked by how well they honour the object's colour, material, size and other words; one
// is drawn at random among the best ten with the seed, so another seed gives other models.
// Instances of one template object share a model (four chairs around one table look alike).
// A category the library lacks uses the nearest ancestor's models, or a plain stand-in box
// sized from the KB's size prior; both are reported as warnings.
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
