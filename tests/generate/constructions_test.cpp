// Modifiers and constructions people write: colour and material compounds, shapes, attribute
// lists split by commas, list words, relative clauses, inverted locatives, room regions,
// between, opposite, surrounded by, parentheses (issue 15).
#include <gtest/gtest.h>

#include "generate_fixture.h"

using generate_test::summary;

TEST(Constructions, ColourAndMaterialCompoundsDescribeOneObject) {
  EXPECT_EQ(summary("A dark wood, rectangular coffee table is on top of the rug."),
            R"j({"objects":["1 coffee table {material=wood, mods=dark+rectangular}","1 rug"],)j"
            R"j("relations":["on(coffee table, rug)"]})j");
  EXPECT_EQ(summary("There is a light grey sofa."), R"j({"objects":["1 sofa {color=gray, mods=light}"]})j");
}

TEST(Constructions, AttributesSplitByCommasKeepTheCount) {
  EXPECT_EQ(summary("There are two sleek, white laptops on the desk."),
            R"j({"objects":["2 laptop {color=white, mods=sleek}","1 desk"],"relations":["on(laptop, desk)"]})j");
  EXPECT_EQ(summary("There is a sleek and white laptop."), R"j({"objects":["1 laptop {color=white, mods=sleek}"]})j");
}

// Before its noun a participle describes it; after the noun it says where the noun is.
TEST(Constructions, AParticipleBeforeTheNounIsAModifier) {
  EXPECT_EQ(summary("a sleek desk with a tucked chair"),
            R"j({"objects":["1 desk {mods=sleek}","1 chair {mods=tucked}"],"relations":["next_to(chair, desk)"]})j");
  EXPECT_EQ(summary("There is a mounted TV on the wall."),
            R"j({"objects":["1 television {mods=mounted}"],"relations":["on_wall(television)"]})j");
  EXPECT_EQ(summary("the chair is tucked under the desk"),
            R"j({"objects":["1 chair","1 desk"],"relations":["under(chair, desk)"]})j");
}

// Issue 15's misleading warnings: English words are never "corrected" into nouns (sleek ->
// steak, tucked -> bucket, center -> heater), and a sentence that says where an object is gets
// no note that it does not.
TEST(Constructions, EnglishWordsGetNoSuggestionsAndPlacedObjectsNoWhereNote) {
  for (const char* text : {"A sleek desk with a tucked chair in the center of the room.",
                           "There is a lamp next to the bed.", "Put a plant in the centre of the room."}) {
    auto parsed = generate_test::parser().parse(text);
    ASSERT_TRUE(parsed.ok()) << text;
    EXPECT_TRUE(parsed->unused.empty()) << text << ": '" << parsed->unused.front().word << "'";
    for (const std::string& note : parsed->notes) {
      EXPECT_EQ(note.find("could not tell where"), std::string::npos) << text << ": " << note;
      for (const char* bad : {"steak", "bucket", "heater"}) EXPECT_EQ(note.find(bad), std::string::npos) << note;
    }
  }
}

// (An L-shaped sofa is a corner sofa.)
TEST(Constructions, ShapeWords) {
  EXPECT_EQ(summary("There is a round table, a rectangular rug, a square mirror and an L-shaped sofa."),
            R"j({"objects":["1 table {mods=round}","1 rug {mods=rectangular}","1 mirror {mods=square}",)j"
            R"j("1 corner sofa"]})j");
}

TEST(Constructions, ListWords) {
  const std::string two = R"j({"objects":["1 desk","1 chair"]})j";
  EXPECT_EQ(summary("There is a desk as well as a chair."), two);
  EXPECT_EQ(summary("There is a desk along with a chair."), two);
  EXPECT_EQ(summary("There is a desk plus a chair."), two);
  EXPECT_EQ(summary("There is a desk together with a chair."), two);
}

TEST(Constructions, RelativeClausesDescribeTheNounBefore) {
  EXPECT_EQ(summary("There is a lamp that stands next to the bed."),
            R"j({"objects":["1 lamp","1 bed"],"relations":["next_to(lamp, bed)"]})j");
  EXPECT_EQ(summary("There is a chair that is red."), R"j({"objects":["1 chair {color=red}"]})j");
  EXPECT_EQ(summary("There is a sofa that faces the tv."),
            R"j({"objects":["1 sofa","1 television"],"relations":["facing(sofa, television)"]})j");
}

TEST(Constructions, InvertedLocatives) {
  EXPECT_EQ(summary("In front of the couch is a coffee table."),
            R"j({"objects":["1 coffee table","1 sofa"],"relations":["in_front_of(coffee table, sofa)"]})j");
  EXPECT_EQ(summary("In the corner stands a plant."),
            R"j({"objects":["1 plant {region=corner}"],"relations":["against_wall(plant)"]})j");
  EXPECT_EQ(summary("In the center of the room is a large rectangular area rug."),
            R"j({"objects":["1 area rug {size=big, mods=rectangular, region=center}"]})j");
}

TEST(Constructions, RoomRegions) {
  EXPECT_EQ(summary("There is a rug in the middle of the room."), R"j({"objects":["1 rug {region=center}"]})j");
  EXPECT_EQ(summary("There is a plant in the corner."),
            R"j({"objects":["1 plant {region=corner}"],"relations":["against_wall(plant)"]})j");
}

TEST(Constructions, BetweenAndInTheMiddleOfSeveral) {
  EXPECT_EQ(summary("There is a nightstand between the bed and the wardrobe."),
            R"j({"objects":["1 nightstand","1 bed","1 wardrobe"],)j"
            R"j("relations":["next_to(nightstand, bed)","next_to(nightstand, wardrobe)"]})j");
  EXPECT_EQ(summary("There is a table in the middle of two sofas."),
            R"j({"objects":["1 table","2 sofa"],"relations":["next_to(table, sofa)"]})j");
  EXPECT_EQ(summary("In the center of the table, there is a vase."),
            R"j({"objects":["1 vase","1 table"],"relations":["on(vase, table)"]})j");
}

TEST(Constructions, AcrossFromAndOpposite) {
  const std::string expected = R"j({"objects":["1 sofa","1 television"],"relations":["in_front_of(sofa, television)"]})j";
  EXPECT_EQ(summary("The sofa is across from the tv."), expected);
  EXPECT_EQ(summary("The sofa is opposite the tv."), expected);
}

TEST(Constructions, SurroundedByPutsTheOthersAround) {
  EXPECT_EQ(summary("There is a table surrounded by four chairs."),
            R"j({"objects":["1 table","4 chair"],"relations":["around(chair, table)"]})j");
}

TEST(Constructions, AParenthesisIsReadAsItsOwnSentence) {
  EXPECT_EQ(summary("There are two sofas (both are red) and a table."),
            R"j({"objects":["2 sofa {color=red}","1 table"]})j");
}

TEST(Constructions, LowercaseWithoutPunctuationAndExtraSpaces) {
  EXPECT_EQ(summary("there is a   desk with a lamp   and a chair in front of it"),
            R"j({"objects":["1 desk","1 lamp","1 chair"],"relations":["in_front_of(chair, desk)","on(lamp, desk)"]})j");
}
