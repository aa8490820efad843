// The regression set: every sentence of tests/data/parser_regression.jsonl with its expected
// summary (generate::summarize) or expected error. Fails on any case not marked
// "known_limit"; prints the share exactly right over all cases.
#include <gtest/gtest.h>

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
      ok = actual.rfind("ERROR: ", 0) == 0 && actual.find(entry["expect_error"].get<std::string>()) != std::string::npos;
    } else {
      expected_text = entry["expect"].dump();
      const auto got = nlohmann::json::parse(actual, nullptr, false);
      ok = !got.is_discarded() && sorted(got) == sorted(entry["expect"]);
    }
    ++total;
    if (ok) {
      ++right;
      if (known_limit) std::printf("[ note ] %s now parses right; drop its known_limit mark\n", entry.value("id", "").c_str());
    } else if (known_limit) {
      ++known_limits_failing;
    } else {
      ADD_FAILURE() << entry.value("id", "") << " \"" << text << "\"\n  expected: " << expected_text
                    << "\n  actual:   " << actual;
    }
  }
  std::printf("[ share ] parser regression: %d of %d exactly right (%.1f%%); %d known limits\n", right, total,
              total ? 100.0 * right / total : 0.0, known_limits_failing);
  EXPECT_GE(total, 150);
  EXPECT_GE(right * 100, total * 95) << "below 95% exactly right";
}
