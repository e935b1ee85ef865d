#include "sweep/cli/study_command.h"

#include <unistd.h>

#include <cstdio>
#include <iostream>
#include <limits>

#include "engine/input/diagnostics.h"
#include "engine/input/json_case.h"
#include "engine/version/build_info.h"
#include "sweep/cli/exit_codes.h"
#include "sweep/cli/input_limits.h"
#include "sweep/cli/number_option.h"
#include "sweep/cli/optimize_command.h"
#include "sweep/cli/path_option.h"
#include "sweep/cli/stop_signals.h"
#include "sweep/cli/store_notes.h"
#include "sweep/runner/study_runner.h"
#include "sweep/store/case_status.h"
#include "sweep/store/results_store.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"

namespace sssp::sweep {
namespace {

using cli::kExitBadInput;
using cli::kExitDatabase;
using cli::kExitInterrupted;
using cli::kExitNotConverged;
using cli::kExitUsage;

std::string Plural(std::int64_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

void PrintReport(const StudyReport& r, bool definition) {
  std::cout << "study " << r.name << " (" << r.mode << ", " << r.status << ")\n"
            << "  created " << r.created << ", updated " << r.updated << ", digest " << r.digest
            << '\n'
            << "  engine sssp " << r.engine_version;
  if (!r.started.empty()) {
    std::cout << "; last run " << r.started << " to " << (r.finished.empty() ? "-" : r.finished)
              << " on " << r.host << ", " << Plural(r.threads, "thread") << ", "
              << Plural(r.ranks, "rank") << " (commit " << r.sssp_commit << ", " << r.build_type
              << ", " << r.compiler << ")";
  }
  std::cout << '\n';
  if (r.shard.count > 1)
    std::cout << "  shard " << r.shard.Name() << ": this database holds that shard's cases\n";
  if (r.warm_start == "base")
    std::cout << "  warm start: every case started from the base case's converged state\n";
  std::cout << "  cases " << r.total << ": " << r.converged << " converged, " << r.failed
            << " failed, " << r.pending << " pending\n";
  for (const auto& [code, n] : r.failures) std::cout << "    failed " << code << ": " << n << '\n';
  std::cout << "  table " << r.table << '\n';
  if (definition) std::cout << "  definition: " << r.definition << '\n';
}

}  // namespace

StudyCommand::StudyCommand(CLI::App& app) {
  study_ = app.add_subcommand("study", "Run a design-space study into a results database");
  study_->require_subcommand(1);
  study_->footer(cli::HelpFooter(
      "sssp study run studies/payload-sweep.json --db results.sqlite",
      {kExitBadInput, kExitNotConverged, kExitInterrupted, kExitDatabase},
      "interrupted (SIGINT, SIGTERM, SIGHUP, a closed pipe): finished cases are stored; rerun to "
      "resume"));

  run_ = study_->add_subcommand(
      "run", "Evaluate a study's cases (resumable: stored cases are not evaluated again)");
  run_->add_option("STUDY", file_, "Study definition (JSON)")->required();
  run_->add_option("--db", db_, "SQLite results database (created when absent)")
      ->required()
      ->check(cli::NonEmptyPath());
  run_->add_option("--threads", threads_, "Worker threads (default: every core)")
      ->check(cli::IntegerRange(0, std::numeric_limits<int>::max()));
  run_->add_flag("--extend", extend_,
                 "Accept a changed study of the same name: add its new cases, keep stored ones");
  run_->add_flag("--rerun", rerun_,
                 "Evaluate every stored case again under this sssp (after an engine change)");
  run_->add_option("--shard", shard_,
                   "Evaluate only shard I of N into this database: the cases whose case index i "
                   "has i mod N = I-1 (join the shards with `sssp db merge`)")
      ->check([](const std::string& text) {
        std::string error;
        return ParseShard(text, &error) ? std::string() : error;
      });
  run_->add_option("--warm-start", warm_start_,
                   "base: evaluate the base case first and start every case from its converged "
                   "state (steering, stage sizing, GIS slopes); off: every case starts cold. "
                   "Overrides the study's \"warm_start\" (default off)")
      ->check(CLI::IsMember({"off", "base"}));
  run_->add_option("--commit-every", commit_every_, "Commit after this many cases (default 64)")
      ->check(cli::IntegerRange(1, std::numeric_limits<int>::max()));
  run_->add_option("--commit-seconds", commit_seconds_,
                   "Commit at least this often, in seconds (default 2)")
      ->check(cli::NonNegativeSeconds(""));
  run_->add_option("--progress-seconds", progress_seconds_,
                   "Seconds between progress lines when not on a terminal (default 10; 0: none)")
      ->check(cli::NonNegativeSeconds("none"));
  run_->add_option("--max-steps", max_steps_, "Per-case budget: integration steps")
      ->check(cli::IntegerRange(1, std::numeric_limits<long long>::max()));
  run_->add_option("--max-rhs", max_rhs_, "Per-case budget: equations-of-motion evaluations")
      ->check(cli::IntegerRange(1, std::numeric_limits<long long>::max()));
  run_->add_option("--max-wall-s", max_wall_s_,
                   "Per-case budget: wall-clock seconds from a case's start (0: none; the one "
                   "budget that is not deterministic; a case past it fails wall_time_exceeded)")
      ->check(cli::NonNegativeSeconds("no limit"));
  run_->footer(study_->get_footer());
  limits_.AddStudyOptions(run_);

  status_ = study_->add_subcommand("status", "Counts and definition of the stored studies");
  status_->add_option("--db", db_, "SQLite results database")
      ->required()
      ->check(cli::NonEmptyPath());
  status_->add_option("--study", name_, "Only this study");
  status_->footer(cli::HelpFooter("sssp study status --db results.sqlite --study payload_sweep",
                                  {kExitBadInput, kExitDatabase}));

  expand_ = study_->add_subcommand("expand", "List a study's cases without evaluating them");
  expand_->add_option("STUDY", file_, "Study definition (JSON)")->required();
  expand_->footer(cli::HelpFooter("sssp study expand studies/baseline-lhs.json", {kExitBadInput}));
  limits_.AddStudyOptions(expand_);

  case_ = study_->add_subcommand("case", "Print a stored case's full input as a JSON case");
  case_->add_option("--db", db_, "SQLite results database")->required()->check(cli::NonEmptyPath());
  case_->add_option("--study", name_, "The study")->required();
  CLI::Option* case_index =
      case_->add_option("--case", case_index_, "The case_index")
          ->check(cli::IntegerRange(0, std::numeric_limits<long long>::max()));
  CLI::Option* optimum = case_->add_flag(
      "--optimum", optimum_, "The stored optimum of an optimize study (docs/optimize.md)");
  case_index->excludes(optimum);
  case_->footer(cli::HelpFooter(
      "sssp study case --db results.sqlite --study payload_sweep --case 3 > case3.json\n"
      "  sssp study case --db min-glow.sqlite --study convair_1970_min_glow --optimum > "
      "optimum.json",
      {kExitBadInput, kExitDatabase}));
}

bool StudyCommand::parsed() const { return study_->parsed(); }

int StudyCommand::Run() const {
  try {
    if (expand_->parsed()) return Expand();
    if (status_->parsed()) return ShowStatus();
    if (case_->parsed()) return ShowCase();
    if (run_->parsed()) return RunStudy();
    return kExitUsage;
  } catch (const input::InputError& e) {
    for (const input::Diagnostic& d : e.errors()) std::cerr << d.Format() << '\n';
    return kExitBadInput;
  } catch (const StoreError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitDatabase;
  }
}

int StudyCommand::Expand() const {
  const Study study = ReadStudyFile(file_, limits_.study());
  const Expansion expansion(study);
  std::cout << "# study " << study.name << ": " << Plural(expansion.size(), "case") << ", "
            << DesignTypeName(study.design.type) << " design, digest "
            << StudyDigest(study, expansion) << "\nindex\tidentity\trole";
  for (const Variable& v : study.variables) std::cout << '\t' << v.name;
  std::cout << '\n';
  for (std::int64_t i = 0; i < expansion.size(); ++i) {
    const StudyCase c = expansion.At(i);
    std::cout << c.index << '\t' << c.identity << '\t' << RoleText(c.role);
    if (c.role_variable >= 0) std::cout << ':' << study.variables[c.role_variable].name;
    for (double v : c.values) {
      char text[32];
      std::snprintf(text, sizeof text, "%.17g", v);
      std::cout << '\t' << text;
    }
    std::cout << '\n';
  }
  return 0;
}

int StudyCommand::ShowStatus() const {
  auto store = ResultsStore::OpenReadOnly(db_);
  cli::PrintOpenNotes(*store);
  std::vector<std::string> names =
      name_.empty() ? store->StudyNames() : std::vector<std::string>{name_};
  if (names.empty()) std::cout << db_ << ": no studies\n";
  for (const std::string& name : names) {
    auto report = store->Report(name);
    if (!report) {
      std::cerr << db_ << ": error: no study named '" << name << "'\n";
      return kExitBadInput;
    }
    PrintReport(*report, true);
    PrintOptimizeStatus(*store, name, std::cout);
  }
  return 0;
}

int StudyCommand::ShowCase() const {
  if (!optimum_ && case_index_ < 0) {
    std::cerr << "study case: give --case N or --optimum\n";
    return kExitUsage;
  }
  auto store = ResultsStore::OpenReadOnly(db_);
  if (!store->Info(name_)) {
    std::cerr << db_ << ": error: no study named '" << name_ << "'\n";
    return kExitBadInput;
  }
  std::int64_t case_index = case_index_;
  if (optimum_) {
    std::string error;
    const std::optional<std::int64_t> stored = StoredOptimumCase(*store, name_, &error);
    if (!stored) {
      std::cerr << db_ << ": error: " << error << '\n';
      return kExitBadInput;
    }
    case_index = *stored;
  }
  const std::optional<model::CaseInput> input = store->StoredCaseInput(name_, case_index);
  if (!input) {
    std::cerr << db_ << ": error: study '" << name_ << "' has no case " << case_index << '\n';
    return kExitBadInput;
  }
  std::cout << input::CaseToJson(*input).dump(2) << '\n';
  return 0;
}

RunOptions StudyCommand::StudyRunOptions(const Study& study) const {
  RunOptions options;
  options.threads = cli::CheckedThreads(threads_);
  options.mode = study.mode;
  options.budget = study.budget;
  if (max_steps_ > 0) options.budget.max_integration_steps = max_steps_;
  if (max_rhs_ > 0) options.budget.max_rhs_evaluations = max_rhs_;
  if (max_wall_s_ >= 0) options.budget.max_wall_s = max_wall_s_;
  options.commit_every = commit_every_;
  options.commit_seconds = commit_seconds_;
  options.progress = &std::cerr;
  options.progress_is_terminal = isatty(STDERR_FILENO) != 0;
  options.progress_seconds = progress_seconds_;
  options.stop = &cli::StopRequested();
  return options;
}

RegisterOptions StudyCommand::StudyRegistration() const {
  RegisterOptions registration;
  registration.extend = extend_;
  registration.rerun = rerun_;
  registration.engine_version = std::string(GetBuildInfo().version);
  if (!shard_.empty()) {
    std::string error;
    registration.shard = *ParseShard(shard_, &error);  // checked by the option
  }
  return registration;
}

namespace {

// The run's first line: the study, its cases and what the store holds of them.
void PrintRunStart(const Study& study, const std::string& file, const RegisterOptions& registration,
                   const RegisterResult& registered, std::int64_t to_run) {
  if (!registered.note.empty()) std::cerr << file << ": note: " << registered.note << '\n';
  std::cout << "study " << study.name << " (" << synthesis::EvaluationModeName(study.mode) << ", "
            << DesignTypeName(study.design.type) << "): " << Plural(registered.total_cases, "case")
            << (registration.shard.count > 1 ? " (shard " + registration.shard.Name() + ")"
                                             : std::string())
            << ", " << registered.total_cases - to_run << " already stored, " << to_run
            << " to run";
  if (registered.outcome == Registration::kExtended)
    std::cout << " (extended: " << registered.added_cases << " new)";
  if (registered.outcome == Registration::kRerun)
    std::cout << " (rerun: every case again under sssp " << registration.engine_version << ")";
  if (study.warm_start == WarmStartMode::kBase && to_run > 0)
    std::cout << " (warm start: the base case first, then every case from it)";
  std::cout << '\n' << std::flush;
}

// What the run did, the study's counts, and the exit code.
int ReportRun(const Study& study, const std::string& file, const std::string& db,
              ResultsStore& store, const StudyRunOutcome& run) {
  if (!run.warm_start_note.empty())
    std::cerr << file << ": warning: " << run.warm_start_note << '\n';
  const RunSummary& summary = run.summary;
  char rate[64];
  std::snprintf(rate, sizeof rate, "%.1f",
                summary.wall_s > 0 ? summary.evaluated / summary.wall_s : 0.0);
  std::cout << "evaluated " << summary.evaluated << " in " << summary.wall_s << " s (" << rate
            << " cases/s): " << summary.converged << " converged, " << summary.failed
            << " failed\n";
  for (const auto& [code, n] : summary.failures)
    std::cout << "  failed " << code << ": " << n << '\n';
  if (summary.already_stored > 0)
    std::cout << "  " << summary.already_stored
              << " evaluated here were stored first by another run\n";
  std::optional<StudyReport> report;
  try {
    report = store.Report(study.name);
  } catch (const StoreError&) {
    // A full disk may refuse even the read: the error below says what matters.
  }
  if (report) PrintReport(*report, false);
  if (!summary.store_error.empty()) {
    std::cerr << db << ": error: " << summary.store_error << "; " << summary.evaluated
              << " cases of this run are committed\n";
    return kExitDatabase;
  }
  if (summary.interrupted) {
    std::cerr << "interrupted: " << summary.evaluated << " cases committed; run again to resume\n";
    return kExitInterrupted;
  }
  if (!run.complete && report && report->pending > 0) {
    std::cout << "note: " << report->pending
              << " cases are held by another run of this study, which stores them\n";
  }
  return report && report->failed > 0 ? kExitNotConverged : 0;
}

}  // namespace

int StudyCommand::RunStudy() const {
  // From here a signal stops the run cleanly: before registration nothing
  // is written; after it, the study is marked interrupted, never left running.
  cli::EnableGracefulStop();
  Study study = ReadStudyFile(file_, limits_.study());
  if (!warm_start_.empty()) SetWarmStart(&study, *ParseWarmStartMode(warm_start_));
  if (cli::StopRequested()) {
    std::cerr << "interrupted before any case ran; run again to start\n";
    return kExitInterrupted;
  }
  const RunOptions options = StudyRunOptions(study);
  const RegisterOptions registration = StudyRegistration();
  if (study.design.type == DesignType::kOptimize)
    return RunOptimizeStudy(study, file_, db_, options, registration);
  ResultsStore store(db_);
  cli::PrintOpenNotes(store);
  const StudyRunOutcome run =
      RunStudyInStore(study, store, registration, options,
                      [&](const RegisterResult& registered, std::int64_t to_run) {
                        PrintRunStart(study, file_, registration, registered, to_run);
                      });
  if (run.registered.outcome == Registration::kRefused) {
    std::cerr << file_ << ": error: " << run.registered.message << '\n';
    return kExitBadInput;
  }
  return ReportRun(study, file_, db_, store, run);
}

}  // namespace sssp::sweep
