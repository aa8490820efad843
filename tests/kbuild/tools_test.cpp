// End-to-end tests of the real tools (kbuild, kb) as a user runs them.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "kb/kb_fixture.h"
#include "kbuild/sh3f_fixture.h"

namespace {

namespace fs = std::filesystem;

using kbtest::ToolRun;
ToolRun run(const std::string& command) { return kbtest::runTool(command); }

std::string bin(const std::string& tool) { return std::string(SCENESEER_BIN_DIR) + "/" + tool; }

TEST(Tools, HelpNamesTheDefaultKb) {
  ToolRun kb = run(bin("kb") + " --help");
  EXPECT_EQ(kb.status, 0);
  EXPECT_NE(kb.output.find("Default KB:"), std::string::npos) << kb.output;
  ToolRun kbuild = run(bin("kbuild") + " models --help");
  EXPECT_EQ(kbuild.status, 0);
  EXPECT_NE(kbuild.output.find("--strict"), std::string::npos) << kbuild.output;
}

TEST(Tools, KbWithoutAKbFileSaysHowToMakeOne) {
  ToolRun r = run(bin("kb") + " --kb /nonexistent/x.kb categories");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("kbuild models"), std::string::npos) << r.output;
}

TEST(Tools, StrictImportExitsThreeWhenAModelIsSkipped) {
  kbtest::TempDir dir;
  const std::string catalog = (dir.path() / "c.sh3f").string();
  std::string p = kbtest::propertiesEntry(1, "T#table", "Table", "Living room", "/t/model.obj", 100, 100, 75);
  p += kbtest::propertiesEntry(2, "T#gone", "Table", "Living room", "/gone/model.obj", 100, 100, 75);
  kbtest::writeZip(catalog, {{"PluginFurnitureCatalog.properties", p},
                             {"t/model.obj", kbtest::tableObj()},
                             {"t/model.mtl", "newmtl oak\nKd 0.5 0.3 0.1\n"}});
  const std::string kb = (dir.path() / "s.kb").string();
  ToolRun lenient = run(bin("kbuild") + " models " + catalog + " --kb " + kb + " --no-procedural --quiet");
  EXPECT_EQ(lenient.status, 0) << lenient.output;
  EXPECT_NE(lenient.output.find("T#gone"), std::string::npos) << lenient.output;
  ToolRun strict = run(bin("kbuild") + " models " + catalog + " --kb " + kb + " --no-procedural --strict --quiet");
  EXPECT_EQ(strict.status, 3) << strict.output;
  ToolRun missing = run(bin("kb") + " --kb " + kb + " model no-such-id");
  EXPECT_EQ(missing.status, 4) << missing.output;
}

TEST(Tools, ImportOfARealCatalogAnswersModelQueries) {
  const std::string catalog = "/usr/share/sweethome3d/furniture/KatorLegaz.sh3f";
  if (!fs::exists(catalog)) GTEST_SKIP() << "SKIPPED: " << catalog << " absent (install sweethome3d-furniture)";
  kbtest::TempDir dir;
  const std::string kb = (dir.path() / "real.kb").string();
  ToolRun import = run(bin("kbuild") + " models " + catalog + " --kb " + kb + " --quiet");
  ASSERT_EQ(import.status, 0) << import.output;

  ToolRun search = run(bin("kb") + " --kb " + kb + " models table --json");
  ASSERT_EQ(search.status, 0) << search.output;
  auto hits = nlohmann::json::parse(search.output, nullptr, false);
  ASSERT_TRUE(hits.is_array() && !hits.empty()) << search.output;
  auto lineage = hits[0]["lineage"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(lineage.begin(), lineage.end(), "table"), lineage.end()) << search.output.substr(0, 400);
  EXPECT_FALSE(hits[0]["surfaces"].empty()) << "a table has a top";

  ToolRun model = run(bin("kb") + " --kb " + kb + " model '" + hits[0]["id"].get<std::string>() + "'");
  EXPECT_EQ(model.status, 0);
  EXPECT_NE(model.output.find("surfaces"), std::string::npos) << model.output;
  EXPECT_EQ(hits[0]["id"].get<std::string>().find(' '), std::string::npos) << "ids must be shell-friendly";

  ToolRun categories = run(bin("kb") + " --kb " + kb + " categories");
  EXPECT_EQ(categories.status, 0);
  EXPECT_NE(categories.output.find("furniture"), std::string::npos);
}

}  // namespace
