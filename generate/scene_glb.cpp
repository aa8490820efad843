// writeSceneGlb() through kb's glTF document writer (kb/gltf.h), which converts to glTF's axes
// and writes the container; everything here is in the scene's frame. Each mesh is recentred on
// its bottom centre when written. An object is two nodes: one placing it, T(position) R(yaw)
// relative to its support's node, which its own children hang under, and below it one carrying
// the mesh and S(size / mesh size), so that a table's scale never stretches the bowl on it.
#include "generate/scene_glb.h"

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>

#include "generate/atomic_file.h"
#include "generate/credits.h"
#include "generate/scene_instances.h"
#include "kb/gltf.h"

namespace generate {

namespace {

using Json = nlohmann::json;

/// What the page's selection panel shows of an object's model: name, creator, licence.
Json modelExtras(const kb::KnowledgeBase* kb, const std::string& model_id,
                 std::map<std::string, Json>& cache) {
  if (kb == nullptr || model_id.empty()) return nullptr;
  if (auto it = cache.find(model_id); it != cache.end()) return it->second;
  Json extras = nullptr;
  auto record = kb->model(model_id);
  if (record && *record) {
    extras = {{"model_name", (*record)->name}, {"creator", (*record)->creator}, {"license", (*record)->license}};
  }
  cache[model_id] = extras;
  return extras;
}

/// The document's nodes as the phases below build them.
struct SceneNodes {
  std::vector<int> roots;
  int floor = -1, ceiling = -1;
  std::map<int, int> wall;             ///< Polygon edge -> node.
  std::map<std::string, int> object;   ///< Object id -> its placing node.
  std::vector<int> of_object;          ///< Scene object -> its placing node, or -1.
};

/// Phase: meshes, once per model (walls and floor single-sided, facing into the room); the
/// glTF mesh of each instance.
kb::Result<std::vector<int>> addMeshes(kb::GlbDocument& glb, const Scene& scene,
                                       const SceneInstances& placed) {
  std::map<const kb::Mesh*, int> mesh_index;
  std::vector<int> mesh_of_instance(placed.instances.size());
  for (size_t i = 0; i < placed.instances.size(); ++i) {
    const kb::RayInstance& inst = placed.instances[i];
    const int object = placed.object_of_instance[i];
    kb::GlbMeshOptions mesh_options;
    mesh_options.origin = inst.mesh_origin;
    mesh_options.double_sided = object >= 0;
    if (object >= 0) {
      const SceneObject& o = scene.objects[static_cast<size_t>(object)];
      mesh_options.name = o.model_id.empty() ? "box:" + o.category : o.model_id;
    } else {
      const int wall = placed.wall_of_instance[i];
      mesh_options.name = wall >= 0 ? "wall-" + std::to_string(wall) : "floor";
    }
    auto it = mesh_index.find(inst.mesh.get());
    if (it == mesh_index.end()) {
      kb::Result<int> added = glb.addMesh(*inst.mesh, mesh_options);
      if (!added) return added.error();
      it = mesh_index.emplace(inst.mesh.get(), *added).first;
    }
    mesh_of_instance[i] = it->second;
  }
  return mesh_of_instance;
}

/// Phase: the room's nodes (floor and walls in world coordinates, an empty ceiling node).
void addRoomNodes(kb::GlbDocument& glb, const Scene& scene, const SceneInstances& placed,
                  const std::vector<int>& mesh_of_instance, SceneNodes& nodes) {
  for (size_t i = 0; i < placed.instances.size(); ++i) {
    if (placed.object_of_instance[i] >= 0) continue;
    const int wall = placed.wall_of_instance[i];
    kb::GlbNode node;
    node.mesh = mesh_of_instance[i];
    node.name = wall >= 0 ? "wall-" + std::to_string(wall) : "floor";
    node.translation = placed.instances[i].mesh_origin;
    node.extras_json = (wall >= 0 ? Json{{"role", "wall"}, {"wall", wall}} : Json{{"role", "floor"}}).dump();
    const int index = glb.addNode(std::move(node));
    (wall >= 0 ? nodes.wall[wall] : nodes.floor) = index;
    nodes.roots.push_back(index);
  }
  kb::GlbNode ceiling;
  ceiling.name = "ceiling";
  ceiling.translation = kb::Vec3{0, 0, scene.room.height_m};
  ceiling.extras_json = Json{{"role", "ceiling"}}.dump();
  nodes.ceiling = glb.addNode(std::move(ceiling));
  nodes.roots.push_back(nodes.ceiling);
}

/// What a viewer's selection panel shows of an object: its category, model, support and
/// size, and the model's credits.
Json objectExtras(const SceneObject& o, const kb::KnowledgeBase* kb, std::map<std::string, Json>& model_cache) {
  Json extras = {{"category", o.category},
                 {"model_id", o.model_id},
                 {"support", o.support_parent},
                 {"size_m", {o.size_m.x, o.size_m.y, o.size_m.z}}};
  if (!o.label.empty() && o.label != o.category) extras["label"] = o.label;
  if (!o.attributes.empty()) extras["attributes"] = o.attributes;
  if (o.support_surface >= 0) extras["surface"] = o.support_surface;
  if (Json model = modelExtras(kb, o.model_id, model_cache); !model.is_null()) extras.update(model);
  // The scene's own record of the model (it holds without a KB), and the tint chosen.
  if (!o.creator.empty()) extras["creator"] = o.creator;
  if (!o.license.empty()) extras["license"] = o.license;
  if (!o.model_name.empty()) extras["model_name"] = o.model_name;
  if (!o.tint_colour.empty()) extras["tint"] = o.tint_colour;
  return extras;
}

/// Phase: objects, a placing node and a mesh node each (placed in linkObjects()).
void addObjectNodes(kb::GlbDocument& glb, const Scene& scene, const kb::KnowledgeBase* kb,
                    const SceneInstances& placed, const std::vector<int>& mesh_of_instance,
                    SceneNodes& nodes) {
  std::map<std::string, Json> model_cache;
  nodes.of_object.assign(scene.objects.size(), -1);
  for (size_t i = 0; i < placed.instances.size(); ++i) {
    const int object = placed.object_of_instance[i];
    if (object < 0) continue;
    const SceneObject& o = scene.objects[static_cast<size_t>(object)];
    kb::GlbNode mesh_node;
    mesh_node.name = o.id + "-mesh";
    mesh_node.mesh = mesh_of_instance[i];
    mesh_node.scale = placed.instances[i].scale;
    mesh_node.extras_json = Json{{"mesh_of", o.id}}.dump();
    kb::GlbNode node;
    node.name = o.id;
    node.children = {glb.addNode(std::move(mesh_node))};
    node.extras_json = objectExtras(o, kb, model_cache).dump();
    const int index = glb.addNode(std::move(node));
    nodes.object[o.id] = index;
    nodes.of_object[static_cast<size_t>(object)] = index;
  }
}

/// Phase: each object placed relative to its support's node and hung under it.
void linkObjects(kb::GlbDocument& glb, const Scene& scene, SceneNodes& nodes) {
  for (size_t k = 0; k < scene.objects.size(); ++k) {
    const SceneObject& o = scene.objects[k];
    const int index = nodes.of_object[k];
    if (index < 0) continue;
    // The parent's frame: an object's placement, a wall or the floor (world), the ceiling.
    int parent = nodes.floor;
    kb::Vec3 origin{0, 0, 0};
    double parent_yaw = 0;
    if (auto it = nodes.object.find(o.support_parent); it != nodes.object.end() && o.support_parent != o.id) {
      const SceneObject* p = scene.find(o.support_parent);
      parent = it->second, origin = p->position_m, parent_yaw = p->yaw_rad;
    } else if (o.support_parent == "ceiling") {
      parent = nodes.ceiling, origin = {0, 0, scene.room.height_m};
    } else if (o.support_parent == "wall" && nodes.wall.count(o.wall_index)) {
      parent = nodes.wall[o.wall_index];
    }
    const double dx = o.position_m.x - origin.x, dy = o.position_m.y - origin.y;
    const double c = std::cos(-parent_yaw), s = std::sin(-parent_yaw);
    glb.node(index).translation = kb::Vec3{c * dx - s * dy, s * dx + c * dy, o.position_m.z - origin.z};
    glb.node(index).yaw_rad = o.yaw_rad - parent_yaw;
    if (parent < 0) {
      nodes.roots.push_back(index);
    } else {
      glb.node(parent).children.push_back(index);
    }
  }
}

/// Phase: the preview's camera, a node looking at its target.
void addCameraNode(kb::GlbDocument& glb, const Scene& scene, SceneNodes& nodes) {
  const Camera camera = scene.camera.value_or(Camera{});
  kb::GlbCamera preview;
  preview.name = "preview";
  preview.yfov_rad = camera.fov_deg * kb::kPi / 180;
  kb::GlbNode node;
  node.name = "camera";
  node.camera = glb.addCamera(preview);
  node.translation = camera.position;
  node.look_at = camera.target;
  node.look_up = camera.up;
  const kb::Vec3 target = kb::gltfFromCanonical(camera.target);
  node.extras_json = Json{{"target", {target.x, target.y, target.z}}}.dump();
  nodes.roots.push_back(glb.addNode(std::move(node)));
}

}  // namespace

kb::Result<std::string> sceneGlbBytes(const Scene& scene, const kb::KnowledgeBase* kb,
                                      const GlbOptions& options) {
  if (scene.room.polygon.size() < 3) return kb::fail("the scene's room has no polygon");
  ModelMeshCache& cache = options.cache != nullptr ? *options.cache : sharedModelMeshCache();
  InstanceOptions instance_options;  // every wall, no culling
  const SceneInstances placed = sceneInstances(scene, kb, cache, instance_options);
  if (options.warnings != nullptr) {
    options.warnings->insert(options.warnings->end(), placed.warnings.begin(),
                             placed.warnings.end());
  }
  kb::GlbDocument glb("sceneseer generate");
  kb::Result<std::vector<int>> mesh_of_instance = addMeshes(glb, scene, placed);
  if (!mesh_of_instance) return mesh_of_instance.error();
  SceneNodes nodes;
  addRoomNodes(glb, scene, placed, *mesh_of_instance, nodes);
  addObjectNodes(glb, scene, kb, placed, *mesh_of_instance, nodes);
  linkObjects(glb, scene, nodes);
  addCameraNode(glb, scene, nodes);
  const Json extras = {{"format", "sceneseer-scene"},
                       {"id", scene.id},
                       {"text", scene.provenance.text},
                       {"scene_type", scene.scene_type},
                       {"kb", scene.provenance.kb},
                       {"seed", scene.provenance.seed},
                       {"condition", scene.provenance.condition},
                       {"commands", scene.provenance.commands},
                       {"generator", scene.provenance.generator},
                       {"room_height_m", scene.room.height_m},
                       {"up", "+Y (scene +Z); scene (x, y, z) is glTF (x, z, -y); metres"}};
  glb.setCopyright(creditsLine(scene));
  return glb.finish(nodes.roots, "scene", extras.dump());
}

kb::Status writeSceneGlb(const Scene& scene, const kb::KnowledgeBase& kb, const std::string& path,
                         const GlbOptions& options) {
  kb::Result<std::string> bytes = sceneGlbBytes(scene, &kb, options);
  if (!bytes) return bytes.error();
  return writeFileAtomically(path, *bytes);
}

}  // namespace generate
