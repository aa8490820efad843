// Long sentences: a long list is read whole (Link Grammar sees it in pieces cut at list
// boundaries), and a limit names what it did not read (issue 15).
#include <gtest/gtest.h>

#include <algorithm>

#include "generate/tokenizer.h"
#include "generate_fixture.h"

using generate_test::parser;

TEST(LongText, ASixtySevenWordLivingRoomListKeepsAllItsObjects) {
  const std::string text =
      "There is a big living room with two sofas, four armchairs, a coffee table, two side tables, a tv stand with a "
      "television, a bookcase with books, two floor lamps, three plants, a rug under the coffee table, a dining table "
      "with six chairs, a fireplace, a painting above the fireplace, a clock on the wall, two cushions on each sofa, "
      "and a vase on the coffee table.";
  auto parsed = parser().parse(text);
  ASSERT_TRUE(parsed) << parsed.error().message;
  std::vector<std::string> categories;
  for (const auto& o : parsed->scene.objects) categories.push_back(o.category);
  for (const char* c : {"sofa", "armchair", "coffee table", "side table", "tv stand", "television", "bookcase", "book",
                        "floor lamp", "plant", "rug", "dining table", "chair", "fireplace", "painting", "clock",
                        "pillow", "vase"}) {
    EXPECT_NE(std::find(categories.begin(), categories.end(), c), categories.end()) << c;
  }
  EXPECT_EQ(parsed->scene.objects.size(), 18u);
  EXPECT_TRUE(parsed->notes.empty()) << parsed->notes.front();
}

TEST(LongText, ALimitKeepsWhatWasReadAndNamesWhatWasNot) {
  std::string text = "There is a desk";
  for (int i = 0; i < generate::kMaxWordsPerSentence; ++i) text += " and a chair";
  auto parsed = parser().parse(text + " and a zebra.");
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_FALSE(parsed->scene.objects.empty());
  ASSERT_FALSE(parsed->notes.empty());
  EXPECT_NE(parsed->notes.back().find("were not read, from '"), std::string::npos) << parsed->notes.back();
  EXPECT_NE(parsed->notes.back().find("from 'a chair and a chair and ...'"), std::string::npos) << parsed->notes.back();
}
