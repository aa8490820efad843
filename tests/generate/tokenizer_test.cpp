#include "generate/tokenizer.h"

#include <gtest/gtest.h>

using generate::tokenize;

TEST(Tokenizer, SplitsSentencesAndKeepsCommas) {
  auto t = tokenize("There is a table, a plate. The plate is on it!");
  ASSERT_EQ(t.sentences.size(), 2u);
  ASSERT_EQ(t.sentences[0].tokens.size(), 7u);
  EXPECT_EQ(t.sentences[0].tokens[4].text, ",");
  EXPECT_EQ(t.sentences[1].tokens[0].text, "the");
  EXPECT_EQ(t.sentences[1].tokens[0].original, "The");
}

TEST(Tokenizer, KeepsDecimalNumbersAndDropsPossessives) {
  auto t = tokenize("Scale the chair's seat by 1.5");
  ASSERT_EQ(t.sentences.size(), 1u);
  EXPECT_EQ(t.sentences[0].tokens[2].text, "chair");
  EXPECT_EQ(t.sentences[0].tokens.back().text, "1.5");
}

TEST(Tokenizer, EmptyAndPunctuationOnlyTextHasNoSentences) {
  EXPECT_TRUE(tokenize("").sentences.empty());
  EXPECT_TRUE(tokenize("  ... ,,, !?").sentences.empty());
}

TEST(Tokenizer, CapsVeryLongInput) {
  std::string text;
  for (int i = 0; i < 5000; ++i) text += "chair ";
  auto t = tokenize(text);
  ASSERT_EQ(t.sentences.size(), 1u);
  EXPECT_EQ(static_cast<int>(t.sentences[0].tokens.size()), generate::kMaxWordsPerSentence);
  EXPECT_EQ(t.dropped_words, 5000 - generate::kMaxWordsPerSentence);
}

TEST(Tokenizer, TreatsNonAsciiBytesAsSeparators) {
  auto t = tokenize("a\xc3\xa9table\xff");
  ASSERT_EQ(t.sentences.size(), 1u);
  EXPECT_EQ(t.sentences[0].tokens.size(), 2u);
}
