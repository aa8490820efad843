// The generation pipeline and its outputs.
#include "generate/generator.h"

#include "generate/atomic_file.h"
#include "generate/credits.h"

#include <filesystem>
#include <random>

#include "generate/inference.h"
#include "generate/layout.h"
#include "generate/model_selection.h"
#include "generate/render_preview.h"
#include "generate/scene_glb.h"
#include "generate/scene_json.h"
#include "kb/default_paths.h"

namespace generate {

namespace fs = std::filesystem;

kb::Result<Scene> generateScene(const ParsedText& parsed, const std::string& text, const kb::KnowledgeBase& kb,
                                const GenerateOptions& options) {
  if (parsed.scene.objects.empty()) {
    return kb::fail("the text names no object to put in a scene (try e.g. \"There is a desk with a lamp.\")");
  }
  std::mt19937_64 rng(static_cast<uint64_t>(options.seed));

  InferenceOptions inference;
  inference.condition = options.condition;
  auto plan = inferPlan(parsed.scene, kb, inference, rng);
  if (!plan) return plan.error();

  if (kb::Status s = selectModels(plan.value(), kb, ModelSelectionOptions{}, rng); !s) return s.error();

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

kb::Result<std::vector<std::string>> writeSceneOutputs(const Scene& scene, const kb::KnowledgeBase& kb,
                                                       const std::string& dir, const OutputOptions& options) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return kb::fail(dir + ": cannot create the output folder: " + ec.message());
  std::vector<std::string> written;
  const fs::path base(dir);
  if (options.json) {
    const std::string path = (base / (options.stem + ".json")).string();
    if (kb::Status s = writeSceneFile(scene, path); !s) return s.error();
    written.push_back(path);
  }
  if (options.glb) {
    const std::string path = (base / (options.stem + ".glb")).string();
    if (kb::Status s = writeSceneGlb(scene, kb, path); !s) return s.error();
    written.push_back(path);
  }
  if (options.credits) {
    const std::string name = options.stem == "scene" ? "CREDITS.txt" : options.stem + "-CREDITS.txt";
    const std::string path = (base / name).string();
    if (kb::Status s = writeFileAtomically(path, creditsText(scene)); !s) return s.error();
    written.push_back(path);
  }
  if (options.png) {
    const std::string name = options.stem == "scene" ? "preview.png" : options.stem + "-preview.png";
    const std::string path = (base / name).string();
    Camera camera = scene.camera.value_or(Camera{});
    if (kb::Status s = renderPreview(scene, kb, camera, options.width, options.height, path); !s) return s.error();
    written.push_back(path);
  }
  return written;
}

}  // namespace generate
