// Scene generation, the main job: parsed text -> completed template -> models -> layout ->
// scene, and the files a user gets (scene JSON, GLB, PNG preview).
#pragma once

#include <string>
#include <vector>

#include "generate/atomic_file.h"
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

/// Generates one scene from a parsed description. Its operations, if any, are read as part of
/// the description (foldOperations: "Put a mouse on the desk."); a room type alone gives a
/// furnished room (inferPlan). Errors: a text with no object and no room type (the message
/// says so), KB failures. Words the parser could not use and objects the layout
/// could not place become the scene's warnings.
kb::Result<Scene> generateScene(const ParsedText& parsed, const std::string& text, const kb::KnowledgeBase& kb,
                                const GenerateOptions& options);

struct OutputOptions {
  bool json = true, glb = true, png = true;
  bool credits = true;  ///< CREDITS.txt (or <stem>-CREDITS.txt): who made each model, its licence
  int width = 800, height = 600;
  std::string stem = "scene";  ///< Files are <stem>.json, <stem>.glb, CREDITS.txt and preview.png (or <stem>-CREDITS.txt, <stem>-preview.png).
  bool create_dir = true;      ///< Create `dir` when missing; false: a missing folder is an error.
  /// Receives one line per object written as a stand-in box because its model's mesh could
  /// not be loaded (a missing model store, say); may be null.
  std::vector<std::string>* warnings = nullptr;
};

/// Writes the scene's files into `dir`, each atomically. Returns the paths written. Errors:
/// a missing folder when !create_dir, an unwritable folder or a full disk, a scene with no
/// usable room.
kb::Result<std::vector<std::string>> writeSceneOutputs(const Scene& scene, const kb::KnowledgeBase& kb,
                                                       const std::string& dir, const OutputOptions& options);

/// The first half of writeSceneOutputs: every file written and flushed beside its target in
/// `staged`, nothing replaced until staged.commit(). Returns the target paths.
kb::Result<std::vector<std::string>> stageSceneOutputs(const Scene& scene, const kb::KnowledgeBase& kb,
                                                       const std::string& dir, const OutputOptions& options,
                                                       StagedFiles& staged);

}  // namespace generate
