#include <gtest/gtest.h>

#include "generate/lexicon.h"
#include "kb/taxonomy_file.h"
#include "generate_fixture.h"

using generate_test::lexicon;

namespace {
std::vector<std::string> words(std::initializer_list<const char*> list) { return {list.begin(), list.end()}; }
}  // namespace

TEST(Lexicon, ResolvesNamesSynonymsAndPlurals) {
  auto w = words({"coffee", "tables"});
  auto match = lexicon().category(w, 0, 2);
  ASSERT_TRUE(match);
  EXPECT_EQ(match->category, "coffee table");
  EXPECT_TRUE(match->plural);
  auto couch = words({"couch"});
  EXPECT_EQ(lexicon().category(couch, 0, 1)->category, "sofa");
  auto shelves = words({"knives"});
  EXPECT_EQ(lexicon().category(shelves, 0, 1)->category, "knife");
}

TEST(Lexicon, FindsTheLongestFixedPhrase) {
  auto w = words({"to", "the", "left", "of", "the", "bed"});
  auto match = lexicon().phraseAt(w, 0);
  ASSERT_TRUE(match);
  EXPECT_EQ(match->length, 4);
  ASSERT_TRUE(match->entries.front().relation);
  EXPECT_EQ(*match->entries.front().relation, generate::Relation::LeftOf);
}

TEST(Lexicon, SuggestsNearMisses) {
  auto suggestions = lexicon().suggestions("tabel");
  ASSERT_FALSE(suggestions.empty());
  EXPECT_EQ(suggestions.front(), "table");
  EXPECT_TRUE(lexicon().suggestions("qqqqqqqq").empty());
}

TEST(Lexicon, WorksWithAnyTaxonomy) {
  kb::Taxonomy taxonomy;
  ASSERT_TRUE(taxonomy.add({"object", "", {}, "", "curated"}));
  ASSERT_TRUE(taxonomy.add({"gadget", "object", {"widget"}, "", "curated"}));
  const std::string data = SCENESEER_DATA_DIR;
  auto made = generate::makeStandardLexicon(taxonomy, {data, data + "/lexicon"}, false);
  ASSERT_TRUE(made) << made.error().message;
  auto w = words({"widgets"});
  auto match = (*made)->category(w, 0, 1);
  ASSERT_TRUE(match);
  EXPECT_EQ(match->category, "gadget");
  auto table = words({"table"});
  EXPECT_FALSE((*made)->category(table, 0, 1));
  generate::TextParser parser(**made);
  auto parsed = parser.parse("There are two widgets on a gadget.");
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(parsed->scene.objects.size(), 2u);
}

TEST(Lexicon, RejectsAMissingLexiconFolderWithItsPath) {
  kb::Taxonomy taxonomy;
  auto made = generate::makeStandardLexicon(taxonomy, {"/nonexistent", "/nonexistent/lexicon"}, false);
  ASSERT_FALSE(made);
  EXPECT_NE(made.error().message.find("/nonexistent/colours.tsv"), std::string::npos);
}
