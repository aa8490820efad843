// Writing output files so that a reader never sees half of one: every writer of generate
// (scene JSON, GLB, PNG preview) goes through writeFileAtomically or StagedFiles.
//
// StagedFiles splits the write in two so that a caller can make several files and another
// record (the edit journal) one transaction: stage() does everything that can fail for lack of
// space (write and fsync a temporary beside the target), commit() only renames.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "kb/result.h"

namespace generate {

/// Writes `bytes` to `path` through a temporary file beside it ("<path>.tmp-<pid>-<n>") that is
/// flushed and renamed over the target, so the target holds either its old or its new content.
/// The folder must exist. Errors: the folder is missing or not writable, or the disk is full
/// (the message names the path and the system's reason); the temporary file is removed.
kb::Status writeFileAtomically(const std::string& path, std::string_view bytes);

/// Files replaced together. Nothing changes at the targets until commit(); temporaries not
/// committed are removed when the object is destroyed.
class StagedFiles {
 public:
  StagedFiles() = default;
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;
  ~StagedFiles();

  /// Writes and flushes `bytes` to a temporary beside `path`. Errors: as writeFileAtomically.
  kb::Status stage(const std::string& path, std::string_view bytes);
  /// Renames every staged file over its target, in staging order. Errors: a rename failed
  /// (the targets before it are replaced, the rest are not and their temporaries removed).
  kb::Status commit();
  /// The targets staged, in order.
  std::vector<std::string> targets() const;

 private:
  std::vector<std::pair<std::string, std::string>> staged_;  // temporary, target
};

}  // namespace generate
