// generate: the thin tool over the generate library.
//   generate "TEXT" -o DIR    the main job: a scene from a description (scene.json, scene.glb,
//                             preview.png in DIR; --samples K writes K alternatives; TEXT '-'
//                             reads standard input, -o - writes the scene JSON to stdout;
//                             --json prints what was written and the objects as JSON)
//   generate parse "TEXT"     the scene template or operations the text states
//   generate eval CASES.jsonl... the metrics tables of ../shared/design/metrics.md
//   generate check SCENE.json the plausibility figures of one scene, every offence in words
//   generate edit SCENE.json  edit a scene with commands (edit_command.h, docs/editing.md)
//   generate serve            the studio: page and JSON API (serve_command.h, docs/api.md)
// Exit codes: 0 done (check: no defect); 1 the KB or lexicon could not be loaded, or files could not be
// written; 2 bad flags; 3 the text could not be used (the message says which words and why);
// 4 check found defects.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "dash_arguments.h"
#include "edit_command.h"
#include "judge_commands.h"
#include "serve_command.h"
#include "generate/evaluation.h"
#include "generate/generator.h"
#include "generate/lexicon.h"
#include "generate/imperatives.h"
#include "generate/parse_output.h"
#include "generate/scene_json.h"
#include "kb/taxonomy_file.h"
#include "generate/text_parser.h"
#include "kb/default_paths.h"
#include "kb/knowledge_base.h"
#include "kb/utf8.h"

namespace {

struct ParseSettings {
  std::string text;
  std::string kb_path;
  std::string taxonomy_path;
  bool json = false;
  bool summary = false;
  bool no_syntax = false;
  bool description = false;
};

int runParse(const ParseSettings& settings) {
  // The taxonomy: --taxonomy, else the KB (--kb or the default), else data/taxonomy.tsv.
  kb::Taxonomy taxonomy;
  std::string kb_path = settings.kb_path.empty() ? kb::defaultKbPath() : settings.kb_path;
  if (!settings.taxonomy_path.empty()) {
    auto loaded = kb::loadTaxonomyFile(settings.taxonomy_path);
    if (!loaded) {
      std::fprintf(stderr, "generate: %s\n", loaded.error().message.c_str());
      return 1;
    }
    taxonomy = std::move(*loaded);
  } else if (!settings.kb_path.empty() || std::filesystem::exists(kb_path)) {
    auto opened = kb::KnowledgeBase::open(kb_path);
    if (!opened) {
      std::fprintf(stderr, "generate: %s\n", opened.error().message.c_str());
      return 1;
    }
    taxonomy = (*opened)->taxonomy();
  } else {
    const std::string tsv = kb::dataDir() + "/taxonomy.tsv";
    auto loaded = kb::loadTaxonomyFile(tsv);
    if (!loaded) {
      std::fprintf(stderr, "generate: no KB at %s and %s\n", kb_path.c_str(), loaded.error().message.c_str());
      return 1;
    }
    taxonomy = std::move(*loaded);
  }
  auto lexicon = generate::makeStandardLexicon(taxonomy, generate::defaultLexiconPaths());
  if (!lexicon) {
    std::fprintf(stderr, "generate: %s\n", lexicon.error().message.c_str());
    return 1;
  }
  generate::TextParser parser(**lexicon, generate::ParserOptions{!settings.no_syntax});
  auto parsed = parser.parse(settings.text);
  if (!parsed) {
    if (settings.json) {
      std::cout << "{\"error\": " << '"';
      for (char c : parsed.error().message) {
        if (c == '"' || c == '\\') std::cout << '\\';
        std::cout << c;
      }
      std::cout << "\"}\n";
    }
    std::fprintf(stderr, "generate: %s\n", parsed.error().message.c_str());
    return 3;
  }
  if (settings.description) *parsed = generate::foldOperations(std::move(*parsed));
  if (settings.summary) {
    std::cout << generate::summarize(*parsed) << "\n";
  } else if (settings.json) {
    std::cout << generate::toJson(*parsed) << "\n";
  } else {
    std::cout << generate::toText(*parsed);
  }
  return 0;
}

struct GenerateSettings {
  std::string text;
  std::string out_dir = "out";
  std::string kb_path;
  std::string condition = "full";
  long long seed = 1;
  int samples = 1;
  bool no_preview = false;
  bool quiet = false;
  bool json = false;  ///< Print {"scenes": [...]} (what was written, the objects) on stdout.
};

// One generated scene for --json: the sample, its seed, the objects and the files written.
nlohmann::json sceneReport(const generate::Scene& scene, int sample, long long seed, const std::string& condition,
                           const std::vector<std::string>& box_warnings, const std::vector<std::string>& written) {
  nlohmann::json objects = nlohmann::json::array();
  for (const auto& o : scene.objects) {
    objects.push_back({{"id", o.id}, {"category", o.category}, {"model_id", o.model_id},
                       {"support_parent", o.support_parent}});
  }
  std::vector<std::string> warnings = scene.warnings;
  warnings.insert(warnings.end(), box_warnings.begin(), box_warnings.end());
  return {{"sample", sample},     {"seed", seed},         {"condition", condition},
          {"scene_type", scene.scene_type}, {"objects", objects}, {"warnings", warnings},
          {"written", written}};
}

void printScene(const generate::Scene& scene, int sample, long long seed, const std::string& condition,
                const std::vector<std::string>& box_warnings, const std::vector<std::string>& written) {
  std::printf("scene %d: %zu objects, scene type %s (seed %lld, condition %s)\n", sample, scene.objects.size(),
              scene.scene_type.c_str(), seed, condition.c_str());
  for (const auto& o : scene.objects) {
    std::printf("  %-18s %-40s on %s\n", o.id.c_str(), o.model_id.empty() ? "(stand-in box)" : o.model_id.c_str(),
                o.support_parent.c_str());
  }
  for (const std::string& w : scene.warnings) std::printf("  warning: %s\n", w.c_str());
  for (const std::string& w : box_warnings) std::printf("  warning: %s\n", w.c_str());
  for (const std::string& path : written) std::printf("  wrote %s\n", path.c_str());
}

// A failure of `generate TEXT`: on stderr, and with --json also {"error": ...} on stdout.
int fail(const GenerateSettings& settings, const std::string& message, int code) {
  if (settings.json) {
    std::cout << nlohmann::json{{"error", message}}.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace)
              << "\n";
  }
  std::fprintf(stderr, "generate: %s\n", message.c_str());
  return code;
}

// `-o -` writes the one scene's JSON to stdout (no GLB or preview), so it takes no --samples
// or --json, which would share stdout.
int checkStdoutUse(const GenerateSettings& settings) {
  if (settings.out_dir != "-") return 0;
  if (settings.samples > 1 || settings.json) {
    std::fprintf(stderr, "generate: -o - writes one scene's JSON to standard output; it does not go with %s "
                 "(give a folder instead)\n", settings.json ? "--json" : "--samples");
    return 2;
  }
  return 0;
}

int runGenerate(GenerateSettings settings) {
  if (int code = checkStdoutUse(settings)) return code;
  auto condition = generate::conditionFromName(settings.condition);
  if (!condition) {
    std::fprintf(stderr, "generate: unknown condition '%s' (basic, +sup, +sup+spat, +sup+prior, full, full+infer)\n",
                 settings.condition.c_str());
    return 2;
  }
  // The KB the user chose (or the default; the error says how to build one) and its lexicon.
  if (settings.kb_path.empty()) settings.kb_path = kb::defaultKbPath();
  auto opened = kb::KnowledgeBase::open(settings.kb_path);
  if (!opened) return fail(settings, opened.error().message, 1);
  std::unique_ptr<kb::KnowledgeBase> kb = std::move(opened).value();
  auto lexicon = generate::makeStandardLexicon(kb->taxonomy(), generate::defaultLexiconPaths());
  if (!lexicon) return fail(settings, lexicon.error().message, 1);
  generate::TextParser parser(**lexicon);
  auto parsed = parser.parse(settings.text);
  if (!parsed) return fail(settings, parsed.error().message, 3);
  nlohmann::json reports = nlohmann::json::array();
  for (int k = 0; k < std::max(1, settings.samples); ++k) {
    generate::GenerateOptions options;
    options.condition = *condition;
    options.seed = settings.seed + k;
    options.kb_label = settings.kb_path;
    auto scene = generate::generateScene(*parsed, settings.text, *kb, options);
    if (!scene) return fail(settings, scene.error().message, 3);
    if (settings.out_dir == "-") {
      std::cout << generate::sceneToJson(*scene) << "\n";
      if (!settings.quiet) {
        for (const std::string& w : scene->warnings) std::fprintf(stderr, "generate: warning: %s\n", w.c_str());
      }
      continue;
    }
    generate::OutputOptions out;
    out.png = !settings.no_preview;
    std::vector<std::string> box_warnings;
    out.warnings = &box_warnings;
    if (settings.samples > 1) out.stem = "scene-" + std::to_string(k + 1);
    auto written = generate::writeSceneOutputs(*scene, *kb, settings.out_dir, out);
    if (!written) return fail(settings, written.error().message, 1);
    if (settings.json)
      reports.push_back(sceneReport(*scene, k + 1, options.seed, settings.condition, box_warnings, *written));
    else if (!settings.quiet)
      printScene(*scene, k + 1, options.seed, settings.condition, box_warnings, *written);
  }
  if (settings.json) {
    std::cout << nlohmann::json{{"scenes", reports}}.dump(2, ' ', false, nlohmann::json::error_handler_t::replace)
              << "\n";
  }
  return 0;
}

// A text argument of '-' is replaced by standard input (trailing newlines dropped), checked as
// UTF-8. Returns 0, or the exit code after saying what is wrong.
int readTextFromStdin(std::string& text) {
  if (text != "-") return 0;
  text = sceneseer_cli::readStandardInput();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  if (kb::Status s = kb::checkUtf8(text, "the text on standard input"); !s) {
    std::fprintf(stderr, "generate: %s\n", s.error().message.c_str());
    return 2;
  }
  if (text.empty()) {
    std::fprintf(stderr, "generate: the text on standard input is empty\n");
    return 2;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"generate: 3D scenes from text"};
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", kb::versionText("generate"), "Print the version, the data folder and the default KB");
  app.footer(kb::defaultKbHelp());
  GenerateSettings gen;
  app.add_option("text", gen.text, "A description, e.g. \"There is a dining table with a cake.\" ('-': read standard input)");
  app.add_option("-o,--out", gen.out_dir, "Output folder ('-': the scene JSON on standard output, no GLB or preview)")->capture_default_str();
  app.add_option("--kb", gen.kb_path, "KB file");
  app.add_option("--seed", gen.seed, "Random seed")->capture_default_str();
  app.add_option("--condition", gen.condition, "basic, +sup, +sup+spat, +sup+prior, full, full+infer")->capture_default_str();
  app.add_option("--samples", gen.samples, "Write K alternative scenes (scene-1.json ...)")->capture_default_str();
  app.add_flag("--no-preview", gen.no_preview, "Do not render preview.png");
  app.add_flag("--quiet,-q", gen.quiet, "Print nothing on success");
  app.add_flag("--json", gen.json, "Print what was written and the objects as JSON");
  EvalSettings eval;
  CLI::App* eval_command = app.add_subcommand("eval", "Run gold cases and print the metrics table");
  eval_command->add_option("cases", eval.cases, "Gold files in JSON Lines (../shared/eval/dev.jsonl ...)")->required();
  eval_command->add_option("--kb", eval.kb_path, "KB file");
  eval_command->add_option("--condition", eval.condition, "A condition or 'all'")->capture_default_str();
  eval_command->add_option("--out", eval.out_dir, "Keep every case's scene files here");
  eval_command->add_option("--seed", eval.seed, "Random seed")->capture_default_str();
  eval_command->add_flag("--json", eval.json, "Print the JSON report");
  eval_command->add_flag("--previews", eval.previews, "Render previews of kept scenes");
  eval_command->add_option("--report", eval.report_dir, "Write an HTML report (index.html, previews) into this folder");
  eval_command->add_option("--baseline", eval.baseline, "Fail (exit 5) when a figure is worse than this baseline");
  eval_command->add_option("--tolerance", eval.tolerance, "Allowed drop below the baseline")->capture_default_str();
  eval_command->add_option("--write-baseline", eval.write_baseline, "Record this run's figures as a baseline");
  CheckSettings check;
  CLI::App* check_command = app.add_subcommand("check", "Judge one scene: collisions, support, walls, sizes, floor");
  check_command->add_option("scene", check.scene_path, "The scene JSON")->required();
  check_command->add_option("--kb", check.kb_path, "KB file");
  check_command->add_flag("--json", check.json, "Print JSON");
  ParseSettings parse;
  CLI::App* parse_command = app.add_subcommand("parse", "Parse a description or edit command and print what it states");
  parse_command->add_option("text", parse.text, "The text (quote it; '-': read standard input)")->required();
  parse_command->add_flag("--json", parse.json, "Print JSON (schema/template.schema.json)");
  parse_command->add_flag("--summary", parse.summary, "Print the one-line summary of the regression set");
  parse_command->add_option("--kb", parse.kb_path, "KB whose taxonomy names the categories (default: $SCENESEER_KB or the built KB)");
  parse_command->add_option("--taxonomy", parse.taxonomy_path, "Use a taxonomy TSV instead of a KB");
  parse_command->add_flag("--no-syntax", parse.no_syntax, "Do not use Link Grammar (lexicon and WordNet only)");
  parse_command->add_flag("--description", parse.description,
                          "Read commands as a description, as `generate TEXT` does (\"put a lamp on the desk\")");
  EditSettings edit;
  CLI::App* edit_command = app.add_subcommand("edit", "Edit a scene with text commands (a prompt, or --script/--command)");
  edit_command->add_option("scene", edit.scene_path, "The scene JSON to edit")->required();
  edit_command->add_option("--kb", edit.kb_path, "KB file");
  edit_command->add_option("--script", edit.script_path, "Apply the commands of this file, one a line ('-': standard input)");
  edit_command->add_option("--command", edit.commands, "Apply this command (repeatable)");
  edit_command->add_flag("--json", edit.json, "Print one JSON object per step");
  edit_command->add_flag("--preview", edit.preview, "Rewrite the PNG preview after each command");
  edit_command->add_option("--seed", edit.seed, "Random seed of the session")->capture_default_str();
  if (kb::Status s = kb::checkArgumentsUtf8(argc, argv); !s) {
    std::fprintf(stderr, "generate: %s\n", s.error().message.c_str());
    return 2;
  }
  ServeSettings serve;
  CLI::App* serve_command = app.add_subcommand("serve", "The studio: a web page and JSON API to make and edit scenes (docs/api.md)");
  serve_command->add_option("--kb", serve.kb_path, "KB file");
  serve_command->add_option("--host", serve.host, "Address to listen on (anything but loopback is warned about)")->capture_default_str();
  serve_command->add_option("--port", serve.port, "Port (0: any free one, printed)")->capture_default_str();
  serve_command->add_option("--scenes", serve.scenes_dir, "Folder the scenes and their journals are kept in")->capture_default_str();
  serve_command->add_option("--page", serve.page_dir, "Folder of the built page (default: the build's, or $SCENESEER_STUDIO_PAGE)");
  serve_command->add_option("--engines", serve.engines, "KB connections, so many commands run at once")->capture_default_str();
  serve_command->add_option("--threads", serve.threads, "Requests served at once")->capture_default_str();
  serve_command->add_option("--rate", serve.rate, "Requests per second per client (0: no limit)")->capture_default_str();
  serve_command->add_option("--heavy-rate", serve.heavy_rate, "Generated samples and previews per second per client (0: no limit)")->capture_default_str();
  serve_command->add_flag("--quiet,-q", serve.quiet, "Print only the address line");
  // '-' is standard input or output only for the text, -o and --script.
  sceneseer_cli::refuseDash(app, {"text", "--out", "parse text", "edit --script"});
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (*parse_command) {
    if (int code = readTextFromStdin(parse.text); code != 0) return code;
    return runParse(parse);
  }
  if (*eval_command) return runEval(eval);
  if (*check_command) return runCheck(check);
  if (*edit_command) return runEdit(edit);
  if (*serve_command) return runServe(serve);
  if (gen.text.empty()) {
    std::fprintf(stderr, "generate: give a description, e.g. generate \"There is a desk with a lamp.\" -o out/\n%s",
                 app.help().c_str());
    return 2;
  }
  if (int code = readTextFromStdin(gen.text); code != 0) return code;
  return runGenerate(gen);
}
