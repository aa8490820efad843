// resolveStaticPath(): text checks, then std::filesystem::canonical and a prefix test on
// whole path components (so "/srv/page-old" is not inside "/srv/page").
#include "generate/serve/static_files.h"

#include <filesystem>
#include <system_error>

namespace generate::serve {

namespace fs = std::filesystem;

namespace {

StaticLookup refuse(int status, std::string message) { return {status, "", std::move(message)}; }

bool inside(const fs::path& root, const fs::path& file) {
  auto r = root.begin(), f = file.begin();
  for (; r != root.end(); ++r, ++f) {
    if (f == file.end() || *r != *f) return false;
  }
  return true;
}

bool endsWith(std::string_view s, std::string_view tail) {
  return s.size() >= tail.size() && s.substr(s.size() - tail.size()) == tail;
}

}  // namespace

StaticLookup resolveStaticPath(const std::string& root, std::string_view relative) {
  if (relative.empty()) relative = "index.html";
  // Phase: the text.
  if (relative.size() > kMaxStaticPathBytes) return refuse(400, "the path is too long");
  for (char c : relative) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) return refuse(400, "the path holds a control character");
    if (c == '\\') return refuse(400, "the path holds a backslash");
  }
  if (relative.front() == '/') return refuse(400, "the path is absolute");
  size_t start = 0;
  while (start <= relative.size()) {
    size_t end = relative.find('/', start);
    if (end == std::string_view::npos) end = relative.size();
    const std::string_view segment = relative.substr(start, end - start);
    if (segment.empty()) return refuse(400, "the path has an empty segment");
    if (segment == "." || segment == "..") return refuse(400, "the path has a '.' or '..' segment");
    if (segment.front() == '.') return refuse(404, "no such file");
    start = end + 1;
  }
  // Phase: the file system, every link followed.
  std::error_code ec;
  const fs::path real_root = fs::canonical(root, ec);
  if (ec) return refuse(404, "no such file");
  const fs::path file = fs::canonical(real_root / fs::path(std::string(relative)), ec);
  if (ec) return refuse(404, "no such file");
  if (!inside(real_root, file)) return refuse(404, "no such file");
  if (!fs::is_regular_file(file, ec)) return refuse(404, "no such file");
  return {200, file.string(), ""};
}

std::string contentTypeFor(std::string_view path) {
  struct Type {
    const char* extension;
    const char* type;
  };
  static constexpr Type kTypes[] = {
      {".html", "text/html; charset=utf-8"}, {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"}, {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},          {".map", "application/json"},
      {".png", "image/png"},                   {".jpg", "image/jpeg"},
      {".svg", "image/svg+xml"},               {".ico", "image/x-icon"},
      {".glb", "model/gltf-binary"},           {".wasm", "application/wasm"},
      {".txt", "text/plain; charset=utf-8"},
  };
  for (const Type& t : kTypes) {
    if (endsWith(path, t.extension)) return t.type;
  }
  return "application/octet-stream";
}

}  // namespace generate::serve
