// `kbuild models --json` and `kbuild build --json`: the summaries the tool prints, as one JSON
// object on stdout for scripts (the counts, the inputs that failed, every problem with file,
// entry and line). Field names follow the summary structs of model_import.h and
// corpus_build.h; docs/tools.md lists them.
#pragma once

#include <string>

#include "kbuild/corpus_build.h"
#include "kbuild/model_import.h"

/// The model import summary as JSON text (two-space indented, one trailing newline).
std::string modelImportJson(const kbuild::ModelImportSummary& summary, const std::string& kb_path);
/// The corpus build (or merge) summary as JSON text.
std::string corpusBuildJson(const kbuild::CorpusBuildSummary& summary, const std::string& kb_path);
/// A failure of either, {"error": message}, so that --json output always parses.
std::string errorJson(const std::string& message);
