// The shared real KB of the editing tests (real_kb.h).
#include "generate/real_kb.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "generate/generator.h"
#include "kb/default_paths.h"

namespace kbtest {

namespace fs = std::filesystem;

std::string realKbPath() {
  const char* env = std::getenv("SCENESEER_EDIT_KB");
  return env && *env ? env : kb::defaultKbPath();
}

RealKb* openRealKb(const std::string& path) {
  auto* r = new RealKb;
  if (!fs::exists(path)) {
    r->why_not = "no KB at " + path;
    return r;
  }
  auto opened = kb::KnowledgeBase::open(path);
  if (!opened) {
    r->why_not = opened.error().message;
    return r;
  }
  r->kb = std::move(opened).value();
  auto lexicon = generate::makeStandardLexicon(r->kb->taxonomy(), generate::defaultLexiconPaths());
  if (!lexicon) {
    r->why_not = lexicon.error().message;
    r->kb.reset();
    return r;
  }
  r->lexicon = std::move(lexicon).value();
  r->parser = std::make_unique<generate::TextParser>(*r->lexicon);
  return r;
}

RealKb& realKb() {
  static RealKb* shared = [] {
    if (!fs::exists("/usr/share/sweethome3d/furniture")) {
      auto* r = new RealKb;
      r->why_not = "/usr/share/sweethome3d/furniture is absent";
      return r;
    }
    RealKb* r = openRealKb(realKbPath());
    if (!r->kb && r->why_not.rfind("no KB at ", 0) == 0) r->why_not += " (set SCENESEER_EDIT_KB)";
    return r;
  }();
  return *shared;
}

generate::Scene generated(const std::string& text, long long seed) {
  auto parsed = realKb().parser->parse(text);
  EXPECT_TRUE(parsed.ok()) << text;
  if (!parsed) return {};
  generate::GenerateOptions options;
  options.seed = seed;
  auto scene = generate::generateScene(*parsed, text, *realKb().kb, options);
  EXPECT_TRUE(scene.ok()) << (scene ? "" : scene.error().message);
  return scene ? *scene : generate::Scene{};
}

}  // namespace kbtest
