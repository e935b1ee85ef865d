#include "sweep/cli/mpi_optimize.h"

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "engine/input/deck.h"
#include "engine/input/diagnostics.h"
#include "engine/version/build_info.h"
#include "sweep/cli/exit_codes.h"
#include "sweep/cli/optimize_command.h"
#include "sweep/optimize/optimize_design.h"
#include "sweep/optimize/optimizer.h"
#include "sweep/store/merge.h"
#include "sweep/store/results_store.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"

namespace sssp::sweep {
namespace {

// The exit code `sssp study run` gives, as the outcome sssp-mpi maps back to it.
MpiStudyOutcome OutcomeOfExit(int code) {
  switch (code) {
    case cli::kExitOk:
      return MpiStudyOutcome::kAllConverged;
    case cli::kExitNotConverged:
      return MpiStudyOutcome::kSomeCaseFailed;
    case cli::kExitInterrupted:
      return MpiStudyOutcome::kInterrupted;
    case cli::kExitDatabase:
      return MpiStudyOutcome::kDatabaseError;
    default:
      return MpiStudyOutcome::kBadInput;
  }
}

// The optimizer's options on one rank: its threads, the per-case budget with
// sssp-mpi's overrides, the stop flag and (rank 0) the progress line.
OptimizeOptions RankOptions(const Study& study, const MpiStudyOptions& options, bool progress) {
  OptimizeOptions run;
  run.threads = options.threads;
  run.budget = MpiCaseBudget(study, options);
  run.stop = options.stop;
  run.progress = progress ? options.messages : nullptr;
  run.progress_seconds = options.progress_seconds;
  return run;
}

// How a part of the run ended, said where sssp study run says it.
MpiStudyOutcome OutcomeOfRun(const OptimizeResult& result, const std::string& file,
                             const std::string& db) {
  if (!result.store_error.empty()) {
    std::cerr << db << ": error: " << result.store_error << '\n';
    return MpiStudyOutcome::kDatabaseError;
  }
  if (!result.input_error.empty()) {
    std::cerr << file << ": error: " << result.input_error << '\n';
    return MpiStudyOutcome::kBadInput;
  }
  return result.interrupted ? MpiStudyOutcome::kInterrupted : MpiStudyOutcome::kAllConverged;
}

// Runs the optimization of the stored `study` in `db` as `run` says, in one
// run of the store (StartRun .. FinishRun, clean only when `finishes`).
OptimizeResult RunInStore(const Study& study, const OptimizeDesign& design, const std::string& db,
                          const OptimizeOptions& run, int ranks, bool finishes) {
  ResultsStore store(db);
  const std::optional<StudyInfo> info = store.Info(study.name);
  OptimizeResult result;
  if (!info) {
    result.store_error = "no study " + study.name;
    return result;
  }
  const std::int64_t writer = store.StartRun(info->study_id, CurrentProvenance(run.threads, ranks));
  std::string error;
  std::optional<OptimizeResult> ran =
      RunOptimization(study, design, store, info->study_id, writer, run, &error);
  if (ran)
    result = std::move(*ran);
  else
    result.store_error = error;
  const bool clean =
      finishes && !result.interrupted && result.store_error.empty() && result.input_error.empty();
  store.FinishRun(info->study_id, writer, clean);
  return result;
}

// Rank 0, first: the study registered (a changed design refused without
// --extend) and every start's first point evaluated, which every share needs
// for its penalty's reference: a shard that holds no start evaluates only those.
MpiStudyOutcome Prepare(const Study& study, const MpiStudyOptions& options, int ranks) {
  const std::string file = options.study_file.string(), db = options.db.string();
  try {
    const OptimizeDesign design =
        ReadOptimizeDesign(study, input::ReadTextFile(file, input::kDefaultMaxFileBytes));
    {
      ResultsStore store(db);
      RegisterOptions registration;
      registration.extend = options.extend;
      registration.rerun = options.rerun;
      registration.engine_version = std::string(GetBuildInfo().version);
      const RegisterResult registered = store.RegisterStudy(study, Expansion(study), registration);
      if (registered.outcome == Registration::kRefused) {
        std::cerr << file << ": error: " << registered.message << '\n';
        return MpiStudyOutcome::kBadInput;
      }
      if (!AcceptOptimizeDesign(store, study, file, registered, registration))
        return MpiStudyOutcome::kBadInput;
      std::cout << "study " << study.name << " (optimize) on " << ranks - 1
                << " evaluating ranks: " << design.starts << " starts, start s on rank "
                << "1 + s mod " << ranks - 1 << "; " << registered.total_cases
                << " evaluations stored\n"
                << std::flush;
    }
    OptimizeOptions run = RankOptions(study, options, false);
    run.shard = {design.starts + 1, design.starts + 1};
    return OutcomeOfRun(RunInStore(study, design, db, run, ranks, false), file, db);
  } catch (const input::InputError& e) {
    for (const input::Diagnostic& d : e.errors()) std::cerr << d.Format() << '\n';
    if (e.errors().empty()) std::cerr << e.what() << '\n';
    return MpiStudyOutcome::kBadInput;
  } catch (const StoreError& e) {
    std::cerr << db << ": error: " << e.what() << '\n';
    return MpiStudyOutcome::kDatabaseError;
  }
}

// A worker: the starts of its shard into its copy of rank 0's database.
MpiStudyOutcome RunShare(const Study& study, const MpiStudyOptions& options,
                         const std::filesystem::path& copy, int worker, int workers) {
  const std::string file = options.study_file.string();
  OptimizeOptions run = RankOptions(study, options, false);
  run.shard = {worker, workers};
  const OptimizeResult result =
      RunInStore(study, ReadOptimizeDesign(study), copy.string(), run, 1, false);
  std::string starts;
  for (const OptimizeStart& s : result.starts)
    starts += (starts.empty() ? "" : ", ") + std::to_string(s.start);
  std::cout << ("rank " + std::to_string(worker) + ": start" +
                (result.starts.size() == 1 ? " " : "s ") + (starts.empty() ? "none" : starts) +
                ": " + std::to_string(result.evaluated) + " evaluated (" +
                std::to_string(result.failed) + " failed), " + std::to_string(result.replayed) +
                " from the store\n")
            << std::flush;
  return OutcomeOfRun(result, file, copy.string() + " (rank " + std::to_string(worker) + ")");
}

// Rank 0, last: every worker's evaluations stored, then (when every share
// ran to its end) the study finished: every start replayed from the store,
// the post-optimal steps run and the result stored and printed.
MpiStudyOutcome Finish(const Study& study, const MpiStudyOptions& options, int ranks,
                       const std::vector<std::filesystem::path>& copies,
                       const std::vector<MpiStudyOutcome>& outcomes) {
  const std::string file = options.study_file.string(), db = options.db.string();
  try {
    {
      ResultsStore store(db);
      const std::int64_t copied = MergeOptimizerEvaluations(store, study.name, copies);
      std::cout << "rank 0 stored " << copied << " evaluations of " << copies.size()
                << " ranks' starts\n"
                << std::flush;
    }
    for (MpiStudyOutcome outcome : outcomes) {
      if (outcome == MpiStudyOutcome::kAllConverged) continue;
      if (outcome == MpiStudyOutcome::kInterrupted)
        std::cerr << "interrupted: the evaluations that ran are stored; run again to resume\n";
      return outcome;
    }
    const OptimizeDesign design = ReadOptimizeDesign(study);
    const OptimizeResult result =
        RunInStore(study, design, db, RankOptions(study, options, true), ranks, true);
    return OutcomeOfExit(ReportOptimizeResult(study, design, file, db, result));
  } catch (const MergeRefused& e) {
    std::cerr << db << ": error: " << e.what() << '\n';
    return MpiStudyOutcome::kDatabaseError;
  } catch (const StoreError& e) {
    std::cerr << db << ": error: " << e.what() << '\n';
    return MpiStudyOutcome::kDatabaseError;
  }
}

}  // namespace

MpiDatabaseSteps OptimizeStepsOnRanks(const MpiStudyOptions& options, int ranks) {
  MpiDatabaseSteps steps;
  steps.prepare = [&options, ranks](const Study& study) { return Prepare(study, options, ranks); };
  steps.run_share = [&options](const Study& study, const std::filesystem::path& copy, int worker,
                               int workers) {
    try {
      return RunShare(study, options, copy, worker, workers);
    } catch (const StoreError& e) {
      std::cerr << "rank " << worker << ": " << copy.string() << ": error: " << e.what() << '\n';
      return MpiStudyOutcome::kDatabaseError;
    }
  };
  steps.finish = [&options, ranks](const Study& study,
                                   const std::vector<std::filesystem::path>& copies,
                                   const std::vector<MpiStudyOutcome>& outcomes) {
    return Finish(study, options, ranks, copies, outcomes);
  };
  return steps;
}

}  // namespace sssp::sweep
