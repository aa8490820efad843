// writeSceneGlb(): the glTF JSON is built with nlohmann_json and the binary chunk by hand (the
// GLB container is a 12-byte header and two padded chunks, which needs no glTF library; the
// tests read the result back with tinygltf). Each mesh is recentred on its bottom centre when
// written, so a node's transform is just T(position) R(yaw about +Y) S(size / mesh size).
#include "generate/scene_glb.h"

#include <cmath>
#include <cstring>
#include <map>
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
  int addMesh(const ModelMesh& mesh, kb::Vec3 origin, const std::string& name) {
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
                            {"material", addMaterial(mesh.materials[m], has_uvs)},
                            {"mode", 4}});
    }
    gltf_["meshes"].push_back({{"name", name}, {"primitives", primitives}});
    return static_cast<int>(gltf_["meshes"].size()) - 1;
  }

  void addNode(Json node) { gltf_["nodes"].push_back(std::move(node)); }
  void setCopyright(const std::string& text) { gltf_["asset"]["copyright"] = text; }

  std::string finish() {
    const size_t nodes = gltf_["nodes"].size();
    Json scene_nodes = Json::array();
    for (size_t i = 0; i < nodes; ++i) scene_nodes.push_back(i);
    gltf_["scenes"] = Json::array({{{"name", "scene"}, {"nodes", scene_nodes}}});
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

  int addMaterial(const MeshMaterial& m, bool has_uvs) {
    Json pbr = {
        {"baseColorFactor", {m.base_colour[0], m.base_colour[1], m.base_colour[2], m.opacity}},
        {"metallicFactor", 0.0},
        {"roughnessFactor", 0.8}};
    if (has_uvs && !m.texture_bytes.empty() &&
        (m.texture_mime == "image/png" || m.texture_mime == "image/jpeg")) {
      pbr["baseColorTexture"] = {{"index", addTexture(m)}};
    }
    Json material = {{"name", m.name}, {"pbrMetallicRoughness", pbr}, {"doubleSided", true}};
    if (m.opacity < 1) material["alphaMode"] = "BLEND";
    gltf_["materials"].push_back(std::move(material));
    return static_cast<int>(gltf_["materials"].size()) - 1;
  }

  int addTexture(const MeshMaterial& m) {
    // The same bytes are embedded once.
    const void* key = m.texture_bytes.data();
    if (auto it = texture_of_.find(key); it != texture_of_.end()) return it->second;
    const int view = addView(m.texture_bytes.data(), m.texture_bytes.size(), 0);
    images_.push_back({{"bufferView", view}, {"mimeType", m.texture_mime}});
    textures_.push_back({{"sampler", 0}, {"source", images_.size() - 1}});
    const int index = static_cast<int>(textures_.size()) - 1;
    texture_of_[key] = index;
    return index;
  }

  Json gltf_;
  Json images_ = Json::array(), textures_ = Json::array();
  std::map<const void*, int> texture_of_;
  std::vector<unsigned char> bin_;
};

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

  GlbBuilder glb;
  std::map<const ModelMesh*, int> mesh_index;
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
      it = mesh_index.emplace(inst.mesh.get(), glb.addMesh(*inst.mesh, inst.mesh_origin, name))
               .first;
    }
    Json node = {{"mesh", it->second}};
    if (object >= 0) {
      const SceneObject& o = scene.objects[static_cast<size_t>(object)];
      node["name"] = o.id;
      node["translation"] = {inst.position.x, inst.position.z, -inst.position.y};
      node["rotation"] = {0.0, std::sin(inst.yaw_rad / 2), 0.0, std::cos(inst.yaw_rad / 2)};
      node["scale"] = {inst.scale.x, inst.scale.z, inst.scale.y};
      node["extras"] = {{"category", o.category}, {"model_id", o.model_id}};
      if (!o.creator.empty()) node["extras"]["creator"] = o.creator;
      if (!o.license.empty()) node["extras"]["license"] = o.license;
      if (!o.model_name.empty()) node["extras"]["model_name"] = o.model_name;
      if (!o.tint_colour.empty()) node["extras"]["tint"] = o.tint_colour;
    } else {
      // Floor and walls are written in world coordinates: their origin is the mesh origin.
      node["name"] = name;
      node["translation"] = {inst.mesh_origin.x, inst.mesh_origin.z, -inst.mesh_origin.y};
    }
    glb.addNode(std::move(node));
  }
  glb.setCopyright(creditsLine(scene));
  return glb.finish();
}

kb::Status writeSceneGlb(const Scene& scene, const kb::KnowledgeBase& kb, const std::string& path,
                         const GlbOptions& options) {
  kb::Result<std::string> bytes = sceneGlbBytes(scene, &kb, options);
  if (!bytes) return bytes.error();
  return writeFileAtomically(path, *bytes);
}

}  // namespace generate
