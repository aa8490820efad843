// The model-mesh cache over kb's model-store codec (kb/gltf.h), the stand-in box and its
// category colours.
#include "generate/model_mesh.h"

#include <cmath>
#include <filesystem>

#include "kb/gltf.h"

namespace generate {

kb::Mesh unitBoxMesh(std::array<float, 3> colour) {
  kb::Mesh m;
  // Six faces, four vertices each, so that every face has its own normal.
  const float faces[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const auto& n : faces) {
    // Two axes spanning the face, chosen so that (u x v) = n.
    float u[3], v[3];
    if (n[0] != 0) {
      u[0] = 0, u[1] = n[0], u[2] = 0, v[0] = 0, v[1] = 0, v[2] = 1;
    } else if (n[1] != 0) {
      u[0] = -n[1], u[1] = 0, u[2] = 0, v[0] = 0, v[1] = 0, v[2] = 1;
    } else {
      u[0] = 1, u[1] = 0, u[2] = 0, v[0] = 0, v[1] = n[2], v[2] = 0;
    }
    const uint32_t base = static_cast<uint32_t>(m.vertexCount());
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& c : corners) {
      const float p[3] = {0.5f * (n[0] + c[0] * u[0] + c[1] * v[0]),
                          0.5f * (n[1] + c[0] * u[1] + c[1] * v[1]),
                          0.5f * (n[2] + c[0] * u[2] + c[1] * v[2]) + 0.5f};
      m.positions.insert(m.positions.end(), {p[0], p[1], p[2]});
      m.normals.insert(m.normals.end(), {n[0], n[1], n[2]});
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    m.triangle_material.insert(m.triangle_material.end(), {0, 0});
  }
  kb::Material material;
  material.name = "stand-in";
  material.base_colour = colour;
  m.materials.push_back(material);
  return m;
}

std::array<float, 3> categoryColour(const std::string& category) {
  // FNV-1a of the name picks a hue; saturation and value stay muted.
  uint32_t h = 2166136261u;
  for (const char c : category) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
  const double hue = (h % 360) / 60.0, s = 0.35, v = 0.75;
  const double c = v * s, x = c * (1 - std::abs(std::fmod(hue, 2.0) - 1)), m = v - c;
  double r = 0, g = 0, b = 0;
  switch (static_cast<int>(hue)) {
    case 0:
      r = c, g = x;
      break;
    case 1:
      r = x, g = c;
      break;
    case 2:
      g = c, b = x;
      break;
    case 3:
      g = x, b = c;
      break;
    case 4:
      r = x, b = c;
      break;
    default:
      r = c, b = x;
      break;
  }
  return {static_cast<float>(r + m), static_cast<float>(g + m), static_cast<float>(b + m)};
}

kb::Result<std::shared_ptr<const kb::Mesh>> ModelMeshCache::get(const kb::KnowledgeBase& kb,
                                                                 const std::string& model_id) {
  return load(kb, model_id, /*collision=*/false);
}

kb::Result<std::shared_ptr<const kb::Mesh>> ModelMeshCache::collisionMesh(
    const kb::KnowledgeBase& kb, const std::string& model_id) {
  // Without a collision mesh of its own a model collides by its full mesh: the same entry.
  kb::Result<std::optional<kb::ModelRecord>> record = kb.model(model_id);
  const bool own = record && *record && !(*record)->collision_mesh_path.empty();
  return load(kb, model_id, /*collision=*/own);
}

kb::Result<std::shared_ptr<const kb::Mesh>> ModelMeshCache::load(const kb::KnowledgeBase& kb,
                                                                  const std::string& model_id,
                                                                  bool collision) {
  const std::string key = kb.path() + "\n" + model_id + (collision ? "\ncollision" : "");
  std::lock_guard<std::mutex> lock(mutex_);
  if (auto it = meshes_.find(key); it != meshes_.end()) return it->second;
  kb::Result<std::optional<kb::ModelRecord>> record = kb.model(model_id);
  if (!record) return record.error();
  if (!*record) return kb::fail("model '" + model_id + "' is not in the KB");
  if ((*record)->mesh_path.empty()) return kb::fail("model '" + model_id + "' has no mesh");
  const std::string& file = collision && !(*record)->collision_mesh_path.empty()
                                ? (*record)->collision_mesh_path
                                : (*record)->mesh_path;
  const std::string path = (std::filesystem::path(kb.folder()) / file).string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    return kb::fail("its mesh " + path + " is missing: the model store beside the KB is gone or moved; "
                    "rerun `kbuild models --kb " + kb.path() + "` (`kb check` lists every missing mesh)");
  }
  kb::Result<kb::Mesh> mesh = kb::readModelGlb(path);
  if (!mesh) return mesh.error();
  kb::decodeTextures(*mesh, kPreviewTextureSide);
  auto shared = std::make_shared<const kb::Mesh>(std::move(*mesh));
  meshes_.emplace(key, shared);
  return std::shared_ptr<const kb::Mesh>(shared);
}

void ModelMeshCache::clear() {
  std::lock_guard<std::mutex> lock(mutex_);
  meshes_.clear();
}

ModelMeshCache& sharedModelMeshCache() {
  static ModelMeshCache cache;
  return cache;
}

}  // namespace generate
