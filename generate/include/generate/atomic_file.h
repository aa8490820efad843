// Writing an output file so that a reader never sees half of it: every writer of generate
// (scene JSON, GLB, PNG preview) goes through writeFileAtomically.
#pragma once

#include <string>
#include <string_view>

#include "kb/result.h"

namespace generate {

/// Writes `bytes` to `path` through a temporary file beside it ("<path>.tmp-<pid>-<n>") that is
/// flushed and renamed over the target, so the target holds either its old or its new content.
/// The folder must exist. Errors: the folder is missing or not writable, or the disk is full
/// (the message names the path and the system's reason); the temporary file is removed.
kb::Status writeFileAtomically(const std::string& path, std::string_view bytes);

}  // namespace generate
