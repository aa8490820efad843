// The command-line conventions of kbuild and kb, run as a user runs them: --version, --json
// summaries of `kbuild models` and `kbuild build` (which parse and carry the counts and the
// problems), '-' refused where a file is meant, and the progress meter of `kbuild build`,
// drawn only when stderr is a terminal.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <nlohmann/json.hpp>

#include "kb/default_paths.h"
#include "kb/kb_fixture.h"
#include "kb/taxonomy_file.h"
#include "kbuild/corpus_build.h"
#include "kbuild/kb_writer.h"
#include "kbuild/sh3f_fixture.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

std::string bin(const std::string& tool) { return std::string(SCENESEER_BIN_DIR) + "/" + tool; }
kbtest::ToolRun run(const std::string& command) { return kbtest::runTool(command); }
// The command's stdout only (runTool adds stderr to the output).
kbtest::ToolRun stdoutOf(const std::string& command) {
  return kbtest::runTool("(" + command + " 2>/dev/null)");
}

// A KB holding one lamp model and the project taxonomy, written by the library, and a corpus
// folder of two scenes from data/scenes plus one file that is not JSON.
class KbuildCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new kbtest::TempDir;
    auto taxonomy = kb::loadTaxonomyFile(std::string(SCENESEER_DATA_DIR) + "/taxonomy.tsv");
    ASSERT_TRUE(taxonomy.ok()) << taxonomy.error().message;
    kb::ModelRecord lamp;
    lamp.id = "proc:test-lamp";
    lamp.name = "Lamp";
    lamp.category = "lamp";
    lamp.size_m = {0.3, 0.3, 0.5};
    lamp.mesh_path = "models/lamp.glb";
    kbuild::KbContents contents;
    contents.taxonomy = &taxonomy.value();
    contents.models = {lamp};
    base_kb_ = new std::string((dir_->path() / "base.kb").string());
    ASSERT_TRUE(kbuild::writeKb(*base_kb_, contents).ok());
    corpus_ = new std::string((dir_->path() / "corpus").string());
    fs::create_directories(*corpus_);
    for (const char* name : {"bedroom-01.json", "office-01.json"})
      fs::copy_file(fs::path(SCENESEER_DATA_DIR) / "scenes" / name, fs::path(*corpus_) / name);
    std::ofstream(fs::path(*corpus_) / "broken.json") << "{ not json";
  }
  static void TearDownTestSuite() {
    delete base_kb_;
    delete corpus_;
    delete dir_;
  }
  // A fresh copy of the base KB for one test.
  std::string kbCopy(const std::string& name) {
    const fs::path copy = dir_->path() / name;
    fs::copy_file(*base_kb_, copy, fs::copy_options::overwrite_existing);
    return copy.string();
  }
  static kbtest::TempDir* dir_;
  static std::string* base_kb_;
  static std::string* corpus_;
};
kbtest::TempDir* KbuildCli::dir_ = nullptr;
std::string* KbuildCli::base_kb_ = nullptr;
std::string* KbuildCli::corpus_ = nullptr;

TEST_F(KbuildCli, EveryToolPrintsTheProjectVersion) {
  for (const char* tool : {"kbuild", "kb"}) {
    kbtest::ToolRun r = run(bin(tool) + " --version");
    EXPECT_EQ(r.status, 0) << r.output;
    EXPECT_EQ(r.output.rfind(std::string(tool) + " (SceneSeer) " + kb::projectVersion() + "\n", 0),
              0u)
        << r.output;
    EXPECT_NE(r.output.find("default KB: "), std::string::npos) << r.output;
  }
}

TEST_F(KbuildCli, BuildJsonGivesTheCountsReadersAndProblems) {
  const std::string kb = kbCopy("build.kb");
  kbtest::ToolRun r =
      stdoutOf(bin("kbuild") + " build " + *corpus_ + " --kb " + kb + " --allow-shrink --json");
  ASSERT_EQ(r.status, 0) << r.output;
  json j = json::parse(r.output);
  EXPECT_EQ(j["kb"], kb);
  EXPECT_EQ(j["scenes"], 2) << r.output;
  EXPECT_GT(j["objects"].get<int>(), 2);
  ASSERT_EQ(j["readers"].size(), 1u) << r.output;
  EXPECT_EQ(j["readers"][0]["reader"], "scene-json");
  EXPECT_EQ(j["readers"][0]["scenes"], 2);
  bool broken_named = false;
  for (const json& p : j["problems"])
    broken_named =
        broken_named || p["file"].get<std::string>().find("broken.json") != std::string::npos;
  EXPECT_TRUE(broken_named) << j["problems"].dump();
}

TEST_F(KbuildCli, BuildJsonOfAFailedBuildIsAnErrorNamingTheInput) {
  const std::string kb = kbCopy("failed.kb");
  kbtest::ToolRun r = stdoutOf(bin("kbuild") + " build /nonexistent/corpus --kb " + kb + " --json");
  EXPECT_EQ(r.status, 1) << r.output;
  json j = json::parse(r.output);
  EXPECT_NE(j["error"].get<std::string>().find("/nonexistent/corpus"), std::string::npos)
      << r.output;
}

TEST_F(KbuildCli, MergeJsonGivesTheCountsOfEveryShard) {
  const std::string kb = kbCopy("merge.kb");
  std::string parts;
  for (int k = 1; k <= 2; ++k) {
    const std::string part = (dir_->path() / ("p" + std::to_string(k) + ".part")).string();
    kbtest::ToolRun shard = run(bin("kbuild") + " build " + *corpus_ + " --kb " + kb + " --shard " +
                                std::to_string(k) + "/2 --partial " + part);
    ASSERT_EQ(shard.status, 0) << shard.output;
    parts += " " + part;
  }
  kbtest::ToolRun shard_json = run(bin("kbuild") + " build " + *corpus_ + " --kb " + kb +
                                   " --shard 1/2 --partial x.part --json");
  EXPECT_EQ(shard_json.status, 2) << shard_json.output;
  EXPECT_NE(shard_json.output.find("--json does not go with --shard"), std::string::npos)
      << shard_json.output;
  kbtest::ToolRun r =
      stdoutOf(bin("kbuild") + " merge" + parts + " --kb " + kb + " --allow-shrink --json");
  ASSERT_EQ(r.status, 0) << r.output;
  json j = json::parse(r.output);
  EXPECT_EQ(j["scenes"], 2) << r.output;
  EXPECT_EQ(j["readers"][0]["files"], 3) << r.output;
}

TEST_F(KbuildCli, ModelsJsonGivesTheCountsAndTheSkippedModel) {
  const std::string catalog = (dir_->path() / "c.sh3f").string();
  std::string p =
      kbtest::propertiesEntry(1, "T#table", "Table", "Living room", "/t/model.obj", 100, 100, 75);
  p +=
      kbtest::propertiesEntry(2, "T#gone", "Table", "Living room", "/gone/model.obj", 100, 100, 75);
  kbtest::writeZip(catalog, {{"PluginFurnitureCatalog.properties", p},
                             {"t/model.obj", kbtest::tableObj()},
                             {"t/model.mtl", "newmtl oak\nKd 0.5 0.3 0.1\n"}});
  const std::string kb = (dir_->path() / "models.kb").string();
  kbtest::ToolRun r = stdoutOf(bin("kbuild") + " models " + catalog + " --kb " + kb +
                               " --no-procedural --quiet --json");
  ASSERT_EQ(r.status, 0) << r.output;
  json j = json::parse(r.output);
  EXPECT_EQ(j["imported"], 1) << r.output;
  EXPECT_EQ(j["skipped"], 1) << r.output;
  ASSERT_EQ(j["inputs"].size(), 1u);
  EXPECT_EQ(j["inputs"][0]["entries"], 2);
  bool gone = false;
  for (const json& issue : j["problems"]) {
    gone = gone ||
           (issue["entry"].get<std::string>().rfind("T#gone", 0) == 0 && issue["skipped"] == true);
  }
  EXPECT_TRUE(gone) << j["problems"].dump();
}

TEST_F(KbuildCli, DashIsRefusedWhereAFileIsMeant) {
  for (const std::string& args :
       {std::string("kbuild models -"), std::string("kbuild build --kb -"),
        std::string("kbuild dump -"), std::string("kbuild merge - --kb x.kb"),
        std::string("kb --kb - categories")}) {
    kbtest::ToolRun r = run(std::string(SCENESEER_BIN_DIR) + "/" + args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find("'-' (standard input or output) does not work here"), std::string::npos)
        << args << ": " << r.output;
  }
  EXPECT_FALSE(fs::exists("-"));
}

TEST_F(KbuildCli, BuildDrawsProgressOnATerminalOnly) {
  const std::string kb = kbCopy("progress.kb");
  const std::string build =
      bin("kbuild") + " build " + *corpus_ + " --kb " + kb + " --allow-shrink";
  // script(1) gives the command a pseudo-terminal for stdout and stderr.
  kbtest::ToolRun tty = run("script -qec '" + build + "' /dev/null");
  ASSERT_EQ(tty.status, 0) << tty.output;
  EXPECT_NE(tty.output.find("mining corpus files [3/3]"), std::string::npos) << tty.output;
  kbtest::ToolRun piped = run(build);
  ASSERT_EQ(piped.status, 0) << piped.output;
  EXPECT_EQ(piped.output.find("mining corpus files"), std::string::npos) << piped.output;
  kbtest::ToolRun quiet = run("script -qec '" + build + " --quiet' /dev/null");
  EXPECT_EQ(quiet.output.find("mining corpus files"), std::string::npos) << quiet.output;
}

TEST_F(KbuildCli, BuildReportsProgressOncePerCorpusFile) {
  kbuild::CorpusBuildOptions options;
  options.kb_path = kbCopy("callback.kb");
  options.inputs = {*corpus_};
  options.allow_shrink = true;
  options.data_dir = SCENESEER_DATA_DIR;
  std::mutex mutex;
  std::vector<std::pair<size_t, size_t>> calls;
  options.on_progress = [&](size_t done, size_t total) {
    std::lock_guard<std::mutex> lock(mutex);
    calls.push_back({done, total});
  };
  auto built = kbuild::buildPriors(options);
  ASSERT_TRUE(built.ok()) << built.error().message;
  ASSERT_EQ(calls.size(), 3u);
  std::sort(calls.begin(), calls.end());
  for (size_t i = 0; i < calls.size(); ++i) EXPECT_EQ(calls[i], std::make_pair(i + 1, size_t{3}));
}

}  // namespace
