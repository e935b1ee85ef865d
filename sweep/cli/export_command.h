// `sssp export --db F [--study S] --format csv|jsonl [-o FILE]`: a stored
// study, one record per case (sweep/analysis/export.h).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace sssp::sweep {

class ExportCommand {
 public:
  explicit ExportCommand(CLI::App& app);
  bool parsed() const;
  int Run() const;

 private:
  CLI::App* export_ = nullptr;
  std::string db_, study_, format_ = "csv", output_;
};

}  // namespace sssp::sweep
