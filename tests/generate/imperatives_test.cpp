// Imperatives are descriptions in `generate TEXT` (generate::foldOperations), alone or mixed
// with declarative sentences, and stay operations for the editor (issue 15).
#include "generate/imperatives.h"

#include <gtest/gtest.h>

#include "generate_fixture.h"

using generate_test::describedSummary;
using generate_test::parser;

TEST(Imperatives, PutDescribesTheSceneWhenGenerating) {
  EXPECT_EQ(describedSummary("Put a red lamp on the nightstand next to the bed."),
            R"j({"objects":["1 lamp {color=red}","1 nightstand","1 bed"],)j"
            R"j("relations":["next_to(nightstand, bed)","on(lamp, nightstand)"]})j");
}

TEST(Imperatives, PlaceInTheCornerDescribesTheScene) {
  EXPECT_EQ(describedSummary("Place a potted plant in the corner next to the sofa."),
            R"j({"objects":["1 plant {region=corner}","1 sofa"],)j"
            R"j("relations":["against_wall(plant)","next_to(plant, sofa)"]})j");
}

TEST(Imperatives, ACommandInsideADescriptionAddsToIt) {
  EXPECT_EQ(
      describedSummary(
          "There is a desk with two monitors and two speakers. Put a mouse on the desk."),
      R"j({"objects":["1 desk","2 monitor","2 speaker","1 computer mouse"],)j"
      R"j("relations":["on(computer mouse, desk)","on(monitor, desk)","on(speaker, desk)"]})j");
}

TEST(Imperatives, EveryWayOfAskingForAnObjectDescribesIt) {
  const std::string lamp_on_desk =
      R"j({"objects":["1 lamp","1 desk"],"relations":["on(lamp, desk)"]})j";
  for (const char* text :
       {"Put a lamp on the desk.", "Place a lamp on the desk.", "Add a lamp on the desk.",
        "Set a lamp on the desk.", "I want a lamp on the desk.", "I'd like a lamp on the desk.",
        "Give me a lamp on the desk.", "There should be a lamp on the desk.",
        "I would like a lamp on the desk.", "please put a lamp on the desk"}) {
    EXPECT_EQ(describedSummary(text), lamp_on_desk) << text;
  }
  EXPECT_EQ(describedSummary("Hang a painting on the wall."),
            R"j({"objects":["1 painting"],"relations":["on_wall(painting)"]})j");
}

TEST(Imperatives, CreatingARoomDescribesItsContents) {
  for (const char* text :
       {"Create a bedroom with a bed and a lamp.", "Make me a bedroom with a bed and a lamp.",
        "Give me a bedroom with a bed and a lamp."}) {
    EXPECT_EQ(describedSummary(text), R"j({"objects":["1 bed","1 lamp"],"scene":"bedroom"})j")
        << text;
  }
}

TEST(Imperatives, CommandsStayOperationsForTheEditor) {
  auto parsed = parser().parse("put a keyboard on the desk");
  ASSERT_TRUE(parsed) << parsed.error().message;
  ASSERT_EQ(parsed->operations.size(), 1u);
  EXPECT_TRUE(parsed->scene.objects.empty());
}

TEST(Imperatives, AMoveRestatesWhereTheObjectIs) {
  EXPECT_EQ(describedSummary("There is a lamp on the table. Move the lamp onto the dresser."),
            R"j({"objects":["1 lamp","1 table","1 dresser"],"relations":["on(lamp, dresser)"]})j");
}

TEST(Imperatives, RemoveTakesTheObjectOut) {
  EXPECT_EQ(describedSummary("There is a desk and a chair. Remove the chair."),
            R"j({"objects":["1 desk"]})j");
}

TEST(Imperatives, EachFoldedCommandIsNoted) {
  auto parsed = parser().parse("There is a desk. Put a lamp on it.");
  ASSERT_TRUE(parsed);
  auto described = generate::foldOperations(*parsed);
  EXPECT_TRUE(described.operations.empty());
  ASSERT_EQ(described.notes.size(), 1u);
  EXPECT_NE(described.notes[0].find("Put a lamp on it"), std::string::npos);
}

TEST(Imperatives, PutALampOnBothNightstandsPutsOneOnEach) {
  EXPECT_EQ(describedSummary("Put a lamp on both nightstands."),
            R"j({"objects":["2 lamp {each=nightstand}","2 nightstand"],"relations":["on(lamp, nightstand)"]})j");
}

TEST(Imperatives, MovingTheLampOntoEachNightstandMakesNoSecondLamp) {
  auto parsed = parser().parse("There is a bed with two nightstands and a lamp. Move the lamp onto each nightstand.");
  ASSERT_TRUE(parsed.ok());
  for (const auto& op : parsed->operations) {
    for (const auto& t : op.targets) {
      if (t.category == "lamp") EXPECT_EQ(t.count.n, 1);
    }
  }
}

// "the last target's goal is every target's" only for targets with no place of their own.
TEST(Imperatives, EachTargetWithItsOwnPlaceKeepsIt) {
  const std::string s = describedSummary("Put a lamp on the desk and a painting on the wall.");
  EXPECT_NE(s.find("on(lamp, desk)"), std::string::npos) << s;
  EXPECT_NE(s.find("on_wall(painting)"), std::string::npos) << s;
  EXPECT_EQ(s.find("on_wall(lamp)"), std::string::npos) << s;
  const std::string it = describedSummary("There is a desk. Put a lamp on it and a chair next to it.");
  EXPECT_NE(it.find("next_to(chair, desk)"), std::string::npos) << it;
  const std::string both = describedSummary("Put a lamp and a vase on the desk.");
  EXPECT_NE(both.find("on(lamp, desk)"), std::string::npos) << both;
  EXPECT_NE(both.find("on(vase, desk)"), std::string::npos) << both;
}
