// writeFileAtomically(): temporary file in the target's folder (so rename() stays on one file
// system and is atomic), fsync before the rename, unique temporary names per process and call.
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
}  // namespace

kb::Status writeFileAtomically(const std::string& path, std::string_view bytes) {
  const std::string temp = path + ".tmp-" + std::to_string(::getpid()) + "-" +
                           std::to_string(g_temp_counter.fetch_add(1));
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return kb::fail("cannot write '" + path + "': " + std::strerror(errno));

  // Write everything, then flush to disk.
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

  // Replace the target.
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(temp.c_str());
    return kb::fail("cannot replace '" + path + "': " + reason);
  }
  return kb::ok();
}

}  // namespace generate
