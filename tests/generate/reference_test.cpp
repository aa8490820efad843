// Reference: "the X" is an X already mentioned (prepositional objects included) and pronouns
// (it, them, both, each one, the other one, each other) find what they stand for (issue 15).
#include <gtest/gtest.h>

#include "generate_fixture.h"

using generate_test::summary;

TEST(Reference, TheXUnderAPhraseIsTheXNamedBefore) {
  EXPECT_EQ(summary("There is a desk. There is a trash can under the desk."),
            R"j({"objects":["1 desk","1 trash can"],"relations":["under(trash can, desk)"]})j");
}

TEST(Reference, TheXAfterADescribedXMakesNoSecondOne) {
  EXPECT_EQ(summary("There is a coffee table in front of the sofa. A rug is under the coffee table."),
            R"j({"objects":["1 coffee table","1 sofa","1 rug"],)j"
            R"j("relations":["in_front_of(coffee table, sofa)","under(rug, coffee table)"]})j");
}

TEST(Reference, TheXWithNothingBeforeIntroducesIt) {
  EXPECT_EQ(summary("A lamp is on the desk."), R"j({"objects":["1 lamp","1 desk"],"relations":["on(lamp, desk)"]})j");
}

TEST(Reference, ItIsTheObjectNamedBefore) {
  EXPECT_EQ(summary("There is a bed. Next to it there is a nightstand."),
            R"j({"objects":["1 bed","1 nightstand"],"relations":["next_to(nightstand, bed)"]})j");
}

TEST(Reference, BothAndEachOneAreTheGroup) {
  EXPECT_EQ(summary("There are two chairs. Both are red."), R"j({"objects":["2 chair {color=red}"]})j");
  EXPECT_EQ(summary("There are two lamps on the desk. Each one is red."),
            R"j({"objects":["2 lamp {color=red}","1 desk"],"relations":["on(lamp, desk)"]})j");
}

TEST(Reference, TheOtherOneIsAMemberOfTheGroup) {
  EXPECT_EQ(summary("There are two sofas. One is red and the other one is blue."), R"j({"objects":["2 sofa {color=blue}"]})j");
}

TEST(Reference, BetweenThemTakesTheTwoNamedLast) {
  EXPECT_EQ(summary("There is a sofa and an armchair. A lamp is between them."),
            R"j({"objects":["1 sofa","1 armchair","1 lamp"],"relations":["next_to(lamp, armchair)","next_to(lamp, sofa)"]})j");
}

TEST(Reference, EachOtherStatesTheRelationBothWays) {
  EXPECT_EQ(summary("A sofa and an armchair face each other."),
            R"j({"objects":["1 sofa","1 armchair"],"relations":["facing(armchair, sofa)","facing(sofa, armchair)"]})j");
}

TEST(Reference, APredicateNounDescribesTheSubject) {
  EXPECT_EQ(summary("There is a table. The table is a round wooden table."),
            R"j({"objects":["1 table {material=wood, mods=round}"]})j");
}
