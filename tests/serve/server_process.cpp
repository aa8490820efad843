// ServerProcess and rawRequest; see server_process.h.
#include "server_process.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "kb/default_paths.h"

extern char** environ;

namespace servetest {

namespace fs = std::filesystem;

ServerProcess::ServerProcess(const std::vector<std::string>& args) {
  static int counter = 0;
  stderr_path_ = (fs::temp_directory_path() / ("serve-test-" + std::to_string(getpid()) + "-" +
                                               std::to_string(++counter) + ".log")).string();
  std::vector<std::string> argv = {std::string(SCENESEER_BIN_DIR) + "/generate", "serve", "--port", "0", "-q"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> raw;
  for (std::string& a : argv) raw.push_back(a.data());
  raw.push_back(nullptr);

  int out[2];
  if (pipe(out) != 0) return;
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, out[1], 1);
  posix_spawn_file_actions_addclose(&actions, out[0]);
  posix_spawn_file_actions_addopen(&actions, 2, stderr_path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, raw[0], &actions, nullptr, raw.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  close(out[1]);
  if (spawned != 0) {
    close(out[0]);
    return;
  }
  pid_ = pid;
  // The first line: "studio: http://127.0.0.1:PORT/". Loading the KB takes a few seconds.
  std::string line;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline) {
    pollfd p{out[0], POLLIN, 0};
    if (poll(&p, 1, 200) <= 0) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) {
        pid_ = -1;
        break;
      }
      continue;
    }
    char c;
    if (read(out[0], &c, 1) != 1) break;
    if (c == '\n') break;
    line += c;
  }
  close(out[0]);
  first_line_ = line;
  const size_t colon = line.rfind(':');
  if (line.rfind("studio: http://", 0) == 0 && colon != std::string::npos) port_ = std::atoi(line.c_str() + colon + 1);
}

ServerProcess::~ServerProcess() {
  stop();
  std::error_code ec;
  fs::remove(stderr_path_, ec);
}

std::string ServerProcess::log() const {
  std::ifstream in(stderr_path_);
  std::stringstream s;
  s << in.rdbuf();
  return first_line_ + "\n" + s.str();
}

int ServerProcess::stop() {
  if (pid_ <= 0) return -1;
  kill(pid_, SIGTERM);
  int status = 0;
  for (int i = 0; i < 200; ++i) {
    if (waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    usleep(50 * 1000);
  }
  kill(pid_, SIGKILL);
  waitpid(pid_, &status, 0);
  pid_ = -1;
  return -1;
}

void ServerProcess::kill9() {
  if (pid_ <= 0) return;
  kill(pid_, SIGKILL);
  int status = 0;
  waitpid(pid_, &status, 0);
  pid_ = -1;
}

int rawRequest(int port, const std::string& request, std::string* response) {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) return -1;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(port));
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) {
    close(fd);
    return -1;
  }
  size_t sent = 0;
  while (sent < request.size()) {
    const ssize_t n = send(fd, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) break;
    sent += static_cast<size_t>(n);
  }
  std::string text;
  char buffer[4096];
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 10000) <= 0) break;
    const ssize_t n = recv(fd, buffer, sizeof buffer, 0);
    if (n <= 0) break;
    text.append(buffer, static_cast<size_t>(n));
    // Stop once the headers and the announced body are in.
    const size_t end = text.find("\r\n\r\n");
    if (end != std::string::npos) {
      const size_t at = text.find("Content-Length: ");
      const size_t length = at != std::string::npos && at < end ? std::strtoul(text.c_str() + at + 16, nullptr, 10) : 0;
      if (text.size() >= end + 4 + length) break;
    }
  }
  close(fd);
  if (response) *response = text;
  if (text.rfind("HTTP/1.", 0) != 0 || text.size() < 12) return -1;
  return std::atoi(text.c_str() + 9);
}

std::string realKbPath(std::string* why_not) {
  const char* env = std::getenv("SCENESEER_EDIT_KB");
  const std::string path = env && *env ? env : kb::defaultKbPath();
  if (!fs::exists("/usr/share/sweethome3d/furniture")) {
    *why_not = "/usr/share/sweethome3d/furniture is absent";
    return "";
  }
  if (!fs::exists(path)) {
    *why_not = "no KB at " + path + " (build it: build/bin/kbuild models; build/bin/kbuild build)";
    return "";
  }
  return path;
}

}  // namespace servetest
