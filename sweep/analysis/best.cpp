#include "sweep/analysis/best.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "engine/report/csv_writer.h"
#include "sweep/analysis/printed_table.h"
#include "sweep/analysis/sensitivity.h"

namespace sssp::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Where each needed metric sits in the reader's metric columns; nullopt
// with *error for one the reader does not read.
std::optional<std::vector<size_t>> MetricColumns(const StudyHeader& header,
                                                 const std::vector<std::string>& metrics,
                                                 std::string* error) {
  std::vector<size_t> columns;
  for (const std::string& m : metrics) {
    const auto at = std::find(header.read_metrics.begin(), header.read_metrics.end(), m);
    if (at == header.read_metrics.end()) {
      *error = "study '" + header.name + "' has no metric '" + m + "'";
      return std::nullopt;
    }
    columns.push_back(static_cast<size_t>(at - header.read_metrics.begin()));
  }
  return columns;
}

double ValueAt(const std::vector<std::optional<double>>& values, size_t k) {
  return k < values.size() && values[k] ? *values[k] : kNaN;
}

// Reads every case, counts it, and hands each feasible one (with its
// objectives and margins) to `take`.
template <typename Take>
std::optional<DesignTable> ReadFeasible(StudyReader& reader,
                                        const std::vector<std::string>& objectives,
                                        const std::vector<Sense>& senses,
                                        const std::vector<MetricConstraint>& constraints,
                                        std::string* error, Take take) {
  const StudyHeader& header = reader.header();
  const std::optional<std::vector<size_t>> objective_columns =
      MetricColumns(header, objectives, error);
  if (!objective_columns) return std::nullopt;
  std::vector<std::string> constrained;
  for (const MetricConstraint& c : constraints) constrained.push_back(c.metric);
  const std::optional<std::vector<size_t>> constraint_columns =
      MetricColumns(header, constrained, error);
  if (!constraint_columns) return std::nullopt;
  DesignTable table;
  table.study = header.name;
  table.variables = header.read_variables;
  table.objectives = objectives;
  table.senses = senses;
  table.constraints = constraints;
  StoredCase c;
  RankedDesign design;
  while (reader.Next(c)) {
    FeasibilityCounts& n = table.counts;
    ++n.cases;
    if (c.failed()) ++n.failed;
    if (c.status == CaseStatus::kPending) ++n.pending;
    if (!c.converged()) continue;
    ++n.converged;
    design.objectives.clear();
    design.margins.clear();
    bool feasible = true;
    for (size_t k : *objective_columns) {
      design.objectives.push_back(ValueAt(c.metric_values, k));
      feasible = feasible && std::isfinite(design.objectives.back());
    }
    for (size_t k = 0; k < constraints.size(); ++k) {
      const double value = ValueAt(c.metric_values, (*constraint_columns)[k]);
      design.margins.push_back(ConstraintMargin(constraints[k], value));
      feasible = feasible && MeetsConstraint(constraints[k], value);
    }
    if (!feasible) continue;
    ++n.feasible;
    design.case_index = c.case_index;
    design.identity = c.identity;
    design.status = c.status;
    design.variables.clear();
    for (const std::optional<double>& v : c.variable_values)
      design.variables.push_back(v ? *v : kNaN);
    take(design);
  }
  return table;
}

const char* SenseText(Sense sense) { return sense == Sense::kMinimize ? "min" : "max"; }

}  // namespace

std::vector<std::string> DesignMetrics(const std::vector<std::string>& objectives,
                                       const std::vector<MetricConstraint>& constraints) {
  std::vector<std::string> metrics;
  auto add = [&](const std::string& m) {
    if (std::find(metrics.begin(), metrics.end(), m) == metrics.end()) metrics.push_back(m);
  };
  for (const std::string& m : objectives) add(m);
  for (const MetricConstraint& c : constraints) add(c.metric);
  return metrics;
}

std::optional<DesignTable> FindBest(StudyReader& reader, const std::string& metric, Sense sense,
                                    const std::vector<MetricConstraint>& constraints, int count,
                                    std::string* error) {
  // A bounded heap of the best `count` so far: memory follows k, not the study.
  // "Better" is the smaller cost, ties by the smaller case_index, as SQL's
  // ORDER BY metric, case_index orders them.
  const auto better = [sense](const RankedDesign& a, const RankedDesign& b) {
    const double ca = sense == Sense::kMinimize ? a.objectives[0] : -a.objectives[0];
    const double cb = sense == Sense::kMinimize ? b.objectives[0] : -b.objectives[0];
    if (ca != cb) return ca < cb;
    return a.case_index < b.case_index;
  };
  std::vector<RankedDesign> heap;  // a max-heap under `better`: the worst kept on top
  const size_t k = count > 0 ? static_cast<size_t>(count) : 0;
  std::optional<DesignTable> table =
      ReadFeasible(reader, {metric}, {sense}, constraints, error, [&](const RankedDesign& d) {
        if (k == 0) return;
        if (heap.size() < k) {
          heap.push_back(d);
          std::push_heap(heap.begin(), heap.end(), better);
        } else if (better(d, heap.front())) {
          std::pop_heap(heap.begin(), heap.end(), better);
          heap.back() = d;
          std::push_heap(heap.begin(), heap.end(), better);
        }
      });
  if (!table) return std::nullopt;
  std::sort_heap(heap.begin(), heap.end(), better);
  table->rows = std::move(heap);
  return table;
}

std::optional<DesignTable> FindParetoFront(StudyReader& reader, const std::string& first,
                                           Sense first_sense, const std::string& second,
                                           Sense second_sense,
                                           const std::vector<MetricConstraint>& constraints,
                                           std::string* error) {
  if (first == second) {
    *error = "the Pareto front needs two different metrics (both are '" + first + "')";
    return std::nullopt;
  }
  std::vector<RankedDesign> feasible;
  std::vector<double> a, b;
  std::optional<DesignTable> table =
      ReadFeasible(reader, {first, second}, {first_sense, second_sense}, constraints, error,
                   [&](const RankedDesign& d) {
                     feasible.push_back(d);
                     a.push_back(d.objectives[0]);
                     b.push_back(d.objectives[1]);
                   });
  if (!table) return std::nullopt;
  for (size_t i : ParetoFront(a, first_sense, b, second_sense))
    table->rows.push_back(std::move(feasible[i]));
  return table;
}

std::string FormatDesignTable(const DesignTable& table) {
  std::ostringstream out;
  const FeasibilityCounts& n = table.counts;
  out << "study " << table.study << ": ";
  if (table.objectives.size() == 1) {
    out << table.rows.size() << " best by " << table.objectives[0] << " ("
        << SenseText(table.senses[0]) << ")";
  } else {
    out << "Pareto front of " << table.objectives[0] << " (" << SenseText(table.senses[0])
        << ") and " << table.objectives[1] << " (" << SenseText(table.senses[1])
        << "): " << table.rows.size() << " non-dominated designs";
  }
  out << "\n";
  if (!table.constraints.empty()) {
    out << "constraints:";
    for (const MetricConstraint& c : table.constraints) out << " " << c.text;
    out << "\n";
  }
  out << n.cases << " cases: " << n.converged << " converged, " << n.failed << " failed, "
      << n.pending << " pending; " << n.feasible
      << " feasible (converged, every constraint met)\n\n";
  std::vector<std::string> header = {"case"};
  for (const std::string& v : table.variables) header.push_back(v);
  header.push_back("status");
  for (const std::string& m : table.objectives) header.push_back(m);
  for (const MetricConstraint& c : table.constraints) header.push_back("margin " + c.text);
  PrintedTable text(header);
  for (const RankedDesign& d : table.rows) {
    std::vector<std::string> row = {std::to_string(d.case_index)};
    for (double v : d.variables) row.push_back(FormatValue(FiniteMeasure(v)));
    row.emplace_back(StatusText(d.status));
    for (double v : d.objectives) row.push_back(FormatValue(FiniteMeasure(v)));
    for (double v : d.margins) row.push_back(FormatValue(FiniteMeasure(v)));
    text.Add(row);
  }
  out << text.Format();
  return out.str();
}

std::string FormatDesignCsv(const DesignTable& table) {
  std::ostringstream out;
  report::CsvWriter csv(out);
  csv.Text("case_index");
  for (const std::string& v : table.variables) csv.Text(v);
  csv.Text("status");
  for (const std::string& m : table.objectives) csv.Text(m);
  for (const MetricConstraint& c : table.constraints) csv.Text("margin " + c.text);
  csv.EndRecord();
  auto number = [&](double v) {
    if (std::isfinite(v))
      csv.Number(v);
    else
      csv.Empty();
  };
  for (const RankedDesign& d : table.rows) {
    csv.Number(static_cast<double>(d.case_index));
    for (double v : d.variables) number(v);
    csv.Text(std::string(StatusText(d.status)));
    for (double v : d.objectives) number(v);
    for (double v : d.margins) number(v);
    csv.EndRecord();
  }
  return out.str();
}

std::string FormatDesignJson(const DesignTable& table) {
  using json = nlohmann::ordered_json;
  const FeasibilityCounts& n = table.counts;
  auto number = [](double v) { return JsonMeasure(FiniteMeasure(v)); };
  json objectives = json::array();
  for (size_t k = 0; k < table.objectives.size(); ++k)
    objectives.push_back({{"metric", table.objectives[k]}, {"sense", SenseText(table.senses[k])}});
  json constraints = json::array();
  for (const MetricConstraint& c : table.constraints) constraints.push_back(c.text);
  json doc = {{"study", table.study},
              {"objectives", objectives},
              {"constraints", constraints},
              {"counts",
               {{"cases", n.cases},
                {"converged", n.converged},
                {"failed", n.failed},
                {"pending", n.pending},
                {"feasible", n.feasible}}},
              {"designs", json::array()}};
  for (const RankedDesign& d : table.rows) {
    json variables = json::object(), metrics = json::object(), margins = json::object();
    for (size_t k = 0; k < table.variables.size(); ++k)
      variables[table.variables[k]] = number(d.variables[k]);
    for (size_t k = 0; k < table.objectives.size(); ++k)
      metrics[table.objectives[k]] = number(d.objectives[k]);
    for (size_t k = 0; k < table.constraints.size(); ++k)
      margins[table.constraints[k].text] = number(d.margins[k]);
    doc["designs"].push_back({{"case_index", d.case_index},
                              {"identity", d.identity},
                              {"status", StatusText(d.status)},
                              {"variables", variables},
                              {"metrics", metrics},
                              {"margins", margins}});
  }
  return doc.dump(2) + "\n";
}

}  // namespace sssp::sweep
