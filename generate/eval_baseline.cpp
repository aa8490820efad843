// Baselines as JSON (nlohmann_json here): per file and condition, the metrics.md keys.
#include "generate/eval_baseline.h"

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

namespace generate {

namespace {

using Json = nlohmann::json;

struct Key {
  const char* name;
  double ConditionSummary::*field;
  int better;  // +1 higher is better, -1 lower is better, 0 informative
};

const Key kKeys[] = {{"object_recall", &ConditionSummary::object_recall, 1},
                     {"count_accuracy", &ConditionSummary::count_accuracy, 1},
                     {"attribute_accuracy", &ConditionSummary::attribute_accuracy, 1},
                     {"relation_satisfaction", &ConditionSummary::relation_satisfaction, 1},
                     {"absent_accuracy", &ConditionSummary::absent_accuracy, 1},
                     {"command_rate", &ConditionSummary::command_rate, 1},
                     {"no_scene_rate", &ConditionSummary::no_scene_rate, -1},
                     {"placed_rate", &ConditionSummary::placed_rate, 1},
                     {"collision_rate", &ConditionSummary::collision_rate, -1},
                     {"box_overlap_rate", &ConditionSummary::box_overlap_rate, 0},
                     {"unsupported_rate", &ConditionSummary::unsupported_rate, -1},
                     {"out_of_room_rate", &ConditionSummary::out_of_room_rate, -1},
                     {"overhang_rate", &ConditionSummary::overhang_rate, -1},
                     {"wall_misuse_rate", &ConditionSummary::wall_misuse_rate, -1},
                     {"odd_support_rate", &ConditionSummary::odd_support_rate, -1},
                     {"size_outlier_rate", &ConditionSummary::size_outlier_rate, -1},
                     {"stand_in_rate", &ConditionSummary::stand_in_rate, -1},
                     {"navigability", &ConditionSummary::navigability, 1},
                     {"accessibility_rate", &ConditionSummary::accessibility_rate, 1}};

std::string fileName(const std::string& path) { return std::filesystem::path(path).filename().string(); }

std::vector<std::pair<std::string, const std::vector<ConditionSummary>*>> tables(const EvalReport& report) {
  std::vector<std::pair<std::string, const std::vector<ConditionSummary>*>> out;
  for (const EvalTable& t : report.files) out.emplace_back(fileName(t.name), &t.conditions);
  out.emplace_back("total", &report.conditions);
  return out;
}

}  // namespace

std::string baselineJson(const EvalReport& report) {
  Json files = Json::object();
  for (const auto& [name, rows] : tables(report)) {
    Json conditions = Json::object();
    for (const ConditionSummary& s : *rows) {
      Json figures = {{"cases", s.cases}};
      for (const Key& k : kKeys) {
        const double v = s.*k.field;
        figures[k.name] = std::isnan(v) ? Json(nullptr) : Json(std::round(v * 10000) / 10000);
      }
      conditions[conditionName(s.condition)] = figures;
    }
    files[name] = conditions;
  }
  return Json{{"files", files}}.dump(2);
}

kb::Result<std::vector<Regression>> regressionsAgainst(const EvalReport& report, const std::string& baseline_json,
                                                       double tolerance) {
  Json base;
  try {
    base = Json::parse(baseline_json);
  } catch (const Json::parse_error& e) {
    return kb::fail("baseline: malformed JSON at byte " + std::to_string(e.byte));
  } catch (const Json::out_of_range&) {
    return kb::fail("baseline: malformed JSON: a number is too large");
  }
  if (!base.is_object() || !base.contains("files") || !base["files"].is_object())
    return kb::fail("baseline: expected {\"files\": {...}}");
  std::vector<Regression> out;
  for (const auto& [name, rows] : tables(report)) {
    if (!base["files"].contains(name)) continue;
    const Json& file = base["files"][name];
    for (const ConditionSummary& s : *rows) {
      const char* condition = conditionName(s.condition);
      if (!file.contains(condition)) continue;
      const Json& figures = file[condition];
      for (const Key& k : kKeys) {
        if (k.better == 0 || !figures.contains(k.name) || !figures[k.name].is_number()) continue;
        const double was = figures[k.name].get<double>(), now = s.*k.field;
        if (std::isnan(now)) continue;
        if ((now - was) * k.better < -tolerance) out.push_back({name, condition, k.name, was, now});
      }
    }
  }
  return out;
}

}  // namespace generate
