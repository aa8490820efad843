// The right model for the word (issue 17), end to end on the KB built from the three real
// corpora (build/kb/real.kb: the default KB with priors from ../shared/corpora): each
// example of the issue is a test. Skipped without the Debian catalogs or that KB.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "generate/editor.h"
#include "generate/generator.h"
#include "generate/lexicon.h"
#include "generate/scene_glb.h"
#include "generate/scene_json.h"
#include "generate/text_parser.h"
#include "kb/default_paths.h"
#include "kb/kb_fixture.h"
#include "generate/real_kb.h"
#include "kb/knowledge_base.h"
#include "kb/priors.h"

namespace {

namespace fs = std::filesystem;
using generate::Scene;
using generate::SceneObject;

// build/kb/real.kb, which scripts/test.sh builds from the default KB and the three corpora
// (or $SCENESEER_REAL_KB).
std::string realKbPath() {
  const char* env = std::getenv("SCENESEER_REAL_KB");
  if (env && *env) return env;
  return (fs::path(kb::defaultKbPath()).parent_path() / "real.kb").string();
}

kbtest::RealKb& real() {
  static kbtest::RealKb* shared = [] {
    const std::string path = realKbPath();
    if (!fs::exists("/usr/share/sweethome3d/furniture") || !fs::exists(path)) {
      auto* r = new kbtest::RealKb;
      r->why_not = "needs the Debian catalogs and " + path +
                   " (scripts/test.sh builds it from ../shared/corpora)";
      return r;
    }
    return kbtest::openRealKb(path);
  }();
  return *shared;
}

#define REQUIRE_REAL_CORPORA()                                            \
  do {                                                                    \
    if (!real().kb) GTEST_SKIP() << "SKIPPED: " << real().why_not;        \
  } while (0)

Scene generated(const std::string& text, long long seed = 1) {
  auto parsed = real().parser->parse(text);
  EXPECT_TRUE(parsed.ok()) << text;
  if (!parsed.ok()) return Scene{};
  generate::GenerateOptions options;
  options.seed = seed;
  auto scene = generate::generateScene(*parsed, text, *real().kb, options);
  EXPECT_TRUE(scene.ok()) << (scene ? "" : scene.error().message);
  return scene ? *scene : Scene{};
}

bool isA(const std::string& category, const std::string& ancestor) {
  return real().kb->taxonomy().isA(category, ancestor);
}

kb::ModelRecord modelOf(const SceneObject& o) {
  auto m = real().kb->model(o.model_id);
  EXPECT_TRUE(m.ok() && m->has_value()) << o.id << " has no model (" << o.model_id << ")";
  return m.ok() && m->has_value() ? **m : kb::ModelRecord{};
}

// The objects (by the category of their model or label) of a category or below.
std::vector<const SceneObject*> objectsOf(const Scene& s, const std::string& category) {
  std::vector<const SceneObject*> out;
  for (const SceneObject& o : s.objects) {
    if (isA(o.category, category)) out.push_back(&o);
  }
  return out;
}

std::string describe(const Scene& s) {
  std::ostringstream out;
  for (const SceneObject& o : s.objects) {
    out << "  " << o.id << " [" << o.category << "] model " << o.model_id << " on " << o.support_parent << " z "
        << o.position_m.z << " size " << o.size_m.x << " x " << o.size_m.y << " x " << o.size_m.z << "\n";
  }
  return out.str();
}

// Seeds tried for each example: the choice is a draw, so one lucky seed proves little.
const long long kSeeds[] = {1, 2, 3, 4, 5};

TEST(ModelChoice, ALampOnTheNightstandIsATableLamp) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : kSeeds) {
    Scene s = generated("There is a lamp on the nightstand.", seed);
    auto lamps = objectsOf(s, "lamp");
    ASSERT_EQ(lamps.size(), 1u) << describe(s);
    const kb::ModelRecord m = modelOf(*lamps[0]);
    EXPECT_TRUE(isA(m.category, "table lamp") || isA(m.category, "desk lamp")) << m.name << " " << m.category << "\n" << describe(s);
    EXPECT_LT(m.size_m.z, 0.9) << m.name;
    EXPECT_FALSE(isA(m.category, "ceiling lamp")) << m.name;
  }
}

TEST(ModelChoice, ALampNextToTheSofaIsAFloorLampOnTheFloor) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : kSeeds) {
    Scene s = generated("There is a lamp next to the sofa.", seed);
    auto lamps = objectsOf(s, "lamp");
    ASSERT_EQ(lamps.size(), 1u) << describe(s);
    EXPECT_EQ(lamps[0]->support_parent, "floor") << describe(s);
    EXPECT_TRUE(isA(modelOf(*lamps[0]).category, "floor lamp")) << modelOf(*lamps[0]).name << "\n" << describe(s);
  }
}

TEST(ModelChoice, LampsOnASideboardAreTableLampsNotFloorLamps) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : {1, 2, 3}) {
    Scene s = generated("There are two lamps on the sideboard.", seed);
    auto lamps = objectsOf(s, "lamp");
    ASSERT_EQ(lamps.size(), 2u) << describe(s);
    for (const SceneObject* lamp : lamps) {
      const kb::ModelRecord m = modelOf(*lamp);
      EXPECT_FALSE(isA(m.category, "floor lamp")) << m.name << "\n" << describe(s);
      EXPECT_LT(m.size_m.z, 0.9) << m.name << "\n" << describe(s);
    }
  }
}

TEST(ModelChoice, ChairsOfADiningRoomStandOnTheFloorNotOnAnAddedRug) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : {1, 2, 3}) {
    Scene s = generated("There is a dining room with a table and six chairs.", seed);
    ASSERT_FALSE(objectsOf(s, "chair").empty()) << describe(s);
    for (const SceneObject* chair : objectsOf(s, "chair")) {
      EXPECT_EQ(chair->support_parent, "floor") << describe(s);
    }
    EXPECT_TRUE(objectsOf(s, "rug").empty() && objectsOf(s, "mat").empty()) << "no rug was asked for\n" << describe(s);
  }
}

TEST(ModelChoice, CeilingLampsHangOnlyFromTheCeiling) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : kSeeds) {
    for (const char* text : {"There is a desk with a lamp.", "A bedroom with a bed and a lamp.", "A living room with a sofa and a lamp."}) {
      Scene s = generated(text, seed);
      for (const SceneObject* o : objectsOf(s, "lamp")) {
        if (o->model_id.empty()) continue;
        if (isA(modelOf(*o).category, "ceiling lamp")) EXPECT_EQ(o->support_parent, "ceiling") << text << "\n" << describe(s);
        if (o->support_parent == "ceiling") EXPECT_TRUE(isA(modelOf(*o).category, "ceiling lamp")) << text << "\n" << describe(s);
      }
    }
  }
}

TEST(ModelChoice, TheTvStandOfTheHeadlinePromptIsATvStandNotAWallUnit) {
  REQUIRE_REAL_CORPORA();
  auto priors = real().kb->priors();
  ASSERT_TRUE(priors.ok());
  for (long long seed : kSeeds) {
    Scene s = generated("There is a living room with a red couch and a TV.", seed);
    for (const SceneObject& o : s.objects) {
      if (o.model_id.empty()) continue;
      const kb::ModelRecord m = modelOf(o);
      EXPECT_FALSE(isA(m.category, "wall unit")) << m.name << "\n" << describe(s);
      if (isA(o.category, "tv stand")) {
        EXPECT_TRUE(isA(m.category, "tv stand")) << m.name;
        EXPECT_LT(std::max({o.size_m.x, o.size_m.y, o.size_m.z}), 2.0) << m.name;
      }
    }
    Scene stand = generated("There is a tv stand.", seed);
    auto stands = objectsOf(stand, "tv stand");
    ASSERT_EQ(stands.size(), 1u) << describe(stand);
    EXPECT_LT(stands[0]->size_m.z, 1.0) << modelOf(*stands[0]).name;
  }
}

TEST(ModelChoice, ACabinetIsACabinetOfCabinetSize) {
  REQUIRE_REAL_CORPORA();
  auto priors = real().kb->priors();
  ASSERT_TRUE(priors.ok());
  auto size = (*priors)->size("cabinet");
  ASSERT_TRUE(size.has_value());
  for (long long seed : kSeeds) {
    Scene s = generated("There is a cabinet.", seed);
    auto cabinets = objectsOf(s, "cabinet");
    ASSERT_EQ(cabinets.size(), 1u) << describe(s);
    const kb::ModelRecord m = modelOf(*cabinets[0]);
    EXPECT_FALSE(isA(m.category, "wall unit") || isA(m.category, "safe")) << m.name;
    const double largest = std::max({m.size_m.x, m.size_m.y, m.size_m.z});
    EXPECT_GE(largest, 0.5 * size->p10) << m.name;
    EXPECT_LE(largest, 2 * size->p90) << m.name;
  }
}

TEST(ModelChoice, AComputerOrPcUnderTheDeskIsATowerOnTheFloor) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : kSeeds) {
    for (const char* text : {"Under the desk there is a computer.", "There is a desk. Under the desk there is a PC."}) {
      Scene s = generated(text, seed);
      auto computers = objectsOf(s, "computer");
      ASSERT_EQ(computers.size(), 1u) << text << "\n" << describe(s);
      EXPECT_EQ(computers[0]->support_parent, "floor") << text;
      const kb::ModelRecord m = modelOf(*computers[0]);
      EXPECT_TRUE(isA(m.category, "computer tower")) << text << ": " << m.name << " " << m.category;
    }
  }
}

TEST(ModelChoice, AComputerIsNeverALaptopOrTabletOnTheFloor) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : kSeeds) {
    for (const char* text : {"There is a computer.", "There is a PC.", "An office with a desk and a computer."}) {
      Scene s = generated(text, seed);
      for (const SceneObject* o : objectsOf(s, "computer")) {
        if (o->model_id.empty() || o->support_parent != "floor") continue;
        const kb::ModelRecord m = modelOf(*o);
        EXPECT_FALSE(isA(m.category, "laptop") || isA(m.category, "tablet")) << text << ": " << m.name;
      }
    }
  }
}

TEST(ModelChoice, KitchenAppliancesAreTheirOwnKindAtTheirOwnSize) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : kSeeds) {
    Scene s = generated("A kitchen with a dishwasher, an oven and a stove.", seed);
    for (const auto& [category, min_height] : std::vector<std::pair<std::string, double>>{
             {"dishwasher", 0.7}, {"oven", 0.5}, {"stove", 0.5}}) {
      auto found = objectsOf(s, category);
      ASSERT_EQ(found.size(), 1u) << category << "\n" << describe(s);
      const kb::ModelRecord m = modelOf(*found[0]);
      EXPECT_TRUE(isA(m.category, category)) << category << ": " << m.name << " " << m.category;
      EXPECT_FALSE(isA(m.category, "cooktop") || isA(m.category, "toaster oven")) << m.name;
      EXPECT_GE(found[0]->size_m.z, min_height) << category << ": " << m.name;
      EXPECT_EQ(found[0]->support_parent, "floor") << category;
    }
  }
}

TEST(ModelChoice, AKitchenSinkInAKitchenAndAWashbasinInABathroom) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : kSeeds) {
    Scene kitchen = generated("A kitchen with a sink.", seed);
    auto sinks = objectsOf(kitchen, "sink");
    ASSERT_EQ(sinks.size(), 1u) << describe(kitchen);
    EXPECT_TRUE(isA(modelOf(*sinks[0]).category, "kitchen sink")) << modelOf(*sinks[0]).name;
    Scene bathroom = generated("A bathroom with a sink.", seed);
    auto basins = objectsOf(bathroom, "sink");
    ASSERT_EQ(basins.size(), 1u) << describe(bathroom);
    EXPECT_TRUE(isA(modelOf(*basins[0]).category, "washbasin")) << modelOf(*basins[0]).name;
    const kb::ModelRecord m = modelOf(*basins[0]);
    EXPECT_LT(m.elevation_m, 0.3) << m.name << ": a wall-hung basin would stand on the floor";
  }
}

TEST(ModelChoice, AnAreaRugIsNoBathMat) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : kSeeds) {
    Scene s = generated("A living room with an area rug.", seed);
    auto rugs = objectsOf(s, "rug");
    ASSERT_EQ(rugs.size(), 1u) << describe(s);
    const kb::ModelRecord m = modelOf(*rugs[0]);
    EXPECT_TRUE(isA(m.category, "area rug")) << m.name << " " << m.category;
    EXPECT_FALSE(isA(m.category, "mat")) << m.name;
  }
}

TEST(ModelChoice, AMouseRestsOnTheDeskOrAMousePadNeverOnAnotherPeripheral) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : kSeeds) {
    Scene s = generated("There is a desk with a monitor, a keyboard and a mouse.", seed);
    auto mice = objectsOf(s, "computer mouse");
    ASSERT_EQ(mice.size(), 1u) << describe(s);
    const SceneObject* parent = s.find(mice[0]->support_parent);
    ASSERT_NE(parent, nullptr) << describe(s);
    EXPECT_TRUE(isA(parent->category, "desk") || isA(parent->category, "mouse pad")) << describe(s);
    for (const SceneObject& o : s.objects) {
      EXPECT_NE(o.category, "computer peripheral") << "an inner taxonomy node was inserted\n" << describe(s);
    }
  }
}

TEST(ModelChoice, FireplacesDoorsAndRadiatorsStandOnTheFloor) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : kSeeds) {
    Scene s = generated("A living room with a fireplace, a door and a radiator.", seed);
    for (const char* category : {"fireplace", "door", "radiator"}) {
      for (const SceneObject* o : objectsOf(s, category)) {
        EXPECT_NEAR(o->position_m.z, 0.0, 0.01) << category << " floats\n" << describe(s);
      }
    }
  }
}

TEST(ModelChoice, OnlyCategoriesTheKbSeesOnWallsHangOnWalls) {
  REQUIRE_REAL_CORPORA();
  auto priors = real().kb->priors();
  ASSERT_TRUE(priors.ok());
  for (long long seed : kSeeds) {
    for (const char* text : {"A living room with a sofa, a lamp, a rug, a coffee table and a fireplace.",
                             "A bedroom with a bed, a nightstand, a lamp and a clock.",
                             "An office with a desk, a chair, a bookcase and a plant."}) {
      Scene s = generated(text, seed);
      for (const SceneObject& o : s.objects) {
        if (o.support_parent != "wall") continue;
        double back = 0;
        for (const auto& item : (*priors)->attachmentSides(o.category).items) {
          if (item.name == "back") back = item.probability;
        }
        EXPECT_GE(back, 0.2) << text << ": " << o.id << " hangs on a wall\n" << describe(s);
      }
    }
  }
}

TEST(ModelChoice, AGreenSofaAndABlueRugShowTheirColours) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : kSeeds) {
    Scene s = generated("A living room with a green sofa and a blue rug.", seed);
    for (const auto& [category, colour] : std::vector<std::pair<std::string, std::string>>{{"sofa", "green"}, {"rug", "blue"}}) {
      auto found = objectsOf(s, category);
      ASSERT_EQ(found.size(), 1u) << describe(s);
      const SceneObject& o = *found[0];
      const kb::ModelRecord m = modelOf(o);
      const bool analysed = std::find(m.colours.begin(), m.colours.end(), colour) != m.colours.end();
      EXPECT_TRUE(analysed || o.tint_colour == colour) << category << ": " << m.name << " is neither " << colour << " nor tinted";
      const bool claimed = std::find(o.attributes.begin(), o.attributes.end(), colour) != o.attributes.end();
      EXPECT_TRUE(claimed) << category;
    }
  }
}

TEST(ModelChoice, TheSceneNeverClaimsAColourItsModelDoesNotShow) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : kSeeds) {
    Scene s = generated("A purple bed, a pink desk, a red lamp and an orange chair.", seed);
    for (const SceneObject& o : s.objects) {
      if (o.model_id.empty()) continue;
      const kb::ModelRecord m = modelOf(o);
      for (const std::string& a : o.attributes) {
        for (const char* colour : {"purple", "pink", "red", "orange"}) {
          if (a != colour) continue;
          const bool shown = std::find(m.colours.begin(), m.colours.end(), a) != m.colours.end() || o.tint_colour == a;
          EXPECT_TRUE(shown) << o.id << " claims " << a << " but " << m.name << " is not";
        }
      }
    }
  }
}

TEST(ModelChoice, AnOrangeDeskIsFoundByItsTextureColours) {
  REQUIRE_REAL_CORPORA();
  auto desks = real().kb->modelsOfCategory("desk");
  ASSERT_TRUE(desks.ok());
  bool orange = false;
  for (const kb::ModelRecord& m : *desks) orange = orange || std::find(m.colours.begin(), m.colours.end(), "orange") != m.colours.end();
  ASSERT_TRUE(orange) << "no desk model is analysed as orange";
  Scene s = generated("There is an orange desk.");
  auto found = objectsOf(s, "desk");
  ASSERT_EQ(found.size(), 1u);
  const kb::ModelRecord m = modelOf(*found[0]);
  EXPECT_NE(std::find(m.colours.begin(), m.colours.end(), "orange"), m.colours.end()) << m.name;
  EXPECT_TRUE(found[0]->tint_colour.empty());
}

TEST(ModelChoice, ALongDiningTableGrowsInLengthNotHeight) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : kSeeds) {
    Scene s = generated("There is a long dining table.", seed);
    auto tables = objectsOf(s, "dining table");
    ASSERT_EQ(tables.size(), 1u) << describe(s);
    const kb::ModelRecord m = modelOf(*tables[0]);
    EXPECT_NEAR(tables[0]->size_m.z, m.size_m.z, 1e-6) << "the height of a table serves a use";
    EXPECT_GE(std::max(tables[0]->size_m.x, tables[0]->size_m.y), std::max(m.size_m.x, m.size_m.y) - 1e-9);
    EXPECT_LT(tables[0]->size_m.z, 0.9);
  }
}

TEST(ModelChoice, ATallBookcaseGrowsInHeight) {
  REQUIRE_REAL_CORPORA();
  Scene s = generated("There is a tall bookcase.");
  auto found = objectsOf(s, "bookcase");
  ASSERT_EQ(found.size(), 1u);
  const kb::ModelRecord m = modelOf(*found[0]);
  EXPECT_NEAR(found[0]->size_m.x, m.size_m.x, 1e-6);
  EXPECT_GE(found[0]->size_m.z, m.size_m.z - 1e-9);
}

TEST(ModelChoice, EditorSmallerAndTwiceAsBigKeepTheFunctionalHeight) {
  REQUIRE_REAL_CORPORA();
  Scene start = generated("A bedroom with a bed. There is a dining table with four chairs around it.");
  auto beds = objectsOf(start, "bed");
  auto tables = objectsOf(start, "dining table");
  ASSERT_EQ(beds.size(), 1u);
  ASSERT_EQ(tables.size(), 1u);
  const std::string bed = beds[0]->id, table = tables[0]->id;
  generate::EditorOptions options;
  generate::Editor editor(*real().kb, *real().parser, start, options);
  auto smaller = editor.apply("make the bed smaller");
  ASSERT_TRUE(smaller.ok()) << smaller.error().message;
  EXPECT_NEAR(editor.scene().find(bed)->size_m.z, start.find(bed)->size_m.z, 1e-6);
  EXPECT_LT(editor.scene().find(bed)->size_m.x, start.find(bed)->size_m.x);
  auto bigger = editor.apply("make the table twice as big");
  ASSERT_TRUE(bigger.ok()) << bigger.error().message;
  if (const SceneObject* t = editor.scene().find(table)) {
    EXPECT_NEAR(t->size_m.z, start.find(table)->size_m.z, 1e-6);
    EXPECT_LT(t->size_m.z, 0.9);
  }
  auto taller = editor.apply("make the bed taller");
  ASSERT_TRUE(taller.ok()) << taller.error().message;
  EXPECT_GT(editor.scene().find(bed)->size_m.z, start.find(bed)->size_m.z + 0.01);
}

TEST(ModelChoice, FourDiningChairsMatch) {
  REQUIRE_REAL_CORPORA();
  for (long long seed : kSeeds) {
    Scene s = generated("There is a dining table with four chairs around it.", seed);
    auto chairs = objectsOf(s, "chair");
    ASSERT_EQ(chairs.size(), 4u) << describe(s);
    for (const SceneObject* c : chairs) EXPECT_EQ(c->model_id, chairs[0]->model_id) << describe(s);
    Scene two = generated("There are two chairs. There is a chair next to the door.", seed);
    std::set<std::string> models;
    for (const SceneObject* c : objectsOf(two, "chair")) models.insert(c->model_id);
    EXPECT_EQ(models.size(), 1u) << "chairs of one scene share a model\n" << describe(two);
  }
}

TEST(ModelChoice, CreditsGoIntoTheJsonTheGlbAndCreditsTxt) {
  REQUIRE_REAL_CORPORA();
  Scene s = generated("There is a desk with a lamp and a chair.");
  kbtest::TempDir dir;
  generate::OutputOptions out;
  out.png = false;
  auto written = generate::writeSceneOutputs(s, *real().kb, dir.path().string(), out);
  ASSERT_TRUE(written.ok()) << written.error().message;
  std::ifstream json_file(dir.path() / "scene.json");
  auto json = nlohmann::json::parse(json_file);
  for (const auto& o : json["objects"]) {
    if (!o.contains("model_id")) continue;
    ASSERT_TRUE(o.contains("credit")) << o.dump();
    EXPECT_FALSE(o["credit"]["license"].get<std::string>().empty()) << o.dump();
    EXPECT_FALSE(o["credit"]["creator"].get<std::string>().empty()) << o.dump();
  }
  std::ifstream glb_file(dir.path() / "scene.glb", std::ios::binary);
  std::string glb((std::istreambuf_iterator<char>(glb_file)), std::istreambuf_iterator<char>());
  ASSERT_GT(glb.size(), 20u);
  const uint32_t json_length = static_cast<unsigned char>(glb[12]) | static_cast<unsigned char>(glb[13]) << 8 |
                               static_cast<unsigned char>(glb[14]) << 16 | static_cast<unsigned char>(glb[15]) << 24;
  auto gltf = nlohmann::json::parse(glb.substr(20, json_length));
  EXPECT_NE(gltf["asset"]["copyright"].get<std::string>().find("Models: "), std::string::npos) << gltf["asset"].dump();
  bool node_credit = false;
  for (const auto& node : gltf["nodes"]) node_credit = node_credit || (node.contains("extras") && node["extras"].contains("license"));
  EXPECT_TRUE(node_credit);
  std::ifstream credits(dir.path() / "CREDITS.txt");
  ASSERT_TRUE(credits.good());
  std::string text((std::istreambuf_iterator<char>(credits)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("licence:"), std::string::npos) << text;
}

TEST(ModelChoice, ATintedObjectIsTintedInTheGlbAndReadsBack) {
  REQUIRE_REAL_CORPORA();
  Scene s = generated("There is a purple refrigerator.");
  auto found = objectsOf(s, "refrigerator");
  ASSERT_EQ(found.size(), 1u);
  ASSERT_EQ(found[0]->tint_colour, "purple") << "no refrigerator model is purple: it must be tinted";
  kbtest::TempDir dir;
  const std::string path = (dir.path() / "t.json").string();
  ASSERT_TRUE(generate::writeSceneFile(s, path).ok());
  auto back = generate::readSceneFile(path);
  ASSERT_TRUE(back.ok()) << back.error().message;
  const SceneObject* o = back->find(found[0]->id);
  ASSERT_NE(o, nullptr);
  EXPECT_EQ(o->tint_colour, "purple");
  EXPECT_NEAR(o->tint_rgb[0], found[0]->tint_rgb[0], 1e-3);
  auto glb = generate::sceneGlbBytes(s, real().kb.get());
  ASSERT_TRUE(glb.ok());
  EXPECT_NE(glb->find("\"tint\":\"purple\""), std::string::npos);
}

}  // namespace
