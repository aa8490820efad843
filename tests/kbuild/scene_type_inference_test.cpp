// Tests of scene type inference on hand-made label lists in the spellings of the three
// corpora (SSG categories, Sweet Home 3D catalog names, ProcTHOR object types).
#include "kbuild/scene_type_inference.h"

#include <gtest/gtest.h>

namespace kbuild {
namespace {

TEST(LabelWords, SplitsCamelCaseSpacesAndUnderscores) {
  EXPECT_EQ(labelWords("DiningTable"), (std::vector<std::string>{"dining", "table"}));
  EXPECT_EQ(labelWords("TVStand"), (std::vector<std::string>{"tv", "stand"}));
  EXPECT_EQ(labelWords("Desk lamp"), (std::vector<std::string>{"desk", "lamp"}));
  EXPECT_EQ(labelWords("floor_lamp"), (std::vector<std::string>{"floor", "lamp"}));
  EXPECT_EQ(labelWords("Fridge & Freezer"), (std::vector<std::string>{"fridge", "freezer"}));
  EXPECT_TRUE(labelWords("").empty());
}

TEST(SceneTypeInference, CallsARoomWithABedABedroom) {
  EXPECT_EQ(inferSceneType({"bed", "nightstand", "lamp"}), "bedroom");
  EXPECT_EQ(inferSceneType({"Double bed", "Bedside table"}), "bedroom");
  EXPECT_EQ(inferSceneType({"Bed", "Dresser", "Television"}), "bedroom");  // bed outweighs the tv
}

TEST(SceneTypeInference, CallsARoomWithAToiletOrBathtubABathroom) {
  EXPECT_EQ(inferSceneType({"Toilet", "Sink"}), "bathroom");
  EXPECT_EQ(inferSceneType({"bathtub", "towel"}), "bathroom");
  EXPECT_EQ(inferSceneType({"Washbasin", "Mirror"}), "bathroom");
}

TEST(SceneTypeInference, CallsARoomWithAStoveOrFridgeAKitchen) {
  EXPECT_EQ(inferSceneType({"StoveBurner", "CounterTop", "Fridge"}), "kitchen");
  EXPECT_EQ(inferSceneType({"refrigerator", "bowl"}), "kitchen");
  EXPECT_EQ(inferSceneType({"Cooker", "Kitchen cabinet"}), "kitchen");
}

TEST(SceneTypeInference, NeedsADeskWithAComputerOrOfficeFurnitureForAnOffice) {
  EXPECT_EQ(inferSceneType({"desk", "monitor", "keyboard"}), "office");
  EXPECT_EQ(inferSceneType({"Desk", "Laptop"}), "office");
  EXPECT_EQ(inferSceneType({"desk", "office chair"}), "office");
  EXPECT_EQ(inferSceneType({"desk", "stapler"}), "unknown");
  EXPECT_EQ(inferSceneType({"Desk lamp", "monitor"}), "unknown");  // a lamp, not a desk
  EXPECT_EQ(inferSceneType({"desk", "pianokeyboard"}), "unknown");
}

TEST(SceneTypeInference, CallsADiningTableWithChairsADiningRoom) {
  EXPECT_EQ(inferSceneType({"DiningTable", "Chair", "Chair", "Chair"}), "dining room");
  EXPECT_EQ(inferSceneType({"dining round table", "dining chair", "dining chair"}), "dining room");
  EXPECT_EQ(inferSceneType({"table", "dining chair", "dining chair"}), "dining room");
  EXPECT_EQ(inferSceneType({"DiningTable", "Chair"}), "unknown");  // one chair is not enough
}

TEST(SceneTypeInference, CallsARoomWithASofaOrTvALivingRoom) {
  EXPECT_EQ(inferSceneType({"Sofa", "CoffeeTable"}), "living room");
  EXPECT_EQ(inferSceneType({"tv", "tvstand", "speaker"}), "living room");
  EXPECT_EQ(inferSceneType({"couch", "coffee table", "rug"}), "living room");
  EXPECT_EQ(inferSceneType({"Sofa bed"}), "living room");  // a sofa first
}

TEST(SceneTypeInference, LetsTheStrongestEvidenceWin) {
  // Sofa, tv and coffee table (3) outweigh a dining table with chairs (2).
  EXPECT_EQ(inferSceneType({"Sofa", "Television", "CoffeeTable", "DiningTable", "Chair", "Chair"}),
            "living room");
  // A dining table with chairs outweighs one armchair.
  EXPECT_EQ(inferSceneType({"DiningTable", "Chair", "Chair", "ArmChair"}), "dining room");
  // Ties go to the earlier type: bathroom before bedroom.
  EXPECT_EQ(inferSceneType({"bed", "toilet"}), "bathroom");
}

TEST(SceneTypeInference, SaysUnknownWithoutEvidence) {
  EXPECT_EQ(inferSceneType({}), "unknown");
  EXPECT_EQ(inferSceneType({"book", "toyfigure", "bookcase"}), "unknown");
  EXPECT_EQ(inferSceneType({"bunsen burner", "flask"}), "unknown");
}

}  // namespace
}  // namespace kbuild
