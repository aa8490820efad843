// End-to-end tests of `generate eval` (several gold files, the metrics.md JSON keys, the
// baseline gate) and `generate check` (a nightstand pushed into a bed is named with its depth),
// run as a user would on the default KB built from Debian's catalogs.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "kb/default_paths.h"
#include "kb/kb_fixture.h"

namespace {

namespace fs = std::filesystem;

std::string kbPath() {
  const char* env = std::getenv("SCENESEER_EDIT_KB");
  return env && *env ? env : kb::defaultKbPath();
}

#define REQUIRE_DEFAULT_KB()                                                             \
  do {                                                                                   \
    if (!fs::exists(kbPath())) GTEST_SKIP() << "SKIPPED: no KB at " << kbPath() << " (run scripts/test.sh)"; \
  } while (0)

std::string tool() { return std::string(SCENESEER_BIN_DIR) + "/generate"; }

void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

TEST(EvalTool, PrintsATablePerFileAndTheMetricsKeysInJson) {
  REQUIRE_DEFAULT_KB();
  kbtest::TempDir dir;
  write(dir.path() / "a.jsonl",
        R"({"id": "a1", "text": "There is a desk with a lamp.", "objects": [{"name": "desk", "category": "desk"}, {"name": "lamp", "category": "lamp"}], "relations": [{"rel": "on", "a": "lamp", "b": "desk"}]})"
        "\n");
  write(dir.path() / "b.jsonl",
        R"({"id": "b1", "text": "blorp wug zib.", "objects": [{"name": "bed", "category": "bed"}]})"
        "\n");
  const std::string files = (dir.path() / "a.jsonl").string() + " " + (dir.path() / "b.jsonl").string();
  kbtest::ToolRun text = kbtest::runTool(tool() + " eval " + files + " --kb " + kbPath());
  ASSERT_EQ(text.status, 0) << text.output;
  EXPECT_NE(text.output.find("a.jsonl"), std::string::npos);
  EXPECT_NE(text.output.find("total"), std::string::npos);
  EXPECT_NE(text.output.find("noscene"), std::string::npos);

  kbtest::ToolRun json = kbtest::runTool(tool() + " eval " + files + " --kb " + kbPath() + " --json 2>/dev/null");
  ASSERT_EQ(json.status, 0) << json.output;
  const nlohmann::json report = nlohmann::json::parse(json.output);
  const nlohmann::json& full = report["conditions"]["full"];
  const std::vector<std::string> keys = {
      "cases", "object_recall", "count_accuracy", "attribute_accuracy", "relation_satisfaction", "absent_accuracy",
      "command_rate", "no_scene_rate", "placed_rate", "collision_rate", "box_overlap_rate", "unsupported_rate",
      "out_of_room_rate", "overhang_rate", "wall_misuse_rate", "odd_support_rate", "size_outlier_rate",
      "stand_in_rate", "navigability", "accessibility_rate", "ms_per_scene", "functional"};
  EXPECT_EQ(full.size(), keys.size());
  EXPECT_TRUE(full["functional"].contains("bed_head_to_wall"));
  EXPECT_TRUE(full["functional"].contains("door_clear"));
  EXPECT_NE(text.output.find("bed_head_to_wall"), std::string::npos);
  for (const std::string& k : keys) EXPECT_TRUE(full.contains(k)) << k;
  EXPECT_EQ(report["files"].size(), 2u);
  EXPECT_DOUBLE_EQ(full["no_scene_rate"].get<double>(), 0.5);  // the nonsense text gives no scene
}

TEST(EvalTool, BaselineGateFailsOnlyWhenAFigureDrops) {
  REQUIRE_DEFAULT_KB();
  kbtest::TempDir dir;
  const fs::path gold = dir.path() / "g.jsonl", base = dir.path() / "base.json";
  write(gold, R"({"id": "g1", "text": "There is a table with a bowl.", "objects": [{"name": "table", "category": "table"}, {"name": "bowl", "category": "bowl"}], "relations": [{"rel": "on", "a": "bowl", "b": "table"}]})"
              "\n");
  const std::string run = tool() + " eval " + gold.string() + " --kb " + kbPath();
  ASSERT_EQ(kbtest::runTool(run + " --write-baseline " + base.string()).status, 0);
  EXPECT_EQ(kbtest::runTool(run + " --baseline " + base.string()).status, 0);
  // A baseline that claims a perfect no-scene and collision record of -1 cannot be met.
  nlohmann::json b = nlohmann::json::parse(std::ifstream(base));
  b["files"]["g.jsonl"]["full"]["collision_rate"] = -1.0;
  std::ofstream(base) << b.dump();
  kbtest::ToolRun worse = kbtest::runTool(run + " --baseline " + base.string());
  EXPECT_EQ(worse.status, 5) << worse.output;
  EXPECT_NE(worse.output.find("collision_rate"), std::string::npos) << worse.output;
}

TEST(CheckTool, NamesTheNightstandPushedIntoTheBedWithItsDepth) {
  REQUIRE_DEFAULT_KB();
  kbtest::TempDir dir;
  const fs::path out = dir.path() / "s";
  kbtest::ToolRun made = kbtest::runTool(tool() + " \"There is a bed and a nightstand.\" --no-preview -q --kb " +
                                         kbPath() + " -o " + out.string());
  ASSERT_EQ(made.status, 0) << made.output;
  nlohmann::json scene = nlohmann::json::parse(std::ifstream(out / "scene.json"));
  nlohmann::json *bed = nullptr, *stand = nullptr;
  for (nlohmann::json& o : scene["objects"]) {
    if (o["category"] == "bed") bed = &o;
    if (o["category"] == "nightstand") stand = &o;
  }
  ASSERT_TRUE(bed && stand) << scene.dump();
  // Put the nightstand's centre on the bed's centre line, on the floor: deep inside it.
  (*stand)["position_m"] = (*bed)["position_m"];
  (*stand)["support"] = {{"parent", "floor"}};
  std::ofstream(out / "scene.json") << scene.dump(2);
  kbtest::ToolRun check = kbtest::runTool(tool() + " check " + (out / "scene.json").string() + " --kb " + kbPath());
  EXPECT_EQ(check.status, 4) << check.output;
  const std::string id = (*stand)["id"].get<std::string>(), bed_id = (*bed)["id"].get<std::string>();
  const bool named = check.output.find(id + " penetrates " + bed_id) != std::string::npos ||
                     check.output.find(bed_id + " penetrates " + id) != std::string::npos;
  EXPECT_TRUE(named) << check.output;
  EXPECT_NE(check.output.find(" m"), std::string::npos);
}

TEST(CheckTool, RefusesAFileThatIsNotAScene) {
  kbtest::TempDir dir;
  write(dir.path() / "x.json", "{not json");
  kbtest::ToolRun check = kbtest::runTool(tool() + " check " + (dir.path() / "x.json").string() + " --kb " + kbPath());
  EXPECT_EQ(check.status, 1) << check.output;
  EXPECT_NE(check.output.find("x.json"), std::string::npos) << check.output;
}

}  // namespace

namespace {

TEST(GenerateTool, ElevenDesksAndChairsFacingAWhiteboardFinish) {
  REQUIRE_DEFAULT_KB();
  kbtest::TempDir dir;
  // This text once hung the layout in a support-chain walk; `timeout` turns a hang into 124.
  kbtest::ToolRun run = kbtest::runTool("timeout 300 " + tool() +
                                        " \"A classroom with eleven desks and eleven chairs facing a whiteboard.\" "
                                        "--no-preview -q --kb " + kbPath() + " -o " + (dir.path() / "c").string());
  EXPECT_EQ(run.status, 0) << run.output;
}

}  // namespace
