// `generate edit`: the interactive editor and its script mode (docs/editing.md).
#pragma once
#include <string>
#include <vector>

struct EditSettings {
  std::string scene_path;
  std::string kb_path;
  std::string script_path;
  std::vector<std::string> commands;
  bool json = false;
  bool preview = false;
  long long seed = 1;
};

/// Runs the edit subcommand. Exit codes: 0 every command applied; 1 the KB, lexicon or scene
/// could not be loaded or files not written; 3 some command was not applied (scripts go on).
int runEdit(EditSettings settings);
