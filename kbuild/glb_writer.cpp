// writeGlb(): builds the glTF JSON with nlohmann_json and the binary chunk by hand; the GLB
// container is three headers and two padded chunks, which needs no glTF library.
//
// Vertex attributes are written once and shared by all primitives; each primitive has its own
// index accessor. Every buffer view starts on a 4-byte boundary as the spec requires.
#include "kbuild/glb_writer.h"

#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <system_error>

namespace kbuild {

namespace {

using nlohmann::json;

constexpr int kFloat = 5126, kUnsignedShort = 5123, kUnsignedInt = 5125;
constexpr int kArrayBuffer = 34962, kElementArrayBuffer = 34963;

std::atomic<unsigned> temp_counter{0};

class BinaryChunk {
 public:
  /// Appends `size` bytes on a 4-byte boundary and returns the new buffer view's index.
  size_t addView(json& views, const void* data, size_t size, int target) {
    while (bytes_.size() % 4 != 0) bytes_.push_back(0);
    json view = {{"buffer", 0}, {"byteOffset", bytes_.size()}, {"byteLength", size}};
    if (target != 0) view["target"] = target;
    const unsigned char* begin = static_cast<const unsigned char*>(data);
    bytes_.insert(bytes_.end(), begin, begin + size);
    views.push_back(std::move(view));
    return views.size() - 1;
  }
  std::vector<unsigned char>& bytes() { return bytes_; }

 private:
  std::vector<unsigned char> bytes_;
};

void appendU32(std::vector<unsigned char>& out, uint32_t value) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<unsigned char>(value >> (8 * i)));
}

kb::Status writeFileAtomically(const std::vector<unsigned char>& bytes, const std::string& path) {
  const std::string temp =
      path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(temp_counter.fetch_add(1));
  std::FILE* file = std::fopen(temp.c_str(), "wb");
  if (file == nullptr) {
    return kb::fail("cannot write '" + path + "': " + std::strerror(errno));
  }
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  const int saved_errno = errno;
  const bool closed = std::fclose(file) == 0;
  std::error_code error;
  if (!written || !closed) {
    std::filesystem::remove(temp, error);
    return kb::fail("cannot write '" + path + "': " + std::strerror(written ? errno : saved_errno));
  }
  std::filesystem::rename(temp, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temp, ignored);
    return kb::fail("cannot replace '" + path + "': " + error.message());
  }
  return kb::ok();
}

}  // namespace

kb::Status writeGlb(const Mesh& mesh, const std::string& path) {
  const size_t vertex_count = mesh.vertexCount();
  const size_t triangle_count = mesh.triangleCount();
  if (vertex_count == 0 || triangle_count == 0) {
    return kb::fail("cannot write '" + path + "': the mesh has no triangles");
  }
  if (mesh.positions.size() != 3 * vertex_count || mesh.indices.size() != 3 * triangle_count) {
    return kb::fail("cannot write '" + path + "': position or index array has a partial element");
  }
  if (vertex_count > std::numeric_limits<uint32_t>::max()) {
    return kb::fail("cannot write '" + path + "': too many vertices for glTF");
  }
  if (!mesh.triangle_material.empty() && mesh.triangle_material.size() != triangle_count) {
    return kb::fail("cannot write '" + path + "': triangle_material has " +
                    std::to_string(mesh.triangle_material.size()) + " entries for " +
                    std::to_string(triangle_count) + " triangles");
  }
  const bool has_normals = mesh.normals.size() == 3 * vertex_count;
  const bool has_uvs = mesh.uvs.size() == 2 * vertex_count;
  std::vector<Material> default_materials;
  const std::vector<Material>& materials =
      mesh.materials.empty() ? default_materials : mesh.materials;
  if (mesh.materials.empty()) default_materials.emplace_back().name = "default";

  // Triangles grouped by material.
  std::vector<std::vector<uint32_t>> triangles_of(materials.size());
  for (size_t t = 0; t < triangle_count; ++t) {
    const uint32_t m = mesh.triangle_material.empty() ? 0 : mesh.triangle_material[t];
    if (m >= materials.size()) {
      return kb::fail("cannot write '" + path + "': triangle " + std::to_string(t) +
                      " uses material " + std::to_string(m) + " of " +
                      std::to_string(materials.size()));
    }
    for (int k = 0; k < 3; ++k) {
      const uint32_t index = mesh.indices[3 * t + static_cast<size_t>(k)];
      if (index >= vertex_count) {
        return kb::fail("cannot write '" + path + "': triangle " + std::to_string(t) +
                        " refers to vertex " + std::to_string(index) + " of " +
                        std::to_string(vertex_count));
      }
    }
    triangles_of[m].push_back(static_cast<uint32_t>(t));
  }

  json gltf;
  gltf["asset"] = {{"version", "2.0"}, {"generator", "sceneseer kbuild"}};
  gltf["scene"] = 0;
  gltf["scenes"] = json::array({{{"nodes", {0}}}});
  gltf["nodes"] = json::array({{{"mesh", 0}}});
  json& views = gltf["bufferViews"] = json::array();
  json& accessors = gltf["accessors"] = json::array();
  BinaryChunk bin;

  // Shared vertex attributes, converted to glTF axes: (x, y, z) -> (x, z, -y).
  std::vector<float> converted(3 * vertex_count);
  std::array<float, 3> low{std::numeric_limits<float>::max(), std::numeric_limits<float>::max(),
                           std::numeric_limits<float>::max()};
  std::array<float, 3> high{-low[0], -low[1], -low[2]};
  for (size_t i = 0; i < vertex_count; ++i) {
    const float* p = &mesh.positions[3 * i];
    const float q[3] = {p[0], p[2], -p[1]};
    for (int c = 0; c < 3; ++c) {
      converted[3 * i + static_cast<size_t>(c)] = q[c];
      low[static_cast<size_t>(c)] = std::min(low[static_cast<size_t>(c)], q[c]);
      high[static_cast<size_t>(c)] = std::max(high[static_cast<size_t>(c)], q[c]);
    }
  }
  json attributes;
  accessors.push_back(
      {{"bufferView", bin.addView(views, converted.data(), converted.size() * 4, kArrayBuffer)},
       {"componentType", kFloat},
       {"count", vertex_count},
       {"type", "VEC3"},
       {"min", low},
       {"max", high}});
  attributes["POSITION"] = accessors.size() - 1;
  if (has_normals) {
    for (size_t i = 0; i < vertex_count; ++i) {
      const float* n = &mesh.normals[3 * i];
      converted[3 * i] = n[0];
      converted[3 * i + 1] = n[2];
      converted[3 * i + 2] = -n[1];
    }
    accessors.push_back(
        {{"bufferView", bin.addView(views, converted.data(), converted.size() * 4, kArrayBuffer)},
         {"componentType", kFloat},
         {"count", vertex_count},
         {"type", "VEC3"}});
    attributes["NORMAL"] = accessors.size() - 1;
  }
  if (has_uvs) {
    accessors.push_back(
        {{"bufferView", bin.addView(views, mesh.uvs.data(), mesh.uvs.size() * 4, kArrayBuffer)},
         {"componentType", kFloat},
         {"count", vertex_count},
         {"type", "VEC2"}});
    attributes["TEXCOORD_0"] = accessors.size() - 1;
  }
  converted = {};

  // Materials, textures and one primitive per used material.
  json& primitives = gltf["meshes"] = json::array({{{"primitives", json::array()}}});
  json& primitive_list = primitives[0]["primitives"];
  json gltf_materials = json::array(), images = json::array(), textures = json::array();
  std::vector<const Material*> embedded;  // Material whose bytes each image holds.
  const bool short_indices = vertex_count <= 65535;
  for (size_t m = 0; m < materials.size(); ++m) {
    if (triangles_of[m].empty()) continue;
    const Material& material = materials[m];
    json pbr = {{"baseColorFactor",
                 {material.base_colour[0], material.base_colour[1], material.base_colour[2],
                  material.opacity}},
                {"metallicFactor", 0.0},
                {"roughnessFactor", 0.8}};
    const bool embeddable =
        !material.texture_bytes.empty() &&
        (material.texture_mime == "image/png" || material.texture_mime == "image/jpeg");
    if (embeddable && has_uvs) {
      size_t image = embedded.size();
      for (size_t e = 0; e < embedded.size(); ++e) {
        if (embedded[e]->texture_bytes == material.texture_bytes) {
          image = e;
          break;
        }
      }
      if (image == embedded.size()) {
        embedded.push_back(&material);
        json entry = {{"bufferView", bin.addView(views, material.texture_bytes.data(),
                                                 material.texture_bytes.size(), 0)},
                      {"mimeType", material.texture_mime}};
        if (!material.texture_name.empty()) entry["name"] = material.texture_name;
        images.push_back(std::move(entry));
        textures.push_back({{"sampler", 0}, {"source", image}});
      }
      pbr["baseColorTexture"] = {{"index", image}};
    }
    json entry = {{"name", material.name.empty() ? "material" + std::to_string(m) : material.name},
                  {"pbrMetallicRoughness", std::move(pbr)},
                  {"doubleSided", true}};
    if (material.opacity < 1.0f) entry["alphaMode"] = "BLEND";
    gltf_materials.push_back(std::move(entry));

    const std::vector<uint32_t>& triangles = triangles_of[m];
    size_t view = 0;
    if (short_indices) {
      std::vector<uint16_t> indices;
      indices.reserve(triangles.size() * 3);
      for (const uint32_t t : triangles) {
        for (size_t k = 0; k < 3; ++k)
          indices.push_back(static_cast<uint16_t>(mesh.indices[3 * t + k]));
      }
      view = bin.addView(views, indices.data(), indices.size() * 2, kElementArrayBuffer);
    } else {
      std::vector<uint32_t> indices;
      indices.reserve(triangles.size() * 3);
      for (const uint32_t t : triangles) {
        for (size_t k = 0; k < 3; ++k) indices.push_back(mesh.indices[3 * t + k]);
      }
      view = bin.addView(views, indices.data(), indices.size() * 4, kElementArrayBuffer);
    }
    accessors.push_back({{"bufferView", view},
                         {"componentType", short_indices ? kUnsignedShort : kUnsignedInt},
                         {"count", triangles.size() * 3},
                         {"type", "SCALAR"}});
    primitive_list.push_back({{"attributes", attributes},
                              {"indices", accessors.size() - 1},
                              {"material", gltf_materials.size() - 1},
                              {"mode", 4}});
  }
  gltf["materials"] = std::move(gltf_materials);
  if (!images.empty()) {
    gltf["images"] = std::move(images);
    gltf["textures"] = std::move(textures);
    gltf["samplers"] = json::array(
        {{{"magFilter", 9729}, {"minFilter", 9987}, {"wrapS", 10497}, {"wrapT", 10497}}});
  }
  std::vector<unsigned char>& binary = bin.bytes();
  while (binary.size() % 4 != 0) binary.push_back(0);
  gltf["buffers"] = json::array({{{"byteLength", binary.size()}}});

  // GLB container: header, JSON chunk (space padded), BIN chunk (zero padded).
  std::string text = gltf.dump();
  while (text.size() % 4 != 0) text.push_back(' ');
  const size_t total = 12 + 8 + text.size() + 8 + binary.size();
  if (total > std::numeric_limits<uint32_t>::max()) {
    return kb::fail("cannot write '" + path + "': the model is larger than GLB's 4 GB limit");
  }
  std::vector<unsigned char> file;
  file.reserve(total);
  appendU32(file, 0x46546C67);  // "glTF"
  appendU32(file, 2);
  appendU32(file, static_cast<uint32_t>(total));
  appendU32(file, static_cast<uint32_t>(text.size()));
  appendU32(file, 0x4E4F534A);  // "JSON"
  file.insert(file.end(), text.begin(), text.end());
  appendU32(file, static_cast<uint32_t>(binary.size()));
  appendU32(file, 0x004E4942);  // "BIN\0"
  file.insert(file.end(), binary.begin(), binary.end());
  return writeFileAtomically(file, path);
}

}  // namespace kbuild
