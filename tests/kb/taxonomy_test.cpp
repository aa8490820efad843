// kb::Taxonomy: building the tree, synonyms, walks up and down, and the invariants add() keeps.
#include "kb/taxonomy.h"

#include <gtest/gtest.h>

namespace kb {
namespace {

CategoryInfo category(std::string name, std::string parent,
                      std::vector<std::string> synonyms = {}) {
  return {std::move(name), std::move(parent), std::move(synonyms), "", "curated"};
}

// object > furniture > table > {desk, coffee table}; furniture > seating > sofa (couch).
Taxonomy smallTree() {
  Taxonomy t;
  EXPECT_TRUE(t.add(category("object", "")).ok());
  EXPECT_TRUE(t.add(category("furniture", "object")).ok());
  EXPECT_TRUE(t.add(category("table", "furniture")).ok());
  EXPECT_TRUE(t.add(category("desk", "table", {"writing desk"})).ok());
  EXPECT_TRUE(t.add(category("coffee table", "table", {"cocktail table"})).ok());
  EXPECT_TRUE(t.add(category("seating", "furniture")).ok());
  EXPECT_TRUE(t.add(category("sofa", "seating", {"couch", "settee"})).ok());
  return t;
}

TEST(Taxonomy, LineageRunsFromCategoryToRoot) {
  Taxonomy t = smallTree();
  EXPECT_EQ(t.lineage("coffee table"),
            (std::vector<std::string>{"coffee table", "table", "furniture", "object"}));
  EXPECT_EQ(t.lineage("object"), std::vector<std::string>{"object"});
  EXPECT_TRUE(t.lineage("spaceship").empty());
}

TEST(Taxonomy, ResolvesNamesAndSynonymsCaseInsensitively) {
  Taxonomy t = smallTree();
  EXPECT_EQ(t.resolve("Couch"), "sofa");
  EXPECT_EQ(t.resolve("sofa"), "sofa");
  EXPECT_EQ(t.resolve("  Writing Desk "), "desk");
  EXPECT_FALSE(t.resolve("spaceship"));
  EXPECT_TRUE(t.contains("Coffee Table"));
  EXPECT_FALSE(t.contains("couch"));  // a synonym is not a category
  ASSERT_NE(t.find("sofa"), nullptr);
  EXPECT_EQ(t.find("sofa")->synonyms, (std::vector<std::string>{"couch", "settee"}));
}

TEST(Taxonomy, IsAHoldsForTheCategoryItselfAndItsAncestors) {
  Taxonomy t = smallTree();
  EXPECT_TRUE(t.isA("desk", "desk"));
  EXPECT_TRUE(t.isA("desk", "table"));
  EXPECT_TRUE(t.isA("desk", "object"));
  EXPECT_FALSE(t.isA("table", "desk"));
  EXPECT_FALSE(t.isA("sofa", "table"));
  EXPECT_TRUE(t.isA("couch", "sofa"));  // "couch" and "sofa" are one category
  EXPECT_TRUE(t.isA("couch", "seating"));
  EXPECT_FALSE(t.isA("spaceship", "object"));
}

TEST(Taxonomy, ParentOfRootAndUnknownIsEmpty) {
  Taxonomy t = smallTree();
  EXPECT_EQ(t.parent("desk"), "table");
  EXPECT_EQ(t.parent("couch"), "seating");
  EXPECT_FALSE(t.parent("object"));
  EXPECT_FALSE(t.parent("spaceship"));
}

TEST(Taxonomy, ChildrenAreSortedByName) {
  Taxonomy t = smallTree();
  EXPECT_EQ(t.children("table"), (std::vector<std::string>{"coffee table", "desk"}));
  EXPECT_EQ(t.children("furniture"), (std::vector<std::string>{"seating", "table"}));
  EXPECT_TRUE(t.children("desk").empty());
}

TEST(Taxonomy, TopologicalOrderPutsParentsBeforeChildren) {
  Taxonomy t = smallTree();
  std::vector<std::string> names;
  for (const CategoryInfo* info : t.topologicalOrder()) names.push_back(info->name);
  EXPECT_EQ(names, (std::vector<std::string>{"object", "furniture", "seating", "sofa", "table",
                                             "coffee table", "desk"}));
  EXPECT_EQ(t.size(), 7u);
}

TEST(Taxonomy, RejectsUnknownParent) {
  Taxonomy t = smallTree();
  Status s = t.add(category("nightstand", "bedroom furniture"));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("unknown parent 'bedroom furniture'"), std::string::npos);
}

TEST(Taxonomy, RejectsEmptyNameAndASecondRoot) {
  Taxonomy t = smallTree();
  EXPECT_FALSE(t.add(category("", "object")).ok());
  EXPECT_FALSE(t.add(category("thing", "")).ok());
  EXPECT_FALSE(t.add(category("object", "furniture")).ok());
}

TEST(Taxonomy, RejectsAReplacementThatWouldMakeACycle) {
  Taxonomy t = smallTree();
  Status s = t.add(category("table", "desk"));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("cycle"), std::string::npos);
  Status self = t.add(category("table", "table"));
  EXPECT_FALSE(self.ok());
  EXPECT_EQ(t.parent("table"), "furniture");  // unchanged
}

TEST(Taxonomy, ReplacingACategoryMovesItAndItsSynonyms) {
  Taxonomy t = smallTree();
  ASSERT_TRUE(t.add(category("desk", "furniture", {"bureau"})).ok());
  EXPECT_EQ(t.parent("desk"), "furniture");
  EXPECT_EQ(t.resolve("bureau"), "desk");
  EXPECT_FALSE(t.resolve("writing desk"));
  EXPECT_EQ(t.size(), 7u);
}

TEST(Taxonomy, RejectsAWordThatWouldNameTwoCategories) {
  Taxonomy t = smallTree();
  Status taken_synonym = t.add(category("daybed", "seating", {"couch"}));
  ASSERT_FALSE(taken_synonym.ok());
  EXPECT_NE(taken_synonym.error().message.find("already names 'sofa'"), std::string::npos);
  EXPECT_FALSE(t.add(category("stool", "seating", {"desk"})).ok());  // a category's name
  EXPECT_FALSE(t.add(category("couch", "seating")).ok());            // a synonym as a name
  EXPECT_FALSE(t.contains("daybed"));
}

TEST(Taxonomy, StoresNamesLowerCase) {
  Taxonomy t = smallTree();
  ASSERT_TRUE(t.add(category("Desk Lamp", "Furniture", {"Reading Lamp"})).ok());
  EXPECT_TRUE(t.contains("desk lamp"));
  EXPECT_EQ(t.find("desk lamp")->name, "desk lamp");
  EXPECT_EQ(t.resolve("reading lamp"), "desk lamp");
}

}  // namespace
}  // namespace kb
