// writeFileAtomically() and StagedFiles: temporary files in the target's folder (so rename()
// stays on one file system and is atomic), fsync before the rename, unique temporary names per
// process and call.
#include "generate/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>

namespace generate {

namespace {

std::atomic<unsigned> g_temp_counter{0};

// Writes and flushes a new temporary beside `path`; returns its name.
kb::Result<std::string> writeTemporary(const std::string& path, std::string_view bytes) {
  const std::string temp = path + ".tmp-" + std::to_string(::getpid()) + "-" +
                           std::to_string(g_temp_counter.fetch_add(1));
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return kb::fail("cannot write '" + path + "': " + std::strerror(errno));
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string reason = std::strerror(errno);
      ::close(fd);
      ::unlink(temp.c_str());
      return kb::fail("cannot write '" + path + "': " + reason);
    }
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(temp.c_str());
    return kb::fail("cannot write '" + path + "': " + reason);
  }
  return temp;
}

}  // namespace

kb::Status writeFileAtomically(const std::string& path, std::string_view bytes) {
  StagedFiles files;
  if (kb::Status s = files.stage(path, bytes); !s) return s;
  return files.commit();
}

StagedFiles::~StagedFiles() {
  for (const auto& [temp, target] : staged_) ::unlink(temp.c_str());
}

kb::Status StagedFiles::stage(const std::string& path, std::string_view bytes) {
  kb::Result<std::string> temp = writeTemporary(path, bytes);
  if (!temp) return temp.error();
  staged_.emplace_back(*temp, path);
  return kb::ok();
}

kb::Status StagedFiles::commit() {
  for (size_t i = 0; i < staged_.size(); ++i) {
    const auto& [temp, target] = staged_[i];
    if (std::rename(temp.c_str(), target.c_str()) != 0) {
      const std::string reason = std::strerror(errno);
      staged_.erase(staged_.begin(), staged_.begin() + static_cast<long>(i));
      return kb::fail("cannot replace '" + target + "': " + reason);
    }
  }
  staged_.clear();
  return kb::ok();
}

std::vector<std::string> StagedFiles::targets() const {
  std::vector<std::string> out;
  for (const auto& [temp, target] : staged_) out.push_back(target);
  return out;
}

}  // namespace generate
