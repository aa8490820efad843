// FolderSource: whole-file reads with stdio below a root folder.
#include "kbuild/folder_source.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace kbuild {

FolderSource::FolderSource(std::string root) : root_(std::move(root)) {}

std::string FolderSource::resolve(const std::string& path) const {
  std::optional<std::string> relative = normaliseSourcePath(path);
  if (!relative) return {};
  return joinSourcePath(root_, *relative);
}

bool FolderSource::exists(const std::string& path) const {
  const std::string full = resolve(path);
  std::error_code error;
  return !full.empty() && std::filesystem::is_regular_file(full, error);
}

kb::Result<std::vector<unsigned char>> FolderSource::read(const std::string& path) const {
  const std::string full = resolve(path);
  if (full.empty()) return kb::fail("'" + path + "' is outside the folder '" + root_ + "'");
  std::error_code error;
  if (!std::filesystem::is_regular_file(full, error)) {
    return kb::fail("'" + path + "' not found in folder '" + root_ + "'");
  }
  std::FILE* file = std::fopen(full.c_str(), "rb");
  if (file == nullptr) {
    return kb::fail("cannot open '" + full + "': " + std::strerror(errno));
  }
  std::vector<unsigned char> bytes;
  const uintmax_t size = std::filesystem::file_size(full, error);
  if (!error) bytes.reserve(static_cast<size_t>(size));
  unsigned char buffer[1 << 16];
  size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, file)) > 0) {
    bytes.insert(bytes.end(), buffer, buffer + n);
  }
  const bool failed = std::ferror(file) != 0;
  std::fclose(file);
  if (failed) return kb::fail("cannot read '" + full + "'");
  return bytes;
}

}  // namespace kbuild
