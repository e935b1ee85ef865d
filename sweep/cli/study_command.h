// `sssp study run|status|expand|case`: the sweep service's subcommands.
// Exit codes (sweep/cli/exit_codes.h): 0 every case converged; 1 usage; 2 bad
// input (file, line, column, JSON path) or a changed study refused; 3 some case
// failed; 4 interrupted (SIGINT/SIGTERM/SIGHUP/SIGPIPE: finished cases are committed, rerun
// to resume); 5 the database could not be opened or written.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "sweep/cli/input_limits.h"
#include "sweep/runner/study_runner.h"
#include "sweep/study/study.h"

namespace sssp::sweep {

class StudyCommand {
 public:
  /// Adds `study` and its subcommands to the application.
  explicit StudyCommand(CLI::App& app);
  bool parsed() const;
  /// Runs the parsed subcommand; returns the exit code.
  int Run() const;

 private:
  int RunStudy() const;
  /// The runner's options and the registration, from the study and the command line.
  RunOptions StudyRunOptions(const Study& study) const;
  RegisterOptions StudyRegistration() const;
  int ShowStatus() const;
  int ShowCase() const;
  int Expand() const;

  CLI::App* study_ = nullptr;
  CLI::App* run_ = nullptr;
  CLI::App* status_ = nullptr;
  CLI::App* expand_ = nullptr;
  CLI::App* case_ = nullptr;
  std::string file_, db_, name_;
  long long case_index_ = -1;
  bool optimum_ = false;  ///< study case --optimum: the stored optimum of an optimize study
  int threads_ = 0;
  bool extend_ = false;
  std::string shard_;       ///< --shard I/N; empty: the whole study
  std::string warm_start_;  ///< --warm-start off|base; empty: the study's own "warm_start"
  bool rerun_ = false;
  int commit_every_ = 64;
  double commit_seconds_ = 2.0;
  double progress_seconds_ = 10.0;
  long long max_steps_ = 0, max_rhs_ = 0;
  double max_wall_s_ = -1.0;
  cli::InputLimits limits_;
};

}  // namespace sssp::sweep
