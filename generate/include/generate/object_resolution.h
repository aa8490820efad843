// Object resolution: which instances of a scene a command's description means ("the lamp",
// "the red chair", "the furniture", "the chair on the right of the table", "it").
//
// A description matches an instance by category (the instance's category is the described one
// or below it in the taxonomy, so "the furniture" covers sofas and tables and "the lamp" a desk
// lamp; when nothing is below it, a broader instance category is accepted: "the desk lamp" for
// a plain lamp), by the word the user wrote (its label), then by attributes (colour and
// material from the instance's attributes and its model's analysed colours and materials).
// Constraints on the described object are judged with the metrics.md predicates (view-centric
// for left and right). The ambiguity rule, stated once: a plural description (or a mass noun,
// "the furniture") takes every match; a singular one with several matches takes the best match of
// its relations when it has some, else the one already selected when exactly one is, else it is
// ambiguous and the candidates are named.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "generate/parsed_text.h"
#include "generate/scene.h"
#include "generate/scene_geometry.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

/// What resolution needs from the editor. All references must outlive the call.
struct ResolutionContext {
  const Scene& scene;
  const SceneGeometry& geometry;  ///< Of `scene`.
  const kb::KnowledgeBase& kb;
  const std::vector<std::string>& selection;  ///< Current selection (for "it").
  /// Parse ids already bound to scene ids by earlier operations of the same command.
  const std::map<std::string, std::vector<std::string>>& bound;
};

struct Resolution {
  std::vector<std::string> ids;  ///< Scene ids, best first.
  std::string note;              ///< How an ambiguity was settled, or empty.
};

/// True when an instance of `instance_category` answers to `described` ("desk lamp" answers to
/// "lamp"; "couch" is the taxonomy's synonym and arrives here as "sofa").
bool categoryAnswers(const kb::Taxonomy& taxonomy, const std::string& instance_category,
                     const std::string& described);

/// The instances `spec` means, judged with the constraints of `constraints` whose first object
/// is spec.id (other objects of those constraints are looked up in `parsed` and resolved
/// without constraints). An empty category means the selection. Errors, each in words: no
/// match (naming what the scene has of that kind), ambiguity (naming the candidates), nothing
/// selected for "it".
kb::Result<Resolution> resolveObject(const ObjectSpec& spec,
                                     const std::vector<Constraint>& constraints,
                                     const ParsedText& parsed, const ResolutionContext& context);

}  // namespace generate
