// Published figures of historical two-stage shuttle designs set beside a
// synthesis result: the anchor table studies/decks/baseline-anchors.csv and
// the comparison docs/baseline.md prints (`sssp run DECK --anchors CSV`).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "engine/synthesis/synthesis.h"

namespace sssp::report {

/// What a published figure is to our vehicle.
enum class FigureRole {
  kAnchor,      ///< a published output our vehicle is calibrated to: held within `tolerance`
  kComparison,  ///< a published output of another design: printed with its difference
  kInput,       ///< a published input of the design (payload, engines): printed, never held
};
const char* FigureRoleName(FigureRole role);  ///< "anchor", "comparison", "input"

/// One row of the anchor table (header: design, quantity, metric, value, unit,
/// role, tolerance, source, url, quote).
struct PublishedFigure {
  std::string design;    ///< the vehicle the figure belongs to
  std::string quantity;  ///< what the figure is, in words
  std::string metric;    ///< the synthesis::SummaryMetrics name it is compared with (`glow_lb`)
  double value = 0.0;    ///< the published figure, in `unit` (the metric's unit)
  std::string unit;
  FigureRole role = FigureRole::kComparison;
  double tolerance = 0.0;  ///< kAnchor: |model/value - 1| allowed; otherwise 0
  std::string source;      ///< author, title, publication
  std::string url;         ///< the page the figure was read from
  std::string quote;       ///< the source's words for the figure
  int line = 0;            ///< the CSV line the row starts on
};

/// Parses the anchor table. Every row needs a known metric (one of
/// SummaryMetrics), a finite value, a role, a source URL and a quote; an
/// anchor row a tolerance in (0, 1). Throws input::InputError whose
/// diagnostic names `file`, the line, the column (the CSV field's number,
/// from 1) and, as its parameter, the column's name.
std::vector<PublishedFigure> ParsePublishedFigures(std::string_view csv, std::string_view file);

struct FigureComparison {
  PublishedFigure figure;
  double model = 0.0;       ///< our value of figure.metric
  double difference = 0.0;  ///< model / published - 1
  bool held() const;        ///< kAnchor: |difference| <= tolerance; others: true
};

/// Our value of every figure's metric in a converged result.
std::vector<FigureComparison> CompareWithPublished(const synthesis::SynthesisResult& result,
                                                   const std::vector<PublishedFigure>& figures);

/// The comparison as a Markdown table: design, quantity, published, ours,
/// difference (%), role, source.
std::string FormatFigureComparison(const std::vector<FigureComparison>& comparisons);

}  // namespace sssp::report
