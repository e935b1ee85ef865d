#include "sweep/analysis/constraint.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace sssp::sweep {
namespace {

std::string_view Trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

}  // namespace

std::optional<MetricConstraint> ParseConstraint(std::string_view text, std::string* error) {
  const auto fail = [&](const std::string& why) -> std::optional<MetricConstraint> {
    if (error) *error = "constraint '" + std::string(text) + "': " + why;
    return std::nullopt;
  };
  const size_t at_most = text.find("<=");
  const size_t at_least = text.find(">=");
  if ((at_most == std::string_view::npos) == (at_least == std::string_view::npos)) {
    return fail("expected METRIC<=VALUE or METRIC>=VALUE");
  }
  MetricConstraint c;
  const size_t op = at_most != std::string_view::npos ? at_most : at_least;
  c.kind = at_most != std::string_view::npos ? BoundKind::kAtMost : BoundKind::kAtLeast;
  c.metric = std::string(Trim(text.substr(0, op)));
  const std::string_view value = Trim(text.substr(op + 2));
  if (c.metric.empty()) return fail("no metric before the operator");
  if (value.empty()) return fail("no value after the operator");
  double limit = 0.0;
  const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), limit);
  if (ec != std::errc() || end != value.data() + value.size() || !std::isfinite(limit)) {
    return fail("'" + std::string(value) + "' is not a finite number");
  }
  c.limit = limit;
  c.text = c.metric + (c.kind == BoundKind::kAtMost ? "<=" : ">=") + std::string(value);
  return c;
}

double ConstraintMargin(const MetricConstraint& constraint, double value) {
  if (!std::isfinite(value)) return std::numeric_limits<double>::quiet_NaN();
  return constraint.kind == BoundKind::kAtMost ? constraint.limit - value
                                               : value - constraint.limit;
}

bool MeetsConstraint(const MetricConstraint& constraint, double value) {
  const double margin = ConstraintMargin(constraint, value);
  return margin >= 0.0;  // false for NaN
}

std::vector<std::string> UnknownConstraintMetrics(const std::vector<MetricConstraint>& constraints,
                                                  const std::vector<std::string>& stored_metrics) {
  std::vector<std::string> unknown;
  for (const MetricConstraint& c : constraints) {
    if (std::find(stored_metrics.begin(), stored_metrics.end(), c.metric) ==
        stored_metrics.end()) {
      unknown.push_back(c.metric);
    }
  }
  return unknown;
}

}  // namespace sssp::sweep
