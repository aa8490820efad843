// The JSON summaries of kbuild's --json (summary_json.h). nlohmann_json stays in this file.
#include "summary_json.h"

#include <nlohmann/json.hpp>

namespace {

using nlohmann::json;

std::string dumped(const json& j) {
  return j.dump(2, ' ', false, json::error_handler_t::replace) + "\n";
}

json issuesJson(const kbuild::ImportIssues& issues) {
  json out = json::array();
  for (const kbuild::ImportIssue& i : issues) {
    out.push_back({{"file", i.file},
                   {"entry", i.entry},
                   {"line", i.line},
                   {"message", i.message},
                   {"skipped", i.skipped}});
  }
  return out;
}

json failedJson(const std::vector<kbuild::FailedInput>& failed) {
  json out = json::array();
  for (const kbuild::FailedInput& f : failed)
    out.push_back({{"path", f.path}, {"reason", f.reason}});
  return out;
}

json checkJson(const kbuild::ModelCheckCounts& c) {
  return {{"ok", c.ok},
          {"recategorised", c.recategorised},
          {"kept_out", c.kept_out},
          {"unchecked", c.unchecked}};
}

json repairJson(const kbuild::MeshRepairTotals& t) {
  return {{"models", t.models},
          {"changed", t.changed},
          {"triangles_before", t.triangles_before},
          {"triangles_after", t.triangles_after},
          {"vertices_welded", t.vertices_welded},
          {"faces_dropped", t.faces_dropped},
          {"faces_flipped", t.faces_flipped},
          {"nonmanifold_faces", t.nonmanifold_faces},
          {"decimated", t.decimated},
          {"decimated_before", t.decimated_before},
          {"decimated_after", t.decimated_after}};
}

}  // namespace

std::string modelImportJson(const kbuild::ModelImportSummary& s, const std::string& kb_path) {
  json inputs = json::array();
  for (const kbuild::InputSummary& in : s.inputs) {
    inputs.push_back({{"path", in.path},
                      {"entries", in.entries},
                      {"imported", in.imported},
                      {"reused", in.reused},
                      {"excluded", in.excluded},
                      {"skipped", in.skipped}});
  }
  return dumped({{"kb", kb_path},
                 {"imported", s.imported},
                 {"analysed", s.analysed},
                 {"reused", s.reused},
                 {"procedural", s.procedural},
                 {"skipped", s.skipped},
                 {"excluded", s.excluded},
                 {"previous_models", s.previous_models},
                 {"seconds", s.seconds},
                 {"inputs", inputs},
                 {"failed_inputs", failedJson(s.failed_inputs)},
                 {"problems", issuesJson(s.issues)},
                 {"category_notes", issuesJson(s.notes)},
                 {"repair", repairJson(s.repair)},
                 {"check", checkJson(s.check)}});
}

std::string corpusBuildJson(const kbuild::CorpusBuildSummary& s, const std::string& kb_path) {
  json readers = json::array();
  for (const kbuild::ReaderCounts& r : s.readers) {
    readers.push_back({{"reader", r.reader},
                       {"files", r.files},
                       {"scenes", r.scenes},
                       {"objects", r.objects},
                       {"support_relations", r.support_relations},
                       {"skipped", r.skipped}});
  }
  json unmapped = json::object();
  for (const auto& [label, n] : s.unmapped_labels) unmapped[label] = n;
  return dumped({{"kb", kb_path},
                 {"scenes", s.scenes},
                 {"objects", s.objects},
                 {"support_relations", s.support_relations},
                 {"relpos_samples", s.relpos_samples},
                 {"previous_scenes", s.previous_scenes},
                 {"ssg_metres_per_unit", s.ssg_metres_per_unit},
                 {"seconds",
                  {{"read", s.read_seconds}, {"mine", s.mine_seconds}, {"write", s.write_seconds}}},
                 {"readers", readers},
                 {"failed_inputs", failedJson(s.failed_inputs)},
                 {"problems", issuesJson(s.issues)},
                 {"unmapped_labels", unmapped},
                 {"check", checkJson(s.check)}});
}

std::string errorJson(const std::string& message) { return dumped({{"error", message}}); }
