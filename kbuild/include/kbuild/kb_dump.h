// A canonical text dump of a KB: every row of every stored table (the FTS index aside, which
// mirrors the models table, and the merge state corpus_state, which is not priors) as one line "table|v1|v2|...", reals with 17 significant digits,
// lines sorted, the build time left out. Two KBs with the same dump hold the same tables,
// whatever order their rows were written in: the determinism, shard-merge and MPI tests and
// `kbuild dump` compare builds with it.
#pragma once

#include <string>

#include "kb/result.h"

namespace kbuild {

/// The dump of the KB at `kb_path`. Errors: no such KB, or SQLite failures.
kb::Result<std::string> canonicalDump(const std::string& kb_path);

}  // namespace kbuild
