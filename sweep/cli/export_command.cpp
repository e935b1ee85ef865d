#include "sweep/cli/export_command.h"

#include <iostream>
#include <optional>

#include "sweep/analysis/export.h"
#include "sweep/analysis/results_reader.h"
#include "sweep/cli/exit_codes.h"
#include "sweep/cli/output_file.h"
#include "sweep/cli/path_option.h"
#include "sweep/cli/store_notes.h"

namespace sssp::sweep {

ExportCommand::ExportCommand(CLI::App& app) {
  export_ = app.add_subcommand(
      "export", "Write a stored study as CSV or JSON Lines: one record per case, every metric");
  export_->add_option("--db", db_, "SQLite results database")
      ->required()
      ->check(cli::NonEmptyPath());
  export_->add_option("--study", study_, "The study (default: the only one stored)");
  export_->add_option("--format", format_, "csv (default) or jsonl")
      ->check(CLI::IsMember({"csv", "jsonl"}));
  export_->add_option("-o,--output", output_, "Write here instead of standard output");
  export_->footer(cli::HelpFooter(
      "sssp export --db results.sqlite --study payload_sweep --format csv -o payload.csv",
      {cli::kExitBadInput, cli::kExitDatabase}));
}

bool ExportCommand::parsed() const { return export_->parsed(); }

int ExportCommand::Run() const {
  try {
    auto store = ResultsStore::OpenReadOnly(db_);
    cli::PrintOpenNotes(*store);
    std::string error;
    const std::string name = ResolveStudyName(*store, study_, &error);
    if (name.empty()) {
      std::cerr << db_ << ": error: " << error << '\n';
      return cli::kExitBadInput;
    }
    const ExportFormat format = format_ == "jsonl" ? ExportFormat::kJsonLines : ExportFormat::kCsv;
    cli::OutputFile out(output_);
    if (!out.Open({db_}, &error)) {
      std::cerr << error << '\n';
      return cli::kExitBadInput;
    }
    const std::optional<std::int64_t> records =
        ExportStudy(*store, name, format, out.stream(), &error);
    if (!records) {
      std::cerr << db_ << ": error: " << error << '\n';
      return cli::kExitBadInput;
    }
    if (!out.Commit(&error)) {
      std::cerr << error << '\n';
      return cli::kExitBadInput;
    }
    if (!output_.empty()) std::cerr << output_ << ": " << *records << " cases\n";
    return cli::kExitOk;
  } catch (const StoreError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return cli::kExitDatabase;
  }
}

}  // namespace sssp::sweep
