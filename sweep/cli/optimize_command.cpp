#include "sweep/cli/optimize_command.h"

#include <algorithm>
#include <cmath>
#include <iostream>
#include <thread>

#include "engine/input/deck.h"
#include "engine/model/format.h"
#include "sweep/cli/exit_codes.h"
#include "sweep/cli/store_notes.h"
#include "sweep/optimize/optimize_design.h"
#include "sweep/optimize/optimizer.h"
#include "sweep/optimize/optimizer_store.h"
#include "sweep/study/expansion.h"

namespace sssp::sweep {
namespace {

using json = nlohmann::ordered_json;

std::string Number(double v) { return model::FormatNumber(v); }

// The result as `sssp study run` and `sssp study status` print it.
void PrintResult(const json& r, const std::string& db, const std::string& study,
                 std::ostream& out) {
  const std::string objective = r.value("objective", "");
  if (!r.value("found", false)) {
    out << "no feasible point: no start found a converged case that meets every constraint\n";
  } else {
    out << "optimum (start " << r["best_start"].get<int>() << ", case "
        << r["case_index"].get<std::int64_t>() << "): " << r.value("sense", "") << " " << objective
        << " = " << Number(r["objective_value"].get<double>()) << '\n';
    for (const auto& [name, value] : r["values"].items())
      out << "  " << name << " = " << Number(value.get<double>()) << '\n';
    for (const json& c : r["constraints"]) {
      out << "  constraint " << c["constraint"].get<std::string>() << ": "
          << c["metric"].get<std::string>() << " = " << Number(c["value"].get<double>())
          << ", margin " << Number(c["margin"].get<double>())
          << (c["active"].get<bool>() ? " (active)" : " (inactive)");
      if (c.contains("shadow_price") && c["shadow_price"].is_number())
        out << ", shadow price " << Number(c["shadow_price"].get<double>()) << " " << objective
            << " per unit of its limit";
      out << '\n';
    }
    if (r.contains("derivatives")) {
      out << "  at the optimum, d " << objective << " / d";
      for (const auto& [name, value] : r["derivatives"].items())
        out << " " << name << " = " << (value.is_number() ? Number(value.get<double>()) : "-");
      out << '\n';
    }
  }
  out << "evaluations: " << r["calls"].get<std::int64_t>() << " points asked for, "
      << r["evaluated"].get<std::int64_t>() << " evaluated by this run, "
      << r["replayed"].get<std::int64_t>() << " from the store; "
      << r["stored_cases"].get<std::int64_t>() << " cases stored\n";
  for (const json& s : r["starts"]) {
    out << "  start " << s["start"].get<int>() << ": " << s["reason"].get<std::string>()
        << " after " << s["calls"].get<std::int64_t>() << " points";
    if (s.contains("best_objective"))
      out << ", best " << objective << " " << Number(s["best_objective"].get<double>()) << " (case "
          << s["best_case"].get<std::int64_t>() << ")";
    out << '\n';
  }
  if (r.value("found", false)) {
    out << "the optimum as a JSON case: sssp study case --db " << db << " --study " << study
        << " --optimum\n";
  }
}

// The digest of a study without placed cases does not see its design:
// compare the stored design, as a changed study is refused elsewhere. False
// (after the error) when it changed without --extend; with it, the stored
// definition becomes this one and the stored evaluations move up a block.
bool AcceptDesign(ResultsStore& store, const Study& study, const std::string& file,
                  const RegisterResult& registered, const RegisterOptions& registration) {
  const std::optional<StudyInfo> info = store.Info(study.name);
  if (!info) return true;
  const json stored = json::parse(info->definition, nullptr, false);
  const json& now = study.definition["design"];
  if (!stored.is_object() || !stored.contains("design") || stored["design"] == now) return true;
  if (!registration.extend) {
    std::cerr << file << ": error: study '" << study.name
              << "' is already stored with another optimize design (stored "
              << stored["design"].dump() << ", this one " << now.dump()
              << "): run it with --extend to optimize anew over the stored evaluations, "
                 "or give it another name or database\n";
    return false;
  }
  // The changed design's starts ask for other points at the same case
  // indices: the stored evaluations move out of their way, with the new
  // definition, in one transaction.
  Transaction transaction(store.connection());
  ShiftOptimizerCases(store.connection(), info->table);
  Statement update(store.connection(),
                   std::string("UPDATE studies SET definition = ?2, updated = ") + kSqlNow +
                       " WHERE study_id = ?1");
  update.Bind(1, registered.study_id).Bind(2, study.definition.dump()).Run();
  transaction.Commit();
  return true;
}

// The run's first line: the problem and what the store holds of it.
void PrintProblem(const Study& study, const OptimizeDesign& design,
                  const RegisterResult& registered, const Shard& shard) {
  std::cout << "study " << study.name << " (" << synthesis::EvaluationModeName(study.mode)
            << ", optimize): " << (design.sense == Sense::kMinimize ? "minimize " : "maximize ")
            << design.objective << " over " << study.variables.size() << " variable"
            << (study.variables.size() == 1 ? "" : "s") << ", " << design.constraints.size()
            << " constraint" << (design.constraints.size() == 1 ? "" : "s") << ", "
            << OptimizeAlgorithmName(design.algorithm) << ", " << design.starts << " start"
            << (design.starts == 1 ? "" : "s") << " of at most " << design.max_evaluations
            << " evaluations"
            << (shard.count > 1 ? ", shard " + shard.Name() + " of its starts" : std::string())
            << "; " << registered.total_cases << " evaluations stored\n"
            << std::flush;
}

// Runs the optimization; a store fault, or a study gone from the store,
// becomes the result's store_error.
OptimizeResult Optimize(const Study& study, const OptimizeDesign& design, ResultsStore& store,
                        const RegisterResult& registered, std::int64_t writer_id,
                        const RunOptions& options, const Shard& shard) {
  OptimizeOptions run;
  run.threads = options.threads;
  run.budget = options.budget;
  run.evaluator = options.evaluator;
  run.stop = options.stop;
  run.progress = options.progress;
  run.progress_seconds = options.progress_seconds;
  run.shard = shard;
  OptimizeResult result;
  try {
    std::string error;
    std::optional<OptimizeResult> ran =
        RunOptimization(study, design, store, registered.study_id, writer_id, run, &error);
    if (ran)
      result = std::move(*ran);
    else
      result.store_error = error;
  } catch (const StoreError& e) {
    result.store_error = e.what();
  }
  return result;
}

// What a shard ran (`--shard I/N`): its starts and evaluations, and how the
// study is finished. A shard stores no result: the merged shards' run does.
void PrintShard(const Study& study, const OptimizeDesign& design, const std::string& file,
                const Shard& shard, const OptimizeResult& result) {
  std::string starts;
  for (const OptimizeStart& s : result.starts)
    starts += (starts.empty() ? "" : ", ") + std::to_string(s.start);
  std::cout << "shard " << shard.Name() << ": ran start" << (result.starts.size() == 1 ? " " : "s ")
            << (starts.empty() ? "none" : starts) << " of " << design.starts
            << " (and every start's first point, which the penalty's reference needs)\n"
            << "evaluations: " << result.calls << " points asked for, " << result.evaluated
            << " evaluated by this run (" << result.failed << " failed), " << result.replayed
            << " from the store; " << result.stored_cases << " cases stored\n";
  for (const OptimizeStart& s : result.starts) {
    std::cout << "  start " << s.start << ": " << s.reason << " after " << s.calls << " points";
    if (s.best_case >= 0)
      std::cout << ", best " << design.objective << " " << Number(s.best_objective) << " (case "
                << s.best_case << ")";
    std::cout << '\n';
  }
  std::cout << "not finished: a shard holds some starts' evaluations and no optimum; merge every "
               "shard with `sssp db merge MERGED.sqlite SHARD.sqlite...`, then run `sssp study "
               "run "
            << file << " --db MERGED.sqlite` to finish (it replays the stored evaluations and "
            << "runs the post-optimal steps of study " << study.name << ")\n";
}

// The errors, or the result; the exit code.
int ReportResult(const Study& study, const OptimizeDesign& design, const std::string& file,
                 const std::string& db, const Shard& shard, const OptimizeResult& result) {
  if (!result.store_error.empty()) {
    std::cerr << db << ": error: " << result.store_error << "; " << result.evaluated
              << " evaluations of this run are committed\n";
    return cli::kExitDatabase;
  }
  if (!result.input_error.empty()) {
    std::cerr << file << ": error: " << result.input_error << '\n';
    return cli::kExitBadInput;
  }
  if (result.interrupted) {
    std::cerr << "interrupted: " << result.evaluated
              << " evaluations committed; run again to resume from the store\n";
    return cli::kExitInterrupted;
  }
  if (shard.count > 1) {
    PrintShard(study, design, file, shard, result);
    return cli::kExitOk;
  }
  std::cout << "evaluated " << result.evaluated << " in "
            << Number(std::round(result.wall_s * 100) / 100)
            << " s: " << result.evaluated - result.failed << " converged, " << result.failed
            << " failed (infeasible points)\n";
  PrintResult(OptimizeResultJson(study, design, result), db, study.name, std::cout);
  return result.found ? cli::kExitOk : cli::kExitNotConverged;
}

// An optimize study without a stored result: a shard's database (finished
// by merging the shards and running the merged study), or a run that has
// not ended (run it again to resume).
void PrintUnfinished(const StudyInfo& info, std::ostream& out) {
  const json definition = json::parse(info.definition, nullptr, false);
  if (!definition.is_object() || !definition.contains("design") ||
      !definition["design"].is_object() || definition["design"].value("type", "") != "optimize")
    return;
  if (info.shard.count > 1) {
    out << "  optimize study shard " << info.shard.Name()
        << ": the evaluations of its starts, not finished (no optimum here): merge every shard "
           "with `sssp db merge`, then run `sssp study run` of the study on the merged database\n";
  } else {
    out << "  optimize study not finished (no stored optimum): run `sssp study run` of the study "
           "on this database to resume or finish it\n";
  }
}

}  // namespace

int RunOptimizeStudy(const Study& study, const std::string& file, const std::string& db,
                     const RunOptions& options, const RegisterOptions& registration) {
  const OptimizeDesign design =
      ReadOptimizeDesign(study, input::ReadTextFile(file, input::kDefaultMaxFileBytes));
  ResultsStore store(db);
  cli::PrintOpenNotes(store);
  const Expansion expansion(study);
  const RegisterResult registered = store.RegisterStudy(study, expansion, registration);
  if (registered.outcome == Registration::kRefused) {
    std::cerr << file << ": error: " << registered.message << '\n';
    return cli::kExitBadInput;
  }
  if (!AcceptDesign(store, study, file, registered, registration)) return cli::kExitBadInput;
  const int threads = options.threads > 0
                          ? options.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const std::int64_t writer_id = store.StartRun(registered.study_id, CurrentProvenance(threads, 1));
  PrintProblem(study, design, registered, registration.shard);
  OptimizeResult result =
      Optimize(study, design, store, registered, writer_id, options, registration.shard);
  const bool clean = !result.interrupted && result.store_error.empty();
  try {
    store.FinishRun(registered.study_id, writer_id, clean && result.input_error.empty());
  } catch (const StoreError& e) {
    if (result.store_error.empty()) result.store_error = e.what();
  }
  return ReportResult(study, design, file, db, registration.shard, result);
}

std::optional<std::int64_t> StoredOptimumCase(ResultsStore& store, const std::string& name,
                                              std::string* error) {
  const std::optional<StudyInfo> info = store.Info(name);
  if (!info) {
    *error = "no study named '" + name + "'";
    return std::nullopt;
  }
  const std::optional<json> result = ReadOptimizeResult(store.connection(), info->study_id);
  if (!result) {
    *error = "study '" + name +
             "' has no stored optimum: it is not an optimize study, or its run has not finished "
             "(run it again to resume)";
    return std::nullopt;
  }
  if (!result->value("found", false) || !(*result)["case_index"].is_number_integer()) {
    *error = "study '" + name + "' has no optimum: no start found a feasible point";
    return std::nullopt;
  }
  return (*result)["case_index"].get<std::int64_t>();
}

void PrintOptimizeStatus(ResultsStore& store, const std::string& name, std::ostream& out) {
  const std::optional<StudyInfo> info = store.Info(name);
  if (!info) return;
  const std::optional<json> result = ReadOptimizeResult(store.connection(), info->study_id);
  if (!result) {
    PrintUnfinished(*info, out);
    return;
  }
  out << "  optimizer result (" << result->value("algorithm", "") << "):\n";
  PrintResult(*result, store.connection().path().string(), name, out);
}

bool AcceptOptimizeDesign(ResultsStore& store, const Study& study, const std::string& file,
                          const RegisterResult& registered, const RegisterOptions& registration) {
  return AcceptDesign(store, study, file, registered, registration);
}

int ReportOptimizeResult(const Study& study, const OptimizeDesign& design, const std::string& file,
                         const std::string& db, const OptimizeResult& result) {
  return ReportResult(study, design, file, db, Shard{}, result);
}

}  // namespace sssp::sweep
