// FileSource: read-only access to the files of one model catalog, whatever holds them.
//
// A Sweet Home 3D catalog is a zip archive; a user's model folder is a directory. Loaders (OBJ,
// MTL, textures) read through this interface so they need not know which. Paths are
// '/'-separated and relative to the archive or folder root; a leading '/' (SH3F model paths
// look like "/scopia/bed1/bed1.obj"), "." and ".." segments and Windows backslashes are
// resolved by the implementations with normaliseSourcePath().
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "kb/result.h"

namespace kbuild {

class FileSource {
 public:
  virtual ~FileSource();

  /// The bytes of the file at `path`. Error naming the path and describe() when it does not
  /// exist, escapes the root or cannot be read. Safe to call from several threads at once.
  virtual kb::Result<std::vector<unsigned char>> read(const std::string& path) const = 0;

  /// True when `path` names a readable file (not a folder).
  virtual bool exists(const std::string& path) const = 0;

  /// The archive or folder path, for messages.
  virtual std::string describe() const = 0;
};

/// The canonical form of a path inside a source: '\' becomes '/', a leading '/', empty and "."
/// segments are dropped and ".." removes the previous segment. nullopt when ".." would leave
/// the root or nothing remains. Example: "/a/b/../c//d.obj" -> "a/c/d.obj".
std::optional<std::string> normaliseSourcePath(std::string_view path);

/// The folder part of a '/'-separated path without the trailing '/': "a/b/c.obj" -> "a/b",
/// "c.obj" -> "".
std::string parentFolder(std::string_view path);

/// `relative` appended to `folder` with one '/' between (no normalisation); `folder` may be "".
std::string joinSourcePath(std::string_view folder, std::string_view relative);

}  // namespace kbuild
