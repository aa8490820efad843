// Every mention accounted for: each noun phrase naming a thing ends in the template (or an
// operation) or in a warning that names it; nested and distributive "with" lists keep every
// object (issue 15).
#include <gtest/gtest.h>

#include "generate_fixture.h"

using generate_test::parser;
using generate_test::summary;

TEST(Mentions, NestedWithListKeepsEveryObject) {
  EXPECT_EQ(
      summary("A bedroom with a bed and a desk with a lamp."),
      R"j({"objects":["1 bed","1 desk","1 lamp"],"relations":["on(lamp, desk)"],"scene":"bedroom"})j");
  EXPECT_EQ(
      summary("A living room with a couch and a coffee table with a lamp."),
      R"j({"objects":["1 sofa","1 coffee table","1 lamp"],"relations":["on(lamp, coffee table)"],)j"
      R"j("scene":"living room"})j");
}

TEST(Mentions, WithInsideAWithItemAttachesToThatItem) {
  EXPECT_EQ(
      summary("There is a table with a bowl with two apples."),
      R"j({"objects":["1 table","1 bowl","2 apple"],"relations":["inside(apple, bowl)","on(bowl, table)"]})j");
}

TEST(Mentions, EveryNounPhraseIsRecordedWithItsObject) {
  auto parsed = parser().parse("There is a desk with a lamp and a flurb.");
  ASSERT_TRUE(parsed) << parsed.error().message;
  ASSERT_EQ(parsed->mentions.size(), 3u);
  EXPECT_EQ(parsed->mentions[0].words, "a desk");
  EXPECT_NE(parsed->findObject(parsed->mentions[0].object_id), nullptr);
  EXPECT_NE(parsed->findObject(parsed->mentions[1].object_id), nullptr);
  EXPECT_TRUE(parsed->mentions[2].object_id.empty());
  ASSERT_EQ(parsed->unused.size(), 1u);
  EXPECT_EQ(parsed->unused[0].word, "flurb");
}

TEST(Mentions, AnObjectNoRuleReadsIsStillInTheSceneWithANote) {
  auto parsed = parser().parse("The lamp glows softly beside a sofa.");
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_GE(parsed->scene.objects.size(), 1u);
  for (const auto& m : parsed->mentions) EXPECT_FALSE(m.object_id.empty()) << m.words;
}
