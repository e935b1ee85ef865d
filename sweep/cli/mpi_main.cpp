// sssp-mpi: `sssp study run` across MPI ranks, e.g.
//   mpirun -n 5 build/sssp-mpi studies/baseline-lhs.json --db results.sqlite
// Rank 0 stores; ranks 1..N-1 evaluate on every core (an optimize study:
// its starts, start s on rank 1 + s mod (N-1)). Exit codes
// (sweep/cli/exit_codes.h) as `sssp study run`: 0 all converged, 1 usage,
// 2 bad input, 3 some case failed, 4 interrupted, 5 database error.
// docs/sweep.md §MPI.
#include <mpi.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <limits>

#include "engine/version/build_info.h"
#include "sweep/cli/exit_codes.h"
#include "sweep/cli/last_resort.h"
#include "sweep/cli/mpi_optimize.h"
#include "sweep/cli/number_option.h"
#include "sweep/cli/path_option.h"
#include "sweep/cli/stop_signals.h"
#include "sweep/distributed/mpi_study.h"

namespace {

// The library says how the study ended; the exit code is the program's.
int ExitCodeOf(sssp::sweep::MpiStudyOutcome outcome) {
  using sssp::sweep::MpiStudyOutcome;
  switch (outcome) {
    case MpiStudyOutcome::kAllConverged:
      return sssp::cli::kExitOk;
    case MpiStudyOutcome::kBadInput:
      return sssp::cli::kExitBadInput;
    case MpiStudyOutcome::kSomeCaseFailed:
      return sssp::cli::kExitNotConverged;
    case MpiStudyOutcome::kInterrupted:
      return sssp::cli::kExitInterrupted;
    case MpiStudyOutcome::kDatabaseError:
      return sssp::cli::kExitDatabase;
  }
  return sssp::cli::kExitInternalError;
}

// Whether the MPI library lets a rank's threads run while only its main
// thread calls MPI (MPI_THREAD_FUNNELED); rank 0 says so when it does not.
bool OffersFunneledThreads(int provided, int rank) {
  if (provided >= MPI_THREAD_FUNNELED) return true;
  if (rank == 0) {
    std::cerr << "error: this MPI library offers no MPI_THREAD_FUNNELED support, which "
                 "sssp-mpi needs (its ranks run threads)\n";
  }
  return false;
}

// sssp-mpi's arguments: the study file, the database and the options.
void AddOptions(CLI::App& app, sssp::sweep::MpiStudyOptions& options, std::string& study,
                std::string& db) {
  app.add_option("STUDY", study, "Study definition (JSON)")->required();
  app.add_option("--db", db, "Results database (SQLite)")
      ->required()
      ->check(sssp::cli::NonEmptyPath());
  app.add_option("--threads", options.threads, "Worker threads per evaluating rank (0: all cores)")
      ->check(sssp::cli::IntegerRange(0, std::numeric_limits<int>::max()));
  app.add_option("--chunk", options.chunk_cases,
                 "Cases handed to a rank at a time (0, the default: twice its threads, at least 8)")
      ->check(sssp::cli::IntegerRange(0, std::numeric_limits<int>::max()));
  app.add_flag("--extend", options.extend, "Add new cases to a changed study of the same name");
  app.add_flag("--rerun", options.rerun,
               "Evaluate every stored case again under this sssp (after an engine change)");
  app.add_option("--warm-start", options.warm_start,
                 "base: every rank evaluates the base case first and starts every case from its "
                 "converged state; off: cold. Overrides the study's \"warm_start\"")
      ->check(CLI::IsMember({"off", "base"}));
  app.add_option("--progress-seconds", options.progress_seconds,
                 "Seconds between progress lines when not on a terminal (default 10; 0: none)")
      ->check(sssp::cli::NonNegativeSeconds("none"));
  app.add_option("--max-steps", options.max_steps, "Per-case budget: integration steps")
      ->check(sssp::cli::IntegerRange(1, std::numeric_limits<long long>::max()));
  app.add_option("--max-rhs", options.max_rhs, "Per-case budget: equations-of-motion evaluations")
      ->check(sssp::cli::IntegerRange(1, std::numeric_limits<long long>::max()));
  app.add_option("--max-wall-s", options.max_wall_s,
                 "Per-case budget: wall-clock seconds from a case's start (0: none; the one "
                 "budget that is not deterministic; a case past it fails wall_time_exceeded)")
      ->check(sssp::cli::NonNegativeSeconds("no limit"));
  app.set_version_flag("--version", "sssp-mpi " + sssp::DescribeBuild());
  app.footer(sssp::cli::HelpFooter(
      "mpirun -n 5 sssp-mpi studies/baseline-lhs.json --db results.sqlite",
      {sssp::cli::kExitBadInput, sssp::cli::kExitNotConverged, sssp::cli::kExitInterrupted,
       sssp::cli::kExitDatabase}));
}

}  // namespace

int main(int argc, char** argv) {
  // SIGINT/SIGTERM/SIGHUP/SIGPIPE: hand out nothing more, finish and commit what is in
  // flight, exit 4; a second signal exits 4 at once.
  sssp::cli::InstallStopSignals();
  sssp::cli::EnableGracefulStop();
  // Only the main thread of a rank calls MPI; the oneTBB threads that
  // evaluate cases never do.
  int provided = MPI_THREAD_SINGLE;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  if (!OffersFunneledThreads(provided, rank)) {
    MPI_Finalize();
    return sssp::cli::kExitUsage;
  }
  sssp::sweep::MpiStudyOptions options;
  options.stop = &sssp::cli::StopRequested();
  options.messages = &std::cerr;
  options.summary = &std::cout;
  // An optimize study's starts are the work (sweep/cli/mpi_optimize.h).
  int ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const sssp::sweep::MpiDatabaseSteps optimize = sssp::sweep::OptimizeStepsOnRanks(options, ranks);
  options.optimize = &optimize;
  std::string study, db;
  CLI::App app{"Run a study across MPI ranks: rank 0 writes the database, the others evaluate"};
  AddOptions(app, options, study, db);
  int code = 0;
  try {
    app.parse(argc, argv);
    options.study_file = study;
    options.db = db;
    code = ExitCodeOf(sssp::sweep::RunStudyOnRanks(options));
  } catch (const CLI::ParseError& e) {
    // Help and version exit 0; a usage error exits 1 (printed by rank 0 only).
    code = rank == 0 ? app.exit(e) : e.get_exit_code();
    if (code != 0) code = sssp::cli::kExitUsage;
  } catch (const sssp::sweep::MpiStudyAborted& e) {
    // Rank 0 cannot go on and the others wait for it: the whole job ends.
    std::cerr << "error: " << e.what() << '\n';
    MPI_Abort(MPI_COMM_WORLD, ExitCodeOf(e.outcome()));
  } catch (...) {
    // The handler of last resort: one rank cannot go on, and the others would
    // wait for it for ever, so the whole job ends with the code.
    code = sssp::cli::RunGuarded([]() -> int { throw; });
    std::cerr << "sssp-mpi: rank " << rank << " stops the job\n";
    MPI_Abort(MPI_COMM_WORLD, code);
  }
  MPI_Finalize();
  return code;
}
