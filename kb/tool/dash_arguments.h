// '-' on the command lines of the tools (kb, kbuild, generate): a tool reads standard input or
// writes standard output for the few arguments where that makes sense (generate's text,
// `-o -`, `--script -`) and refuses '-' everywhere else with a message naming the option,
// rather than making a file or folder named '-'. Header-only, for the tools' mains (CLI11 is
// the tools' own dependency; no library includes this).
#pragma once

#include <CLI/CLI.hpp>
#include <iostream>
#include <iterator>
#include <set>
#include <string>

namespace sceneseer_cli {

/// Adds to every option and positional of `app` and its subcommands that takes a value a
/// check refusing "-" (a bad-flags error: "--kb: '-' (standard input or output) does not work
/// here; give a file name"), except those named in `allowed`. A name is the option's first
/// long name or the positional's name, prefixed by the subcommand's name and a space inside
/// a subcommand: {"text", "--out", "parse text", "edit --script"}.
inline void refuseDash(CLI::App& app, const std::set<std::string>& allowed,
                       const std::string& prefix = "") {
  const CLI::Validator no_dash(
      [](std::string& value) {
        return value == "-"
                   ? std::string(
                         "'-' (standard input or output) does not work here; give a file name")
                   : std::string();
      },
      "", "no '-'");
  for (CLI::Option* option : app.get_options()) {
    if (option->get_type_size_max() == 0) continue;  // a flag
    if (allowed.count(prefix + option->get_name())) continue;
    option->check(no_dash);
  }
  for (CLI::App* sub : app.get_subcommands({}))
    refuseDash(*sub, allowed, prefix + sub->get_name() + " ");
}

/// All of standard input (for an argument given as '-').
inline std::string readStandardInput() {
  return std::string(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
}

}  // namespace sceneseer_cli
