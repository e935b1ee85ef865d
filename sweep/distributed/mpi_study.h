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
#include <functional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/synthesis/case_evaluation.h"

namespace sssp::sweep {

struct Study;
struct MpiDatabaseSteps;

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
  /// commit the chunks in flight, end kInterrupted.
  const std::atomic<bool>* stop = nullptr;
  /// Where the study writes, which the program chooses (sssp-mpi: its
  /// standard error and output; a null stream when unset): `messages` takes
  /// errors, warnings, notes and rank 0's progress line, `summary` the lines
  /// that say what ran and what was stored.
  std::ostream* messages = nullptr;
  std::ostream* summary = nullptr;
  /// How an optimize study runs (its starts, not a list of cases, are the
  /// work: MpiDatabaseSteps); null: such a study is refused (bad input).
  const MpiDatabaseSteps* optimize = nullptr;
};

/// How a study on ranks ended, the same on every rank. The library says what
/// happened; the program (sweep/cli/mpi_main.cpp) says which exit code that is.
enum class MpiStudyOutcome {
  kAllConverged,  ///< every case converged
  /// the study cannot be read, a changed study was refused, ranks read
  /// different studies, or there are fewer than two ranks
  kBadInput,
  kSomeCaseFailed,  ///< it ran, but some case did not converge
  kInterrupted,     ///< stopped (options.stop); what was committed is kept
  kDatabaseError,   ///< the results database could not be used
};

/// A study whose work is not a list of cases (an optimize study: its starts,
/// each a sequence of evaluations) runs on ranks as copies of the database,
/// in steps that the layer that knows the work gives (sweep/cli/mpi_optimize.cpp);
/// RunStudyOnRanks moves the databases between the ranks: rank 0 prepares
/// options.db; every worker gets a copy of it as prepared (so it replays
/// what is stored) and runs its share of the work into that copy; rank 0
/// gets each worker's copy back and finishes the study from them. A step
/// says how it ended; an exception it throws ends the job (MPI_Abort).
struct MpiDatabaseSteps {
  /// Rank 0: registers the study in options.db and stores what every share needs.
  std::function<MpiStudyOutcome(const Study& study)> prepare;
  /// Worker `worker` of `workers` (1-based): runs its share into `copy`.
  std::function<MpiStudyOutcome(const Study& study, const std::filesystem::path& copy, int worker,
                                int workers)>
      run_share;
  /// Rank 0: the workers' copies (in worker order; each with the outcome of
  /// its share) into options.db, and the study's end.
  std::function<MpiStudyOutcome(const Study& study,
                                const std::vector<std::filesystem::path>& copies,
                                const std::vector<MpiStudyOutcome>& outcomes)>
      finish;
};

/// Thrown on rank 0 when the job cannot go on and the other ranks would wait
/// for ever (a rank sent a report rank 0 cannot read): the caller ends the
/// whole job (MPI_Abort) with the exit code of `outcome()`.
class MpiStudyAborted : public std::runtime_error {
 public:
  MpiStudyAborted(MpiStudyOutcome outcome, const std::string& message)
      : std::runtime_error(message), outcome_(outcome) {}
  MpiStudyOutcome outcome() const { return outcome_; }

 private:
  MpiStudyOutcome outcome_;
};

/// Runs the study on MPI_COMM_WORLD (MPI initialised with at least
/// MPI_THREAD_FUNNELED: only the main thread of each rank calls MPI; at
/// least two ranks). Returns the outcome, the same on every rank.
MpiStudyOutcome RunStudyOnRanks(const MpiStudyOptions& options);

/// A case's budget on the ranks: the study's, with the options' overrides.
synthesis::CaseBudget MpiCaseBudget(const Study& study, const MpiStudyOptions& options);

}  // namespace sssp::sweep
