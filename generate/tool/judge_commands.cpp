// The judging subcommands of the generate tool: they fill options, call the library, print.
#include "judge_commands.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "generate/atomic_file.h"
#include "generate/eval_baseline.h"
#include "generate/eval_report_html.h"
#include "generate/evaluation.h"
#include "generate/lexicon.h"
#include "generate/plausibility.h"
#include "generate/scene_json.h"
#include "kb/default_paths.h"
#include "kb/knowledge_base.h"

namespace {

std::unique_ptr<kb::KnowledgeBase> openKbOrSay(std::string& kb_path) {
  if (kb_path.empty()) kb_path = kb::defaultKbPath();
  auto opened = kb::KnowledgeBase::open(kb_path);
  if (!opened) {
    std::fprintf(stderr, "generate: %s\n", opened.error().message.c_str());
    return nullptr;
  }
  return std::move(opened).value();
}

bool chooseConditions(const std::string& name, generate::EvalOptions& options) {
  if (name == "all") {
    options.conditions = generate::allConditions();
    return true;
  }
  if (auto c = generate::conditionFromName(name)) {
    options.conditions = {*c};
    return true;
  }
  std::fprintf(stderr, "generate: unknown condition '%s' (basic, +sup, +sup+spat, +sup+prior, full, full+infer, all)\n",
               name.c_str());
  return false;
}

int writeReport(const generate::EvalReport& report, const std::string& dir) {
  const std::string page = (std::filesystem::path(dir) / "index.html").string();
  kb::Status written = generate::writeFileAtomically(page, generate::evalReportHtml(report, dir));
  if (!written) {
    std::fprintf(stderr, "generate: %s\n", written.error().message.c_str());
    return 1;
  }
  std::fprintf(stderr, "generate: report written to %s\n", page.c_str());
  return 0;
}

int compareBaseline(const generate::EvalReport& report, const EvalSettings& settings) {
  std::ifstream in(settings.baseline);
  if (!in) {
    std::fprintf(stderr, "generate: cannot read baseline %s (record one with --write-baseline)\n",
                 settings.baseline.c_str());
    return 1;
  }
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto regressions = generate::regressionsAgainst(report, text, settings.tolerance);
  if (!regressions) {
    std::fprintf(stderr, "generate: %s: %s\n", settings.baseline.c_str(), regressions.error().message.c_str());
    return 1;
  }
  for (const generate::Regression& r : *regressions) {
    std::fprintf(stderr, "generate: %s [%s] %s is %.4f, baseline %.4f\n", r.file.c_str(), r.condition.c_str(),
                 r.figure.c_str(), r.now, r.baseline);
  }
  if (!regressions->empty()) {
    std::fprintf(stderr, "generate: %zu figure(s) worse than %s by more than %.3f\n", regressions->size(),
                 settings.baseline.c_str(), settings.tolerance);
    return 5;
  }
  std::fprintf(stderr, "generate: no figure worse than %s by more than %.3f\n", settings.baseline.c_str(),
               settings.tolerance);
  return 0;
}

}  // namespace

int runEval(EvalSettings settings) {
  generate::EvalOptions options;
  if (!chooseConditions(settings.condition, options)) return 2;
  auto kb = openKbOrSay(settings.kb_path);
  if (!kb) return 1;
  std::vector<generate::GoldCase> cases;
  for (const std::string& file : settings.cases) {
    auto read = generate::readGoldCases(file);
    if (!read) {
      std::fprintf(stderr, "generate: %s\n", read.error().message.c_str());
      return 1;
    }
    cases.insert(cases.end(), read->begin(), read->end());
  }
  options.seed = settings.seed;
  options.out_dir = settings.out_dir;
  options.kb_label = settings.kb_path;
  options.previews = settings.previews;
  if (!settings.report_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(settings.report_dir, ec);
    if (ec) {
      std::fprintf(stderr, "generate: cannot create report folder %s: %s\n", settings.report_dir.c_str(),
                   ec.message().c_str());
      return 1;
    }
    if (options.out_dir.empty()) options.out_dir = (std::filesystem::path(settings.report_dir) / "scenes").string();
    options.previews = true;
  }
  auto lexicon = generate::makeStandardLexicon(kb->taxonomy(), generate::defaultLexiconPaths());
  if (!lexicon) {
    std::fprintf(stderr, "generate: %s\n", lexicon.error().message.c_str());
    return 1;
  }
  generate::TextParser parser(**lexicon);
  auto report = generate::evaluateCases(cases, parser, *kb, options);
  if (!report) {
    std::fprintf(stderr, "generate: %s\n", report.error().message.c_str());
    return 1;
  }
  if (!settings.report_dir.empty() && writeReport(*report, settings.report_dir) != 0) return 1;
  if (!settings.write_baseline.empty()) {
    kb::Status written = generate::writeFileAtomically(settings.write_baseline, generate::baselineJson(*report) + "\n");
    if (!written) {
      std::fprintf(stderr, "generate: %s\n", written.error().message.c_str());
      return 1;
    }
  }
  if (settings.json) {
    std::cout << generate::evalReportJson(*report) << "\n";
  } else {
    std::cout << generate::formatEvalTable(*report);
    for (const auto& c : report->cases) {
      for (const std::string& f : c.figures.failed)
        std::printf("  %s [%s]: %s\n", c.id.c_str(), generate::conditionName(c.condition), f.c_str());
      for (const std::string& f : c.figures.plausibility.findings)
        std::printf("  %s [%s]: %s\n", c.id.c_str(), generate::conditionName(c.condition), f.c_str());
    }
    for (const std::string& note : report->notes) std::printf("  note: %s\n", note.c_str());
  }
  return settings.baseline.empty() ? 0 : compareBaseline(*report, settings);
}

namespace {

struct Line {
  const char* key;
  const char* words;
  const generate::Figure* figure;
};

}  // namespace

int runCheck(CheckSettings settings) {
  auto kb = openKbOrSay(settings.kb_path);
  if (!kb) return 1;
  auto scene = generate::readSceneFile(settings.scene_path);
  if (!scene) {
    std::fprintf(stderr, "generate: %s\n", scene.error().message.c_str());
    return 1;
  }
  auto geometry = generate::sceneGeometry(*scene, kb.get());
  if (!geometry) {
    std::fprintf(stderr, "generate: %s\n", geometry.error().message.c_str());
    return 1;
  }
  generate::PlausibilityContext context;
  context.scene = &*scene;
  context.kb = kb.get();
  const generate::Plausibility p = generate::plausibility(*geometry, context);
  const Line lines[] = {{"collision_rate", "collide (meshes)", &p.collision},
                        {"box_overlap_rate", "box overlap", &p.box_overlap},
                        {"unsupported_rate", "unsupported", &p.unsupported},
                        {"out_of_room_rate", "out of room", &p.out_of_room},
                        {"overhang_rate", "overhang", &p.overhang},
                        {"wall_misuse_rate", "wall misuse", &p.wall_misuse},
                        {"odd_support_rate", "odd support", &p.odd_support},
                        {"size_outlier_rate", "size outlier", &p.size_outlier},
                        {"stand_in_rate", "stand-in", &p.stand_in},
                        {"accessibility_rate", "accessible", &p.accessibility}};
  const bool defects = p.collision.met + p.unsupported.met + p.out_of_room.met + p.overhang.met + p.wall_misuse.met +
                           p.odd_support.met + p.size_outlier.met >
                       0;
  if (settings.json) {
    nlohmann::json out = {{"scene", settings.scene_path}, {"objects", geometry->objects.size()}};
    for (const Line& l : lines) {
      out[l.key] = l.figure->total > 0 ? nlohmann::json(l.figure->rate()) : nlohmann::json(nullptr);
    }
    out["navigability"] = p.navigability;
    nlohmann::json pens = nlohmann::json::array();
    for (const auto& x : p.penetrations) pens.push_back({{"a", x.a}, {"b", x.b}, {"depth_m", x.depth_m}});
    out["penetrations"] = pens;
    out["findings"] = p.findings;
    std::cout << out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) << "\n";
    return defects ? 4 : 0;
  }
  std::printf("%s: %zu objects\n", settings.scene_path.c_str(), geometry->objects.size());
  for (const Line& l : lines) {
    if (l.figure->total == 0) std::printf("  %-17s -\n", l.words);
    else std::printf("  %-17s %.3f (%d of %d)\n", l.words, l.figure->rate(), l.figure->met, l.figure->total);
  }
  std::printf("  %-17s %.3f\n", "navigability", p.navigability);
  for (const std::string& f : p.findings) std::printf("  - %s\n", f.c_str());
  return defects ? 4 : 0;
}
