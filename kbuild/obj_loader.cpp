// loadObj over tinyobjloader: the OBJ and its MTL files are parsed from memory (a streambuf
// over the bytes the FileSource returned, no copy), then de-indexed into a Mesh.
//
// De-indexing keeps, per OBJ position, a short chain of the output vertices made from it with
// different normal/UV indices; that is faster than hashing index triples and needs no key
// packing. Textures are read and decoded only for materials that faces actually use, once
// per file even when several materials share one image.
#include "kbuild/obj_loader.h"

#include <tiny_obj_loader.h>

#include <cctype>
#include <cmath>
#include <istream>
#include <map>
#include <set>
#include <streambuf>
#include <string_view>
#include <unordered_map>

#include "kb/utf8.h"
#include "kb/texture.h"

namespace kbuild {

namespace {

/// A read-only streambuf over bytes owned by someone else.
class MemoryBuffer : public std::streambuf {
 public:
  MemoryBuffer(const unsigned char* data, size_t size) {
    char* begin = const_cast<char*>(reinterpret_cast<const char*>(data));
    setg(begin, begin, begin + size);
  }
};

std::string baseName(std::string_view path) {
  const size_t slash = path.find_last_of("/\\");
  return std::string(slash == std::string_view::npos ? path : path.substr(slash + 1));
}

bool isForeignAbsolute(std::string_view path) {
  if (!path.empty() && (path[0] == '/' || path[0] == '\\')) return true;
  return path.size() >= 2 && path[1] == ':' && std::isalpha(static_cast<unsigned char>(path[0]));
}

/// The path of a file named in an MTL or OBJ, relative to `folder`: the name itself, or else
/// its base name in that folder. "" when neither exists.
std::string findReferenced(const FileSource& files, const std::string& folder,
                           const std::string& name) {
  std::string trimmed = name;
  while (!trimmed.empty() && (trimmed.back() == ' ' || trimmed.back() == '\r')) trimmed.pop_back();
  if (trimmed.empty()) return {};
  if (!isForeignAbsolute(trimmed)) {
    if (auto path = normaliseSourcePath(joinSourcePath(folder, trimmed));
        path && files.exists(*path)) {
      return *path;
    }
  }
  if (auto path = normaliseSourcePath(joinSourcePath(folder, baseName(trimmed)));
      path && files.exists(*path)) {
    return *path;
  }
  return {};
}

/// tinyobjloader's hook for "mtllib": reads the library through the FileSource.
class SourceMaterialReader : public tinyobj::MaterialReader {
 public:
  SourceMaterialReader(const FileSource& files, std::string folder, std::string where,
                       std::vector<std::string>& messages)
      : files_(files), folder_(std::move(folder)), where_(std::move(where)), messages_(messages) {}

  bool operator()(const std::string& mat_id, std::vector<tinyobj::material_t>* materials,
                  std::map<std::string, int>* mat_map, std::string* warn,
                  std::string* err) override {
    const std::string path = findReferenced(files_, folder_, mat_id);
    if (path.empty()) {
      messages_.push_back(where_ + ": material library '" + mat_id +
                          "' not found; default colours used");
      return false;
    }
    kb::Result<std::vector<unsigned char>> bytes = files_.read(path);
    if (!bytes) {
      messages_.push_back(where_ + ": " + bytes.error().message + "; default colours used");
      return false;
    }
    MemoryBuffer buffer(bytes->data(), bytes->size());
    std::istream stream(&buffer);
    tinyobj::LoadMtl(mat_map, materials, &stream, warn, err);
    return true;
  }

 private:
  const FileSource& files_;
  std::string folder_;
  std::string where_;
  std::vector<std::string>& messages_;
};

float clamp01(double value) {
  return static_cast<float>(std::isfinite(value) ? std::clamp(value, 0.0, 1.0) : 1.0);
}

struct LoadedTexture {
  std::vector<unsigned char> bytes;
  std::string mime;
  std::optional<std::array<float, 3>> mean;
};

// The OBJ parser keeps indices in an int and would wrap one that does not fit
// (99999999999 becomes 1215752191): face, line and point indices are checked here first, on
// the text, with their line numbers. Only the magnitude is checked; what they refer to is
// checked after parsing.
kb::Status checkIndexRange(std::string_view text, const std::string& where) {
  int line = 0;
  for (size_t begin = 0; begin < text.size();) {
    size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view row = text.substr(begin, end - begin);
    begin = end + 1;
    ++line;
    if (row.size() < 2 || (row[0] != 'f' && row[0] != 'l' && row[0] != 'p') || (row[1] != ' ' && row[1] != '\t')) {
      continue;
    }
    for (size_t i = 2; i < row.size();) {
      if (!std::isdigit(static_cast<unsigned char>(row[i]))) {
        ++i;
        continue;
      }
      size_t j = i;
      while (j < row.size() && std::isdigit(static_cast<unsigned char>(row[j]))) ++j;
      const std::string_view digits = row.substr(i, j - i);
      if (digits.size() > 10 || (digits.size() == 10 && digits > "2147483647")) {
        return kb::fail("cannot load " + where + ": line " + std::to_string(line) + ": index " +
                        std::string(digits) + " is far beyond any vertex of the file");
      }
      i = j;
    }
  }
  return kb::ok();
}

}  // namespace

kb::Result<kb::Mesh> loadObj(const FileSource& files, const std::string& obj_path,
                         std::vector<std::string>* warnings) {
  const std::string where = "OBJ '" + obj_path + "' in '" + files.describe() + "'";
  const std::string folder = parentFolder(normaliseSourcePath(obj_path).value_or(obj_path));

  // Parse; the OBJ text is freed at the end of the block, before the mesh is built.
  std::vector<std::string> messages;
  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> obj_materials;
  std::string warn, err;
  {
    kb::Result<std::vector<unsigned char>> obj_bytes = files.read(obj_path);
    if (!obj_bytes) return kb::fail("cannot load " + where + ": " + obj_bytes.error().message);
    const std::string_view text(reinterpret_cast<const char*>(obj_bytes->data()), obj_bytes->size());
    if (kb::Status s = checkIndexRange(text, where); !s) return s.error();
    MemoryBuffer buffer(obj_bytes->data(), obj_bytes->size());
    std::istream stream(&buffer);
    SourceMaterialReader reader(files, folder, where, messages);
    if (!tinyobj::LoadObj(&attrib, &shapes, &obj_materials, &warn, &err, &stream, &reader,
                          /*triangulate=*/true, /*default_vcols_fallback=*/false)) {
      std::string detail = err.empty() ? std::string("parse error") : err;
      while (!detail.empty() && (detail.back() == '\n' || detail.back() == '\r')) {
        detail.pop_back();
      }
      return kb::fail("cannot parse " + where + ": " + detail);
    }
  }
  // Names end up in the GLB's JSON, the KB and messages: invalid bytes are refused here.
  for (const tinyobj::material_t& m : obj_materials) {
    for (const auto& [what, name] : {std::pair<const char*, const std::string*>{"material name", &m.name},
                                     {"texture name", &m.diffuse_texname}}) {
      if (kb::Status s = kb::checkUtf8(*name, std::string("the ") + what + " '" + kb::printableUtf8(*name) + "'"); !s)
        return kb::fail("cannot load " + where + ": " + s.error().message);
    }
  }
  for (const tinyobj::shape_t& shape : shapes) {
    if (kb::Status s = kb::checkUtf8(shape.name, "the object name '" + kb::printableUtf8(shape.name) + "'"); !s)
      return kb::fail("cannot load " + where + ": " + s.error().message);
  }
  {
    std::set<std::string> seen;
    size_t start = 0;
    while (start < warn.size()) {
      size_t end = warn.find('\n', start);
      if (end == std::string::npos) end = warn.size();
      std::string line = warn.substr(start, end - start);
      start = end + 1;
      while (!line.empty() && (line.front() == '.' || line.front() == ' ')) line.erase(0, 1);
      if (line == "Degenerated face found") line = "faces with fewer than 3 corners are skipped";
      if (line.empty() || line.rfind("Failed to load material file", 0) == 0 ||
          line.rfind("Vertex normal indices out of bounds", 0) == 0 ||
          line.rfind("Vertex texcoord indices out of bounds", 0) == 0 ||
          line.rfind("Vertex indices out of bounds", 0) == 0) {
        continue;  // Reported by us, with more context.
      }
      if (seen.insert(line).second) messages.push_back(where + ": " + line);
    }
  }

  const int position_count = static_cast<int>(attrib.vertices.size() / 3);
  const int normal_count = static_cast<int>(attrib.normals.size() / 3);
  const int uv_count = static_cast<int>(attrib.texcoords.size() / 2);

  // First pass: count triangles, check indices, see which attributes are present.
  size_t triangle_count = 0;
  bool any_normal = false, any_uv = false, bad_normal = false, bad_uv = false;
  for (const tinyobj::shape_t& shape : shapes) {
    size_t offset = 0;
    for (const unsigned char corners : shape.mesh.num_face_vertices) {
      if (corners == 3) {
        ++triangle_count;
        for (size_t k = 0; k < 3; ++k) {
          const tinyobj::index_t& index = shape.mesh.indices[offset + k];
          if (index.vertex_index < 0 || index.vertex_index >= position_count) {
            const std::string in_shape = shape.name.empty() ? "" : " in '" + shape.name + "'";
            return kb::fail("cannot load " + where + ": a face" + in_shape +
                            " refers to vertex " + std::to_string(index.vertex_index + 1) +
                            " but the file has " + std::to_string(position_count));
          }
          if (index.normal_index >= normal_count)
            bad_normal = true;
          else if (index.normal_index >= 0)
            any_normal = true;
          if (index.texcoord_index >= uv_count)
            bad_uv = true;
          else if (index.texcoord_index >= 0)
            any_uv = true;
        }
      }
      offset += corners;
    }
  }
  if (triangle_count == 0) return kb::fail("cannot load " + where + ": it has no faces");
  if (bad_normal) messages.push_back(where + ": some normal indices are out of range; ignored");
  if (bad_uv)
    messages.push_back(where + ": some texture coordinate indices are out of range; ignored");

  // Second pass: de-index.
  kb::Mesh mesh;
  mesh.indices.reserve(triangle_count * 3);
  mesh.triangle_material.reserve(triangle_count);
  mesh.positions.reserve(static_cast<size_t>(position_count) * 3);
  if (any_normal) mesh.normals.reserve(static_cast<size_t>(position_count) * 3);
  if (any_uv) mesh.uvs.reserve(static_cast<size_t>(position_count) * 2);
  std::vector<int32_t> chain_head(static_cast<size_t>(position_count), -1);
  std::vector<int32_t> chain_next;
  std::vector<std::pair<int32_t, int32_t>> chain_key;  // (normal, uv) of each output vertex.
  std::unordered_map<int, uint32_t> material_of;       // OBJ material id -> mesh material.
  int last_material_id = -2;  // Faces come in runs of one material: look up once per run.
  uint32_t last_material = 0;
  auto materialFor = [&](int material_id) {
    auto [it, inserted] = material_of.try_emplace(material_id, 0);
    if (inserted) {
      it->second = static_cast<uint32_t>(mesh.materials.size());
      kb::Material material;
      if (material_id >= 0) {
        const tinyobj::material_t& source = obj_materials[static_cast<size_t>(material_id)];
        material.name = source.name;
        for (int c = 0; c < 3; ++c) material.base_colour[c] = clamp01(source.diffuse[c]);
        material.opacity = clamp01(source.dissolve);
        material.texture_name = source.diffuse_texname;  // Resolved below.
      } else {
        material.name = "default";
      }
      mesh.materials.push_back(std::move(material));
    }
    return it->second;
  };

  for (const tinyobj::shape_t& shape : shapes) {
    size_t offset = 0;
    for (size_t face = 0; face < shape.mesh.num_face_vertices.size(); ++face) {
      const unsigned char corners = shape.mesh.num_face_vertices[face];
      if (corners != 3) {
        offset += corners;
        continue;
      }
      int material_id = face < shape.mesh.material_ids.size() ? shape.mesh.material_ids[face] : -1;
      if (material_id < 0 || material_id >= static_cast<int>(obj_materials.size()))
        material_id = -1;
      if (material_id != last_material_id) {
        last_material = materialFor(material_id);
        last_material_id = material_id;
      }
      mesh.triangle_material.push_back(last_material);

      // Flat normal, for corners without one.
      std::array<float, 3> flat{0, 0, 0};
      bool flat_done = false;
      for (size_t k = 0; k < 3; ++k) {
        const tinyobj::index_t& index = shape.mesh.indices[offset + k];
        const int v = index.vertex_index;
        const int vn = any_normal && index.normal_index < normal_count ? index.normal_index : -1;
        const int vt = any_uv && index.texcoord_index < uv_count ? index.texcoord_index : -1;
        const bool shareable = !any_normal || vn >= 0;
        int32_t found = -1;
        if (shareable) {
          for (int32_t c = chain_head[static_cast<size_t>(v)]; c >= 0;
               c = chain_next[static_cast<size_t>(c)]) {
            if (chain_key[static_cast<size_t>(c)] == std::make_pair(vn, vt)) {
              found = c;
              break;
            }
          }
        }
        if (found < 0) {
          found = static_cast<int32_t>(mesh.vertexCount());
          for (int c = 0; c < 3; ++c) {
            const float value =
                attrib.vertices[3 * static_cast<size_t>(v) + static_cast<size_t>(c)];
            if (!std::isfinite(value)) {
              return kb::fail("cannot load " + where + ": vertex " + std::to_string(v + 1) +
                              " has a non-finite coordinate");
            }
            mesh.positions.push_back(value);
          }
          if (any_normal) {
            if (vn >= 0) {
              for (int c = 0; c < 3; ++c) {
                mesh.normals.push_back(
                    attrib.normals[3 * static_cast<size_t>(vn) + static_cast<size_t>(c)]);
              }
            } else {
              if (!flat_done) {
                kb::Vec3 p[3];
                for (size_t j = 0; j < 3; ++j) {
                  const size_t w = static_cast<size_t>(shape.mesh.indices[offset + j].vertex_index);
                  p[j] = {attrib.vertices[3 * w], attrib.vertices[3 * w + 1],
                          attrib.vertices[3 * w + 2]};
                }
                const kb::Vec3 n = kb::cross(p[1] - p[0], p[2] - p[0]);
                const double len = kb::length(n);
                if (len > 0) flat = {float(n.x / len), float(n.y / len), float(n.z / len)};
                flat_done = true;
              }
              mesh.normals.insert(mesh.normals.end(), flat.begin(), flat.end());
            }
          }
          if (any_uv) {
            if (vt >= 0) {
              mesh.uvs.push_back(attrib.texcoords[2 * static_cast<size_t>(vt)]);
              mesh.uvs.push_back(1.0f - attrib.texcoords[2 * static_cast<size_t>(vt) + 1]);
            } else {
              mesh.uvs.push_back(0.0f);
              mesh.uvs.push_back(0.0f);
            }
          }
          if (shareable) {
            chain_next.push_back(chain_head[static_cast<size_t>(v)]);
            chain_key.emplace_back(vn, vt);
            chain_head[static_cast<size_t>(v)] = found;
          } else {
            chain_next.push_back(-1);
            chain_key.emplace_back(-1, -1);
          }
        }
        mesh.indices.push_back(static_cast<uint32_t>(found));
      }
      offset += 3;
    }
  }

  // Degenerate geometry.
  const kb::Vec3 size = mesh.bounds().size();
  if (std::max({size.x, size.y, size.z}) <= 0) {
    return kb::fail("cannot load " + where + ": all its vertices are at one point");
  }

  // Textures of the materials in use.
  std::unordered_map<std::string, LoadedTexture> textures;
  for (kb::Material& material : mesh.materials) {
    if (material.texture_name.empty()) continue;
    const std::string name = std::move(material.texture_name);
    material.texture_name.clear();
    const std::string path = findReferenced(files, folder, name);
    if (path.empty()) {
      messages.push_back(where + ": texture '" + name + "' of material '" + material.name +
                         "' not found; the material's colour is used instead");
      continue;
    }
    auto [it, inserted] = textures.try_emplace(path);
    LoadedTexture& texture = it->second;
    if (inserted) {
      kb::Result<std::vector<unsigned char>> bytes = files.read(path);
      if (!bytes) {
        messages.push_back(where + ": " + bytes.error().message);
        continue;
      }
      texture.mean = kb::meanTextureColour(*bytes);
      texture.mime = kb::textureMimeType(*bytes);
      if (!texture.mean) {
        messages.push_back(where + ": texture '" + path +
                           "' cannot be decoded; the material's colour is used instead");
      } else if (texture.mime.empty()) {
        messages.push_back(where + ": texture '" + path +
                           "' is neither PNG nor JPEG; only its mean colour is kept");
      }
      texture.bytes = std::move(*bytes);
    }
    if (!texture.mean) continue;
    material.texture_name = path;
    material.texture_mean = *texture.mean;
    material.has_texture_mean = true;
    if (!texture.mime.empty()) {
      material.texture_bytes = texture.bytes;
      material.texture_mime = texture.mime;
    }
  }

  if (warnings != nullptr) {
    warnings->insert(warnings->end(), std::make_move_iterator(messages.begin()),
                     std::make_move_iterator(messages.end()));
  }
  return mesh;
}

}  // namespace kbuild
