// Runs an optimize study (docs/optimize.md): NLopt starts from a Latin
// hypercube of the bounds, concurrently on oneTBB, every evaluation an exact
// synthesis stored as a case of role `optimizer` with its start and
// iteration. The store is the optimizer's memory: a rerun replays the stored
// evaluations by case identity, evaluates no case twice and reaches the same
// optimum bit for bit. A failed case is an infeasible point, never a NaN.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "sweep/optimize/optimize_design.h"
#include "sweep/runner/study_runner.h"
#include "sweep/store/results_store.h"
#include "sweep/study/shard.h"
#include "sweep/study/study.h"

namespace sssp::sweep {

struct OptimizeOptions {
  int threads = 0;  ///< starts run at once; <= 0: every core
  synthesis::CaseBudget budget;
  CaseEvaluator evaluator;  ///< empty: synthesis::EvaluateCase
  /// Set from outside (a signal handler): no evaluation starts after it.
  const std::atomic<bool>* stop = nullptr;
  /// A line every progress_seconds: evaluations, best feasible so far, starts done.
  std::ostream* progress = nullptr;
  double progress_seconds = 10.0;
  /// One shard of the starts (`--shard I/N`, docs/optimize.md): only the
  /// starts s with s mod N = I - 1 run (every start's first point is still
  /// evaluated, for the penalty's reference); no post-optimal step and no
  /// stored result: the merged shards' run finishes the study.
  Shard shard;
};

/// How one start ended.
struct OptimizeStart {
  int start = 0;
  std::vector<double> initial;  ///< its point of the hypercube, in the variables' units
  /// NLopt's end ("xtol_reached", "ftol_reached", "maxeval_reached", "roundoff_limited",
  /// "failure"), "no_feasible_point" when it found none, "interrupted" when stopped.
  std::string reason;
  std::int64_t calls = 0;       ///< points NLopt asked for
  std::int64_t best_case = -1;  ///< case_index of its best feasible point; -1: none
  double best_objective = 0.0;  ///< the objective there, in the metric's unit
  std::vector<double> best_values;
};

/// A constraint at the optimum.
struct ConstraintAtOptimum {
  MetricConstraint constraint;
  double value = 0.0;   ///< the metric at the optimum
  double margin = 0.0;  ///< ConstraintMargin: >= 0 met
  bool active = false;  ///< |margin| <= active_tolerance * max(|limit|, 1)
};

struct OptimizeResult {
  bool found = false;  ///< a feasible point exists
  std::int64_t case_index = -1;
  std::string identity;
  std::vector<double> values;  ///< the optimum, in the variables' units
  double objective = 0.0;
  int best_start = -1;
  std::vector<ConstraintAtOptimum> constraints;
  std::vector<OptimizeStart> starts;
  /// Post-optimal sensitivities (docs/optimize.md): d objective / d variable
  /// at the optimum by central differences, per variable (NaN where a
  /// neighbour failed); the shadow price d objective* / d limit of each
  /// active constraint by re-optimizing at a relaxed limit (NaN: inactive).
  std::vector<double> derivatives, shadow_prices;
  std::int64_t calls = 0;         ///< points asked for, all starts
  std::int64_t evaluated = 0;     ///< cases this run evaluated (stored)
  std::int64_t replayed = 0;      ///< points answered from the store without evaluating
  std::int64_t failed = 0;        ///< of the evaluated, cases that failed
  std::int64_t stored_cases = 0;  ///< the study's evaluations in the store after the run
  bool interrupted = false;
  std::string store_error;  ///< non-empty: the store failed and the run stopped
  std::string input_error;  ///< non-empty: e.g. an objective no case reports
  double wall_s = 0.0;
};

/// Runs (or resumes) the optimization of `study` into the registered study
/// `study_id` of `store`; `writer_id` (StartRun) gets a heartbeat at every
/// commit. Stores the result (StoreOptimizeResult) unless interrupted or a
/// shard (options.shard), whose result holds only its own starts.
/// nullopt with *error set (naming the database) when `store` holds no
/// study named study.name; a database fault before the starts throws
/// StoreError, one during them is the result's store_error.
std::optional<OptimizeResult> RunOptimization(const Study& study, const OptimizeDesign& design,
                                              ResultsStore& store, std::int64_t study_id,
                                              std::int64_t writer_id,
                                              const OptimizeOptions& options, std::string* error);

/// The result as stored (optimizer_results.result): JSON.
nlohmann::ordered_json OptimizeResultJson(const Study& study, const OptimizeDesign& design,
                                          const OptimizeResult& result);

}  // namespace sssp::sweep
