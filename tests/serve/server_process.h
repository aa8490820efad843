// Test support for the studio: `generate serve` started as a child process on a free port (its
// address read from the first line it prints), stopped with SIGTERM; and raw HTTP requests over
// a socket, for targets a client library would tidy up ("/%2e%2e/", a NUL byte).
#pragma once

#include <string>
#include <vector>

namespace servetest {

class ServerProcess {
 public:
  /// Starts `generate serve --port 0 -q` with `args` added. Check ok() and log() after.
  explicit ServerProcess(const std::vector<std::string>& args);
  ~ServerProcess();
  ServerProcess(const ServerProcess&) = delete;
  ServerProcess& operator=(const ServerProcess&) = delete;

  bool ok() const { return port_ > 0; }
  int port() const { return port_; }
  int pid() const { return pid_; }
  /// What the server printed on stderr so far (and the address line).
  std::string log() const;
  /// Sends SIGTERM and waits; returns the exit status (-1 when it did not exit normally).
  int stop();
  /// Sends SIGKILL and waits: no chance to flush anything.
  void kill9();

 private:
  int pid_ = -1;
  int port_ = 0;
  std::string stderr_path_, first_line_;
};

/// The status code of a raw request (the whole text of the request, CRLFs included) to
/// 127.0.0.1:port, and the response in `response` when given; -1 when no answer came.
int rawRequest(int port, const std::string& request, std::string* response = nullptr);

/// The default KB path the API tests use ($SCENESEER_EDIT_KB or the build's), or "" with the
/// reason in `why_not` when it is missing.
std::string realKbPath(std::string* why_not);

}  // namespace servetest
