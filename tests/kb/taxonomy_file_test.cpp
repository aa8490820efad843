// Reading data/taxonomy.tsv: the real table loads and is sensible; malformed lines are
// rejected with their file:line.
#include "kb/taxonomy_file.h"

#include <gtest/gtest.h>

#include <set>

namespace kb {
namespace {

const std::string kTaxonomyPath = std::string(SCENESEER_DATA_DIR) + "/taxonomy.tsv";

TEST(TaxonomyFile, ParsesCategoriesSynonymsAndWordNetSenses) {
  auto t = kb::parseTaxonomy(
      "# comment\n"
      "\n"
      "furniture\tobject\t\tfurniture.n.01\n"
      "table\tfurniture\ttables\n"
      "nightstand\ttable\tnight table, bedside table\t\n",
      "inline");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->size(), 4u);  // the root is implicit
  EXPECT_EQ(t->resolve("bedside table"), "nightstand");
  EXPECT_EQ(t->lineage("nightstand"),
            (std::vector<std::string>{"nightstand", "table", "furniture", "object"}));
  EXPECT_EQ(t->find("furniture")->wordnet, "furniture.n.01");
  EXPECT_EQ(t->find("nightstand")->origin, "curated");
}

TEST(TaxonomyFile, AcceptsAnExplicitRootLineAndWindowsLineEnds) {
  auto t = kb::parseTaxonomy("object\t\t\t\r\nlamp\tobject\tlamps\r\n", "inline");
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_EQ(t->resolve("lamps"), "lamp");
}

TEST(TaxonomyFile, RejectsUnknownParentNamingTheLine) {
  auto t = kb::parseTaxonomy("furniture\tobject\t\ndesk\ttable\t\n", "tax.tsv");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find("tax.tsv:2:"), std::string::npos) << t.error().message;
  EXPECT_NE(t.error().message.find("unknown parent 'table'"), std::string::npos);
}

TEST(TaxonomyFile, RejectsDuplicateCategoryNamingTheLine) {
  auto t = kb::parseTaxonomy("lamp\tobject\t\n# x\nlamp\tobject\tlight\n", "tax.tsv");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find("tax.tsv:3: duplicate category 'lamp'"), std::string::npos)
      << t.error().message;
}

TEST(TaxonomyFile, RejectsWrongColumnCountNamingTheLine) {
  auto two = kb::parseTaxonomy("lamp\tobject\t\nchair object\n", "tax.tsv");
  ASSERT_FALSE(two.ok());
  EXPECT_NE(two.error().message.find("tax.tsv:2:"), std::string::npos) << two.error().message;
  EXPECT_NE(two.error().message.find("found 1"), std::string::npos);
  auto five = kb::parseTaxonomy("lamp\tobject\t\t\t\n", "tax.tsv");
  ASSERT_FALSE(five.ok());
  EXPECT_NE(five.error().message.find("tax.tsv:1:"), std::string::npos);
}

TEST(TaxonomyFile, RejectsASynonymOfTwoCategoriesNamingTheLine) {
  auto t = kb::parseTaxonomy("sofa\tobject\tcouch\nbench\tobject\tcouch\n", "tax.tsv");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find("tax.tsv:2:"), std::string::npos) << t.error().message;
  EXPECT_NE(t.error().message.find("'couch'"), std::string::npos);
}

TEST(TaxonomyFile, ReportsAMissingFile) {
  auto t = kb::loadTaxonomyFile("/nonexistent/taxonomy.tsv");
  ASSERT_FALSE(t.ok());
  EXPECT_NE(t.error().message.find("/nonexistent/taxonomy.tsv"), std::string::npos);
}

TEST(TaxonomyFile, RealTableLoads) {
  auto t = kb::loadTaxonomyFile(kTaxonomyPath);
  ASSERT_TRUE(t.ok()) << t.error().message;
  EXPECT_GE(t->size(), 250u);
  for (const kb::CategoryInfo* info : t->topologicalOrder()) {
    EXPECT_EQ(t->lineage(info->name).back(), "object") << info->name;
  }
}

TEST(TaxonomyFile, RealTableHasTheEvaluationsCategories) {
  auto t = kb::loadTaxonomyFile(kTaxonomyPath);
  ASSERT_TRUE(t.ok()) << t.error().message;
  // Every category named in ../shared/eval/dev.jsonl, and the words its texts use.
  for (const char* name : {"armchair",       "bathtub",      "bed",          "book",
                           "bookcase",       "bottle",       "bowl",         "cake",
                           "candle",         "chair",        "coffee table", "computer",
                           "computer mouse", "counter",      "desk",         "dining table",
                           "dresser",        "floor lamp",   "glass",        "keyboard",
                           "lamp",           "laptop",       "microwave",    "monitor",
                           "nightstand",     "painting",     "piano",        "plant",
                           "plate",          "refrigerator", "rug",          "sandwich",
                           "sink",           "sofa",         "speaker",      "table",
                           "television",     "toilet",       "trash can",    "vase",
                           "wardrobe"}) {
    EXPECT_TRUE(t->contains(name)) << name;
  }
  EXPECT_EQ(t->resolve("couch"), "sofa");
  EXPECT_EQ(t->resolve("tv"), "television");
  EXPECT_EQ(t->resolve("fridge"), "refrigerator");
  EXPECT_EQ(t->resolve("mouse"), "computer mouse");
  EXPECT_EQ(t->resolve("carpet"), "rug");
  EXPECT_EQ(t->resolve("bookshelf"), "bookcase");
  EXPECT_EQ(t->resolve("night table"), "nightstand");
  EXPECT_EQ(t->resolve("bedside table"), "nightstand");
  EXPECT_EQ(t->resolve("washbasin"), "washbasin");
  EXPECT_TRUE(t->isA("washbasin", "sink"));
  EXPECT_TRUE(t->isA("desk lamp", "lamp"));
  EXPECT_TRUE(t->isA("floor lamp", "lighting"));
  EXPECT_TRUE(t->isA("laptop", "computer"));
  EXPECT_TRUE(t->isA("desktop computer", "computer"));
  EXPECT_TRUE(t->isA("coffee table", "table"));
  EXPECT_TRUE(t->isA("nightstand", "furniture"));
  EXPECT_TRUE(t->isA("base cabinet", "counter"));
}

TEST(TaxonomyFile, RealTableKeepsExcludedGroupsApart) {
  auto t = kb::loadTaxonomyFile(kTaxonomyPath);
  ASSERT_TRUE(t.ok()) << t.error().message;
  for (const char* group : {"person", "animal", "vehicle", "exterior"}) {
    EXPECT_EQ(t->parent(group), "object") << group;
  }
  EXPECT_TRUE(t->isA("street lamp", "exterior"));
  EXPECT_TRUE(t->isA("swimming pool", "exterior"));
  EXPECT_TRUE(t->isA("tree", "exterior"));
  EXPECT_FALSE(t->isA("plant", "exterior"));
  EXPECT_FALSE(t->isA("ficus", "exterior"));
  EXPECT_FALSE(t->isA("christmas tree", "exterior"));
}

}  // namespace
}  // namespace kb
