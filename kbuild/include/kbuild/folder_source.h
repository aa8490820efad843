// FolderSource: a FileSource over a directory of the file system (a user's model folder).
//
// Paths are resolved with normaliseSourcePath() against the root, so ".." can never reach
// outside it. Reads are plain whole-file reads and need no lock.
#pragma once

#include <string>
#include <vector>

#include "kb/result.h"
#include "kbuild/file_source.h"

namespace kbuild {

class FolderSource : public FileSource {
 public:
  /// A source rooted at `root` (need not exist yet: reads then fail with an Error).
  explicit FolderSource(std::string root);

  /// The file's bytes; Error naming the file when missing, a folder or unreadable.
  kb::Result<std::vector<unsigned char>> read(const std::string& path) const override;
  bool exists(const std::string& path) const override;
  std::string describe() const override { return root_; }

  /// The file-system path of `path` inside the root, or "" when it escapes the root.
  std::string resolve(const std::string& path) const;

 private:
  std::string root_;
};

}  // namespace kbuild
