#include "generate/text_parser.h"

#include <gtest/gtest.h>

#include <chrono>

#include "generate_fixture.h"

using generate::OperationKind;
using generate::Relation;
using generate_test::parser;

TEST(TextParser, RepeatedMentionsAreOneObject) {
  auto parsed = parser().parse(
      "There is a room with a table, a plate, and a sandwich. The sandwich is on the plate, and the plate is on the "
      "table.");
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(parsed->scene.objects.size(), 3u);
  EXPECT_EQ(parsed->scene.constraints.size(), 2u);
}

TEST(TextParser, ItRefersBackToTheObjectTheClauseIsAbout) {
  auto parsed = parser().parse("There is a coffee table in front of the sofa with a vase on it.");
  ASSERT_TRUE(parsed);
  const auto& c = parsed->scene.constraints;
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(parsed->scene.find(c[1].b)->category, "coffee table");
}

TEST(TextParser, WithPutsSmallThingsOnFurnitureButNotChairs) {
  auto parsed = parser().parse("There is a dining table with four chairs and a bowl.");
  ASSERT_TRUE(parsed);
  ASSERT_EQ(parsed->scene.constraints.size(), 2u);
  EXPECT_EQ(parsed->scene.constraints[0].relation, Relation::Around);
  EXPECT_EQ(parsed->scene.constraints[1].relation, Relation::On);
}

TEST(TextParser, CountsNumbersAndQuantityWords) {
  auto parsed = parser().parse("There is a bookcase with some books and three vases.");
  ASSERT_TRUE(parsed);
  ASSERT_EQ(parsed->scene.objects.size(), 3u);
  EXPECT_TRUE(parsed->scene.objects[1].count.at_least);
  EXPECT_EQ(parsed->scene.objects[1].count.n, 2);
  EXPECT_FALSE(parsed->scene.objects[2].count.at_least);
  EXPECT_EQ(parsed->scene.objects[2].count.n, 3);
}

TEST(TextParser, PutIsInsertForANewObjectAndMoveForAKnownOne) {
  auto insert = parser().parse("put a lamp on the desk");
  ASSERT_TRUE(insert);
  ASSERT_EQ(insert->operations.size(), 1u);
  EXPECT_EQ(insert->operations[0].kind, OperationKind::Insert);
  EXPECT_FALSE(insert->operations[0].support.empty());
  auto move = parser().parse("put the lamp on the desk");
  ASSERT_TRUE(move);
  EXPECT_EQ(move->operations[0].kind, OperationKind::Move);
}

TEST(TextParser, OperationsShareObjectsWithTheDescription) {
  auto parsed = parser().parse("There is a table. Put a lamp on it.");
  ASSERT_TRUE(parsed);
  ASSERT_EQ(parsed->operations.size(), 1u);
  EXPECT_EQ(parsed->operations[0].support, parsed->scene.objects[0].id);
}

TEST(TextParser, ScaleFactorsFollowThePaper) {
  auto enlarge = parser().parse("enlarge the bowl");
  ASSERT_TRUE(enlarge);
  EXPECT_DOUBLE_EQ(enlarge->operations[0].factor, 1.5);
  auto bigger = parser().parse("make the table twice as big");
  ASSERT_TRUE(bigger);
  EXPECT_DOUBLE_EQ(bigger->operations[0].factor, 2.0);
}

TEST(TextParser, MoveDirections) {
  auto parsed = parser().parse("move the chair to the left");
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->operations[0].kind, OperationKind::Move);
  EXPECT_EQ(parsed->operations[0].direction, "left");
}

TEST(TextParser, RejectsEmptyText) {
  auto parsed = parser().parse("   \n  ");
  ASSERT_FALSE(parsed);
  EXPECT_NE(parsed.error().message.find("empty"), std::string::npos);
}

TEST(TextParser, CorrectsAOneLetterTypoOfAKnownNounAndSaysSo) {
  auto parsed = parser().parse("There is a tabel.");
  ASSERT_TRUE(parsed);
  ASSERT_EQ(parsed->scene.objects.size(), 1u);
  EXPECT_EQ(parsed->scene.objects[0].category, "table");
  bool noted = false;
  for (const auto& w : parsed->notes) noted = noted || w.find("'tabel' as 'table'") != std::string::npos;
  EXPECT_TRUE(noted);
}

TEST(TextParser, RejectsNonsenseNamingTheWords) {
  auto parsed = parser().parse("There is a qzxwv.");
  ASSERT_FALSE(parsed);
  EXPECT_NE(parsed.error().message.find("'qzxwv'"), std::string::npos);
}

TEST(TextParser, ReportsUnknownNounsButKeepsTheRest) {
  auto parsed = parser().parse("There is a flurb on the desk with a lamp.");
  ASSERT_TRUE(parsed);
  ASSERT_FALSE(parsed->unused.empty());
  bool flurb = false;
  for (const auto& u : parsed->unused) flurb = flurb || u.word == "flurb";
  EXPECT_TRUE(flurb);
  EXPECT_EQ(parsed->scene.objects.size(), 2u);
}

TEST(TextParser, RejectsAttributeChangesAsUnsupported) {
  auto parsed = parser().parse("make the seat of the chair red");
  ASSERT_FALSE(parsed);
  EXPECT_NE(parsed.error().message.find("not an operation"), std::string::npos);
}

TEST(TextParser, VeryLongInputIsBoundedInTime) {
  std::string text;
  for (int i = 0; i < 400; ++i) text += "There is a red chair next to a table with a lamp and two books. ";
  const auto start = std::chrono::steady_clock::now();
  auto parsed = parser().parse(text);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_TRUE(parsed);
  EXPECT_LT(seconds, 5.0);
  ASSERT_FALSE(parsed->notes.empty());
  EXPECT_NE(parsed->notes.back().find("too long"), std::string::npos);
}

TEST(TextParser, WorksWithoutLinkGrammar) {
  generate::TextParser plain(generate_test::lexicon(), generate::ParserOptions{false});
  auto parsed = plain.parse("There is a desk with a computer.");
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->scene.constraints.size(), 1u);
}
