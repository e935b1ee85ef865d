// Vega-Lite specifications of the report's figures (docs/report.md, "The HTML
// report"), built as JSON with their data inline. Each builder takes plain
// values; the report (html_report.h) decides what to plot and thins large
// studies before it calls them.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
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
Json LinePlotSpec(const std::string& title, const std::string& x_label, const std::string& y_label,
                  const std::vector<PlotPoint>& points);

/// A two-variable grid: levels a_i, b_j and m_ij (nullopt where the case
/// failed or is missing).
struct GridData {
  std::string a_name, b_name, metric;
  std::string a_label, b_label, metric_label;
  std::vector<double> a, b;
  std::vector<std::vector<std::optional<double>>> m;  ///< [i][j]
  std::vector<std::vector<std::string>> outcome;      ///< [i][j]
};

/// Constraints drawn on a carpet: per constraint its text and its margin
/// (ConstraintMargin, >= 0 met) at each node [c][i][j], NaN where the case failed.
struct CarpetConstraints {
  std::vector<std::string> texts;
  std::vector<std::vector<std::vector<double>>> margins;
};

/// The carpet plot: each node (i, j) at abscissa i/(na-1) + K j/(nb-1) (a
/// "cheater" axis with no scale) and ordinate m_ij; lines of constant a and
/// of constant b, each labelled with its value at its end.
/// With constraints, each constraint's contour (margin 0, interpolated along
/// the carpet's lines) is drawn dashed and the part of each carpet cell that
/// meets every constraint is shaded.
Json CarpetSpec(const std::string& title, const GridData& grid,
                const CarpetConstraints& constraints = {});
/// A heat map of m over the grid, each cell labelled with its value.
Json HeatMapSpec(const std::string& title, const GridData& grid);
/// Cells coloured by outcome (converged, or the failure code).
Json GridFailureMapSpec(const std::string& title, const GridData& grid);
/// Points in two variables (or one) coloured by outcome.
Json PointFailureMapSpec(const std::string& title, const std::vector<std::string>& labels,
                         const std::vector<PlotPoint>& points);

/// The mean, min and max of a metric over the other variables at each level
/// of each variable (a main-effects plot), one panel per variable.
struct EffectPoint {
  std::string variable;  ///< its axis label
  double level = 0.0;
  double mean = 0.0, min = 0.0, max = 0.0;
  long long converged = 0, cases = 0;  ///< the cases behind the point, and all at the level
};
Json MainEffectsSpec(const std::string& title, const std::string& metric_label,
                     const std::vector<EffectPoint>& effects);

/// One panel of the two-factor interaction matrix: the cell means of a
/// metric over (a_i, b_j), averaged over the other variables, and the share
/// of the cell means' variance that is interaction (0: parallel lines).
struct InteractionPanel {
  std::string a_label, b_label;
  std::vector<double> a, b;
  std::vector<std::vector<std::optional<double>>> mean;  ///< [i][j]
  std::optional<double> share;
  size_t row = 0, column = 0;  ///< place in the matrix (variable indices)
};
Json InteractionMatrixSpec(const std::string& title, const std::string& metric_label,
                           const std::vector<InteractionPanel>& panels);

/// A case of a slice faceted over a third and fourth variable: a, b on the
/// axes of each panel, c the facet row, d the facet column (NaN: none).
struct FacetPoint {
  double a = 0.0, b = 0.0, c = 0.0, d = 0.0;
  std::optional<double> m;
  std::string outcome;      ///< "converged" or the failure code
  std::string feasibility;  ///< "" without constraints, else "feasible"/"infeasible"/"failed"
};
struct FacetLabels {
  std::string a, b, c, d, metric;  ///< c, d empty when there is no such facet
};
/// Family of curves: the metric against a, one line per level of b, in
/// small multiples over c (rows) and d (columns).
Json FamilyOfCurvesSpec(const std::string& title, const FacetLabels& labels,
                        const std::vector<FacetPoint>& points);
/// The failure map of (a, b) in small multiples over c and d.
Json FacetFailureMapSpec(const std::string& title, const FacetLabels& labels,
                         const std::vector<FacetPoint>& points);

/// Parallel coordinates: one line per design through every axis, axes scaled
/// to [0, 1] each between its printed min and max; a failed case's metrics
/// sit on a "failed" band below the axes. Each axis has its own interval
/// brush (a drag that starts near the axis); a design stays coloured when
/// its value lies inside the brush of every axis that has one, and the
/// others turn grey.
struct ParallelAxis {
  std::string label;
  double min = 0.0, max = 0.0;
};
struct ParallelLine {
  std::int64_t case_index = 0;
  std::vector<double> values;  ///< one per axis, NaN where there is none
  std::string group;           ///< colour group: "converged", "feasible", "infeasible", a code
};
Json ParallelCoordinatesSpec(const std::string& title, const std::vector<ParallelAxis>& axes,
                             const std::vector<ParallelLine>& lines);

/// Two metrics of every design, the non-dominated ones joined as the front.
struct ParetoPoint {
  double x = 0.0, y = 0.0;
  std::int64_t case_index = 0;
  std::string group;  ///< "feasible", "infeasible", "converged"
};
Json ParetoSpec(const std::string& title, const std::string& x_label, const std::string& y_label,
                const std::vector<ParetoPoint>& points, const std::vector<ParetoPoint>& front);

/// A tornado chart: one bar per variable from 0 to its elasticity, longest on top.
struct Bar {
  std::string label;
  double value = 0.0;
};
Json TornadoSpec(const std::string& title, const std::string& x_label, std::vector<Bar> bars);

/// Every variable (columns) against every metric (rows), one point per case.
/// `groups` (one per row, optional) colours the points: "feasible", "infeasible".
Json ScatterMatrixSpec(const std::vector<std::string>& variables,
                       const std::vector<std::string>& metrics,
                       const std::vector<std::string>& labels,  ///< variables then metrics
                       const std::vector<std::vector<double>>& rows,
                       const std::vector<std::string>& groups = {});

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
