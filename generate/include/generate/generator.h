// Scene generation, the main job: parsed text -> completed template -> models -> layout ->
// scene, and the files a user gets (scene JSON, GLB, PNG preview).
#pragma once

#include <string>
#include <vector>

#include "generate/conditions.h"
#include "generate/parsed_text.h"
#include "generate/scene.h"
#include "generate/scene_plan.h"
#include "kb/knowledge_base.h"
#include "kb/result.h"

namespace generate {

struct GenerateOptions {
  Condition condition = Condition::Full;
  long long seed = 1;
  int samples = 240;       ///< Layout proposals per object.
  std::string kb_label;    ///< How provenance names the KB (its path).
};

/// Generates one scene from a parsed description. Errors: a template with no object (the
/// message says so), KB failures. Words the parser could not use and objects the layout
/// could not place become the scene's warnings.
kb::Result<Scene> generateScene(const ParsedText& parsed, const std::string& text, const kb::KnowledgeBase& kb,
                                const GenerateOptions& options);

struct OutputOptions {
  bool json = true, glb = true, png = true;
  bool credits = true;  ///< CREDITS.txt (or <stem>-CREDITS.txt): who made each model, its licence
  int width = 800, height = 600;
  std::string stem = "scene";  ///< Files are <stem>.json, <stem>.glb, CREDITS.txt and preview.png (or <stem>-CREDITS.txt, <stem>-preview.png).
};

/// Writes the scene's files into `dir` (created if needed), each atomically. Returns the
/// paths written.
kb::Result<std::vector<std::string>> writeSceneOutputs(const Scene& scene, const kb::KnowledgeBase& kb,
                                                       const std::string& dir, const OutputOptions& options);

}  // namespace generate
