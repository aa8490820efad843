// libFuzzer target for the text parser: any bytes as a text, parsed and written as JSON and
// text. Checks that parsing never crashes, never hangs (the caps of tokenizer.h bound the
// work), and that a success always has something in it. The lexicon is built once from
// data/ (kb::dataDir(), or $SCENESEER_DATA). Built by scripts/fuzz.sh
// (-DSCENESEER_BUILD_FUZZER=ON with clang).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "generate/lexicon.h"
#include "generate/parse_output.h"
#include "kb/taxonomy_file.h"
#include "generate/text_parser.h"
#include "kb/default_paths.h"

namespace {

const generate::TextParser& parser() {
  static std::unique_ptr<generate::Lexicon> lexicon = [] {
    auto taxonomy = kb::loadTaxonomyFile(kb::dataDir() + "/taxonomy.tsv");
    if (!taxonomy) {
      std::fprintf(stderr, "parser_fuzzer: %s\n", taxonomy.error().message.c_str());
      std::abort();
    }
    auto made = generate::makeStandardLexicon(*taxonomy, generate::defaultLexiconPaths());
    if (!made) {
      std::fprintf(stderr, "parser_fuzzer: %s\n", made.error().message.c_str());
      std::abort();
    }
    return std::move(*made);
  }();
  static generate::TextParser instance(*lexicon);
  return instance;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto parsed = parser().parse(text);
  if (parsed) {
    if (parsed->scene.objects.empty() && parsed->scene.scene_type.empty() && parsed->operations.empty()) std::abort();
    const std::string json = generate::toJson(*parsed);
    const std::string lines = generate::toText(*parsed);
    const std::string summary = generate::summarize(*parsed);
    if (json.empty() || summary.empty()) std::abort();
  } else if (parsed.error().message.empty()) {
    std::abort();
  }
  return 0;
}
