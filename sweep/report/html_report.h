// `sssp report`: one self-contained HTML file of a results database
// (docs/report.md, "The HTML report"). Per study: the definition, the counts
// by outcome, a failure map, convergence histograms, and the plots of its
// design (line plots, carpet plot and heat map, tornado chart and exchange
// ratios, scatter matrix and sampled sensitivities); for one case its time
// histories and ground track, re-flown from its stored input. The figures are
// Vega-Lite specifications rendered by the vendored Vega bundles
// (third_party/vega), all inline: the file opens offline.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sweep/analysis/constraint.h"
#include "sweep/analysis/pareto.h"
#include "sweep/report/charts.h"
#include "sweep/store/results_store.h"

namespace sssp::sweep {

struct ReportOptions {
  std::vector<std::string> studies;        ///< empty: every stored study
  std::vector<std::string> metrics;        ///< empty: GLOW, stage gross weights, staging point
  std::optional<std::int64_t> case_index;  ///< the case re-flown (default: base or first converged)
  /// Thinning of large studies, each said in the report where it applies:
  int max_points = 2000;  ///< points of a scatter, line or failure plot (every k-th case)
  int max_lines = 15;     ///< lines of each family of a carpet plot (every k-th level)
  int max_cells = 60;     ///< levels per axis of a heat map or failure grid
  int histogram_bins = 30;
  int max_facets = 6;  ///< levels of a facet row or column (every k-th, the last kept)
  /// Carpet plots (variable pairs) of a grid; empty: the first two variables.
  std::vector<std::pair<std::string, std::string>> carpets;
  /// Shade the designs that meet every one and count them; a failed case never does.
  std::vector<MetricConstraint> constraints;
  /// The Pareto front of two metrics over the feasible designs, when given.
  struct ParetoAxes {
    std::string first, second;
    Sense first_sense = Sense::kMinimize, second_sense = Sense::kMinimize;
  };
  std::optional<ParetoAxes> pareto;
  bool IsValid(std::string* error) const;
};

struct Report {
  std::string html;
  std::vector<Figure> figures;  ///< in page order
};

/// "glow_lb,orbiter_landing_lb" or "glow_lb:min,payload_lb:max" (minimized
/// unless ":max"). nullopt with *error set.
std::optional<ReportOptions::ParetoAxes> ParseParetoAxes(const std::string& text,
                                                         std::string* error);

/// Builds the report. nullopt with *error set (a study, metric or carpet
/// variable that is not stored, a case index out of range); a database that cannot be read throws
/// StoreError.
std::optional<Report> BuildReport(ResultsStore& store, const std::string& title,
                                  const ReportOptions& options, std::string* error);

/// Parses what the page's export mode (report.html#export) leaves in the DOM
/// (chromium --dump-dom): per figure id its SVG text and its PNG as base64.
struct ExportedFigure {
  std::string id, svg, png_base64;
};
std::optional<std::vector<ExportedFigure>> ParseExportedFigures(const std::string& dom,
                                                                std::string* error);

}  // namespace sssp::sweep
