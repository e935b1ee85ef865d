// A study as the report plots it: a compact table of the values it draws
// (every variable, the chosen metrics) and the per-case counters, read in one
// pass through the study's cursor (sweep/store/study_reader.h). A case costs
// 8 bytes a column plus about 30, so a million-case study of four variables
// and eight metrics is about 130 MB; the report aggregates and thins from it.
#pragma once

#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace sssp::sweep {

class ResultsStore;
struct StoredCase;
struct StudyHeader;

struct StudyTable {
  std::string name, mode, status, design_type, definition;
  std::vector<std::string> variables;  ///< every variable, in study order
  std::vector<std::string> metrics;    ///< every stored metric name
  std::vector<std::string> columns;    ///< the metrics read, in the order asked
  /// A grid's or zip's levels per variable, ascending (empty for sampled designs).
  std::map<std::string, std::vector<double>> levels;
  std::map<std::string, double> base_values;  ///< the base case's value of each variable
  /// The outcome of a case: index 0 is "converged", then each failure code,
  /// "failed" (no code) and "pending" as they are met.
  std::vector<std::string> outcome_names = {"converged"};

  // One entry per case, in case_index order.
  std::vector<double> values;  ///< row-major: variables, then columns; NaN for NULL,
                               ///< non-finite, or a metric of a case that did not converge
  std::vector<std::int64_t> case_index;
  std::vector<std::uint8_t> outcome;     ///< index into outcome_names
  std::vector<std::uint8_t> base;        ///< 1 for the one-at-a-time base case
  std::vector<std::int32_t> iterations;  ///< synthesis passes (trajectory mode: trajectories)
  std::vector<float> rhs_evaluations, wall_s;

  size_t size() const { return case_index.size(); }
  size_t width() const { return variables.size() + columns.size(); }
  double Variable(size_t row, size_t v) const { return values[row * width() + v]; }
  double Column(size_t row, size_t c) const { return values[row * width() + variables.size() + c]; }
  bool Converged(size_t row) const { return outcome[row] == 0; }
  bool Pending(size_t row) const { return outcome_names[outcome[row]] == "pending"; }
  const std::string& Outcome(size_t row) const { return outcome_names[outcome[row]]; }
  /// The position of `metric` in columns, or -1.
  int ColumnOf(const std::string& metric) const;
  /// True when every variable of the row is stored (not NULL).
  bool Complete(size_t row) const {
    for (size_t v = 0; v < variables.size(); ++v) {
      if (std::isnan(Variable(row, v))) return false;
    }
    return true;
  }
};

/// Reads study `name` with the metrics `columns` (those it stores; the others
/// are left out). nullopt with *error set when there is no such study.
/// `also`, when given, sees every case of the same pass (an accumulator of
/// aggregates), after `start` has seen the reader's header.
std::optional<StudyTable> ReadStudyTable(ResultsStore& store, const std::string& name,
                                         const std::vector<std::string>& columns,
                                         std::string* error,
                                         const std::function<void(const StudyHeader&)>& start = {},
                                         const std::function<void(const StoredCase&)>& also = {});

}  // namespace sssp::sweep
