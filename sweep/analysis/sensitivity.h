// Central-difference sensitivities of a one-at-a-time study
// (docs/sensitivity.md): for every metric m and variable v, with the base case
// (v0, m0) and the cases moved to v- < v0 < v+,
//   derivative  dm/dv = (m+ - m-) / (v+ - v-)           (central)
//   forward     F = (m+ - m0) / (v+ - v0),  backward  B = (m0 - m-) / (v0 - v-)
//   elasticity  e = (dm/dv) * v0 / m0                    (d ln m / d ln v at the base)
//   second      d2m/dv2 = (F - B) / ((v+ - v-)/2)        (curvature; near an optimum the
//                                                        first derivative is a small difference)
// and, for every metric held fixed and every ordered pair of variables,
//   exchange ratio  d(of)/d(per) at fixed m = -(dm/d per) / (dm/d of),
// e.g. lb of payload per second of orbiter Isp at fixed GLOW.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sweep/analysis/results_reader.h"

namespace sssp::sweep {

struct SensitivityOptions {
  /// Nonlinearity: a central derivative is flagged "nonlinear" when
  ///   |F - B| > tolerance * max(|F|, |B|).
  double tolerance = 0.05;
  bool IsValid(std::string* error) const;
};

/// How a derivative was obtained; kNone is a clean central difference.
enum class DifferenceFlag {
  kNone,          ///< central difference, F and B agree within the tolerance
  kNonlinear,     ///< central difference, F and B disagree beyond the tolerance
  kMinusFailed,   ///< the minus case failed (or lacks the metric): the forward difference
  kPlusFailed,    ///< the plus case failed (or lacks the metric): the backward difference
  kBaseFailed,    ///< the base failed: central difference only, no F, B or elasticity
  kNoDifference,  ///< too few cases converged: no derivative
};
/// "", "nonlinear", "minus_failed", "plus_failed", "base_failed", "no_difference".
const char* DifferenceFlagName(DifferenceFlag flag);

/// One metric with respect to one variable.
struct Sensitivity {
  std::string metric, variable;
  double base_value = 0.0;            ///< v0, in the variable's unit
  double step = 0.0;                  ///< the step used: (v+ - v-)/2 central, |v± - v0| one-sided
  std::optional<double> base_metric;  ///< m0
  std::optional<double> derivative, elasticity, forward, backward;
  std::optional<double> second_derivative;  ///< central cases only
  DifferenceFlag flag = DifferenceFlag::kNone;
  /// A flag that makes the value unfit for a gate: neither kNone nor kNonlinear.
  bool degraded() const {
    return flag != DifferenceFlag::kNone && flag != DifferenceFlag::kNonlinear;
  }
};

/// d(of)/d(per) at fixed `metric`.
struct ExchangeRatio {
  std::string metric, of_variable, per_variable;
  std::optional<double> ratio;
  /// "" when both derivatives are clean; else "variable:flag" entries joined
  /// by ',' (and "zero_denominator" when dm/d(of) is zero).
  std::string flag;
  bool degraded = false;  ///< no ratio, or a derivative from one side only
};

struct SensitivityTable {
  std::string study;
  std::int64_t study_id = 0;
  double tolerance = 0.0;
  std::string base_status;  ///< the base case's status
  std::vector<std::string> variables, metrics;
  std::vector<Sensitivity> sensitivities;      ///< metric-major, variables in study order
  std::vector<ExchangeRatio> exchange_ratios;  ///< metric-major, then per, then of

  const Sensitivity* Find(const std::string& metric, const std::string& variable) const;
  const ExchangeRatio* FindRatio(const std::string& metric, const std::string& of_variable,
                                 const std::string& per_variable) const;
};

/// Computes the table of a one-at-a-time study. nullopt with *error set when
/// the study has no base case (not one-at-a-time).
std::optional<SensitivityTable> ComputeSensitivities(const StoredStudy& study,
                                                     const SensitivityOptions& options,
                                                     std::string* error);

/// Creates the analysis tables when missing and replaces the study's rows
/// (docs/sensitivity.md: sensitivities, exchange_ratios). Throws StoreError.
void StoreSensitivities(ResultsStore& store, const SensitivityTable& table);

/// What to print: derivatives of `metrics` (all when empty) and exchange
/// ratios at `constrained` metrics (all when it holds "all").
struct SensitivityFilter {
  std::vector<std::string> metrics;
  std::vector<std::string> constrained;
};
std::string FormatSensitivityTable(const SensitivityTable& table, const SensitivityFilter& filter);
std::string FormatSensitivityCsv(const SensitivityTable& table, const SensitivityFilter& filter);
std::string FormatSensitivityJson(const SensitivityTable& table, const SensitivityFilter& filter);

/// "%.6g" with "" for nullopt: the numbers of the tables.
std::string FormatValue(std::optional<double> value);

}  // namespace sssp::sweep
