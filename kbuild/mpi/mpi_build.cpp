// The MPI wrapper of the sharded build (mpi_build.h): the only file that includes mpi.h.
// Each rank mines its shard; ranks 1..N-1 send rank 0 a length then the partial's bytes in
// the compact form (partial_file.h) or an error text, in chunks below INT_MAX; rank 0 decodes
// them in rank order and merges.
#include "kbuild/mpi_build.h"

#include <mpi.h>

#include <climits>
#include <cstdint>
#include <string>

#include "kb/knowledge_base.h"
#include "kbuild/corpus_mining.h"
#include "kbuild/partial_file.h"

namespace kbuild {

namespace {

constexpr int kTag = 13;

void sendText(const std::string& text) {
  uint64_t size = text.size();
  MPI_Send(&size, 1, MPI_UINT64_T, 0, kTag, MPI_COMM_WORLD);
  for (uint64_t at = 0; at < size;) {
    const int chunk = static_cast<int>(std::min<uint64_t>(size - at, INT_MAX / 2));
    MPI_Send(text.data() + at, chunk, MPI_CHAR, 0, kTag, MPI_COMM_WORLD);
    at += static_cast<uint64_t>(chunk);
  }
}

std::string receiveText(int from) {
  uint64_t size = 0;
  MPI_Recv(&size, 1, MPI_UINT64_T, from, kTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  std::string text(size, '\0');
  for (uint64_t at = 0; at < size;) {
    const int chunk = static_cast<int>(std::min<uint64_t>(size - at, INT_MAX / 2));
    MPI_Recv(text.data() + at, chunk, MPI_CHAR, from, kTag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    at += static_cast<uint64_t>(chunk);
  }
  return text;
}

// The first byte says what follows: 'P' a partial, 'E' an error message.
kb::Result<PartialRun> mineShard(const CorpusBuildOptions& options) {
  auto opened = kb::KnowledgeBase::open(options.kb_path);
  if (!opened) return opened.error();
  kb::Taxonomy taxonomy = (*opened)->taxonomy();
  opened.value().reset();
  auto run = mineCorpora(options, taxonomy);
  if (!run) return run.error();
  PartialHeader header{options.shard_index, options.shard_count, options.inputs,
                       std::max(1, options.replicate), options.mining};
  return PartialRun{header, std::move(run).value()};
}

}  // namespace

kb::Result<MpiPlace> startMpi(int* argc, char*** argv) {
  if (MPI_Init(argc, argv) != MPI_SUCCESS) return kb::fail("MPI_Init failed");
  MpiPlace place;
  MPI_Comm_rank(MPI_COMM_WORLD, &place.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &place.ranks);
  return place;
}

void finishMpi() { MPI_Finalize(); }

kb::Result<std::optional<CorpusBuildSummary>> mpiBuildPriors(const MpiPlace& place,
                                                             CorpusBuildOptions options) {
  options.shard_index = place.rank + 1;
  options.shard_count = place.ranks;
  auto mined = mineShard(options);
  if (place.rank != 0) {
    sendText(mined ? "P" + encodePartialCompact(mined->header, mined->run) : "E" + mined.error().message);
    if (!mined) return mined.error();
    return std::optional<CorpusBuildSummary>{};
  }
  // Rank 0: every rank's partial (receive them all, even after an error, so no rank hangs).
  std::vector<PartialRun> parts;
  std::string first_error = mined ? "" : "rank 0: " + mined.error().message;
  if (mined) parts.push_back(std::move(mined).value());
  for (int r = 1; r < place.ranks; ++r) {
    std::string text = receiveText(r);
    const std::string name = "rank " + std::to_string(r);
    if (text.empty() || text[0] != 'P') {
      if (first_error.empty())
        first_error = name + ": " + (text.empty() ? "sent nothing" : text.substr(1));
      continue;
    }
    auto part = decodePartialCompact(text.substr(1), name);
    if (!part) {
      if (first_error.empty()) first_error = part.error().message;
      continue;
    }
    parts.push_back(std::move(part).value());
  }
  if (!first_error.empty()) return kb::fail(first_error);
  auto summary = mergeDecodedPartials(std::move(parts), options);
  if (!summary) return summary.error();
  return std::optional<CorpusBuildSummary>(std::move(summary).value());
}

}  // namespace kbuild
