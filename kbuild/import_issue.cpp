// Formatting of import issues for the summary the tool prints.
#include "kbuild/import_issue.h"

namespace kbuild {

std::string formatIssue(const ImportIssue& issue) {
  std::string text = issue.file;
  if (issue.line > 0) text += ":" + std::to_string(issue.line);
  if (!issue.entry.empty()) text += (text.empty() ? "" : ": ") + issue.entry;
  text += (text.empty() ? "" : ": ") + issue.message;
  if (issue.skipped && issue.message.find("skipped") == std::string::npos) text += " (skipped)";
  return text;
}

std::string listIssues(const ImportIssues& issues, size_t limit) {
  if (issues.empty()) return "\n  (none)";
  std::string text;
  for (size_t i = 0; i < issues.size() && i < limit; ++i) text += "\n  " + formatIssue(issues[i]);
  if (issues.size() > limit) text += "\n  ... and " + std::to_string(issues.size() - limit) + " more";
  return text;
}

}  // namespace kbuild
