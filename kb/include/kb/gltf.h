// glTF 2.0 in and out: the model store's GLB codec, the reader of users' glTF files and the
// writer of whole-scene GLB documents. The one place of the project that knows glTF.
//
// Axis convention, converted here and nowhere else: glTF is +Y up with a model's front towards
// +Z, the project's frame is +Z up with the front towards -Y, so gltf = (x, z, -y) and
// ours = (x, -z, y) (docs/conventions.md). The model store's GLB files are written from
// canonical-frame meshes by writeModelGlb() and read back into the canonical frame by
// readModelGlb(); readGltf() reads any user file as it is, in glTF's frame, for kbuild's
// canonicaliser to place with the catalog's up and front axes.
//
// Reading goes through tinygltf (gltf_reader_tinygltf.cpp, the only file that includes it);
// writing builds the JSON and the GLB container by hand (glb_writer.cpp), which needs no glTF
// library. Images are kept encoded.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "kb/geometry.h"
#include "kb/mesh.h"
#include "kb/result.h"

namespace kb {

/// glTF coordinates of a point or direction of the project's frame: (x, z, -y).
inline Vec3 gltfFromCanonical(Vec3 p) { return {p.x, p.z, -p.y}; }
/// The project's coordinates of a glTF point or direction: (x, -z, y).
inline Vec3 canonicalFromGltf(Vec3 g) { return {g.x, -g.z, g.y}; }

/// Reads a glTF 2.0 file (.gltf with external or embedded buffers, or binary .glb, told apart
/// by its signature) in glTF's own frame (+Y up, front +Z, metres). Every triangle primitive
/// reachable from the default scene (or, without scenes, from the root nodes) is loaded with
/// node transforms applied to positions and (inverse-transpose) normals. Primitives without
/// normals get area-weighted vertex normals. UVs are TEXCOORD_0 (v = 0 at the image's top).
/// One Material per glTF material used: base_colour and opacity from baseColorFactor (opacity
/// 1 unless alphaMode is BLEND), the baseColorTexture's encoded image in texture_bytes with its
/// mean colour. Errors (each naming the file): unreadable or invalid file (tinygltf's message),
/// an accessor that is sparse, out of its buffer or of an unsupported type, an index out of
/// range, no triangles, a non-finite coordinate, all vertices at one point. Points, lines and
/// strips are skipped with a message in `warnings` (when given).
Result<Mesh> readGltf(const std::string& path, std::vector<std::string>* warnings = nullptr);

/// Reads a GLB of the model store (written by writeModelGlb) into the canonical frame, as
/// readGltf() does but with missing normals left missing: a mesh whose file lacks them for any
/// primitive has no normals (consumers then use face normals, as the writer's source had none).
/// Errors: as readGltf().
Result<Mesh> readModelGlb(const std::string& path);

/// Writes `canonical_mesh` (canonical frame, metres) to `path` as a self-contained GLB for the
/// model store: one mesh, one primitive per material that has triangles (POSITION, NORMAL if
/// present, TEXCOORD_0 if present, shared by the primitives; indices as unsigned short when
/// fewer than 65536 vertices, else unsigned int), one PBR material each (baseColorFactor =
/// base_colour + opacity, metallic 0, double-sided, alphaMode BLEND when opacity < 1,
/// baseColorTexture when texture_bytes holds a PNG or JPEG and the mesh has UVs; identical
/// images are embedded once). The write is atomic (a temporary file beside the target, then
/// rename); an existing file is replaced. Precondition: the folder of `path` exists.
/// Errors: an empty mesh, inconsistent arrays (index or material out of range), or a file
/// that cannot be written or renamed (the temporary file is removed).
Status writeModelGlb(const Mesh& canonical_mesh, const std::string& path);

/// How GlbDocument::addMesh writes a mesh.
struct GlbMeshOptions {
  Vec3 origin;             ///< This point of the mesh becomes the glTF mesh's origin. [m]
  std::string name;        ///< The glTF mesh's name, or none when empty.
  bool double_sided = true;  ///< Its materials' doubleSided.
};

/// A node of a GlbDocument. Placement is in the project's frame, relative to the parent node.
struct GlbNode {
  std::string name;
  int mesh = -1;    ///< From addMesh(), or -1.
  int camera = -1;  ///< From addCamera(), or -1.
  std::optional<Vec3> translation;  ///< [m]
  std::optional<double> yaw_rad;    ///< A turn about +Z. [rad]
  /// For a camera node: turned to look from `translation` at this point with `look_up` up
  /// (glTF cameras look down their -Z with +Y up). Overrides yaw_rad.
  std::optional<Vec3> look_at;
  Vec3 look_up{0, 0, 1};
  std::optional<Vec3> scale;  ///< Per axis of the project's frame.
  std::vector<int> children;
  std::string extras_json;  ///< A JSON object's text for the node's extras, or empty.
};

/// A perspective camera of a GlbDocument.
struct GlbCamera {
  std::string name;
  double yfov_rad = 1.0;
  double aspect_ratio = 4.0 / 3.0;
  double znear_m = 0.05, zfar_m = 100.0;
};

/// A glTF document assembled in memory and written as GLB bytes: meshes (converted to glTF's
/// axes, their materials and textures; equal images embedded once across the document), a
/// node tree, cameras and the default scene. writeModelGlb() is one mesh under one node.
class GlbDocument {
 public:
  /// `generator` goes into asset.generator.
  explicit GlbDocument(std::string generator);
  GlbDocument(GlbDocument&&) noexcept;
  GlbDocument& operator=(GlbDocument&&) noexcept;
  ~GlbDocument();

  /// Adds a mesh (as writeModelGlb describes its primitives and materials) and returns its
  /// glTF index. Errors: an empty mesh, or an index or material out of range (the message
  /// starts with the mesh's name or "the mesh").
  Result<int> addMesh(const Mesh& mesh, const GlbMeshOptions& options = {});
  /// Adds a node and returns its index.
  int addNode(GlbNode node);
  /// The node of that index, to change before finish(). Precondition: from addNode().
  GlbNode& node(int index);
  /// Adds a camera and returns its index.
  int addCamera(const GlbCamera& camera);
  /// asset.copyright.
  void setCopyright(std::string text);

  /// The GLB bytes of the document, with one scene of the given root nodes (named and with
  /// extras when those are not empty). Errors: an extras text that is not a JSON object (the
  /// node named), a document larger than GLB's 4 GB limit.
  Result<std::string> finish(const std::vector<int>& roots, const std::string& scene_name = "",
                             const std::string& scene_extras_json = "") const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace kb
