// Scene generation end to end on the fixture KB (box models, no priors): what the text says
// holds in the written scene, nothing collides or floats, impossible requests are reported,
// and bad text writes no files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>

#include "generate/generator.h"
#include "generate/lexicon.h"
#include "generate/metrics.h"
#include "generate/relations.h"
#include "generate/scene_geometry.h"
#include "generate/scene_json.h"
#include "generate/text_parser.h"
#include "model_fixture.h"

namespace {

namespace fs = std::filesystem;

class Generation : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fixture_.kb);
    auto lexicon = generate::makeStandardLexicon(fixture_.kb->taxonomy(), generate::defaultLexiconPaths());
    ASSERT_TRUE(lexicon.ok()) << lexicon.error().message;
    lexicon_ = std::move(lexicon).value();
    parser_ = std::make_unique<generate::TextParser>(*lexicon_);
  }
  generate::Scene make(const std::string& text, long long seed = 1) {
    auto parsed = parser_->parse(text);
    EXPECT_TRUE(parsed.ok()) << (parsed.ok() ? "" : parsed.error().message);
    generate::GenerateOptions options;
    options.seed = seed;
    auto scene = generate::generateScene(*parsed, text, *fixture_.kb, options);
    EXPECT_TRUE(scene.ok()) << (scene.ok() ? "" : scene.error().message);
    return scene.ok() ? std::move(scene).value() : generate::Scene{};
  }
  generate::Plausibility physics(const generate::Scene& scene) {
    auto g = generate::sceneGeometry(scene, fixture_.kb.get());
    EXPECT_TRUE(g.ok());
    return generate::plausibility(*g);
  }
  std::vector<std::string> ids(const generate::Scene& s, const std::string& category) {
    std::vector<std::string> out;
    for (const auto& o : s.objects) {
      if (o.category == category) out.push_back(o.id);
    }
    return out;
  }
  bool holds(const generate::Scene& s, const std::string& rel, const std::vector<std::string>& a,
             const std::vector<std::string>& b) {
    auto g = generate::sceneGeometry(s, fixture_.kb.get());
    if (!g.ok()) return false;
    auto indices = [&](const std::vector<std::string>& names) {
      std::vector<int> out;
      for (const auto& n : names) out.push_back(g->indexOf(n));
      return out;
    };
    return generate::relationHolds(*g, rel, indices(a), indices(b)).value_or(false);
  }
  gentest::ModelKb fixture_;
  std::unique_ptr<generate::Lexicon> lexicon_;
  std::unique_ptr<generate::TextParser> parser_;
};

TEST_F(Generation, CupOnTheTableRestsOnItsTop) {
  generate::Scene s = make("There is a cup on a dining table.");
  ASSERT_EQ(ids(s, "cup").size(), 1u);
  ASSERT_EQ(ids(s, "dining table").size(), 1u);
  EXPECT_TRUE(holds(s, "on", ids(s, "cup"), ids(s, "dining table")));
  const generate::SceneObject* cup = s.find(ids(s, "cup")[0]);
  EXPECT_NEAR(cup->position_m.z, 0.75, 0.01);
  EXPECT_EQ(cup->support_parent, ids(s, "dining table")[0]);
  auto p = physics(s);
  EXPECT_EQ(p.collision.met, 0);
  EXPECT_EQ(p.unsupported.met, 0);
  EXPECT_EQ(p.out_of_room.met, 0);
}

TEST_F(Generation, FourChairsGoAroundTheTableAndShareAModel) {
  generate::Scene s = make("There are four chairs around a dining table.");
  auto chairs = ids(s, "chair");
  ASSERT_EQ(chairs.size(), 4u);
  EXPECT_TRUE(holds(s, "around", chairs, ids(s, "dining table")));
  for (const auto& id : chairs) EXPECT_EQ(s.find(id)->model_id, s.find(chairs[0])->model_id);
  EXPECT_EQ(physics(s).collision.met, 0);
}

TEST_F(Generation, SameSeedGivesTheSameSceneAndAnotherSeedAnotherLayout) {
  const std::string text = "There are two chairs next to a dining table.";
  std::string a = generate::sceneToJson(make(text, 7)), b = generate::sceneToJson(make(text, 7));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, generate::sceneToJson(make(text, 8)));
}

TEST_F(Generation, ColourWordChoosesAModelOfThatColour) {
  generate::Scene s = make("There is a red lamp on a dining table.");
  auto lamps = ids(s, "lamp");
  ASSERT_EQ(lamps.size(), 1u);
  EXPECT_EQ(s.find(lamps[0])->model_id, gentest::kLamp);
}

TEST_F(Generation, CategoryWithoutModelsGetsAStandInAndAWarning) {
  generate::Scene s = make("There is a sofa.");
  auto sofas = ids(s, "sofa");
  ASSERT_EQ(sofas.size(), 1u);
  EXPECT_TRUE(s.find(sofas[0])->model_id.empty());
  bool warned = false;
  for (const auto& w : s.warnings) warned = warned || w.find("sofa") != std::string::npos;
  EXPECT_TRUE(warned);
}

TEST_F(Generation, TooManyObjectsForASurfaceAreListedAndNothingOverlaps) {
  generate::Scene s = make("There are twenty plates on a dining table.");
  const size_t placed = ids(s, "plate").size();
  EXPECT_LT(placed, 20u);
  EXPECT_GT(placed, 0u);
  int not_placed = 0;
  for (const auto& w : s.warnings) not_placed += w.find("could not place the plate") != std::string::npos ? 1 : 0;
  EXPECT_EQ(static_cast<size_t>(not_placed), 20u - placed);
  auto p = physics(s);
  EXPECT_EQ(p.collision.met, 0) << (p.findings.empty() ? "" : p.findings[0]);
  EXPECT_EQ(p.overhang.met, 0);
}

TEST_F(Generation, PartlyUsableTextGivesASceneWithWarnings) {
  auto parsed = parser_->parse("There is a dining table with a flurble.");
  ASSERT_TRUE(parsed.ok());
  auto scene = generate::generateScene(*parsed, "There is a dining table with a flurble.", *fixture_.kb, {});
  ASSERT_TRUE(scene.ok()) << scene.error().message;
  EXPECT_EQ(ids(*scene, "dining table").size(), 1u);
  bool named = false;
  for (const auto& w : scene->warnings) named = named || w.find("flurble") != std::string::npos;
  EXPECT_TRUE(named);
}

TEST_F(Generation, OutputsAreTheThreeFilesAndTheJsonReadsBack) {
  generate::Scene s = make("There is a cup on a dining table.");
  const fs::path dir = fixture_.dir.path() / "out";
  auto written = generate::writeSceneOutputs(s, *fixture_.kb, dir.string(), {});
  ASSERT_TRUE(written.ok()) << written.error().message;
  EXPECT_TRUE(fs::exists(dir / "scene.json"));
  EXPECT_TRUE(fs::exists(dir / "scene.glb"));
  EXPECT_TRUE(fs::exists(dir / "preview.png"));
  auto back = generate::readSceneFile((dir / "scene.json").string());
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->objects.size(), s.objects.size());
  EXPECT_EQ(back->provenance.text, "There is a cup on a dining table.");
}

using kbtest::ToolRun;
ToolRun run(const std::string& command) { return kbtest::runTool(command); }

TEST_F(Generation, ToolWritesNoFilesForUnusableText) {
  const std::string bin = std::string(SCENESEER_BIN_DIR) + "/generate";
  const fs::path out = fixture_.dir.path() / "nothing";
  ToolRun r = run(bin + " 'xyzzy plugh frobnicate' --kb " + fixture_.kb->path() + " -o " + out.string());
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_FALSE(fs::exists(out)) << r.output;
  EXPECT_NE(r.output.find("xyzzy"), std::string::npos) << r.output;
}

TEST_F(Generation, ToolSceneIsReadBackByTheKbBuilderAsACorpusScene) {
  const std::string bin = std::string(SCENESEER_BIN_DIR);
  const fs::path out = fixture_.dir.path() / "mine";
  ToolRun made = run(bin + "/generate 'There is a cup on a dining table.' --no-preview -q --kb " +
                     fixture_.kb->path() + " -o " + out.string());
  ASSERT_EQ(made.status, 0) << made.output;
  const fs::path copy = fixture_.dir.path() / "copy.kb";
  fs::copy_file(fixture_.kb->path(), copy);
  ToolRun mined = run(bin + "/kbuild build " + out.string() + " --kb " + copy.string());
  EXPECT_EQ(mined.status, 0) << mined.output;
  EXPECT_NE(mined.output.find("scene-json"), std::string::npos) << mined.output;
  EXPECT_NE(mined.output.find("1 scenes"), std::string::npos) << mined.output;
}

}  // namespace
