// A metric across two variables of a grid: the pivot behind a carpet plot.
// Columns are the distinct values of x, rows those of y, both ascending; a
// cell holds the metric of the converged case at (x, y), or the failure code
// of a failed one. On a grid of more than two variables the pivot is a
// slice: every other variable sits at one of its levels (docs/decisions.md),
// given with --at VAR=VALUE, else the base case's value where that is a
// level, else the middle level.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sweep/analysis/results_reader.h"
#include "sweep/store/study_reader.h"

namespace sssp::sweep {

struct TradeCell {
  enum class State { kEmpty, kValue, kFailed, kPending, kMissing };
  State state = State::kEmpty;  ///< kEmpty: no case at (x, y); kMissing: converged, no value
  double value = 0.0;           ///< kValue
  std::string failure_code;     ///< kFailed
  /// The value, or the failure code, "pending", "missing" or "" for a table.
  std::string Text() const;
};

/// One variable held fixed by a slice.
struct SliceLevel {
  enum class Source {
    kGiven,   ///< --at VAR=VALUE
    kBase,    ///< not given: the base case's value, a level of the grid
    kMiddle,  ///< not given, the base value no level: the middle level
  };
  std::string variable;
  double level = 0.0;  ///< the stored level, bit for bit
  Source source = Source::kGiven;
  /// How the level was found: "exact", "within 1e-9 of the level", or the
  /// reason a default was taken ("the base case's value", "the middle level
  /// (base value 3.5 is no level)").
  std::string how;
};

/// The level of `levels` (stored values, ascending) that `text` names: the
/// level equal to the double `text` parses to, else the only level within a
/// relative 1e-9 of it. nullopt with *error listing the levels when it names
/// none (or is no number, or is within 1e-9 of two levels); *how says which
/// match was made.
std::optional<double> MatchLevel(const std::vector<double>& levels, const std::string& text,
                                 std::string* how, std::string* error);

/// The slice of a trade over x and y: every variable of the header other
/// than x and y that has levels, at its level. `at` holds "VAR=VALUE" texts.
/// nullopt with *error when an --at is malformed, names no variable, names x
/// or y, names one twice, names a variable without levels, or a value is no level.
std::optional<std::vector<SliceLevel>> ResolveSlice(const StudyHeader& header, const std::string& x,
                                                    const std::string& y,
                                                    const std::vector<std::string>& at,
                                                    std::string* error);

struct TradeTable {
  std::string study, x, y, metric;
  std::vector<SliceLevel> slice;  ///< the variables held fixed, in study order
  std::vector<double> x_values, y_values;
  std::vector<std::vector<TradeCell>> cells;  ///< [y index][x index]
  int failed = 0;
};

/// Pivots `metric` over x and y. nullopt with *error set when a name is not
/// the study's or two cases share a cell (the study moves another variable).
std::optional<TradeTable> PivotTrade(const StoredStudy& study, const std::string& x,
                                     const std::string& y, const std::string& metric,
                                     std::string* error);

/// The same over the cases `reader` has left, keeping only those on `slice`
/// (the reader must read x, y, metric and every slice variable).
std::optional<TradeTable> PivotTrade(StudyReader& reader, const std::string& x,
                                     const std::string& y, const std::string& metric,
                                     const std::vector<SliceLevel>& slice, std::string* error);

std::string FormatTradeTable(const TradeTable& table);
/// Tidy CSV: one record per case, columns y, x, the slice's variables (their
/// fixed levels), the metric, status (converged, failed, pending) and
/// failure_code. A failed case's metric is empty.
std::string FormatTradeCsv(const TradeTable& table);
std::string FormatTradeJson(const TradeTable& table);

}  // namespace sssp::sweep
