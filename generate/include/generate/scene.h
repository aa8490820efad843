// generate's names for the scene model, which lives in kb (kb/scene.h): a generated or edited
// scene is the same Scene that kbuild mines and kb/scene_json.h reads and writes.
#pragma once

#include "kb/scene.h"

namespace generate {

using kb::Camera;
using kb::Provenance;
using kb::Room;
using kb::Scene;
using kb::SceneObject;

}  // namespace generate
