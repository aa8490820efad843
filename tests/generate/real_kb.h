// The real KB for the editing tests: $SCENESEER_EDIT_KB or the default KB, built from the
// Sweet Home 3D catalogs (scripts/test.sh builds it). Opened once per test binary, with its
// lexicon and parser; tests that need it skip with the reason when it is absent.
#pragma once

#include <memory>
#include <string>

#include "generate/lexicon.h"
#include "generate/scene.h"
#include "generate/text_parser.h"
#include "kb/knowledge_base.h"

namespace kbtest {

struct RealKb {
  std::unique_ptr<kb::KnowledgeBase> kb;
  std::unique_ptr<generate::Lexicon> lexicon;
  std::unique_ptr<generate::TextParser> parser;
  std::string why_not;  ///< Why kb is null.
};

/// $SCENESEER_EDIT_KB, else the default KB path.
std::string realKbPath();
/// A KB at `path` with its lexicon and parser, or why_not saying why there is none.
RealKb* openRealKb(const std::string& path);
/// The shared real KB (never written).
RealKb& realKb();
/// A scene generated from `text` over the real KB (the test fails when it cannot be).
generate::Scene generated(const std::string& text, long long seed = 1);

}  // namespace kbtest

#define REQUIRE_REAL_KB()                                                              \
  do {                                                                                 \
    if (!kbtest::realKb().kb) GTEST_SKIP() << "SKIPPED: " << kbtest::realKb().why_not; \
  } while (0)
