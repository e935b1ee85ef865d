#include "sweep/cli/best_command.h"

#include <algorithm>
#include <iostream>
#include <limits>
#include <optional>

#include "sweep/analysis/best.h"
#include "sweep/analysis/constraint.h"
#include "sweep/cli/analysis_command.h"
#include "sweep/cli/exit_codes.h"
#include "sweep/cli/number_option.h"
#include "sweep/cli/path_option.h"
#include "sweep/cli/study_command.h"
#include "sweep/store/results_store.h"
#include "sweep/store/study_reader.h"

namespace sssp::sweep {
namespace {

using cli::kExitBadInput;
using cli::kExitDatabase;
using cli::kExitUsage;

// The options both commands share.
void AddCommon(CLI::App* command, std::string* db, std::string* study,
               std::vector<std::string>* constraints, std::string* format, bool* csv, bool* json) {
  command->add_option("--db", *db, "SQLite results database")
      ->required()
      ->check(cli::NonEmptyPath());
  command->add_option("--study", *study, "The study (default: the only one stored)");
  command->add_option("--constraint", *constraints,
                      "METRIC<=VALUE or METRIC>=VALUE: only designs that meet it are feasible "
                      "(repeatable; a failed case is never feasible)");
  auto* format_option = command->add_option("--format", *format, "table (default), csv or json")
                            ->check(CLI::IsMember({"table", "csv", "json"}));
  auto* csv_flag = command->add_flag("--csv", *csv, "The same as --format csv");
  auto* json_flag = command->add_flag("--json", *json, "The same as --format json");
  csv_flag->excludes(json_flag)->excludes(format_option);
  json_flag->excludes(format_option);
}

// The constraints as parsed; nullopt (the reason said) for a malformed one.
std::optional<std::vector<MetricConstraint>> ParseConstraints(
    const std::string& db, const std::vector<std::string>& texts) {
  std::vector<MetricConstraint> constraints;
  for (const std::string& text : texts) {
    std::string error;
    std::optional<MetricConstraint> c = ParseConstraint(text, &error);
    if (!c) {
      std::cerr << db << ": error: --constraint: " << error << '\n';
      return std::nullopt;
    }
    constraints.push_back(std::move(*c));
  }
  return constraints;
}

// The study's reader over every variable and `metrics`; nullopt (the reason
// said, *exit_code set) when the study or a metric is not there.
std::optional<StudyReader> OpenDesigns(ResultsStore& store, const std::string& db,
                                       const std::string& study,
                                       const std::vector<std::string>& metrics, int* exit_code) {
  std::string error;
  const std::string name = ResolveStudyName(store, study, &error);
  std::optional<StudyReader> reader;
  if (!name.empty()) {
    StudySelection selection;
    selection.metrics = metrics;
    reader = StudyReader::Open(store, name, selection, &error);
  }
  if (!reader) {
    std::cerr << db << ": error: " << error << '\n';
    *exit_code = kExitBadInput;
  }
  return reader;
}

void Print(const DesignTable& table, const std::string& format) {
  if (format == "csv")
    std::cout << FormatDesignCsv(table);
  else if (format == "json")
    std::cout << FormatDesignJson(table);
  else
    std::cout << FormatDesignTable(table);
}

}  // namespace

BestCommand::BestCommand(CLI::App& app) {
  best_ = app.add_subcommand(
      "best",
      "The k best feasible designs of a study by one metric, with each constraint's margin");
  AddCommon(best_, &db_, &study_, &constraints_, &format_, &csv_, &json_);
  best_->add_option("--metric", metric_, "The metric to rank by")->required();
  auto* max_flag = best_->add_flag("--max", maximize_, "The largest first");
  auto* min_flag = best_->add_flag("--min", minimize_, "The smallest first (the default)");
  max_flag->excludes(min_flag);
  best_->add_option("-n,--count", count_, "How many designs (default 10)")
      ->check(cli::IntegerRange(1, std::numeric_limits<int>::max()));
  best_->footer(cli::HelpFooter(
      "sssp best --db results.sqlite --metric glow_lb --constraint 'max_q_psf<=650' -n 5",
      {kExitBadInput, kExitDatabase}));

  pareto_ = app.add_subcommand(
      "pareto", "The non-dominated feasible designs of two metrics (the Pareto front)");
  AddCommon(pareto_, &db_, &study_, &constraints_, &format_, &csv_, &json_);
  pareto_->add_option("--metrics", metrics_, "A,B: the two metrics")
      ->required()
      ->delimiter(',')
      ->expected(2);
  pareto_
      ->add_option("--max", maximized_,
                   "A metric of the two to maximize (repeatable; the others are minimized)")
      ->delimiter(',');
  pareto_->footer(
      cli::HelpFooter("sssp pareto --db results.sqlite --metrics glow_lb,orbiter_landing_lb "
                      "--constraint 'max_q_psf<=650'",
                      {kExitBadInput, kExitDatabase}));
}

bool BestCommand::parsed() const { return best_->parsed() || pareto_->parsed(); }

std::string BestCommand::Format() const {
  if (csv_) return "csv";
  if (json_) return "json";
  return format_;
}

int BestCommand::Run() const {
  try {
    if (best_->parsed()) return RunBest();
    if (pareto_->parsed()) return RunPareto();
  } catch (const StoreError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return kExitDatabase;
  }
  return kExitUsage;
}

int BestCommand::RunBest() const {
  const std::optional<std::vector<MetricConstraint>> constraints =
      ParseConstraints(db_, constraints_);
  if (!constraints) return kExitBadInput;
  const auto store = OpenAnalysisStore(db_, false);
  int exit_code = 0;
  std::optional<StudyReader> reader =
      OpenDesigns(*store, db_, study_, DesignMetrics({metric_}, *constraints), &exit_code);
  if (!reader) return exit_code;
  std::string error;
  const std::optional<DesignTable> table =
      FindBest(*reader, metric_, maximize_ ? Sense::kMaximize : Sense::kMinimize, *constraints,
               count_, &error);
  if (!table) {
    std::cerr << db_ << ": error: " << error << '\n';
    return kExitBadInput;
  }
  Print(*table, Format());
  return 0;
}

int BestCommand::RunPareto() const {
  const std::optional<std::vector<MetricConstraint>> constraints =
      ParseConstraints(db_, constraints_);
  if (!constraints) return kExitBadInput;
  for (const std::string& m : maximized_) {
    if (std::find(metrics_.begin(), metrics_.end(), m) == metrics_.end()) {
      std::cerr << db_ << ": error: --max " << m << " is not one of --metrics " << metrics_[0]
                << "," << metrics_[1] << '\n';
      return kExitBadInput;
    }
  }
  const auto sense = [&](const std::string& m) {
    return std::find(maximized_.begin(), maximized_.end(), m) != maximized_.end()
               ? Sense::kMaximize
               : Sense::kMinimize;
  };
  const auto store = OpenAnalysisStore(db_, false);
  int exit_code = 0;
  std::optional<StudyReader> reader =
      OpenDesigns(*store, db_, study_, DesignMetrics(metrics_, *constraints), &exit_code);
  if (!reader) return exit_code;
  std::string error;
  const std::optional<DesignTable> table =
      FindParetoFront(*reader, metrics_[0], sense(metrics_[0]), metrics_[1], sense(metrics_[1]),
                      *constraints, &error);
  if (!table) {
    std::cerr << db_ << ": error: " << error << '\n';
    return kExitBadInput;
  }
  Print(*table, Format());
  return 0;
}

}  // namespace sssp::sweep
