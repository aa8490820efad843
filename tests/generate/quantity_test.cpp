// Quantity: quantity words, digits and number words to one hundred, distributive "each", and
// the words that say "many" ("full of", "a stack of", "stacked", "scattered") (issue 15).
#include <gtest/gtest.h>

#include "generate_fixture.h"

using generate_test::summary;

TEST(Quantity, QuantityWordsGiveTheirCounts) {
  EXPECT_EQ(summary("There are several chairs."), R"j({"objects":[">=3 chair"]})j");
  EXPECT_EQ(summary("There are a few chairs."), R"j({"objects":[">=2 chair"]})j");
  EXPECT_EQ(summary("There are some chairs."), R"j({"objects":[">=2 chair"]})j");
  EXPECT_EQ(summary("There are many chairs."), R"j({"objects":[">=4 chair"]})j");
  EXPECT_EQ(summary("There is a pair of chairs."), R"j({"objects":["2 chair"]})j");
  EXPECT_EQ(summary("There are both chairs."), R"j({"objects":["2 chair"]})j");
  EXPECT_EQ(summary("There is a set of four chairs."), R"j({"objects":["4 chair"]})j");
}

TEST(Quantity, DigitsAndNumberWordsToOneHundred) {
  EXPECT_EQ(summary("There are 12 chairs."), R"j({"objects":["12 chair"]})j");
  EXPECT_EQ(summary("There are twenty-five chairs and thirty two plates."),
            R"j({"objects":["25 chair","32 plate"]})j");
  EXPECT_EQ(summary("There are one hundred books."), R"j({"objects":["100 book"]})j");
  EXPECT_EQ(summary("There are ninety-nine books."), R"j({"objects":["99 book"]})j");
}

TEST(Quantity, EachWithGivesOneForEveryInstance) {
  EXPECT_EQ(summary("The office has two desks, each with a monitor."),
            R"j({"objects":["2 desk","2 monitor {each=desk}"],"relations":["on(monitor, desk)"],"scene":"office"})j");
  EXPECT_EQ(summary("There are 2 desks, each with a monitor."),
            R"j({"objects":["2 desk","2 monitor {each=desk}"],"relations":["on(monitor, desk)"]})j");
  EXPECT_EQ(summary("There are three tables, each with two chairs."),
            R"j({"objects":["3 table","6 chair {each=table}"],"relations":["around(chair, table)"]})j");
}

TEST(Quantity, OnEachXThereIsOnePerX) {
  EXPECT_EQ(summary("There is a bed with two nightstands. On each nightstand, there is a lamp."),
            R"j({"objects":["1 bed","2 nightstand","2 lamp {each=nightstand}"],)j"
            R"j("relations":["next_to(nightstand, bed)","on(lamp, nightstand)"]})j");
  EXPECT_EQ(summary("There is a small table next to each armchair."),
            R"j({"objects":[">=2 table {size=small, each=armchair}",">=2 armchair"],"relations":["next_to(table, armchair)"]})j");
}

TEST(Quantity, EachXHasGivesOnePerX) {
  EXPECT_EQ(summary("There are two armchairs. Each armchair has a cushion."),
            R"j({"objects":["2 armchair","2 pillow {each=armchair}"],"relations":["on(pillow, armchair)"]})j");
}

TEST(Quantity, FullOfAndStacksMeanMany) {
  EXPECT_EQ(summary("There is a bookshelf full of books."),
            R"j({"objects":["1 bookcase",">=4 book"],"relations":["on(book, bookcase)"]})j");
  EXPECT_EQ(summary("Put a stack of books on the desk."), R"j({"ops":["insert >=3 book [on(book, desk)]"]})j");
  EXPECT_EQ(summary("There is a cabinet with stacked books."),
            R"j({"objects":["1 cabinet",">=3 book {mods=stacked}"],"relations":["on(book, cabinet)"]})j");
  EXPECT_EQ(summary("There are books scattered on the bed."),
            R"j({"objects":[">=2 book","1 bed"],"relations":["on(book, bed)"]})j");
}
