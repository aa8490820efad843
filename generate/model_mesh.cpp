// The tinygltf wrapper of generate (Debian's compiled libtinygltf; images are kept encoded by
// a custom image callback and only base-colour textures are decoded, with stb_image, for their
// mean colour). The scene graph is flattened with each node's matrix; positions and normals
// are then turned from glTF's +Y up into the canonical frame: ours = (x, -z, y).
#include "generate/model_mesh.h"

#include <stb/stb_image.h>
#include <tiny_gltf.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <functional>

namespace generate {

namespace {

using Matrix4 = std::array<double, 16>;  // column-major

Matrix4 identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  Matrix4 c{};
  for (int col = 0; col < 4; ++col)
    for (int row = 0; row < 4; ++row) {
      double sum = 0;
      for (int k = 0; k < 4; ++k)
        sum += a[static_cast<size_t>(4 * k + row)] * b[static_cast<size_t>(4 * col + k)];
      c[static_cast<size_t>(4 * col + row)] = sum;
    }
  return c;
}

Matrix4 nodeMatrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    Matrix4 m;
    std::copy(node.matrix.begin(), node.matrix.end(), m.begin());
    return m;
  }
  const auto& t = node.translation;
  const auto& r = node.rotation;
  const auto& s = node.scale;
  const double tx = t.size() == 3 ? t[0] : 0, ty = t.size() == 3 ? t[1] : 0,
               tz = t.size() == 3 ? t[2] : 0;
  const double qx = r.size() == 4 ? r[0] : 0, qy = r.size() == 4 ? r[1] : 0,
               qz = r.size() == 4 ? r[2] : 0, qw = r.size() == 4 ? r[3] : 1;
  const double sx = s.size() == 3 ? s[0] : 1, sy = s.size() == 3 ? s[1] : 1,
               sz = s.size() == 3 ? s[2] : 1;
  const double r00 = 1 - 2 * (qy * qy + qz * qz), r01 = 2 * (qx * qy - qz * qw),
               r02 = 2 * (qx * qz + qy * qw);
  const double r10 = 2 * (qx * qy + qz * qw), r11 = 1 - 2 * (qx * qx + qz * qz),
               r12 = 2 * (qy * qz - qx * qw);
  const double r20 = 2 * (qx * qz - qy * qw), r21 = 2 * (qy * qz + qx * qw),
               r22 = 1 - 2 * (qx * qx + qy * qy);
  return {r00 * sx, r10 * sx, r20 * sx, 0, r01 * sy, r11 * sy, r21 * sy, 0,
          r02 * sz, r12 * sz, r22 * sz, 0, tx,       ty,       tz,       1};
}

bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

/// Element i, component c of an accessor as a double; false when out of bounds or unsupported.
class Accessor {
 public:
  static kb::Result<Accessor> open(const tinygltf::Model& model, int index, int components) {
    if (index < 0 || index >= static_cast<int>(model.accessors.size())) {
      return kb::fail("accessor " + std::to_string(index) + " does not exist");
    }
    const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(index)];
    if (a.sparse.isSparse) return kb::fail("sparse accessors are not supported");
    if (tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type)) != components) {
      return kb::fail("accessor " + std::to_string(index) + " has the wrong element type");
    }
    if (a.bufferView < 0 || a.bufferView >= static_cast<int>(model.bufferViews.size())) {
      return kb::fail("accessor " + std::to_string(index) + " has no buffer view");
    }
    const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(a.bufferView)];
    if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size())) {
      return kb::fail("buffer view refers to a missing buffer");
    }
    const auto& buffer = model.buffers[static_cast<size_t>(view.buffer)].data;
    const int size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
    const int stride = a.ByteStride(view);
    if (size <= 0 || stride <= 0) return kb::fail("accessor has an invalid layout");
    Accessor out;
    out.type_ = a.componentType;
    out.normalized_ = a.normalized;
    out.count_ = a.count;
    out.stride_ = static_cast<size_t>(stride);
    const size_t start = view.byteOffset + a.byteOffset;
    if (a.count > 0) {
      const size_t end =
          start + (a.count - 1) * out.stride_ + static_cast<size_t>(size * components);
      if (end > buffer.size() || end > view.byteOffset + view.byteLength) {
        return kb::fail("accessor reaches past the end of its buffer");
      }
    }
    out.data_ = buffer.data() + start;
    return out;
  }
  size_t count() const { return count_; }
  double get(size_t i, int c) const {
    const unsigned char* p = data_ + i * stride_;
    switch (type_) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p + 4 * c, 4);
        return v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
        return normalized_ ? p[c] / 255.0 : p[c];
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const double v = static_cast<signed char>(p[c]);
        return normalized_ ? std::max(v / 127.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p + 2 * c, 2);
        return normalized_ ? v / 65535.0 : v;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p + 2 * c, 2);
        return normalized_ ? std::max(v / 32767.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v;
        std::memcpy(&v, p + 4 * c, 4);
        return v;
      }
    }
    return 0;
  }

 private:
  const unsigned char* data_ = nullptr;
  size_t stride_ = 0, count_ = 0;
  int type_ = 0;
  bool normalized_ = false;
};

std::string mimeOf(const std::vector<unsigned char>& bytes) {
  if (bytes.size() >= 8 && bytes[0] == 0x89 && bytes[1] == 'P' && bytes[2] == 'N')
    return "image/png";
  if (bytes.size() >= 3 && bytes[0] == 0xFF && bytes[1] == 0xD8) return "image/jpeg";
  return "";
}

/// The image decoded and sampled down to at most TextureImage::kMaxSide a side, or null.
std::shared_ptr<const TextureImage> decodeImage(const std::vector<unsigned char>& bytes) {
  if (bytes.empty()) return nullptr;
  int w = 0, h = 0, n = 0;
  unsigned char* pixels = stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &n, 3);
  if (pixels == nullptr || w <= 0 || h <= 0) {
    if (pixels != nullptr) stbi_image_free(pixels);
    return nullptr;
  }
  const int step = std::max(1, (std::max(w, h) + TextureImage::kMaxSide - 1) / TextureImage::kMaxSide);
  auto image = std::make_shared<TextureImage>();
  image->width = std::max(1, w / step);
  image->height = std::max(1, h / step);
  image->rgb.resize(static_cast<size_t>(image->width) * image->height * 3);
  for (int y = 0; y < image->height; ++y) {
    for (int x = 0; x < image->width; ++x) {
      const unsigned char* p = pixels + 3 * (static_cast<size_t>(y * step) * w + static_cast<size_t>(x * step));
      std::copy(p, p + 3, image->rgb.begin() + 3 * (static_cast<size_t>(y) * image->width + x));
    }
  }
  stbi_image_free(pixels);
  return image;
}

/// Mean colour of an encoded image (sampled on at most 64 x 64 pixels), in 0..1.
std::optional<std::array<float, 3>> meanColour(const std::vector<unsigned char>& bytes) {
  if (bytes.empty()) return std::nullopt;
  int w = 0, h = 0, n = 0;
  unsigned char* pixels =
      stbi_load_from_memory(bytes.data(), static_cast<int>(bytes.size()), &w, &h, &n, 3);
  if (pixels == nullptr || w <= 0 || h <= 0) {
    if (pixels != nullptr) stbi_image_free(pixels);
    return std::nullopt;
  }
  double sum[3] = {0, 0, 0};
  int samples = 0;
  const int step_x = std::max(1, w / 64), step_y = std::max(1, h / 64);
  for (int y = 0; y < h; y += step_y)
    for (int x = 0; x < w; x += step_x) {
      const unsigned char* p =
          pixels + 3 * (static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x));
      for (int c = 0; c < 3; ++c) sum[c] += p[c];
      ++samples;
    }
  stbi_image_free(pixels);
  return std::array<float, 3>{static_cast<float>(sum[0] / samples / 255.0),
                              static_cast<float>(sum[1] / samples / 255.0),
                              static_cast<float>(sum[2] / samples / 255.0)};
}

MeshMaterial readMaterial(const tinygltf::Model& model, int index) {
  MeshMaterial m;
  if (index < 0 || index >= static_cast<int>(model.materials.size())) {
    m.name = "default";
    return m;
  }
  const tinygltf::Material& source = model.materials[static_cast<size_t>(index)];
  m.name = source.name;
  const std::vector<double>& factor = source.pbrMetallicRoughness.baseColorFactor;
  if (factor.size() == 4) {
    for (size_t c = 0; c < 3; ++c)
      m.base_colour[c] = static_cast<float>(std::clamp(factor[c], 0.0, 1.0));
    if (source.alphaMode == "BLEND")
      m.opacity = static_cast<float>(std::clamp(factor[3], 0.0, 1.0));
  }
  const int texture = source.pbrMetallicRoughness.baseColorTexture.index;
  if (texture >= 0 && texture < static_cast<int>(model.textures.size())) {
    const int image = model.textures[static_cast<size_t>(texture)].source;
    if (image >= 0 && image < static_cast<int>(model.images.size())) {
      const std::vector<unsigned char>& bytes = model.images[static_cast<size_t>(image)].image;
      if (std::optional<std::array<float, 3>> mean = meanColour(bytes)) {
        m.has_texture_mean = true;
        m.texture_mean = *mean;
        m.texture_mime = mimeOf(bytes);
        if (!m.texture_mime.empty()) m.texture_bytes = bytes;
        m.texture = decodeImage(bytes);
      }
    }
  }
  return m;
}

class Flattener {
 public:
  explicit Flattener(const tinygltf::Model& model) : model_(model) {}

  kb::Status addMesh(int mesh_index, const Matrix4& m) {
    if (mesh_index < 0 || mesh_index >= static_cast<int>(model_.meshes.size())) {
      return kb::fail("a node refers to a missing mesh");
    }
    for (const tinygltf::Primitive& primitive :
         model_.meshes[static_cast<size_t>(mesh_index)].primitives) {
      if (primitive.mode != -1 && primitive.mode != TINYGLTF_MODE_TRIANGLES) continue;
      const auto position = primitive.attributes.find("POSITION");
      if (position == primitive.attributes.end()) continue;
      kb::Result<Accessor> positions = Accessor::open(model_, position->second, 3);
      if (!positions) return positions.error();
      const size_t base = out_.vertexCount(), count = positions->count();

      // Positions and normals, into the canonical frame.
      for (size_t i = 0; i < count; ++i) {
        const double x = positions->get(i, 0), y = positions->get(i, 1), z = positions->get(i, 2);
        double w[3];
        for (size_t r = 0; r < 3; ++r) w[r] = m[r] * x + m[4 + r] * y + m[8 + r] * z + m[12 + r];
        if (!std::isfinite(w[0]) || !std::isfinite(w[1]) || !std::isfinite(w[2])) {
          return kb::fail("a vertex is not finite");
        }
        out_.positions.insert(
            out_.positions.end(),
            {static_cast<float>(w[0]), static_cast<float>(-w[2]), static_cast<float>(w[1])});
        out_.bounds.grow({w[0], -w[2], w[1]});
      }
      const auto normal = primitive.attributes.find("NORMAL");
      kb::Result<Accessor> normals = normal == primitive.attributes.end()
                                         ? kb::Result<Accessor>(kb::fail("none"))
                                         : Accessor::open(model_, normal->second, 3);
      const bool have_normals = normals && normals->count() == count;
      all_normals_ = all_normals_ && have_normals;
      for (size_t i = 0; i < count; ++i) {
        double n[3] = {0, 0, 1};
        if (have_normals) {
          const double x = normals->get(i, 0), y = normals->get(i, 1), z = normals->get(i, 2);
          for (size_t r = 0; r < 3; ++r)
            n[r] = m[r] * x + m[4 + r] * y + m[8 + r] * z;  // no shear in practice
          const double l = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
          if (l > 0) n[0] /= l, n[1] /= l, n[2] /= l;
        }
        out_.normals.insert(
            out_.normals.end(),
            {static_cast<float>(n[0]), static_cast<float>(-n[2]), static_cast<float>(n[1])});
      }
      const auto uv = primitive.attributes.find("TEXCOORD_0");
      kb::Result<Accessor> uvs = uv == primitive.attributes.end()
                                     ? kb::Result<Accessor>(kb::fail("none"))
                                     : Accessor::open(model_, uv->second, 2);
      const bool have_uvs = uvs && uvs->count() == count;
      for (size_t i = 0; i < count; ++i) {
        out_.uvs.push_back(have_uvs ? static_cast<float>(uvs->get(i, 0)) : 0.0f);
        out_.uvs.push_back(have_uvs ? static_cast<float>(uvs->get(i, 1)) : 0.0f);
      }
      any_uvs_ = any_uvs_ || have_uvs;

      // Indices, with the winding kept right under a mirroring transform.
      const double det = m[0] * (m[5] * m[10] - m[9] * m[6]) - m[4] * (m[1] * m[10] - m[9] * m[2]) +
                         m[8] * (m[1] * m[6] - m[5] * m[2]);
      std::vector<uint32_t> local;
      if (primitive.indices >= 0) {
        kb::Result<Accessor> indices = Accessor::open(model_, primitive.indices, 1);
        if (!indices) return indices.error();
        for (size_t i = 0; i < indices->count(); ++i) {
          const double v = indices->get(i, 0);
          if (v < 0 || v >= static_cast<double>(count)) return kb::fail("an index is out of range");
          local.push_back(static_cast<uint32_t>(v));
        }
      } else {
        for (size_t i = 0; i < count; ++i) local.push_back(static_cast<uint32_t>(i));
      }
      const uint32_t material = materialIndex(primitive.material);
      for (size_t t = 0; t + 2 < local.size(); t += 3) {
        const uint32_t a = local[t], b = local[t + 1], c = local[t + 2];
        out_.indices.insert(out_.indices.end(), {static_cast<uint32_t>(base + a),
                                                 static_cast<uint32_t>(base + (det < 0 ? c : b)),
                                                 static_cast<uint32_t>(base + (det < 0 ? b : c))});
        out_.triangle_material.push_back(material);
      }
    }
    return kb::ok();
  }

  ModelMesh take() {
    if (!any_uvs_) out_.uvs.clear();
    if (!all_normals_) out_.normals.clear();  // the consumers use face normals then
    return std::move(out_);
  }

 private:
  uint32_t materialIndex(int gltf_index) {
    auto [it, inserted] = material_of_.try_emplace(gltf_index, 0);
    if (inserted) {
      it->second = static_cast<uint32_t>(out_.materials.size());
      out_.materials.push_back(readMaterial(model_, gltf_index));
    }
    return it->second;
  }

  const tinygltf::Model& model_;
  ModelMesh out_;
  std::map<int, uint32_t> material_of_;
  bool any_uvs_ = false, all_normals_ = true;
};

}  // namespace

std::array<float, 3> TextureImage::at(double u, double v) const {
  if (width <= 0 || height <= 0 || !std::isfinite(u) || !std::isfinite(v)) return {1, 1, 1};
  u -= std::floor(u);
  v -= std::floor(v);
  const int x = std::clamp(static_cast<int>(u * width), 0, width - 1);
  const int y = std::clamp(static_cast<int>(v * height), 0, height - 1);
  const unsigned char* p = rgb.data() + 3 * (static_cast<size_t>(y) * width + x);
  return {p[0] / 255.0f, p[1] / 255.0f, p[2] / 255.0f};
}

std::array<float, 3> MeshMaterial::flatColour() const {
  if (!has_texture_mean) return base_colour;
  return {base_colour[0] * texture_mean[0], base_colour[1] * texture_mean[1],
          base_colour[2] * texture_mean[2]};
}

kb::Result<ModelMesh> loadModelGlb(const std::string& path) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return kb::fail("cannot open model mesh '" + path + "'");
  char magic[4] = {0, 0, 0, 0};
  const size_t got = std::fread(magic, 1, 4, file);
  std::fclose(file);
  const bool binary = got == 4 && std::memcmp(magic, "glTF", 4) == 0;

  tinygltf::Model model;
  std::string err, warn;
  bool loaded = false;
  try {
    tinygltf::TinyGLTF loader;
    loader.SetImageLoader(keepEncodedImage, nullptr);
    loaded = binary ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                    : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  } catch (const std::exception& e) {
    err = e.what();
  }
  while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
  if (!loaded)
    return kb::fail("cannot load model mesh '" + path +
                    "': " + (err.empty() ? "invalid file" : err));

  // Flatten the default scene's node tree.
  std::vector<int> roots;
  if (!model.scenes.empty()) {
    const size_t scene =
        model.defaultScene >= 0 && model.defaultScene < static_cast<int>(model.scenes.size())
            ? static_cast<size_t>(model.defaultScene)
            : 0;
    roots = model.scenes[scene].nodes;
  } else {
    for (size_t i = 0; i < model.nodes.size(); ++i) roots.push_back(static_cast<int>(i));
  }
  Flattener flattener(model);
  std::vector<std::pair<int, Matrix4>> stack;
  for (const int r : roots) stack.emplace_back(r, identity());
  size_t visited = 0;
  while (!stack.empty()) {
    auto [index, parent] = stack.back();
    stack.pop_back();
    if (index < 0 || index >= static_cast<int>(model.nodes.size()) || ++visited > 100000) {
      return kb::fail("cannot load model mesh '" + path + "': invalid node hierarchy");
    }
    const tinygltf::Node& node = model.nodes[static_cast<size_t>(index)];
    const Matrix4 world = multiply(parent, nodeMatrix(node));
    if (node.mesh >= 0) {
      if (kb::Status s = flattener.addMesh(node.mesh, world); !s) {
        return kb::fail("cannot load model mesh '" + path + "': " + s.error().message);
      }
    }
    for (const int child : node.children) stack.emplace_back(child, world);
  }
  ModelMesh mesh = flattener.take();
  if (mesh.triangleCount() == 0) return kb::fail("model mesh '" + path + "' has no triangles");
  return mesh;
}

ModelMesh unitBoxMesh(std::array<float, 3> colour) {
  ModelMesh m;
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
      m.bounds.grow({p[0], p[1], p[2]});
    }
    m.indices.insert(m.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
    m.triangle_material.insert(m.triangle_material.end(), {0, 0});
  }
  MeshMaterial material;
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

kb::Result<std::shared_ptr<const ModelMesh>> ModelMeshCache::get(const kb::KnowledgeBase& kb,
                                                                 const std::string& model_id) {
  return load(kb, model_id, /*collision=*/false);
}

kb::Result<std::shared_ptr<const ModelMesh>> ModelMeshCache::collisionMesh(
    const kb::KnowledgeBase& kb, const std::string& model_id) {
  // Without a collision mesh of its own a model collides by its full mesh: the same entry.
  kb::Result<std::optional<kb::ModelRecord>> record = kb.model(model_id);
  const bool own = record && *record && !(*record)->collision_mesh_path.empty();
  return load(kb, model_id, /*collision=*/own);
}

kb::Result<std::shared_ptr<const ModelMesh>> ModelMeshCache::load(const kb::KnowledgeBase& kb,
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
  kb::Result<ModelMesh> mesh = loadModelGlb(path);
  if (!mesh) return mesh.error();
  auto shared = std::make_shared<const ModelMesh>(std::move(*mesh));
  meshes_.emplace(key, shared);
  return std::shared_ptr<const ModelMesh>(shared);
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
