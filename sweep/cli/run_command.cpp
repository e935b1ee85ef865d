#include "sweep/cli/run_command.h"

#include <algorithm>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "engine/input/deck.h"
#include "engine/input/diagnostics.h"
#include "engine/input/json_case.h"
#include "engine/report/input_listing.h"
#include "engine/report/published_figures.h"
#include "engine/report/summary_sheet.h"
#include "engine/synthesis/summary_metrics.h"
#include "engine/synthesis/synthesis.h"
#include "engine/weights/weight_statement.h"
#include "sweep/cli/csv_recorder.h"
#include "sweep/cli/exit_codes.h"
#include "sweep/cli/output_file.h"

namespace sssp::cli {

RunCommand::RunCommand(CLI::App& app) {
  run_ = app.add_subcommand(
      "run", "Run the synthesis of every case of a deck or JSON case and print its summary sheet");
  run_->add_option("FILE", file_, "Card deck or JSON case file")->required();
  limits_.AddFileOption(run_);
  run_->add_option("--json", json_path_, "Write the results of every case as JSON");
  run_->add_option("--trajectory", trajectory_path_,
                   "Write the final ascent (and FLYBCK=5 return) of every case as CSV (with $DATA2 "
                   "PRNTX(2) != 0 "
                   "every pass's)");
  run_->add_option("--punch", punch_path_,
                   "Write the cleaned $DATA3 blocks the IOS cards' MPNCHO/MPNCHB ask for to this "
                   "file (default: into the listing)");
  run_->add_option("--anchors", anchors_path_,
                   "Print each converged case beside the published figures of this anchor table "
                   "(studies/decks/baseline-anchors.csv; docs/baseline.md), also with -q");
  CLI::Option* quiet = run_->add_flag("-q,--quiet", quiet_, "Print only one status line per case");
  run_->add_flag("--listing", listing_,
                 "Print the original's full listing: the input dumps the IOS card and PRNTX(1) "
                 "ask for, the weight statements, COPIES copies of the summary sheet")
      ->excludes(quiet);
  run_->footer(HelpFooter(
      "sssp run studies/decks/baseline-25klb.deck --json baseline.json --trajectory ascent.csv",
      {kExitBadInput, kExitNotConverged}));
}

bool RunCommand::parsed() const { return run_->parsed(); }

namespace {

// The summary sheet; with `listing`, as the original prints it: the weight
// statements (every sizing with WTOUT != 0, else the last pass's), then COPIES
// copies of the summary sheet, as SUMOUT prints them.
void PrintListing(const synthesis::SynthesisResult& r, const std::string& title, bool listing) {
  if (listing) {
    weights::ListingOptions listing;
    listing.title = title;
    listing.SLVOUT = r.options.SLVOUT;
    for (const auto& [orbiter, booster] : r.intermediate_sizings) {
      std::cout << weights::FormatWeightStatement(orbiter, listing)
                << weights::FormatWeightStatement(booster, listing);
    }
    std::cout << weights::FormatWeightStatement(r.orbiter, listing)
              << weights::FormatWeightStatement(r.booster, listing);
  }
  std::cout << report::FormatSummarySheet(r, title, listing ? std::max(0, r.options.COPIES) : 1);
}

// What the IOS card asks for when a stage block is read (FRENCH, READY,
// VEHDF): the stage inputs printed (MPRNTO/MPRNTB), the $DATA2 input printed
// (MPRNT, manual §4.1.2.2), the cleaned stage blocks punched (MPNCHO/MPNCHB).
void PrintInputBlocks(const model::CaseInput& c, const input::IosCard& reads, std::ostream& listing,
                      std::ostream& punch) {
  const model::PrintFlags& p = c.print;
  if (reads.JO != 0 && p.MPRNTO == 1) listing << "1\n" << report::FormatStageInput(c.orbiter);
  if (reads.JB != 0 && p.MPRNTB == 1) listing << "1\n" << report::FormatStageInput(c.booster);
  if (model::EffectiveMprnt(reads.JO, reads.JB, p.MPRNTO, p.MPRNTB) == 1) {
    listing << report::FormatSynthesisInput(c.synthesis);
  }
  const model::ParameterSet compiled(model::Block::kData3);
  auto punch_stage = [&](const model::ParameterSet& stage) {
    punch << ' ' << c.title << "\n $DATA3\n"
          << input::WriteNamelistBlock(stage, compiled) << " $\n";
  };
  if (reads.JO != 0 && p.MPNCHO == 1) punch_stage(c.orbiter);
  if (reads.JB != 0 && p.MPNCHB == 1) punch_stage(c.booster);
}

// The case's results as one element of the --json array.
nlohmann::json CaseJson(std::size_t c, const std::string& title,
                        const synthesis::SynthesisResult& r, bool have_vehicle) {
  nlohmann::json entry;
  entry["case"] = c + 1;
  entry["title"] = title;
  entry["status"] = r.succeeded() ? "converged" : "failed";
  if (!r.succeeded()) {
    entry["failure_code"] = synthesis::SynthesisFailureName(r.failure);
    entry["message"] = r.message;
  }
  entry["notes"] = r.notes;
  nlohmann::json passes = nlohmann::json::array();
  for (const auto& p : r.passes) {
    passes.push_back({{"pass", p.pass},
                      {"mu_sized", p.mu_sized},
                      {"mu_flown", p.mu_flown},
                      {"tolerance", p.tolerance},
                      {"glow_lb", p.glow_lb},
                      {"sizings", p.sizings},
                      {"trajectories", p.trajectories}});
  }
  entry["passes"] = passes;
  entry["rhs_evaluations"] = r.rhs_evaluations;
  entry["integration_steps"] = r.integration_steps;
  if (have_vehicle) {
    nlohmann::json metrics = nlohmann::json::object();
    for (const auto& m : synthesis::SummaryMetrics(r)) metrics[m.name] = m.value;
    entry["metrics"] = metrics;
  }
  return entry;
}

// The case's status line on standard error; returns the exit code it earns
// (0 converged, bad input or not converged).
int PrintCaseStatus(std::size_t c, const std::string& title, const synthesis::SynthesisResult& r) {
  int exit_code = 0;
  std::cerr << "case " << c + 1 << " \"" << title << "\": ";
  if (r.succeeded()) {
    std::cerr << "converged in " << r.passes.size() << " passes";
  } else {
    std::cerr << "failed (" << synthesis::SynthesisFailureName(r.failure) << "): " << r.message;
    exit_code =
        r.failure == synthesis::SynthesisFailure::kInvalidInput ? kExitBadInput : kExitNotConverged;
  }
  for (const auto& n : r.notes) std::cerr << "; " << n;
  std::cerr << '\n';
  return exit_code;
}

}  // namespace

// What the listing and the punch file show of a case before it runs: the
// input blocks its IOS card asks for and, with PRNTX(1), the $DATA1 input.
void RunCommand::PrintCaseInput(std::size_t c, const input::CaseRecord& record,
                                const synthesis::SynthesisOptions& options,
                                std::ostream& punch) const {
  const model::CaseInput& case_input = record.input;
  if (listing_) {
    PrintInputBlocks(case_input, record.ios, std::cout, punch_path_.empty() ? std::cout : punch);
  } else if (!punch_path_.empty()) {
    std::ostringstream listing;  // the summary sheet or -q: the punch only
    PrintInputBlocks(case_input, record.ios, listing, punch);
  }
  if (listing_ && options.PRNTX[0] != 0) {
    // PRNTX(1): the $DATA1 input as the compiled profile leaves it, before
    // the synthesis supplies its values; YOUT chooses the tables.
    model::ParameterSet data1 = case_input.trajectory;
    synthesis::ApplyAscentProfile(options, data1);
    std::cout << report::FormatTrajectoryInput(data1,
                                               report::InputPrintFor(data1.Get("YOUT"), c == 0));
  }
}

int RunCommand::Run() const {
  // Every case is checked before the first runs; then they are read again
  // and run one at a time, whatever the file holds (input::CaseFile).
  const input::CaseFile cases(file_, limits_.max_file_bytes());
  for (const auto& w : cases.warnings()) std::cerr << w.Format() << '\n';
  std::vector<report::PublishedFigure> figures;
  if (!anchors_path_.empty()) {
    try {
      figures = report::ParsePublishedFigures(input::ReadTextFile(anchors_path_), anchors_path_);
    } catch (const input::InputError& e) {
      for (const input::Diagnostic& d : e.errors()) std::cerr << d.Format() << '\n';
      return kExitBadInput;
    }
  }
  int exit_code = 0;
  std::size_t json_entries = 0;  // written to --json as each case ends
  // The output files: refused when one is an input, written whole or not at
  // all (output_file.h); one that cannot be written is bad input.
  const std::vector<std::filesystem::path> inputs = {file_, anchors_path_};
  OutputFile csv(trajectory_path_), punch_file(punch_path_), json_file(json_path_);
  std::string error;
  for (OutputFile* out : {&csv, &punch_file, &json_file}) {
    if (!out->path().empty() && !out->Open(inputs, &error)) {
      std::cerr << error << '\n';
      return kExitBadInput;
    }
  }
  std::optional<CsvRecorder> recorder;
  if (!trajectory_path_.empty()) recorder.emplace(csv.stream());
  cases.ForEach([&](std::size_t c, const input::CaseRecord& record) {
    const model::CaseInput& case_input = record.input;
    if (recorder) recorder->SetCase(static_cast<int>(c + 1));
    const synthesis::SynthesisOptions options =
        synthesis::ReadSynthesisOptions(case_input.synthesis);
    PrintCaseInput(c, record, options, punch_file.stream());
    const synthesis::SynthesisResult r = synthesis::Synthesize(
        case_input, synthesis::SynthesisBudget{}, recorder ? &*recorder : nullptr);
    const bool have_vehicle = !r.passes.empty() && r.orbiter.gross_weight_lb > 0.0;
    // The elements of one array dumped with indent 2, one at a time.
    if (!json_path_.empty()) {
      json_file.stream() << (json_entries++ == 0 ? "[\n  " : ",\n  ")
                         << input::IndentNested(
                                CaseJson(c, case_input.title, r, have_vehicle).dump(2), 1);
    }
    if (!quiet_ && have_vehicle) PrintListing(r, case_input.title, listing_);
    if (!anchors_path_.empty() && r.succeeded()) {
      std::cout << "\nCase " << c + 1 << " \"" << case_input.title << "\" beside " << anchors_path_
                << ":\n\n"
                << report::FormatFigureComparison(report::CompareWithPublished(r, figures));
    }
    exit_code = std::max(exit_code, PrintCaseStatus(c, case_input.title, r));
    return true;
  });
  if (!json_path_.empty()) json_file.stream() << (json_entries == 0 ? "[]" : "\n]") << '\n';
  for (OutputFile* out : {&csv, &punch_file, &json_file}) {
    if (!out->path().empty() && !out->Commit(&error)) {
      std::cerr << error << '\n';
      return kExitBadInput;
    }
  }
  return exit_code;
}

}  // namespace sssp::cli
