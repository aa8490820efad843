// Shape rules: broad categories made specific by size and hanging, and the rule file's errors.
#include <gtest/gtest.h>

#include "kb/taxonomy_file.h"
#include "kbuild/category_shapes.h"

namespace {

using kbuild::ShapeFacts;
using kbuild::ShapeRules;

const char* kRules =
    "# comment\n"
    "lamp\tceiling lamp\tbottom>=1.5 height<1.2\n"
    "lamp\twall lamp\twall\n"
    "lamp\tfloor lamp\theight>=1.0\n"
    "lamp\ttable lamp\n"
    "stove\tcooktop\theight<0.35\n";

ShapeRules rules() {
  auto parsed = ShapeRules::parse(kRules, "rules.tsv");
  EXPECT_TRUE(parsed.ok()) << parsed.error().message;
  return parsed.ok() ? std::move(parsed).value() : ShapeRules();
}

TEST(CategoryShapes, ALampIsMadeSpecificByItsHeightAndWhereItHangs) {
  ShapeRules r = rules();
  EXPECT_EQ(r.refine("lamp", ShapeFacts{{0.4, 0.4, 1.6}, 0, false, false}), "floor lamp");
  EXPECT_EQ(r.refine("lamp", ShapeFacts{{0.3, 0.3, 0.45}, 0, false, false}), "table lamp");
  EXPECT_EQ(r.refine("lamp", ShapeFacts{{0.5, 0.5, 0.6}, 1.9, false, false}), "ceiling lamp");
  EXPECT_EQ(r.refine("lamp", ShapeFacts{{0.2, 0.2, 0.5}, 1.4, true, false}), "wall lamp");
  EXPECT_EQ(r.refine("stove", ShapeFacts{{0.6, 0.5, 0.05}, 0, false, false}), "cooktop");
  EXPECT_EQ(r.refine("stove", ShapeFacts{{0.6, 0.6, 0.85}, 0, false, false}), std::nullopt);
}

TEST(CategoryShapes, ASinkInAKitchenIsAKitchenSink) {
  auto r = ShapeRules::parse("sink\tkitchen sink\tscene=kitchen\nsink\twashbasin\tscene=bathroom\n", "s.tsv");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ShapeFacts facts{{0.8, 0.6, 0.9}, 0, false, false, "Kitchen"};
  EXPECT_EQ(r->refine("sink", facts), "kitchen sink");
  facts.scene_type = "bathroom";
  EXPECT_EQ(r->refine("sink", facts), "washbasin");
  facts.scene_type = "office";
  EXPECT_EQ(r->refine("sink", facts), std::nullopt);
}

TEST(CategoryShapes, ASpecificCategoryIsLeftAlone) {
  EXPECT_EQ(rules().refine("desk lamp", ShapeFacts{{0.3, 0.3, 1.6}, 0, false, false}), std::nullopt);
}

TEST(CategoryShapes, RejectsAnUnknownConditionWithItsLine) {
  auto parsed = ShapeRules::parse("lamp\tfloor lamp\tweight>=3\n", "r.tsv");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().message.find("r.tsv:1"), std::string::npos) << parsed.error().message;
  EXPECT_NE(parsed.error().message.find("weight"), std::string::npos) << parsed.error().message;
  auto bad_number = ShapeRules::parse("\n\nlamp\tfloor lamp\theight>=tall\n", "r.tsv");
  ASSERT_FALSE(bad_number.ok());
  EXPECT_NE(bad_number.error().message.find("r.tsv:3"), std::string::npos) << bad_number.error().message;
  EXPECT_FALSE(ShapeRules::parse("lamp\n", "r.tsv").ok());
  EXPECT_FALSE(ShapeRules::parse("lamp\tfloor lamp\theight<=2\n", "r.tsv").ok());
}

TEST(CategoryShapes, TheProjectRulesNameCategoriesOfTheTaxonomy) {
  auto taxonomy = kb::loadTaxonomyFile(std::string(SCENESEER_DATA_DIR) + "/taxonomy.tsv");
  ASSERT_TRUE(taxonomy.ok()) << taxonomy.error().message;
  auto project = ShapeRules::load(std::string(SCENESEER_DATA_DIR) + "/category_shapes.tsv");
  ASSERT_TRUE(project.ok()) << project.error().message;
  EXPECT_TRUE(project->check(*taxonomy).ok()) << project->check(*taxonomy).error().message;
  auto wrong = ShapeRules::parse("lamp\tsofa\theight>=1\n", "w.tsv");
  ASSERT_TRUE(wrong.ok());
  EXPECT_FALSE(wrong->check(*taxonomy).ok());
}

}  // namespace
