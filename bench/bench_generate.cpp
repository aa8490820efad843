// Benchmark of the main job on the dev descriptions: process set-up (KB open, lexicon and
// parser dictionary load) measured once, then per description parse + inference + model
// selection + layout, repeated, reported as median and 95th percentile; and the preview render
// of each scene. Run it pinned to one core to match the target: taskset -c 0 bench_generate ...
//   bench_generate --kb KB CASES.jsonl [--repeats N]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "generate/generator.h"
#include "generate/lexicon.h"
#include "generate/metrics.h"
#include "generate/render_preview.h"
#include "generate/text_parser.h"
#include "kb/knowledge_base.h"

using Clock = std::chrono::steady_clock;

namespace {
double ms(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double, std::milli>(b - a).count(); }
double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}
}  // namespace

int main(int argc, char** argv) {
  std::string kb_path, cases_path;
  int repeats = 5;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--kb") && i + 1 < argc) kb_path = argv[++i];
    else if (!std::strcmp(argv[i], "--repeats") && i + 1 < argc) repeats = std::atoi(argv[++i]);
    else cases_path = argv[i];
  }
  if (kb_path.empty() || cases_path.empty()) {
    std::fprintf(stderr, "usage: bench_generate --kb KB CASES.jsonl [--repeats N]\n");
    return 2;
  }
  auto t0 = Clock::now();
  auto kb = kb::KnowledgeBase::open(kb_path);
  if (!kb) {
    std::fprintf(stderr, "%s\n", kb.error().message.c_str());
    return 1;
  }
  auto priors = (*kb)->priors();
  auto t1 = Clock::now();
  auto lexicon = generate::makeStandardLexicon((*kb)->taxonomy(), generate::defaultLexiconPaths());
  if (!lexicon) return 1;
  generate::TextParser parser(**lexicon);
  (void)parser.parse("There is a table.");  // loads the Link Grammar dictionary
  auto t2 = Clock::now();
  auto cases = generate::readGoldCases(cases_path);
  if (!cases) return 1;

  std::vector<double> pipeline, render;
  int described = 0;
  for (const generate::GoldCase& c : *cases) {
    if (!c.commands.empty()) continue;
    ++described;
    std::optional<generate::Scene> last;
    for (int r = 0; r < repeats; ++r) {
      auto a = Clock::now();
      auto parsed = parser.parse(c.text);
      if (!parsed) break;
      generate::GenerateOptions options;
      options.seed = 1 + r;
      auto scene = generate::generateScene(*parsed, c.text, **kb, options);
      auto b = Clock::now();
      if (!scene) break;
      pipeline.push_back(ms(a, b));
      last = std::move(scene).value();
    }
    if (last) {
      const std::string png = (std::filesystem::temp_directory_path() / "bench_generate_preview.png").string();
      // The first render of a scene loads its meshes; time a second, as an editing session sees it,
      // and report the first too.
      auto a = Clock::now();
      (void)generate::renderPreview(*last, **kb, last->camera.value_or(generate::Camera{}), 800, 600, png);
      auto b = Clock::now();
      (void)generate::renderPreview(*last, **kb, last->camera.value_or(generate::Camera{}), 800, 600, png);
      auto d = Clock::now();
      render.push_back(ms(a, b));
      render.push_back(ms(b, d));
    }
  }
  std::printf("set-up: KB open and priors %.1f ms; lexicon and parser dictionary %.1f ms\n", ms(t0, t1), ms(t1, t2));
  std::printf("parse + inference + models + layout, %d descriptions x %d seeds: median %.1f ms, p95 %.1f ms, max %.1f ms\n",
              described, repeats, percentile(pipeline, 0.5), percentile(pipeline, 0.95), percentile(pipeline, 1.0));
  std::printf("preview 800x600 (first and repeated renders): median %.1f ms, p95 %.1f ms, max %.1f ms\n",
              percentile(render, 0.5), percentile(render, 0.95), percentile(render, 1.0));
  return 0;
}
