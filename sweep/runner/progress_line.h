// The progress of a run (`sssp study run`, `sssp-mpi`): done, failed, rate,
// elapsed and ETA; rewritten in place on a terminal, else one line every
// RunOptions::progress_seconds.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <string>

#include "sweep/runner/study_runner.h"

namespace sssp::sweep {

/// "42s", "3m05s", "2h07m".
std::string FormatDuration(double seconds);

/// "done/total": the cases this run stored of the cases it has to run. The
/// total can grow while the run goes (an --extend of the study in another
/// process registers cases, and this run claims them too): `total_now`,
/// when given, says how many there are now, and is asked only when a line
/// is printed. A total is never shown below done.
class ProgressLine {
 public:
  /// Writes to options.progress (nothing when it is null); `total` cases to run.
  ProgressLine(const RunOptions& options, std::int64_t total,
               std::function<std::int64_t()> total_now = {});
  /// Prints when due (always when `final`).
  void Update(std::int64_t done, std::int64_t failed, bool final);

 private:
  using Clock = std::chrono::steady_clock;
  const RunOptions& options_;
  std::int64_t total_;
  std::function<std::int64_t()> total_now_;
  Clock::time_point start_, last_;
};

}  // namespace sssp::sweep
