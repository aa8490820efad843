// The command-line conventions of `generate`, run as a user runs it on the fixture KB:
// --version, `--json` on `generate TEXT` (what was written and the objects), '-' as standard
// input (the text, `parse -`, `edit --script -`) and as standard output (`-o -`: the scene
// JSON), and '-' refused with a message where a file is meant.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "generate/scene_json.h"
#include "kb/default_paths.h"
#include "model_fixture.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kText = "There is a cup on a dining table.";

// One fixture KB for every test here.
const gentest::ModelKb& fixture() {
  static const gentest::ModelKb kb;
  return kb;
}
std::string generate() { return std::string(SCENESEER_BIN_DIR) + "/generate"; }
std::string kbFlag() { return " --kb " + fixture().kb->path(); }
// The command's stdout only (runTool adds stderr to the output).
kbtest::ToolRun stdoutOf(const std::string& command) {
  return kbtest::runTool("(" + command + " 2>/dev/null)");
}

// The categories of a scene's objects, from --json's or the scene's "objects".
std::vector<std::string> categories(const json& objects) {
  std::vector<std::string> out;
  for (const json& o : objects) out.push_back(o["category"]);
  return out;
}
bool has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

TEST(GenerateCli, VersionNamesTheProjectVersionAndTheDataFolder) {
  kbtest::ToolRun r = kbtest::runTool(generate() + " --version");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.rfind("generate (SceneSeer) " + kb::projectVersion() + "\n", 0), 0u)
      << r.output;
  EXPECT_NE(r.output.find("data: " + kb::dataDir() + "\n"), std::string::npos) << r.output;
}

TEST(GenerateCli, JsonListsTheObjectsAndTheFilesWritten) {
  const fs::path out = fixture().dir.path() / "json-out";
  kbtest::ToolRun r = stdoutOf(generate() + " '" + kText + "' --json --no-preview" + kbFlag() +
                               " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  json j = json::parse(r.output);
  ASSERT_EQ(j["scenes"].size(), 1u) << r.output;
  const json& scene = j["scenes"][0];
  EXPECT_EQ(scene["sample"], 1);
  EXPECT_EQ(scene["seed"], 1);
  std::vector<std::string> cats = categories(scene["objects"]);
  EXPECT_TRUE(has(cats, "cup") && has(cats, "dining table")) << scene["objects"].dump();
  for (const json& o : scene["objects"]) {
    if (o["category"] == "cup") {
      EXPECT_NE(o["support_parent"], "floor") << o.dump();
    }
  }
  std::vector<std::string> written = scene["written"];
  EXPECT_TRUE(has(written, (out / "scene.json").string())) << scene["written"].dump();
  for (const std::string& path : written) EXPECT_TRUE(fs::exists(path)) << path;
}

TEST(GenerateCli, JsonOfAFailureIsAnErrorObject) {
  kbtest::ToolRun no_kb = stdoutOf(generate() + " '" + kText + "' --json --kb /nonexistent/x.kb");
  EXPECT_EQ(no_kb.status, 1) << no_kb.output;
  EXPECT_NE(json::parse(no_kb.output)["error"].get<std::string>().find("/nonexistent/x.kb"),
            std::string::npos)
      << no_kb.output;
  kbtest::ToolRun nonsense = stdoutOf(generate() + " 'xyzzy plugh frobnicate' --json" + kbFlag());
  EXPECT_EQ(nonsense.status, 3) << nonsense.output;
  EXPECT_NE(json::parse(nonsense.output)["error"].get<std::string>().find("xyzzy"),
            std::string::npos)
      << nonsense.output;
}

TEST(GenerateCli, DashReadsTheTextFromStandardInput) {
  const fs::path out = fixture().dir.path() / "stdin-out";
  kbtest::ToolRun r = kbtest::runTool("echo '" + kText + "' | " + generate() +
                                      " - -q --no-preview" + kbFlag() + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.output;
  auto scene = generate::readSceneFile((out / "scene.json").string());
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(scene->provenance.text, kText);
  kbtest::ToolRun parsed =
      kbtest::runTool("echo 'a red chair' | " + generate() + " parse - --summary" + kbFlag());
  EXPECT_EQ(parsed.status, 0) << parsed.output;
  EXPECT_NE(parsed.output.find("chair"), std::string::npos) << parsed.output;
  kbtest::ToolRun empty = kbtest::runTool(generate() + " - " + kbFlag() + " < /dev/null");
  EXPECT_EQ(empty.status, 2) << empty.output;
  EXPECT_NE(empty.output.find("standard input is empty"), std::string::npos) << empty.output;
}

TEST(GenerateCli, DashOutWritesTheSceneJsonToStandardOutputAndNoFolder) {
  const fs::path cwd = fixture().dir.path() / "dash-cwd";
  fs::create_directories(cwd);
  kbtest::ToolRun r = stdoutOf("cd " + cwd.string() + " && " + generate() + " '" + kText + "'" +
                               kbFlag() + " -o -");
  ASSERT_EQ(r.status, 0) << r.output;
  auto scene = generate::sceneFromJson(r.output, "<stdout>");
  ASSERT_TRUE(scene.ok()) << scene.error().message << "\n" << r.output;
  std::vector<std::string> cats;
  for (const auto& o : scene->objects) cats.push_back(o.category);
  EXPECT_TRUE(has(cats, "cup")) << r.output;
  EXPECT_TRUE(fs::is_empty(cwd)) << "-o - made a file or folder";
  for (const char* flags : {" --samples 2", " --json"}) {
    kbtest::ToolRun refused =
        kbtest::runTool(generate() + " '" + kText + "'" + kbFlag() + " -o -" + flags);
    EXPECT_EQ(refused.status, 2) << flags << ": " << refused.output;
    EXPECT_NE(refused.output.find("-o - writes one scene's JSON to standard output"),
              std::string::npos)
        << refused.output;
  }
}

TEST(GenerateCli, ScriptDashReadsTheCommandsFromStandardInput) {
  const fs::path out = fixture().dir.path() / "script-out";
  ASSERT_EQ(kbtest::runTool(generate() + " '" + kText + "' -q --no-preview" + kbFlag() + " -o " +
                            out.string())
                .status,
            0);
  const std::string scene = (out / "scene.json").string();
  kbtest::ToolRun r = stdoutOf("printf 'remove the cup\\n' | " + generate() + " edit " + scene +
                               kbFlag() + " --script - --json");
  ASSERT_EQ(r.status, 0) << r.output;
  json step = json::parse(r.output.substr(0, r.output.find('\n')));
  EXPECT_FALSE(step["removed"].empty()) << r.output;
  auto edited = generate::readSceneFile(scene);
  ASSERT_TRUE(edited.ok()) << edited.error().message;
  for (const auto& o : edited->objects) EXPECT_NE(o.category, "cup");
}

TEST(GenerateCli, DashIsRefusedWhereAFileIsMeant) {
  for (const std::string& args :
       {std::string("'" + kText + "' --kb -"), std::string("check -"), std::string("edit -"),
        std::string("eval -"), std::string("serve --scenes -")}) {
    kbtest::ToolRun r = kbtest::runTool(generate() + " " + args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.output;
    EXPECT_NE(r.output.find("'-' (standard input or output) does not work here"), std::string::npos)
        << args << ": " << r.output;
  }
}

}  // namespace
