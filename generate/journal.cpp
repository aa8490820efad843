// The session journal (see journal.h): JSON lines appended with O_APPEND and fsync.
#include "generate/journal.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

namespace generate {

std::string journalPath(const std::string& scene_path) { return scene_path + ".journal"; }
std::string journalBasePath(const std::string& scene_path) { return scene_path + ".base"; }

kb::Status appendJournal(const std::string& path, const JournalEntry& entry) {
  nlohmann::json j;
  j["step"] = entry.step;
  j["command"] = entry.command;
  const std::string line = j.dump() + "\n";
  int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return kb::fail(path + ": cannot open the journal: " + std::strerror(errno));
  size_t done = 0;
  while (done < line.size()) {
    ssize_t n = ::write(fd, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      std::string why = std::strerror(errno);
      ::close(fd);
      return kb::fail(path + ": cannot write the journal: " + why);
    }
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    std::string why = std::strerror(errno);
    ::close(fd);
    return kb::fail(path + ": cannot flush the journal: " + why);
  }
  ::close(fd);
  return kb::ok();
}

kb::Result<std::vector<JournalEntry>> readJournal(const std::string& path,
                                                  std::vector<std::string>* notes) {
  std::vector<JournalEntry> out;
  std::ifstream in(path);
  if (!in) return out;
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) lines.push_back(line);
  }
  for (size_t i = 0; i < lines.size(); ++i) {
    nlohmann::json j = nlohmann::json::parse(lines[i], nullptr, false);
    bool good =
        !j.is_discarded() && j.is_object() && j.contains("command") && j["command"].is_string();
    if (!good) {
      if (i + 1 == lines.size()) {
        if (notes)
          notes->push_back(path + ":" + std::to_string(i + 1) + ": a torn last line was ignored");
        break;
      }
      return kb::fail(path + ":" + std::to_string(i + 1) + ": not a journal line");
    }
    JournalEntry e;
    e.command = j["command"].get<std::string>();
    e.step = j.value("step", static_cast<long long>(i + 1));
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace generate
