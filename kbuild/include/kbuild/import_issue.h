// A problem found while importing: which file and entry, what was wrong, what was done.
//
// Readers and loaders append issues instead of printing; the tool prints the summary. An issue
// with skipped = true means a model was left out of the KB because of it.
#pragma once

#include <string>
#include <vector>

namespace kbuild {

struct ImportIssue {
  std::string file;    ///< The catalog, archive or folder.
  std::string entry;   ///< The entry inside it (a zip member, a model id), or empty.
  int line = 0;        ///< 1-based line in a text file, or 0.
  std::string message; ///< What was wrong and what to do.
  bool skipped = false;///< True when a model was left out because of this issue.
};

using ImportIssues = std::vector<ImportIssue>;

/// An input that gave nothing at all: missing, unreadable, malformed, or every entry skipped.
struct FailedInput {
  std::string path;
  std::string reason;
};

/// "file:line: entry: message" with the parts that are present.
std::string formatIssue(const ImportIssue& issue);

/// The issues as lines ("\n  file:line: ..."), at most `limit` of them and then "... and N
/// more"; "\n  (none)" when there are none. For error messages that must show the problems.
std::string listIssues(const ImportIssues& issues, size_t limit);

}  // namespace kbuild
