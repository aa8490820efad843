// Parsing speed of the text parser (generate::TextParser) after the dictionaries are loaded
// once per process: a 15-word description, a 6-word command, and a 40-word two-sentence
// description. Run with --benchmark_repetitions=N to get the median; the target is a median
// under 5 ms for the 15-word sentence.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "generate/lexicon.h"
#include "kb/taxonomy_file.h"
#include "generate/text_parser.h"
#include "kb/default_paths.h"

namespace {

const generate::TextParser& parser() {
  static std::unique_ptr<generate::Lexicon> lexicon = [] {
    auto taxonomy = kb::loadTaxonomyFile(kb::dataDir() + "/taxonomy.tsv");
    if (!taxonomy) {
      std::fprintf(stderr, "bench_parser: %s\n", taxonomy.error().message.c_str());
      std::exit(1);
    }
    auto made = generate::makeStandardLexicon(*taxonomy, generate::defaultLexiconPaths());
    if (!made) {
      std::fprintf(stderr, "bench_parser: %s\n", made.error().message.c_str());
      std::exit(1);
    }
    return std::move(*made);
  }();
  static generate::TextParser instance(*lexicon);
  return instance;
}

void parseText(benchmark::State& state, const char* text) {
  const auto& p = parser();
  (void)p.parse(text);  // warm the caches (WordNet answers, Link Grammar's first parse)
  for (auto _ : state) {
    auto parsed = p.parse(text);
    benchmark::DoNotOptimize(parsed);
  }
}

// 15 words.
void BM_Parse15WordDescription(benchmark::State& state) {
  parseText(state, "There is a small wooden table with two glasses and a bottle of red wine.");
}
void BM_ParseCommand(benchmark::State& state) { parseText(state, "put a blue bowl on the dining table"); }
void BM_Parse40WordDescription(benchmark::State& state) {
  parseText(state,
            "A living room with a couch facing a TV and a rug in front of the couch. There is a coffee table in "
            "front of the sofa with a vase on it, and a lamp stands in the corner next to a plant.");
}

}  // namespace

BENCHMARK(BM_Parse15WordDescription)->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);
BENCHMARK(BM_ParseCommand)->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);
BENCHMARK(BM_Parse40WordDescription)->Unit(benchmark::kMillisecond)->Repetitions(9)->ReportAggregatesOnly(true);
BENCHMARK_MAIN();
