// The MPI wrapper of the sharded build (mpi_build.h): the only file that includes mpi.h.
// Each rank mines its shard and sends rank 0 its partial in the compact form (partial_file.h)
// or an error text: a length, then the bytes in chunks below INT_MAX. With 2 or more ranks,
// rank 1 also gets every other rank's partial, merges them as rank 0 does and writes the
// relative-position rows (most of a KB) into a file of their own, which it sends to rank 0;
// rank 0 writes the other tables meanwhile and copies those rows in (KbContents::relpos_file).
// Sends are ordered so that no two ranks wait on each other: rank 0 receives from every rank
// before it sends to rank 1.
#include "kbuild/mpi_build.h"

#include <mpi.h>

#include <unistd.h>

#include <climits>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "kb/knowledge_base.h"
#include "kbuild/corpus_mining.h"
#include "kbuild/partial_file.h"

namespace kbuild {

namespace {

constexpr int kTag = 13;

void sendText(const std::string& text, int to) {
  uint64_t size = text.size();
  MPI_Send(&size, 1, MPI_UINT64_T, to, kTag, MPI_COMM_WORLD);
  for (uint64_t at = 0; at < size;) {
    const int chunk = static_cast<int>(std::min<uint64_t>(size - at, INT_MAX / 2));
    MPI_Send(text.data() + at, chunk, MPI_CHAR, to, kTag, MPI_COMM_WORLD);
    at += static_cast<uint64_t>(chunk);
  }
}

// Waits for a message from `from` without spinning: OpenMPI's blocking receive polls at full
// speed, which would take a core from the rank doing the work being waited for.
void awaitMessage(int from) {
  for (int flag = 0;;) {
    MPI_Iprobe(from, kTag, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
    if (flag) return;
    ::usleep(1000);
  }
}

std::string receiveText(int from) {
  awaitMessage(from);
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

namespace {

// The partials of every rank, in rank order, from their texts ('P' and the compact form, or
// 'E' and an error); the first error names its rank.
kb::Result<std::vector<PartialRun>> decodeAll(const std::vector<std::string>& texts) {
  std::vector<PartialRun> parts;
  for (size_t r = 0; r < texts.size(); ++r) {
    const std::string& text = texts[r];
    const std::string name = "rank " + std::to_string(r);
    if (text.empty() || text[0] != 'P')
      return kb::fail(name + ": " + (text.empty() ? "sent nothing" : text.substr(1)));
    auto part = decodePartialCompact(text.substr(1), name);
    if (!part) return part.error();
    parts.push_back(std::move(part).value());
  }
  return parts;
}

std::string partialText(const kb::Result<PartialRun>& mined) {
  return mined ? "P" + encodePartialCompact(mined->header, mined->run)
               : "E" + mined.error().message;
}

kb::Result<std::string> readBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in) return kb::fail(path + ": cannot read back the relative-position rows");
  return bytes.str();
}

// Rank 1 with 2 or more ranks: every partial, merged as rank 0 merges them, then the
// relative-position rows as a file ('R' and its bytes, or 'E' and an error) to rank 0.
kb::Status relposRank(const MpiPlace& place, const CorpusBuildOptions& options,
                      std::string own) {
  std::vector<std::string> texts;
  for (int r = 0; r < place.ranks; ++r) texts.push_back(r == 1 ? std::move(own) : receiveText(r));
  auto made = [&]() -> kb::Result<std::string> {
    auto parts = decodeAll(texts);
    if (!parts) return parts.error();
    texts.clear();
    auto opened = kb::KnowledgeBase::open(options.kb_path);
    if (!opened) return opened.error();
    const kb::Taxonomy base = (*opened)->taxonomy();
    opened.value().reset();
    MiningRun run = std::move(parts->front().run);
    for (size_t i = 1; i < parts->size(); ++i) {
      if (kb::Status s = mergeRuns(run, (*parts)[i].run); !s) return s.error();
      (*parts)[i].run = MiningRun{PriorAccumulator{}};
    }
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("kbuild-mpi-relpos-" + std::to_string(::getpid()) + ".db"))
                                 .string();
    kb::Status written = writeRunRelPos(std::move(run), base, path);
    auto bytes = written ? readBytes(path) : kb::Result<std::string>(written.error());
    std::error_code ec;
    std::filesystem::remove(path, ec);
    return bytes;
  }();
  sendText(made ? "R" + made.value() : "E" + made.error().message, 0);
  if (!made) return made.error();
  return kb::ok();
}

// Rank 0 with 2 or more ranks: the relative-position rows from rank 1, into a file beside
// the KB, when the writer asks for them (or, after an error, so that rank 1 is not left
// waiting).
struct RelPosFromRank1 {
  std::string path;
  bool received = false;
  kb::Result<std::string> operator()() {
    received = true;
    std::string text = receiveText(1);
    if (text.empty() || text[0] != 'R')
      return kb::fail("rank 1: " + (text.empty() ? "sent nothing" : text.substr(1)));
    std::ofstream out(path, std::ios::binary);
    out.write(text.data() + 1, static_cast<std::streamsize>(text.size() - 1));
    if (!out.flush()) return kb::fail(path + ": cannot write the rows rank 1 sent");
    return path;
  }
};

kb::Result<CorpusBuildSummary> rankZero(const MpiPlace& place, CorpusBuildOptions options,
                                        std::string own) {
  std::vector<std::string> texts{std::move(own)};
  for (int r = 1; r < place.ranks; ++r) texts.push_back(receiveText(r));
  sendText(texts[0], 1);
  auto relpos = std::make_shared<RelPosFromRank1>();
  relpos->path = options.kb_path + ".relpos-tmp-" + std::to_string(::getpid());
  options.relpos_file = [relpos]() { return (*relpos)(); };
  auto parts = decodeAll(texts);
  texts.clear();
  auto summary = parts ? mergeDecodedPartials(std::move(parts).value(), options)
                       : kb::Result<CorpusBuildSummary>(parts.error());
  if (!relpos->received) (void)(*relpos)();
  std::error_code ec;
  std::filesystem::remove(relpos->path, ec);
  return summary;
}

}  // namespace

kb::Result<std::optional<CorpusBuildSummary>> mpiBuildPriors(const MpiPlace& place,
                                                             CorpusBuildOptions options) {
  options.shard_index = place.rank + 1;
  options.shard_count = place.ranks;
  options.split_scenes = true;  // balanced whatever the files' sizes
  auto mined = mineShard(options);
  if (place.ranks == 1) {  // nothing to pass on
    if (!mined) return mined.error();
    std::vector<PartialRun> parts;
    parts.push_back(std::move(mined).value());
    auto summary = mergeDecodedPartials(std::move(parts), options);
    if (!summary) return summary.error();
    return std::optional<CorpusBuildSummary>(std::move(summary).value());
  }
  std::string own = partialText(mined);
  if (place.rank == 0) {
    auto summary = rankZero(place, options, std::move(own));
    if (!summary) return summary.error();
    return std::optional<CorpusBuildSummary>(std::move(summary).value());
  }
  sendText(own, 0);
  if (place.rank == 1) {
    if (kb::Status s = relposRank(place, options, std::move(own)); !s && mined) return s.error();
  } else {
    sendText(own, 1);
  }
  if (!mined) return mined.error();
  return std::optional<CorpusBuildSummary>{};
}

}  // namespace kbuild
