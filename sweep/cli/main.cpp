// sssp: the command-line front door of the SSSP sweep service.
// Exit codes: sweep/cli/exit_codes.h.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iostream>
#include <optional>
#include <string>

#include "engine/input/deck.h"
#include "engine/input/json_case.h"
#include "engine/input/namelist.h"
#include "engine/model/parameter_registry.h"
#include "engine/trajectory/gis_flight.h"
#include "engine/version/build_info.h"
#include "sweep/cli/analysis_command.h"
#include "sweep/cli/best_command.h"
#include "sweep/cli/csv_recorder.h"
#include "sweep/cli/db_command.h"
#include "sweep/cli/exit_codes.h"
#include "sweep/cli/export_command.h"
#include "sweep/cli/input_limits.h"
#include "sweep/cli/last_resort.h"
#include "sweep/cli/output_file.h"
#include "sweep/cli/report_command.h"
#include "sweep/cli/run_command.h"
#include "sweep/cli/stop_signals.h"
#include "sweep/cli/study_command.h"
#include "sweep/identity/case_identity.h"
#include "sweep/store/sqlite.h"

namespace {

using sssp::input::Diagnostic;
using sssp::input::InputError;

using sssp::cli::HelpFooter;
using sssp::cli::kExitBadInput;
using sssp::cli::kExitNotConverged;
using sssp::cli::kExitUsage;

void PrintWarnings(const std::vector<Diagnostic>& warnings) {
  for (const Diagnostic& w : warnings) std::cerr << w.Format() << '\n';
}

// Writes `text` whole to a file, never over `input` (sweep/cli/output_file.h),
// or to standard output when the path is empty or "-".
int WriteOutput(const std::string& path, const std::string& text, const std::string& input) {
  std::string error;
  if (!sssp::cli::WriteWholeFile(path, text, {input}, &error)) {
    std::cerr << error << '\n';
    return kExitBadInput;
  }
  return 0;
}

// Writes the cases of `cases` to `output` one at a time, with `write`
// giving the text of each (its index and the case), as the file is read
// again: the memory of one case, whatever the file holds.
int WriteCases(
    const sssp::input::CaseFile& cases, const std::string& output, const std::string& input,
    const std::function<void(std::ostream&, std::size_t, const sssp::input::CaseRecord&)>& write,
    const std::function<void(std::ostream&)>& finish) {
  sssp::cli::OutputFile out(output);
  std::string error;
  if (!out.Open({input}, &error)) {
    std::cerr << error << '\n';
    return kExitBadInput;
  }
  cases.ForEach([&](std::size_t index, const sssp::input::CaseRecord& record) {
    write(out.stream(), index, record);
    return true;
  });
  finish(out.stream());
  if (!out.Commit(&error)) {
    std::cerr << error << '\n';
    return kExitBadInput;
  }
  return 0;
}

// The deck commands read a file's cases one at a time (sssp::input::CaseFile):
// checked whole first, so that nothing is written for a file that does not
// read, then read again as the output is written.
int DeckToJson(const std::string& file, const std::string& output, std::uintmax_t max_file_bytes) {
  const sssp::input::CaseFile cases(file, max_file_bytes);
  PrintWarnings(cases.warnings());
  std::optional<sssp::input::CasesJsonWriter> writer;
  return WriteCases(
      cases, output, file,
      [&](std::ostream& out, std::size_t, const sssp::input::CaseRecord& record) {
        if (!writer) writer.emplace(out, cases.case_count());
        writer->Write(record.input);
      },
      [&](std::ostream& out) {
        if (!writer) writer.emplace(out, cases.case_count());
        writer->Finish();
      });
}

int DeckPunch(const std::string& file, const std::string& output, std::uintmax_t max_file_bytes) {
  const sssp::input::CaseFile cases(file, max_file_bytes);
  PrintWarnings(cases.warnings());
  sssp::input::DeckWriter writer;
  return WriteCases(
      cases, output, file,
      [&](std::ostream& out, std::size_t index, const sssp::input::CaseRecord& record) {
        out << writer.Write(record.input, index + 1 == cases.case_count());
      },
      [](std::ostream&) {});
}

int DeckCheck(const std::string& file, std::uintmax_t max_file_bytes) {
  const sssp::input::CaseFile cases(file, max_file_bytes);
  const std::vector<Diagnostic>& warnings = cases.warnings();
  PrintWarnings(warnings);
  const std::size_t count = cases.case_count();
  std::cout << file << ": " << count << (count == 1 ? " case" : " cases") << ", " << warnings.size()
            << (warnings.size() == 1 ? " warning" : " warnings") << '\n';
  cases.ForEach([](std::size_t index, const sssp::input::CaseRecord& record) {
    std::cout << "  case " << index + 1 << "  identity " << sssp::sweep::CaseIdentity(record.input)
              << "  \"" << record.input.title << "\"\n";
    return true;
  });
  return 0;
}

using sssp::cli::CsvRecorder;

// Flies the $DATA1 sections of each case as given (no synthesis; $DATA2 FSEC
// still fixes the step through its section).
int FlyTrajectories(const std::string& file, const std::string& csv_path,
                    std::uintmax_t max_file_bytes) {
  // One case at a time (sssp::input::CaseFile): the memory of one case,
  // whatever the file holds.
  const sssp::input::CaseFile cases(file, max_file_bytes);
  PrintWarnings(cases.warnings());
  sssp::cli::OutputFile csv_file(csv_path);
  std::string error;
  if (!csv_path.empty() && !csv_file.Open({file}, &error)) {
    std::cerr << error << '\n';
    return kExitBadInput;
  }
  std::ostream& csv = csv_file.stream();
  int exit_code = 0;
  std::optional<CsvRecorder> recorder;
  if (!csv_path.empty()) recorder.emplace(csv);
  cases.ForEach([&](std::size_t c, const sssp::input::CaseRecord& record) {
    const sssp::model::CaseInput& input = record.input;
    if (recorder) recorder->SetCase(static_cast<int>(c + 1));
    const int fsec = static_cast<int>(input.synthesis.Get("FSEC") + 0.1);
    // Alone, the 1x1 iteration starts from the original's fallback slope, 100.
    const auto iterated =
        sssp::trajectory::FlyWithIteration(input.trajectory, fsec, sssp::trajectory::FlightBudget{},
                                           100.0, recorder ? &*recorder : nullptr);
    const auto& result = iterated.flight;
    for (int block : {3, 4}) {
      if (input.trajectory.Get("GIS", {block}) > 0.5) {
        std::cerr << "case " << c + 1 << ": warning: GIS(" << block
                  << ") iterates only on the synthesis's integrated booster return (FLYBCK = 5); "
                     "a trajectory flown alone flies the ascent, sections 1..min(SEC, 7)\n";
      }
    }
    std::ostream& report = csv_path.empty() || csv_path == "-" ? std::cerr : std::cout;
    report << "case " << c + 1 << " \"" << input.title << "\": ";
    const std::string input_error =
        !iterated.input_error.empty() ? iterated.input_error : result.input_error;
    if (!input_error.empty()) {
      report << "error: " << input_error << '\n';
      exit_code = std::max(exit_code, kExitBadInput);
      return true;
    }
    for (const auto& block : iterated.blocks) {
      report << "GIS block " << block.block << ": " << sssp::trajectory::ToString(block.result)
             << " after " << block.trajectories << " trajectories";
      if (!block.message.empty()) report << " (" << block.message << ")";
      report << "; ";
    }
    if (!iterated.succeeded()) {
      report << "failed";
      if (!result.succeeded() && !result.sections.empty()) {
        report << " (" << sssp::trajectory::FlightFailureName(result.failure)
               << "): " << result.message;
      }
      report << '\n';
      exit_code = std::max(exit_code, kExitNotConverged);
      if (result.sections.empty()) return true;
    } else {
      report << "flew " << result.sections.size() << " sections\n";
    }
    namespace st = sssp::trajectory::state;
    report << "  end: t " << result.t_end_s << " s, r " << result.y_end[st::kRadius] << " ft, V "
           << result.y_end[st::kVelocity] << " ft/s, gamma " << result.y_end[st::kFlightPathAngle]
           << " deg, W " << result.y_end[st::kWeight] << " lb; " << result.steps << " steps, "
           << result.derivative_evaluations << " RHS evaluations, max q (sections 1-3) "
           << result.max_q_psf << " psf\n";
    for (size_t k = 0; k < result.sections.size(); ++k) {
      if (!result.sections[k].message.empty()) report << "  " << result.sections[k].message << '\n';
    }
    return true;
  });
  if (!csv_path.empty() && !csv_file.Commit(&error)) {
    std::cerr << error << '\n';
    return kExitBadInput;
  }
  return exit_code;
}

std::string FormatDefaults(const sssp::model::ParameterSpec& spec) {
  // Compress runs the way a card would: "2. 14*5.".
  std::string out;
  const auto& d = spec.defaults;
  for (size_t i = 0; i < d.size();) {
    size_t j = i;
    while (j < d.size() && d[j] == d[i]) ++j;
    if (!out.empty()) out += ' ';
    if (j - i > 1) out += std::to_string(j - i) + "*";
    out += sssp::input::FormatCardNumber(d[i]);
    i = j;
  }
  return out;
}

int ShowParameters(const std::string& block_name, const std::string& name) {
  using sssp::model::Block;
  const auto& registry = sssp::model::ParameterRegistry::Get();
  std::vector<Block> blocks = {Block::kData3, Block::kData2, Block::kData1};
  if (!block_name.empty()) {
    const std::string b = sssp::model::UpperCase(block_name);
    if (b == "DATA3" || b == "ORBITER" || b == "BOOSTER")
      blocks = {Block::kData3};
    else if (b == "DATA2" || b == "SYNTHESIS")
      blocks = {Block::kData2};
    else if (b == "DATA1" || b == "TRAJECTORY")
      blocks = {Block::kData1};
    else {
      std::cerr << "error: unknown block '" << block_name
                << "' (DATA1/trajectory, DATA2/synthesis, DATA3/orbiter/booster)\n";
      return kExitUsage;
    }
  }
  int shown = 0;
  for (Block block : blocks) {
    for (const auto& spec : registry.Parameters(block)) {
      if (!name.empty() && registry.Find(block, name) != &spec) continue;
      ++shown;
      std::cout << '$' << sssp::model::BlockName(block) << ' ' << spec.DeclaredName();
      if (spec.code) std::cout << "  code " << *spec.code;
      std::cout << "  [" << spec.unit << "]  " << sssp::model::UseName(spec.use) << "\n    "
                << spec.description << "\n    compiled: " << FormatDefaults(spec) << '\n';
      if (!spec.aliases.empty()) {
        std::cout << "    also spelled:";
        for (const auto& a : spec.aliases) std::cout << ' ' << a;
        std::cout << '\n';
      }
      if (!name.empty()) {
        for (const auto& note : spec.element_notes) {
          std::cout << "    " << spec.ElementName(note.flat_index) << " [" << note.unit << "] "
                    << sssp::model::UseName(note.use) << ": " << note.description << '\n';
        }
      }
    }
  }
  if (shown == 0) {
    std::cerr << "error: no parameter named '" << name << "'";
    for (Block block : blocks) {
      std::cerr << (block == blocks.front() ? " (nearest: " : ", ")
                << registry.Nearest(block, name);
    }
    std::cerr << ")\n";
    return kExitBadInput;
  }
  return 0;
}

// The commands this file carries out itself (deck, trajectory, params,
// schema) and the values their options fill.
class LocalCommands {
 public:
  explicit LocalCommands(CLI::App& app) {
    AddDeckCommands(app);
    trajectory_ = app.add_subcommand(
        "trajectory", "Fly the $DATA1 sections of a deck or JSON case as given (GTSM alone)");
    trajectory_->add_option("FILE", file_, "Card deck or JSON case file")->required();
    trajectory_->add_option("--csv", csv_path_,
                            "Write the time history as CSV ('-' for standard output)");
    trajectory_->footer(
        HelpFooter("sssp trajectory studies/decks/gtsm-single-stage.deck --csv flight.csv",
                   {kExitBadInput, kExitNotConverged}));
    limits_.AddFileOption(trajectory_);

    params_ = app.add_subcommand("params", "Describe the manual's input parameters");
    params_->add_option("NAME", name_, "Parameter name (all parameters when omitted)");
    params_->add_option("-b,--block", block_,
                        "DATA1|DATA2|DATA3 (or trajectory|synthesis|orbiter)");
    params_->footer(HelpFooter("sssp params C --block orbiter", {kExitBadInput}));

    schema_ = app.add_subcommand("schema", "Print a JSON Schema of the input formats");
    schema_->add_option("KIND", schema_kind_, "case")->required()->check(CLI::IsMember({"case"}));
    schema_->add_option("-o,--output", output_, "Output file (default: standard output)");
    schema_->footer(HelpFooter("sssp schema case -o case.schema.json", {kExitBadInput}));
  }
  LocalCommands(const LocalCommands&) = delete;  // CLI11 holds the members' addresses
  LocalCommands& operator=(const LocalCommands&) = delete;

  /// The exit code of the command parsed, or nothing when it is none of these.
  std::optional<int> Run() const {
    const std::uintmax_t max_file_bytes = limits_.max_file_bytes();
    if (to_json_->parsed()) return DeckToJson(file_, output_, max_file_bytes);
    if (punch_->parsed()) return DeckPunch(file_, output_, max_file_bytes);
    if (check_->parsed()) return DeckCheck(file_, max_file_bytes);
    if (params_->parsed()) return ShowParameters(block_, name_);
    if (trajectory_->parsed()) return FlyTrajectories(file_, csv_path_, max_file_bytes);
    if (schema_->parsed())
      return WriteOutput(output_, sssp::input::CaseSchema().dump(2) + "\n", "");
    return std::nullopt;
  }

 private:
  void AddDeckCommands(CLI::App& app) {
    CLI::App* deck =
        app.add_subcommand("deck", "Read, check and convert input decks and JSON cases");
    deck->require_subcommand(1);
    deck->footer(
        HelpFooter("sssp deck check studies/decks/two-case-example.deck", {kExitBadInput}));
    to_json_ = deck->add_subcommand("to-json", "Write a deck (or JSON case) as JSON");
    to_json_->add_option("FILE", file_, "Card deck or JSON case file")->required();
    to_json_->add_option("-o,--output", output_, "Output file (default: standard output)");
    to_json_->footer(HelpFooter(
        "sssp deck to-json studies/decks/baseline-25klb.deck -o baseline.json", {kExitBadInput}));
    punch_ =
        deck->add_subcommand("punch", "Write a JSON case (or deck) as a cleaned NAMELIST deck");
    punch_->add_option("FILE", file_, "JSON case file or card deck")->required();
    punch_->add_option("-o,--output", output_, "Output file (default: standard output)");
    punch_->footer(HelpFooter("sssp deck punch baseline.json -o cleaned.deck", {kExitBadInput}));
    check_ = deck->add_subcommand("check", "Read a deck or JSON case and report problems");
    check_->add_option("FILE", file_, "Card deck or JSON case file")->required();
    check_->footer(
        HelpFooter("sssp deck check studies/decks/two-case-example.deck", {kExitBadInput}));
    for (CLI::App* reader : {to_json_, punch_, check_}) limits_.AddFileOption(reader);
  }

  std::string file_, output_, block_, name_, schema_kind_, csv_path_;
  sssp::cli::InputLimits limits_;
  CLI::App* to_json_ = nullptr;
  CLI::App* punch_ = nullptr;
  CLI::App* check_ = nullptr;
  CLI::App* trajectory_ = nullptr;
  CLI::App* params_ = nullptr;
  CLI::App* schema_ = nullptr;
};

// Parses the command line: nothing when a command is to run, else the exit
// code of what parsing did (help or the version printed, a usage error).
std::optional<int> ParseCommandLine(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  }
  return std::nullopt;
}

// The command line's work; main() wraps it in the handler of last resort.
int Main(int argc, char** argv) {
  CLI::App app{"sssp — the Space Shuttle Synthesis Program as a design-space sweep service"};
  app.require_subcommand(1);
  app.footer(HelpFooter("sssp run studies/decks/baseline-25klb.deck",
                        {kExitBadInput, kExitNotConverged, sssp::cli::kExitInterrupted,
                         sssp::cli::kExitDatabase, sssp::cli::kExitInternalError}) +
             "Each command's --help gives its own example and exit codes.\n");
  app.set_version_flag("--version", "sssp " + sssp::DescribeBuild());

  // Every command is built; CLI11 picks the one the command line names.
  LocalCommands local_commands(app);
  sssp::sweep::StudyCommand study_command(app);
  sssp::cli::RunCommand run_command(app);
  sssp::sweep::AnalysisCommand analysis_command(app);
  sssp::sweep::BestCommand best_command(app);
  sssp::sweep::ReportCommand report_command(app);
  sssp::sweep::ExportCommand export_command(app);
  sssp::sweep::DbCommand db_command(app);
  if (const std::optional<int> parsed = ParseCommandLine(app, argc, argv)) return *parsed;

  try {
    if (study_command.parsed()) return study_command.Run();
    if (run_command.parsed()) return run_command.Run();
    if (analysis_command.parsed()) return analysis_command.Run();
    if (best_command.parsed()) return best_command.Run();
    if (report_command.parsed()) return report_command.Run();
    if (export_command.parsed()) return export_command.Run();
    if (db_command.parsed()) return db_command.Run();
    if (const std::optional<int> code = local_commands.Run()) return *code;
  } catch (const InputError& e) {
    for (const Diagnostic& d : e.errors()) std::cerr << d.Format() << '\n';
    return kExitBadInput;
  } catch (const sssp::sweep::StoreError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return sssp::cli::kExitDatabase;
  }
  return kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  sssp::cli::InstallStopSignals();
  int code = sssp::cli::RunGuarded([&] { return Main(argc, argv); });
  // What was written to standard output reached it, or the command says so.
  const bool closed = sssp::cli::CloseStandardOutput();
  // A stop signal (a broken pipe among them) that the command wound down
  // from is an interruption, whatever the command returned.
  if (sssp::cli::StopRequested() && (code == 0 || code == kExitNotConverged))
    return sssp::cli::kExitInterrupted;
  // (A command that failed has said why already.)
  if (!closed && (code == 0 || code == kExitNotConverged)) {
    std::cerr << "error: standard output: writing failed (a full disk?); the output is "
                 "incomplete\n";
    code = kExitBadInput;
  }
  return code;
}
