// What the text states about where things go, over several seeds on the KB of the real corpora
// (real_kb.h): choices the priors would make otherwise (a television hung on a wall) give way
// to what the text puts beside the object.
#include <gtest/gtest.h>

#include "generate/generator.h"
#include "generate/real_kb.h"

namespace {

using kbtest::realKb;

// "a speaker next to the tv": the corpora hang most televisions, but a speaker standing on the
// floor beside a tv 1.5 m up is not next to it (metrics.md's next_to needs their heights to
// meet), so the tv stands.
TEST(StatedPlacement, ATvWithSomethingStandingBesideItIsNotHungOnTheWall) {
  REQUIRE_REAL_KB();
  const std::string text = "A living room with a tv and a speaker next to the tv.";
  auto parsed = realKb().parser->parse(text);
  ASSERT_TRUE(parsed.ok());
  for (long long seed = 1; seed <= 6; ++seed) {
    generate::GenerateOptions options;
    options.seed = seed;
    auto scene = generate::generateScene(*parsed, text, *realKb().kb, options);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    for (const generate::SceneObject& o : scene->objects)
      if (o.category == "television") EXPECT_NE(o.support_parent, "wall") << "seed " << seed;
  }
}

}  // namespace
