// The evaluation runner: generate, judge, average, print.
#include "generate/evaluation.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "generate/editor.h"
#include "generate/generator.h"

namespace generate {

namespace fs = std::filesystem;

namespace {

struct Mean {
  double sum = 0;
  int n = 0;
  void add(const Figure& f) {
    if (f.total > 0) {
      sum += f.rate();
      ++n;
    }
  }
  void add(double v) {
    sum += v;
    ++n;
  }
  double value() const { return n ? sum / n : 0; }
};

}  // namespace

kb::Result<EvalReport> evaluateCases(const std::vector<GoldCase>& cases, const TextParser& parser,
                                     const kb::KnowledgeBase& kb, const EvalOptions& options) {
  EvalReport report;
  for (Condition condition : options.conditions) {
    Mean recall, counts, attrs, relations, absent, collide, unsupported, out, overhang, ms;
    int n = 0;
    for (const GoldCase& gold : cases) {
      EvalCaseResult result;
      result.id = gold.id;
      result.condition = condition;
      auto start = std::chrono::steady_clock::now();
      auto parsed = parser.parse(gold.text);
      std::optional<Scene> scene;
      std::vector<std::string> edit_failures;
      if (!parsed) {
        result.error = parsed.error().message;
      } else {
        GenerateOptions g;
        g.condition = condition;
        g.seed = options.seed;
        g.kb_label = options.kb_label;
        auto made = generateScene(parsed.value(), gold.text, kb, g);
        if (made) scene = std::move(made).value();
        else result.error = made.error().message;
        // Edit cases: apply the commands in order and judge the final scene.
        if (scene && !gold.commands.empty()) {
          EditorOptions editing;
          editing.seed = options.seed;
          editing.ray_visibility = false;
          Editor editor(kb, parser, std::move(*scene), editing);
          for (const std::string& command : gold.commands) {
            if (auto step = editor.apply(command); !step) {
              edit_failures.push_back("command \"" + command + "\" not applied: " + step.error().message);
            }
          }
          scene = editor.scene();
        }
      }
      if (scene) {
        auto figures = evaluateCase(gold, *scene, kb);
        if (!figures) return figures.error();
        result.figures = std::move(figures).value();
        for (const std::string& f : edit_failures) result.figures.failed.push_back(f);
        result.generated = true;
      } else {
        // Nothing made: every gold object and relation counts as missed.
        result.figures.object_recall = {0, static_cast<int>(gold.objects.size())};
        result.figures.count_accuracy = {0, static_cast<int>(gold.objects.size())};
        result.figures.relation_satisfaction = {0, static_cast<int>(gold.relations.size())};
        result.figures.failed.push_back("no scene: " + result.error);
      }
      result.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      if (scene && !options.out_dir.empty()) {
        const fs::path dir = fs::path(options.out_dir) / conditionName(condition) / gold.id;
        OutputOptions out;
        out.png = options.previews;
        auto written = writeSceneOutputs(*scene, kb, dir.string(), out);
        if (written && !written->empty()) result.scene_path = written->front();
      }
      const CaseFigures& f = result.figures;
      recall.add(f.object_recall);
      counts.add(f.count_accuracy);
      attrs.add(f.attribute_accuracy);
      relations.add(f.relation_satisfaction);
      absent.add(f.absent_accuracy);
      if (result.generated) {
        collide.add(f.plausibility.collision);
        unsupported.add(f.plausibility.unsupported);
        out.add(f.plausibility.out_of_room);
        overhang.add(f.plausibility.overhang);
      }
      ms.add(result.ms);
      ++n;
      report.cases.push_back(std::move(result));
    }
    ConditionSummary s;
    s.condition = condition;
    s.cases = n;
    s.object_recall = recall.value();
    s.count_accuracy = counts.value();
    s.attribute_accuracy = attrs.value();
    s.relation_satisfaction = relations.value();
    s.absent_accuracy = absent.value();
    s.collision_rate = collide.value();
    s.unsupported_rate = unsupported.value();
    s.out_of_room_rate = out.value();
    s.overhang_rate = overhang.value();
    s.ms_per_scene = ms.value();
    report.conditions.push_back(s);
  }
  return report;
}

std::string formatEvalTable(const EvalReport& report) {
  std::string text;
  char line[256];
  std::snprintf(line, sizeof line, "%-11s %5s %8s %7s %6s %10s %8s %12s %6s %9s %9s\n", "condition", "cases",
                "objects", "counts", "attrs", "relations", "collide", "unsupported", "out", "overhang", "ms/scene");
  text += line;
  for (const ConditionSummary& s : report.conditions) {
    std::snprintf(line, sizeof line, "%-11s %5d %8.3f %7.3f %6.3f %10.3f %8.3f %12.3f %6.3f %9.3f %9.1f\n",
                  conditionName(s.condition), s.cases, s.object_recall, s.count_accuracy, s.attribute_accuracy,
                  s.relation_satisfaction, s.collision_rate, s.unsupported_rate, s.out_of_room_rate,
                  s.overhang_rate, s.ms_per_scene);
    text += line;
  }
  return text;
}

std::string evalReportJson(const EvalReport& report) {
  using nlohmann::json;
  json conditions = json::object();
  for (const ConditionSummary& s : report.conditions) {
    conditions[conditionName(s.condition)] = {
        {"cases", s.cases},
        {"object_recall", s.object_recall},
        {"count_accuracy", s.count_accuracy},
        {"attribute_accuracy", s.attribute_accuracy},
        {"relation_satisfaction", s.relation_satisfaction},
        {"absent_accuracy", s.absent_accuracy},
        {"collision_rate", s.collision_rate},
        {"unsupported_rate", s.unsupported_rate},
        {"out_of_room_rate", s.out_of_room_rate},
        {"overhang_rate", s.overhang_rate},
        {"ms_per_scene", s.ms_per_scene}};
  }
  json cases = json::array();
  for (const EvalCaseResult& c : report.cases) {
    const CaseFigures& f = c.figures;
    auto figure = [](const Figure& x) { return x.total > 0 ? json(x.rate()) : json(nullptr); };
    cases.push_back({{"id", c.id},
                     {"condition", conditionName(c.condition)},
                     {"scene", c.scene_path.empty() ? json(nullptr) : json(c.scene_path)},
                     {"figures",
                      {{"object_recall", figure(f.object_recall)},
                       {"count_accuracy", figure(f.count_accuracy)},
                       {"attribute_accuracy", figure(f.attribute_accuracy)},
                       {"relation_satisfaction", figure(f.relation_satisfaction)},
                       {"absent_accuracy", figure(f.absent_accuracy)},
                       {"collision_rate", figure(f.plausibility.collision)},
                       {"unsupported_rate", figure(f.plausibility.unsupported)},
                       {"out_of_room_rate", figure(f.plausibility.out_of_room)},
                       {"overhang_rate", figure(f.plausibility.overhang)},
                       {"ms", c.ms}}},
                     {"failed", f.failed}});
  }
  json out = {{"conditions", conditions}, {"cases", cases}, {"notes", report.notes}};
  return out.dump(2);
}

}  // namespace generate
