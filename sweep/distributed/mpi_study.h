// A study across MPI ranks (docs/sweep.md, "beyond one machine"): rank 0
// owns the results database — it registers the study, hands out chunks of
// pending cases and stores every result the moment it arrives — and ranks
// 1..N-1 evaluate their chunks on every core of their machine (oneTBB),
// each keeping its next chunk already asked for so that its threads never
// wait between chunks. A killed run keeps every committed chunk; rerunning
// evaluates only the rest. The engine is pure, so the stored numbers are
// those of a one-thread run. docs/sweep.md §MPI.
#pragma once

#include <atomic>
#include <filesystem>
#include <string>

#include "engine/synthesis/case_evaluation.h"

namespace sssp::sweep {

struct MpiStudyOptions {
  std::filesystem::path study_file;
  std::filesystem::path db;
  int threads = 0;      ///< worker threads per evaluating rank; <= 0: every core
  int chunk_cases = 0;  ///< cases handed to a rank at a time; <= 0: max(8, twice its threads)
  bool extend = false;  ///< as `sssp study run --extend`
  bool rerun = false;   ///< as `sssp study run --rerun`
  /// Per-case budget overrides (<= 0, < 0 for wall: the study's own).
  long long max_steps = 0, max_rhs = 0;
  double max_wall_s = -1.0;
  /// "off" or "base": as `sssp study run --warm-start`; empty: the study's own.
  std::string warm_start;
  double progress_seconds = 10.0;  ///< rank 0's progress line, as `sssp study run`
  /// Set by SIGINT/SIGTERM on any rank: hand out nothing more, finish and
  /// commit the chunks in flight, exit 4.
  const std::atomic<bool>* stop = nullptr;
};

/// Runs the study on MPI_COMM_WORLD (MPI initialised with at least
/// MPI_THREAD_FUNNELED: only the main thread of each rank calls MPI; at
/// least two ranks). Returns the process exit code, the same on every rank:
/// 0 every case converged, 2 bad input, a changed study refused or ranks
/// that read different studies, 3 some case failed, 4 interrupted, 5 the
/// database could not be written.
int RunStudyOnRanks(const MpiStudyOptions& options);

}  // namespace sssp::sweep
