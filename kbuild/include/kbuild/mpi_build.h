// `mpirun -np N kbuild-mpi build ...`: the KB build divided across MPI ranks. Rank r mines
// shard r+1 of N of the input files (as `kbuild build --shard`), every rank but 0 sends its
// partial (partial_file.h) to rank 0, and rank 0 merges them with its own and writes the KB,
// which equals the single-process build. MPI itself stays inside kbuild/mpi/mpi_build.cpp.
#pragma once

#include <optional>

#include "kb/result.h"
#include "kbuild/corpus_build.h"

namespace kbuild {

/// Where this process is in the MPI job.
struct MpiPlace {
  int rank = 0, ranks = 1;
};

/// Starts MPI (once per process, before anything else reads argv) and says where this
/// process is; finishMpi() must follow. Errors: MPI failed to start.
kb::Result<MpiPlace> startMpi(int* argc, char*** argv);

/// Ends MPI; call once on every rank after mpiBuildPriors().
void finishMpi();

/// Mines this rank's share and reduces to rank 0. On rank 0: the build's summary, or the
/// first error of any rank (named "rank R: ..."); on other ranks: nullopt, or this rank's own
/// error. Every rank must call it with the same options (as mpirun gives them).
kb::Result<std::optional<CorpusBuildSummary>> mpiBuildPriors(const MpiPlace& place,
                                                             CorpusBuildOptions options);

}  // namespace kbuild
