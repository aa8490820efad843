// The PNG preview of a scene: one primary ray per pixel cast with Embree against every object
// mesh (instanced), the floor and the walls, flat Lambert shading with a directional light, an
// ambient term and a shadow ray, material colours per triangle from the model GLBs (times the
// mean texture colour). Meant to show where things are and which way they face, quickly enough
// to redraw after every edit command.
#pragma once

#include <string>
#include <vector>

#include "generate/model_mesh.h"
#include "generate/scene.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

struct RenderOptions {
  int threads = 2;      ///< Worker threads (rows are interleaved between them).
  bool shadows = true;  ///< One shadow ray per lit sample, to a disc-shaped light (soft shadows).
  int samples_per_pixel = 4;  ///< Stratified sub-pixel samples (1..16).
  /// Leave out walls the camera is outside of, so the room is visible from outside-ish views.
  bool cull_walls = true;
  ModelMeshCache* cache = nullptr;  ///< null: the process-wide cache.
  /// Receives one line per object drawn as a stand-in box because its model failed; may be null.
  std::vector<std::string>* warnings = nullptr;
};

/// The image as 8-bit sRGB, row-major from the top-left, 3 bytes per pixel (width * height * 3).
/// kb may be null: every object is then drawn as a stand-in box. Camera: position, target, up,
/// vertical fov_deg; the horizontal field follows from width / height. Errors: width or height
/// outside 1..8192, a degenerate camera (target at the position, up along the view), an Embree
/// failure.
kb::Result<std::vector<unsigned char>> renderToRgb(const Scene& scene, const kb::KnowledgeBase* kb,
                                                   const Camera& camera, int width, int height,
                                                   const RenderOptions& options = {});

/// Renders and writes a PNG atomically (800 x 600 is the project's preview size). Errors: those
/// of renderToRgb, PNG encoding or writing the file.
kb::Status renderPreview(const Scene& scene, const kb::KnowledgeBase& kb, const Camera& camera,
                         int width, int height, const std::string& png_path,
                         const RenderOptions& options = {});

/// Encodes 8-bit RGB pixels as PNG bytes. Errors: a size mismatch or an encoder failure.
kb::Result<std::string> encodePng(const std::vector<unsigned char>& rgb, int width, int height);

}  // namespace generate
