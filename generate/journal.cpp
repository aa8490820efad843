// The session journal (see journal.h): JSON lines appended with O_APPEND and fsync, cut back
// with ftruncate when an append fails, read back with the step sequence checked.
#include "generate/journal.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cinttypes>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "generate/atomic_file.h"
#include "kb/utf8.h"

namespace generate {

namespace {

constexpr const char* kFormat = "sceneseer-edit";

// Writes all of `line` at the end of fd; on failure cuts the file back to `size_before`.
kb::Status appendLine(int fd, const std::string& line, off_t size_before, const std::string& path) {
  size_t done = 0;
  while (done < line.size()) {
    ssize_t n = ::write(fd, line.data() + done, line.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(n < 0 ? errno : ENOSPC);
      if (::ftruncate(fd, size_before) == 0) (void)::fsync(fd);
      return kb::fail(path + ": cannot write the journal: " + why);
    }
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    if (::ftruncate(fd, size_before) == 0) (void)::fsync(fd);
    return kb::fail(path + ": cannot flush the journal: " + why);
  }
  return kb::ok();
}

// The string value of j[key], or "" when j is no object or the value no string.
std::string stringField(const nlohmann::json& j, const char* key) {
  if (!j.is_object()) return "";
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : "";
}

// One command line, checked. Returns an error message or "".
std::string readEntry(const nlohmann::json& j, long long expected, JournalEntry& e) {
  if (!j.is_object() || !j.contains("command") || !j["command"].is_string())
    return "not a journal line";
  e.command = j["command"].get<std::string>();
  if (kb::Status s = kb::checkUtf8(e.command, "the command"); !s) return s.error().message;
  e.step =
      j.contains("step") && j["step"].is_number_integer() ? j["step"].get<long long>() : expected;
  e.scene_digest = stringField(j, "scene");
  if (e.step == expected - 1) {
    return "step " + std::to_string(e.step) +
           " again: the line repeats the one before it (a duplicated line)";
  }
  if (e.step != expected) {
    return "step " + std::to_string(e.step) + " where step " + std::to_string(expected) +
           " was expected";
  }
  return "";
}

}  // namespace

std::string journalPath(const std::string& scene_path) { return scene_path + ".journal"; }
std::string journalBasePath(const std::string& scene_path) { return scene_path + ".base"; }

std::string sceneDigest(std::string_view scene_json) {
  uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : scene_json) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016" PRIx64, h);
  return text;
}

kb::Status cutJournal(const std::string& path, size_t bytes) {
  int fd = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return kb::fail(path + ": cannot open the journal: " + std::strerror(errno));
  const bool done = ::ftruncate(fd, static_cast<off_t>(bytes)) == 0 && ::fsync(fd) == 0;
  const std::string why = done ? "" : std::strerror(errno);
  ::close(fd);
  if (!done) return kb::fail(path + ": cannot cut off the journal's torn last line: " + why);
  return kb::ok();
}

kb::Status startJournal(const std::string& path, const std::string& base_digest) {
  nlohmann::json j;
  j["journal"] = kFormat;
  j["version"] = 1;
  j["base"] = base_digest;
  return writeFileAtomically(path, j.dump() + "\n");
}

kb::Status appendJournal(const std::string& path, const JournalEntry& entry) {
  if (kb::Status s = kb::checkUtf8(entry.command, "the command"); !s) return s;
  nlohmann::json j;
  j["step"] = entry.step;
  j["command"] = entry.command;
  if (!entry.scene_digest.empty()) j["scene"] = entry.scene_digest;
  const std::string line = j.dump() + "\n";
  int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return kb::fail(path + ": cannot open the journal: " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    return kb::fail(path + ": cannot read the journal's size: " + why);
  }
  kb::Status written = appendLine(fd, line, st.st_size, path);
  ::close(fd);
  return written;
}

kb::Result<Journal> readJournal(const std::string& path, std::vector<std::string>* notes) {
  Journal out;
  std::ifstream in(path, std::ios::binary);
  if (!in) return out;
  struct Line {
    int number;
    std::string text;
    size_t end;  // offset just past the line and its newline
  };
  std::vector<Line> lines;
  int number = 0;
  size_t offset = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    offset += line.size() + (in.eof() ? 0 : 1);
    if (!line.empty()) lines.push_back({number, line, offset});
  }
  for (size_t i = 0; i < lines.size(); ++i) {
    const int line_number = lines[i].number;
    const std::string& text = lines[i].text;
    const std::string where = path + ":" + std::to_string(line_number) + ": ";
    nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
    if (i == 0 && stringField(j, "journal") == kFormat) {
      out.has_header = true;
      out.base_digest = stringField(j, "base");
      out.good_bytes = lines[i].end;
      continue;
    }
    JournalEntry e;
    const std::string problem =
        j.is_discarded() ? "not a journal line"
                         : readEntry(j, static_cast<long long>(out.entries.size()) + 1, e);
    if (problem.empty()) {
      out.entries.push_back(std::move(e));
      out.good_bytes = lines[i].end;
      continue;
    }
    if (j.is_discarded() && i + 1 == lines.size()) {
      if (notes) notes->push_back(where + "a torn last line was ignored");
      out.torn = true;
      break;
    }
    return kb::fail(where + problem + "; the journal cannot be replayed (delete " + path +
                    " to edit the scene file as it is now)");
  }
  return out;
}

}  // namespace generate
