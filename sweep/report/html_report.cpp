#include "sweep/report/html_report.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "engine/input/diagnostics.h"
#include "engine/input/json_case.h"
#include "sweep/analysis/sampled_sensitivity.h"
#include "sweep/analysis/sensitivity.h"
#include "sweep/report/case_history.h"
#include "sweep/store/sqlite.h"
#include "sweep/study/study.h"

namespace sssp::sweep {
namespace vega_bundle {
std::string_view vega();
std::string_view vega_lite();
std::string_view vega_embed();
}  // namespace vega_bundle

namespace {

const std::vector<std::string> kDefaultMetrics = {"glow_lb", "booster_gross_lb",
                                                  "orbiter_gross_lb", "staging_velocity_fps",
                                                  "staging_altitude_ft"};

std::string Escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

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

// What the report reads beyond StoredStudy: the definition, the per-case
// counters and the stored inputs of the case it re-flies.
struct CaseCounters {
  int iterations = 0;
  double rhs_evaluations = 0.0, wall_s = 0.0;
  bool finished = false;
};

struct StudyExtras {
  Json definition;
  std::string failure_messages_sample;
  std::map<std::int64_t, CaseCounters> counters;  ///< by case_index
};

std::optional<StudyExtras> LoadExtras(ResultsStore& store, const StoredStudy& study,
                                      std::string* error) {
  const std::optional<StudyInfo> info = store.Info(study.name);
  if (!info) {
    *error = "no study '" + study.name + "' in the database";
    return std::nullopt;
  }
  StudyExtras extras;
  extras.definition = Json::parse(info->definition, nullptr, false);
  Statement select(store.connection(),
                   "SELECT case_index, COALESCE(iterations, 0), COALESCE(rhs_evaluations, 0),"
                   " COALESCE(wall_s, 0), status FROM " + QuotedIdentifier(info->table));
  while (select.Step()) {
    CaseCounters c;
    c.iterations = static_cast<int>(select.Int(1));
    c.rhs_evaluations = select.Double(2);
    c.wall_s = select.Double(3);
    c.finished = select.Text(4) != "pending";
    extras.counters[select.Int(0)] = c;
  }
  return extras;
}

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
    const std::string name = v.contains("name") && v["name"].is_string()
                                 ? v["name"].get<std::string>()
                             : v.contains("alias") && v["alias"].is_string()
                                 ? v["alias"].get<std::string>()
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

std::string Outcome(const StoredCase& c) {
  if (c.converged()) return "converged";
  if (c.status == "failed") return c.failure_code.empty() ? "failed" : c.failure_code;
  return c.status;
}

std::optional<double> Metric(const StoredCase& c, const std::string& metric) {
  if (!c.converged()) return std::nullopt;
  auto it = c.metrics.find(metric);
  if (it == c.metrics.end() || !it->second || !std::isfinite(*it->second)) return std::nullopt;
  return it->second;
}

// The design as the docs name it: today's "sobol" is a Sobol sequence.
std::string DesignName(const StoredStudy& study) {
  if (study.design_type == "sobol") return "sobol (a Sobol sequence)";
  if (study.design_type == "saltelli") return "saltelli (Sobol indices)";
  return study.design_type.empty() ? "?" : study.design_type;
}

class PageBuilder {
 public:
  PageBuilder(ResultsStore& store, const ReportOptions& options)
      : store_(store), options_(options) {}

  bool AddStudy(const StoredStudy& study, std::string* error);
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

  void AddOverview(const StoredStudy& study, const StudyExtras& extras);
  void AddFailureMap(const StoredStudy& study);
  void AddConvergence(const StoredStudy& study, const StudyExtras& extras);
  bool AddPlots(const StoredStudy& whole, const StoredStudy& study, const StudyExtras& extras,
                std::string* error);
  void AddLinePlots(const StoredStudy& study);
  bool AddGrid(const StoredStudy& study);
  void AddOneAtATime(const StoredStudy& study);
  void AddSampled(const StoredStudy& study);
  bool AddHistory(const StoredStudy& study, std::string* error);
  std::optional<GridData> Grid(const StoredStudy& study, const std::string& metric,
                               size_t max_levels, std::string* note) const;

  ResultsStore& store_;
  const ReportOptions& options_;
  std::ostringstream html_;
  std::vector<Figure> figures_;
  std::string prefix_;
  std::vector<std::string> metrics_;
  std::map<std::string, std::string> units_;
};

bool PageBuilder::AddStudy(const StoredStudy& study, std::string* error) {
  const std::optional<StudyExtras> extras = LoadExtras(store_, study, error);
  if (!extras) return false;
  prefix_ = IdOf(study.name);
  units_ = VariableUnits(extras->definition);
  metrics_.clear();
  const std::vector<std::string>& wanted = options_.metrics.empty() ? kDefaultMetrics
                                                                     : options_.metrics;
  for (const std::string& m : wanted) {
    if (std::find(study.metrics.begin(), study.metrics.end(), m) != study.metrics.end())
      metrics_.push_back(m);
  }
  if (metrics_.empty()) {  // e.g. a trajectory-mode study: its first metrics
    for (size_t k = 0; k < study.metrics.size() && metrics_.size() < 4; ++k) {
      if (study.metrics[k].rfind("gis", 0) != 0 && study.metrics[k] != "sections_flown")
        metrics_.push_back(study.metrics[k]);
    }
  }
  html_ << "<section class=\"study\" id=\"study-" << prefix_ << "\">\n<h2>Study "
        << Escape(study.name) << "</h2>\n";
  AddOverview(study, *extras);
  // A case with no stored value of a variable (NULL: a row edited by hand or
  // written by another tool) has no place on that axis: it is counted above
  // and left out of the plots.
  const auto incomplete = [&](const StoredCase& c) {
    for (const std::string& v : study.variables) {
      if (c.variables.find(v) == c.variables.end()) return true;
    }
    return false;
  };
  const auto missing = std::count_if(study.cases.begin(), study.cases.end(), incomplete);
  std::optional<StoredStudy> complete;
  if (missing > 0) {
    complete = study;
    std::erase_if(complete->cases, incomplete);
    Note(std::to_string(missing) + (missing == 1 ? " case has" : " cases have") +
         " no stored value of a variable (NULL) and " + (missing == 1 ? "is" : "are") +
         " left out of the plots below.");
  }
  const StoredStudy& plotted = complete ? *complete : study;
  if (!AddPlots(study, plotted, *extras, error)) return false;
  html_ << "</section>\n";
  return true;
}

// The figures of a study: `study` whole where no axis is a variable,
// `plotted` (its cases with every variable stored) where one is.
bool PageBuilder::AddPlots(const StoredStudy& whole, const StoredStudy& study,
                           const StudyExtras& extras, std::string* error) {
  AddFailureMap(study);
  AddConvergence(whole, extras);
  const std::string& design = study.design_type;
  if (design == "one_at_a_time") {
    AddOneAtATime(study);
  } else if (IsSampledDesign(design)) {
    AddSampled(study);
  } else if (study.variables.size() == 2 && design == "grid") {
    if (!AddGrid(study)) AddLinePlots(study);
  } else {
    AddLinePlots(study);
  }
  return AddHistory(study, error);
}

void PageBuilder::AddOverview(const StoredStudy& study, const StudyExtras& extras) {
  std::map<std::string, long long> outcomes;
  for (const StoredCase& c : study.cases) ++outcomes[Outcome(c)];
  html_ << "<p>" << study.cases.size() << " cases, design <b>" << Escape(DesignName(study))
        << "</b>, mode " << Escape(study.mode) << ", status " << Escape(study.status)
        << ". Metrics shown:";
  for (const std::string& m : metrics_) html_ << " <code>" << Escape(m) << "</code>";
  html_ << ".</p>\n<table class=\"counts\"><tr><th>outcome</th><th>cases</th></tr>\n";
  for (const auto& [outcome, n] : outcomes)
    html_ << "<tr><td>" << Escape(outcome) << "</td><td>" << n << "</td></tr>\n";
  html_ << "</table>\n<details><summary>Definition</summary><pre>"
        << Escape(extras.definition.dump(2)) << "</pre></details>\n";
}

void PageBuilder::AddFailureMap(const StoredStudy& study) {
  if (study.variables.empty() || study.cases.empty()) return;
  std::string note;
  if (study.design_type == "grid" && study.variables.size() == 2) {
    if (auto grid = Grid(study, study.metrics.empty() ? "" : study.metrics.front(),
                         options_.max_cells, &note)) {
      AddFigure(prefix_ + "-failure-map",
                "Outcome of every grid cell: converged in grey, failures coloured by code.",
                GridFailureMapSpec("Failure map", *grid));
      if (!note.empty()) Note(note);
      return;
    }
  }
  size_t stride = 1;
  const std::vector<size_t> keep = Thin(study.cases.size(), options_.max_points, &stride);
  std::vector<PlotPoint> points;
  for (size_t k : keep) {
    const StoredCase& c = study.cases[k];
    PlotPoint p;
    for (size_t v = 0; v < std::min<size_t>(2, study.variables.size()); ++v) {
      auto it = c.variables.find(study.variables[v]);
      p.x.push_back(it == c.variables.end() ? 0.0 : it->second);
    }
    p.outcome = Outcome(c);
    p.case_index = c.case_index;
    points.push_back(std::move(p));
  }
  std::vector<std::string> labels;
  for (size_t v = 0; v < std::min<size_t>(2, study.variables.size()); ++v)
    labels.push_back(Label(study.variables[v]));
  AddFigure(prefix_ + "-failure-map",
            "Outcome of every case in its first variables: converged in grey, failures "
            "coloured by code.",
            PointFailureMapSpec("Failure map", labels, points));
  if (stride > 1)
    Note("The failure map shows every " + std::to_string(stride) + "th case (" +
         std::to_string(points.size()) + " of " + std::to_string(study.cases.size()) + ").");
}

void PageBuilder::AddConvergence(const StoredStudy& study, const StudyExtras& extras) {
  std::vector<double> passes, trajectories, rhs, wall;
  for (const StoredCase& c : study.cases) {
    auto it = extras.counters.find(c.case_index);
    if (it == extras.counters.end() || !it->second.finished) continue;
    passes.push_back(it->second.iterations);
    rhs.push_back(it->second.rhs_evaluations);
    wall.push_back(it->second.wall_s);
    auto t = c.metrics.find("trajectories_flown");
    if (t != c.metrics.end() && t->second) trajectories.push_back(*t->second);
  }
  if (passes.empty()) return;
  html_ << "<h3>Convergence</h3>\n<div class=\"row\">\n";
  const int bins = options_.histogram_bins;
  const bool synthesis = study.mode == "synthesis";
  AddFigure(prefix_ + "-hist-passes", synthesis ? "Synthesis passes per case" :
                                                  "Trajectories flown per case",
            HistogramSpec(synthesis ? "Synthesis passes" : "Trajectories flown",
                          synthesis ? "synthesis passes (-)" : "trajectories (-)",
                          MakeBins(passes, bins)));
  if (!trajectories.empty()) {
    AddFigure(prefix_ + "-hist-trajectories", "Trajectories flown per case (all passes)",
              HistogramSpec("Trajectories flown", "trajectories (-)", MakeBins(trajectories, bins)));
  }
  AddFigure(prefix_ + "-hist-rhs", "Equations-of-motion evaluations per case",
            HistogramSpec("RHS evaluations", "RHS evaluations (-)", MakeBins(rhs, bins)));
  AddFigure(prefix_ + "-hist-wall", "Wall time per case (the only non-deterministic counter)",
            HistogramSpec("Wall time", "wall time (s)", MakeBins(wall, bins)));
  html_ << "</div>\n";
  Note("Histograms over the " + std::to_string(passes.size()) +
       " finished cases, binned here (at most " + std::to_string(bins) + " bins).");
}

void PageBuilder::AddLinePlots(const StoredStudy& study) {
  if (study.variables.empty()) return;
  const std::string& x_name = study.variables.front();
  std::vector<const StoredCase*> order;
  for (const StoredCase& c : study.cases) order.push_back(&c);
  std::stable_sort(order.begin(), order.end(), [&](const StoredCase* a, const StoredCase* b) {
    return a->variables.at(x_name) < b->variables.at(x_name);
  });
  size_t stride = 1;
  const std::vector<size_t> keep = Thin(order.size(), options_.max_points, &stride);
  html_ << "<h3>Metrics against " << Escape(Label(x_name)) << "</h3>\n<div class=\"row\">\n";
  for (const std::string& metric : metrics_) {
    std::vector<PlotPoint> points;
    for (size_t k : keep) {
      const StoredCase& c = *order[k];
      points.push_back({{c.variables.at(x_name)}, Metric(c, metric), Outcome(c), c.case_index});
    }
    AddFigure(prefix_ + "-line-" + IdOf(metric),
              Label(metric) + " against " + Label(x_name) +
                  "; failed cases are crosses on the lower edge, coloured by failure code.",
              LinePlotSpec(Label(metric), Label(x_name), Label(metric), points));
  }
  html_ << "</div>\n";
  if (study.variables.size() > 1)
    Note("Plotted against the first variable only; the others vary along the curve.");
  if (stride > 1)
    Note("Every " + std::to_string(stride) + "th case is plotted (" + std::to_string(keep.size()) +
         " of " + std::to_string(order.size()) + ").");
}

std::optional<GridData> PageBuilder::Grid(const StoredStudy& study, const std::string& metric,
                                          size_t max_levels, std::string* note) const {
  GridData g;
  g.a_name = study.variables[0];
  g.b_name = study.variables[1];
  g.metric = metric;
  g.a_label = Label(g.a_name);
  g.b_label = Label(g.b_name);
  g.metric_label = metric.empty() ? "" : Label(metric);
  std::set<double> a_levels, b_levels;
  for (const StoredCase& c : study.cases) {
    a_levels.insert(c.variables.at(g.a_name));
    b_levels.insert(c.variables.at(g.b_name));
  }
  if (a_levels.size() < 2 || b_levels.size() < 2) return std::nullopt;
  const std::vector<double> all_a(a_levels.begin(), a_levels.end());
  const std::vector<double> all_b(b_levels.begin(), b_levels.end());
  const std::vector<size_t> ka = ThinLevels(all_a.size(), max_levels);
  const std::vector<size_t> kb = ThinLevels(all_b.size(), max_levels);
  for (size_t i : ka) g.a.push_back(all_a[i]);
  for (size_t j : kb) g.b.push_back(all_b[j]);
  std::map<std::pair<double, double>, const StoredCase*> at;
  for (const StoredCase& c : study.cases)
    at[{c.variables.at(g.a_name), c.variables.at(g.b_name)}] = &c;
  g.m.assign(g.a.size(), std::vector<std::optional<double>>(g.b.size()));
  g.outcome.assign(g.a.size(), std::vector<std::string>(g.b.size(), "missing"));
  for (size_t i = 0; i < g.a.size(); ++i) {
    for (size_t j = 0; j < g.b.size(); ++j) {
      auto it = at.find({g.a[i], g.b[j]});
      if (it == at.end()) continue;
      g.outcome[i][j] = Outcome(*it->second);
      if (!metric.empty()) g.m[i][j] = Metric(*it->second, metric);
    }
  }
  if (g.a.size() < all_a.size() || g.b.size() < all_b.size()) {
    *note = "The grid has " + std::to_string(all_a.size()) + " x " +
            std::to_string(all_b.size()) + " levels; " + std::to_string(g.a.size()) + " x " +
            std::to_string(g.b.size()) + " of them (every k-th, the last kept) are drawn.";
  }
  return g;
}

bool PageBuilder::AddGrid(const StoredStudy& study) {
  bool any = false;
  for (const std::string& metric : metrics_) {
    std::string carpet_note, heat_note;
    const auto carpet = Grid(study, metric, options_.max_lines, &carpet_note);
    const auto heat = Grid(study, metric, options_.max_cells, &heat_note);
    if (!carpet || !heat) return any;
    if (!any) html_ << "<h3>Carpet plots and heat maps</h3>\n";
    any = true;
    html_ << "<div class=\"row\">\n";
    AddFigure(prefix_ + "-carpet-" + IdOf(metric),
              "Carpet plot of " + carpet->metric_label + ": blue lines hold " + carpet->a_label +
                  " constant, red lines hold " + carpet->b_label +
                  " constant; read a design at the crossing of its two lines, its " +
                  carpet->metric_label + " on the vertical axis. The horizontal axis has no scale.",
              CarpetSpec("Carpet plot: " + carpet->metric_label, *carpet));
    AddFigure(prefix_ + "-heatmap-" + IdOf(metric),
              "Heat map of " + heat->metric_label + " over the grid.",
              HeatMapSpec("Heat map: " + heat->metric_label, *heat));
    html_ << "</div>\n";
    if (!carpet_note.empty()) Note("Carpet plot: " + carpet_note);
    if (!heat_note.empty()) Note("Heat map: " + heat_note);
  }
  return any;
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

void PageBuilder::AddSampled(const StoredStudy& study) {
  std::vector<const StoredCase*> used;
  for (const StoredCase& c : study.cases) {
    const bool sample = study.design_type != "saltelli" || c.role == "sample_a" ||
                        c.role == "sample_b";
    if (sample && c.converged()) used.push_back(&c);
  }
  size_t stride = 1;
  const std::vector<size_t> keep = Thin(used.size(), options_.max_points, &stride);
  std::vector<std::vector<double>> rows;
  for (size_t k : keep) {
    std::vector<double> row;
    for (const std::string& v : study.variables) row.push_back(used[k]->variables.at(v));
    for (const std::string& m : metrics_)
      row.push_back(Metric(*used[k], m).value_or(std::nan("")));
    rows.push_back(std::move(row));
  }
  std::vector<std::string> labels;
  for (const std::string& v : study.variables) labels.push_back(Label(v));
  for (const std::string& m : metrics_) labels.push_back(Label(m));
  html_ << "<h3>Scatter matrix</h3>\n";
  AddFigure(prefix_ + "-scatter", "Each converged sample: metrics (rows) against variables "
                                  "(columns).",
            ScatterMatrixSpec(study.variables, metrics_, labels, rows));
  if (stride > 1)
    Note("Every " + std::to_string(stride) + "th converged sample is plotted (" +
         std::to_string(rows.size()) + " of " + std::to_string(used.size()) + ").");

  std::string error;
  const std::optional<SampledSensitivityTable> table =
      ComputeSampledSensitivities(study, SobolOptions{}, &error);
  if (!table) {
    Note("No sensitivity measures: " + error);
    return;
  }
  std::vector<MeasureValue> correlations, indices;
  html_ << "<h3>Sensitivity measures</h3>\n<table><tr><th>metric</th><th>variable</th><th>n</th>"
           "<th>Pearson</th><th>Spearman</th><th>SRC</th><th>PRCC</th><th>R&sup2;</th>";
  const bool saltelli = table->design == "saltelli";
  if (saltelli) html_ << "<th>S1 [95% CI]</th><th>ST [95% CI]</th>";
  html_ << "</tr>\n";
  const size_t d = table->variables.size();
  for (size_t k = 0; k < table->rows.size(); ++k) {
    const SampledSensitivity& s = table->rows[k];
    if (std::find(metrics_.begin(), metrics_.end(), s.metric) == metrics_.end()) continue;
    const std::string metric = Label(s.metric), variable = Label(s.variable);
    for (const auto& [name, value] :
         std::vector<std::pair<std::string, std::optional<double>>>{
             {"Pearson", s.pearson}, {"Spearman", s.spearman}, {"SRC", s.src}, {"PRCC", s.prcc}}) {
      if (value) correlations.push_back({metric, variable, name, *value, {}, {}});
    }
    html_ << "<tr><td>" << Escape(metric) << "</td><td>" << Escape(variable) << "</td><td>"
          << table->samples[k / d] << "</td><td>" << Cell(s.pearson) << "</td><td>"
          << Cell(s.spearman) << "</td><td>" << Cell(s.src) << "</td><td>" << Cell(s.prcc)
          << "</td><td>" << Cell(s.r2) << "</td>";
    if (saltelli) {
      for (const auto* e : {&s.first_order, &s.total}) {
        html_ << "<td>";
        if (*e) {
          html_ << Cell((*e)->value) << " [" << Cell((*e)->low) << ", " << Cell((*e)->high) << "]";
          indices.push_back({metric, variable, e == &s.first_order ? "S1 (first order)" : "ST (total)",
                             (*e)->value, (*e)->low, (*e)->high});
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

bool PageBuilder::AddHistory(const StoredStudy& study, std::string* error) {
  const StoredCase* chosen = nullptr;
  if (options_.case_index) {
    for (const StoredCase& c : study.cases) {
      if (c.case_index == *options_.case_index) chosen = &c;
    }
    if (chosen == nullptr) {
      *error = "study '" + study.name + "' has no case " + std::to_string(*options_.case_index) +
               " (its cases are 0.." + std::to_string(study.cases.size() - 1) + ")";
      return false;
    }
  } else {
    for (const StoredCase& c : study.cases) {
      if (c.role == "base") chosen = &c;
    }
    for (const StoredCase& c : study.cases) {
      if (chosen == nullptr && c.converged()) chosen = &c;
    }
  }
  if (chosen == nullptr) return true;
  const std::optional<model::CaseInput> input =
      store_.StoredCaseInput(study.name, chosen->case_index);
  if (!input) {
    *error = "study '" + study.name + "' has no case " + std::to_string(chosen->case_index);
    return false;
  }
  const synthesis::EvaluationMode mode = study.mode == "trajectory"
                                             ? synthesis::EvaluationMode::kTrajectory
                                             : synthesis::EvaluationMode::kSynthesis;
  const CaseHistory history = FlyCase(*input, mode, synthesis::CaseBudget{});
  html_ << "<h3>Case " << chosen->case_index << " re-flown";
  for (const std::string& v : study.variables)
    html_ << ", " << Escape(v) << " = " << Escape(FormatValue(chosen->variables.at(v)));
  html_ << "</h3>\n";
  if (!history.failure_code.empty())
    Note("The re-flight ended with " + history.failure_code + ": " + history.message);
  const std::vector<std::string> labels = {"altitude (ft)", "relative velocity (ft/s)",
                                           "relative flight-path angle (deg)",
                                           "dynamic pressure (psf)", "weight (lb)"};
  std::vector<SeriesPoint> series, track;
  auto add = [&](const std::vector<HistoryPoint>& points, const std::string& phase) {
    for (const HistoryPoint& p : points) {
      series.push_back({phase, p.t_s, {p.altitude_ft, p.velocity_fps, p.gamma_deg, p.q_psf,
                                       p.weight_lb}});
      track.push_back({phase, p.t_s, {p.latitude_deg, p.longitude_deg}});
    }
  };
  add(history.ascent, mode == synthesis::EvaluationMode::kSynthesis ? "ascent" : "flight");
  add(history.flyback, "booster return");
  if (series.empty()) return true;
  html_ << "<div class=\"row\">\n";
  AddFigure(prefix_ + "-history", "Time histories of case " +
                                      std::to_string(chosen->case_index) +
                                      " (every printed point of its final pass)",
            TimeHistorySpec("Time histories, case " + std::to_string(chosen->case_index), labels,
                            series));
  AddFigure(prefix_ + "-ground-track", "Ground track of case " + std::to_string(chosen->case_index),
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
  const jobs = figures.map(function (f) {
    return vegaEmbed('#' + f.id, f.spec, {mode: 'vega-lite', renderer: 'svg', actions: false})
      .then(function (result) {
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
  page += "<p>Charts by Vega-Lite " + std::string("(vega ") + "5, vega-lite 5, vega-embed 6; "
          "third_party/vega), embedded in this file: it opens offline.</p>\n";
  page += html_.str();
  page += "<script type=\"application/json\" id=\"sssp-figures\">" + ScriptJson(specs) +
          "</script>\n<script>" + kRenderScript + "</script>\n</body></html>\n";
  return {std::move(page), std::move(figures_)};
}

}  // namespace

bool ReportOptions::IsValid(std::string* error) const {
  if (max_points < 10 || max_lines < 2 || max_cells < 2 || histogram_bins < 1) {
    *error = "thinning limits must be at least: points 10, lines 2, cells 2, bins 1";
    return false;
  }
  return true;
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
  std::vector<StoredStudy> studies;
  for (const std::string& name : names) {
    const std::string resolved = ResolveStudyName(store, name, error);
    if (resolved.empty()) return std::nullopt;
    std::optional<StoredStudy> study = LoadStudy(store, resolved, error);
    if (!study) return std::nullopt;
    studies.push_back(std::move(*study));
  }
  for (const std::string& m : options.metrics) {
    const bool stored = std::any_of(studies.begin(), studies.end(), [&](const StoredStudy& s) {
      return std::find(s.metrics.begin(), s.metrics.end(), m) != s.metrics.end();
    });
    if (!stored) {
      *error = "no study in the report stores the metric '" + m + "'";
      return std::nullopt;
    }
  }
  PageBuilder page(store, options);
  for (const StoredStudy& study : studies) {
    if (!page.AddStudy(study, error)) return std::nullopt;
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
  const Json exported = Json::parse(dom.substr(begin + open.size(), end - begin - open.size()),
                                    nullptr, false);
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
