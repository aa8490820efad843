// The regression set: every sentence of tests/data/parser_regression.jsonl and
// parser_regression_more.jsonl with its expected summary (generate::summarize) or expected
// error. Fails on any case not marked "known_limit"; prints the share exactly right over all
// cases. And the coverage set, tests/data/parser_coverage.jsonl: sentences without expectations,
// never used to develop the parser, only to measure how many it understands fully.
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

// The lines of the regression files, each with its file and line number for messages.
struct Case {
  std::string where;
  nlohmann::json entry;
};

std::vector<Case> readCases(const std::vector<std::string>& names) {
  std::vector<Case> cases;
  for (const std::string& name : names) {
    const std::string path = std::string(SCENESEER_TEST_DATA_DIR) + "/" + name;
    std::ifstream in(path);
    EXPECT_TRUE(in) << "cannot read " << path;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      if (line.empty()) continue;
      auto entry = nlohmann::json::parse(line, nullptr, false);
      EXPECT_FALSE(entry.is_discarded()) << path << ":" << number << ": not JSON";
      if (!entry.is_discarded()) cases.push_back({name + ":" + std::to_string(number), std::move(entry)});
    }
  }
  return cases;
}

const std::vector<std::string> kRegressionFiles = {"parser_regression.jsonl", "parser_regression_more.jsonl"};

// Issue 15's target for the coverage share (95.7% when the set was written).
constexpr int kCoverageFloorPercent = 95;

}  // namespace

TEST(ParserRegression, EveryCaseParsesAsExpected) {
  int total = 0, right = 0, known_limits_failing = 0;
  for (const Case& c : readCases(kRegressionFiles)) {
    const nlohmann::json& entry = c.entry;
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
  EXPECT_GE(total, 600);
  EXPECT_GE(right * 100, total * 95) << "below 95% exactly right";
}

// Every noun phrase that names a thing ends in the template (or an operation) or in a warning
// that names it: no object is dropped without a word.
TEST(ParserRegression, EveryMentionEndsInTheSceneOrInAWarning) {
  int mentions = 0;
  for (const Case& c : readCases(kRegressionFiles)) {
    const nlohmann::json& entry = c.entry;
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

// The coverage set: the share of sentences read in full, every mention placed in the scene or
// an operation and no word "not understood" (style words about the room are not misreadings).
// Measured, never developed against.
TEST(ParserCoverage, ShareOfHeldOutSentencesUnderstoodInFull) {
  int total = 0, full = 0;
  std::string misses;
  for (const Case& c : readCases({"parser_coverage.jsonl"})) {
    const std::string text = c.entry.at("text");
    ++total;
    auto parsed = generate_test::parser().parse(text);
    bool ok = parsed.ok();
    if (ok) {
      for (const auto& m : parsed->mentions) ok = ok && !m.object_id.empty();
      for (const auto& u : parsed->unused) ok = ok && u.reason.find("does not use") != std::string::npos;
    }
    full += ok ? 1 : 0;
    if (!ok) misses += "\n  " + c.entry.value("id", "") + " " + text;
  }
  std::printf("[ share ] parser coverage: %d of %d held-out sentences understood in full (%.1f%%)\n", full,
              total, total ? 100.0 * full / total : 0.0);
  std::printf("[ misses ]%s\n", misses.c_str());
  EXPECT_GE(total, 300);
  EXPECT_GE(full * 100, total * kCoverageFloorPercent) << "coverage fell below its floor";
}
