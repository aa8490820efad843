// `generate edit SCENE.json`: a prompt on a terminal (line_reader.h), plain lines from a pipe,
// or --script/--command (`--script -`: the script on standard input); each applied command is
// journaled, then the scene files are rewritten. Meta-commands: undo, redo, show, save AS, help,
// quit.
// Every line is checked as UTF-8 before it is used: a bad byte is reported with its position
// and the line is not applied.
#include "edit_command.h"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>

#include "generate/editor_session.h"
#include "generate/lexicon.h"
#include "generate/text_parser.h"
#include "kb/default_paths.h"
#include "kb/knowledge_base.h"
#include "kb/utf8.h"
#include "line_reader.h"

namespace {

const char* kHelp =
    "Commands (docs/command_language.md): select X, look at X, add a X [on Y], remove X,\n"
    "replace X with a Y, move X to the left / in front of Y / to the back of the room,\n"
    "enlarge X, shrink X.  Also: undo, redo, show, save AS.json, help, quit.\n";

void show(const generate::Editor& editor) {
  const generate::Scene& s = editor.scene();
  std::printf("%zu objects; selection:", s.objects.size());
  for (const std::string& id : editor.state().selection) std::printf(" %s", id.c_str());
  std::printf("\n");
  for (const generate::SceneObject& o : s.objects) {
    std::printf("  %-22s on %-18s at (%.2f, %.2f, %.2f) size %.2f x %.2f x %.2f\n", o.id.c_str(),
                o.support_parent.c_str(), o.position_m.x, o.position_m.y, o.position_m.z,
                o.size_m.x, o.size_m.y, o.size_m.z);
  }
}

void printStep(const generate::EditStep& step, bool json) {
  if (json) {
    std::printf("%s\n", generate::editStepJson(step).c_str());
    return;
  }
  for (const std::string& m : step.messages) std::printf("%s\n", m.c_str());
  auto list = [](const char* what, const std::vector<std::string>& ids) {
    if (ids.empty()) return;
    std::printf("  %s:", what);
    for (const std::string& id : ids) std::printf(" %s", id.c_str());
    std::printf("\n");
  };
  list("added", step.added);
  list("removed", step.removed);
  list("changed", step.changed);
}

// One line: a meta-command or an edit. Returns false when the line was not applied.
bool handle(generate::EditSession& session, const std::string& line, const EditSettings& settings,
            bool* quit) {
  if (kb::Status s = kb::checkUtf8(line, "the line"); !s) {
    if (settings.json)
      std::printf("%s\n", generate::editErrorJson(kb::printableUtf8(line), s.error().message).c_str());
    else
      std::printf("not done: %s\n", s.error().message.c_str());
    std::fflush(stdout);
    return false;
  }
  std::string word = line.substr(0, line.find(' '));
  if (line.empty()) return true;
  if (word == "quit" || word == "exit") {
    *quit = true;
    return true;
  }
  if (word == "help") {
    std::printf("%s", kHelp);
    return true;
  }
  if (word == "show") {
    show(session.editor());
    return true;
  }
  if (word == "save") {
    std::string path = line.size() > 5 ? line.substr(5) : "";
    if (path.empty()) {
      std::fprintf(stderr, "save AS.json: give a file name\n");
      return false;
    }
    auto written = session.saveAs(path);
    if (!written) {
      std::fprintf(stderr, "generate: %s\n", written.error().message.c_str());
      return false;
    }
    for (const std::string& p : *written) std::printf("wrote %s\n", p.c_str());
    return true;
  }
  auto step = session.apply(line);
  if (!step) {
    if (settings.json)
      std::printf("%s\n", generate::editErrorJson(line, step.error().message).c_str());
    else
      std::printf("not done: %s\n", step.error().message.c_str());
    std::fflush(stdout);
    return false;
  }
  printStep(*step, settings.json);
  std::fflush(stdout);
  return true;
}

// The prompt on a terminal (line_reader.h). A line with bytes that are not UTF-8 is refused
// with the position of the first one.
void readPrompted(generate::EditSession& session, const EditSettings& settings) {
  if (!lineEditing()) std::printf("(no line editing: built without readline)\n");
  bool quit = false;
  while (!quit) {
    std::optional<PromptLine> line = readPromptLine("edit> ");
    if (!line) break;
    if (line->bad_byte >= 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", line->bad_value);
      std::printf("not done: the line is not valid UTF-8: byte %ld (%s) starts no UTF-8 character; use UTF-8 text\n",
                  line->bad_byte + 1, hex);
      continue;
    }
    handle(session, line->text, settings, &quit);
  }
}

}  // namespace

int runEdit(EditSettings settings) {
  if (settings.kb_path.empty()) settings.kb_path = kb::defaultKbPath();
  auto opened = kb::KnowledgeBase::open(settings.kb_path);
  if (!opened) {
    std::fprintf(stderr, "generate: %s\n", opened.error().message.c_str());
    return 1;
  }
  auto kb = std::move(opened).value();
  auto lexicon = generate::makeStandardLexicon(kb->taxonomy(), generate::defaultLexiconPaths());
  if (!lexicon) {
    std::fprintf(stderr, "generate: %s\n", lexicon.error().message.c_str());
    return 1;
  }
  generate::TextParser parser(**lexicon);
  generate::SessionOptions options;
  options.preview = settings.preview;
  options.editor.seed = settings.seed;
  std::vector<std::string> notes;
  auto session = generate::EditSession::open(settings.scene_path, *kb, parser, options, &notes);
  if (!session) {
    std::fprintf(stderr, "generate: %s\n", session.error().message.c_str());
    return 1;
  }
  for (const std::string& n : notes) std::fprintf(stderr, "%s\n", n.c_str());

  std::vector<std::string> lines = settings.commands;
  if (!settings.script_path.empty()) {
    // --script - reads the commands from standard input.
    std::ifstream file;
    if (settings.script_path != "-") file.open(settings.script_path);
    std::istream& in = settings.script_path == "-" ? std::cin : file;
    if (!in) {
      std::fprintf(stderr, "generate: %s: cannot read the script\n", settings.script_path.c_str());
      return 1;
    }
    for (std::string line; std::getline(in, line);) {
      if (!line.empty() && line[0] != '#') lines.push_back(line);
    }
  }
  if (!settings.commands.empty() || !settings.script_path.empty()) {
    bool all = true, quit = false;
    for (const std::string& line : lines) {
      if (!settings.json) std::printf("> %s\n", kb::printableUtf8(line).c_str());
      all = handle(**session, line, settings, &quit) && all;
      if (quit) break;
    }
    return all ? 0 : 3;
  }
  // Interactive.
  std::printf("editing %s (%zu objects); type help for commands\n", settings.scene_path.c_str(),
              (*session)->editor().scene().objects.size());
  if (::isatty(STDIN_FILENO)) {
    readPrompted(**session, settings);
    return 0;
  }
  // A pipe: plain lines, no prompt.
  std::string line;
  bool quit = false;
  while (!quit && std::getline(std::cin, line)) handle(**session, line, settings, &quit);
  return 0;
}
