// End-to-end tests of the real tools (kbuild, kb) as a user runs them.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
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

// A KB of one catalog model plus the procedural ones, built by the real tool.
std::string smallKb(const kbtest::TempDir& dir) {
  const std::string catalog = (dir.path() / "c.sh3f").string();
  std::string p = kbtest::propertiesEntry(1, "T#table", "Table", "Living room", "/t/model.obj", 100, 100, 75);
  kbtest::writeZip(catalog, {{"PluginFurnitureCatalog.properties", p},
                             {"t/model.obj", kbtest::tableObj()},
                             {"t/model.mtl", "newmtl oak\nKd 0.5 0.3 0.1\n"}});
  const std::string kb = (dir.path() / "s.kb").string();
  ToolRun built = run(bin("kbuild") + " models " + catalog + " --kb " + kb + " --quiet");
  EXPECT_EQ(built.status, 0) << built.output;
  return kb;
}

std::string modelsLine(const std::string& kb) {
  ToolRun stats = run(bin("kb") + " --kb " + kb + " categories --json");
  return std::to_string(stats.status) + ":" + std::to_string(stats.output.size());
}

TEST(Tools, ModelsWithAMissingInputExitsOneEvenWithStrictAndKeepsTheLibrary) {
  kbtest::TempDir dir;
  const std::string kb = smallKb(dir);
  const std::string before = modelsLine(kb);
  for (const char* flags : {"", " --strict"}) {
    ToolRun r = run(bin("kbuild") + " models " + (dir.path() / "nope.sh3f").string() + " --kb " + kb +
                    " --quiet" + flags);
    EXPECT_EQ(r.status, 1) << r.output;
    EXPECT_NE(r.output.find("nope.sh3f"), std::string::npos) << r.output;
    EXPECT_EQ(modelsLine(kb), before) << "the library changed";
  }
  ToolRun allowed = run(bin("kbuild") + " models " + (dir.path() / "nope.sh3f").string() + " --kb " + kb +
                        " --quiet --allow-shrink --strict");
  EXPECT_EQ(allowed.status, 3) << "written, but --strict reports the failed input: " << allowed.output;
}

TEST(Tools, ArgumentsThatAreNotUtf8AreRefusedWithTheirBytePosition) {
  kbtest::TempDir dir;
  const std::string kb = smallKb(dir);
  for (const std::string& query : {std::string(" --json stats $'caf\\xe9'"), std::string(" --json relpos $'caf\\xe9' table")}) {
    ToolRun r = run("bash -c \"" + bin("kb") + " --kb " + kb + query + "\"");
    EXPECT_EQ(r.status, 2) << r.output;
    EXPECT_NE(r.output.find("byte 4 (0xE9)"), std::string::npos) << r.output;
  }
  ToolRun models = run("bash -c \"" + bin("kbuild") + " models $'caf\\xe9.sh3f' --kb " + kb + "\"");
  EXPECT_EQ(models.status, 2) << models.output;
}

TEST(Tools, ACatalogWhoseFileNameIsNotUtf8FailsAsAnInputNamingTheByte) {
  kbtest::TempDir dir;
  const std::string kb = smallKb(dir);
  const fs::path folder = dir.path() / "catalogs";
  fs::create_directories(folder);
  fs::copy_file(dir.path() / "c.sh3f", folder / "good.sh3f");
  fs::copy_file(dir.path() / "c.sh3f", folder / "caf\xe9.sh3f");
  ToolRun r = run(bin("kbuild") + " models " + folder.string() + " --kb " + kb + " --quiet");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("not valid UTF-8"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("rename it"), std::string::npos) << r.output;
}

TEST(Tools, ACorruptedKbIsAnErrorAndKbCheckListsTheProblems) {
  kbtest::TempDir dir;
  const std::string kb = smallKb(dir);
  ToolRun sound = run(bin("kb") + " --kb " + kb + " check");
  EXPECT_EQ(sound.status, 0) << sound.output;
  EXPECT_NE(sound.output.find("ok"), std::string::npos) << sound.output;
  // Overwrite 4 KB in the middle of the file with garbage.
  const auto size = fs::file_size(kb);
  {
    std::fstream f(kb, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size / 2 / 4096 * 4096));
    std::string garbage(4096, '\xA5');
    f.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
  }
  ToolRun check = run(bin("kb") + " --kb " + kb + " check");
  EXPECT_EQ(check.status, 1) << check.output;
  ToolRun models = run(bin("kb") + " --kb " + kb + " models table");
  EXPECT_EQ(models.status, 1) << models.output;
  EXPECT_NE(models.output.find("corrupted"), std::string::npos) << models.output;
}

TEST(Tools, KbModelShowsTrianglesBeforeAndAfterRepairAndOfTheCollisionMesh) {
  kbtest::TempDir dir;
  const std::string catalog = (dir.path() / "c.sh3f").string();
  std::string p =
      kbtest::propertiesEntry(1, "T#pouf", "Pouf", "Living room", "/p/model.obj", 50, 50, 45);
  std::string obj = kbtest::tessellatedCubeObj(30);
  obj += obj.substr(obj.find("\nf ") + 1, obj.find('\n', obj.find("\nf ") + 1) - obj.find("\nf "));
  kbtest::writeZip(catalog, {{"PluginFurnitureCatalog.properties", p},
                             {"p/model.obj", obj},
                             {"p/model.mtl", "newmtl oak\nKd 0.5 0.3 0.1\n"}});
  const std::string kb = (dir.path() / "s.kb").string();
  ToolRun built =
      run(bin("kbuild") + " models " + catalog + " --kb " + kb + " --no-procedural --quiet");
  ASSERT_EQ(built.status, 0) << built.output;
  EXPECT_NE(built.output.find("collision meshes for 1 heavy models: 10800 ->"), std::string::npos)
      << built.output;

  ToolRun shown = run(bin("kb") + " --kb " + kb + " model 'sh3f:T#pouf'");
  ASSERT_EQ(shown.status, 0) << shown.output;
  EXPECT_NE(shown.output.find("10800 triangles (10801 before repair: 1 faces dropped"),
            std::string::npos)
      << shown.output;
  EXPECT_NE(shown.output.find("(decimated)"), std::string::npos) << shown.output;

  ToolRun json = run(bin("kb") + " --kb " + kb + " model 'sh3f:T#pouf' --json");
  ASSERT_EQ(json.status, 0) << json.output;
  auto m = nlohmann::json::parse(json.output, nullptr, false);
  ASSERT_TRUE(m.is_object()) << json.output.substr(0, 400);
  EXPECT_EQ(m["source_triangle_count"], 10801);
  EXPECT_EQ(m["triangle_count"], 10800);
  EXPECT_EQ(m["repair"]["faces_dropped"], 1);
  EXPECT_LE(m["collision_triangle_count"].get<int>(), 2000);
  EXPECT_TRUE(fs::exists(dir.path() / m["collision_mesh_path"].get<std::string>()));
  ToolRun check = run(bin("kb") + " --kb " + kb + " check");
  EXPECT_EQ(check.status, 0) << check.output;
  fs::remove(dir.path() / m["collision_mesh_path"].get<std::string>());
  ToolRun broken = run(bin("kb") + " --kb " + kb + " check");
  EXPECT_EQ(broken.status, 1) << "a missing collision mesh is a problem: " << broken.output;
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

namespace {

TEST(Tools, AShardWithoutAPartialOrOutOfRangeIsABadFlag) {
  ToolRun no_partial = run(bin("kbuild") + " build --kb /nonexistent/x.kb --shard 1/2");
  EXPECT_EQ(no_partial.status, 2) << no_partial.output;
  EXPECT_NE(no_partial.output.find("--partial FILE"), std::string::npos) << no_partial.output;
  ToolRun out_of_range =
      run(bin("kbuild") + " build --kb /nonexistent/x.kb --shard 3/2 --partial p.part");
  EXPECT_EQ(out_of_range.status, 2) << out_of_range.output;
}

TEST(Tools, MergeOfAFileThatIsNoPartialNamesIt) {
  kbtest::TempDir dir;
  const std::string junk = (dir.path() / "junk.part").string();
  std::ofstream(junk) << "not json\n";
  ToolRun r = run(bin("kbuild") + " merge " + junk + " --kb " + (dir.path() / "x.kb").string());
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(junk + ":1: not a kbuild partial"), std::string::npos) << r.output;
}

}  // namespace
