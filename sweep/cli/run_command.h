// `sssp run DECK|CASE.json`: every case of a deck through the synthesis, and
// the answer: the summary sheet of each case. With --listing, the listing as the
// original prints it — the inputs the IOS card asks for, the $DATA1 input
// (PRNTX(1)), the weight statements of both stages on the last pass (every
// sizing with $DATA2 WTOUT != 0, the SOLVE iterations by SLVOUT), then COPIES
// copies of the summary sheet. Optionally the results as JSON, the final
// ascent's time history as CSV, and each converged case beside the published
// figures of an anchor table (--anchors). Exit codes (sweep/cli/exit_codes.h):
// 0 every case converged; 1 usage; 2 bad input; 3 some case did not converge
// (its reason is printed).
#pragma once

#include <CLI/CLI.hpp>
#include <cstddef>
#include <ostream>
#include <string>

#include "engine/input/deck.h"
#include "engine/synthesis/synthesis.h"
#include "sweep/cli/input_limits.h"

namespace sssp::cli {

class RunCommand {
 public:
  explicit RunCommand(CLI::App& app);
  bool parsed() const;
  int Run() const;

 private:
  void PrintCaseInput(std::size_t c, const input::CaseRecord& record,
                      const synthesis::SynthesisOptions& options, std::ostream& punch) const;

  CLI::App* run_ = nullptr;
  std::string file_, json_path_, trajectory_path_, punch_path_, anchors_path_;
  bool quiet_ = false;
  bool listing_ = false;
  InputLimits limits_;
};

}  // namespace sssp::cli
