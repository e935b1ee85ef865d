// One SSSP case as a pure function: CaseInput in, CaseResult out. No globals,
// no I/O; the same input gives the same numbers on any thread.
// The sweep service runs many of these at once. docs/case-evaluation.md.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/model/case_input.h"
#include "engine/synthesis/warm_start.h"

namespace sssp::synthesis {

struct SynthesisWorkspace;  // engine/synthesis/synthesis.h

/// Limits one case may spend, so that one pathological case cannot stall a
/// study. A case that reaches the step or evaluation limit fails with code
/// "budget_exceeded"; one that runs past its wall-clock seconds fails with
/// "wall_time_exceeded".
struct CaseBudget {
  std::int64_t max_integration_steps = 2'000'000;  ///< Kutta-Merson steps, all trajectories
  std::int64_t max_rhs_evaluations = 20'000'000;   ///< equations-of-motion evaluations
  /// Wall-clock seconds from the case's start; <= 0: no limit. The only
  /// non-deterministic limit (a slow machine may stop a case a fast one
  /// finishes) and the only clock EvaluateCase reads: once at the start,
  /// then every few integration steps, and only when it is set.
  double max_wall_s = 0.0;
};

/// What is evaluated.
enum class EvaluationMode {
  kSynthesis,   ///< the full synthesis: sizing and trajectory iterated until they agree
  kTrajectory,  ///< $DATA1 flown as given, with its GIS blocks (no sizing)
};
const char* EvaluationModeName(EvaluationMode mode);  ///< "synthesis" / "trajectory"

/// One result quantity. The name carries its unit (`glow_lb`, `staging_q_psf`).
struct Metric {
  std::string name;
  double value = 0.0;
};

struct CaseResult {
  bool succeeded() const { return failure_code.empty(); }
  /// Stable snake_case reason when the case did not converge ("" on success),
  /// e.g. "gis_iteration_limit", "synthesis_iterations_exhausted".
  std::string failure_code;
  std::string message;  ///< what a person needs to act on the failure
  int iterations = 0;   ///< synthesis passes (trajectory mode: trajectories flown)
  std::int64_t rhs_evaluations = 0;
  std::int64_t integration_steps = 0;
  /// Every quantity the case produced, in a fixed order for a given mode; a
  /// failed case keeps what it had computed before it failed.
  std::vector<Metric> metrics;
  /// Messages of the case and where it parts from the original
  /// (SynthesisResult::notes), as `sssp run --json` shows them.
  std::vector<std::string> notes;
  double MetricValue(std::string_view name, double missing = 0.0) const;
};

/// Evaluates one case. Never throws for anything the input can do.
/// `workspace` (may be null) is the worker's, carried from case to case
/// (SynthesisWorkspace); the result does not depend on it. `warm_start`
/// (null: cold, the default) seeds the case with a base case's converged
/// state; a case that converges writes its own state into `converged_state`
/// when given (docs/synthesis.md, "Warm starts").
CaseResult EvaluateCase(const model::CaseInput& input, const CaseBudget& budget,
                        EvaluationMode mode, SynthesisWorkspace* workspace = nullptr,
                        const WarmStart* warm_start = nullptr,
                        WarmStart* converged_state = nullptr);

/// The same into a caller's result, reusing the storage it holds (its
/// metrics, their names, its notes): a worker that keeps one CaseResult (and
/// one workspace) from case to case allocates little per case
/// (docs/performance.md). *result ends equal to what the overload above returns.
void EvaluateCase(const model::CaseInput& input, const CaseBudget& budget, EvaluationMode mode,
                  SynthesisWorkspace* workspace, const WarmStart* warm_start,
                  WarmStart* converged_state, CaseResult* result);

}  // namespace sssp::synthesis
