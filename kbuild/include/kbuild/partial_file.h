// The partial result of a sharded build (`kbuild build --shard K/N --partial FILE`), as
// `kbuild merge` and the MPI ranks exchange it: a mining run's whole state, exactly, so that
// merged partials write the KB a single process would.
//
// Format (docs/tools.md has the full table): JSON Lines, UTF-8. Line 1 is the header
// {"format":"sceneseer-kbuild-partial","version":1,"shard":[K,N],"inputs":[...],"replicate":R,
// "relpos_cap":C,"stats_cap":S,"seed":E,"max_sibling_gap_m":G}; then one line per table or
// reservoir key, each {"t":KIND,...}, with categories as indices into the "strings" line;
// reals are written with enough digits to read back the same double; the last line is
// {"t":"end","lines":L} with L the number of lines before it, so a truncated file is caught.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "kb/result.h"
#include "kbuild/corpus_mining.h"

namespace kbuild {

struct PartialHeader {
  int shard_index = 1, shard_count = 1;
  std::vector<std::string> inputs;  ///< The build's corpus inputs, as given.
  int replicate = 1;
  MiningOptions mining;  ///< Caps, seed, sibling gap (taxonomy unused).
};

struct PartialRun {
  PartialHeader header;
  MiningRun run;
};

/// The partial's text.
std::string encodePartial(const PartialHeader& header, const MiningRun& run);

/// The partial's lines (without their newlines), one at a time, to `line`; stops at the
/// first line `line` fails on, and returns its error. The KB's merge state is stored so.
/// Without reservoirs, the lines leave the samples out (the compact form carries them).
kb::Status encodePartialLines(const PartialHeader& header, const MiningRun& run,
                              const std::function<kb::Status(const std::string&)>& line,
                              bool with_reservoirs = true);

/// Reads a partial back. `name` is used in messages. Errors name `name:line` and what is
/// wrong: not a partial, another format version, a line that is not JSON or lacks a field, an
/// index out of range, a missing end line (a truncated file).
kb::Result<PartialRun> decodePartial(const std::string& text, const std::string& name);
/// decodePartial() on lines from `next` (false at the end); `name` is used in messages.
kb::Result<PartialRun> decodePartialLines(const std::function<bool(std::string&)>& next,
                                          const std::string& name);

/// The compact form (partial_binary.cpp), for partials passed in memory between MPI ranks:
/// "SSKBPB1\0", the text length (8 bytes), the partial's lines without the samples, then
/// every reservoir (key, total, rows) as raw little-endian numbers. Decoding it gives the
/// run decodePartial() gives for the text form; errors name `name` and what is wrong.
std::string encodePartialCompact(const PartialHeader& header, const MiningRun& run);
kb::Result<PartialRun> decodePartialCompact(const std::string& bytes, const std::string& name);

}  // namespace kbuild
