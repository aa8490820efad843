// The KB builder pipeline: read corpora, map labels, complete scenes, mine, write.
#include "kbuild/corpus_build.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "kb/default_paths.h"
#include "kb/knowledge_base.h"
#include "kb/utf8.h"
#include "kbuild/category_mapper.h"
#include "kbuild/category_shapes.h"
#include "kbuild/content_hash.h"
#include "kbuild/kb_lock.h"
#include "kbuild/kb_writer.h"
#include "kbuild/prior_miner.h"
#include "kbuild/procthor_reader.h"
#include "kbuild/scene_json_reader.h"
#include "kbuild/scene_type_inference.h"
#include "kbuild/sh3d_reader.h"
#include "kbuild/ssg_reader.h"
#include "kbuild/support_inference.h"
#include "kb/wordnet.h"

namespace kbuild {

namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

std::string fileHash(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return ContentHash().add(std::string_view(bytes.str())).hex();
}

std::vector<fs::path> filesWithExtension(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    if (entry.is_regular_file() && name.size() > extension.size() &&
        name.compare(name.size() - extension.size(), extension.size(), extension) == 0) {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Corpus label -> category table (data/corpus_labels.tsv); "-" marks labels to drop.
kb::Result<std::map<std::string, std::string>> loadLabelTable(const fs::path& path) {
  std::ifstream in(path);
  if (!in) return kb::fail(path.string() + ": cannot read the corpus label table");
  std::map<std::string, std::string> table;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || line[0] == '#') continue;
    size_t tab = line.find('\t');
    if (tab == std::string::npos) {
      return kb::fail(path.string() + ":" + std::to_string(number) + ": expected label<TAB>category");
    }
    table[line.substr(0, tab)] = line.substr(tab + 1);
  }
  return table;
}

// "DiningTable" -> "dining table", "desk_lamp" -> "desk lamp".
std::string humanise(const std::string& label) {
  std::string out;
  for (size_t i = 0; i < label.size(); ++i) {
    char c = label[i];
    if (c == '_' || c == '-') {
      out += ' ';
      continue;
    }
    bool upper = std::isupper(static_cast<unsigned char>(c));
    if (upper && i > 0 && std::islower(static_cast<unsigned char>(label[i - 1]))) out += ' ';
    out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

class LabelMapper {
 public:
  LabelMapper(std::map<std::string, std::string> table, CategoryMapper& mapper)
      : table_(std::move(table)), mapper_(mapper) {}

  /// The category of a label, or "" when it names nothing to mine.
  const std::string& map(const std::string& label, std::map<std::string, int>& unmapped) {
    auto cached = cache_.find(label);
    if (cached != cache_.end()) {
      if (cached->second.empty() && !dropped_.count(label)) ++unmapped[label];
      return cached->second;
    }
    std::string category;
    auto it = table_.find(label);
    if (it == table_.end()) it = table_.find(humanise(label));
    if (it != table_.end()) {
      if (it->second == "-") dropped_.insert(label);
      else category = it->second;
    } else {
      CategoryMatch match = mapper_.map(humanise(label), {}, "");
      if (match.how != CategoryMatch::How::Unknown) category = match.category;
      else ++unmapped[label];
    }
    return cache_[label] = category;
  }

 private:
  std::map<std::string, std::string> table_;
  CategoryMapper& mapper_;
  std::map<std::string, std::string> cache_;
  std::set<std::string> dropped_;
};

struct ReadInput {
  std::string reader;
  std::vector<fs::path> files;
  fs::path procthor_assets;
};

kb::Result<ReadInput> classify(const std::string& input) {
  const fs::path path(input);
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    if (path.extension() == ".ssg") return ReadInput{"stanford-ssg", {path}, {}};
    if (path.extension() == ".sh3d") return ReadInput{"sh3d", {path}, {}};
    if (path.extension() == ".json") return ReadInput{"scene-json", {path}, {}};
    return kb::fail(input + ": not a corpus file (expected .ssg, .sh3d or .json, or a folder)");
  }
  if (!fs::is_directory(path, ec)) return kb::fail(input + ": no such file or folder");
  if (fs::exists(path / "asset-database.json")) {
    return ReadInput{"procthor", filesWithExtension(path, ".jsonl.gz"), path / "asset-database.json"};
  }
  for (const auto& [reader, extension] : std::vector<std::pair<std::string, std::string>>{
           {"stanford-ssg", ".ssg"}, {"sh3d", ".sh3d"}, {"scene-json", ".json"}}) {
    auto files = filesWithExtension(path, extension);
    if (!files.empty()) return ReadInput{reader, files, {}};
  }
  return kb::fail(input + ": no .ssg, .sh3d, scene .json or ProcTHOR files in this folder");
}

// Everything the phases share.
struct BuildState {
  CorpusBuildSummary summary;
  std::vector<CorpusScene> scenes;
  std::vector<CorpusInputRecord> provenance;
  std::map<std::string, ReaderCounts> counts;
};

void failInput(BuildState& state, const std::string& path, const std::string& reason) {
  state.summary.issues.push_back({path, "", 0, reason, true});
  state.summary.failed_inputs.push_back({path, reason});
}

// The Stanford unit for one input: the option, else the estimate; NaN (input failed) when
// neither gives one.
double ssgUnit(const ReadInput& in, const std::string& input, const CorpusBuildOptions& options,
               BuildState& state) {
  if (options.ssg_metres_per_unit > 0) return options.ssg_metres_per_unit;
  std::vector<std::string> paths;
  for (const auto& f : in.files) paths.push_back(f.string());
  const double scale = estimateSsgUnitScale(paths);
  if (!(scale > 0)) {
    failInput(state, input,
              "cannot estimate the Stanford SSG unit: it needs 5 or more desks, dining tables or "
              "kitchen counters standing on the floor in these " + std::to_string(paths.size()) +
              " files; pass the unit with --ssg-unit M (metres per unit; the Stanford corpus uses about 0.0173)");
    return scale;
  }
  state.summary.ssg_metres_per_unit = scale;
  return scale;
}

// Reads one corpus file with its reader; problems go to the summary's issues.
std::vector<CorpusScene> readCorpusFile(const ReadInput& in, const fs::path& file, double scale,
                                        const std::optional<ProcthorAssets>& assets, ImportIssues& issues) {
  std::vector<CorpusScene> read;
  auto failed = [&](const kb::Error& e) { issues.push_back({file.string(), "", 0, e.message, true}); };
  if (in.reader == "stanford-ssg") {
    auto scene = readSsgFile(file.string(), scale, issues);
    if (scene) read.push_back(std::move(scene).value()); else failed(scene.error());
  } else if (in.reader == "sh3d") {
    auto home = readSh3dHome(file.string(), issues);
    if (home) read = std::move(home).value(); else failed(home.error());
  } else if (in.reader == "procthor") {
    auto houses = readProcthorHouses(file.string(), *assets, issues);
    if (houses) read = std::move(houses).value(); else failed(houses.error());
  } else {
    std::ifstream stream(file, std::ios::binary);
    std::ostringstream text;
    text << stream.rdbuf();
    auto scene = readSceneJson(text.str(), file.string(), issues);
    if (scene) read.push_back(std::move(scene).value()); else failed(scene.error());
  }
  return read;
}

// Every string a corpus reader took from a file is checked once here, whatever the reader: an
// object with a name that is not UTF-8 is left out, a scene whose own names are not is skipped,
// each with an issue naming the file, the string and the byte. Returns false to skip the scene.
bool keepValidUtf8(CorpusScene& scene, ImportIssues& issues) {
  auto bad = [&](const std::string& text, const std::string& what, const std::string& entry) {
    kb::Status s = kb::checkUtf8(text, what + " '" + kb::printableUtf8(text) + "'");
    if (s) return false;
    issues.push_back({scene.source_path, entry, 0, s.error().message + "; left out", true});
    return true;
  };
  if (bad(scene.id, "the scene id", "") || bad(scene.room_name, "the room name", kb::printableUtf8(scene.id)) ||
      bad(scene.scene_type, "the scene type", kb::printableUtf8(scene.id))) {
    return false;
  }
  std::vector<int> new_index(scene.objects.size(), -1);
  std::vector<CorpusObject> kept;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const CorpusObject& o = scene.objects[i];
    bool invalid = bad(o.label, "the object label", scene.id) || bad(o.model_id, "the model id", scene.id) ||
                   bad(o.category, "the category", scene.id);
    for (const std::string& a : o.attributes) invalid = invalid || bad(a, "the attribute", scene.id);
    if (invalid) continue;
    new_index[i] = static_cast<int>(kept.size());
    kept.push_back(o);
  }
  if (kept.size() == scene.objects.size()) return true;
  // Indices of support parents and relations follow the objects that stayed.
  for (CorpusObject& o : kept) {
    if (o.support_parent < 0) continue;
    o.support_parent = new_index[static_cast<size_t>(o.support_parent)];
    if (o.support_parent < 0) o.support = SupportKind::Unknown;
  }
  std::vector<CorpusRelation> relations;
  for (CorpusRelation r : scene.relations) {
    if (r.a < 0 || r.b < 0 || static_cast<size_t>(r.a) >= new_index.size() || static_cast<size_t>(r.b) >= new_index.size()) continue;
    r.a = new_index[static_cast<size_t>(r.a)];
    r.b = new_index[static_cast<size_t>(r.b)];
    if (r.a >= 0 && r.b >= 0) relations.push_back(r);
  }
  scene.objects = std::move(kept);
  scene.relations = std::move(relations);
  return true;
}

// Phase: read one input (a file or a folder of one reader's files).
void readInput(const std::string& input, const CorpusBuildOptions& options, BuildState& state) {
  if (kb::Status s = kb::checkUtf8(input, "the corpus path"); !s) {
    failInput(state, kb::printableUtf8(input), s.error().message + " (rename it)");
    return;
  }
  auto classified = classify(input);
  if (!classified) {
    failInput(state, input, classified.error().message);
    return;
  }
  const ReadInput& in = classified.value();
  ReaderCounts& rc = state.counts[in.reader];
  rc.reader = in.reader;
  const double scale = in.reader == "stanford-ssg" ? ssgUnit(in, input, options, state) : 1.0;
  if (!(scale > 0)) return;
  std::optional<ProcthorAssets> assets;
  if (in.reader == "procthor") {
    auto loaded = ProcthorAssets::load(in.procthor_assets.string());
    if (!loaded) {
      failInput(state, in.procthor_assets.string(), loaded.error().message);
      return;
    }
    assets = std::move(loaded).value();
  }
  int scenes_read = 0;
  for (const fs::path& file : in.files) {
    ImportIssues& issues = state.summary.issues;
    const size_t issues_before = issues.size();
    std::vector<CorpusScene> read = readCorpusFile(in, file, scale, assets, issues);
    int skipped = 0;
    for (size_t i = issues_before; i < issues.size(); ++i) skipped += issues[i].skipped ? 1 : 0;
    CorpusInputRecord record{file.string(), in.reader, fileHash(file), 0, 0, 0, skipped};
    ++rc.files;
    rc.skipped += skipped;
    for (CorpusScene& scene : read) {
      if (!keepValidUtf8(scene, issues)) continue;
      ++record.scenes;
      record.objects += static_cast<int>(scene.objects.size());
      for (const CorpusObject& o : scene.objects) record.support_relations += o.support == SupportKind::Object ? 1 : 0;
      state.scenes.push_back(std::move(scene));
    }
    scenes_read += record.scenes;
    rc.scenes += record.scenes;
    rc.objects += record.objects;
    rc.support_relations += record.support_relations;
    state.provenance.push_back(record);
  }
  if (scenes_read == 0) failInput(state, input, "no scene could be read from it");
}

// Phase: categories, then what the corpora leave out (support, scene type).
void completeScenes(std::vector<CorpusScene>& scenes, const kb::Taxonomy& taxonomy, LabelMapper& label_mapper,
                    const ShapeRules& shapes, std::map<std::string, int>& unmapped) {
  for (CorpusScene& scene : scenes) {
    std::vector<std::string> categories;
    for (CorpusObject& o : scene.objects) {
      // A category the corpus already gives in the taxonomy's words (scene JSON) is kept.
      auto given = o.category.empty() ? std::nullopt : taxonomy.resolve(o.category);
      o.category = given ? *given : label_mapper.map(o.label, unmapped);
      if (!o.category.empty()) categories.push_back(o.category);
    }
    inferSupport(scene);
    if (scene.scene_type.empty() || scene.scene_type == "unknown") {
      std::string guess = inferSceneType(categories);
      if (!guess.empty() && guess != "unknown") {
        scene.scene_type = guess;
        scene.scene_type_inferred = true;
      } else {
        scene.scene_type = "unknown";
      }
    }
    // Broad labels made specific by size and placement, as models are ("lamp" 1.7 m tall).
    for (CorpusObject& o : scene.objects) {
      if (o.category.empty()) continue;
      ShapeFacts facts{o.size_m, o.position_m.z, o.support == SupportKind::Wall,
                       o.support == SupportKind::Ceiling, scene.scene_type};
      if (auto specific = shapes.refine(o.category, facts)) o.category = *specific;
    }
  }
}

// The rule that nothing is lost: a failed input, or fewer scenes than the priors being
// replaced were mined from, stops the build unless allow_shrink.
kb::Status checkNothingLost(const CorpusBuildSummary& summary, const CorpusBuildOptions& options,
                            int scenes) {
  if (scenes == 0) {
    return kb::fail("no scene could be read from the corpus inputs; the problems:" +
                    listIssues(summary.issues, options.problems_listed));
  }
  if (options.allow_shrink) return kb::ok();
  std::string why;
  for (const FailedInput& f : summary.failed_inputs) why += "\n  " + f.path + ": " + f.reason;
  const bool shrinks = summary.previous_scenes > 0 && scenes < summary.previous_scenes;
  if (why.empty() && !shrinks) return kb::ok();
  std::string message = "not written: ";
  if (shrinks) {
    message += "the new priors would come from " + std::to_string(scenes) + " scenes, those in " +
               options.kb_path + " from " + std::to_string(summary.previous_scenes);
  } else {
    message += "an input failed, so the priors would miss its scenes";
  }
  if (!why.empty()) message += "; inputs that failed:" + why;
  return kb::fail(message + "\nFix the inputs, or pass --allow-shrink to replace the priors anyway.");
}

}  // namespace

kb::Result<CorpusBuildSummary> buildPriors(const CorpusBuildOptions& options) {
  if (options.kb_path.empty()) return kb::fail("no KB path given (--kb)");
  auto lock = KbLock::acquire(options.kb_path);
  if (!lock) return lock.error();
  BuildState state;
  CorpusBuildSummary& summary = state.summary;
  auto opened = kb::KnowledgeBase::open(options.kb_path);
  if (!opened) {
    return kb::fail(opened.error().message + " (run `kbuild models` first: priors are added to a KB that holds the model library)");
  }
  kb::Taxonomy taxonomy = (*opened)->taxonomy();
  std::string built_from = (*opened)->meta("corpus_scenes_read");
  if (built_from.empty()) built_from = (*opened)->meta("corpus_built_at_scenes");
  summary.previous_scenes = built_from.empty() ? 0 : std::atoi(built_from.c_str());
  opened.value().reset();

  const fs::path data_dir = options.data_dir.empty() ? fs::path(kb::dataDir()) : fs::path(options.data_dir);
  auto labels = loadLabelTable(data_dir / "corpus_labels.tsv");
  if (!labels) return labels.error();
  auto overrides = loadNameOverrides((data_dir / "model_names.tsv").string());
  if (!overrides) return overrides.error();
  const WordNet* wordnet = nullptr;
  if (auto wn = WordNet::instance()) wordnet = wn.value();
  auto loaded_shapes = ShapeRules::load((data_dir / "category_shapes.tsv").string());
  if (!loaded_shapes) return loaded_shapes.error();
  const ShapeRules shapes = loaded_shapes->restrictedTo(taxonomy);  // the KB's taxonomy may be smaller
  CategoryMapper mapper(taxonomy, overrides.value(), wordnet);
  LabelMapper label_mapper(std::move(labels).value(), mapper);

  // Phase: read, then complete.
  const auto read_start = Clock::now();
  std::vector<std::string> inputs = options.inputs;
  if (inputs.empty()) inputs.push_back((data_dir / "scenes").string());
  for (const std::string& input : inputs) readInput(input, options, state);
  std::vector<CorpusScene>& scenes = state.scenes;
  const int scenes_read = static_cast<int>(scenes.size());
  if (kb::Status s = checkNothingLost(summary, options, scenes_read); !s) return s.error();
  completeScenes(scenes, taxonomy, label_mapper, shapes, summary.unmapped_labels);
  if (options.replicate > 1) {
    const size_t original = scenes.size();
    scenes.reserve(original * options.replicate);
    for (int r = 1; r < options.replicate; ++r) {
      for (size_t i = 0; i < original; ++i) scenes.push_back(scenes[i]);
    }
  }
  summary.read_seconds = secondsSince(read_start);

  // Phase: mine.
  const auto mine_start = Clock::now();
  MiningOptions mining;
  mining.taxonomy = &taxonomy;
  MinedPriors priors = minePriors(scenes, mining);
  summary.mine_seconds = secondsSince(mine_start);
  summary.scenes = static_cast<int>(scenes.size());
  for (const CorpusScene& s : scenes) summary.objects += static_cast<int>(s.objects.size());
  summary.support_relations = priors.support_relations;
  summary.relpos_samples = static_cast<int>(priors.relpos.size());
  for (auto& [name, rc] : state.counts) summary.readers.push_back(rc);

  // Phase: write, carrying the model library over.
  const auto write_start = Clock::now();
  KbContents contents;
  contents.taxonomy = &taxonomy;
  contents.priors = &priors;
  contents.corpus_inputs = state.provenance;
  contents.carry_models = true;
  contents.check_counts = &summary.check;
  contents.carry_from = options.kb_path;
  contents.issues = summary.issues;
  contents.issue_stage = "corpus";
  char scale_text[32];
  std::snprintf(scale_text, sizeof scale_text, "%.6f", summary.ssg_metres_per_unit);
  contents.meta = {{"corpus_ssg_metres_per_unit", scale_text},
                   {"corpus_backoff_k", "5"},
                   {"corpus_built_at_scenes", std::to_string(summary.scenes)},
                   {"corpus_scenes_read", std::to_string(scenes_read)}};
  if (kb::Status s = writeKb(options.kb_path, contents); !s) return s.error();
  summary.write_seconds = secondsSince(write_start);
  return summary;
}

}  // namespace kbuild
