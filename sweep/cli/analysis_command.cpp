#include "sweep/cli/analysis_command.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <limits>

#include "engine/input/diagnostics.h"
#include "engine/version/build_info.h"
#include "sweep/analysis/expectations.h"
#include "sweep/analysis/results_reader.h"
#include "sweep/analysis/sampled_sensitivity.h"
#include "sweep/analysis/sensitivity.h"
#include "sweep/analysis/trade.h"
#include "sweep/cli/exit_codes.h"
#include "sweep/cli/input_limits.h"
#include "sweep/cli/number_option.h"
#include "sweep/cli/output_file.h"
#include "sweep/cli/path_option.h"
#include "sweep/cli/scratch_directory.h"
#include "sweep/cli/stop_signals.h"
#include "sweep/cli/store_notes.h"
#include "sweep/cli/study_command.h"
#include "sweep/runner/study_runner.h"
#include "sweep/store/results_store.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"

namespace sssp::sweep {
namespace {

using cli::kExitBadInput;
using cli::kExitCheckFailed;
using cli::kExitDatabase;
using cli::kExitInterrupted;
using cli::kExitUsage;

void PrintDiagnostics(const std::vector<input::Diagnostic>& errors) {
  for (const input::Diagnostic& d : errors) std::cerr << d.Format() << '\n';
}

// The database of one `sssp check` without --db, in a scratch directory of
// its own (scratch_directory.h); the handler removes its files on a second
// signal.
class ScratchDatabase {
 public:
  ScratchDatabase() : directory_("sssp-check") {
    if (directory_.path().empty()) {
      throw StoreError("cannot create a scratch directory: " + std::string(std::strerror(errno)) +
                       " (give --db FILE)");
    }
    path_ = directory_.path() / "check.sqlite";
    cli::SetScratchDirectory(
        directory_.path().string(),
        {"check.sqlite", "check.sqlite-wal", "check.sqlite-shm", "check.sqlite-journal"});
  }
  ~ScratchDatabase() { cli::SetScratchDirectory("", {}); }
  ScratchDatabase(const ScratchDatabase&) = delete;
  ScratchDatabase& operator=(const ScratchDatabase&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  cli::ScratchDirectory directory_;
  std::filesystem::path path_;
};

// What `check` needs of `sssp study run`: register the study and evaluate
// what is not stored yet. Returns an exit code (0 when every case is
// stored), with the counts printed.
int RunStudy(const Study& study, ResultsStore& store, int threads) {
  // A signal from here on stops the run cleanly (the study marked interrupted).
  cli::EnableGracefulStop();
  RunOptions options;
  options.threads = cli::CheckedThreads(threads);
  options.stop = &cli::StopRequested();
  options.mode = study.mode;
  options.budget = study.budget;
  // Progress only on a terminal: a CI log gets the table alone.
  options.progress_is_terminal = isatty(STDERR_FILENO) != 0;
  options.progress = options.progress_is_terminal ? &std::cerr : nullptr;
  options.stop = &cli::StopRequested();
  RegisterOptions registration;
  registration.engine_version = std::string(GetBuildInfo().version);
  const StudyRunOutcome run = RunStudyInStore(
      study, store, registration, options, [&](const RegisterResult& r, std::int64_t to_run) {
        std::cout << "study " << study.name << ": " << r.total_cases << " cases, "
                  << r.total_cases - to_run << " already stored, " << to_run << " to run\n"
                  << std::flush;
      });
  if (run.registered.outcome == Registration::kRefused) {
    std::cerr << study.file.string() << ": error: " << run.registered.message << '\n';
    return kExitBadInput;
  }
  const RunSummary& summary = run.summary;
  char line[160];
  std::snprintf(line, sizeof line, "evaluated %lld in %.2f s: %lld converged, %lld failed\n",
                static_cast<long long>(summary.evaluated), summary.wall_s,
                static_cast<long long>(summary.converged), static_cast<long long>(summary.failed));
  std::cout << line;
  for (const auto& [code, n] : summary.failures)
    std::cout << "  failed " << code << ": " << n << '\n';
  if (!summary.store_error.empty()) {
    std::cerr << store.connection().path().string() << ": error: " << summary.store_error << '\n';
    return kExitDatabase;
  }
  if (!run.complete) {
    std::cerr << "interrupted: not every case ran; the check cannot hold\n";
    return kExitInterrupted;
  }
  return 0;
}

}  // namespace

AnalysisCommand::AnalysisCommand(CLI::App& app) {
  const std::vector<std::string> formats = {"table", "csv", "json"};
  sensitivity_ = app.add_subcommand(
      "sensitivity",
      "Derivatives, elasticities and exchange ratios of a one-at-a-time study (stored back as "
      "the tables sensitivities and exchange_ratios); correlations, regression and Sobol "
      "indices of a latin_hypercube, sobol or saltelli study (sample_sensitivities, "
      "sobol_indices)");
  sensitivity_->add_option("--db", db_, "SQLite results database")
      ->required()
      ->check(cli::NonEmptyPath());
  sensitivity_->add_option("--study", study_, "The study (default: the only one stored)");
  sensitivity_->add_option("--format", format_, "table (default), csv or json")
      ->check(CLI::IsMember(formats));
  sensitivity_
      ->add_option(
          "--tolerance", tolerance_,
          "Nonlinear when |forward - backward| > T * max(|forward|, |backward|) (default 0.05)")
      ->check(cli::NonNegativeReal());
  sensitivity_->add_option("--metric", metrics_, "Show only these metrics (repeatable)");
  sensitivity_->add_option(
      "--constrain", constrain_,
      "Exchange ratios at these fixed metrics (repeatable; 'all'; default glow_lb)");
  sensitivity_->add_flag("--no-store", no_store_, "Do not write the tables into the database");
  sensitivity_
      ->add_option("--bootstrap", bootstrap_,
                   "saltelli: bootstrap resamples of the Sobol indices (default 1000)")
      ->check(cli::IntegerRange(0, std::numeric_limits<int>::max()));
  sensitivity_
      ->add_option("--confidence", confidence_,
                   "saltelli: level of the bootstrap percentile intervals (default 0.95)")
      ->check(CLI::Range(0.0, 1.0).description("in (0, 1)"));
  sensitivity_->add_option("--bootstrap-seed", bootstrap_seed_,
                           "saltelli: seed of the bootstrap resampling (default 1)");
  sensitivity_->footer(cli::HelpFooter(
      "sssp sensitivity --db results.sqlite --study baseline_derivatives --format csv",
      {kExitBadInput, kExitDatabase}));

  trade_ = app.add_subcommand(
      "trade",
      "A metric across two variables of a grid (carpet-plot data); on a grid of more variables, "
      "the slice with every other variable at one level");
  trade_->add_option("--db", db_, "SQLite results database")
      ->required()
      ->check(cli::NonEmptyPath());
  trade_->add_option("--study", study_, "The study (default: the only one stored)");
  trade_->add_option("--x", x_, "Variable across the columns")->required();
  trade_->add_option("--y", y_, "Variable down the rows")->required();
  trade_->add_option("--metric", metric_, "The metric in the cells")->required();
  trade_->add_option(
      "--at", at_,
      "VAR=VALUE: hold a variable off the axes at this level (repeatable; a variable "
      "not given sits at the base case's value if that is a level, else at its "
      "middle level)");
  trade_->add_option("--format", format_, "table (default), csv or json")
      ->check(CLI::IsMember(formats));
  trade_->footer(cli::HelpFooter(
      "sssp trade --db results.sqlite --study tw_isp_grid --x liftoff_tw --y orbiter_isp_vac_s "
      "--metric glow_lb --at payload_lb=40000",
      {kExitBadInput, kExitDatabase}));

  check_ = app.add_subcommand(
      "check",
      "Run a study (resuming a stored one) and compare its sensitivities and metrics with "
      "expectations; exit 4 when any does not hold");
  check_->add_option("STUDY", file_, "Study definition (JSON, one_at_a_time)")->required();
  check_->add_option("--expect", expect_, "Expectations (schemas/expectations.schema.json)")
      ->required();
  check_->add_option("--db", db_, "SQLite results database (default: a scratch file)")
      ->check(cli::NonEmptyPath());
  check_->add_option("--threads", threads_, "Worker threads (default: every core)")
      ->check(cli::IntegerRange(0, std::numeric_limits<int>::max()));
  check_->footer(cli::HelpFooter(
      "sssp check studies/ci-sensitivity.json --expect studies/ci-sensitivity.expect.json",
      {kExitBadInput, kExitCheckFailed, kExitDatabase},
      "an expectation does not hold or could not be measured, or the run was interrupted"));
  limits_.AddStudyOptions(check_);
}

bool AnalysisCommand::parsed() const {
  return sensitivity_->parsed() || trade_->parsed() || check_->parsed();
}

int AnalysisCommand::Run() const {
  try {
    if (sensitivity_->parsed()) return RunSensitivity();
    if (trade_->parsed()) return RunTrade();
    if (check_->parsed()) return RunCheck();
  } catch (const input::InputError& e) {
    PrintDiagnostics(e.errors());
    return kExitBadInput;
  } catch (const StoreError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitDatabase;
  }
  return kExitUsage;
}

std::optional<StudyHeader> AnalysisCommand::OpenHeader(ResultsStore& store, int* exit_code) const {
  std::string error;
  const std::string name = ResolveStudyName(store, study_, &error);
  std::optional<StudyHeader> header;
  if (!name.empty()) header = StudyReader::ReadHeader(store, name, &error);
  if (!header) {
    std::cerr << db_ << ": error: " << error << '\n';
    *exit_code = kExitBadInput;
  }
  return header;
}

std::optional<StoredStudy> AnalysisCommand::OpenStudy(ResultsStore& store,
                                                      const StudySelection& selection,
                                                      int* exit_code) const {
  std::string error;
  const std::string name = ResolveStudyName(store, study_, &error);
  std::optional<StoredStudy> study;
  if (!name.empty()) study = LoadStudy(store, name, &error, selection);
  if (!study) {
    std::cerr << db_ << ": error: " << error << '\n';
    *exit_code = kExitBadInput;
  }
  return study;
}

std::unique_ptr<ResultsStore> OpenAnalysisStore(const std::string& db, bool writable) {
  if (!std::filesystem::exists(db)) throw StoreError(db + ": no such database");
  std::unique_ptr<ResultsStore> store =
      writable ? std::make_unique<ResultsStore>(db) : ResultsStore::OpenReadOnly(db);
  cli::PrintOpenNotes(*store);
  return store;
}

int AnalysisCommand::RunSensitivity() const {
  const auto store = OpenAnalysisStore(db_, !no_store_);
  int exit_code = 0;
  const std::optional<StudyHeader> header = OpenHeader(*store, &exit_code);
  if (!header) return exit_code;
  // One-at-a-time derivatives read the base, minus and plus cases alone;
  // a sampled design's cases carry no role (saltelli's carry theirs), so
  // its measures read every case.
  StudySelection selection;
  if (!IsSampledDesign(header->design_type))
    selection.roles = {CaseRole::kBase, CaseRole::kMinus, CaseRole::kPlus};
  const std::optional<StoredStudy> study = OpenStudy(*store, selection, &exit_code);
  if (!study) return exit_code;
  for (const std::string& m : metrics_) {
    if (std::find(study->metrics.begin(), study->metrics.end(), m) == study->metrics.end()) {
      std::cerr << db_ << ": error: study '" << study->name << "' has no metric '" << m << "'\n";
      return kExitBadInput;
    }
  }
  if (IsSampledDesign(study->design_type)) return RunSampledSensitivity(*store, *study);
  std::string error;
  SensitivityOptions options;
  options.tolerance = tolerance_;
  const std::optional<SensitivityTable> table = ComputeSensitivities(*study, options, &error);
  if (!table) {
    std::cerr << db_ << ": error: " << error << '\n';
    return kExitBadInput;
  }
  if (!no_store_) StoreSensitivities(*store, *table);
  SensitivityFilter filter{metrics_, constrain_};
  if (filter.constrained.empty()) filter.constrained = {"glow_lb"};
  if (format_ == "csv")
    std::cout << FormatSensitivityCsv(*table, filter);
  else if (format_ == "json")
    std::cout << FormatSensitivityJson(*table, filter);
  else
    std::cout << FormatSensitivityTable(*table, filter);
  return 0;
}

int AnalysisCommand::RunSampledSensitivity(ResultsStore& store, const StoredStudy& study) const {
  SobolOptions options;
  options.bootstrap = bootstrap_;
  options.confidence = confidence_;
  options.seed = bootstrap_seed_;
  std::string error;
  const std::optional<SampledSensitivityTable> table =
      ComputeSampledSensitivities(study, options, &error);
  if (!table) {
    std::cerr << db_ << ": error: " << error << '\n';
    return kExitBadInput;
  }
  if (!no_store_) StoreSampledSensitivities(store, *table);
  if (format_ == "csv")
    std::cout << FormatSampledCsv(*table, metrics_);
  else if (format_ == "json")
    std::cout << FormatSampledJson(*table, metrics_);
  else
    std::cout << FormatSampledTable(*table, metrics_);
  return 0;
}

int AnalysisCommand::RunTrade() const {
  const auto store = OpenAnalysisStore(db_, false);
  int exit_code = 0;
  const std::optional<StudyHeader> header = OpenHeader(*store, &exit_code);
  if (!header) return exit_code;
  std::string error;
  const std::optional<std::vector<SliceLevel>> slice = ResolveSlice(*header, x_, y_, at_, &error);
  if (!slice) {
    std::cerr << db_ << ": error: " << error << '\n';
    return kExitBadInput;
  }
  StudySelection selection;
  selection.variables = {x_, y_};
  if (x_ == y_) selection.variables.pop_back();
  for (const SliceLevel& s : *slice) selection.variables.push_back(s.variable);
  selection.metrics = {metric_};
  std::optional<StudyReader> reader = StudyReader::Open(*store, header->name, selection, &error);
  if (!reader) {
    std::cerr << db_ << ": error: " << error << '\n';
    return kExitBadInput;
  }
  const std::optional<TradeTable> table = PivotTrade(*reader, x_, y_, metric_, *slice, &error);
  if (!table) {
    std::cerr << db_ << ": error: " << error << '\n';
    return kExitBadInput;
  }
  if (format_ == "csv")
    std::cout << FormatTradeCsv(*table);
  else if (format_ == "json")
    std::cout << FormatTradeJson(*table);
  else
    std::cout << FormatTradeTable(*table);
  return 0;
}

// Prints the names the expectations use that the study lacks; exit 2 when any.
int AnalysisCommand::ReportUnknownNames(std::vector<input::Diagnostic> unknown) const {
  for (input::Diagnostic& d : unknown) {
    if (d.position.file.empty()) d.position.file = expect_;
  }
  if (unknown.empty()) return 0;
  PrintDiagnostics(unknown);
  return kExitBadInput;
}

int AnalysisCommand::RunCheck() const {
  const ExpectationSet expectations = ReadExpectationsFile(expect_, limits_.max_file_bytes());
  const Study study = ReadStudyFile(file_, limits_.study());
  // Names the study itself settles are checked before it runs: a check of
  // the wrong study fails in a second, not after the whole study.
  std::vector<std::string> variable_names;
  for (const Variable& v : study.variables) variable_names.push_back(v.name);
  if (const int refused =
          ReportUnknownNames(CheckNames(expectations, study.name, variable_names, nullptr));
      refused != 0) {
    return refused;
  }
  if (const std::string refused = cli::RefuseOutputOverInput(db_, {file_, expect_});
      !refused.empty()) {
    std::cerr << refused << '\n';
    return kExitBadInput;
  }
  std::optional<ScratchDatabase> scratch;
  if (db_.empty()) scratch.emplace();
  const std::filesystem::path db_path = scratch ? scratch->path() : std::filesystem::path(db_);
  ResultsStore store(db_path);
  cli::PrintOpenNotes(store);
  if (const int ran = RunStudy(study, store, threads_); ran != 0) return ran;

  std::string error;
  StudySelection selection;
  selection.roles = {CaseRole::kBase, CaseRole::kMinus, CaseRole::kPlus};
  const std::optional<StoredStudy> stored = LoadStudy(store, study.name, &error, selection);
  if (!stored) {
    std::cerr << db_path.string() << ": error: " << error << '\n';
    return kExitDatabase;
  }
  if (const int refused = ReportUnknownNames(CheckNames(expectations, *stored)); refused != 0)
    return refused;
  SensitivityOptions options;
  options.tolerance = expectations.tolerance.value_or(options.tolerance);
  const std::optional<SensitivityTable> table = ComputeSensitivities(*stored, options, &error);
  if (!table) {
    std::cerr << file_ << ": error: " << error << '\n';
    return kExitBadInput;
  }
  StoreSensitivities(store, *table);
  const std::vector<ExpectationOutcome> outcomes = EvaluateExpectations(expectations, *table);
  std::cout << '\n' << FormatOutcomes(outcomes);
  for (const ExpectationOutcome& o : outcomes) {
    if (!o.passed) return kExitCheckFailed;
  }
  return 0;
}

}  // namespace sssp::sweep
