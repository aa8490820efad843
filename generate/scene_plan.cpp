// An existing scene turned back into a plan of fixed objects, for editing.
#include "generate/scene_plan.h"

#include <map>

namespace generate {

kb::Result<ScenePlan> planFromScene(const Scene& scene, const kb::KnowledgeBase& kb) {
  ScenePlan plan;
  plan.scene_type = scene.scene_type;
  plan.room = scene.room;
  plan.camera = scene.camera;
  std::map<std::string, int> index;
  for (size_t i = 0; i < scene.objects.size(); ++i) index[scene.objects[i].id] = static_cast<int>(i);
  for (const SceneObject& s : scene.objects) {
    PlannedObject o{};
    o.id = s.id;
    o.category = s.category;
    o.word = s.label.empty() ? s.category : s.label;
    o.model_id = s.model_id;
    o.size_m = s.size_m;
    o.scale = s.scale;
    o.shown_attributes = s.attributes;
    o.tint_colour = s.tint_colour;
    o.tint_material = s.tint_material;
    o.fixed = s.box();
    o.fixed_surface = s.support_surface;
    o.fixed_wall = s.wall_index;
    if (!s.model_id.empty()) {
      auto m = kb.model(s.model_id);
      if (!m) return m.error();
      if (m->has_value()) o.model = m->value();
    }
    if (o.model.id.empty()) {
      // A stand-in, or a model this KB lacks: its box is all there is. The id stays, so that
      // the scene keeps naming its model when it is saved again.
      o.model.category = s.category;
      o.model.size_m = s.size_m;
    }
    if (s.support_parent == "floor") {
      o.support = PlannedSupport::Floor;
    } else if (s.support_parent == "wall") {
      o.support = PlannedSupport::Wall;
    } else if (s.support_parent == "ceiling") {
      o.support = PlannedSupport::Ceiling;
    } else {
      auto parent = index.find(s.support_parent);
      if (parent == index.end()) {
        return kb::fail("object '" + s.id + "' rests on '" + s.support_parent + "', which is not in the scene");
      }
      o.support = PlannedSupport::Object;
      o.parent = parent->second;
    }
    o.support_stated = true;
    plan.objects.push_back(std::move(o));
  }
  return plan;
}

}  // namespace generate
