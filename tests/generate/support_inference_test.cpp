// Where inferred supports come from, on the real KB (real_kb.h): a door or window is in a wall
// even when the KB has seen none in that scene type, an object beside a window stands on the
// floor while a picture beside it hangs, an object beside another shares its support only when
// it is small enough for it (a cup by the plate on the table, not a sofa on the tv stand), and
// no object of the text disappears without a word.
#include <gtest/gtest.h>

#include <map>

#include "generate/generator.h"
#include "generate/real_kb.h"

namespace {

using kbtest::realKb;

generate::Scene generateFrom(const std::string& text) {
  auto parsed = realKb().parser->parse(text);
  EXPECT_TRUE(parsed.ok()) << text;
  if (!parsed) return {};
  auto scene = generate::generateScene(*parsed, text, *realKb().kb, generate::GenerateOptions{});
  EXPECT_TRUE(scene.ok()) << text;
  return scene.ok() ? std::move(scene).value() : generate::Scene{};
}

std::map<std::string, std::string> supportByCategory(const generate::Scene& scene) {
  std::map<std::string, std::string> out;
  for (const auto& o : scene.objects) {
    const bool on_structure = o.support_parent == "floor" || o.support_parent == "wall" ||
                              o.support_parent == "ceiling";
    out[o.category] = on_structure ? o.support_parent : "object";
  }
  return out;
}

TEST(SupportInference, ADeskByTheWindowStandsOnTheFloorAndTheWindowIsInTheWall) {
  REQUIRE_REAL_KB();
  auto scene = generateFrom(
      "An office with a desk by the window, a bookcase to the left of the desk and a plant to the "
      "right of it.");
  auto support = supportByCategory(scene);
  EXPECT_EQ(support["desk"], "floor");
  EXPECT_EQ(support["window"], "wall");
  EXPECT_EQ(support["bookcase"], "floor");
  // The four named objects and the room's door (room_elements.h); nothing else is added.
  EXPECT_EQ(scene.objects.size(), 5u);
  EXPECT_EQ(support["door"], "floor");
}

TEST(SupportInference, AWindowIsInTheWallAndADoorStandsOnTheFloorAgainstItWhateverTheSceneType) {
  REQUIRE_REAL_KB();
  for (const char* text : {"A desk and a window.", "An office with a window.", "A kitchen with a door."}) {
    auto scene = generateFrom(text);
    for (const auto& o : scene.objects) {
      if (o.category == "window") EXPECT_EQ(o.support_parent, "wall") << text;
      if (o.category == "door") {
        EXPECT_EQ(o.support_parent, "floor") << text;
        EXPECT_NEAR(o.position_m.z, 0, 1e-6) << text;
      }
    }
  }
}

TEST(SupportInference, APictureBesideTheWindowHangsOnTheWallToo) {
  REQUIRE_REAL_KB();
  auto support = supportByCategory(generateFrom("A picture next to the window."));
  EXPECT_EQ(support["window"], "wall");
  EXPECT_EQ(support["painting"], "wall");
}

TEST(SupportInference, ASofaInFrontOfTheTvStandsOnTheFloorNotOnTheTvStand) {
  REQUIRE_REAL_KB();
  const std::string text = "a sofa in front of the tv";
  auto parsed = realKb().parser->parse(text);
  ASSERT_TRUE(parsed.ok());
  for (long long seed : {1, 2, 3}) {
    generate::GenerateOptions options;
    options.seed = seed;
    auto scene = generate::generateScene(*parsed, text, *realKb().kb, options);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    EXPECT_EQ(supportByCategory(*scene)["sofa"], "floor") << "seed " << seed;
  }
}

TEST(SupportInference, ACupNextToThePlateOnTheTableIsOnTheTableToo) {
  REQUIRE_REAL_KB();
  auto scene = generateFrom("A cup next to the plate on the table.");
  for (const auto& o : scene.objects) {
    if (o.category == "cup") {
      EXPECT_EQ(o.support_parent.rfind("table", 0), 0u) << o.support_parent;
    }
  }
}

TEST(SupportInference, EveryObjectOfTheTextIsInTheSceneOrNamedInAWarning) {
  REQUIRE_REAL_KB();
  for (const char* text :
       {"A desk by the window and a bookcase to the left of the desk.",
        "A desk next to a window and a bookcase.", "A lamp next to the painting and a sofa under it.",
        "A chair beside the door, a rug in front of the chair and a plant next to the rug."}) {
    auto parsed = realKb().parser->parse(text);
    ASSERT_TRUE(parsed.ok()) << text;
    auto scene = generateFrom(text);
    for (const auto& spec : parsed->scene.objects) {
      int present = 0;
      for (const auto& o : scene.objects) present += o.category == spec.category ? 1 : 0;
      bool named = false;
      for (const auto& w : scene.warnings) {
        named = named || (w.find("the " + spec.category) != std::string::npos &&
                          w.find("left it out") != std::string::npos);
      }
      EXPECT_TRUE(present >= std::max(1, spec.count.n) || named) << text << ": " << spec.category;
    }
  }
}

}  // namespace
