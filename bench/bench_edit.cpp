// Time to apply one edit command (parse + resolution + layout of what changes + bookkeeping),
// preview rendering and file writing excluded, on a generated living room, in a session (the
// previous command's check of the scene is kept, as the editor keeps it). The KB is
// $SCENESEER_EDIT_KB or the default KB. Run with --benchmark_repetitions=9 for the median; the
// target is a median under 30 ms per command.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <memory>

#include "generate/editor.h"
#include "generate/generator.h"
#include "generate/lexicon.h"
#include "generate/text_parser.h"
#include "kb/default_paths.h"
#include "kb/knowledge_base.h"

namespace {

struct Setup {
  std::unique_ptr<kb::KnowledgeBase> kb;
  std::unique_ptr<generate::Lexicon> lexicon;
  std::unique_ptr<generate::TextParser> parser;
  generate::Scene scene;
};

[[noreturn]] void die(const std::string& message) {
  std::fprintf(stderr, "bench_edit: %s\n", message.c_str());
  std::exit(1);
}

const Setup& setup() {
  static Setup* s = [] {
    auto* out = new Setup;
    const char* env = std::getenv("SCENESEER_EDIT_KB");
    auto kb = kb::KnowledgeBase::open(env && *env ? env : kb::defaultKbPath());
    if (!kb) die(kb.error().message);
    out->kb = std::move(kb).value();
    auto lexicon =
        generate::makeStandardLexicon(out->kb->taxonomy(), generate::defaultLexiconPaths());
    if (!lexicon) die(lexicon.error().message);
    out->lexicon = std::move(lexicon).value();
    out->parser = std::make_unique<generate::TextParser>(*out->lexicon);
    const std::string text = "There is a living room with a sofa, a coffee table and a lamp.";
    auto parsed = out->parser->parse(text);
    if (!parsed) die(parsed.error().message);
    auto scene = generate::generateScene(*parsed, text, *out->kb, {});
    if (!scene) die(scene.error().message);
    out->scene = std::move(scene).value();
    return out;
  }();
  return *s;
}

void applyCommand(benchmark::State& state, const char* command) {
  const Setup& s = setup();
  {
    generate::Editor warm(*s.kb, *s.parser, s.scene);
    auto step = warm.apply(command);
    // A refusal is timed too (it is work done), but said, so that a figure is not misread.
    if (!step)
      std::fprintf(stderr, "bench_edit: refused: %s: %s\n", command, step.error().message.c_str());
  }
  for (auto _ : state) {
    state.PauseTiming();
    // As in a session: the command before this one judged the scene it left (a selection
    // does not, a camera move does).
    generate::Editor editor(*s.kb, *s.parser, s.scene);
    (void)editor.apply("look at the sofa");
    state.ResumeTiming();
    auto step = editor.apply(command);
    benchmark::DoNotOptimize(step);
  }
}

BENCHMARK_CAPTURE(applyCommand, add_rug, "add a rug")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(applyCommand, move_left, "move the sofa to the left")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(applyCommand, move_in_front, "move the lamp in front of the sofa")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(applyCommand, enlarge, "enlarge the lamp")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(applyCommand, replace, "replace the coffee table with a dining table")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(applyCommand, remove, "remove the lamp")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(applyCommand, look_at, "look at the sofa")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(applyCommand, rotate, "rotate the coffee table by 90 degrees")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(applyCommand, face, "turn the sofa to face the lamp")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(applyCommand, recolour, "paint the sofa blue")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(applyCommand, centre, "move the coffee table to the middle of the room")
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(applyCommand, two_commands, "add a rug and move the sofa to the left")
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
