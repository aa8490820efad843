// The generation pipeline and its outputs.
#include "generate/generator.h"

#include "generate/atomic_file.h"
#include "generate/credits.h"

#include <filesystem>
#include <random>

#include "generate/count_limits.h"
#include "generate/imperatives.h"
#include "generate/inference.h"
#include "generate/layout.h"
#include "generate/model_selection.h"
#include "generate/render_preview.h"
#include "generate/room_elements.h"
#include "generate/scene_glb.h"
#include "generate/scene_json.h"
#include "kb/default_paths.h"

namespace generate {

namespace fs = std::filesystem;

kb::Result<Scene> generateScene(const ParsedText& parsed_text, const std::string& text, const kb::KnowledgeBase& kb,
                                const GenerateOptions& options) {
  // Commands in a text to generate from describe the scene ("Put a lamp on the desk.").
  const ParsedText parsed = parsed_text.operations.empty() ? parsed_text : foldOperations(parsed_text);
  if (parsed.scene.objects.empty() && parsed.scene.scene_type.empty()) {
    return kb::fail("the text names no object or room to put in a scene (try e.g. \"There is a desk with a lamp.\")");
  }
  if (kb::Status s = checkCounts(parsed, text); !s) return s.error();
  std::mt19937_64 rng(static_cast<uint64_t>(options.seed));

  InferenceOptions inference;
  inference.condition = options.condition;
  auto plan = inferPlan(parsed.scene, kb, inference, rng);
  if (!plan) return plan.error();

  if (kb::Status s = selectModels(plan.value(), kb, ModelSelectionOptions{}, rng); !s) return s.error();
  addRoomElements(plan.value(), kb, rng);

  LayoutOptions layout;
  layout.condition = options.condition;
  layout.samples = options.samples;
  auto scene = layoutScene(plan.value(), kb, layout, rng);
  if (!scene) return scene.error();

  Scene& s = scene.value();
  s.id = "generated";
  s.provenance.text = text;
  s.provenance.kb = options.kb_label;
  s.provenance.seed = options.seed;
  s.provenance.condition = conditionName(options.condition);
  s.provenance.generator = "sceneseer generate " + kb::projectVersion();
  for (const UnusedWord& w : parsed.unused) {
    std::string message = "did not understand '" + w.word + "'" + (w.reason.empty() ? "" : " (" + w.reason + ")");
    if (!w.suggestions.empty()) message += "; did you mean " + w.suggestions.front() + "?";
    s.warnings.push_back(message);
  }
  for (const std::string& note : parsed.notes) s.warnings.push_back(note);
  return scene;
}

kb::Result<std::vector<std::string>> stageSceneOutputs(const Scene& scene, const kb::KnowledgeBase& kb,
                                                       const std::string& dir, const OutputOptions& options,
                                                       StagedFiles& staged) {
  std::error_code ec;
  if (!options.create_dir && !fs::is_directory(dir, ec)) {
    return kb::fail(dir + ": no such folder (create it first, or save into an existing one)");
  }
  fs::create_directories(dir, ec);
  if (ec) return kb::fail(dir + ": cannot create the output folder: " + ec.message());
  const fs::path base(dir);
  if (options.json) {
    if (kb::Status s = staged.stage((base / (options.stem + ".json")).string(), sceneToJson(scene)); !s) return s.error();
  }
  if (options.glb) {
    GlbOptions glb;
    glb.warnings = options.warnings;
    auto bytes = sceneGlbBytes(scene, &kb, glb);
    if (!bytes) return bytes.error();
    if (kb::Status s = staged.stage((base / (options.stem + ".glb")).string(), *bytes); !s) return s.error();
  }
  if (options.credits) {
    const std::string name = options.stem == "scene" ? "CREDITS.txt" : options.stem + "-CREDITS.txt";
    if (kb::Status s = staged.stage((base / name).string(), creditsText(scene)); !s) return s.error();
  }
  if (options.png) {
    const std::string name = options.stem == "scene" ? "preview.png" : options.stem + "-preview.png";
    auto rgb = renderToRgb(scene, &kb, scene.camera.value_or(Camera{}), options.width, options.height);
    if (!rgb) return rgb.error();
    auto png = encodePng(*rgb, options.width, options.height);
    if (!png) return png.error();
    if (kb::Status s = staged.stage((base / name).string(), *png); !s) return s.error();
  }
  return staged.targets();
}

kb::Result<std::vector<std::string>> writeSceneOutputs(const Scene& scene, const kb::KnowledgeBase& kb,
                                                       const std::string& dir, const OutputOptions& options) {
  StagedFiles staged;
  auto targets = stageSceneOutputs(scene, kb, dir, options, staged);
  if (!targets) return targets.error();
  if (kb::Status s = staged.commit(); !s) return s.error();
  return targets;
}

}  // namespace generate
