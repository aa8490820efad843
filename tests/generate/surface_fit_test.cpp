// Children on small support surfaces, on the real KB (real_kb.h): a printer deeper than a
// filing cabinet's top is turned across it rather than left out.
#include <gtest/gtest.h>

#include "generate/generator.h"
#include "generate/real_kb.h"

namespace {

using kbtest::realKb;

TEST(SurfaceFit, APrinterIsTurnedToFitANarrowFilingCabinetTop) {
  REQUIRE_REAL_KB();
  const std::string text = "A printer on the filing cabinet next to the desk.";
  auto parsed = realKb().parser->parse(text);
  ASSERT_TRUE(parsed.ok());
  for (long long seed : {1, 2, 3}) {
    generate::GenerateOptions options;
    options.seed = seed;
    auto scene = generate::generateScene(*parsed, text, *realKb().kb, options);
    ASSERT_TRUE(scene.ok()) << scene.error().message;
    const generate::SceneObject* printer = nullptr;
    for (const auto& o : scene->objects) {
      if (o.category == "printer") printer = &o;
    }
    ASSERT_NE(printer, nullptr) << "seed " << seed << ": the printer was left out";
    EXPECT_EQ(printer->support_parent.rfind("filing-cabinet", 0), 0u) << printer->support_parent;
  }
}

}  // namespace
