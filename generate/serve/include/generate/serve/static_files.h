// Serving files from a folder without serving anything outside it: the studio's page (its
// built bundle) and the KB's model store.
//
// A URL path is checked as text first (length, control bytes, backslashes, empty, "." and ".."
// segments, hidden names), then joined to the root and resolved with every symbolic link
// followed; the result must lie inside the root (itself resolved) and be a regular file. The
// path arrives percent-decoded, so "%2e%2e" is ".." by then and a NUL from "%00" is a control
// byte; both are refused.
#pragma once

#include <string>
#include <string_view>

namespace generate::serve {

/// Longest URL path accepted below a root. [bytes]
inline constexpr size_t kMaxStaticPathBytes = 512;

struct StaticLookup {
  int status = 200;     ///< 200 found; 400 a malformed path; 404 nothing there (or outside).
  std::string path;     ///< The resolved file (status 200).
  std::string message;  ///< Why not, for a person (status != 200).
};

/// Resolves `relative` (a decoded URL path below the mount point, no leading '/'; "" means
/// index.html) against `root`. Never throws; a missing root is a 404.
StaticLookup resolveStaticPath(const std::string& root, std::string_view relative);

/// The Content-Type for a file name by its extension ("application/octet-stream" otherwise).
std::string contentTypeFor(std::string_view path);

}  // namespace generate::serve
