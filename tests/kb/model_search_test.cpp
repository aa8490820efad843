// Model keyword search: category words rank real members of the category first.
#include <gtest/gtest.h>

#include "kb/kb_fixture.h"
#include "kb/knowledge_base.h"

namespace {

class ModelSearch : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = (dir_.path() / "s.kb").string();
    kbtest::writeFixtureKb(
        path_,
        {{"object", ""}, {"lighting", "object"}, {"lamp", "lighting"}, {"desk lamp", "lamp"},
         {"decoration", "object"}, {"painting", "decoration"}, {"furniture", "object"},
         {"table", "furniture"}},
        {{"art", "Wall lamp artwork lamp lamp", "painting"},
         {"lamp1", "Pedestal", "lamp", "[]", "[\"white\"]"},
         {"lamp2", "Desk lamp", "desk lamp", "[]", "[\"red\"]"},
         {"table1", "Lamp table", "table"},
         {"table2", "Oak table", "table", "[]", "[\"brown\"]", "[\"wood\"]"}});
    auto opened = kb::KnowledgeBase::open(path_);
    ASSERT_TRUE(opened.ok()) << opened.error().message;
    kb_ = std::move(opened).value();
  }
  std::vector<std::string> ids(const std::string& query) {
    auto hits = kb_->searchModels(query, 10);
    EXPECT_TRUE(hits.ok());
    std::vector<std::string> out;
    if (hits.ok()) for (const auto& h : hits.value()) out.push_back(h.model.id);
    return out;
  }
  kbtest::TempDir dir_;
  std::string path_;
  std::unique_ptr<kb::KnowledgeBase> kb_;
};

TEST_F(ModelSearch, LampFindsLampsBeforeLampLikeNames) {
  auto found = ids("lamp");
  ASSERT_GE(found.size(), 3u);
  // Both lamps (the category and its child) come before the painting and the table.
  EXPECT_TRUE((found[0] == "lamp1" && found[1] == "lamp2") || (found[0] == "lamp2" && found[1] == "lamp1"));
}

TEST_F(ModelSearch, ColourWordRanksTheRedLampFirst) {
  auto found = ids("red lamp");
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found[0], "lamp2");
}

TEST_F(ModelSearch, PluralQueryResolvesToCategory) {
  auto found = ids("tables");
  ASSERT_GE(found.size(), 2u);
  EXPECT_TRUE(found[0] == "table1" || found[0] == "table2");
}

TEST_F(ModelSearch, MaterialWordRefines) {
  auto found = ids("wooden table");
  ASSERT_FALSE(found.empty());
  // "wooden" is not the stored word "wood", so only the category decides; "wood table" must pick table2.
  auto wood = ids("wood table");
  ASSERT_FALSE(wood.empty());
  EXPECT_EQ(wood[0], "table2");
}

TEST_F(ModelSearch, QueryWithFtsSyntaxDoesNotFail) {
  auto hits = kb_->searchModels("lamp\" OR NEAR( * -", 5);
  ASSERT_TRUE(hits.ok()) << hits.error().message;
}

TEST_F(ModelSearch, NothingMatchesGivesEmptyList) {
  EXPECT_TRUE(ids("xylophone").empty());
  EXPECT_TRUE(ids("   ").empty());
}

}  // namespace
