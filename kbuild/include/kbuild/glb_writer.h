// Writes a canonical-frame Mesh as a binary glTF 2.0 file (.glb) for the model store.
//
// The file is self-contained (one buffer, textures embedded) and +Y up with the front towards
// +Z as glTF expects, so any viewer shows the model upright: gltf = (x, z, -y) of ours.
// Writes are atomic (temporary file beside the target, then rename), so a reader never sees a
// half-written model and an interrupted import leaves no truncated GLB behind.
#pragma once

#include <string>

#include "kb/result.h"
#include "kbuild/mesh.h"

namespace kbuild {

/// Writes `canonical_mesh` (canonical frame, metres) to `path` as GLB: one mesh, one
/// primitive per material that has triangles (POSITION, NORMAL if present, TEXCOORD_0 if
/// present, indices as unsigned short when fewer than 65536 vertices, else unsigned int), one
/// PBR material each (baseColorFactor = base_colour + opacity, metallic 0, double-sided,
/// alphaMode BLEND when opacity < 1, baseColorTexture when texture_bytes holds a PNG or JPEG;
/// identical images are embedded once). An existing file at `path` is replaced.
/// Precondition: the folder of `path` exists.
/// Errors: an empty mesh, inconsistent arrays (index or material out of range), or a file
/// that cannot be written or renamed (the temporary file is removed).
kb::Status writeGlb(const Mesh& canonical_mesh, const std::string& path);

}  // namespace kbuild
