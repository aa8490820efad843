// The shared lexicon and parser of the generate tests (see generate_fixture.h).
#include "generate_fixture.h"

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "generate/imperatives.h"
#include "generate/parse_output.h"
#include "kb/taxonomy_file.h"

namespace generate_test {

const generate::Lexicon& lexicon() {
  static std::unique_ptr<generate::Lexicon> instance = [] {
    const std::string data = SCENESEER_DATA_DIR;
    auto taxonomy = kb::loadTaxonomyFile(data + "/taxonomy.tsv");
    if (!taxonomy) {
      std::fprintf(stderr, "fixture: %s\n", taxonomy.error().message.c_str());
      std::abort();
    }
    auto made = generate::makeStandardLexicon(*taxonomy, generate::LexiconPaths{data, data + "/lexicon"});
    if (!made) {
      std::fprintf(stderr, "fixture: %s\n", made.error().message.c_str());
      std::abort();
    }
    return std::move(*made);
  }();
  return *instance;
}

const generate::TextParser& parser() {
  static generate::TextParser instance(lexicon());
  return instance;
}

std::string summary(const std::string& text) {
  auto parsed = parser().parse(text);
  if (!parsed) return "ERROR: " + parsed.error().message;
  return generate::summarize(*parsed);
}

std::string describedSummary(const std::string& text) {
  auto parsed = parser().parse(text);
  if (!parsed) return "ERROR: " + parsed.error().message;
  return generate::summarize(generate::foldOperations(std::move(*parsed)));
}

}  // namespace generate_test
