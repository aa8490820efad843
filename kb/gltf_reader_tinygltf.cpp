// readGltf() and readModelGlb() over tinygltf (Debian's compiled library): the only file of the
// project that includes tiny_gltf.h. Images are kept encoded: a custom image callback stores
// the raw bytes instead of decoding them, and only used base-colour textures are decoded, for
// their mean colour.
//
// Accessors are read through one small view type that checks bounds once and converts any
// component type to float, so positions, normals and UVs share one code path. The scene graph
// is flattened with each node's matrix into one Mesh in the file's frame; readModelGlb() then
// turns it into the canonical frame with canonicalFromGltf() (gltf.h).
#include "kb/gltf.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <tuple>
#include <unordered_map>

#include "kb/texture.h"

namespace kb {

namespace {

using Matrix4 = std::array<double, 16>;  // Column-major, as glTF.

Matrix4 identity() { return {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}; }

Matrix4 multiply(const Matrix4& a, const Matrix4& b) {
  Matrix4 c{};
  for (int col = 0; col < 4; ++col) {
    for (int row = 0; row < 4; ++row) {
      double sum = 0;
      for (int k = 0; k < 4; ++k) sum += a[4 * k + row] * b[4 * col + k];
      c[4 * col + row] = sum;
    }
  }
  return c;
}

Matrix4 nodeMatrix(const tinygltf::Node& node) {
  if (node.matrix.size() == 16) {
    Matrix4 m;
    std::copy(node.matrix.begin(), node.matrix.end(), m.begin());
    return m;
  }
  const double tx = node.translation.size() == 3 ? node.translation[0] : 0;
  const double ty = node.translation.size() == 3 ? node.translation[1] : 0;
  const double tz = node.translation.size() == 3 ? node.translation[2] : 0;
  double qx = 0, qy = 0, qz = 0, qw = 1;
  if (node.rotation.size() == 4) {
    qx = node.rotation[0], qy = node.rotation[1], qz = node.rotation[2], qw = node.rotation[3];
  }
  const double sx = node.scale.size() == 3 ? node.scale[0] : 1;
  const double sy = node.scale.size() == 3 ? node.scale[1] : 1;
  const double sz = node.scale.size() == 3 ? node.scale[2] : 1;
  // T * R * S, column-major.
  const double r00 = 1 - 2 * (qy * qy + qz * qz), r01 = 2 * (qx * qy - qz * qw),
               r02 = 2 * (qx * qz + qy * qw);
  const double r10 = 2 * (qx * qy + qz * qw), r11 = 1 - 2 * (qx * qx + qz * qz),
               r12 = 2 * (qy * qz - qx * qw);
  const double r20 = 2 * (qx * qz - qy * qw), r21 = 2 * (qy * qz + qx * qw),
               r22 = 1 - 2 * (qx * qx + qy * qy);
  return {r00 * sx, r10 * sx, r20 * sx, 0, r01 * sy, r11 * sy, r21 * sy, 0,
          r02 * sz, r12 * sz, r22 * sz, 0, tx,       ty,       tz,       1};
}

/// Raw image bytes instead of decoded pixels (tinygltf's LoadImageDataFunction).
bool keepEncodedImage(tinygltf::Image* image, const int, std::string*, std::string*, int, int,
                      const unsigned char* bytes, int size, void*) {
  image->image.assign(bytes, bytes + size);
  image->as_is = true;
  return true;
}

/// A checked window onto an accessor's elements.
struct AccessorView {
  const unsigned char* data = nullptr;
  size_t stride = 0;
  size_t count = 0;
  int component_type = 0;
  int components = 0;
  bool normalized = false;

  double component(size_t i, int c) const {
    const unsigned char* p = data + i * stride;
    switch (component_type) {
      case TINYGLTF_COMPONENT_TYPE_FLOAT: {
        float v;
        std::memcpy(&v, p + 4 * c, 4);
        return v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
        const double v = p[c];
        return normalized ? v / 255.0 : v;
      }
      case TINYGLTF_COMPONENT_TYPE_BYTE: {
        const double v = static_cast<signed char>(p[c]);
        return normalized ? std::max(v / 127.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
        uint16_t v;
        std::memcpy(&v, p + 2 * c, 2);
        return normalized ? v / 65535.0 : v;
      }
      case TINYGLTF_COMPONENT_TYPE_SHORT: {
        int16_t v;
        std::memcpy(&v, p + 2 * c, 2);
        return normalized ? std::max(v / 32767.0, -1.0) : v;
      }
      case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
        uint32_t v;
        std::memcpy(&v, p + 4 * c, 4);
        return v;
      }
    }
    return 0;
  }
};

Result<AccessorView> viewAccessor(const tinygltf::Model& model, int index, int components,
                                      bool integer_only) {
  const std::string name = "accessor " + std::to_string(index);
  if (index < 0 || index >= static_cast<int>(model.accessors.size())) {
    return fail(name + " does not exist");
  }
  const tinygltf::Accessor& accessor = model.accessors[static_cast<size_t>(index)];
  if (accessor.sparse.isSparse) return fail(name + " is sparse, which is not supported");
  if (tinygltf::GetNumComponentsInType(static_cast<uint32_t>(accessor.type)) != components) {
    return fail(name + " has the wrong element type");
  }
  const int size = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(accessor.componentType));
  const bool integer = accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
                       accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
                       accessor.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
  if (size <= 0 || accessor.componentType == TINYGLTF_COMPONENT_TYPE_DOUBLE ||
      (integer_only && !integer)) {
    return fail(name + " has an unsupported component type");
  }
  if (accessor.bufferView < 0 ||
      accessor.bufferView >= static_cast<int>(model.bufferViews.size())) {
    return fail(name + " has no buffer view");
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(accessor.bufferView)];
  if (view.buffer < 0 || view.buffer >= static_cast<int>(model.buffers.size())) {
    return fail(name + " refers to a missing buffer");
  }
  const std::vector<unsigned char>& buffer = model.buffers[static_cast<size_t>(view.buffer)].data;
  const int stride = accessor.ByteStride(view);
  if (stride <= 0) return fail(name + " has an invalid byte stride");
  AccessorView out;
  out.stride = static_cast<size_t>(stride);
  out.count = accessor.count;
  out.component_type = accessor.componentType;
  out.components = components;
  out.normalized = accessor.normalized;
  const size_t start = view.byteOffset + accessor.byteOffset;
  const size_t element = static_cast<size_t>(size) * static_cast<size_t>(components);
  if (out.count > 0) {
    const size_t end = start + (out.count - 1) * out.stride + element;
    if (end > view.byteOffset + view.byteLength || end > buffer.size()) {
      return fail(name + " reaches past the end of its buffer");
    }
  }
  out.data = buffer.data() + start;
  return out;
}

/// Cofactor matrix of the upper 3x3 of `m` (row-major result): det times inverse-transpose.
std::array<double, 9> normalMatrix(const Matrix4& m, double* det) {
  const double a = m[0], b = m[4], c = m[8], d = m[1], e = m[5], f = m[9], g = m[2], h = m[6],
               i = m[10];
  *det = a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g);
  return {e * i - f * h, f * g - d * i, d * h - e * g, c * h - b * i, a * i - c * g,
          b * g - a * h, b * f - c * e, c * d - a * f, a * e - b * d};
}

class MeshBuilder {
 public:
  /// compute_normals: primitives without usable normals get area-weighted ones; otherwise the
  /// mesh ends up without normals when any primitive lacks them.
  MeshBuilder(const tinygltf::Model& model, std::vector<std::string>& messages,
              bool compute_normals)
      : model_(model), messages_(messages), compute_normals_(compute_normals) {}

  Status addMesh(int mesh_index, const Matrix4& transform) {
    if (mesh_index < 0 || mesh_index >= static_cast<int>(model_.meshes.size())) {
      return fail("a node refers to mesh " + std::to_string(mesh_index) +
                      ", which does not exist");
    }
    const tinygltf::Mesh& gltf_mesh = model_.meshes[static_cast<size_t>(mesh_index)];
    shared_vertices_.clear();  // Sharing is only valid under one transform.
    for (const tinygltf::Primitive& primitive : gltf_mesh.primitives) {
      Status status = addPrimitive(primitive, transform, gltf_mesh.name);
      if (!status) return status;
    }
    return ok();
  }

  Mesh take() {
    if (!mesh_.uvs.empty()) mesh_.uvs.resize(2 * mesh_.vertexCount(), 0.0f);
    if (!compute_normals_ && missing_normals_) mesh_.normals.clear();
    return std::move(mesh_);
  }

 private:
  Status addPrimitive(const tinygltf::Primitive& primitive, const Matrix4& m,
                          const std::string& mesh_name) {
    if (primitive.mode != -1 && primitive.mode != TINYGLTF_MODE_TRIANGLES) {
      messages_.push_back("mesh '" + mesh_name + "': a primitive of mode " +
                          std::to_string(primitive.mode) + " (not triangles) is skipped");
      return ok();
    }
    auto attribute = [&](const char* name) {
      const auto it = primitive.attributes.find(name);
      return it == primitive.attributes.end() ? -1 : it->second;
    };
    const int position_accessor = attribute("POSITION");
    const int normal_accessor = attribute("NORMAL");
    const int uv_accessor = attribute("TEXCOORD_0");
    if (position_accessor < 0) {
      messages_.push_back("mesh '" + mesh_name + "': a primitive without POSITION is skipped");
      return ok();
    }
    Result<AccessorView> positions = viewAccessor(model_, position_accessor, 3, false);
    if (!positions) return positions.error();
    const size_t count = positions->count;

    // Indices, checked against this primitive's vertices.
    std::vector<uint32_t> indices;
    if (primitive.indices >= 0) {
      Result<AccessorView> view = viewAccessor(model_, primitive.indices, 1, true);
      if (!view) return view.error();
      indices.reserve(view->count);
      for (size_t i = 0; i < view->count; ++i) {
        const double index = view->component(i, 0);
        if (index >= static_cast<double>(count)) {
          return fail("mesh '" + mesh_name + "' has an index past its vertices");
        }
        indices.push_back(static_cast<uint32_t>(index));
      }
    } else {
      indices.resize(count);
      for (size_t i = 0; i < count; ++i) indices[i] = static_cast<uint32_t>(i);
    }
    const size_t triangles = indices.size() / 3;
    double det = 1;
    const std::array<double, 9> nm = normalMatrix(m, &det);

    // Vertices: reused when an earlier primitive under the same transform had the same
    // attribute accessors (the GLB writer shares them between materials), else appended.
    const auto key = std::make_tuple(position_accessor, normal_accessor, uv_accessor);
    size_t base = mesh_.vertexCount();
    const auto shared = shared_vertices_.find(key);
    if (shared != shared_vertices_.end()) {
      base = shared->second;
    } else {
      if (base + count > std::numeric_limits<uint32_t>::max()) return fail("too many vertices");
      Status status =
          appendVertices(*positions, normal_accessor, uv_accessor, m, nm, det, indices, mesh_name);
      if (!status) return status;
      if ((normal_accessor >= 0 || !compute_normals_) &&
          mesh_.normals.size() == 3 * (base + count)) {
        shared_vertices_.emplace(key, base);
      }
    }
    for (size_t t = 0; t < triangles; ++t) {
      const uint32_t a = indices[3 * t], b = indices[3 * t + 1], c = indices[3 * t + 2];
      mesh_.indices.push_back(static_cast<uint32_t>(base + a));
      mesh_.indices.push_back(static_cast<uint32_t>(base + (det < 0 ? c : b)));
      mesh_.indices.push_back(static_cast<uint32_t>(base + (det < 0 ? b : c)));
    }

    // Material.
    const uint32_t material = materialIndex(primitive.material);
    mesh_.triangle_material.insert(mesh_.triangle_material.end(), triangles, material);
    return ok();
  }

  Status appendVertices(const AccessorView& positions, int normal_accessor, int uv_accessor,
                            const Matrix4& m, const std::array<double, 9>& nm, double det,
                            const std::vector<uint32_t>& indices, const std::string& mesh_name) {
    const size_t base = mesh_.vertexCount();
    const size_t count = positions.count;

    // Positions.
    mesh_.positions.reserve(mesh_.positions.size() + 3 * count);
    for (size_t i = 0; i < count; ++i) {
      const double x = positions.component(i, 0), y = positions.component(i, 1),
                   z = positions.component(i, 2);
      for (int r = 0; r < 3; ++r) {
        const double v = m[static_cast<size_t>(r)] * x + m[static_cast<size_t>(4 + r)] * y +
                         m[static_cast<size_t>(8 + r)] * z + m[static_cast<size_t>(12 + r)];
        if (!std::isfinite(v)) {
          return fail("mesh '" + mesh_name + "' has a non-finite coordinate");
        }
        mesh_.positions.push_back(static_cast<float>(v));
      }
    }

    // Normals: transformed, or area-weighted from the faces.
    mesh_.normals.resize(3 * base);
    bool have_normals = false;
    if (normal_accessor >= 0) {
      Result<AccessorView> normals = viewAccessor(model_, normal_accessor, 3, false);
      if (normals && normals->count == count) {
        have_normals = true;
        const double sign = det < 0 ? -1 : 1;
        for (size_t i = 0; i < count; ++i) {
          const double x = normals->component(i, 0), y = normals->component(i, 1),
                       z = normals->component(i, 2);
          double n[3];
          for (int r = 0; r < 3; ++r) {
            n[r] = sign *
                   (nm[static_cast<size_t>(3 * r)] * x + nm[static_cast<size_t>(3 * r + 1)] * y +
                    nm[static_cast<size_t>(3 * r + 2)] * z);
          }
          const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
          for (int r = 0; r < 3; ++r) {
            mesh_.normals.push_back(
                static_cast<float>(len > 0 && std::isfinite(len) ? n[r] / len : 0));
          }
        }
      } else {
        messages_.push_back("mesh '" + mesh_name +
                            "': unusable NORMAL accessor; normals recomputed");
      }
    }
    if (!have_normals && !compute_normals_) {
      missing_normals_ = true;
      mesh_.normals.resize(3 * (base + count), 0.0f);  // Cleared by take().
    } else if (!have_normals) {
      mesh_.normals.resize(3 * (base + count), 0.0f);
      for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const size_t a = base + indices[t], b = base + indices[t + 1], c = base + indices[t + 2];
        Vec3 n =
            cross(mesh_.vertex(b) - mesh_.vertex(a), mesh_.vertex(c) - mesh_.vertex(a));
        if (det < 0) n = n * -1.0;  // The winding is flipped below.
        for (const size_t v : {a, b, c}) {
          float* out = &mesh_.normals[3 * v];
          out[0] += static_cast<float>(n.x), out[1] += static_cast<float>(n.y),
              out[2] += static_cast<float>(n.z);
        }
      }
      for (size_t i = base; i < base + count; ++i) {
        float* n = &mesh_.normals[3 * i];
        const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
        if (len > 0) n[0] /= len, n[1] /= len, n[2] /= len;
      }
    }

    // UVs.
    if (uv_accessor >= 0) {
      Result<AccessorView> uvs = viewAccessor(model_, uv_accessor, 2, false);
      if (uvs && uvs->count == count) {
        mesh_.uvs.resize(2 * base, 0.0f);
        for (size_t i = 0; i < count; ++i) {
          mesh_.uvs.push_back(static_cast<float>(uvs->component(i, 0)));
          mesh_.uvs.push_back(static_cast<float>(uvs->component(i, 1)));
        }
      } else {
        messages_.push_back("mesh '" + mesh_name + "': unusable TEXCOORD_0 accessor; ignored");
      }
    }
    return ok();
  }

  uint32_t materialIndex(int gltf_index) {
    if (gltf_index >= static_cast<int>(model_.materials.size())) gltf_index = -1;
    auto [it, inserted] = material_of_.try_emplace(gltf_index, 0);
    if (!inserted) return it->second;
    it->second = static_cast<uint32_t>(mesh_.materials.size());
    Material material;
    if (gltf_index < 0) {
      material.name = "default";
      mesh_.materials.push_back(std::move(material));
      return it->second;
    }
    const tinygltf::Material& source = model_.materials[static_cast<size_t>(gltf_index)];
    material.name = source.name;
    const std::vector<double>& factor = source.pbrMetallicRoughness.baseColorFactor;
    if (factor.size() == 4) {
      for (int c = 0; c < 3; ++c)
        material.base_colour[c] = static_cast<float>(std::clamp(factor[c], 0.0, 1.0));
      if (source.alphaMode == "BLEND")
        material.opacity = static_cast<float>(std::clamp(factor[3], 0.0, 1.0));
    }
    const int texture = source.pbrMetallicRoughness.baseColorTexture.index;
    if (texture >= 0 && texture < static_cast<int>(model_.textures.size())) {
      const int image = model_.textures[static_cast<size_t>(texture)].source;
      if (image >= 0 && image < static_cast<int>(model_.images.size())) {
        const tinygltf::Image& encoded = model_.images[static_cast<size_t>(image)];
        const std::string name = !encoded.name.empty() ? encoded.name
                                 : !encoded.uri.empty() && encoded.uri.rfind("data:", 0) != 0
                                     ? encoded.uri
                                     : "image" + std::to_string(image);
        std::optional<std::array<float, 3>> mean = meanTextureColour(encoded.image);
        if (mean) {
          material.texture_mean = *mean;
          material.has_texture_mean = true;
          material.texture_name = name;
          material.texture_mime = textureMimeType(encoded.image);
          if (!material.texture_mime.empty()) material.texture_bytes = encoded.image;
        } else {
          messages_.push_back("texture '" + name +
                              "' cannot be decoded; its material's colour is used");
        }
      }
    }
    mesh_.materials.push_back(std::move(material));
    return it->second;
  }

  const tinygltf::Model& model_;
  std::vector<std::string>& messages_;
  const bool compute_normals_;
  bool missing_normals_ = false;
  Mesh mesh_;
  std::unordered_map<int, uint32_t> material_of_;
  std::map<std::tuple<int, int, int>, size_t> shared_vertices_;  ///< Accessors -> first vertex.
};

/// Parses the file (GLB or glTF by its signature) into `model`; tinygltf's warnings go to
/// `messages`. Errors name the file.
Status parseFile(const std::string& path, tinygltf::Model& model,
                 std::vector<std::string>& messages) {
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return fail("cannot open glTF file '" + path + "'");
  char magic[4] = {0, 0, 0, 0};
  const size_t got = std::fread(magic, 1, 4, file);
  std::fclose(file);
  const bool binary = got == 4 && std::memcmp(magic, "glTF", 4) == 0;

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
    return fail("cannot load glTF file '" + path + "': " + (err.empty() ? "invalid file" : err));
  if (!warn.empty()) {
    while (!warn.empty() && warn.back() == '\n') warn.pop_back();
    messages.push_back("'" + path + "': " + warn);
  }
  return ok();
}

/// The nodes the walk starts from: the default scene's (or the first scene's), or without
/// scenes every node that is nobody's child.
std::vector<int> rootNodes(const tinygltf::Model& model) {
  if (!model.scenes.empty()) {
    const int scene =
        model.defaultScene >= 0 && model.defaultScene < static_cast<int>(model.scenes.size())
            ? model.defaultScene
            : 0;
    return model.scenes[static_cast<size_t>(scene)].nodes;
  }
  std::vector<bool> is_child(model.nodes.size(), false);
  for (const tinygltf::Node& node : model.nodes) {
    for (const int child : node.children) {
      if (child >= 0 && child < static_cast<int>(model.nodes.size()))
        is_child[static_cast<size_t>(child)] = true;
    }
  }
  std::vector<int> roots;
  for (size_t i = 0; i < model.nodes.size(); ++i) {
    if (!is_child[i]) roots.push_back(static_cast<int>(i));
  }
  return roots;
}

/// Every mesh under the roots, with its node's world matrix, into the builder.
Status walkNodes(const tinygltf::Model& model, MeshBuilder& builder) {
  std::vector<std::pair<int, Matrix4>> stack;
  const std::vector<int> roots = rootNodes(model);
  for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, identity());
  size_t visited = 0;
  while (!stack.empty()) {
    auto [index, parent] = stack.back();
    stack.pop_back();
    if (index < 0 || index >= static_cast<int>(model.nodes.size()) || ++visited > 1000000) {
      return fail("invalid node hierarchy");
    }
    const tinygltf::Node& node = model.nodes[static_cast<size_t>(index)];
    const Matrix4 world = multiply(parent, nodeMatrix(node));
    if (node.mesh >= 0) {
      if (Status status = builder.addMesh(node.mesh, world); !status) return status;
    }
    for (auto child = node.children.rbegin(); child != node.children.rend(); ++child) {
      stack.emplace_back(*child, world);
    }
  }
  if (model.nodes.empty()) {
    for (size_t i = 0; i < model.meshes.size(); ++i) {
      if (Status status = builder.addMesh(static_cast<int>(i), identity()); !status) return status;
    }
  }
  return ok();
}

/// The whole file as one mesh in its own frame.
Result<Mesh> readFlattened(const std::string& path, bool compute_normals,
                           std::vector<std::string>* warnings) {
  tinygltf::Model model;
  std::vector<std::string> messages;
  if (Status parsed = parseFile(path, model, messages); !parsed) return parsed.error();
  MeshBuilder builder(model, messages, compute_normals);
  if (Status walked = walkNodes(model, builder); !walked) {
    return fail("cannot load glTF file '" + path + "': " + walked.error().message);
  }
  Mesh mesh = builder.take();
  if (mesh.triangleCount() == 0)
    return fail("cannot load glTF file '" + path + "': it has no triangles");
  const Vec3 size = mesh.bounds().size();
  if (std::max({size.x, size.y, size.z}) <= 0) {
    return fail("cannot load glTF file '" + path + "': all its vertices are at one point");
  }
  if (warnings != nullptr) {
    warnings->insert(warnings->end(), messages.begin(), messages.end());
  }
  return mesh;
}

/// Points and directions of `values` (3 floats each) from glTF's frame into ours.
void toCanonical(std::vector<float>& values) {
  for (size_t i = 0; i + 2 < values.size(); i += 3) {
    const Vec3 p = canonicalFromGltf({values[i], values[i + 1], values[i + 2]});
    values[i] = static_cast<float>(p.x);
    values[i + 1] = static_cast<float>(p.y);
    values[i + 2] = static_cast<float>(p.z);
  }
}

}  // namespace

Result<Mesh> readGltf(const std::string& path, std::vector<std::string>* warnings) {
  return readFlattened(path, /*compute_normals=*/true, warnings);
}

Result<Mesh> readModelGlb(const std::string& path) {
  Result<Mesh> mesh = readFlattened(path, /*compute_normals=*/false, nullptr);
  if (!mesh) return mesh;
  toCanonical(mesh->positions);
  toCanonical(mesh->normals);
  return mesh;
}

}  // namespace kb
