// writeSceneGlb(): the glTF JSON is built with nlohmann_json and the binary chunk by hand (the
// GLB container is a 12-byte header and two padded chunks, which needs no glTF library; the
// tests read the result back with tinygltf). Each mesh is recentred on its bottom centre when
// written. An object is two nodes: one placing it, T(position) R(yaw about +Y) relative to its
// support's node, which its own children hang under, and below it one carrying the mesh and
// S(size / mesh size), so that a table's scale never stretches the bowl on it.
#include "generate/scene_glb.h"

#include <cmath>
#include <cstring>
#include <array>
#include <functional>
#include <map>
#include <string_view>
#include <nlohmann/json.hpp>

#include "generate/atomic_file.h"
#include "generate/credits.h"
#include "generate/scene_instances.h"

namespace generate {

namespace {

using Json = nlohmann::json;

constexpr int kFloat = 5126, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

class GlbBuilder {
 public:
  GlbBuilder() {
    gltf_["asset"] = {{"version", "2.0"}, {"generator", "sceneseer generate"}};
    gltf_["bufferViews"] = Json::array();
    gltf_["accessors"] = Json::array();
    gltf_["meshes"] = Json::array();
    gltf_["materials"] = Json::array();
    gltf_["nodes"] = Json::array();
  }

  /// Adds a mesh (recentred on `origin`, converted to +Y up) and returns its glTF index.
  int addMesh(const ModelMesh& mesh, kb::Vec3 origin, const std::string& name, bool double_sided) {
    const size_t n = mesh.vertexCount();
    std::vector<float> positions(3 * n), normals;
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (size_t i = 0; i < n; ++i) {
      const float x = static_cast<float>(mesh.positions[3 * i] - origin.x);
      const float y = static_cast<float>(mesh.positions[3 * i + 1] - origin.y);
      const float z = static_cast<float>(mesh.positions[3 * i + 2] - origin.z);
      const float g[3] = {x, z, -y};
      for (size_t c = 0; c < 3; ++c) {
        positions[3 * i + c] = g[c];
        lo[c] = std::min(lo[c], g[c]);
        hi[c] = std::max(hi[c], g[c]);
      }
    }
    if (mesh.normals.size() == 3 * n) {
      normals.resize(3 * n);
      for (size_t i = 0; i < n; ++i) {
        normals[3 * i] = mesh.normals[3 * i];
        normals[3 * i + 1] = mesh.normals[3 * i + 2];
        normals[3 * i + 2] = -mesh.normals[3 * i + 1];
      }
    }
    Json attributes;
    attributes["POSITION"] =
        accessor(addView(positions.data(), positions.size() * 4, kArrayBuffer), kFloat, n, "VEC3",
                 Json::array({lo[0], lo[1], lo[2]}), Json::array({hi[0], hi[1], hi[2]}));
    if (!normals.empty()) {
      attributes["NORMAL"] =
          accessor(addView(normals.data(), normals.size() * 4, kArrayBuffer), kFloat, n, "VEC3");
    }
    const bool has_uvs = mesh.uvs.size() == 2 * n;
    if (has_uvs) {
      attributes["TEXCOORD_0"] =
          accessor(addView(mesh.uvs.data(), mesh.uvs.size() * 4, kArrayBuffer), kFloat, n, "VEC2");
    }

    // One primitive per material.
    Json primitives = Json::array();
    for (size_t m = 0; m < mesh.materials.size(); ++m) {
      std::vector<uint32_t> indices;
      for (size_t t = 0; t < mesh.triangleCount(); ++t) {
        if (mesh.triangle_material[t] != m) continue;
        indices.insert(indices.end(),
                       {mesh.indices[3 * t], mesh.indices[3 * t + 1], mesh.indices[3 * t + 2]});
      }
      if (indices.empty()) continue;
      const int index_accessor =
          accessor(addView(indices.data(), indices.size() * 4, kElementArrayBuffer), kUnsignedInt,
                   indices.size(), "SCALAR");
      primitives.push_back({{"attributes", attributes},
                            {"indices", index_accessor},
                            {"material", addMaterial(mesh.materials[m], has_uvs, double_sided)},
                            {"mode", 4}});
    }
    gltf_["meshes"].push_back({{"name", name}, {"primitives", primitives}});
    return static_cast<int>(gltf_["meshes"].size()) - 1;
  }

  /// Adds a node and returns its index.
  int addNode(Json node) {
    gltf_["nodes"].push_back(std::move(node));
    return static_cast<int>(gltf_["nodes"].size()) - 1;
  }
  Json& node(int index) { return gltf_["nodes"][static_cast<size_t>(index)]; }
  void setCopyright(const std::string& text) { gltf_["asset"]["copyright"] = text; }

  /// Adds a perspective camera and returns its index.
  int addCamera(Json camera) {
    if (!gltf_.contains("cameras")) gltf_["cameras"] = Json::array();
    gltf_["cameras"].push_back(std::move(camera));
    return static_cast<int>(gltf_["cameras"].size()) - 1;
  }

  /// `roots` are the scene's top-level nodes; `extras` the scene's own.
  std::string finish(const std::vector<int>& roots, Json extras) {
    Json scene = {{"name", "scene"}, {"nodes", roots}};
    if (!extras.is_null()) scene["extras"] = std::move(extras);
    gltf_["scenes"] = Json::array({scene});
    gltf_["scene"] = 0;
    if (!images_.empty()) {
      gltf_["images"] = images_;
      gltf_["textures"] = textures_;
      gltf_["samplers"] = Json::array({{{"magFilter", 9729}, {"minFilter", 9987}}});
    }
    while (bin_.size() % 4 != 0) bin_.push_back(0);
    gltf_["buffers"] = Json::array({{{"byteLength", bin_.size()}}});
    std::string json = gltf_.dump();
    while (json.size() % 4 != 0) json.push_back(' ');

    std::string out;
    auto u32 = [&](uint32_t v) {
      for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
    };
    out += "glTF";
    u32(2);
    u32(static_cast<uint32_t>(12 + 8 + json.size() + 8 + bin_.size()));
    u32(static_cast<uint32_t>(json.size()));
    out += "JSON";
    out += json;
    u32(static_cast<uint32_t>(bin_.size()));
    out.append("BIN\0", 4);
    out.append(reinterpret_cast<const char*>(bin_.data()), bin_.size());
    return out;
  }

 private:
  int addView(const void* data, size_t size, int target) {
    while (bin_.size() % 4 != 0) bin_.push_back(0);
    Json view = {{"buffer", 0}, {"byteOffset", bin_.size()}, {"byteLength", size}};
    if (target != 0) view["target"] = target;
    const auto* begin = static_cast<const unsigned char*>(data);
    bin_.insert(bin_.end(), begin, begin + size);
    gltf_["bufferViews"].push_back(std::move(view));
    return static_cast<int>(gltf_["bufferViews"].size()) - 1;
  }

  int accessor(int view, int component, size_t count, const char* type, Json min = nullptr,
               Json max = nullptr) {
    Json a = {{"bufferView", view}, {"componentType", component}, {"count", count}, {"type", type}};
    if (!min.is_null()) a["min"] = std::move(min), a["max"] = std::move(max);
    gltf_["accessors"].push_back(std::move(a));
    return static_cast<int>(gltf_["accessors"].size()) - 1;
  }

  int addMaterial(const MeshMaterial& m, bool has_uvs, bool double_sided) {
    Json pbr = {
        {"baseColorFactor", {m.base_colour[0], m.base_colour[1], m.base_colour[2], m.opacity}},
        {"metallicFactor", 0.0},
        {"roughnessFactor", 0.8}};
    if (has_uvs && !m.texture_bytes.empty() &&
        (m.texture_mime == "image/png" || m.texture_mime == "image/jpeg")) {
      pbr["baseColorTexture"] = {{"index", addTexture(m)}};
    }
    Json material = {{"name", m.name}, {"pbrMetallicRoughness", pbr}, {"doubleSided", double_sided}};
    if (m.opacity < 1) material["alphaMode"] = "BLEND";
    gltf_["materials"].push_back(std::move(material));
    return static_cast<int>(gltf_["materials"].size()) - 1;
  }

  int addTexture(const MeshMaterial& m) {
    // Equal bytes are embedded once, whichever material or model they come from: keyed by a
    // hash of the content, confirmed byte for byte.
    const std::string_view bytes(reinterpret_cast<const char*>(m.texture_bytes.data()),
                                 m.texture_bytes.size());
    std::vector<std::pair<std::string_view, int>>& same = texture_of_[std::hash<std::string_view>{}(bytes)];
    for (const auto& [seen, index] : same) {
      if (seen == bytes) return index;
    }
    const int view = addView(m.texture_bytes.data(), m.texture_bytes.size(), 0);
    images_.push_back({{"bufferView", view}, {"mimeType", m.texture_mime}});
    textures_.push_back({{"sampler", 0}, {"source", images_.size() - 1}});
    const int index = static_cast<int>(textures_.size()) - 1;
    same.push_back({bytes, index});  // the bytes outlive the builder (held by the mesh cache)
    return index;
  }

  Json gltf_;
  Json images_ = Json::array(), textures_ = Json::array();
  std::map<size_t, std::vector<std::pair<std::string_view, int>>> texture_of_;
  std::vector<unsigned char> bin_;
};

/// glTF (+Y up) of a scene point (+Z up).
Json gltfPoint(const kb::Vec3& p) { return Json::array({p.x, p.z, -p.y}); }

/// A unit quaternion (x, y, z, w) of a yaw about glTF's +Y.
Json yawRotation(double yaw_rad) {
  return Json::array({0.0, std::sin(yaw_rad / 2), 0.0, std::cos(yaw_rad / 2)});
}

/// The camera node's rotation: glTF cameras look down their -Z with +Y up, so the columns of
/// the rotation are right, up and -forward (in glTF coordinates).
Json lookRotation(const Camera& camera) {
  auto g = [](const kb::Vec3& v) { return std::array<double, 3>{v.x, v.z, -v.y}; };
  auto normalised = [](std::array<double, 3> v) {
    const double n = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return n > 1e-12 ? std::array<double, 3>{v[0] / n, v[1] / n, v[2] / n} : v;
  };
  auto cross = [](std::array<double, 3> a, std::array<double, 3> b) {
    return std::array<double, 3>{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
  };
  const auto p = g(camera.position), t = g(camera.target);
  const auto f = normalised({t[0] - p[0], t[1] - p[1], t[2] - p[2]});
  auto r = normalised(cross(f, normalised(g(camera.up))));
  if (std::abs(r[0]) + std::abs(r[1]) + std::abs(r[2]) < 1e-9) r = {1, 0, 0};  // looking along up
  const auto u = cross(r, f);
  // m = [r u -f] (columns); quaternion from a rotation matrix.
  const double m00 = r[0], m01 = u[0], m02 = -f[0], m10 = r[1], m11 = u[1], m12 = -f[1], m20 = r[2],
               m21 = u[2], m22 = -f[2];
  double x, y, z, w;
  const double trace = m00 + m11 + m22;
  if (trace > 0) {
    const double s = 0.5 / std::sqrt(trace + 1.0);
    w = 0.25 / s, x = (m21 - m12) * s, y = (m02 - m20) * s, z = (m10 - m01) * s;
  } else if (m00 > m11 && m00 > m22) {
    const double s = 2.0 * std::sqrt(1.0 + m00 - m11 - m22);
    w = (m21 - m12) / s, x = 0.25 * s, y = (m01 + m10) / s, z = (m02 + m20) / s;
  } else if (m11 > m22) {
    const double s = 2.0 * std::sqrt(1.0 + m11 - m00 - m22);
    w = (m02 - m20) / s, x = (m01 + m10) / s, y = 0.25 * s, z = (m12 + m21) / s;
  } else {
    const double s = 2.0 * std::sqrt(1.0 + m22 - m00 - m11);
    w = (m10 - m01) / s, x = (m02 + m20) / s, y = (m12 + m21) / s, z = 0.25 * s;
  }
  const double n = std::sqrt(x * x + y * y + z * z + w * w);
  return Json::array({x / n, y / n, z / n, w / n});
}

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

  // Phase: meshes, once per model (walls and floor single-sided, facing into the room).
  GlbBuilder glb;
  std::map<const ModelMesh*, int> mesh_index;
  std::vector<int> mesh_of_instance(placed.instances.size());
  for (size_t i = 0; i < placed.instances.size(); ++i) {
    const RayInstance& inst = placed.instances[i];
    const int object = placed.object_of_instance[i];
    std::string name;
    if (object >= 0) {
      const SceneObject& o = scene.objects[static_cast<size_t>(object)];
      name = o.model_id.empty() ? "box:" + o.category : o.model_id;
    } else {
      name = placed.wall_of_instance[i] >= 0 ? "wall-" + std::to_string(placed.wall_of_instance[i])
                                             : "floor";
    }
    auto it = mesh_index.find(inst.mesh.get());
    if (it == mesh_index.end()) {
      it = mesh_index.emplace(inst.mesh.get(), glb.addMesh(*inst.mesh, inst.mesh_origin, name, object >= 0))
               .first;
    }
    mesh_of_instance[i] = it->second;
  }

  // Phase: the room's nodes (floor and walls in world coordinates, an empty ceiling node).
  std::vector<int> roots;
  int floor_node = -1, ceiling_node = -1;
  std::map<int, int> wall_node;  // polygon edge -> node
  for (size_t i = 0; i < placed.instances.size(); ++i) {
    if (placed.object_of_instance[i] >= 0) continue;
    const int wall = placed.wall_of_instance[i];
    Json node = {{"mesh", mesh_of_instance[i]},
                 {"name", wall >= 0 ? "wall-" + std::to_string(wall) : "floor"},
                 {"translation", gltfPoint(placed.instances[i].mesh_origin)}};
    node["extras"] = wall >= 0 ? Json{{"role", "wall"}, {"wall", wall}} : Json{{"role", "floor"}};
    const int index = glb.addNode(std::move(node));
    (wall >= 0 ? wall_node[wall] : floor_node) = index;
    roots.push_back(index);
  }
  ceiling_node = glb.addNode({{"name", "ceiling"},
                              {"translation", Json::array({0.0, scene.room.height_m, 0.0})},
                              {"extras", {{"role", "ceiling"}}}});
  roots.push_back(ceiling_node);

  // Phase: objects, each placed relative to its support's node.
  std::map<std::string, int> object_node;
  std::map<std::string, Json> model_cache;
  std::vector<int> node_of_object(scene.objects.size(), -1);
  for (size_t i = 0; i < placed.instances.size(); ++i) {
    const int object = placed.object_of_instance[i];
    if (object < 0) continue;
    const SceneObject& o = scene.objects[static_cast<size_t>(object)];
    const RayInstance& inst = placed.instances[i];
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
    const int mesh_node = glb.addNode({{"name", o.id + "-mesh"},
                                       {"mesh", mesh_of_instance[i]},
                                       {"scale", {inst.scale.x, inst.scale.z, inst.scale.y}},
                                       {"extras", {{"mesh_of", o.id}}}});
    const int index = glb.addNode({{"name", o.id}, {"children", {mesh_node}}, {"extras", extras}});
    object_node[o.id] = index;
    node_of_object[static_cast<size_t>(object)] = index;
  }
  for (size_t k = 0; k < scene.objects.size(); ++k) {
    const SceneObject& o = scene.objects[k];
    const int index = node_of_object[k];
    if (index < 0) continue;
    // The parent's frame: an object's placement, a wall or the floor (world), the ceiling.
    int parent = floor_node;
    kb::Vec3 origin{0, 0, 0};
    double parent_yaw = 0;
    if (auto it = object_node.find(o.support_parent); it != object_node.end() && o.support_parent != o.id) {
      const SceneObject* p = scene.find(o.support_parent);
      parent = it->second, origin = p->position_m, parent_yaw = p->yaw_rad;
    } else if (o.support_parent == "ceiling") {
      parent = ceiling_node, origin = {0, 0, scene.room.height_m};
    } else if (o.support_parent == "wall" && wall_node.count(o.wall_index)) {
      parent = wall_node[o.wall_index];
    }
    const double dx = o.position_m.x - origin.x, dy = o.position_m.y - origin.y;
    const double c = std::cos(-parent_yaw), s = std::sin(-parent_yaw);
    const kb::Vec3 local{c * dx - s * dy, s * dx + c * dy, o.position_m.z - origin.z};
    glb.node(index)["translation"] = gltfPoint(local);
    glb.node(index)["rotation"] = yawRotation(o.yaw_rad - parent_yaw);
    if (parent < 0) {
      roots.push_back(index);
    } else {
      Json& children = glb.node(parent)["children"];
      if (children.is_null()) children = Json::array();
      children.push_back(index);
    }
  }

  // Phase: the preview's camera and the scene's own extras.
  const Camera camera = scene.camera.value_or(Camera{});
  const int camera_index = glb.addCamera({{"type", "perspective"},
                                          {"name", "preview"},
                                          {"perspective",
                                           {{"yfov", camera.fov_deg * 3.14159265358979323846 / 180},
                                            {"aspectRatio", 4.0 / 3.0},
                                            {"znear", 0.05},
                                            {"zfar", 100.0}}}});
  roots.push_back(glb.addNode({{"name", "camera"},
                               {"camera", camera_index},
                               {"translation", gltfPoint(camera.position)},
                               {"rotation", lookRotation(camera)},
                               {"extras", {{"target", gltfPoint(camera.target)}}}}));
  Json extras = {{"format", "sceneseer-scene"},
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
  return glb.finish(roots, std::move(extras));
}

kb::Status writeSceneGlb(const Scene& scene, const kb::KnowledgeBase& kb, const std::string& path,
                         const GlbOptions& options) {
  kb::Result<std::string> bytes = sceneGlbBytes(scene, &kb, options);
  if (!bytes) return bytes.error();
  return writeFileAtomically(path, *bytes);
}

}  // namespace generate
