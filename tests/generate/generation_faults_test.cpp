// Faults of generation from text: counts past the limits, a corrupted KB, a KB whose model
// store is gone. Each ends with a clear message (an error, or a warning where the scene is
// still right) instead of a hang or a silent scene of boxes. Uses the real KB (real_kb.h).
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "generate/count_limits.h"
#include "generate/generator.h"
#include "generate/layout.h"
#include "generate/real_kb.h"
#include "kb/kb_fixture.h"
#include "kb/sqlite_db.h"

namespace {

namespace fs = std::filesystem;
using kbtest::realKb;

kb::Result<generate::Scene> generateFrom(const std::string& text) {
  auto parsed = realKb().parser->parse(text);
  if (!parsed) return parsed.error();
  return generate::generateScene(*parsed, text, *realKb().kb, generate::GenerateOptions{});
}

std::string tool() { return std::string(SCENESEER_BIN_DIR) + "/generate"; }

TEST(GenerationFaults, CountsPastTheLimitsOrBelowOneAreRefusedAtOnceNamingTheWords) {
  REQUIRE_REAL_KB();
  const std::pair<const char*, const char*> cases[] = {
      {"There are 1000000 chairs.", "1000000 chairs"},
      {"There are -3 chairs.", "-3 chairs"},
      {"There are 0 chairs.", "0 chairs"},
      {"There are 99999999999 chairs.", "99999999999 chairs"},
      {"There are 101 chairs.", "101 chairs"},
      {"There are 90 chairs and 90 tables and 90 lamps and 90 plants.", "360"}};
  for (const auto& [text, words] : cases) {
    const auto started = std::chrono::steady_clock::now();
    auto scene = generateFrom(text);
    ASSERT_FALSE(scene.ok()) << text;
    EXPECT_NE(scene.error().message.find(words), std::string::npos) << scene.error().message;
    EXPECT_NE(scene.error().message.find(std::to_string(generate::kMaxObjectsPerCategory)),
              std::string::npos)
        << scene.error().message;
    EXPECT_LT(std::chrono::steady_clock::now() - started, std::chrono::seconds(5)) << text;
  }
  auto fine = generateFrom("There are 3 chairs.");
  ASSERT_TRUE(fine.ok()) << fine.error().message;
}

// The sentence whose layout once never finished for some seeds: every seed of 50 ends within
// the layout's budget (in this thread's CPU time) with the desk, the chair and a window.
TEST(GenerationFaults, TheOnceHangingSentenceEndsForFiftySeeds) {
  REQUIRE_REAL_KB();
  const std::string text = "There is a desk next to the window and a chair.";
  auto parsed = realKb().parser->parse(text);
  ASSERT_TRUE(parsed.ok()) << parsed.error().message;
  auto cpu_ms = [] {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
  };
  const generate::LayoutOptions budget;
  for (int seed = 1; seed <= 50; ++seed) {
    generate::GenerateOptions options;
    options.seed = seed;
    const double t0 = cpu_ms();
    auto scene = generate::generateScene(*parsed, text, *realKb().kb, options);
    const double ms = cpu_ms() - t0;
    ASSERT_TRUE(scene.ok()) << "seed " << seed << ": " << scene.error().message;
    EXPECT_LT(ms, 3 * budget.time_budget_ms + 1500) << "seed " << seed;
    int desks = 0, chairs = 0, windows = 0;
    for (const generate::SceneObject& o : scene->objects) {
      desks += realKb().kb->taxonomy().isA(o.category, "desk") ? 1 : 0;
      chairs += realKb().kb->taxonomy().isA(o.category, "chair") ? 1 : 0;
      windows += realKb().kb->taxonomy().isA(o.category, "window") ? 1 : 0;
    }
    EXPECT_EQ(desks, 1) << "seed " << seed;
    EXPECT_EQ(chairs, 1) << "seed " << seed;
    EXPECT_GE(windows, 1) << "seed " << seed;
  }
}

// Overwrites the pages of a table with garbage, through SQLite's dbstat table of pages.
void corruptTable(const std::string& kb_path, const std::string& table) {
  std::vector<int64_t> pages;
  {
    auto db = kb::Database::open(kb_path, kb::Database::Mode::ReadOnly);
    ASSERT_TRUE(db.ok());
    auto st = (*db)->prepare("SELECT pageno FROM dbstat WHERE name = ? ORDER BY pageno");
    ASSERT_TRUE(st.ok()) << st.error().message;
    st->bind(1, table);
    for (auto row = st->step(); row.ok() && row.value(); row = st->step())
      pages.push_back(st->integer(0));
  }
  ASSERT_GT(pages.size(), 2u);
  std::fstream f(kb_path, std::ios::in | std::ios::out | std::ios::binary);
  const std::string garbage(4096, '\xA5');
  f.seekp(static_cast<std::streamoff>((pages[pages.size() / 2] - 1) * 4096));
  f.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
}

TEST(GenerationFaults, ACorruptedKbIsAnErrorNeverASceneOfBoxes) {
  REQUIRE_REAL_KB();
  kbtest::TempDir dir;
  const std::string kb = (dir.path() / "broken.kb").string();
  fs::copy_file(kbtest::realKbPath(), kb);
  corruptTable(kb, "model_surfaces");
  kbtest::ToolRun r = kbtest::runTool(tool() + " 'There is a desk with a lamp.' --no-preview -o " +
                                      (dir.path() / "out").string() + " --kb " + kb);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("corrupted"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.path() / "out" / "scene.json"));
}

TEST(GenerationFaults, AMissingModelStoreIsWarnedAboutForEveryBox) {
  REQUIRE_REAL_KB();
  kbtest::TempDir dir;
  const std::string kb = (dir.path() / "alone.kb").string();  // no models/ folder beside it
  fs::copy_file(kbtest::realKbPath(), kb);
  kbtest::ToolRun r = kbtest::runTool(tool() + " 'There is a desk with a lamp.' --no-preview -o " +
                                      (dir.path() / "out").string() + " --kb " + kb);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("warning: desk-1: drawn as a box"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("model store"), std::string::npos) << r.output;
}

}  // namespace
