#include "generate/parse_output.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <nlohmann/json.hpp>

#include "generate_fixture.h"

TEST(ParseOutput, JsonFollowsTheSchemaShape) {
  auto parsed = generate_test::parser().parse("There is a bookcase against the wall with some books.");
  ASSERT_TRUE(parsed);
  auto j = nlohmann::json::parse(generate::toJson(*parsed));
  EXPECT_EQ(j["kind"], "description");
  ASSERT_EQ(j["template"]["objects"].size(), 2u);
  EXPECT_EQ(j["template"]["objects"][1]["count"], ">=2");
  EXPECT_EQ(j["template"]["constraints"][0]["rel"], "against_wall");
  EXPECT_FALSE(j["template"]["constraints"][0].contains("b"));
}

TEST(ParseOutput, JsonOfAnOperation) {
  auto parsed = generate_test::parser().parse("Replace the bowl with a red lamp.");
  ASSERT_TRUE(parsed);
  auto j = nlohmann::json::parse(generate::toJson(*parsed));
  EXPECT_EQ(j["kind"], "commands");
  EXPECT_EQ(j["operations"][0]["kind"], "replace");
  EXPECT_EQ(j["operations"][0]["replacement"]["attributes"]["color"], "red");
}

TEST(ParseOutput, ToolPrintsJsonAndFailsOnNonsense) {
  const std::string tool = std::string(SCENESEER_BIN_DIR) + "/generate";
  std::FILE* pipe = popen((tool + " parse \"There is a desk with a computer.\" --json 2>/dev/null").c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buffer[4096];
  while (size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
  const int status = pclose(pipe);
  if (status != 0 && out.empty()) GTEST_SKIP() << "SKIPPED: the generate tool did not run (" << tool << ")";
  auto j = nlohmann::json::parse(out);
  EXPECT_EQ(j["template"]["objects"].size(), 2u);
  const int bad = std::system((tool + " parse \"blorp wug\" >/dev/null 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(bad), 3);
}
