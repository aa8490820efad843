// The KB writer's lock (kb_lock.h): flock on "<kb>.lock", with the holder's pid written in it
// so that a refused run can say who holds it.
#include "kbuild/kb_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

namespace kbuild {

namespace fs = std::filesystem;

std::string kbFileTarget(const std::string& kb_path) {
  fs::path path = fs::absolute(kb_path);
  std::error_code ec;
  for (int hops = 0; hops < 40 && fs::is_symlink(path, ec); ++hops) {
    fs::path target = fs::read_symlink(path, ec);
    if (ec) break;
    path = target.is_absolute() ? target : path.parent_path() / target;
  }
  return path.lexically_normal().string();
}

namespace {

std::string holderOf(int fd) {
  char text[32] = {0};
  ssize_t n = ::pread(fd, text, sizeof text - 1, 0);
  std::string pid = n > 0 ? std::string(text, static_cast<size_t>(n)) : "";
  while (!pid.empty() && (pid.back() == '\n' || pid.back() == ' ')) pid.pop_back();
  return pid.empty() ? "another process" : "process " + pid;
}

}  // namespace

kb::Result<std::unique_ptr<KbLock>> KbLock::acquire(const std::string& kb_path) {
  const fs::path target = kbFileTarget(kb_path);
  std::error_code ec;
  fs::create_directories(target.parent_path(), ec);
  const std::string lock_path = target.string() + ".lock";
  const int fd = ::open(lock_path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) {
    return kb::fail(lock_path + ": cannot create the KB's lock file: " + std::strerror(errno));
  }
  if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
    const std::string holder = holderOf(fd);
    ::close(fd);
    return kb::fail(kb_path + ": another kbuild (" + holder +
                    ") is writing this KB; wait for it to "
                    "finish, then run again");
  }
  const std::string pid = std::to_string(::getpid()) + "\n";
  if (::ftruncate(fd, 0) == 0) (void)!::pwrite(fd, pid.data(), pid.size(), 0);
  return std::unique_ptr<KbLock>(new KbLock(fd));
}

KbLock::~KbLock() {
  if (fd_ >= 0) {
    (void)!::ftruncate(fd_, 0);
    ::close(fd_);
  }
}

}  // namespace kbuild
