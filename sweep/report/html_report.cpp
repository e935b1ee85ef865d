#include "sweep/report/html_report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "engine/input/diagnostics.h"
#include "engine/input/json_case.h"
#include "sweep/analysis/grid_effects.h"
#include "sweep/analysis/printed_table.h"
#include "sweep/analysis/results_reader.h"
#include "sweep/analysis/sampled_sensitivity.h"
#include "sweep/analysis/sensitivity.h"
#include "sweep/report/case_history.h"
#include "sweep/report/html_text.h"
#include "sweep/report/optimize_section.h"
#include "sweep/report/study_table.h"
#include "sweep/store/sqlite.h"
#include "sweep/study/study.h"

namespace sssp::sweep {
namespace vega_bundle {
std::string_view vega();
std::string_view vega_lite();
std::string_view vega_embed();
}  // namespace vega_bundle

namespace {

const std::vector<std::string> kDefaultMetrics = {"glow_lb", "booster_gross_lb", "orbiter_gross_lb",
                                                  "staging_velocity_fps", "staging_altitude_ft"};

std::string Escape(const std::string& text) { return HtmlEscape(text); }

// JSON inside a <script> element: "</" would end the element.
std::string ScriptJson(const Json& value) {
  std::string text = value.dump();
  for (size_t at = text.find("</"); at != std::string::npos; at = text.find("</", at + 3))
    text.replace(at, 2, "<\\/");
  return text;
}

std::string IdOf(const std::string& text) {
  std::string id;
  for (char c : text) {
    const bool keep = std::isalnum(static_cast<unsigned char>(c));
    id += keep ? static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : '-';
  }
  return id;
}

std::string Cell(std::optional<double> value) { return Escape(FormatValue(value)); }
std::string Cell(double value) { return Cell(std::optional<double>(value)); }

// The manual unit of each variable: its first parameter's, or its name's suffix.
std::map<std::string, std::string> VariableUnits(const Json& definition) {
  std::map<std::string, std::string> units;
  if (!definition.is_object() || !definition.contains("variables")) return units;
  for (const Json& v : definition["variables"]) {
    if (!v.is_object()) continue;
    std::string parameter;
    if (v.contains("parameter") && v["parameter"].is_string())
      parameter = v["parameter"].get<std::string>();
    if (v.contains("parameter") && v["parameter"].is_array() && !v["parameter"].empty() &&
        v["parameter"][0].is_string())
      parameter = v["parameter"][0].get<std::string>();
    const std::string name =
        v.contains("name") && v["name"].is_string()     ? v["name"].get<std::string>()
        : v.contains("alias") && v["alias"].is_string() ? v["alias"].get<std::string>()
                                                        : parameter;
    if (parameter.empty()) continue;
    std::string why;
    const auto targets = ParseTargets(parameter, &why);
    // The table's "none" is dimensionless; a note such as "see element" is
    // no unit, and the name's suffix decides.
    if (!targets || targets->empty()) continue;
    const std::string_view unit = targets->front().spec->unit;
    if (unit == "none")
      units[name] = "-";
    else if (!unit.empty() && unit.find(' ') == std::string::npos)
      units[name] = unit;
  }
  return units;
}

// Every k-th element's index so that at most `limit` remain (k = ceil(n/limit)).
std::vector<size_t> Thin(size_t n, size_t limit, size_t* stride) {
  *stride = std::max<size_t>(1, (n + limit - 1) / std::max<size_t>(1, limit));
  std::vector<size_t> keep;
  for (size_t k = 0; k < n; k += *stride) keep.push_back(k);
  return keep;
}

// Levels kept of a grid axis: every k-th, the last always.
std::vector<size_t> ThinLevels(size_t n, size_t limit) {
  size_t stride = 1;
  std::vector<size_t> keep = Thin(n, limit, &stride);
  if (!keep.empty() && keep.back() != n - 1) keep.push_back(n - 1);
  return keep;
}

// Every k-th element's index so that at most `limit` remain (k = ceil(n/limit)).
// (Thin and ThinLevels are above.)

// The design as the docs name it: today's "sobol" is a Sobol sequence.
std::string DesignName(const std::string& design) {
  if (design == "sobol") return "sobol (a Sobol sequence)";
  if (design == "saltelli") return "saltelli (Sobol indices)";
  return design.empty() ? "?" : design;
}

// The position of `value` among ascending `levels`, -1 when it is none of them.
int LevelIndex(const std::vector<double>& levels, double value) {
  const auto it = std::lower_bound(levels.begin(), levels.end(), value);
  if (it != levels.end() && *it == value) return static_cast<int>(it - levels.begin());
  return -1;
}

std::string Ordinal(size_t k) { return std::to_string(k) + (k == 2 ? "nd" : k == 3 ? "rd" : "th"); }

class PageBuilder {
 public:
  PageBuilder(ResultsStore& store, const ReportOptions& options)
      : store_(store), options_(options) {}

  bool AddStudy(const std::string& name, std::string* error);
  Report Finish(const std::string& title);

 private:
  void AddFigure(const std::string& id, const std::string& caption, Json spec) {
    html_ << "<figure><div class=\"chart\" id=\"" << id << "\"></div><figcaption>"
          << Escape(caption) << "</figcaption></figure>\n";
    figures_.push_back({id, caption, std::move(spec)});
  }
  void Note(const std::string& text) { html_ << "<p class=\"note\">" << Escape(text) << "</p>\n"; }
  std::string Label(const std::string& name) const {
    auto it = units_.find(name);
    return AxisLabel(name, it == units_.end() ? "" : it->second);
  }
  // The value of metric `metric` (a column) in row `row`; NaN when it has none.
  double Value(size_t row, const std::string& metric) const {
    const int c = t_->ColumnOf(metric);
    return c < 0 ? std::nan("") : t_->Column(row, static_cast<size_t>(c));
  }
  std::optional<double> MetricOf(size_t row, const std::string& metric) const {
    return FiniteMeasure(Value(row, metric));
  }
  bool Feasible(size_t row) const {
    if (!t_->Converged(row)) return false;
    for (const MetricConstraint& c : options_.constraints) {
      if (!MeetsConstraint(c, Value(row, c.metric))) return false;
    }
    return true;
  }
  // The colour group of a design: its failure, else feasible/infeasible
  // under the constraints, else "converged".
  std::string Group(size_t row) const {
    if (!t_->Converged(row)) return t_->Outcome(row);
    if (options_.constraints.empty()) return "converged";
    return Feasible(row) ? "feasible" : "infeasible";
  }
  std::string Feasibility(size_t row) const {
    if (options_.constraints.empty()) return "";
    return !t_->Converged(row) ? "failed" : Feasible(row) ? "feasible" : "infeasible";
  }

  // AddStudy's steps: the metrics to plot, the table read (with a grid's
  // effects summed in the same pass), the plotted rows and levels, and the
  // figures of the study's design.
  void ChooseMetrics(const StudyInfo& info);
  std::optional<StudyTable> ReadTable(const std::string& name,
                                      std::optional<GridEffectsAccumulator>* effects,
                                      std::string* error) const;
  void IndexRows();
  bool AddDesignFigures(const std::string& name, std::optional<GridEffectsAccumulator>& effects,
                        std::string* error);
  void AddOverview();
  void AddFailureMap();
  void AddConvergence();
  void AddLinePlots();
  bool IsGrid() const;
  std::vector<size_t> SliceLevels() const;
  std::optional<GridData> SliceGrid(size_t a, size_t b, const std::string& metric,
                                    size_t max_levels, std::string* note) const;
  CarpetConstraints CarpetMargins(size_t a, size_t b, const GridData& grid) const;
  void AddGrid();
  void AddCarpets(const std::vector<std::pair<size_t, size_t>>& pairs, bool with_heat_maps);
  void AddWholeGrid(const GridEffects& effects);
  void AddPairFigures(size_t a, size_t b);
  void AddParallelCoordinates();
  void AddPareto();
  void AddOneAtATime(const StoredStudy& study);
  void AddSampled(const std::string& name);
  // The correlation measures of an LHS or Sobol-sequence study over every
  // case of the table, equal to ComputeSampledSensitivities' without
  // holding the study's cases.
  SampledSensitivityTable SampledCorrelations() const;
  void AddSampledMeasures(const SampledSensitivityTable& table);
  bool AddHistory(std::string* error);

  ResultsStore& store_;
  const ReportOptions& options_;
  std::ostringstream html_;
  std::vector<Figure> figures_;
  std::string prefix_;
  std::vector<std::string> metrics_;
  std::map<std::string, std::string> units_;
  const StudyTable* t_ = nullptr;
  std::vector<size_t> rows_;  ///< the cases with every variable stored (those plotted)
  std::vector<std::vector<double>> levels_;  ///< a grid's levels per variable
  std::vector<std::vector<int>> level_of_;   ///< [variable][row]: index into levels_
};

bool PageBuilder::AddStudy(const std::string& name, std::string* error) {
  const std::optional<StudyInfo> info = store_.Info(name);
  if (!info) {
    *error = "no study '" + name + "' in the database";
    return false;
  }
  ChooseMetrics(*info);
  std::optional<GridEffectsAccumulator> effects;
  std::optional<StudyTable> table = ReadTable(name, &effects, error);
  if (!table) return false;
  t_ = &*table;
  prefix_ = IdOf(name);
  units_ = VariableUnits(Json::parse(table->definition, nullptr, false));
  IndexRows();
  html_ << "<section class=\"study\" id=\"study-" << prefix_ << "\">\n<h2>Study " << Escape(name)
        << "</h2>\n";
  AddOverview();
  const size_t missing = table->size() - rows_.size();
  if (missing > 0) {
    // A case with no stored value of a variable (NULL: a row edited by hand
    // or written by another tool) has no place on that axis.
    Note(std::to_string(missing) + (missing == 1 ? " case has" : " cases have") +
         " no stored value of a variable (NULL) and " + (missing == 1 ? "is" : "are") +
         " left out of the plots below.");
  }
  AddFailureMap();
  AddConvergence();
  if (!AddDesignFigures(name, effects, error)) return false;
  AddParallelCoordinates();
  AddPareto();
  if (table->design_type == "optimize") AddOptimizeSection(store_, name, prefix_, html_, figures_);
  if (!AddHistory(error)) return false;
  html_ << "</section>\n";
  t_ = nullptr;
  return true;
}

void PageBuilder::ChooseMetrics(const StudyInfo& info) {
  std::vector<std::string> stored;
  for (const auto& [metric, column] : info.metric_columns) stored.push_back(metric);
  auto is_stored = [&](const std::string& m) {
    return std::find(stored.begin(), stored.end(), m) != stored.end();
  };
  metrics_.clear();
  const std::vector<std::string>& wanted =
      options_.metrics.empty() ? kDefaultMetrics : options_.metrics;
  for (const std::string& m : wanted) {
    if (is_stored(m)) metrics_.push_back(m);
  }
  if (metrics_.empty()) {  // e.g. a trajectory-mode study: its first metrics
    for (size_t k = 0; k < stored.size() && metrics_.size() < 4; ++k) {
      if (stored[k].rfind("gis", 0) != 0 && stored[k] != "sections_flown")
        metrics_.push_back(stored[k]);
    }
  }
}

std::optional<StudyTable> PageBuilder::ReadTable(const std::string& name,
                                                 std::optional<GridEffectsAccumulator>* effects,
                                                 std::string* error) const {
  std::vector<std::string> columns = metrics_;
  for (const MetricConstraint& c : options_.constraints) columns.push_back(c.metric);
  if (options_.pareto) {
    columns.push_back(options_.pareto->first);
    columns.push_back(options_.pareto->second);
  }
  columns.push_back("trajectories_flown");
  // The grid's main effects and interactions are summed in the same pass
  // that fills the table (sweep/analysis/grid_effects.h).
  return ReadStudyTable(
      store_, name, columns, error,
      [&](const StudyHeader& header) {
        if (header.design_type == "grid" && header.variables.size() > 2 &&
            header.levels.size() == header.variables.size() && !metrics_.empty()) {
          effects->emplace(header, metrics_);
          if (!(*effects)->valid()) effects->reset();
        }
      },
      [&](const StoredCase& c) {
        if (*effects) (*effects)->Add(c);
      });
}

void PageBuilder::IndexRows() {
  rows_.clear();
  for (size_t r = 0; r < t_->size(); ++r) {
    if (t_->Complete(r)) rows_.push_back(r);
  }
  levels_.clear();
  level_of_.clear();
  if (!IsGrid()) return;
  for (size_t v = 0; v < t_->variables.size(); ++v) {
    levels_.push_back(t_->levels.at(t_->variables[v]));
    std::vector<int> of(t_->size(), -1);
    for (size_t r : rows_) of[r] = LevelIndex(levels_[v], t_->Variable(r, v));
    level_of_.push_back(std::move(of));
  }
}

bool PageBuilder::AddDesignFigures(const std::string& name,
                                   std::optional<GridEffectsAccumulator>& effects,
                                   std::string* error) {
  const std::string& design = t_->design_type;
  if (design == "one_at_a_time") {
    const std::optional<StoredStudy> study = LoadStudy(store_, name, error);
    if (!study) return false;
    AddOneAtATime(*study);
  } else if (IsSampledDesign(design)) {
    AddSampled(name);
  } else if (IsGrid() && t_->variables.size() == 2) {
    AddGrid();
  } else if (IsGrid() && t_->variables.size() > 2 && effects) {
    AddWholeGrid(effects->Finish());
  } else {
    AddLinePlots();
  }
  return true;
}

bool PageBuilder::IsGrid() const {
  if (t_->design_type != "grid" || t_->variables.size() < 2) return false;
  for (const std::string& v : t_->variables) {
    auto it = t_->levels.find(v);
    if (it == t_->levels.end() || it->second.size() < 2) return false;
  }
  return true;
}

void PageBuilder::AddOverview() {
  std::map<std::string, long long> outcomes;
  for (size_t r = 0; r < t_->size(); ++r) ++outcomes[t_->Outcome(r)];
  html_ << "<p>" << t_->size() << " cases, design <b>" << Escape(DesignName(t_->design_type))
        << "</b>, mode " << Escape(t_->mode) << ", status " << Escape(t_->status)
        << ". Metrics shown:";
  for (const std::string& m : metrics_) html_ << " <code>" << Escape(m) << "</code>";
  html_ << ".</p>\n<table class=\"counts\"><tr><th>outcome</th><th>cases</th></tr>\n";
  for (const auto& [outcome, n] : outcomes)
    html_ << "<tr><td>" << Escape(outcome) << "</td><td>" << n << "</td></tr>\n";
  html_ << "</table>\n";
  if (!options_.constraints.empty()) {
    long long feasible = 0, converged = 0;
    for (size_t r = 0; r < t_->size(); ++r) {
      converged += t_->Converged(r) ? 1 : 0;
      feasible += Feasible(r) ? 1 : 0;
    }
    html_ << "<p class=\"feasible\" id=\"" << prefix_ << "-feasible\">Constraints";
    for (const MetricConstraint& c : options_.constraints)
      html_ << " <code>" << Escape(c.text) << "</code>";
    html_ << ": <b><span class=\"feasible-count\">" << feasible << "</span> feasible</b> of "
          << t_->size() << " cases (" << converged << " converged; "
          << t_->size() - static_cast<size_t>(converged)
          << " failed or pending, never feasible). The figures shade the feasible designs.</p>\n";
  }
  html_ << "<details><summary>Definition</summary><pre>"
        << Escape(Json::parse(t_->definition, nullptr, false).dump(2)) << "</pre></details>\n";
}

void PageBuilder::AddFailureMap() {
  if (t_->variables.empty() || rows_.empty()) return;
  std::string note;
  if (IsGrid() && t_->variables.size() == 2) {
    if (auto grid = SliceGrid(0, 1, "", options_.max_cells, &note)) {
      AddFigure(prefix_ + "-failure-map",
                "Outcome of every grid cell: converged in grey, failures coloured by code.",
                GridFailureMapSpec("Failure map", *grid));
      if (!note.empty()) Note(note);
      return;
    }
  }
  if (IsGrid()) return;  // a larger grid: one failure map per pair below
  size_t stride = 1;
  const std::vector<size_t> keep = Thin(rows_.size(), options_.max_points, &stride);
  std::vector<PlotPoint> points;
  const size_t shown = std::min<size_t>(2, t_->variables.size());
  for (size_t k : keep) {
    const size_t r = rows_[k];
    PlotPoint p;
    for (size_t v = 0; v < shown; ++v) p.x.push_back(t_->Variable(r, v));
    p.outcome = t_->Outcome(r);
    p.case_index = t_->case_index[r];
    points.push_back(std::move(p));
  }
  std::vector<std::string> labels;
  for (size_t v = 0; v < shown; ++v) labels.push_back(Label(t_->variables[v]));
  AddFigure(prefix_ + "-failure-map",
            "Outcome of every case in its first variables: converged in grey, failures "
            "coloured by code.",
            PointFailureMapSpec("Failure map", labels, points));
  if (stride > 1)
    Note("The failure map shows every " + Ordinal(stride) + " case (" +
         std::to_string(points.size()) + " of " + std::to_string(rows_.size()) + ").");
}

void PageBuilder::AddConvergence() {
  std::vector<double> passes, trajectories, rhs, wall;
  const int trajectories_column = t_->ColumnOf("trajectories_flown");
  for (size_t r = 0; r < t_->size(); ++r) {
    if (t_->Pending(r)) continue;
    passes.push_back(t_->iterations[r]);
    rhs.push_back(t_->rhs_evaluations[r]);
    wall.push_back(t_->wall_s[r]);
    if (trajectories_column >= 0) {
      const double v = t_->Column(r, static_cast<size_t>(trajectories_column));
      if (std::isfinite(v)) trajectories.push_back(v);
    }
  }
  if (passes.empty()) return;
  html_ << "<h3>Convergence</h3>\n<div class=\"row\">\n";
  const int bins = options_.histogram_bins;
  const bool synthesis = t_->mode == "synthesis";
  AddFigure(prefix_ + "-hist-passes",
            synthesis ? "Synthesis passes per case" : "Trajectories flown per case",
            HistogramSpec(synthesis ? "Synthesis passes" : "Trajectories flown",
                          synthesis ? "synthesis passes (-)" : "trajectories (-)",
                          MakeBins(passes, bins)));
  if (!trajectories.empty()) {
    AddFigure(
        prefix_ + "-hist-trajectories", "Trajectories flown per case (all passes)",
        HistogramSpec("Trajectories flown", "trajectories (-)", MakeBins(trajectories, bins)));
  }
  AddFigure(prefix_ + "-hist-rhs", "Equations-of-motion evaluations per case",
            HistogramSpec("RHS evaluations", "RHS evaluations (-)", MakeBins(rhs, bins)));
  AddFigure(prefix_ + "-hist-wall", "Wall time per case (the only non-deterministic counter)",
            HistogramSpec("Wall time", "wall time (s)", MakeBins(wall, bins)));
  html_ << "</div>\n";
  Note("Histograms over the " + std::to_string(passes.size()) +
       " finished cases, binned here (at most " + std::to_string(bins) +
       " bins; integer counts in bins of whole integers).");
}

void PageBuilder::AddLinePlots() {
  if (t_->variables.empty() || rows_.empty()) return;
  std::vector<size_t> order = rows_;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return t_->Variable(a, 0) < t_->Variable(b, 0); });
  size_t stride = 1;
  const std::vector<size_t> keep = Thin(order.size(), options_.max_points, &stride);
  const std::string& x_name = t_->variables.front();
  html_ << "<h3>Metrics against " << Escape(Label(x_name)) << "</h3>\n<div class=\"row\">\n";
  for (const std::string& metric : metrics_) {
    std::vector<PlotPoint> points;
    for (size_t k : keep) {
      const size_t r = order[k];
      points.push_back(
          {{t_->Variable(r, 0)}, MetricOf(r, metric), t_->Outcome(r), t_->case_index[r]});
    }
    AddFigure(prefix_ + "-line-" + IdOf(metric),
              Label(metric) + " against " + Label(x_name) +
                  "; failed cases are crosses on the lower edge, coloured by failure code.",
              LinePlotSpec(Label(metric), Label(x_name), Label(metric), points));
  }
  html_ << "</div>\n";
  if (t_->variables.size() > 1)
    Note("Plotted against the first variable only; the others vary along the curve.");
  if (stride > 1)
    Note("Every " + Ordinal(stride) + " case is plotted (" + std::to_string(keep.size()) + " of " +
         std::to_string(order.size()) + ").");
}

// The level index at which each variable off the plotted axes is held: its
// base value where that is a level, else its middle level.
std::vector<size_t> PageBuilder::SliceLevels() const {
  std::vector<size_t> at;
  for (size_t v = 0; v < t_->variables.size(); ++v) {
    const std::vector<double>& levels = levels_[v];
    size_t k = levels.size() / 2;
    auto base = t_->base_values.find(t_->variables[v]);
    if (base != t_->base_values.end()) {
      const int i = LevelIndex(levels, base->second);
      if (i >= 0) k = static_cast<size_t>(i);
    }
    at.push_back(k);
  }
  return at;
}

std::optional<GridData> PageBuilder::SliceGrid(size_t a, size_t b, const std::string& metric,
                                               size_t max_levels, std::string* note) const {
  GridData g;
  g.a_name = t_->variables[a];
  g.b_name = t_->variables[b];
  g.metric = metric;
  g.a_label = Label(g.a_name);
  g.b_label = Label(g.b_name);
  g.metric_label = metric.empty() ? "" : Label(metric);
  const std::vector<size_t> ka = ThinLevels(levels_[a].size(), max_levels);
  const std::vector<size_t> kb = ThinLevels(levels_[b].size(), max_levels);
  for (size_t i : ka) g.a.push_back(levels_[a][i]);
  for (size_t j : kb) g.b.push_back(levels_[b][j]);
  std::vector<int> slot_a(levels_[a].size(), -1), slot_b(levels_[b].size(), -1);
  for (size_t i = 0; i < ka.size(); ++i) slot_a[ka[i]] = static_cast<int>(i);
  for (size_t j = 0; j < kb.size(); ++j) slot_b[kb[j]] = static_cast<int>(j);
  g.m.assign(g.a.size(), std::vector<std::optional<double>>(g.b.size()));
  g.outcome.assign(g.a.size(), std::vector<std::string>(g.b.size(), "missing"));
  const std::vector<size_t> at = SliceLevels();
  for (size_t r : rows_) {
    bool in_slice = true;
    for (size_t v = 0; v < t_->variables.size() && in_slice; ++v) {
      if (v != a && v != b) in_slice = level_of_[v][r] == static_cast<int>(at[v]);
    }
    const int la = level_of_[a][r], lb = level_of_[b][r];
    if (!in_slice || la < 0 || lb < 0 || slot_a[la] < 0 || slot_b[lb] < 0) continue;
    g.outcome[slot_a[la]][slot_b[lb]] = t_->Outcome(r);
    if (!metric.empty()) g.m[slot_a[la]][slot_b[lb]] = MetricOf(r, metric);
  }
  if (g.a.size() < levels_[a].size() || g.b.size() < levels_[b].size()) {
    *note = "The grid has " + std::to_string(levels_[a].size()) + " x " +
            std::to_string(levels_[b].size()) + " levels; " + std::to_string(g.a.size()) + " x " +
            std::to_string(g.b.size()) + " of them (every k-th, the last kept) are drawn.";
  }
  return g;
}

CarpetConstraints PageBuilder::CarpetMargins(size_t a, size_t b, const GridData& grid) const {
  CarpetConstraints out;
  for (const MetricConstraint& c : options_.constraints) {
    std::string note;
    const std::optional<GridData> values = SliceGrid(a, b, c.metric, options_.max_lines, &note);
    std::vector<std::vector<double>> margins(grid.a.size(),
                                             std::vector<double>(grid.b.size(), std::nan("")));
    for (size_t i = 0; i < grid.a.size(); ++i) {
      for (size_t j = 0; j < grid.b.size(); ++j) {
        if (values && values->m[i][j]) margins[i][j] = ConstraintMargin(c, *values->m[i][j]);
      }
    }
    out.texts.push_back(c.text);
    out.margins.push_back(std::move(margins));
  }
  return out;
}

// The slice the page holds the other variables at, in words.
std::string SliceText(const StudyTable& t, const std::vector<std::vector<double>>& levels,
                      const std::vector<size_t>& at, const std::vector<size_t>& free) {
  std::string text;
  for (size_t v = 0; v < t.variables.size(); ++v) {
    if (std::find(free.begin(), free.end(), v) != free.end()) continue;
    text += (text.empty() ? "" : ", ") + t.variables[v] + " = " + FormatValue(levels[v][at[v]]);
  }
  return text;
}

void PageBuilder::AddCarpets(const std::vector<std::pair<size_t, size_t>>& pairs,
                             bool with_heat_maps) {
  const std::vector<size_t> at = SliceLevels();
  for (const auto& [a, b] : pairs) {
    const std::string slice = SliceText(*t_, levels_, at, {a, b});
    html_ << "<h3>Carpet plots: " << Escape(Label(t_->variables[a])) << " and "
          << Escape(Label(t_->variables[b]));
    if (!slice.empty()) html_ << " (the others at " << Escape(slice) << ")";
    html_ << "</h3>\n";
    for (const std::string& metric : metrics_) {
      std::string carpet_note, heat_note;
      const auto carpet = SliceGrid(a, b, metric, options_.max_lines, &carpet_note);
      if (!carpet) continue;
      html_ << "<div class=\"row\">\n";
      const std::string id = pairs.size() == 1 && with_heat_maps
                                 ? prefix_ + "-carpet-" + IdOf(metric)
                                 : prefix_ + "-carpet-" + IdOf(t_->variables[a]) + "-" +
                                       IdOf(t_->variables[b]) + "-" + IdOf(metric);
      std::string caption = "Carpet plot of " + carpet->metric_label + ": blue lines hold " +
                            carpet->a_label + " constant, red lines hold " + carpet->b_label +
                            " constant; read a design at the crossing of its two lines, its " +
                            carpet->metric_label +
                            " on the vertical axis. The horizontal (cheater) axis has no "
                            "scale: x = i + 0.6 (n_a - 1)/(n_b - 1) j over the level indices i, j.";
      if (!options_.constraints.empty())
        caption += " Dashed: each constraint's limit; shaded green: every constraint met.";
      AddFigure(id, caption,
                CarpetSpec("Carpet plot: " + carpet->metric_label, *carpet,
                           CarpetMargins(a, b, *carpet)));
      if (with_heat_maps) {
        const auto heat = SliceGrid(a, b, metric, options_.max_cells, &heat_note);
        AddFigure(prefix_ + "-heatmap-" + IdOf(metric),
                  "Heat map of " + heat->metric_label + " over the grid.",
                  HeatMapSpec("Heat map: " + heat->metric_label, *heat));
      }
      html_ << "</div>\n";
      if (!carpet_note.empty()) Note("Carpet plot: " + carpet_note);
      if (!heat_note.empty()) Note("Heat map: " + heat_note);
    }
  }
}

std::vector<std::pair<size_t, size_t>> CarpetPairs(const StudyTable& t,
                                                   const ReportOptions& options) {
  std::vector<std::pair<size_t, size_t>> pairs;
  auto index = [&](const std::string& name) {
    return static_cast<size_t>(std::find(t.variables.begin(), t.variables.end(), name) -
                               t.variables.begin());
  };
  for (const auto& [x, y] : options.carpets) {
    const size_t a = index(x), b = index(y);
    if (a < t.variables.size() && b < t.variables.size() && a != b) pairs.push_back({a, b});
  }
  if (options.carpets.empty()) pairs.push_back({0, 1});
  return pairs;
}

void PageBuilder::AddGrid() { AddCarpets(CarpetPairs(*t_, options_), options_.carpets.empty()); }

void PageBuilder::AddWholeGrid(const GridEffects& effects) {
  const size_t nv = t_->variables.size();
  html_ << "<h3>Main effects</h3>\n<p>For each metric, at each level of each variable, the mean "
           "(line) and the min&ndash;max (bar) over every other variable; the count above is the "
           "converged cases behind the point (of all the cases at that level where some "
           "failed). Aggregated here over all "
        << effects.cases << " cases.</p>\n";
  for (const std::string& metric : metrics_) {
    std::vector<EffectPoint> points;
    for (const std::string& v : t_->variables) {
      const MainEffect* e = effects.FindMain(v, metric);
      if (e == nullptr) continue;
      for (const LevelEffect& l : e->levels) {
        EffectPoint p;
        p.variable = Label(v);
        p.level = l.level;
        p.converged = l.converged;
        p.cases = l.converged + l.failed + l.pending;
        if (l.mean) {
          p.mean = *l.mean;
          p.min = *l.min;
          p.max = *l.max;
        }
        points.push_back(p);
      }
    }
    AddFigure(prefix_ + "-main-effects-" + IdOf(metric),
              "Main effects on " + Label(metric) +
                  ": mean, min and max over the other variables at each level.",
              MainEffectsSpec("Main effects: " + Label(metric), Label(metric), points));
  }
  html_ << "<h3>Two-factor interactions</h3>\n<p>Each panel: the mean of the metric over the "
           "other variables in each cell of a pair, one line per level of the second variable. "
           "Parallel lines: no interaction; the share is the part of the cell means' variance "
           "an additive fit leaves.</p>\n";
  for (const std::string& metric : metrics_) {
    std::vector<InteractionPanel> panels;
    for (size_t a = 0; a < nv; ++a) {
      for (size_t b = a + 1; b < nv; ++b) {
        const Interaction* in = effects.FindInteraction(t_->variables[a], t_->variables[b], metric);
        if (in == nullptr) continue;
        InteractionPanel p;
        p.a_label = Label(in->first);
        p.b_label = Label(in->second);
        p.a = in->first_levels;
        p.b = in->second_levels;
        p.mean.assign(p.a.size(), std::vector<std::optional<double>>(p.b.size()));
        for (size_t i = 0; i < p.a.size(); ++i) {
          for (size_t j = 0; j < p.b.size(); ++j) p.mean[i][j] = in->cells[i][j].mean;
        }
        p.share = in->share;
        p.row = a;
        p.column = b;
        panels.push_back(std::move(p));
      }
    }
    AddFigure(prefix_ + "-interactions-" + IdOf(metric),
              "Two-factor interaction matrix of " + Label(metric) + ".",
              InteractionMatrixSpec("Interactions: " + Label(metric), Label(metric), panels));
  }
  AddCarpets(CarpetPairs(*t_, options_), false);
  html_ << "<h3>Pairs of variables</h3>\n";
  for (size_t a = 0; a < nv; ++a) {
    for (size_t b = a + 1; b < nv; ++b) AddPairFigures(a, b);
  }
}

// For the pair (a, b): the family of curves of the first metric and the
// failure map, each in small multiples over the next two variables (rows,
// columns), the rest at the slice.
void PageBuilder::AddPairFigures(size_t a, size_t b) {
  std::vector<size_t> facets;
  for (size_t v = 0; v < t_->variables.size() && facets.size() < 2; ++v) {
    if (v != a && v != b) facets.push_back(v);
  }
  const std::vector<size_t> at = SliceLevels();
  std::vector<size_t> free = {a, b};
  free.insert(free.end(), facets.begin(), facets.end());
  // The levels drawn of each free variable (thinned; the last kept).
  std::vector<std::vector<bool>> drawn(t_->variables.size());
  const auto limit = [&](size_t v) -> size_t {
    return v == a ? options_.max_cells : v == b ? options_.max_lines : options_.max_facets;
  };
  bool thinned = false;
  for (size_t v : free) {
    drawn[v].assign(levels_[v].size(), false);
    const std::vector<size_t> keep = ThinLevels(levels_[v].size(), limit(v));
    thinned = thinned || keep.size() < levels_[v].size();
    for (size_t k : keep) drawn[v][k] = true;
  }
  FacetLabels labels;
  labels.a = Label(t_->variables[a]);
  labels.b = Label(t_->variables[b]);
  if (facets.size() > 0) labels.c = Label(t_->variables[facets[0]]);
  if (facets.size() > 1) labels.d = Label(t_->variables[facets[1]]);
  const std::string metric = metrics_.empty() ? "" : metrics_.front();
  labels.metric = metric.empty() ? "" : Label(metric);
  std::vector<FacetPoint> points;
  for (size_t r : rows_) {
    bool in = true;
    for (size_t v = 0; v < t_->variables.size() && in; ++v) {
      const int l = level_of_[v][r];
      if (l < 0)
        in = false;
      else if (std::find(free.begin(), free.end(), v) != free.end())
        in = drawn[v][l];
      else
        in = l == static_cast<int>(at[v]);
    }
    if (!in) continue;
    FacetPoint p;
    p.a = t_->Variable(r, a);
    p.b = t_->Variable(r, b);
    p.c = facets.size() > 0 ? t_->Variable(r, facets[0]) : std::nan("");
    p.d = facets.size() > 1 ? t_->Variable(r, facets[1]) : std::nan("");
    if (!metric.empty()) p.m = MetricOf(r, metric);
    p.outcome = t_->Outcome(r);
    p.feasibility = Feasibility(r);
    points.push_back(p);
  }
  const std::string pair_id = IdOf(t_->variables[a]) + "-" + IdOf(t_->variables[b]);
  const std::string slice = SliceText(*t_, levels_, at, free);
  std::string over = labels.c.empty() ? "" : ", in small multiples over " + labels.c;
  if (!labels.d.empty()) over += " (rows) and " + labels.d + " (columns)";
  if (!slice.empty()) over += "; the others at " + slice;
  html_ << "<h4>" << Escape(labels.a) << " and " << Escape(labels.b) << "</h4>\n";
  if (!metric.empty()) {
    AddFigure(
        prefix_ + "-family-" + pair_id,
        "Family of curves: " + labels.metric + " against " + labels.a + ", one line per level of " +
            labels.b + over + "." +
            (options_.constraints.empty() ? "" : " Filled points meet every constraint."),
        FamilyOfCurvesSpec(labels.metric + ": " + labels.a + " x " + labels.b, labels, points));
  }
  AddFigure(prefix_ + "-failure-map-" + pair_id,
            "Failure map of " + labels.a + " x " + labels.b + over +
                ": converged in grey, failures coloured by code.",
            FacetFailureMapSpec("Failure map: " + labels.a + " (across) x " + labels.b + " (up)",
                                labels, points));
  if (thinned)
    Note("Large grid: every k-th level of the panel axes and facets is drawn (the last kept).");
}

void PageBuilder::AddParallelCoordinates() {
  if (rows_.empty() || t_->variables.empty()) return;
  std::vector<std::string> names = t_->variables;
  std::vector<bool> is_metric(names.size(), false);
  std::vector<std::string> axis_metrics = metrics_;
  for (const MetricConstraint& c : options_.constraints) axis_metrics.push_back(c.metric);
  for (const std::string& m : axis_metrics) {
    if (std::find(names.begin(), names.end(), m) == names.end()) {
      names.push_back(m);
      is_metric.push_back(true);
    }
  }
  const size_t nv = t_->variables.size();
  auto value = [&](size_t r, size_t k) { return k < nv ? t_->Variable(r, k) : Value(r, names[k]); };
  std::vector<ParallelAxis> axes;
  for (size_t k = 0; k < names.size(); ++k) {
    ParallelAxis axis{Label(names[k]), INFINITY, -INFINITY};
    for (size_t r : rows_) {
      const double v = value(r, k);
      if (!std::isfinite(v)) continue;
      axis.min = std::min(axis.min, v);
      axis.max = std::max(axis.max, v);
    }
    if (axis.min > axis.max) axis.min = axis.max = 0.0;
    axes.push_back(axis);
  }
  size_t stride = 1;
  const std::vector<size_t> keep = Thin(rows_.size(), options_.max_points, &stride);
  std::vector<ParallelLine> lines;
  for (size_t k : keep) {
    const size_t r = rows_[k];
    ParallelLine line{t_->case_index[r], {}, Group(r)};
    for (size_t j = 0; j < names.size(); ++j) line.values.push_back(value(r, j));
    lines.push_back(std::move(line));
  }
  html_ << "<h3>Design by shopping: parallel coordinates</h3>\n";
  AddFigure(prefix_ + "-parallel",
            "Every design through its variables and metrics (each axis from its min at the "
            "bottom to its max at the top; a failed case's metrics on the red band below). Drag "
            "a rectangle over one axis or several to keep the designs that pass inside it on "
            "every axis it covers; double-click to clear." +
                std::string(options_.constraints.empty()
                                ? ""
                                : " Green: every constraint met; blue-grey: converged, "
                                  "infeasible; failures by code."),
            ParallelCoordinatesSpec("Parallel coordinates", axes, lines));
  if (stride > 1)
    Note("Parallel coordinates: every " + Ordinal(stride) + " case is drawn (" +
         std::to_string(lines.size()) + " of " + std::to_string(rows_.size()) +
         "); the axes' ranges are over every case.");
}

void PageBuilder::AddPareto() {
  if (!options_.pareto || rows_.empty()) return;
  const ReportOptions::ParetoAxes& p = *options_.pareto;
  if (t_->ColumnOf(p.first) < 0 || t_->ColumnOf(p.second) < 0) return;
  // Every feasible design takes part, not only the drawn ones.
  std::vector<double> first, second;
  std::vector<size_t> candidates;
  long long failed = 0;
  for (size_t r : rows_) {
    if (!t_->Converged(r)) {
      ++failed;
      continue;
    }
    if (!Feasible(r)) continue;
    candidates.push_back(r);
    first.push_back(Value(r, p.first));
    second.push_back(Value(r, p.second));
  }
  const std::vector<size_t> front = ParetoFront(first, p.first_sense, second, p.second_sense);
  size_t stride = 1;
  const std::vector<size_t> keep = Thin(rows_.size(), options_.max_points, &stride);
  std::vector<ParetoPoint> points, best;
  for (size_t k : keep) {
    const size_t r = rows_[k];
    if (!t_->Converged(r)) continue;
    const double x = Value(r, p.first), y = Value(r, p.second);
    if (std::isfinite(x) && std::isfinite(y)) points.push_back({x, y, t_->case_index[r], Group(r)});
  }
  for (size_t k : front) best.push_back({first[k], second[k], t_->case_index[candidates[k]], ""});
  auto sense = [](Sense s) { return s == Sense::kMinimize ? "minimized" : "maximized"; };
  const std::string x_label = Label(p.first), y_label = Label(p.second);
  html_ << "<h3>Pareto front: " << Escape(x_label) << " and " << Escape(y_label) << "</h3>\n";
  AddFigure(prefix_ + "-pareto",
            "Every converged design in " + x_label + " (" + sense(p.first_sense) + ") and " +
                y_label + " (" + sense(p.second_sense) + "); red: the non-dominated " +
                (options_.constraints.empty() ? "designs." : "feasible designs."),
            ParetoSpec("Pareto front", x_label, y_label, points, best));
  if (failed > 0)
    Note(std::to_string(failed) +
         " failed or pending cases have no metrics: they are not on "
         "this plot and take no part in the front.");
  if (stride > 1)
    Note("Pareto plot: every " + Ordinal(stride) + " case is drawn; the front is over all " +
         std::to_string(candidates.size()) + " feasible designs.");
  constexpr size_t kListed = 100;
  html_ << "<table class=\"pareto\" id=\"" << prefix_ << "-pareto-table\"><tr><th>case</th>";
  for (const std::string& v : t_->variables) html_ << "<th>" << Escape(Label(v)) << "</th>";
  html_ << "<th>" << Escape(x_label) << "</th><th>" << Escape(y_label) << "</th></tr>\n";
  for (size_t k = 0; k < front.size() && k < kListed; ++k) {
    const size_t r = candidates[front[k]];
    html_ << "<tr><td>" << t_->case_index[r] << "</td>";
    for (size_t v = 0; v < t_->variables.size(); ++v)
      html_ << "<td>" << Cell(t_->Variable(r, v)) << "</td>";
    html_ << "<td>" << Cell(first[front[k]]) << "</td><td>" << Cell(second[front[k]])
          << "</td></tr>\n";
  }
  html_ << "</table>\n<p>" << front.size() << " non-dominated designs of " << candidates.size()
        << (options_.constraints.empty() ? " converged" : " feasible") << " designs"
        << (front.size() > kListed ? " (the first " + std::to_string(kListed) + " listed)" : "")
        << ".</p>\n";
}

void PageBuilder::AddOneAtATime(const StoredStudy& study) {
  std::string error;
  const std::optional<SensitivityTable> table =
      ComputeSensitivities(study, SensitivityOptions{}, &error);
  if (!table) {
    Note("No sensitivities: " + error);
    return;
  }
  html_ << "<h3>Elasticities (tornado charts)</h3>\n<div class=\"row\">\n";
  for (const std::string& metric : metrics_) {
    std::vector<Bar> bars;
    for (const std::string& v : study.variables) {
      const Sensitivity* s = table->Find(metric, v);
      if (s && s->elasticity) bars.push_back({Label(v), *s->elasticity});
    }
    if (bars.empty()) continue;
    AddFigure(prefix_ + "-tornado-" + IdOf(metric),
              "Elasticity of " + Label(metric) +
                  ", d ln m / d ln v at the base: the % change of the metric per 1 % change "
                  "of each variable, largest on top.",
              TornadoSpec("Tornado: " + Label(metric), "elasticity (-)", bars));
  }
  html_ << "</div>\n<h3>Derivatives</h3>\n<table><tr><th>metric</th><th>variable</th>"
           "<th>d metric / d variable</th><th>elasticity</th><th>second derivative</th>"
           "<th>flag</th></tr>\n";
  for (const Sensitivity& s : table->sensitivities) {
    if (std::find(metrics_.begin(), metrics_.end(), s.metric) == metrics_.end()) continue;
    html_ << "<tr><td>" << Escape(Label(s.metric)) << "</td><td>" << Escape(Label(s.variable))
          << "</td><td>" << Cell(s.derivative) << "</td><td>" << Cell(s.elasticity) << "</td><td>"
          << Cell(s.second_derivative) << "</td><td>" << DifferenceFlagName(s.flag)
          << "</td></tr>\n";
  }
  html_ << "</table>\n<h3>Exchange ratios</h3>\n<p>d(of)/d(per) holding the metric fixed: "
           "&minus;(dm/d per)/(dm/d of).</p>\n<table><tr><th>at fixed</th><th>of</th><th>per</th>"
           "<th>ratio</th><th>flag</th></tr>\n";
  for (const ExchangeRatio& r : table->exchange_ratios) {
    if (std::find(metrics_.begin(), metrics_.end(), r.metric) == metrics_.end()) continue;
    html_ << "<tr><td>" << Escape(Label(r.metric)) << "</td><td>" << Escape(Label(r.of_variable))
          << "</td><td>" << Escape(Label(r.per_variable)) << "</td><td>" << Cell(r.ratio)
          << "</td><td>" << Escape(r.flag) << "</td></tr>\n";
  }
  html_ << "</table>\n";
}

void PageBuilder::AddSampled(const std::string& name) {
  std::vector<size_t> used;
  for (size_t r : rows_) {
    if (t_->Converged(r)) used.push_back(r);
  }
  size_t stride = 1;
  const std::vector<size_t> keep = Thin(used.size(), options_.max_points, &stride);
  std::vector<std::vector<double>> rows;
  std::vector<std::string> groups;
  for (size_t k : keep) {
    std::vector<double> row;
    for (size_t v = 0; v < t_->variables.size(); ++v) row.push_back(t_->Variable(used[k], v));
    for (const std::string& m : metrics_) row.push_back(Value(used[k], m));
    rows.push_back(std::move(row));
    if (!options_.constraints.empty()) groups.push_back(Group(used[k]));
  }
  std::vector<std::string> labels;
  for (const std::string& v : t_->variables) labels.push_back(Label(v));
  for (const std::string& m : metrics_) labels.push_back(Label(m));
  html_ << "<h3>Scatter matrix</h3>\n";
  AddFigure(prefix_ + "-scatter",
            "Each converged sample: metrics (rows) against variables (columns)" +
                std::string(options_.constraints.empty() ? "." : "; green: every constraint met."),
            ScatterMatrixSpec(t_->variables, metrics_, labels, rows, groups));
  if (stride > 1)
    Note("Every " + Ordinal(stride) + " converged sample is plotted (" +
         std::to_string(rows.size()) + " of " + std::to_string(used.size()) + ").");
  // A Latin hypercube's or Sobol sequence's measures come from the table
  // read above. A saltelli study's indices need its A/B/A_B^i groups, which
  // only the stored roles give: it reads the study again with the shown
  // metrics only (ranks and regressions need every sample at once).
  if (t_->design_type != "saltelli") {
    AddSampledMeasures(SampledCorrelations());
    return;
  }
  std::string error;
  StudySelection selection;
  selection.metrics = metrics_;
  const std::optional<StoredStudy> study = LoadStudy(store_, name, &error, selection);
  std::optional<SampledSensitivityTable> table;
  if (study) table = ComputeSampledSensitivities(*study, SobolOptions{}, &error);
  if (!table) {
    Note("No sensitivity measures: " + error);
    return;
  }
  AddSampledMeasures(*table);
}

SampledSensitivityTable PageBuilder::SampledCorrelations() const {
  SampledSensitivityTable table;
  table.study = t_->name;
  table.design = t_->design_type;
  table.variables = t_->variables;
  table.metrics = metrics_;
  const auto d = static_cast<Eigen::Index>(t_->variables.size());
  for (const std::string& metric : metrics_) {
    // Every case with the metric (converged, finite), as ComputeSampledSensitivities counts them.
    std::vector<size_t> used;
    for (size_t r = 0; r < t_->size(); ++r) {
      if (std::isfinite(Value(r, metric))) used.push_back(r);
    }
    Eigen::MatrixXd x(static_cast<Eigen::Index>(used.size()), d);
    Eigen::VectorXd y(x.rows());
    for (Eigen::Index r = 0; r < x.rows(); ++r) {
      for (Eigen::Index i = 0; i < d; ++i) x(r, i) = t_->Variable(used[r], static_cast<size_t>(i));
      y[r] = Value(used[r], metric);
    }
    const CorrelationMeasures c = ComputeCorrelations(x, y);
    table.samples.push_back(static_cast<int>(used.size()));
    table.groups.push_back(0);
    for (Eigen::Index i = 0; i < d; ++i) {
      SampledSensitivity s;
      s.metric = metric;
      s.variable = t_->variables[static_cast<size_t>(i)];
      s.pearson = FiniteMeasure(c.pearson[i]);
      s.spearman = FiniteMeasure(c.spearman[i]);
      s.src = FiniteMeasure(c.src[i]);
      s.prcc = FiniteMeasure(c.prcc[i]);
      s.r2 = FiniteMeasure(c.r2);
      table.rows.push_back(std::move(s));
    }
  }
  return table;
}

void PageBuilder::AddSampledMeasures(const SampledSensitivityTable& table) {
  std::vector<MeasureValue> correlations, indices;
  html_ << "<h3>Sensitivity measures</h3>\n<table><tr><th>metric</th><th>variable</th><th>n</th>"
           "<th>Pearson</th><th>Spearman</th><th>SRC</th><th>PRCC</th><th>R&sup2;</th>";
  const bool saltelli = table.design == "saltelli";
  if (saltelli) html_ << "<th>S1 [95% CI]</th><th>ST [95% CI]</th>";
  html_ << "</tr>\n";
  const size_t d = table.variables.size();
  for (size_t k = 0; k < table.rows.size(); ++k) {
    const SampledSensitivity& s = table.rows[k];
    if (std::find(metrics_.begin(), metrics_.end(), s.metric) == metrics_.end()) continue;
    const std::string metric = Label(s.metric), variable = Label(s.variable);
    for (const auto& [name, value] : std::vector<std::pair<std::string, std::optional<double>>>{
             {"Pearson", s.pearson}, {"Spearman", s.spearman}, {"SRC", s.src}, {"PRCC", s.prcc}}) {
      if (value) correlations.push_back({metric, variable, name, *value, {}, {}});
    }
    html_ << "<tr><td>" << Escape(metric) << "</td><td>" << Escape(variable) << "</td><td>"
          << table.samples[k / d] << "</td><td>" << Cell(s.pearson) << "</td><td>"
          << Cell(s.spearman) << "</td><td>" << Cell(s.src) << "</td><td>" << Cell(s.prcc)
          << "</td><td>" << Cell(s.r2) << "</td>";
    if (saltelli) {
      for (const auto* e : {&s.first_order, &s.total}) {
        html_ << "<td>";
        if (*e) {
          html_ << Cell((*e)->value) << " [" << Cell((*e)->low) << ", " << Cell((*e)->high) << "]";
          indices.push_back({metric, variable,
                             e == &s.first_order ? "S1 (first order)" : "ST (total)", (*e)->value,
                             (*e)->low, (*e)->high});
        }
        html_ << "</td>";
      }
    }
    html_ << "</tr>\n";
  }
  html_ << "</table>\n<div class=\"row\">\n";
  AddFigure(prefix_ + "-correlations",
            "Correlation and regression measures of each metric against each variable "
            "(docs/sensitivity.md).",
            MeasuresSpec("Correlation measures", "coefficient (-)", correlations));
  if (!indices.empty()) {
    AddFigure(prefix_ + "-sobol-indices",
              "Sobol first-order and total indices with 95% bootstrap intervals.",
              MeasuresSpec("Sobol indices", "index (-)", indices));
  }
  html_ << "</div>\n";
}

bool PageBuilder::AddHistory(std::string* error) {
  std::optional<size_t> chosen;
  if (options_.case_index) {
    const auto it =
        std::lower_bound(t_->case_index.begin(), t_->case_index.end(), *options_.case_index);
    if (it == t_->case_index.end() || *it != *options_.case_index) {
      *error = "study '" + t_->name + "' has no case " + std::to_string(*options_.case_index) +
               " (its cases are 0.." + std::to_string(t_->size() - 1) + ")";
      return false;
    }
    chosen = static_cast<size_t>(it - t_->case_index.begin());
  } else {
    for (size_t r = 0; r < t_->size() && !chosen; ++r) {
      if (t_->base[r]) chosen = r;
    }
    for (size_t r = 0; r < t_->size() && !chosen; ++r) {
      if (t_->Converged(r)) chosen = r;
    }
  }
  if (!chosen) return true;
  const std::int64_t case_index = t_->case_index[*chosen];
  const std::optional<model::CaseInput> input = store_.StoredCaseInput(t_->name, case_index);
  if (!input) {
    *error = "study '" + t_->name + "' has no case " + std::to_string(case_index);
    return false;
  }
  const synthesis::EvaluationMode mode = t_->mode == "trajectory"
                                             ? synthesis::EvaluationMode::kTrajectory
                                             : synthesis::EvaluationMode::kSynthesis;
  const CaseHistory history = FlyCase(*input, mode, synthesis::CaseBudget{});
  html_ << "<h3>Case " << case_index << " re-flown";
  for (size_t v = 0; v < t_->variables.size(); ++v) {
    const double x = t_->Variable(*chosen, v);
    if (!std::isnan(x))
      html_ << ", " << Escape(t_->variables[v]) << " = " << Escape(FormatValue(x));
  }
  html_ << "</h3>\n";
  if (!history.failure_code.empty())
    Note("The re-flight ended with " + history.failure_code + ": " + history.message);
  const std::vector<std::string> labels = {"altitude (ft)", "relative velocity (ft/s)",
                                           "relative flight-path angle (deg)",
                                           "dynamic pressure (psf)", "weight (lb)"};
  std::vector<SeriesPoint> series, track;
  auto add = [&](const std::vector<HistoryPoint>& points, const std::string& phase) {
    for (const HistoryPoint& p : points) {
      series.push_back(
          {phase, p.t_s, {p.altitude_ft, p.velocity_fps, p.gamma_deg, p.q_psf, p.weight_lb}});
      track.push_back({phase, p.t_s, {p.latitude_deg, p.longitude_deg}});
    }
  };
  add(history.ascent, mode == synthesis::EvaluationMode::kSynthesis ? "ascent" : "flight");
  add(history.flyback, "booster return");
  if (series.empty()) return true;
  const std::string index = std::to_string(case_index);
  html_ << "<div class=\"row\">\n";
  AddFigure(prefix_ + "-history",
            "Time histories of case " + index + " (every printed point of its final pass)",
            TimeHistorySpec("Time histories, case " + index, labels, series));
  AddFigure(prefix_ + "-ground-track", "Ground track of case " + index,
            GroundTrackSpec("Ground track", track));
  html_ << "</div>\n";
  return true;
}

constexpr const char* kStyle = R"css(
body { font-family: sans-serif; margin: 1.5em 2em; color: #222; max-width: 1400px; }
h1 { font-size: 1.5em; } h2 { border-bottom: 2px solid #1f4e9c; padding-bottom: 0.2em; }
section.study { margin-bottom: 3em; }
.row { display: flex; flex-wrap: wrap; gap: 1.5em; align-items: flex-start; }
figure { margin: 0.5em 0; } figcaption { font-size: 0.85em; color: #555; max-width: 560px; }
table { border-collapse: collapse; margin: 0.5em 0; font-size: 0.9em; }
td, th { border: 1px solid #ccc; padding: 2px 8px; text-align: right; }
th { background: #f0f3f8; } td:first-child, td:nth-child(2) { text-align: left; }
p.note { font-size: 0.85em; color: #7a4b00; background: #fff8e6; padding: 0.3em 0.6em; }
pre { background: #f7f7f7; padding: 0.5em; font-size: 0.8em; overflow-x: auto; }
)css";

// Renders every figure; the page records its state in data-rendered (the
// browser test waits on it). #export also serializes each figure as SVG and
// PNG into <script id="sssp-export"> for `sssp report --figures`.
constexpr const char* kRenderScript = R"js(
(function () {
  const figures = JSON.parse(document.getElementById('sssp-figures').textContent);
  const exporting = window.location.hash === '#export';
  const out = {};
  // The rendered views by figure id, for a reader's console and the browser test.
  const views = window.ssspViews = {};
  const jobs = figures.map(function (f) {
    return vegaEmbed('#' + f.id, f.spec, {mode: 'vega-lite', renderer: 'svg', actions: false})
      .then(function (result) {
        views[f.id] = result.view;
        document.getElementById(f.id).setAttribute('data-rendered', 'yes');
        if (!exporting) return null;
        return Promise.all([result.view.toSVG(), result.view.toImageURL('png', 2)])
          .then(function (parts) { out[f.id] = {svg: parts[0], png: parts[1]}; });
      });
  });
  Promise.all(jobs).then(function () {
    if (exporting) {
      const s = document.createElement('script');
      s.type = 'application/json';
      s.id = 'sssp-export';
      s.textContent = JSON.stringify(out).split('</').join('<\\/');
      document.body.appendChild(s);
    }
    document.body.setAttribute('data-rendered', 'all');
  }).catch(function (e) {
    document.body.setAttribute('data-rendered', 'error');
    console.error('sssp report: ' + e);
  });
})();
)js";

Report PageBuilder::Finish(const std::string& title) {
  Json specs = Json::array();
  for (const Figure& f : figures_) specs.push_back({{"id", f.id}, {"spec", f.spec}});
  std::string page = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" +
                     Escape(title) + "</title>\n<style>" + kStyle + "</style>\n";
  for (std::string_view bundle :
       {vega_bundle::vega(), vega_bundle::vega_lite(), vega_bundle::vega_embed()}) {
    page += "<script>";
    page += bundle;
    page += "</script>\n";
  }
  page += "</head>\n<body>\n<h1>" + Escape(title) + "</h1>\n";
  page += "<p>Charts by Vega-Lite " + std::string("(vega ") +
          "5, vega-lite 5, vega-embed 6; "
          "third_party/vega), embedded in this file: it opens offline.</p>\n";
  page += html_.str();
  page += "<script type=\"application/json\" id=\"sssp-figures\">" + ScriptJson(specs) +
          "</script>\n<script>" + kRenderScript + "</script>\n</body></html>\n";
  return {std::move(page), std::move(figures_)};
}

}  // namespace

bool ReportOptions::IsValid(std::string* error) const {
  if (max_points < 10 || max_lines < 2 || max_cells < 2 || histogram_bins < 1 || max_facets < 1) {
    *error = "thinning limits must be at least: points 10, lines 2, cells 2, bins 1, facets 1";
    return false;
  }
  return true;
}

std::optional<ReportOptions::ParetoAxes> ParseParetoAxes(const std::string& text,
                                                         std::string* error) {
  const size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) {
    *error = "--pareto takes two metrics, FIRST,SECOND (e.g. glow_lb,orbiter_landing_lb), not '" +
             text + "'";
    return std::nullopt;
  }
  ReportOptions::ParetoAxes axes;
  auto parse = [&](std::string part, std::string* name, Sense* sense) {
    const size_t colon = part.find(':');
    *sense = Sense::kMinimize;
    if (colon != std::string::npos) {
      const std::string word = part.substr(colon + 1);
      if (word == "max") {
        *sense = Sense::kMaximize;
      } else if (word != "min") {
        *error = "--pareto: '" + word + "' is not min or max (in '" + text + "')";
        return false;
      }
      part.resize(colon);
    }
    if (part.empty()) {
      *error = "--pareto: an empty metric name in '" + text + "'";
      return false;
    }
    *name = part;
    return true;
  };
  if (!parse(text.substr(0, comma), &axes.first, &axes.first_sense) ||
      !parse(text.substr(comma + 1), &axes.second, &axes.second_sense))
    return std::nullopt;
  return axes;
}

std::optional<Report> BuildReport(ResultsStore& store, const std::string& title,
                                  const ReportOptions& options, std::string* error) {
  if (!options.IsValid(error)) return std::nullopt;
  std::vector<std::string> names = options.studies;
  if (names.empty()) {
    names = store.StudyNames();
    if (names.empty()) {
      *error = "the database holds no study";
      return std::nullopt;
    }
  }
  std::vector<StudyInfo> studies;
  for (const std::string& name : names) {
    const std::string resolved = ResolveStudyName(store, name, error);
    if (resolved.empty()) return std::nullopt;
    std::optional<StudyInfo> info = store.Info(resolved);
    if (!info) {
      *error = "no study named '" + resolved + "'";
      return std::nullopt;
    }
    studies.push_back(std::move(*info));
  }
  auto stores_metric = [](const StudyInfo& s, const std::string& m) {
    return std::any_of(s.metric_columns.begin(), s.metric_columns.end(),
                       [&](const auto& mc) { return mc.first == m; });
  };
  for (const std::string& m : options.metrics) {
    if (std::none_of(studies.begin(), studies.end(),
                     [&](const StudyInfo& s) { return stores_metric(s, m); })) {
      *error = "no study in the report stores the metric '" + m + "'";
      return std::nullopt;
    }
  }
  // A constraint or Pareto metric must be stored by every study shown: a
  // study without it could not say which of its designs are feasible.
  std::vector<std::string> required;
  for (const MetricConstraint& c : options.constraints) required.push_back(c.metric);
  if (options.pareto) {
    required.push_back(options.pareto->first);
    required.push_back(options.pareto->second);
  }
  for (const StudyInfo& s : studies) {
    for (const std::string& m : required) {
      if (!stores_metric(s, m)) {
        *error = "study '" + s.name + "' stores no metric '" + m +
                 "' (named by --constraint or --pareto)";
        return std::nullopt;
      }
    }
    for (const auto& [x, y] : options.carpets) {
      for (const std::string& v : {x, y}) {
        if (std::find(s.variables.begin(), s.variables.end(), v) == s.variables.end()) {
          std::string list;
          for (const std::string& name : s.variables) list += (list.empty() ? "" : ", ") + name;
          *error = "--carpet: study '" + s.name + "' has no variable '" + v +
                   "' (its variables: " + list + ")";
          return std::nullopt;
        }
      }
      if (x == y) {
        *error = "--carpet " + x + "," + y + ": the two variables must differ";
        return std::nullopt;
      }
    }
  }
  PageBuilder page(store, options);
  for (const StudyInfo& study : studies) {
    if (!page.AddStudy(study.name, error)) return std::nullopt;
  }
  return page.Finish(title);
}

std::optional<std::vector<ExportedFigure>> ParseExportedFigures(const std::string& dom,
                                                                std::string* error) {
  const std::string open = "<script type=\"application/json\" id=\"sssp-export\">";
  const size_t begin = dom.find(open);
  const size_t end = begin == std::string::npos ? begin : dom.find("</script>", begin);
  if (begin == std::string::npos || end == std::string::npos) {
    *error = "the page did not export its figures (a rendering error?)";
    return std::nullopt;
  }
  const Json exported =
      Json::parse(dom.substr(begin + open.size(), end - begin - open.size()), nullptr, false);
  if (!exported.is_object()) {
    *error = "the exported figures are not a JSON object";
    return std::nullopt;
  }
  std::vector<ExportedFigure> out;
  const std::string prefix = "data:image/png;base64,";
  for (const auto& [id, parts] : exported.items()) {
    if (!parts.is_object() || !parts.contains("svg") || !parts.contains("png")) continue;
    std::string png = parts["png"].get<std::string>();
    if (png.rfind(prefix, 0) == 0) png.erase(0, prefix.size());
    out.push_back({id, parts["svg"].get<std::string>(), png});
  }
  return out;
}

}  // namespace sssp::sweep
