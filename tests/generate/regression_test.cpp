// The regression set: every sentence of tests/data/parser_regression.jsonl with its expected
// summary (generate::summarize) or expected error. Fails on any case not marked
// "known_limit"; prints the share exactly right over all cases.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "generate_fixture.h"

namespace {

nlohmann::json sorted(nlohmann::json j) {
  if (j.contains("relations")) std::sort(j["relations"].begin(), j["relations"].end());
  return j;
}

}  // namespace

TEST(ParserRegression, EveryCaseParsesAsExpected) {
  const std::string path = std::string(SCENESEER_TEST_DATA_DIR) + "/parser_regression.jsonl";
  std::ifstream in(path);
  ASSERT_TRUE(in) << "cannot read " << path;
  int total = 0, right = 0, known_limits_failing = 0;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) continue;
    const auto entry = nlohmann::json::parse(line, nullptr, false);
    ASSERT_FALSE(entry.is_discarded()) << path << ":" << number << ": not JSON";
    const std::string text = entry.at("text");
    const bool known_limit = entry.value("known_limit", false);
    const std::string actual = generate_test::summary(text);
    bool ok = false;
    std::string expected_text;
    if (entry.contains("expect_error")) {
      expected_text = "ERROR containing: " + entry["expect_error"].get<std::string>();
      ok = actual.rfind("ERROR: ", 0) == 0 &&
           actual.find(entry["expect_error"].get<std::string>()) != std::string::npos;
    } else {
      expected_text = entry["expect"].dump();
      const auto got = nlohmann::json::parse(actual, nullptr, false);
      ok = !got.is_discarded() && sorted(got) == sorted(entry["expect"]);
    }
    ++total;
    if (ok) {
      ++right;
      if (known_limit)
        std::printf("[ note ] %s now parses right; drop its known_limit mark\n",
                    entry.value("id", "").c_str());
    } else if (known_limit) {
      ++known_limits_failing;
    } else {
      ADD_FAILURE() << entry.value("id", "") << " \"" << text << "\"\n  expected: " << expected_text
                    << "\n  actual:   " << actual;
    }
  }
  std::printf("[ share ] parser regression: %d of %d exactly right (%.1f%%); %d known limits\n",
              right, total, total ? 100.0 * right / total : 0.0, known_limits_failing);
  EXPECT_GE(total, 150);
  EXPECT_GE(right * 100, total * 95) << "below 95% exactly right";
}

// Every noun phrase that names a thing ends in the template (or an operation) or in a warning
// that names it: no object is dropped without a word.
TEST(ParserRegression, EveryMentionEndsInTheSceneOrInAWarning) {
  const std::string path = std::string(SCENESEER_TEST_DATA_DIR) + "/parser_regression.jsonl";
  std::ifstream in(path);
  ASSERT_TRUE(in) << "cannot read " << path;
  std::string line;
  int mentions = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const auto entry = nlohmann::json::parse(line, nullptr, false);
    const std::string text = entry.at("text");
    auto parsed = generate_test::parser().parse(text);
    if (!parsed) continue;  // expected errors are checked by EveryCaseParsesAsExpected
    for (const auto& m : parsed->mentions) {
      ++mentions;
      if (!m.object_id.empty()) {
        EXPECT_NE(parsed->findObject(m.object_id), nullptr)
            << entry.value("id", "") << " \"" << text << "\": '" << m.words << "' -> "
            << m.object_id;
        continue;
      }
      const bool reported =
          std::any_of(parsed->unused.begin(), parsed->unused.end(), [&](const auto& u) {
            return u.sentence == m.sentence && u.position >= m.begin && u.position < m.end;
          });
      EXPECT_TRUE(reported) << entry.value("id", "") << " \"" << text << "\": '" << m.words
                            << "' is neither in the scene nor reported";
    }
  }
  EXPECT_GT(mentions, 300);
}
