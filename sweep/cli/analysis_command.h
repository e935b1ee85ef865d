// `sssp sensitivity`, `sssp trade` and `sssp check`: tables out of a results
// database (one-at-a-time derivatives; correlations and Sobol indices of
// sampled designs) and the CI gate on design sensitivities (docs/sensitivity.md).
// Exit codes (sweep/cli/exit_codes.h) of sensitivity and trade: 0 written; 1 usage; 2 bad input (no
// such database, study, variable or metric; a design without sensitivities;
// a trade --at value that is no level of the grid); 5 the database could not
// be read or written.
// Exit codes of check: 0 every expectation holds; 1 usage; 2 bad input (the
// study or expectations file, with its JSON path, or a name the study lacks);
// 4 an expectation does not hold or could not be measured (or the run was
// interrupted); 5 database error.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/input/diagnostics.h"
#include "sweep/analysis/results_reader.h"
#include "sweep/cli/input_limits.h"
#include "sweep/store/study_reader.h"

namespace sssp::sweep {

/// The store of an analysis command: writable when it stores tables back.
/// Throws StoreError when `db` does not exist or cannot be opened.
std::unique_ptr<ResultsStore> OpenAnalysisStore(const std::string& db, bool writable);

class AnalysisCommand {
 public:
  /// Adds `sensitivity`, `trade` and `check` to the application.
  explicit AnalysisCommand(CLI::App& app);
  bool parsed() const;
  /// Runs the parsed subcommand; returns the exit code.
  int Run() const;

 private:
  /// The study --study names (or the database's only one) from an open
  /// database; nullopt, the reason said and *exit_code set, when there is none.
  std::optional<StudyHeader> OpenHeader(ResultsStore& store, int* exit_code) const;
  std::optional<sweep::StoredStudy> OpenStudy(sweep::ResultsStore& store,
                                              const sweep::StudySelection& selection,
                                              int* exit_code) const;
  int RunSensitivity() const;
  int RunSampledSensitivity(ResultsStore& store, const StoredStudy& study) const;
  int RunTrade() const;
  int RunCheck() const;
  int ReportUnknownNames(std::vector<input::Diagnostic> unknown) const;

  CLI::App* sensitivity_ = nullptr;
  CLI::App* trade_ = nullptr;
  CLI::App* check_ = nullptr;
  std::string db_, study_, format_ = "table", x_, y_, metric_, file_, expect_;
  std::vector<std::string> metrics_, constrain_, at_;
  double tolerance_ = 0.05;
  int bootstrap_ = 1000;
  double confidence_ = 0.95;
  std::uint64_t bootstrap_seed_ = 1;
  bool no_store_ = false;
  int threads_ = 0;
  cli::InputLimits limits_;
};

}  // namespace sssp::sweep
