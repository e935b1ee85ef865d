// The `optimize` design of a study (docs/optimize.md): an objective metric to
// minimize or maximize, inequality constraints on metrics, the NLopt method,
// its starts, budget and tolerances. The variables' ranges are the bounds.
// Read from the study's `design` object, which sweep/study leaves to this
// reader past its "type".
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "sweep/analysis/constraint.h"
#include "sweep/analysis/pareto.h"
#include "sweep/study/study.h"

namespace sssp::sweep {

/// The NLopt methods a study may name (docs/optimize.md compares them).
enum class OptimizeAlgorithm {
  kCobyla,   ///< LN_COBYLA: local, takes the constraints directly (the default with constraints)
  kBobyqa,   ///< LN_BOBYQA: local, quadratic models, bounds only (the default without)
  kSbplx,    ///< LN_SBPLX: local, Subplex, robust to noise, bounds only
  kDirectL,  ///< GN_DIRECT_L: global and deterministic, bounds only; then a BOBYQA polish
  kIsres,    ///< GN_ISRES: global, stochastic, takes constraints; then a COBYLA polish
};
/// "cobyla", "bobyqa", "sbplx", "direct_l", "isres".
const char* OptimizeAlgorithmName(OptimizeAlgorithm algorithm);
/// True for the methods that take inequality constraints.
bool TakesConstraints(OptimizeAlgorithm algorithm);
/// True for the global methods (a local polish follows them).
bool IsGlobal(OptimizeAlgorithm algorithm);

struct OptimizeDesign {
  std::string objective;  ///< a stored metric, e.g. "glow_lb"
  Sense sense = Sense::kMinimize;
  std::vector<MetricConstraint> constraints;
  OptimizeAlgorithm algorithm = OptimizeAlgorithm::kBobyqa;
  int starts = 1;             ///< points of a Latin hypercube of the bounds, one run each
  int max_evaluations = 200;  ///< per start, the polish of a global method included
  double x_tolerance =
      1e-4;  ///< stop when a step moves every variable less than this share of its range
  double f_tolerance =
      1e-9;  ///< stop when a step changes the objective by less than this, relative
  /// A constraint is active at the optimum when its margin is within this
  /// share of |limit| (of 1 for a zero limit).
  double active_tolerance = 1e-3;
  std::uint64_t seed = 0;  ///< the starts' hypercube and each start's NLopt seed
};

/// The most starts and evaluations per start a design may ask for. A start's
/// evaluations are stored at case_index start * kOptimizerCaseStride + iteration.
inline constexpr int kMaxOptimizeStarts = 1000;
inline constexpr std::int64_t kOptimizerCaseStride = 1'000'000;
/// A changed design run with --extend finds the stored evaluations moved up
/// by whole blocks of this many case indices (ShiftOptimizerCases): above any
/// design's starts, post-optimal pseudo-starts included.
inline constexpr std::int64_t kOptimizerGenerationStride = 1'000'000'000'000;
inline constexpr int kMaxOptimizeEvaluations = 999'999;

/// Lower and upper bound of each variable, in its unit: the ends of its range
/// or span. A variable with a log range moves in log.
struct OptimizeBounds {
  std::vector<double> lower, upper;
};
OptimizeBounds BoundsOf(const Study& study);

/// Reads the optimize design of `study` (design type kOptimize). `text` is the
/// study document as read, for line and column in messages (empty: the
/// study's stored definition). Throws input::InputError naming the file, line,
/// column and JSON path of every fault: an unknown key or algorithm, a
/// constraint that is not {"metric", "max"|"min"}, a variable without a range,
/// constraints with a method that takes none.
OptimizeDesign ReadOptimizeDesign(const Study& study, std::string_view text = {});

}  // namespace sssp::sweep
