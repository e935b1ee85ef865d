// `sssp report`: the self-contained HTML report of a results database
// (sweep/report/html_report.h, docs/report.md). Exit codes (sweep/cli/exit_codes.h): 0 written; 1
// usage; 2 bad input (no such database, study, metric or case; --figures
// without a Chromium to render them); 5 the database could not be read or
// the report could not be written.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace sssp::sweep {

class ReportCommand {
 public:
  explicit ReportCommand(CLI::App& app);
  bool parsed() const { return report_->parsed(); }
  int Run() const;

 private:
  CLI::App* report_ = nullptr;
  std::string db_, output_, figures_, title_;
  std::vector<std::string> studies_, metrics_, carpets_, constraints_;
  std::string pareto_;
  int case_index_ = -1;
  int max_points_ = 2000;
};

}  // namespace sssp::sweep
