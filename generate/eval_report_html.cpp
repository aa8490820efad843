// The HTML report: plain HTML and a little CSS, no scripts, so it opens from a file anywhere.
#include "generate/eval_report_html.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace generate {

namespace {

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string number(double v) {
  if (std::isnan(v)) return "&ndash;";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

std::string figureCell(const Figure& f) {
  return f.total > 0 ? number(f.rate()) + " <small>(" + std::to_string(f.met) + "/" + std::to_string(f.total) + ")</small>"
                     : "&ndash;";
}

std::string tableHtml(const std::string& title, const std::vector<ConditionSummary>& rows) {
  std::string h = "<h2>" + escape(title) + "</h2>\n<table><tr>";
  for (const char* c : {"condition", "cases", "objects", "counts", "attrs", "relations", "absent", "commands",
                        "noscene", "placed", "collide", "overlap", "unsupported", "out", "overhang", "wall",
                        "oddsup", "size", "standin", "nav", "access", "ms/scene"})
    h += std::string("<th>") + c + "</th>";
  h += "</tr>\n";
  for (const ConditionSummary& s : rows) {
    h += "<tr><td>" + std::string(conditionName(s.condition)) + "</td><td>" + std::to_string(s.cases) + "</td>";
    for (double v : {s.object_recall, s.count_accuracy, s.attribute_accuracy, s.relation_satisfaction,
                     s.absent_accuracy, s.command_rate, s.no_scene_rate, s.placed_rate, s.collision_rate,
                     s.box_overlap_rate, s.unsupported_rate, s.out_of_room_rate, s.overhang_rate,
                     s.wall_misuse_rate, s.odd_support_rate, s.size_outlier_rate, s.stand_in_rate, s.navigability,
                     s.accessibility_rate})
      h += "<td>" + number(v) + "</td>";
    h += "<td>" + number(s.ms_per_scene) + "</td></tr>\n";
  }
  return h + "</table>\n";
}

std::string caseHtml(const EvalCaseResult& c, const std::string& page_dir) {
  const CaseFigures& f = c.figures;
  const Plausibility& p = f.plausibility;
  std::string h = "<div class=case><h3>" + escape(c.id) + " <small>[" + conditionName(c.condition) + "] " +
                   escape(std::filesystem::path(c.file).filename().string()) + "</small></h3>\n";
  h += "<p class=text>" + escape(c.text) + "</p>\n";
  if (!c.preview_path.empty()) {
    std::string src = c.preview_path;
    std::error_code ec;
    const auto rel = std::filesystem::relative(c.preview_path, page_dir, ec);
    if (!ec && !rel.empty() && rel.string().rfind("..", 0) != 0) src = rel.string();
    h += "<img src=\"" + escape(src) + "\" width=400>\n";
  } else if (!c.generated) {
    h += "<p class=bad>No scene: " + escape(c.error) + "</p>\n";
  }
  h += "<table class=fig><tr><td>objects</td><td>" + figureCell(f.object_recall) + "</td><td>counts</td><td>" +
       figureCell(f.count_accuracy) + "</td><td>attrs</td><td>" + figureCell(f.attribute_accuracy) +
       "</td><td>relations</td><td>" + figureCell(f.relation_satisfaction) + "</td></tr>";
  if (c.generated) {
    h += "<tr><td>collide</td><td>" + figureCell(p.collision) + "</td><td>unsupported</td><td>" +
         figureCell(p.unsupported) + "</td><td>nav</td><td>" + number(p.navigability) + "</td><td>access</td><td>" +
         figureCell(p.accessibility) + "</td></tr>";
  }
  h += "</table>\n<ul>";
  for (const std::string& s : f.failed) h += "<li>" + escape(s) + "</li>";
  for (const std::string& s : p.findings) h += "<li class=phys>" + escape(s) + "</li>";
  return h + "</ul></div>\n";
}

}  // namespace

double caseBadness(const EvalCaseResult& c) {
  const CaseFigures& f = c.figures;
  double bad = c.generated ? 0 : 10;
  for (const Figure* x : {&f.object_recall, &f.count_accuracy, &f.attribute_accuracy, &f.relation_satisfaction,
                          &f.absent_accuracy, &f.command_rate, &f.placed})
    if (x->total > 0) bad += 1 - x->rate();
  if (c.generated) {
    const Plausibility& p = f.plausibility;
    for (const Figure* x : {&p.collision, &p.unsupported, &p.out_of_room, &p.wall_misuse, &p.odd_support,
                            &p.size_outlier})
      if (x->total > 0) bad += x->rate();
    bad += 0.5 * (1 - p.navigability);
    if (p.accessibility.total > 0) bad += 0.5 * (1 - p.accessibility.rate());
  }
  return bad;
}

std::string evalReportHtml(const EvalReport& report, const std::string& page_dir) {
  std::string h =
      "<!doctype html><html><head><meta charset=utf-8><title>generate eval</title><style>"
      "body{font-family:sans-serif;margin:1em}table{border-collapse:collapse;font-size:12px}"
      "td,th{border:1px solid #ccc;padding:2px 4px}.case{border-top:2px solid #888;margin-top:1em}"
      ".text{font-size:15px;max-width:60em}.bad{color:#a00}.phys{color:#664}img{border:1px solid #aaa}"
      "</style></head><body><h1>Evaluation</h1>\n";
  for (const EvalTable& t : report.files) h += tableHtml(t.name, t.conditions);
  h += tableHtml("total", report.conditions);
  std::vector<const EvalCaseResult*> order;
  for (const EvalCaseResult& c : report.cases) order.push_back(&c);
  std::stable_sort(order.begin(), order.end(),
                   [](const EvalCaseResult* a, const EvalCaseResult* b) { return caseBadness(*a) > caseBadness(*b); });
  h += "<h2>Cases, worst first</h2>\n";
  for (const EvalCaseResult* c : order) h += caseHtml(*c, page_dir);
  return h + "</body></html>\n";
}

}  // namespace generate
