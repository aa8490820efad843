// Builds small KB files for kb tests straight through SQL, so that the kb library is tested
// without the kbuild writer.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "kb/sqlite_db.h"

namespace kbtest {

struct FixtureModel {
  std::string id, name, category;
  std::string tags = "[]";
  std::string colours = "[]";
  std::string materials = "[]";
};

/// A fresh temporary folder, removed with the object.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  std::filesystem::path path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// The exit status and combined stdout/stderr of a shell command (status -1 when it did not
/// exit normally): how end-to-end tests run the real tools.
struct ToolRun {
  int status = -1;
  std::string output;
};
ToolRun runTool(const std::string& command);

/// Writes a KB with the given categories (name, parent; parents first) and models.
void writeFixtureKb(const std::string& path,
                    const std::vector<std::pair<std::string, std::string>>& categories,
                    const std::vector<FixtureModel>& models);

}  // namespace kbtest
