// The indefinite article in generate's messages ("added an area rug", never "a area rug").
#include "generate/english.h"

#include <gtest/gtest.h>

namespace generate {
namespace {

TEST(English, AVowelSoundTakesAn) {
  EXPECT_EQ(withIndefiniteArticle("area rug"), "an area rug");
  EXPECT_EQ(withIndefiniteArticle("office"), "an office");
  EXPECT_EQ(withIndefiniteArticle("end table"), "an end table");
  EXPECT_EQ(withIndefiniteArticle("hour glass"), "an hour glass");
}

TEST(English, AConsonantSoundTakesA) {
  EXPECT_EQ(withIndefiniteArticle("rug"), "a rug");
  EXPECT_EQ(withIndefiniteArticle("unicycle"), "a unicycle");
  EXPECT_EQ(withIndefiniteArticle("utility cart"), "a utility cart");
  EXPECT_EQ(withIndefiniteArticle("European sofa"), "a European sofa");
  EXPECT_EQ(withIndefiniteArticle(""), "a ");
}

}  // namespace
}  // namespace generate
