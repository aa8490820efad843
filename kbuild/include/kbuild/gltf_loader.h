// glTF 2.0 loading (.gltf with its external or embedded buffers, or binary .glb) into a Mesh.
//
// Used for user folders and to read back the model store's GLB files. The mesh stays in the
// file's frame (glTF: +Y up, front +Z, metres); canonicalise() moves it into the KB frame.
#pragma once

#include <string>
#include <vector>

#include "kb/result.h"
#include "kbuild/mesh.h"

namespace kbuild {

/// Loads every triangle primitive reachable from the default scene (or, without scenes, from
/// the root nodes), with node transforms applied to positions and (inverse-transpose) normals.
/// Primitives without normals get area-weighted vertex normals. UVs are TEXCOORD_0 (glTF
/// convention, v = 0 at the image's top). One Material per glTF material used: base_colour
/// and opacity from baseColorFactor (opacity 1 unless alphaMode is BLEND), the
/// baseColorTexture's encoded image in texture_bytes with its mean colour.
/// Errors: unreadable or invalid file (tinygltf's message), an accessor that is sparse, out
/// of its buffer or of an unsupported type, an index out of range, no triangles, a
/// non-finite coordinate, all vertices at one point. Points, lines and strips are skipped with
/// a message in `warnings` (when given).
kb::Result<Mesh> loadGltf(const std::string& path, std::vector<std::string>* warnings = nullptr);

}  // namespace kbuild
