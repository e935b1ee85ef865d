// `sssp best` and `sssp pareto`: design by shopping on a stored study
// (sweep/analysis/best.h, docs/sensitivity.md "Choosing a design").
//   sssp best --db F --metric M [--max|--min] [--constraint 'METRIC<=VALUE' ...] [-n 10]
//   sssp pareto --db F --metrics A,B [--max A] [--constraint ...]
// Each prints its designs (variables, status, objectives, each constraint's
// margin) as a table, CSV (--csv) or JSON (--json), and how many cases were
// feasible, converged and failed. Exit codes (sweep/cli/exit_codes.h): 0
// written; 1 usage; 2 bad input (no such database, study or metric, a
// malformed constraint); 5 the database could not be read.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace sssp::sweep {

class BestCommand {
 public:
  /// Adds `best` and `pareto` to the application.
  explicit BestCommand(CLI::App& app);
  bool parsed() const;
  /// Runs the parsed subcommand; returns the exit code.
  int Run() const;

 private:
  int RunBest() const;
  int RunPareto() const;
  std::string Format() const;

  CLI::App* best_ = nullptr;
  CLI::App* pareto_ = nullptr;
  std::string db_, study_, metric_, format_ = "table";
  std::vector<std::string> metrics_, constraints_, maximized_;
  bool maximize_ = false, minimize_ = false, csv_ = false, json_ = false;
  int count_ = 10;
};

}  // namespace sssp::sweep
