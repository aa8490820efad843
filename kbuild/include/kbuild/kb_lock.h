// One writer per KB: `kbuild models` and `kbuild build` hold a lock on "<kb>.lock" for their
// whole run, so that a second one on the same KB is refused at once (naming the process that
// holds it) instead of both succeeding and the last rename winning.
//
// The lock is flock(2) on the lock file, so it dies with its process: a killed build never
// leaves a stale lock, and the file left behind is harmless. A symlinked KB is locked at the
// file the link names, like the writer replaces that file (kbFileTarget).
#pragma once

#include <memory>
#include <string>

#include "kb/result.h"

namespace kbuild {

/// The file a KB path names, absolute: a symbolic link is followed (to its final target,
/// which need not exist yet), so that the KB is written and locked where the link points.
std::string kbFileTarget(const std::string& kb_path);

class KbLock {
 public:
  /// Takes the lock of the KB at `kb_path` (its folder is created if needed). Errors: another
  /// process holds it (the message names its pid and says to wait), or the lock file cannot
  /// be created.
  static kb::Result<std::unique_ptr<KbLock>> acquire(const std::string& kb_path);
  ~KbLock();
  KbLock(const KbLock&) = delete;
  KbLock& operator=(const KbLock&) = delete;

 private:
  explicit KbLock(int fd) : fd_(fd) {}
  int fd_ = -1;
};

}  // namespace kbuild
