// The expectations of `sssp check` (schemas/expectations.schema.json,
// docs/sensitivity.md): chosen metrics, derivatives, elasticities and
// exchange ratios of a one-at-a-time study with the band each must fall in.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/input/deck.h"
#include "engine/input/diagnostics.h"
#include "sweep/analysis/sensitivity.h"

namespace sssp::sweep {

enum class ExpectationKind { kMetric, kDerivative, kElasticity, kSecondDerivative, kExchangeRatio };
const char* ExpectationKindName(ExpectationKind kind);  ///< "metric", "derivative", ...

struct Expectation {
  ExpectationKind kind = ExpectationKind::kMetric;
  std::string metric;                     ///< the metric (held fixed for an exchange ratio)
  std::string variable;                   ///< derivative, elasticity
  std::string of_variable, per_variable;  ///< exchange ratio: d(of)/d(per) at fixed metric
  std::optional<double> expected;
  /// The allowed band: [expected - w, expected + w] with
  /// w = max(abs, rel * |expected|), or the band given.
  double low = 0.0, high = 0.0;
  std::string note;
  std::string pointer;  ///< JSON pointer of the expectation, e.g. /expectations/3
  input::SourcePosition position;
  /// "derivative glow_lb / payload_lb" etc.
  std::string Label() const;
};

struct ExpectationSet {
  std::string study;                ///< "" when the file names none
  std::optional<double> tolerance;  ///< nonlinearity tolerance
  std::vector<Expectation> expectations;
};

/// Reads an expectations file. Throws input::InputError naming the file,
/// line, column and JSON path.
ExpectationSet ReadExpectations(std::string_view text, const std::filesystem::path& file);
ExpectationSet ReadExpectationsFile(const std::filesystem::path& path,
                                    std::uintmax_t max_bytes = input::kDefaultMaxFileBytes);

/// Names each expectation uses that the study lacks, as diagnostics at the
/// expectation's position (empty when all exist).
std::vector<input::Diagnostic> CheckNames(const ExpectationSet& set, const StoredStudy& study);
/// The same for a study not run yet: its name and variables, and its metrics
/// only when `metrics` is given (they are known once cases are stored).
std::vector<input::Diagnostic> CheckNames(const ExpectationSet& set, const std::string& study_name,
                                          const std::vector<std::string>& variables,
                                          const std::vector<std::string>* metrics);

struct ExpectationOutcome {
  const Expectation* expectation = nullptr;
  std::optional<double> measured;
  std::string flag;  ///< the derivative flags behind the value
  bool passed = false;
  std::string reason;  ///< why it failed: "outside the band", "no value: ..."
};

/// Measures every expectation in `table`. A value outside its band fails; so
/// does one that cannot be measured or comes from a degraded difference (a
/// failed neighbour); a nonlinear flag is shown but does not fail.
std::vector<ExpectationOutcome> EvaluateExpectations(const ExpectationSet& set,
                                                     const SensitivityTable& table);

std::string FormatOutcomes(const std::vector<ExpectationOutcome>& outcomes);

}  // namespace sssp::sweep
