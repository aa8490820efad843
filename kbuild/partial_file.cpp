// The partial-file codec (partial_file.h) on nlohmann_json: one JSON object a line, written
// and read back field by field. nlohmann's exceptions stay in this file: a line that fails to
// decode becomes an error naming the file and line.
#include "kbuild/partial_file.h"

#include <nlohmann/json.hpp>
#include <functional>
#include <sstream>

namespace kbuild {

namespace {

using nlohmann::json;
constexpr const char* kFormat = "sceneseer-kbuild-partial";
constexpr int kVersion = 1;

// Writes each line as it is made, so a large state is never held as text all at once.
struct Emitter {
  const std::function<kb::Status(const std::string&)>& sink;
  size_t lines = 0;
  kb::Status status = kb::ok();
  void operator()(const json& line) {
    if (!status) return;
    status = sink(line.dump(-1, ' ', false, json::error_handler_t::replace));
    ++lines;
  }
};

json orderJson(const SampleOrder& o) { return json::array({o.replica, o.file, o.scene, o.item}); }

SampleOrder orderOf(const json& row) {
  return {row.at(0).get<uint32_t>(), row.at(1).get<uint32_t>(), row.at(2).get<uint32_t>(),
          row.at(3).get<uint32_t>()};
}

void encodeTables(const PriorAccumulator::State& s, Emitter& emit) {
  json strings = json::array();
  for (size_t i = 0; i < s.strings.size(); ++i)
    strings.push_back(s.strings.name(static_cast<int>(i)));
  emit({{"t", "strings"}, {"v", strings}});
  emit(
      {{"t", "totals"}, {"scenes", s.scenes}, {"support_relations", s.support_relations}});
  json rows = json::array();
  for (const auto& [k, n] : s.scene_types) rows.push_back({k, n});
  emit({{"t", "scene_types"}, {"v", rows}});
  rows = json::array();
  for (const auto& [k, v] : s.occurrence) rows.push_back({k.first, k.second, v.first, v.second});
  emit({{"t", "occurrence"}, {"v", rows}});
  rows = json::array();
  for (const auto& [k, n] : s.object_counts)
    rows.push_back({std::get<0>(k), std::get<1>(k), std::get<2>(k), n});
  emit({{"t", "object_counts"}, {"v", rows}});
  rows = json::array();
  for (const auto& [k, n] : s.support) {
    rows.push_back(
        {std::get<0>(k), std::get<1>(k), std::get<2>(k), std::get<3>(k), std::get<4>(k), n});
  }
  emit({{"t", "support"}, {"v", rows}});
  rows = json::array();
  for (const auto& [k, n] : s.child_counts)
    rows.push_back({std::get<0>(k), std::get<1>(k), std::get<2>(k), n});
  emit({{"t", "child_counts"}, {"v", rows}});
  rows = json::array();
  for (const auto& [k, n] : s.instances) rows.push_back({k, n});
  emit({{"t", "instances"}, {"v", rows}});
  rows = json::array();
  for (const auto& [k, n] : s.cooccurrence) rows.push_back({k.first, k.second, n});
  emit({{"t", "cooccurrence"}, {"v", rows}});
}

void encodeReservoirs(const PriorAccumulator::State& s, Emitter& emit) {
  for (const auto& [k, r] : s.relpos) {
    json rows = json::array();
    for (const RelPosRow& row : r.sorted()) {
      json o = orderJson(row.order);
      for (json v :
           {json(row.scene_type), json(row.x_m), json(row.y_m), json(row.z_m), json(row.theta_rad)})
        o.push_back(v);
      rows.push_back(o);
    }
    emit({{"t", "relpos"},
                     {"key", {std::get<0>(k), std::get<1>(k), std::get<2>(k)}},
                     {"total", r.total()},
                     {"v", rows}});
  }
  for (const auto& [k, r] : s.sizes) {
    json rows = json::array();
    for (const SizeRow& row : r.sorted()) {
      json o = orderJson(row.order);
      for (json v : {json(row.category), json(row.x_m), json(row.y_m), json(row.z_m)})
        o.push_back(v);
      rows.push_back(o);
    }
    emit({{"t", "sizes"}, {"key", k}, {"total", r.total()}, {"v", rows}});
  }
  for (const char* kind : {"gaps", "rooms"}) {
    const auto& map = std::string(kind) == "gaps" ? s.gaps : s.rooms;
    for (const auto& [k, r] : map) {
      json rows = json::array();
      for (const ValueRow& row : r.sorted()) {
        json o = orderJson(row.order);
        for (double v : row.v) o.push_back(v);
        rows.push_back(o);
      }
      emit({{"t", kind}, {"key", k}, {"total", r.total()}, {"v", rows}});
    }
  }
}

void encodeRun(const MiningRun& run, Emitter& emit) {
  json files = json::array();
  for (size_t i = 0; i < run.provenance.size(); ++i) {
    const CorpusInputRecord& r = run.provenance[i];
    files.push_back({run.file_ordinals[i], r.path, r.reader, r.content_hash, r.scenes, r.objects,
                     r.support_relations, r.skipped});
  }
  json readers = json::array();
  for (const auto& [name, c] : run.counts)
    readers.push_back({name, c.files, c.scenes, c.objects, c.support_relations, c.skipped});
  json issues = json::array();
  for (const ImportIssue& i : run.issues)
    issues.push_back({i.file, i.entry, i.line, i.message, i.skipped});
  json failed = json::array();
  for (const FailedInput& f : run.failed_inputs) failed.push_back({f.path, f.reason});
  json categories = json::array();
  for (const kb::CategoryInfo& c : run.added_categories)
    categories.push_back({c.name, c.parent, c.synonyms, c.wordnet, c.origin});
  emit({{"t", "run"},
                   {"files", files},
                   {"readers", readers},
                   {"issues", issues},
                   {"failed", failed},
                   {"unmapped", run.unmapped_labels},
                   {"input_scenes", run.input_scenes},
                   {"categories", categories},
                   {"ssg_metres_per_unit", run.ssg_metres_per_unit},
                   {"scenes_read", run.scenes_read},
                   {"objects", run.objects}});
}

}  // namespace

kb::Status encodePartialLines(const PartialHeader& h, const MiningRun& run,
                              const std::function<kb::Status(const std::string&)>& line,
                              bool with_reservoirs) {
  Emitter emit{line};
  emit({{"format", kFormat},
        {"version", kVersion},
        {"shard", {h.shard_index, h.shard_count}},
        {"inputs", h.inputs},
        {"replicate", h.replicate},
        {"relpos_cap", h.mining.relpos_cap},
        {"stats_cap", h.mining.stats_cap},
        {"seed", h.mining.seed},
        {"max_sibling_gap_m", h.mining.max_sibling_gap_m}});
  encodeTables(run.priors.state(), emit);
  if (with_reservoirs) encodeReservoirs(run.priors.state(), emit);
  encodeRun(run, emit);
  if (!emit.status) return emit.status;
  return line(json{{"t", "end"}, {"lines", emit.lines}}.dump());
}

std::string encodePartial(const PartialHeader& h, const MiningRun& run) {
  std::string out;
  (void)encodePartialLines(h, run, [&out](const std::string& line) {
    out += line + "\n";
    return kb::ok();
  });
  return out;
}

namespace {

// Decodes one line (after the header) into the run; throws on a malformed line.
void decodeLine(const json& j, PartialRun& out, bool& ended, size_t line_count) {
  PriorAccumulator::State& s = out.run.priors.mutableState();
  const std::string t = j.at("t").get<std::string>();
  const size_t n_strings = s.strings.size();
  auto id = [n_strings](const json& v) {
    int i = v.get<int>();
    if (i < 0 || static_cast<size_t>(i) >= n_strings)
      throw std::out_of_range("string index " + std::to_string(i) + " out of range");
    return i;
  };
  const size_t cap_r = out.header.mining.relpos_cap, cap_s = out.header.mining.stats_cap;
  const uint64_t seed = out.header.mining.seed;
  auto place = [seed](auto& row, const json& v) {
    row.order = orderOf(v);
    row.priority = samplePriority(seed, row.order);
  };
  if (t == "strings") {
    for (const json& v : j.at("v")) s.strings.id(v.get<std::string>());
    if (s.strings.size() != j.at("v").size())
      throw std::out_of_range("a string appears twice in the string table");
  } else if (t == "totals") {
    s.scenes = j.at("scenes").get<int64_t>();
    s.support_relations = j.at("support_relations").get<int64_t>();
  } else if (t == "scene_types") {
    for (const json& v : j.at("v")) s.scene_types[id(v.at(0))] += v.at(1).get<int64_t>();
  } else if (t == "occurrence") {
    for (const json& v : j.at("v"))
      s.occurrence[{id(v.at(0)), id(v.at(1))}] = {v.at(2).get<int64_t>(), v.at(3).get<int64_t>()};
  } else if (t == "object_counts") {
    for (const json& v : j.at("v"))
      s.object_counts[{id(v.at(0)), id(v.at(1)), v.at(2).get<int>()}] = v.at(3).get<int64_t>();
  } else if (t == "support") {
    for (const json& v : j.at("v")) {
      s.support[{id(v.at(0)), id(v.at(1)), id(v.at(2)), id(v.at(3)), id(v.at(4))}] =
          v.at(5).get<int64_t>();
    }
  } else if (t == "child_counts") {
    for (const json& v : j.at("v"))
      s.child_counts[{id(v.at(0)), id(v.at(1)), v.at(2).get<int>()}] = v.at(3).get<int64_t>();
  } else if (t == "instances") {
    for (const json& v : j.at("v")) s.instances[id(v.at(0))] = v.at(1).get<int64_t>();
  } else if (t == "cooccurrence") {
    for (const json& v : j.at("v"))
      s.cooccurrence[{id(v.at(0)), id(v.at(1))}] = v.at(2).get<int64_t>();
  } else if (t == "relpos") {
    std::vector<RelPosRow> rows;
    for (const json& v : j.at("v")) {
      RelPosRow r;
      place(r, v);
      r.scene_type = id(v.at(4));
      r.x_m = v.at(5).get<double>();
      r.y_m = v.at(6).get<double>();
      r.z_m = v.at(7).get<double>();
      r.theta_rad = v.at(8).get<double>();
      rows.push_back(r);
    }
    const json& k = j.at("key");
    s.relpos[{id(k.at(0)), id(k.at(1)), id(k.at(2))}].restore(std::move(rows),
                                                              j.at("total").get<int64_t>(), cap_r);
  } else if (t == "sizes") {
    std::vector<SizeRow> rows;
    for (const json& v : j.at("v")) {
      SizeRow r;
      place(r, v);
      r.category = id(v.at(4));
      r.x_m = v.at(5).get<double>();
      r.y_m = v.at(6).get<double>();
      r.z_m = v.at(7).get<double>();
      rows.push_back(r);
    }
    s.sizes[id(j.at("key"))].restore(std::move(rows), j.at("total").get<int64_t>(), cap_s);
  } else if (t == "gaps" || t == "rooms") {
    std::vector<ValueRow> rows;
    for (const json& v : j.at("v")) {
      ValueRow r;
      place(r, v);
      for (int c = 0; c < 3; ++c) r.v[c] = v.at(4 + c).get<double>();
      rows.push_back(r);
    }
    (t == "gaps" ? s.gaps : s.rooms)[id(j.at("key"))].restore(std::move(rows),
                                                              j.at("total").get<int64_t>(), cap_s);
  } else if (t == "run") {
    MiningRun& run = out.run;
    for (const json& f : j.at("files")) {
      run.file_ordinals.push_back(f.at(0).get<uint32_t>());
      run.provenance.push_back({f.at(1).get<std::string>(), f.at(2).get<std::string>(),
                                f.at(3).get<std::string>(), f.at(4).get<int>(), f.at(5).get<int>(),
                                f.at(6).get<int>(), f.at(7).get<int>()});
    }
    for (const json& r : j.at("readers")) {
      run.counts[r.at(0).get<std::string>()] = {r.at(0).get<std::string>(), r.at(1).get<int>(),
                                                r.at(2).get<int>(),         r.at(3).get<int>(),
                                                r.at(4).get<int>(),         r.at(5).get<int>()};
    }
    for (const json& i : j.at("issues")) {
      run.issues.push_back({i.at(0).get<std::string>(), i.at(1).get<std::string>(),
                            i.at(2).get<int>(), i.at(3).get<std::string>(), i.at(4).get<bool>()});
    }
    for (const json& f : j.at("failed"))
      run.failed_inputs.push_back({f.at(0).get<std::string>(), f.at(1).get<std::string>()});
    run.unmapped_labels = j.at("unmapped").get<std::map<std::string, int64_t>>();
    run.input_scenes = j.at("input_scenes").get<std::vector<int64_t>>();
    for (const json& c : j.at("categories")) {
      run.added_categories.push_back({c.at(0).get<std::string>(), c.at(1).get<std::string>(),
                                      c.at(2).get<std::vector<std::string>>(),
                                      c.at(3).get<std::string>(), c.at(4).get<std::string>()});
    }
    run.ssg_metres_per_unit = j.at("ssg_metres_per_unit").get<double>();
    run.scenes_read = j.at("scenes_read").get<int64_t>();
    run.objects = j.at("objects").get<int64_t>();
  } else if (t == "end") {
    if (j.at("lines").get<size_t>() != line_count)
      throw std::out_of_range("the end line counts a different number of lines");
    ended = true;
  } else {
    throw std::out_of_range("unknown line kind '" + t + "'");
  }
}

}  // namespace

kb::Result<PartialRun> decodePartial(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  return decodePartialLines([&in](std::string& line) { return bool(std::getline(in, line)); },
                            name);
}

kb::Result<PartialRun> decodePartialLines(const std::function<bool(std::string&)>& next,
                                          const std::string& name) {
  const std::string redo = "; rebuild it with `kbuild build --shard K/N --partial FILE`";
  std::string line;
  if (!next(line))
    return kb::fail(name + ":1: empty file, not a kbuild partial" + redo);
  json header = json::parse(line, nullptr, false);
  if (header.is_discarded() || !header.is_object() || header.value("format", "") != kFormat) {
    return kb::fail(
        name + ":1: not a kbuild partial (the first line must be a header with \"format\": \"" +
        kFormat + "\")");
  }
  if (header.value("version", 0) != kVersion) {
    return kb::fail(name + ":1: partial format version " +
                    std::to_string(header.value("version", 0)) + ", this kbuild reads version " +
                    std::to_string(kVersion) + redo);
  }
  PartialRun out{{}, MiningRun{PriorAccumulator{}}};
  try {
    PartialHeader& h = out.header;
    h.shard_index = header.at("shard").at(0).get<int>();
    h.shard_count = header.at("shard").at(1).get<int>();
    h.inputs = header.at("inputs").get<std::vector<std::string>>();
    h.replicate = header.at("replicate").get<int>();
    h.mining.relpos_cap = header.at("relpos_cap").get<size_t>();
    h.mining.stats_cap = header.at("stats_cap").get<size_t>();
    h.mining.seed = header.at("seed").get<uint64_t>();
    h.mining.max_sibling_gap_m = header.at("max_sibling_gap_m").get<double>();
  } catch (const std::exception& e) {
    return kb::fail(name + ":1: bad partial header: " + e.what() + redo);
  }
  out.run.priors = PriorAccumulator(out.header.mining);
  bool ended = false;
  size_t count = 1;
  for (int number = 2; next(line); ++number) {
    if (ended)
      return kb::fail(name + ":" + std::to_string(number) + ": text after the end line" + redo);
    json j = json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object())
      return kb::fail(name + ":" + std::to_string(number) + ": not a JSON object" + redo);
    try {
      decodeLine(j, out, ended, count);
    } catch (const std::exception& e) {
      return kb::fail(name + ":" + std::to_string(number) + ": " + e.what() + redo);
    }
    ++count;
  }
  if (!ended) return kb::fail(name + ": no end line: the partial is truncated" + redo);
  return out;
}

}  // namespace kbuild
