// A requirement on one stored metric, "max_q_psf<=650" or "payload_lb>=40000",
// as `sssp best`, `sssp report --constraint` and the optimizer take it
// (docs/decisions.md). A design is feasible when it converged and meets every
// constraint; a failed case is never feasible.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace sssp::sweep {

enum class BoundKind {
  kAtMost,   ///< metric <= limit
  kAtLeast,  ///< metric >= limit
};

struct MetricConstraint {
  std::string metric;  ///< a stored metric name, e.g. "max_q_psf"
  BoundKind kind = BoundKind::kAtMost;
  double limit = 0.0;  ///< in the metric's unit
  std::string text;    ///< canonical spelling, e.g. "max_q_psf<=650"
};

/// Parses "METRIC<=VALUE" or "METRIC>=VALUE" (spaces around the operator are
/// allowed; VALUE is a finite number). nullopt with *error saying what is wrong.
std::optional<MetricConstraint> ParseConstraint(std::string_view text, std::string* error);

/// How far `value` is inside the constraint, in the metric's unit: positive
/// or zero when met, negative when violated (limit - value for <=, value -
/// limit for >=). NaN for a non-finite value (not met).
double ConstraintMargin(const MetricConstraint& constraint, double value);

/// True when `value` is finite and meets the constraint.
bool MeetsConstraint(const MetricConstraint& constraint, double value);

/// The metrics the constraints name that are not in `stored_metrics`, in the
/// constraints' order (for "unknown metric" errors).
std::vector<std::string> UnknownConstraintMetrics(const std::vector<MetricConstraint>& constraints,
                                                  const std::vector<std::string>& stored_metrics);

}  // namespace sssp::sweep
