// The evaluation runner: generate, apply the case's commands, judge, average per gold file and
// in total, print. One case at a time; the judge builds mesh trees only for touching pairs.
#include "generate/evaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <filesystem>
#include <map>
#include <optional>
#include <nlohmann/json.hpp>

#include "generate/editor.h"
#include "generate/generator.h"
#include "generate/imperatives.h"

namespace generate {

namespace fs = std::filesystem;

namespace {

struct Mean {
  double sum = 0;
  int n = 0;
  void add(const Figure& f) {
    if (f.total > 0) sum += f.rate(), ++n;
  }
  void add(double v) { sum += v, ++n; }
  /// NaN when no case had anything to count (printed "-", null in JSON).
  double value() const { return n ? sum / n : std::nan(""); }
};

/// Generates the case's scene and applies its commands; fills result.error on failure. An edit
/// case's scene as generated, before its commands, is kept in `generated`.
std::optional<Scene> makeScene(const GoldCase& gold, const ParsedText& parsed, const TextParser& parser,
                               const kb::KnowledgeBase& kb, const EvalOptions& options, Condition condition,
                               EvalCaseResult& result, CaseInputs& inputs, std::optional<Scene>& generated) {
  GenerateOptions g;
  g.condition = condition;
  g.seed = options.seed;
  g.kb_label = options.kb_label;
  kb::Result<Scene> made = generateScene(parsed, gold.text, kb, g);
  if (!made) {
    result.error = made.error().message;
    return std::nullopt;
  }
  if (gold.commands.empty()) return std::move(made).value();
  generated = *made;
  EditorOptions editing;
  editing.seed = options.seed;
  editing.ray_visibility = false;
  Editor editor(kb, parser, std::move(made).value(), editing);
  for (const std::string& command : gold.commands) {
    kb::Result<EditStep> step = editor.apply(command);
    if (step) ++inputs.commands_applied;
    else inputs.command_failures.push_back("command \"" + command + "\" not applied: " + step.error().message);
  }
  return editor.scene();
}

kb::Result<EvalCaseResult> runCase(const GoldCase& gold, const TextParser& parser, const kb::KnowledgeBase& kb,
                                   const EvalOptions& options, Condition condition) {
  EvalCaseResult result;
  result.id = gold.id;
  result.file = gold.file;
  result.text = gold.text;
  result.condition = condition;
  const auto start = std::chrono::steady_clock::now();
  kb::Result<ParsedText> parsed = parser.parse(gold.text);
  CaseInputs inputs;
  inputs.walkable = options.walkable;
  std::optional<Scene> scene, generated;
  if (!parsed) result.error = parsed.error().message;
  else scene = makeScene(gold, *parsed, parser, kb, options, condition, result, inputs, generated);
  // What the scene was generated from: the description with its commands read into it
  // ("Put a vase on the coffee table." asks for that support as much as "a vase on ...").
  std::optional<ParsedText> folded;
  if (parsed) folded = parsed->operations.empty() ? *parsed : foldOperations(*parsed);
  const SceneTemplate* parse = folded ? &folded->scene : nullptr;
  // The supports the case's commands ask for, each command read as a description.
  for (const std::string& command : gold.commands) {
    kb::Result<ParsedText> asked = parser.parse(command);
    if (!asked) continue;
    const ParsedText read = foldOperations(std::move(asked).value());
    for (const Constraint& c : read.scene.constraints) {
      const ObjectSpec *a = read.scene.find(c.a), *b = read.scene.find(c.b);
      if ((c.relation == Relation::On || c.relation == Relation::Inside) && a != nullptr && b != nullptr)
        inputs.commanded_supports.emplace_back(a->category, b->category);
    }
  }
  if (scene) {
    inputs.parsed = parse;
    if (generated) inputs.generated = &*generated;
    kb::Result<CaseFigures> figures = evaluateCase(gold, *scene, kb, inputs);
    if (!figures) return figures.error();
    result.figures = std::move(figures).value();
    result.generated = true;
  } else {
    result.figures = noSceneFigures(gold, parse, result.error);
  }
  result.ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  if (scene && !options.out_dir.empty()) {
    const fs::path dir = fs::path(options.out_dir) / conditionName(condition) / gold.id;
    OutputOptions out;
    out.png = options.previews;
    kb::Result<std::vector<std::string>> written = writeSceneOutputs(*scene, kb, dir.string(), out);
    if (written) {
      for (const std::string& path : *written) {
        if (path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0) result.scene_path = path;
        if (path.size() >= 4 && path.compare(path.size() - 4, 4, ".png") == 0) result.preview_path = path;
      }
    }
  }
  return result;
}

// Adds one scene's functional figures to the pooled ones.
void pool(std::vector<Figure>& pooled, const FunctionalFigures& scene) {
  const std::vector<std::string>& keys = functionalFigureKeys();
  for (size_t k = 0; k < keys.size() && k < pooled.size(); ++k) {
    const Figure* f = functionalFigure(scene, keys[k]);
    if (f == nullptr) continue;
    pooled[k].met += f->met;
    pooled[k].total += f->total;
  }
}

}  // namespace

ConditionSummary summarise(const std::vector<const EvalCaseResult*>& cases, Condition condition) {
  Mean recall, counts, attrs, relations, absent, commands, noscene, placed, collide, overlap, unsupported, out,
      overhang, wall, oddsup, size, standin, nav, access, ms;
  ConditionSummary s;
  s.functional.assign(functionalFigureKeys().size(), Figure{});
  int n = 0;
  for (const EvalCaseResult* c : cases) {
    if (c->condition != condition) continue;
    ++n;
    const CaseFigures& f = c->figures;
    recall.add(f.object_recall);
    counts.add(f.count_accuracy);
    attrs.add(f.attribute_accuracy);
    relations.add(f.relation_satisfaction);
    absent.add(f.absent_accuracy);
    commands.add(f.command_rate);
    placed.add(f.placed);
    noscene.add(f.no_scene ? 1.0 : 0.0);
    ms.add(c->ms);
    if (!c->generated) continue;
    const Plausibility& p = f.plausibility;
    collide.add(p.collision);
    overlap.add(p.box_overlap);
    unsupported.add(p.unsupported);
    out.add(p.out_of_room);
    overhang.add(p.overhang);
    wall.add(p.wall_misuse);
    oddsup.add(p.odd_support);
    size.add(p.size_outlier);
    standin.add(p.stand_in);
    nav.add(p.navigability);
    access.add(p.accessibility);
    pool(s.functional, f.functional);
  }
  s.condition = condition;
  s.cases = n;
  s.object_recall = recall.value(), s.count_accuracy = counts.value(), s.attribute_accuracy = attrs.value();
  s.relation_satisfaction = relations.value(), s.absent_accuracy = absent.value();
  s.command_rate = commands.value(), s.no_scene_rate = noscene.value(), s.placed_rate = placed.value();
  s.collision_rate = collide.value(), s.box_overlap_rate = overlap.value();
  s.unsupported_rate = unsupported.value(), s.out_of_room_rate = out.value(), s.overhang_rate = overhang.value();
  s.wall_misuse_rate = wall.value(), s.odd_support_rate = oddsup.value(), s.size_outlier_rate = size.value();
  s.stand_in_rate = standin.value(), s.navigability = nav.value(), s.accessibility_rate = access.value();
  s.ms_per_scene = ms.value();
  return s;
}

kb::Result<EvalReport> evaluateCases(const std::vector<GoldCase>& cases, const TextParser& parser,
                                     const kb::KnowledgeBase& kb, const EvalOptions& options) {
  EvalReport report;
  for (Condition condition : options.conditions) {
    for (const GoldCase& gold : cases) {
      kb::Result<EvalCaseResult> result = runCase(gold, parser, kb, options, condition);
      if (!result) return result.error();
      report.cases.push_back(std::move(result).value());
    }
  }
  std::vector<std::string> files;
  for (const GoldCase& gold : cases)
    if (std::find(files.begin(), files.end(), gold.file) == files.end()) files.push_back(gold.file);
  std::vector<const EvalCaseResult*> all;
  for (const EvalCaseResult& c : report.cases) all.push_back(&c);
  for (const std::string& file : files) {
    EvalTable table{file, {}};
    std::vector<const EvalCaseResult*> mine;
    for (const EvalCaseResult* c : all)
      if (c->file == file) mine.push_back(c);
    for (Condition condition : options.conditions) table.conditions.push_back(summarise(mine, condition));
    report.files.push_back(std::move(table));
  }
  for (Condition condition : options.conditions) report.conditions.push_back(summarise(all, condition));
  return report;
}

namespace {

std::string cell(double v, int width) {
  char buf[32];
  if (std::isnan(v)) std::snprintf(buf, sizeof buf, "%*s", width, "-");
  else std::snprintf(buf, sizeof buf, "%*.3f", width, v);
  return buf;
}

std::string tableText(const std::vector<ConditionSummary>& rows) {
  static const char* kHeads[] = {"objects", "counts", "attrs", "relations", "absent", "commands", "noscene",
                                 "placed", "collide", "overlap", "unsupported", "out", "overhang", "wall",
                                 "oddsup", "size", "standin", "nav", "access"};
  char line[64];
  std::snprintf(line, sizeof line, "%-11s %5s", "condition", "cases");
  std::string text = line;
  for (const char* h : kHeads) text += std::string(" ") + h;
  text += " ms/scene\n";
  for (const ConditionSummary& s : rows) {
    std::snprintf(line, sizeof line, "%-11s %5d", conditionName(s.condition), s.cases);
    text += line;
    const double values[] = {s.object_recall, s.count_accuracy, s.attribute_accuracy, s.relation_satisfaction,
                             s.absent_accuracy, s.command_rate, s.no_scene_rate, s.placed_rate, s.collision_rate,
                             s.box_overlap_rate, s.unsupported_rate, s.out_of_room_rate, s.overhang_rate,
                             s.wall_misuse_rate, s.odd_support_rate, s.size_outlier_rate, s.stand_in_rate,
                             s.navigability, s.accessibility_rate};
    for (size_t k = 0; k < std::size(values); ++k)
      text += " " + cell(values[k], std::max(5, static_cast<int>(std::strlen(kHeads[k]))));
    std::snprintf(line, sizeof line, " %8.1f\n", s.ms_per_scene);
    text += line;
  }
  return text;
}

// The functional checks, one row per condition: the pooled share, "-" where nothing applied.
std::string functionalText(const std::vector<ConditionSummary>& rows) {
  const std::vector<std::string>& keys = functionalFigureKeys();
  std::string text = "functional ";
  for (const std::string& k : keys) text += " " + k;
  text += "\n";
  char line[64];
  for (const ConditionSummary& s : rows) {
    std::snprintf(line, sizeof line, "%-11s", conditionName(s.condition));
    text += line;
    for (size_t k = 0; k < keys.size(); ++k) {
      const double v = k < s.functional.size() && s.functional[k].total > 0 ? s.functional[k].rate() : NAN;
      text += " " + cell(v, static_cast<int>(keys[k].size()));
    }
    text += "\n";
  }
  return text;
}

nlohmann::json number(double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }

nlohmann::json functionalObject(const std::vector<Figure>& pooled) {
  nlohmann::json out = nlohmann::json::object();
  const std::vector<std::string>& keys = functionalFigureKeys();
  for (size_t k = 0; k < keys.size() && k < pooled.size(); ++k) {
    out[keys[k]] = pooled[k].total > 0 ? nlohmann::json(pooled[k].rate()) : nlohmann::json(nullptr);
  }
  return out;
}

nlohmann::json summaryObject(const ConditionSummary& s) {
  return {{"cases", s.cases},
          {"object_recall", number(s.object_recall)},
          {"count_accuracy", number(s.count_accuracy)},
          {"attribute_accuracy", number(s.attribute_accuracy)},
          {"relation_satisfaction", number(s.relation_satisfaction)},
          {"absent_accuracy", number(s.absent_accuracy)},
          {"command_rate", number(s.command_rate)},
          {"no_scene_rate", number(s.no_scene_rate)},
          {"placed_rate", number(s.placed_rate)},
          {"collision_rate", number(s.collision_rate)},
          {"box_overlap_rate", number(s.box_overlap_rate)},
          {"unsupported_rate", number(s.unsupported_rate)},
          {"out_of_room_rate", number(s.out_of_room_rate)},
          {"overhang_rate", number(s.overhang_rate)},
          {"wall_misuse_rate", number(s.wall_misuse_rate)},
          {"odd_support_rate", number(s.odd_support_rate)},
          {"size_outlier_rate", number(s.size_outlier_rate)},
          {"stand_in_rate", number(s.stand_in_rate)},
          {"navigability", number(s.navigability)},
          {"accessibility_rate", number(s.accessibility_rate)},
          {"ms_per_scene", number(s.ms_per_scene)},
          {"functional", functionalObject(s.functional)}};
}

nlohmann::json conditionsObject(const std::vector<ConditionSummary>& rows) {
  nlohmann::json out = nlohmann::json::object();
  for (const ConditionSummary& s : rows) out[conditionName(s.condition)] = summaryObject(s);
  return out;
}

nlohmann::json caseObject(const EvalCaseResult& c) {
  using nlohmann::json;
  const CaseFigures& f = c.figures;
  const Plausibility& p = f.plausibility;
  auto figure = [](const Figure& x) { return x.total > 0 ? json(x.rate()) : json(nullptr); };
  auto judged = [&](const Figure& x) { return c.generated ? figure(x) : json(nullptr); };
  json figures = {{"object_recall", figure(f.object_recall)},
                  {"count_accuracy", figure(f.count_accuracy)},
                  {"attribute_accuracy", figure(f.attribute_accuracy)},
                  {"relation_satisfaction", figure(f.relation_satisfaction)},
                  {"absent_accuracy", figure(f.absent_accuracy)},
                  {"command_rate", figure(f.command_rate)},
                  {"no_scene_rate", f.no_scene ? 1.0 : 0.0},
                  {"placed_rate", figure(f.placed)},
                  {"collision_rate", judged(p.collision)},
                  {"box_overlap_rate", judged(p.box_overlap)},
                  {"unsupported_rate", judged(p.unsupported)},
                  {"out_of_room_rate", judged(p.out_of_room)},
                  {"overhang_rate", judged(p.overhang)},
                  {"wall_misuse_rate", judged(p.wall_misuse)},
                  {"odd_support_rate", judged(p.odd_support)},
                  {"size_outlier_rate", judged(p.size_outlier)},
                  {"stand_in_rate", judged(p.stand_in)},
                  {"navigability", c.generated ? json(p.navigability) : json(nullptr)},
                  {"accessibility_rate", judged(p.accessibility)},
                  {"ms_per_scene", c.ms}};
  std::vector<Figure> functional(functionalFigureKeys().size());
  pool(functional, f.functional);
  if (c.generated) figures["functional"] = functionalObject(functional);
  std::vector<std::string> failed = f.failed;
  failed.insert(failed.end(), p.findings.begin(), p.findings.end());
  return {{"id", c.id},
          {"file", c.file},
          {"text", c.text},
          {"condition", conditionName(c.condition)},
          {"scene", c.scene_path.empty() ? json(nullptr) : json(c.scene_path)},
          {"preview", c.preview_path.empty() ? json(nullptr) : json(c.preview_path)},
          {"error", c.error},
          {"figures", figures},
          {"failed", failed},
          {"arrangement", f.functional.findings}};
}

}  // namespace

std::string formatEvalTable(const EvalReport& report) {
  std::string text;
  if (report.files.size() > 1) {
    for (const EvalTable& t : report.files)
      text += t.name + "\n" + tableText(t.conditions) + functionalText(t.conditions) + "\n";
    text += "total\n";
  }
  return text + tableText(report.conditions) + functionalText(report.conditions);
}

std::string evalReportJson(const EvalReport& report) {
  using nlohmann::json;
  json files = json::object();
  for (const EvalTable& t : report.files) files[t.name] = {{"conditions", conditionsObject(t.conditions)}};
  json cases = json::array();
  for (const EvalCaseResult& c : report.cases) cases.push_back(caseObject(c));
  json out = {{"conditions", conditionsObject(report.conditions)},
              {"files", files},
              {"cases", cases},
              {"notes", report.notes}};
  return out.dump(2, ' ', false, json::error_handler_t::replace);
}

std::string summaryJson(const ConditionSummary& summary) { return summaryObject(summary).dump(2); }

}  // namespace generate
