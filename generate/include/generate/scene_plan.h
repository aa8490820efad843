// The completed template: every object instance the scene will hold, with its support parent,
// its model and the constraints it takes part in, before positions are chosen.
//
// Inference (inference.h) turns a SceneTemplate into a plan, model selection
// (model_selection.h) fills in models and sizes, and layout (layout.h) turns the plan into a
// Scene. Indices refer to ScenePlan::objects.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "generate/scene.h"
#include "generate/scene_template.h"
#include "kb/knowledge_base.h"
#include "kb/model_record.h"
#include "kb/result.h"

namespace generate {

enum class PlannedSupport { Floor, Wall, Ceiling, Object };

struct PlannedObject {
  std::string spec_id;   ///< The template object this instance realises ("o2"), or "" if inferred.
  std::string category;
  std::string word;      ///< As written, for the label.
  Attributes attributes;
  bool inferred = false; ///< Added by inference (a plate under a cake, a bed in a bedroom).
  std::string region;    ///< "corner", "center" or "".

  PlannedSupport support = PlannedSupport::Floor;
  int parent = -1;       ///< Index of the supporting object when support == Object.
  bool support_stated = false;  ///< The text said where it rests.

  // Filled by model selection.
  std::string model_id;  ///< Empty for a stand-in box.
  kb::ModelRecord model; ///< The selected model (size, surfaces, front), or a stand-in's size.
  kb::Vec3 size_m;       ///< Extent after scaling (per axis: "a long table" grows in length).
  double scale = 1;      ///< The geometric mean of the per-axis factors (informative).
  /// Tints where no model shows the colour or material asked for (appearance.h): the colour
  /// word and the material word applied, "" for none.
  std::string tint_colour, tint_material;
  /// The attribute words the object really shows (model colours and materials, tints, size
  /// met, modifiers matched); only these are written to the scene.
  std::vector<std::string> shown_attributes;

  // Set for objects of an existing scene that layout must keep where they are (editing).
  std::string id;                         ///< Keep this scene id ("" for new objects).
  std::optional<kb::OrientedBox> fixed;   ///< Keep this placement.
  int fixed_surface = -1, fixed_wall = -1;
};

/// A constraint between planned instances (b < 0 for against_wall and on_wall).
struct PlannedConstraint {
  Relation relation = Relation::Near;
  int a = -1, b = -1;
  bool stated = true;   ///< From the text (false: added by inference, e.g. chairs around a table).
  /// For "around" and similar group relations: every instance of a's template object.
  std::vector<int> group;
};

struct ScenePlan {
  std::string scene_type;
  bool scene_type_inferred = false;
  std::vector<PlannedObject> objects;
  std::vector<PlannedConstraint> constraints;
  std::vector<std::string> warnings;
  std::optional<Room> room;      ///< Use this room instead of sizing one (editing).
  std::optional<Camera> camera;  ///< Use this camera for left and right (editing).
};

/// An existing scene as a plan whose objects are all fixed where they are, with their models
/// read from the KB (objects without a model keep their size as a stand-in box), its room and
/// camera: the starting point of an edit. Errors: a support parent id that names no object,
/// KB failures.
kb::Result<ScenePlan> planFromScene(const Scene& scene, const kb::KnowledgeBase& kb);

}  // namespace generate
