// generate: the thin tool over the generate library. `generate parse "TEXT"` prints the
// scene template or operations the text states (human-readable, or --json per
// schema/template.schema.json). Exit codes: 0 parsed; 1 the lexicon could not be loaded;
// 2 bad flags; 3 the text could not be parsed (the message says which words and why).
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <iostream>

#include "generate/lexicon.h"
#include "generate/parse_output.h"
#include "generate/taxonomy_tsv.h"
#include "generate/text_parser.h"
#include "kb/default_paths.h"
#include "kb/knowledge_base.h"

namespace {

struct ParseSettings {
  std::string text;
  std::string kb_path;
  std::string taxonomy_path;
  bool json = false;
  bool summary = false;
  bool no_syntax = false;
};

int runParse(const ParseSettings& settings) {
  // The taxonomy: --taxonomy, else the KB (--kb or the default), else data/taxonomy.tsv.
  kb::Taxonomy taxonomy;
  std::string kb_path = settings.kb_path.empty() ? kb::defaultKbPath() : settings.kb_path;
  if (!settings.taxonomy_path.empty()) {
    auto loaded = generate::readTaxonomyTsv(settings.taxonomy_path);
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
    auto loaded = generate::readTaxonomyTsv(tsv);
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
  if (settings.summary) {
    std::cout << generate::summarize(*parsed) << "\n";
  } else if (settings.json) {
    std::cout << generate::toJson(*parsed) << "\n";
  } else {
    std::cout << generate::toText(*parsed);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"generate: text to scene templates and operations"};
  app.require_subcommand(1);
  ParseSettings parse;
  CLI::App* parse_command = app.add_subcommand("parse", "Parse a description or edit command and print what it states");
  parse_command->add_option("text", parse.text, "The text (quote it)")->required();
  parse_command->add_flag("--json", parse.json, "Print JSON (schema/template.schema.json)");
  parse_command->add_flag("--summary", parse.summary, "Print the one-line summary of the regression set");
  parse_command->add_option("--kb", parse.kb_path, "KB whose taxonomy names the categories (default: $SCENESEER_KB or the built KB)");
  parse_command->add_option("--taxonomy", parse.taxonomy_path, "Use a taxonomy TSV instead of a KB");
  parse_command->add_flag("--no-syntax", parse.no_syntax, "Do not use Link Grammar (lexicon and WordNet only)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  if (*parse_command) return runParse(parse);
  return 2;
}
