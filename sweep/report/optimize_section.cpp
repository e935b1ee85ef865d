#include "sweep/report/optimize_section.h"

#include <cmath>
#include <map>

#include "engine/model/format.h"
#include "sweep/analysis/constraint.h"
#include "sweep/optimize/optimizer_store.h"
#include "sweep/report/html_text.h"

namespace sssp::sweep {
namespace {

std::string Escape(const std::string& text) { return HtmlEscape(text); }

std::string Number(const Json& v) {
  return v.is_number() ? Escape(model::FormatNumber(v.get<double>())) : std::string("–");
}

// The optimum's variables with the objective's derivatives there, and its
// constraints with their values, margins and shadow prices.
void WriteOptimum(const Json& r, const std::string& objective, bool minimize, std::ostream& html) {
  html << "<p>Optimum: <b>" << (minimize ? "minimum " : "maximum ") << "<code>" << Escape(objective)
       << "</code> = " << Number(r["objective_value"]) << "</b> at case "
       << r["case_index"].get<std::int64_t>() << " (start " << r["best_start"].get<int>()
       << ").</p>\n<table class=\"optimum\"><tr><th>variable</th><th>optimum</th>"
       << "<th>d " << Escape(objective) << " / d variable</th></tr>\n";
  for (const auto& [variable, value] : r["values"].items()) {
    const Json d = r.contains("derivatives") ? r["derivatives"].value(variable, Json()) : Json();
    html << "<tr><td>" << Escape(variable) << "</td><td>" << Number(value) << "</td><td>"
         << Number(d) << "</td></tr>\n";
  }
  html << "</table>\n";
  if (r["constraints"].empty()) return;
  html << "<table class=\"constraints\"><tr><th>constraint</th><th>value</th><th>margin</th>"
          "<th>active</th><th>shadow price (d "
       << Escape(objective) << "* / d limit)</th></tr>\n";
  for (const Json& c : r["constraints"]) {
    html << "<tr><td>" << Escape(c.value("constraint", "")) << "</td><td>" << Number(c["value"])
         << "</td><td>" << Number(c["margin"]) << "</td><td>"
         << (c.value("active", false) ? "active" : "inactive") << "</td><td>"
         << Number(c.value("shadow_price", Json())) << "</td></tr>\n";
  }
  html << "</table>\n";
}

void WriteStarts(const Json& r, std::ostream& html) {
  html << "<table "
          "class=\"starts\"><tr><th>start</th><th>end</th><th>points</th><th>best</th></tr>\n";
  for (const Json& s : r["starts"]) {
    html << "<tr><td>" << s["start"].get<int>() << "</td><td>" << Escape(s.value("reason", ""))
         << "</td><td>" << s["calls"].get<std::int64_t>() << "</td><td>"
         << Number(s.value("best_objective", Json())) << "</td></tr>\n";
  }
  html << "</table>\n";
}

// The figures' data: each start's best feasible objective against its
// iterations (history), and every evaluation against the first variable,
// grouped feasible, infeasible, failed by code, or the optimum (points).
struct OptimizerChartData {
  Json history = Json::array(), points = Json::array();
};

OptimizerChartData ChartData(const std::vector<StoredEvaluation>& evaluations, const Json& r,
                             const std::vector<MetricConstraint>& constraints, bool minimize,
                             bool has_variables) {
  OptimizerChartData out;
  const int starts = static_cast<int>(r["starts"].size());
  std::map<int, std::pair<bool, double>> best;  // start -> (any, best so far)
  for (const StoredEvaluation& e : evaluations) {
    bool feasible = e.status == CaseStatus::kConverged && std::isfinite(e.metrics[0]);
    for (size_t i = 0; i < constraints.size(); ++i)
      feasible = feasible && MeetsConstraint(constraints[i], e.metrics[i + 1]);
    const std::string group = e.status == CaseStatus::kFailed ? "failed: " + e.failure_code
                              : feasible                      ? std::string("feasible")
                                                              : std::string("infeasible");
    if (has_variables && std::isfinite(e.values[0]) && std::isfinite(e.metrics[0])) {
      out.points.push_back({{"x", e.values[0]},
                            {"y", e.metrics[0]},
                            {"design", e.case_index == r.value("case_index", std::int64_t{-1})
                                           ? std::string("optimum")
                                           : group}});
    }
    if (e.start < 0 || e.start >= starts || !feasible) continue;
    auto& [any, value] = best[e.start];
    const bool better = !any || (minimize ? e.metrics[0] < value : e.metrics[0] > value);
    if (better) value = e.metrics[0];
    any = true;
    out.history.push_back({{"start", "start " + std::to_string(e.start)},
                           {"iteration", e.iteration},
                           {"best", value}});
  }
  return out;
}

Json ConvergenceChart(const Json& history, const std::string& label) {
  return {
      {"$schema", "https://vega.github.io/schema/vega-lite/v5.json"},
      {"width", 480},
      {"height", 260},
      {"data", {{"values", history}}},
      {"mark", {{"type", "line"}, {"point", true}, {"interpolate", "step-after"}}},
      {"encoding",
       {{"x",
         {{"field", "iteration"}, {"type", "quantitative"}, {"title", "iteration of the start"}}},
        {"y",
         {{"field", "best"},
          {"type", "quantitative"},
          {"scale", {{"zero", false}}},
          {"title", "best feasible " + label}}},
        {"color", {{"field", "start"}, {"type", "nominal"}}}}}};
}

Json DesignsChart(const Json& points, const std::string& variable, const std::string& label) {
  return {{"$schema", "https://vega.github.io/schema/vega-lite/v5.json"},
          {"width", 480},
          {"height", 260},
          {"data", {{"values", points}}},
          {"mark", {{"type", "point"}, {"filled", true}}},
          {"encoding",
           {{"x",
             {{"field", "x"},
              {"type", "quantitative"},
              {"scale", {{"zero", false}}},
              {"title", AxisLabel(variable)}}},
            {"y",
             {{"field", "y"},
              {"type", "quantitative"},
              {"scale", {{"zero", false}}},
              {"title", label}}},
            {"color", {{"field", "design"}, {"type", "nominal"}}},
            {"size",
             {{"condition", {{"test", "datum.design === 'optimum'"}, {"value", 160}}},
              {"value", 30}}}}}};
}

}  // namespace

void AddOptimizeSection(ResultsStore& store, const std::string& name, const std::string& id_prefix,
                        std::ostream& html, std::vector<Figure>& figures) {
  const std::optional<StudyInfo> info = store.Info(name);
  if (!info) return;
  const std::optional<Json> stored = ReadOptimizeResult(store.connection(), info->study_id);
  if (!stored) return;
  const Json& r = *stored;
  const std::string objective = r.value("objective", "");
  const bool minimize = r.value("sense", "minimize") == "minimize";
  std::vector<MetricConstraint> constraints;
  std::vector<std::string> metrics = {objective};
  for (const Json& c : r["constraints"]) {
    if (auto parsed = ParseConstraint(c.value("constraint", ""), nullptr)) {
      constraints.push_back(*parsed);
      metrics.push_back(parsed->metric);
    }
  }

  html << "<h3>Optimizer (" << Escape(r.value("algorithm", "")) << ")</h3>\n";
  if (!r.value("found", false))
    html << "<p>No start found a feasible point.</p>\n";
  else
    WriteOptimum(r, objective, minimize, html);
  WriteStarts(r, html);

  std::string error;  // none: the study is stored (info)
  const OptimizerChartData data = ChartData(ReadOptimizerEvaluations(store, name, metrics, &error)
                                                .value_or(std::vector<StoredEvaluation>{}),
                                            r, constraints, minimize, !info->variables.empty());
  const std::string label = AxisLabel(objective);
  const std::string convergence =
      "Each start's convergence: its best feasible objective so far against its iterations";
  html << "<figure><div class=\"chart\" id=\"" << id_prefix << "-optimizer-convergence\"></div>"
       << "<figcaption>" << convergence << "</figcaption></figure>\n";
  figures.push_back(
      {id_prefix + "-optimizer-convergence", convergence, ConvergenceChart(data.history, label)});
  if (!info->variables.empty()) {
    const std::string caption =
        "The optimum among every evaluated design: " + label + " against " + info->variables[0];
    html << "<figure><div class=\"chart\" id=\"" << id_prefix
         << "-optimizer-designs\"></div><figcaption>" << Escape(caption)
         << "</figcaption></figure>\n";
    figures.push_back({id_prefix + "-optimizer-designs", caption,
                       DesignsChart(data.points, info->variables[0], label)});
  }
}

}  // namespace sssp::sweep
