// The FileSource interface's out-of-line parts: its destructor and the path helpers every
// implementation shares, so that an archive and a folder resolve "a/../b" the same way.
#include "kbuild/file_source.h"

namespace kbuild {

FileSource::~FileSource() = default;

std::optional<std::string> normaliseSourcePath(std::string_view path) {
  std::vector<std::string_view> segments;
  std::string slashed(path);
  for (char& c : slashed) {
    if (c == '\\') c = '/';
  }
  std::string_view rest(slashed);
  while (!rest.empty()) {
    const size_t slash = rest.find('/');
    const std::string_view segment = rest.substr(0, slash);
    rest = slash == std::string_view::npos ? std::string_view() : rest.substr(slash + 1);
    if (segment.empty() || segment == ".") continue;
    if (segment == "..") {
      if (segments.empty()) return std::nullopt;
      segments.pop_back();
      continue;
    }
    segments.push_back(segment);
  }
  if (segments.empty()) return std::nullopt;
  std::string out;
  out.reserve(slashed.size());
  for (const std::string_view segment : segments) {
    if (!out.empty()) out += '/';
    out += segment;
  }
  return out;
}

std::string parentFolder(std::string_view path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string_view::npos ? std::string() : std::string(path.substr(0, slash));
}

std::string joinSourcePath(std::string_view folder, std::string_view relative) {
  if (folder.empty()) return std::string(relative);
  std::string out(folder);
  if (out.back() != '/') out += '/';
  out += relative;
  return out;
}

}  // namespace kbuild
