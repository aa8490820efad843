// Reading and mining scene corpora for `kbuild build`, file by file on worker threads, into
// mergeable accumulators (corpus_mining.h). Label mapping is the one step the workers take in
// turn; everything else runs in parallel. Results per file are kept in file order, so issues
// and provenance read the same whatever the thread count.
#include "kbuild/corpus_mining.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "kb/default_paths.h"
#include "kb/utf8.h"
#include "kb/wordnet.h"
#include "kbuild/category_mapper.h"
#include "kbuild/category_shapes.h"
#include "kbuild/content_hash.h"
#include "kbuild/corpus_build.h"
#include "kbuild/procthor_reader.h"
#include "kbuild/scene_json_reader.h"
#include "kbuild/scene_type_inference.h"
#include "kbuild/sh3d_reader.h"
#include "kbuild/ssg_reader.h"
#include "kbuild/support_inference.h"

namespace kbuild {

namespace fs = std::filesystem;

namespace {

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
      return kb::fail(path.string() + ":" + std::to_string(number) +
                      ": expected label<TAB>category");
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
  const std::string& map(const std::string& label, std::map<std::string, int64_t>& unmapped) {
    auto cached = cache_.find(label);
    if (cached != cache_.end()) {
      if (cached->second.empty() && !dropped_.count(label)) ++unmapped[label];
      return cached->second;
    }
    std::string category;
    auto it = table_.find(label);
    if (it == table_.end()) it = table_.find(humanise(label));
    if (it != table_.end()) {
      if (it->second == "-")
        dropped_.insert(label);
      else
        category = it->second;
    } else {
      CategoryMatch match = mapper_.map(humanise(label), {}, "");
      if (match.how != CategoryMatch::How::Unknown)
        category = match.category;
      else
        ++unmapped[label];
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
    return ReadInput{"procthor", filesWithExtension(path, ".jsonl.gz"),
                     path / "asset-database.json"};
  }
  for (const auto& [reader, extension] : std::vector<std::pair<std::string, std::string>>{
           {"stanford-ssg", ".ssg"}, {"sh3d", ".sh3d"}, {"scene-json", ".json"}}) {
    auto files = filesWithExtension(path, extension);
    if (!files.empty()) return ReadInput{reader, files, {}};
  }
  return kb::fail(input + ": no .ssg, .sh3d, scene .json or ProcTHOR files in this folder");
}
void failInput(MiningRun& run, const std::string& path, const std::string& reason) {
  run.issues.push_back({path, "", 0, reason, true});
  run.failed_inputs.push_back({path, reason});
}

// The Stanford unit for one input: the option, else the estimate; NaN (input failed) when
// neither gives one.
double ssgUnit(const ReadInput& in, const std::string& input, const CorpusBuildOptions& options,
               MiningRun& run, bool report) {
  if (options.ssg_metres_per_unit > 0) return options.ssg_metres_per_unit;
  std::vector<std::string> paths;
  for (const auto& f : in.files) paths.push_back(f.string());
  const double scale = estimateSsgUnitScale(paths);
  if (!(scale > 0)) {
    if (report)
      failInput(run, input,
                "cannot estimate the Stanford SSG unit: it needs 5 or more desks, dining tables or "
                "kitchen counters standing on the floor in these " +
                    std::to_string(paths.size()) +
                    " files; pass the unit with --ssg-unit M (metres per unit; the Stanford corpus "
                    "uses about 0.0173)");
    return scale;
  }
  run.ssg_metres_per_unit = scale;
  return scale;
}

// Reads one corpus file with its reader; problems go to the summary's issues.
std::vector<CorpusScene> readCorpusFile(const ReadInput& in, const fs::path& file, double scale,
                                        const std::optional<ProcthorAssets>& assets,
                                        ImportIssues& issues) {
  std::vector<CorpusScene> read;
  auto failed = [&](const kb::Error& e) {
    issues.push_back({file.string(), "", 0, e.message, true});
  };
  if (in.reader == "stanford-ssg") {
    auto scene = readSsgFile(file.string(), scale, issues);
    if (scene)
      read.push_back(std::move(scene).value());
    else
      failed(scene.error());
  } else if (in.reader == "sh3d") {
    auto home = readSh3dHome(file.string(), issues);
    if (home)
      read = std::move(home).value();
    else
      failed(home.error());
  } else if (in.reader == "procthor") {
    auto houses = readProcthorHouses(file.string(), *assets, issues);
    if (houses)
      read = std::move(houses).value();
    else
      failed(houses.error());
  } else {
    std::ifstream stream(file, std::ios::binary);
    std::ostringstream text;
    text << stream.rdbuf();
    auto scene = readSceneJson(text.str(), file.string(), issues);
    if (scene)
      read.push_back(std::move(scene).value());
    else
      failed(scene.error());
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
  if (bad(scene.id, "the scene id", "") ||
      bad(scene.room_name, "the room name", kb::printableUtf8(scene.id)) ||
      bad(scene.scene_type, "the scene type", kb::printableUtf8(scene.id))) {
    return false;
  }
  std::vector<int> new_index(scene.objects.size(), -1);
  std::vector<CorpusObject> kept;
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const CorpusObject& o = scene.objects[i];
    bool invalid = bad(o.label, "the object label", scene.id) ||
                   bad(o.model_id, "the model id", scene.id) ||
                   bad(o.category, "the category", scene.id);
    for (const std::string& a : o.attributes)
      invalid = invalid || bad(a, "the attribute", scene.id);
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
    if (r.a < 0 || r.b < 0 || static_cast<size_t>(r.a) >= new_index.size() ||
        static_cast<size_t>(r.b) >= new_index.size())
      continue;
    r.a = new_index[static_cast<size_t>(r.a)];
    r.b = new_index[static_cast<size_t>(r.b)];
    if (r.a >= 0 && r.b >= 0) relations.push_back(r);
  }
  scene.objects = std::move(kept);
  scene.relations = std::move(relations);
  return true;
}
// Phase: categories. Label mapping may add WordNet categories to the taxonomy, so workers
// take turns here (the mapper's answers do not depend on the order; docs of CategoryMapper).
void assignCategories(std::vector<CorpusScene>& scenes, const kb::Taxonomy& taxonomy,
                      LabelMapper& label_mapper, std::map<std::string, int64_t>& unmapped) {
  for (CorpusScene& scene : scenes) {
    for (CorpusObject& o : scene.objects) {
      // A category the corpus already gives in the taxonomy's words (scene JSON) is kept.
      auto given = o.category.empty() ? std::nullopt : taxonomy.resolve(o.category);
      o.category = given ? *given : label_mapper.map(o.label, unmapped);
    }
  }
}

// Phase: what the corpora leave out (support, scene type), and specific categories by shape.
void completeScenes(std::vector<CorpusScene>& scenes, const ShapeRules& shapes) {
  for (CorpusScene& scene : scenes) {
    std::vector<std::string> categories;
    for (const CorpusObject& o : scene.objects) {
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

// One input, opened: its reader, files, unit and assets.
struct OpenedInput {
  ReadInput read;
  double scale = 1;
  std::optional<ProcthorAssets> assets;
};

// Opens every input; those that fail are reported (by shard 1 only) and left out.
std::vector<std::optional<OpenedInput>> openInputs(const std::vector<std::string>& inputs,
                                                   const CorpusBuildOptions& options,
                                                   MiningRun& run) {
  const bool report = options.shard_index == 1;
  std::vector<std::optional<OpenedInput>> opened(inputs.size());
  run.input_scenes.assign(inputs.size(), -1);
  for (size_t i = 0; i < inputs.size(); ++i) {
    const std::string& input = inputs[i];
    if (kb::Status s = kb::checkUtf8(input, "the corpus path"); !s) {
      if (report) failInput(run, kb::printableUtf8(input), s.error().message + " (rename it)");
      continue;
    }
    auto classified = classify(input);
    if (!classified) {
      if (report) failInput(run, input, classified.error().message);
      continue;
    }
    OpenedInput in{classified.value(), 1.0, std::nullopt};
    run.counts[in.read.reader].reader = in.read.reader;
    in.scale =
        in.read.reader == "stanford-ssg" ? ssgUnit(in.read, input, options, run, report) : 1.0;
    if (!(in.scale > 0)) continue;
    if (in.read.reader == "procthor") {
      auto loaded = ProcthorAssets::load(in.read.procthor_assets.string());
      if (!loaded) {
        if (report) failInput(run, in.read.procthor_assets.string(), loaded.error().message);
        continue;
      }
      in.assets = std::move(loaded).value();
    }
    run.input_scenes[i] = 0;
    opened[i] = std::move(in);
  }
  return opened;
}

struct FileJob {
  size_t input = 0;
  const OpenedInput* in = nullptr;
  fs::path file;
  uint32_t ordinal = 0;  // in the whole build's file list, whatever the shard
  // This shard reports the file (its record, issues and unmapped labels); with scenes split,
  // every shard mines its share of every file, and only the file's own shard reports it.
  bool owner = true;
  int split = 1, share = 0;  // mine the scenes u (replica-major) with u % split == share
};

struct FileResult {
  bool owner = true;
  ImportIssues issues;
  CorpusInputRecord record;
  int64_t objects = 0;
};

// What every worker shares: read-only tables, and the label mapper behind its lock.
struct Shared {
  const kb::Taxonomy& taxonomy;
  const ShapeRules& shapes;
  LabelMapper& labels;
  std::mutex labels_mutex;
  std::map<std::string, int64_t> unmapped;
  int replicate = 1;
  // The one accumulator of the run: workers mine a few scenes into a small one of their own
  // and add it here, so memory holds one set of reservoirs whatever the thread count.
  PriorAccumulator& priors;
  std::mutex priors_mutex;
  kb::Status merged = kb::ok();
};

// Scenes a worker mines before adding them to the shared accumulator: few enough that its
// own reservoirs stay small, enough that the lock is rarely taken.
constexpr size_t kMergeEveryScenes = 64;

void addToShared(PriorAccumulator& batch, Shared& shared) {
  if (batch.scenes() == 0) return;
  {
    std::lock_guard<std::mutex> lock(shared.priors_mutex);
    if (kb::Status s = shared.priors.merge(batch); !s && shared.merged) shared.merged = s;
  }
  batch = PriorAccumulator(batch.options());
}

// Reads, checks, completes and mines one file.
FileResult mineFile(const FileJob& job, Shared& shared, PriorAccumulator& batch) {
  FileResult out;
  out.owner = job.owner;
  std::vector<CorpusScene> read =
      readCorpusFile(job.in->read, job.file, job.in->scale, job.in->assets, out.issues);
  int skipped = 0;
  for (const ImportIssue& issue : out.issues) skipped += issue.skipped ? 1 : 0;
  out.record = {job.file.string(), job.in->read.reader, job.owner ? fileHash(job.file) : "",
                0, 0, 0, skipped};
  std::vector<CorpusScene> kept;
  for (CorpusScene& scene : read) {
    if (!keepValidUtf8(scene, out.issues)) continue;
    ++out.record.scenes;
    out.record.objects += static_cast<int>(scene.objects.size());
    for (const CorpusObject& o : scene.objects)
      out.record.support_relations += o.support == SupportKind::Object ? 1 : 0;
    kept.push_back(std::move(scene));
  }
  {
    std::lock_guard<std::mutex> lock(shared.labels_mutex);
    std::map<std::string, int64_t> not_reported;
    assignCategories(kept, shared.taxonomy, shared.labels,
                     job.owner ? shared.unmapped : not_reported);
  }
  completeScenes(kept, shared.shapes);
  for (int r = 0; r < shared.replicate; ++r) {
    for (size_t s = 0; s < kept.size(); ++s) {
      const size_t unit = static_cast<size_t>(r) * kept.size() + s;
      if (static_cast<int>(unit % static_cast<size_t>(job.split)) != job.share) continue;
      batch.addScene(kept[s], {static_cast<uint32_t>(r), job.ordinal, static_cast<uint32_t>(s)});
      out.objects += static_cast<int64_t>(kept[s].objects.size());
      if (static_cast<size_t>(batch.scenes()) >= kMergeEveryScenes) addToShared(batch, shared);
    }
  }
  addToShared(batch, shared);
  return out;
}

unsigned threadCount(int threads) {
  return threads > 0 ? static_cast<unsigned>(threads)
                     : std::max(1u, std::thread::hardware_concurrency());
}

}  // namespace

kb::Result<MiningRun> mineCorpora(const CorpusBuildOptions& options, kb::Taxonomy& taxonomy) {
  if (options.shard_count < 1 || options.shard_index < 1 ||
      options.shard_index > options.shard_count) {
    return kb::fail("bad shard " + std::to_string(options.shard_index) + "/" +
                    std::to_string(options.shard_count) + ": expected K/N with 1 <= K <= N");
  }
  const fs::path data_dir =
      options.data_dir.empty() ? fs::path(kb::dataDir()) : fs::path(options.data_dir);
  auto table = loadLabelTable(data_dir / "corpus_labels.tsv");
  if (!table) return table.error();
  auto overrides = loadNameOverrides((data_dir / "model_names.tsv").string());
  if (!overrides) return overrides.error();
  const WordNet* wordnet = nullptr;
  if (auto wn = WordNet::instance()) wordnet = wn.value();
  auto loaded_shapes = ShapeRules::load((data_dir / "category_shapes.tsv").string());
  if (!loaded_shapes) return loaded_shapes.error();
  const ShapeRules shapes =
      loaded_shapes->restrictedTo(taxonomy);  // the KB's taxonomy may be smaller
  CategoryMapper mapper(taxonomy, overrides.value(), wordnet);
  LabelMapper label_mapper(std::move(table).value(), mapper);

  std::set<std::string> base;
  for (const kb::CategoryInfo* c : taxonomy.topologicalOrder()) base.insert(c->name);
  MiningOptions mining = options.mining;
  mining.taxonomy = &taxonomy;
  MiningRun run{PriorAccumulator(mining)};
  std::vector<std::string> inputs = options.inputs;
  if (inputs.empty()) inputs.push_back((data_dir / "scenes").string());
  std::vector<std::optional<OpenedInput>> opened = openInputs(inputs, options, run);

  // The files of this shard, numbered over the whole build.
  std::vector<FileJob> jobs;
  uint32_t ordinal = options.first_file_ordinal;
  for (size_t i = 0; i < inputs.size(); ++i) {
    if (!opened[i]) continue;
    for (const fs::path& file : opened[i]->read.files) {
      const bool owner = static_cast<int>(ordinal % static_cast<uint32_t>(
                             options.shard_count)) == options.shard_index - 1;
      if (options.split_scenes) {
        jobs.push_back(
            {i, &*opened[i], file, ordinal, owner, options.shard_count, options.shard_index - 1});
      } else if (owner) {
        jobs.push_back({i, &*opened[i], file, ordinal});
      }
      ++ordinal;
    }
  }

  // Workers take files in turn, adding what they mine to the run's accumulator.
  Shared shared{taxonomy, shapes,      label_mapper, {}, {}, std::max(1, options.replicate),
                run.priors, {},          kb::ok()};
  std::vector<FileResult> results(jobs.size());
  const unsigned threads =
      std::min<unsigned>(threadCount(options.threads), std::max<size_t>(1, jobs.size()));
  std::atomic<size_t> next{0}, finished{0};
  auto worker = [&]() {
    PriorAccumulator batch(mining);
    for (size_t j = next++; j < jobs.size(); j = next++) {
      results[j] = mineFile(jobs[j], shared, batch);
      if (options.on_progress) options.on_progress(++finished, jobs.size());
    }
  };
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  if (!shared.merged) return shared.merged.error();

  // Per-file results in file order.
  for (size_t j = 0; j < jobs.size(); ++j) {
    FileResult& r = results[j];
    run.objects += r.objects;
    if (!r.owner) continue;
    ReaderCounts& rc = run.counts[r.record.reader];
    ++rc.files;
    rc.skipped += r.record.skipped;
    rc.scenes += r.record.scenes;
    rc.objects += r.record.objects;
    rc.support_relations += r.record.support_relations;
    run.input_scenes[jobs[j].input] += r.record.scenes;
    run.scenes_read += r.record.scenes;
    run.issues.insert(run.issues.end(), r.issues.begin(), r.issues.end());
    run.provenance.push_back(std::move(r.record));
    run.file_ordinals.push_back(jobs[j].ordinal);
  }
  run.unmapped_labels = std::move(shared.unmapped);
  for (const kb::CategoryInfo* c : taxonomy.topologicalOrder()) {
    if (!base.count(c->name)) run.added_categories.push_back(*c);
  }
  return run;
}

kb::Status mergeRuns(MiningRun& into, const MiningRun& other) {
  if (into.input_scenes.size() != other.input_scenes.size()) {
    return kb::fail("cannot merge runs over different inputs (" +
                    std::to_string(into.input_scenes.size()) + " and " +
                    std::to_string(other.input_scenes.size()) + " corpus inputs)");
  }
  if (kb::Status s = into.priors.merge(other.priors); !s) return s;
  // Provenance in the build's file order, as one run lists it.
  std::vector<std::pair<uint32_t, CorpusInputRecord>> files;
  for (size_t i = 0; i < into.provenance.size(); ++i)
    files.push_back({into.file_ordinals[i], into.provenance[i]});
  for (size_t i = 0; i < other.provenance.size(); ++i)
    files.push_back({other.file_ordinals[i], other.provenance[i]});
  std::stable_sort(files.begin(), files.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  into.provenance.clear();
  into.file_ordinals.clear();
  for (auto& [ordinal, record] : files) {
    into.file_ordinals.push_back(ordinal);
    into.provenance.push_back(std::move(record));
  }
  for (const auto& [reader, c] : other.counts) {
    ReaderCounts& rc = into.counts[reader];
    rc.reader = reader;
    rc.files += c.files;
    rc.scenes += c.scenes;
    rc.objects += c.objects;
    rc.support_relations += c.support_relations;
    rc.skipped += c.skipped;
  }
  into.issues.insert(into.issues.end(), other.issues.begin(), other.issues.end());
  into.failed_inputs.insert(into.failed_inputs.end(), other.failed_inputs.begin(),
                            other.failed_inputs.end());
  for (const auto& [label, n] : other.unmapped_labels) into.unmapped_labels[label] += n;
  for (size_t i = 0; i < into.input_scenes.size(); ++i) {
    if (other.input_scenes[i] < 0) continue;
    into.input_scenes[i] = std::max<int64_t>(into.input_scenes[i], 0) + other.input_scenes[i];
  }
  for (const kb::CategoryInfo& c : other.added_categories) {
    bool known = false;
    for (const kb::CategoryInfo& d : into.added_categories) known = known || d.name == c.name;
    if (!known) into.added_categories.push_back(c);
  }
  into.ssg_metres_per_unit = std::max(into.ssg_metres_per_unit, other.ssg_metres_per_unit);
  into.scenes_read += other.scenes_read;
  into.objects += other.objects;
  return kb::ok();
}

void failEmptyInputs(MiningRun& run, const std::vector<std::string>& inputs) {
  for (size_t i = 0; i < run.input_scenes.size() && i < inputs.size(); ++i) {
    if (run.input_scenes[i] == 0) failInput(run, inputs[i], "no scene could be read from it");
  }
}

}  // namespace kbuild
