// Vega-Lite specifications of the report's figures (docs/report.md, "The HTML
// report"), built as JSON with their data inline. Each builder takes plain
// values; the report (html_report.h) decides what to plot and thins large
// studies before it calls them.
#pragma once

#include <nlohmann/json.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace sssp::sweep {

using Json = nlohmann::ordered_json;

/// One figure: the element id it renders into, its caption and its spec.
struct Figure {
  std::string id;       ///< HTML id, [a-z0-9-]
  std::string caption;  ///< shown under the figure
  Json spec;            ///< a Vega-Lite v5 specification
};

/// An axis label with its unit: "glow_lb" -> "GLOW (lb)", "liftoff_tw" ->
/// "liftoff T/W (-)"; `unit` (a parameter's manual unit) wins when given.
std::string AxisLabel(const std::string& name, const std::string& unit = "");

/// A histogram from bins computed here: [low, high) and count.
struct Bin {
  double low = 0.0, high = 0.0;
  long long count = 0;
};
/// `values` in `bins` equal bins over their range; integers with a small
/// range get one bin per integer.
std::vector<Bin> MakeBins(const std::vector<double>& values, int bins);
Json HistogramSpec(const std::string& title, const std::string& x_label,
                   const std::vector<Bin>& bins);

/// A point of a study: its variable values, the metric value when it
/// converged, and the outcome ("converged" or a failure code).
struct PlotPoint {
  std::vector<double> x;
  std::optional<double> y;
  std::string outcome;
  std::int64_t case_index = 0;
};

/// Metric against one variable: the converged points joined, failed points
/// marked on the lower edge of the plot and coloured by failure code.
Json LinePlotSpec(const std::string& title, const std::string& x_label,
                  const std::string& y_label, const std::vector<PlotPoint>& points);

/// A two-variable grid: levels a_i, b_j and m_ij (nullopt where the case
/// failed or is missing).
struct GridData {
  std::string a_name, b_name, metric;
  std::string a_label, b_label, metric_label;
  std::vector<double> a, b;
  std::vector<std::vector<std::optional<double>>> m;  ///< [i][j]
  std::vector<std::vector<std::string>> outcome;      ///< [i][j]
};

/// The carpet plot: each node (i, j) at abscissa i/(na-1) + K j/(nb-1) (a
/// "cheater" axis with no scale) and ordinate m_ij; lines of constant a and
/// of constant b, each labelled with its value at its end.
Json CarpetSpec(const std::string& title, const GridData& grid);
/// A heat map of m over the grid, each cell labelled with its value.
Json HeatMapSpec(const std::string& title, const GridData& grid);
/// Cells coloured by outcome (converged, or the failure code).
Json GridFailureMapSpec(const std::string& title, const GridData& grid);
/// Points in two variables (or one) coloured by outcome.
Json PointFailureMapSpec(const std::string& title, const std::vector<std::string>& labels,
                         const std::vector<PlotPoint>& points);

/// A tornado chart: one bar per variable from 0 to its elasticity, longest on top.
struct Bar {
  std::string label;
  double value = 0.0;
};
Json TornadoSpec(const std::string& title, const std::string& x_label, std::vector<Bar> bars);

/// Every variable (columns) against every metric (rows), one point per case.
Json ScatterMatrixSpec(const std::vector<std::string>& variables,
                       const std::vector<std::string>& metrics,
                       const std::vector<std::string>& labels,  ///< variables then metrics
                       const std::vector<std::vector<double>>& rows);

/// Grouped bars of measures per variable, faceted by metric; `low`/`high`
/// (optional) draw interval bars.
struct MeasureValue {
  std::string metric, variable, measure;
  double value = 0.0;
  std::optional<double> low, high;
};
Json MeasuresSpec(const std::string& title, const std::string& x_label,
                  const std::vector<MeasureValue>& values);

/// Time histories (altitude, velocity, flight-path angle, dynamic pressure,
/// weight against time) of the phases, one panel each.
struct SeriesPoint {
  std::string phase;
  double t_s = 0.0;
  std::vector<double> values;  ///< in the order of `labels`
};
Json TimeHistorySpec(const std::string& title, const std::vector<std::string>& labels,
                     const std::vector<SeriesPoint>& points);
/// Latitude against longitude, by phase.
Json GroundTrackSpec(const std::string& title, const std::vector<SeriesPoint>& points);

}  // namespace sssp::sweep
