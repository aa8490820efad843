// A room type alone ("a cozy bedroom") gives a furnished room: inferPlan chooses the objects
// from the KB's occurrence and count statistics for that type and says what it chose and why
// (issue 15). The KB is written by the test through SQL.
#include <gtest/gtest.h>

#include <random>

#include "generate/inference.h"
#include "generate_fixture.h"
#include "kb/kb_fixture.h"
#include "kb/knowledge_base.h"
#include "kb/sqlite_db.h"

namespace {

// Six bedroom scenes: a bed in all, two nightstands in five, a desk in one.
std::unique_ptr<kb::KnowledgeBase> bedroomKb(const kbtest::TempDir& dir) {
  const std::string path = (dir.path() / "rooms.kb").string();
  kbtest::writeFixtureKb(path,
                         {{"object", ""},
                          {"furniture", "object"},
                          {"bed", "furniture"},
                          {"nightstand", "furniture"},
                          {"desk", "furniture"}},
                         {});
  {
    auto db = kb::Database::open(path, kb::Database::Mode::Create);
    EXPECT_TRUE(db.ok());
    EXPECT_TRUE((*db)
                    ->exec("INSERT INTO scene_types VALUES ('bedroom', 6);"
                           "INSERT INTO occurrence VALUES ('bedroom', 'bed', 6, 6), ('bedroom', "
                           "'nightstand', 5, 10),"
                           " ('bedroom', 'desk', 1, 1);"
                           "INSERT INTO object_counts VALUES ('bedroom', 'bed', 1, 6), ('bedroom', "
                           "'nightstand', 2, 5),"
                           " ('bedroom', 'desk', 1, 1);")
                    .ok());
  }
  auto kb = kb::KnowledgeBase::open(path);
  EXPECT_TRUE(kb.ok()) << kb.error().message;
  return kb.ok() ? std::move(kb).value() : nullptr;
}

int count(const generate::ScenePlan& plan, const std::string& category) {
  int n = 0;
  for (const auto& o : plan.objects) n += o.category == category;
  return n;
}

}  // namespace

TEST(RoomFurnishing, ARoomTypeAloneGetsTheTypesCommonObjectsWithTheirUsualCounts) {
  kbtest::TempDir dir;
  auto kb = bedroomKb(dir);
  ASSERT_TRUE(kb);
  generate::SceneTemplate room;
  room.scene_type = "bedroom";
  std::mt19937_64 rng(1);
  auto plan =
      generate::inferPlan(room, *kb, generate::InferenceOptions{generate::Condition::Basic}, rng);
  ASSERT_TRUE(plan.ok()) << plan.error().message;
  EXPECT_EQ(count(*plan, "bed"), 1);
  EXPECT_EQ(count(*plan, "nightstand"), 2);
  EXPECT_EQ(count(*plan, "desk"), 0);  // in one bedroom of six: below the threshold
  ASSERT_FALSE(plan->warnings.empty());
  EXPECT_NE(plan->warnings.front().find("bed (100%), 2 nightstand (83%)"), std::string::npos)
      << plan->warnings.front();
  EXPECT_NE(plan->warnings.front().find("6 bedroom scenes"), std::string::npos)
      << plan->warnings.front();
}

TEST(RoomFurnishing, ATypeTheKbLacksIsFurnishedAsTheNearestItHasAndSaysSo) {
  kbtest::TempDir dir;
  auto kb = bedroomKb(dir);
  ASSERT_TRUE(kb);
  generate::SceneTemplate room;
  room.scene_type = "hallway";
  std::mt19937_64 rng(1);
  auto plan = generate::inferPlan(room, *kb, generate::InferenceOptions{}, rng);
  ASSERT_TRUE(plan.ok());
  EXPECT_EQ(count(*plan, "bed"), 1);
  EXPECT_EQ(plan->scene_type, "hallway");
  ASSERT_FALSE(plan->warnings.empty());
  EXPECT_NE(plan->warnings.front().find("no hallway scenes"), std::string::npos)
      << plan->warnings.front();
}

TEST(RoomFurnishing, AStatedObjectMeansNoFurnishing) {
  kbtest::TempDir dir;
  auto kb = bedroomKb(dir);
  ASSERT_TRUE(kb);
  generate::SceneTemplate room;
  room.scene_type = "bedroom";
  room.objects.push_back(generate::ObjectSpec{"o1", "desk", "desk"});
  std::mt19937_64 rng(1);
  auto plan =
      generate::inferPlan(room, *kb, generate::InferenceOptions{generate::Condition::Basic}, rng);
  ASSERT_TRUE(plan.ok());
  EXPECT_EQ(plan->objects.size(), 1u);
}

TEST(RoomFurnishing, StyleWordsOfTheRoomAreReportedNotFatal) {
  auto parsed = generate_test::parser().parse("A cozy bedroom");
  ASSERT_TRUE(parsed) << parsed.error().message;
  EXPECT_EQ(parsed->scene.scene_type, "bedroom");
  ASSERT_EQ(parsed->unused.size(), 1u);
  EXPECT_EQ(parsed->unused[0].word, "cozy");
  EXPECT_EQ(generate_test::summary("a waiting room"), R"j({"scene":"living room"})j");
  EXPECT_EQ(generate_test::summary("a living room"), R"j({"scene":"living room"})j");
}
