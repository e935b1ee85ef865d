// The bounds on what one command reads, the same flags on every command:
// --max-file-mib on each that reads an input file (deck, JSON case, study,
// expectations; default 64 MiB) and --max-cases on each that reads a study
// (default 10,000,000 cases, checked before anything is expanded).
#pragma once

#include <oneapi/tbb/info.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <iostream>
#include <limits>

#include "engine/input/deck.h"
#include "sweep/cli/number_option.h"
#include "sweep/study/study.h"

namespace sssp::cli {

class InputLimits {
 public:
  /// Adds --max-file-mib to `command`.
  void AddFileOption(CLI::App* command) {
    command
        ->add_option("--max-file-mib", max_file_mib_,
                     "Largest input file read, in MiB (default 64)")
        ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 20));
  }
  /// Adds --max-file-mib and --max-cases to `command`.
  void AddStudyOptions(CLI::App* command) {
    AddFileOption(command);
    command->add_option("--max-cases", max_cases_, "Most cases a study may have (default 10000000)")
        ->check(IntegerRange(1, std::numeric_limits<long long>::max()));
  }
  std::uintmax_t max_file_bytes() const { return max_file_mib_ << 20; }
  sweep::StudyLimits study() const { return {max_file_bytes(), max_cases_}; }

 private:
  std::uint64_t max_file_mib_ = input::kDefaultMaxFileBytes >> 20;
  std::uint64_t max_cases_ = sweep::kDefaultMaxCases;
};

/// The workers of `--threads asked`: `asked`, or the cores of this machine
/// when it asks for more (said on stderr; oneTBB would cap it anyway).
inline int CheckedThreads(int asked) {
  const int cores = oneapi::tbb::info::default_concurrency();
  if (asked <= cores) return asked;
  std::cerr << "warning: --threads " << asked << " is more than the " << cores
            << " cores of this machine; running " << cores << " workers\n";
  return cores;
}

}  // namespace sssp::cli
