// Opening KB files: the schema version check and the errors a user sees.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "kb/kb_fixture.h"
#include "kb/knowledge_base.h"
#include "kb/schema.h"
#include "kb/sqlite_db.h"

namespace {

TEST(KbSchema, UserVersionInSchemaFileMatchesCompiledVersion) {
  std::ifstream in(std::string(SCENESEER_SCHEMA_DIR) + "/kb.sql");
  ASSERT_TRUE(in) << "cannot read schema/kb.sql";
  std::stringstream text;
  text << in.rdbuf();
  std::smatch match;
  std::string sql = text.str();
  ASSERT_TRUE(std::regex_search(sql, match, std::regex(R"(PRAGMA user_version\s*=\s*(\d+))")));
  EXPECT_EQ(std::stoi(match[1]), kb::kSchemaVersion);
  EXPECT_EQ(sql, std::string(kb::schemaSql()));
}

TEST(KnowledgeBase, RefusesAnotherSchemaVersionWithAClearMessage) {
  kbtest::TempDir dir;
  const std::string path = (dir.path() / "old.kb").string();
  {
    auto db = kb::Database::open(path, kb::Database::Mode::Create);
    ASSERT_TRUE(db.ok());
    ASSERT_TRUE((*db)->exec("CREATE TABLE t(x); PRAGMA user_version = 99;").ok());
  }
  auto opened = kb::KnowledgeBase::open(path);
  ASSERT_FALSE(opened.ok());
  const std::string& message = opened.error().message;
  EXPECT_NE(message.find("schema version 99"), std::string::npos) << message;
  EXPECT_NE(message.find("reads version " + std::to_string(kb::kSchemaVersion)), std::string::npos) << message;
  EXPECT_NE(message.find("rebuild"), std::string::npos) << message;
}

TEST(KnowledgeBase, MissingFileErrorNamesThePathAndTheRemedy) {
  auto opened = kb::KnowledgeBase::open("/nonexistent/dir/none.kb");
  ASSERT_FALSE(opened.ok());
  EXPECT_NE(opened.error().message.find("/nonexistent/dir/none.kb"), std::string::npos);
  EXPECT_NE(opened.error().message.find("kbuild models"), std::string::npos);
}

TEST(KnowledgeBase, RefusesAFileThatIsNotADatabase) {
  kbtest::TempDir dir;
  const std::string path = (dir.path() / "junk.kb").string();
  std::ofstream(path) << "this is not sqlite at all, just text that goes on for a while......";
  auto opened = kb::KnowledgeBase::open(path);
  ASSERT_FALSE(opened.ok());
  EXPECT_NE(opened.error().message.find(path), std::string::npos) << opened.error().message;
}

TEST(KnowledgeBase, ReadsTaxonomyAndModelsBack) {
  kbtest::TempDir dir;
  const std::string path = (dir.path() / "t.kb").string();
  kbtest::writeFixtureKb(path, {{"object", ""}, {"furniture", "object"}, {"table", "furniture"}},
                         {{"m1", "Table", "table", "[\"wood\"]", "[\"brown\"]", "[\"wood\"]"}});
  auto opened = kb::KnowledgeBase::open(path);
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  const kb::KnowledgeBase& kb = **opened;
  EXPECT_TRUE(kb.taxonomy().isA("table", "furniture"));
  auto m = kb.model("m1");
  ASSERT_TRUE(m.ok());
  ASSERT_TRUE(m->has_value());
  EXPECT_EQ(m->value().colours, std::vector<std::string>{"brown"});
  EXPECT_EQ(m->value().triangle_count, 12);
  auto none = kb.model("nope");
  ASSERT_TRUE(none.ok());
  EXPECT_FALSE(none->has_value());
  auto counts = kb.categoryCounts();
  ASSERT_TRUE(counts.ok());
  ASSERT_EQ(counts->size(), 3u);
  EXPECT_EQ(counts->front().name, "object");
  EXPECT_EQ(counts->front().total_models, 1);
}

}  // namespace
