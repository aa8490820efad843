// GlbDocument and writeModelGlb(): the glTF JSON is built with nlohmann_json and the binary
// chunk by hand; the GLB container is three headers and two padded chunks, which needs no glTF
// library.
//
// A mesh's vertex attributes are written once and shared by its primitives; each primitive has
// its own index accessor. Every buffer view starts on a 4-byte boundary as the spec requires.
// Equal images are found by a hash of their bytes, confirmed against the bytes already in the
// binary chunk. Every conversion to glTF's axes goes through gltfFromCanonical() (gltf.h).
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string_view>
#include <system_error>

#include "kb/gltf.h"

namespace kb {

namespace {

using nlohmann::json;

constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

std::atomic<unsigned> temp_counter{0};

void appendU32(std::string& out, uint32_t value) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xFF));
}

/// A glTF scale of a per-axis scale of ours: the axes swap as points do, without the sign.
json gltfScale(Vec3 s) {
  const Vec3 g = gltfFromCanonical(s);
  return json::array({g.x, g.y, -g.z});
}

json gltfPoint(Vec3 p) {
  const Vec3 g = gltfFromCanonical(p);
  return json::array({g.x, g.y, g.z});
}

/// A unit quaternion (x, y, z, w) of a turn about our +Z, which is glTF's +Y.
json yawRotation(double yaw_rad) {
  const Vec3 axis = gltfFromCanonical({0, 0, 1});
  const double s = std::sin(yaw_rad / 2);
  return json::array({axis.x * s, axis.y * s, axis.z * s, std::cos(yaw_rad / 2)});
}

/// The rotation of a camera node at `from` looking at `to`: glTF cameras look down their -Z
/// with +Y up, so the columns of the rotation are right, up and -forward (glTF coordinates).
json lookRotation(Vec3 from, Vec3 to, Vec3 up) {
  auto normalised = [](Vec3 v) {
    const double n = length(v);
    return n > 1e-12 ? v * (1 / n) : v;
  };
  const Vec3 f = normalised(gltfFromCanonical(to - from));
  Vec3 r = normalised(cross(f, normalised(gltfFromCanonical(up))));
  if (std::abs(r.x) + std::abs(r.y) + std::abs(r.z) < 1e-9) r = {1, 0, 0};  // looking along up
  const Vec3 u = cross(r, f);
  // m = [r u -f] (columns); quaternion from a rotation matrix.
  const double m00 = r.x, m01 = u.x, m02 = -f.x, m10 = r.y, m11 = u.y, m12 = -f.y, m20 = r.z,
               m21 = u.z, m22 = -f.z;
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
  return json::array({x / n, y / n, z / n, w / n});
}

/// Checks a mesh's arrays against each other; the message starts with `what`.
Status checkMesh(const Mesh& mesh, const std::string& what) {
  const size_t vertex_count = mesh.vertexCount();
  const size_t triangle_count = mesh.triangleCount();
  if (vertex_count == 0 || triangle_count == 0) return fail(what + " has no triangles");
  if (mesh.positions.size() != 3 * vertex_count || mesh.indices.size() != 3 * triangle_count) {
    return fail(what + ": position or index array has a partial element");
  }
  if (vertex_count > std::numeric_limits<uint32_t>::max()) {
    return fail(what + " has too many vertices for glTF");
  }
  if (!mesh.triangle_material.empty() && mesh.triangle_material.size() != triangle_count) {
    return fail(what + ": triangle_material has " + std::to_string(mesh.triangle_material.size()) +
                " entries for " + std::to_string(triangle_count) + " triangles");
  }
  const size_t materials = std::max<size_t>(1, mesh.materials.size());
  for (size_t t = 0; t < triangle_count; ++t) {
    const uint32_t m = mesh.triangle_material.empty() ? 0 : mesh.triangle_material[t];
    if (m >= materials) {
      return fail(what + ": triangle " + std::to_string(t) + " uses material " +
                  std::to_string(m) + " of " + std::to_string(materials));
    }
    for (size_t k = 0; k < 3; ++k) {
      const uint32_t index = mesh.indices[3 * t + k];
      if (index >= vertex_count) {
        return fail(what + ": triangle " + std::to_string(t) + " refers to vertex " +
                    std::to_string(index) + " of " + std::to_string(vertex_count));
      }
    }
  }
  return ok();
}

Status writeFileAtomically(const std::string& bytes, const std::string& path) {
  const std::string temp =
      path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(temp_counter.fetch_add(1));
  std::FILE* file = std::fopen(temp.c_str(), "wb");
  if (file == nullptr) {
    return fail("cannot write '" + path + "': " + std::strerror(errno));
  }
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  const int saved_errno = errno;
  const bool closed = std::fclose(file) == 0;
  std::error_code error;
  if (!written || !closed) {
    std::filesystem::remove(temp, error);
    return fail("cannot write '" + path + "': " + std::strerror(written ? errno : saved_errno));
  }
  std::filesystem::rename(temp, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    return fail("cannot replace '" + path + "': " + error.message());
  }
  return ok();
}

}  // namespace

struct GlbDocument::Impl {
  json gltf;
  std::vector<GlbNode> nodes;
  std::string bin;
  /// Image index by a hash of its bytes; each with the bytes' place in bin.
  struct Image {
    size_t offset = 0, size = 0;
    int index = 0;
  };
  std::map<size_t, std::vector<Image>> images_by_hash;

  /// Appends `size` bytes on a 4-byte boundary and returns the new buffer view's index.
  int addView(const void* data, size_t size, int target) {
    while (bin.size() % 4 != 0) bin.push_back(0);
    json view = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", size}};
    if (target != 0) view["target"] = target;
    bin.append(static_cast<const char*>(data), size);
    gltf["bufferViews"].push_back(std::move(view));
    return static_cast<int>(gltf["bufferViews"].size()) - 1;
  }

  int addAccessor(json accessor) {
    gltf["accessors"].push_back(std::move(accessor));
    return static_cast<int>(gltf["accessors"].size()) - 1;
  }

  /// The image (and texture: one each) of these bytes, embedded on first use.
  int image(const Material& m) {
    const std::string_view bytes(reinterpret_cast<const char*>(m.texture_bytes.data()),
                                 m.texture_bytes.size());
    std::vector<Image>& same = images_by_hash[std::hash<std::string_view>{}(bytes)];
    for (const Image& seen : same) {
      if (std::string_view(bin).substr(seen.offset, seen.size) == bytes) return seen.index;
    }
    json& images = gltf["images"];
    while (bin.size() % 4 != 0) bin.push_back(0);
    Image entry{bin.size(), bytes.size(), static_cast<int>(images.size())};
    json image = {{"bufferView", addView(bytes.data(), bytes.size(), 0)},
                  {"mimeType", m.texture_mime}};
    if (!m.texture_name.empty()) image["name"] = m.texture_name;
    images.push_back(std::move(image));
    gltf["textures"].push_back({{"sampler", 0}, {"source", entry.index}});
    same.push_back(entry);
    return entry.index;
  }

  json attributes(const Mesh& mesh, Vec3 origin);
  int material(const Material& m, size_t index, bool has_uvs, bool double_sided);
  int indices(const Mesh& mesh, const std::vector<uint32_t>& triangles);
  json nodeJson(const GlbNode& node) const;
};

/// The shared vertex attributes, recentred on `origin` and converted to glTF axes.
json GlbDocument::Impl::attributes(const Mesh& mesh, Vec3 origin) {
  const size_t vertex_count = mesh.vertexCount();
  std::vector<float> converted(3 * vertex_count);
  std::array<float, 3> low{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                           std::numeric_limits<float>::max()};
  std::array<float, 3> high{-low[0], -low[1], -low[2]};
  for (size_t i = 0; i < vertex_count; ++i) {
    const float* p = &mesh.positions[3 * i];
    const Vec3 local{static_cast<float>(p[0] - origin.x), static_cast<float>(p[1] - origin.y),
                     static_cast<float>(p[2] - origin.z)};
    const Vec3 g = gltfFromCanonical(local);
    const float q[3] = {static_cast<float>(g.x), static_cast<float>(g.y), static_cast<float>(g.z)};
    for (size_t c = 0; c < 3; ++c) {
      converted[3 * i + c] = q[c];
      low[c] = std::min(low[c], q[c]);
      high[c] = std::max(high[c], q[c]);
    }
  }
  json out;
  out["POSITION"] = addAccessor({{"bufferView", addView(converted.data(), converted.size() * 4, kArrayBuffer)},
                                 {"componentType", kFloat},
                                 {"count", vertex_count},
                                 {"type", "VEC3"},
                                 {"min", low},
                                 {"max", high}});
  if (mesh.normals.size() == 3 * vertex_count) {
    for (size_t i = 0; i < vertex_count; ++i) {
      const float* n = &mesh.normals[3 * i];
      const Vec3 g = gltfFromCanonical({n[0], n[1], n[2]});
      converted[3 * i] = static_cast<float>(g.x);
      converted[3 * i + 1] = static_cast<float>(g.y);
      converted[3 * i + 2] = static_cast<float>(g.z);
    }
    out["NORMAL"] = addAccessor({{"bufferView", addView(converted.data(), converted.size() * 4, kArrayBuffer)},
                                 {"componentType", kFloat},
                                 {"count", vertex_count},
                                 {"type", "VEC3"}});
  }
  if (mesh.uvs.size() == 2 * vertex_count) {
    out["TEXCOORD_0"] = addAccessor({{"bufferView", addView(mesh.uvs.data(), mesh.uvs.size() * 4, kArrayBuffer)},
                                     {"componentType", kFloat},
                                     {"count", vertex_count},
                                     {"type", "VEC2"}});
  }
  return out;
}

/// A glTF material of `m` (the mesh's material `index`), its texture embedded if it has one.
int GlbDocument::Impl::material(const Material& m, size_t index, bool has_uvs, bool double_sided) {
  json pbr = {{"baseColorFactor", {m.base_colour[0], m.base_colour[1], m.base_colour[2], m.opacity}},
              {"metallicFactor", 0.0},
              {"roughnessFactor", 0.8}};
  const bool embeddable = !m.texture_bytes.empty() &&
                          (m.texture_mime == "image/png" || m.texture_mime == "image/jpeg");
  if (embeddable && has_uvs) pbr["baseColorTexture"] = {{"index", image(m)}};
  json entry = {{"name", m.name.empty() ? "material" + std::to_string(index) : m.name},
                {"pbrMetallicRoughness", std::move(pbr)},
                {"doubleSided", double_sided}};
  if (m.opacity < 1.0f) entry["alphaMode"] = "BLEND";
  gltf["materials"].push_back(std::move(entry));
  return static_cast<int>(gltf["materials"].size()) - 1;
}

/// The index accessor of these triangles: unsigned short when the mesh allows, else unsigned int.
int GlbDocument::Impl::indices(const Mesh& mesh, const std::vector<uint32_t>& triangles) {
  const bool short_indices = mesh.vertexCount() <= 65535;
  int view = 0;
  if (short_indices) {
    std::vector<uint16_t> out;
    out.reserve(triangles.size() * 3);
    for (const uint32_t t : triangles) {
      for (size_t k = 0; k < 3; ++k) out.push_back(static_cast<uint16_t>(mesh.indices[3 * t + k]));
    }
    view = addView(out.data(), out.size() * 2, kElementArrayBuffer);
  } else {
    std::vector<uint32_t> out;
    out.reserve(triangles.size() * 3);
    for (const uint32_t t : triangles) {
      for (size_t k = 0; k < 3; ++k) out.push_back(mesh.indices[3 * t + k]);
    }
    view = addView(out.data(), out.size() * 4, kElementArrayBuffer);
  }
  return addAccessor({{"bufferView", view},
                      {"componentType", short_indices ? kUnsignedShort : kUnsignedInt},
                      {"count", triangles.size() * 3},
                      {"type", "SCALAR"}});
}

json GlbDocument::Impl::nodeJson(const GlbNode& node) const {
  json out = json::object();
  if (!node.name.empty()) out["name"] = node.name;
  if (node.mesh >= 0) out["mesh"] = node.mesh;
  if (node.camera >= 0) out["camera"] = node.camera;
  if (node.translation) out["translation"] = gltfPoint(*node.translation);
  if (node.look_at) {
    out["rotation"] = lookRotation(node.translation.value_or(Vec3{}), *node.look_at, node.look_up);
  } else if (node.yaw_rad) {
    out["rotation"] = yawRotation(*node.yaw_rad);
  }
  if (node.scale) out["scale"] = gltfScale(*node.scale);
  if (!node.children.empty()) out["children"] = node.children;
  return out;
}

GlbDocument::GlbDocument(std::string generator) : impl_(std::make_unique<Impl>()) {
  json& g = impl_->gltf;
  g["asset"] = {{"version", "2.0"}, {"generator", std::move(generator)}};
  for (const char* key : {"bufferViews", "accessors", "meshes", "materials", "images", "textures"}) {
    g[key] = json::array();
  }
}
GlbDocument::GlbDocument(GlbDocument&&) noexcept = default;
GlbDocument& GlbDocument::operator=(GlbDocument&&) noexcept = default;
GlbDocument::~GlbDocument() = default;

Result<int> GlbDocument::addMesh(const Mesh& mesh, const GlbMeshOptions& options) {
  const std::string what = options.name.empty() ? "the mesh" : "mesh '" + options.name + "'";
  if (Status checked = checkMesh(mesh, what); !checked) return checked.error();
  std::vector<Material> default_materials;
  const std::vector<Material>& materials = mesh.materials.empty() ? default_materials : mesh.materials;
  if (mesh.materials.empty()) default_materials.emplace_back().name = "default";

  // Triangles grouped by material.
  std::vector<std::vector<uint32_t>> triangles_of(materials.size());
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    triangles_of[mesh.triangle_material.empty() ? 0 : mesh.triangle_material[t]].push_back(
        static_cast<uint32_t>(t));
  }

  // Shared attributes, then one primitive per used material.
  const json attributes = impl_->attributes(mesh, options.origin);
  const bool has_uvs = mesh.uvs.size() == 2 * mesh.vertexCount();
  json primitives = json::array();
  for (size_t m = 0; m < materials.size(); ++m) {
    if (triangles_of[m].empty()) continue;
    const int material = impl_->material(materials[m], m, has_uvs, options.double_sided);
    const int indices = impl_->indices(mesh, triangles_of[m]);
    primitives.push_back({{"attributes", attributes}, {"indices", indices}, {"material", material}, {"mode", 4}});
  }
  json entry = {{"primitives", std::move(primitives)}};
  if (!options.name.empty()) entry["name"] = options.name;
  impl_->gltf["meshes"].push_back(std::move(entry));
  return static_cast<int>(impl_->gltf["meshes"].size()) - 1;
}

int GlbDocument::addNode(GlbNode node) {
  impl_->nodes.push_back(std::move(node));
  return static_cast<int>(impl_->nodes.size()) - 1;
}

GlbNode& GlbDocument::node(int index) { return impl_->nodes.at(static_cast<size_t>(index)); }

int GlbDocument::addCamera(const GlbCamera& camera) {
  json& cameras = impl_->gltf["cameras"];
  cameras.push_back({{"type", "perspective"},
                     {"name", camera.name},
                     {"perspective",
                      {{"yfov", camera.yfov_rad},
                       {"aspectRatio", camera.aspect_ratio},
                       {"znear", camera.znear_m},
                       {"zfar", camera.zfar_m}}}});
  return static_cast<int>(cameras.size()) - 1;
}

void GlbDocument::setCopyright(std::string text) { impl_->gltf["asset"]["copyright"] = std::move(text); }

Result<std::string> GlbDocument::finish(const std::vector<int>& roots, const std::string& scene_name,
                                        const std::string& scene_extras_json) const {
  json gltf = impl_->gltf;
  auto extras = [](const std::string& text, const std::string& what) -> Result<json> {
    json parsed = json::parse(text, nullptr, /*allow_exceptions=*/false);
    if (!parsed.is_object()) return fail("the extras of " + what + " are not a JSON object");
    return parsed;
  };
  json& nodes = gltf["nodes"] = json::array();
  for (const GlbNode& node : impl_->nodes) {
    json entry = impl_->nodeJson(node);
    if (!node.extras_json.empty()) {
      Result<json> e = extras(node.extras_json, "node '" + node.name + "'");
      if (!e) return e.error();
      entry["extras"] = std::move(*e);
    }
    nodes.push_back(std::move(entry));
  }
  json scene = {{"nodes", roots}};
  if (!scene_name.empty()) scene["name"] = scene_name;
  if (!scene_extras_json.empty()) {
    Result<json> e = extras(scene_extras_json, "the scene");
    if (!e) return e.error();
    scene["extras"] = std::move(*e);
  }
  gltf["scenes"] = json::array({std::move(scene)});
  gltf["scene"] = 0;
  if (gltf["images"].empty()) {
    gltf.erase("images");
    gltf.erase("textures");
  } else {
    gltf["samplers"] = json::array(
        {{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}}});
  }
  std::string bin = impl_->bin;
  while (bin.size() % 4 != 0) bin.push_back(0);
  gltf["buffers"] = json::array({{{"byteLength", bin.size()}}});

  // GLB container: header, JSON chunk (space padded), BIN chunk (zero padded).
  std::string text = gltf.dump();
  while (text.size() % 4 != 0) text.push_back(' ');
  const size_t total = 12 + 8 + text.size() + 8 + bin.size();
  if (total > std::numeric_limits<uint32_t>::max()) {
    return fail("the document is larger than GLB's 4 GB limit");
  }
  std::string out;
  out.reserve(total);
  appendU32(out, 0x46546C67);  // "glTF"
  appendU32(out, 2);
  appendU32(out, static_cast<uint32_t>(total));
  appendU32(out, static_cast<uint32_t>(text.size()));
  appendU32(out, 0x4E4F534A);  // "JSON"
  out += text;
  appendU32(out, static_cast<uint32_t>(bin.size()));
  appendU32(out, 0x004E4942);  // "BIN\0"
  out += bin;
  return out;
}

Status writeModelGlb(const Mesh& canonical_mesh, const std::string& path) {
  GlbDocument document("sceneseer kbuild");
  Result<int> mesh = document.addMesh(canonical_mesh);
  if (!mesh) return fail("cannot write '" + path + "': " + mesh.error().message);
  GlbNode node;
  node.mesh = *mesh;
  const int root = document.addNode(std::move(node));
  Result<std::string> bytes = document.finish({root});
  if (!bytes) return fail("cannot write '" + path + "': " + bytes.error().message);
  return writeFileAtomically(*bytes, path);
}

}  // namespace kb
