// Lookups on a scene (kb/scene.h).
#include "kb/scene.h"

namespace kb {

const SceneObject* Scene::find(const std::string& object_id) const {
  for (const SceneObject& o : objects) {
    if (o.id == object_id) return &o;
  }
  return nullptr;
}

SceneObject* Scene::find(const std::string& object_id) {
  for (SceneObject& o : objects) {
    if (o.id == object_id) return &o;
  }
  return nullptr;
}

}  // namespace kb
