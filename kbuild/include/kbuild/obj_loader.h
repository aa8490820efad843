// Wavefront OBJ loading (with its MTL libraries and diffuse textures) into a Mesh.
//
// Everything is read through a FileSource, so a model inside a .sh3f zip and one in a user
// folder load the same way. The mesh stays in the OBJ's own frame and units (Sweet Home 3D
// models are +Y up, front +Z, arbitrary units); canonicalise() moves it into the KB frame.
#pragma once

#include <string>
#include <vector>

#include "kb/result.h"
#include "kbuild/file_source.h"
#include "kb/mesh.h"

namespace kbuild {

/// Loads the OBJ at `obj_path` in `files` (tinyobjloader), triangulating polygons and
/// de-indexing so that position, normal and UV share one index. MTL libraries and textures
/// are looked up relative to the OBJ's folder; a texture given as an absolute or foreign path
/// is also tried by its base name there.
///
/// Result: positions in OBJ units; normals when the file has them (corners without one get
/// their face's normal); uvs when the file has them, flipped to the glTF convention (v = 0 at
/// the image's top row); one Material per material actually used (Kd -> base_colour, d ->
/// opacity, map_Kd -> texture_bytes/texture_mime/texture_mean), and a default grey material
/// for faces without one.
///
/// Errors: OBJ missing or unreadable, a face line that does not parse or refers to a vertex
/// that does not exist, no triangles, a non-finite coordinate, all vertices at one point.
/// Not errors (the mesh loads with default colours, a message goes to `warnings` when given):
/// a missing MTL or texture, an undecodable texture, unknown material names.
kb::Result<kb::Mesh> loadObj(const FileSource& files, const std::string& obj_path,
                         std::vector<std::string>* warnings = nullptr);

}  // namespace kbuild
