#include "sweep/report/study_table.h"

#include <algorithm>
#include <limits>

#include "sweep/store/results_store.h"
#include "sweep/store/sqlite.h"
#include "sweep/store/study_reader.h"

namespace sssp::sweep {

int StudyTable::ColumnOf(const std::string& metric) const {
  const auto it = std::find(columns.begin(), columns.end(), metric);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

std::optional<StudyTable> ReadStudyTable(ResultsStore& store, const std::string& name,
                                         const std::vector<std::string>& columns,
                                         std::string* error,
                                         const std::function<void(const StudyHeader&)>& start,
                                         const std::function<void(const StoredCase&)>& also) {
  const std::optional<StudyInfo> info = store.Info(name);
  if (!info) {
    *error = "no study named '" + name + "'";
    return std::nullopt;
  }
  std::optional<StudyHeader> header = StudyReader::ReadHeader(store, name, error);
  if (!header) return std::nullopt;
  StudyTable table;
  table.name = header->name;
  table.mode = header->mode;
  table.status = header->status;
  table.design_type = header->design_type;
  table.definition = info->definition;
  table.variables = header->variables;
  table.metrics = header->metrics;
  table.levels = header->levels;
  table.base_values = header->base_values;
  for (const std::string& c : columns) {
    if (header->HasMetric(c) && table.ColumnOf(c) < 0) table.columns.push_back(c);
  }
  StudySelection selection;
  selection.variables = table.variables;
  // An empty list reads every metric; a study read for its variables only
  // still names one column so that the cursor stays narrow.
  selection.metrics = table.columns;
  if (selection.metrics.empty() && !table.metrics.empty())
    selection.metrics.push_back(table.metrics.front());
  std::optional<StudyReader> reader = StudyReader::Open(store, name, selection, error);
  if (!reader) return std::nullopt;
  // The read columns in the table's order (the reader gives its own order).
  const StudyHeader& read = reader->header();
  if (start) start(read);
  std::vector<int> metric_at(table.columns.size(), -1), variable_at(table.variables.size(), -1);
  for (size_t c = 0; c < table.columns.size(); ++c) {
    const auto it = std::find(read.read_metrics.begin(), read.read_metrics.end(), table.columns[c]);
    if (it != read.read_metrics.end())
      metric_at[c] = static_cast<int>(it - read.read_metrics.begin());
  }
  for (size_t v = 0; v < table.variables.size(); ++v) {
    const auto it =
        std::find(read.read_variables.begin(), read.read_variables.end(), table.variables[v]);
    if (it != read.read_variables.end())
      variable_at[v] = static_cast<int>(it - read.read_variables.begin());
  }
  {
    Statement count(store.connection(), "SELECT COUNT(*) FROM " + QuotedIdentifier(info->table));
    const std::int64_t n = count.Step() ? count.Int(0) : 0;
    table.values.reserve(static_cast<size_t>(n) * table.width());
    for (auto* v : {&table.outcome, &table.base}) v->reserve(static_cast<size_t>(n));
    table.case_index.reserve(static_cast<size_t>(n));
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::map<std::string, std::uint8_t> outcome_of = {{"converged", 0}};
  auto outcome_index = [&](const std::string& word) -> std::uint8_t {
    auto it = outcome_of.find(word);
    if (it != outcome_of.end()) return it->second;
    // More than 255 distinct failure codes share the last colour and name.
    if (table.outcome_names.size() >= 255) return 254;
    const auto index = static_cast<std::uint8_t>(table.outcome_names.size());
    table.outcome_names.push_back(word);
    outcome_of[word] = index;
    return index;
  };
  StoredCase c;
  while (reader->Next(c)) {
    if (also) also(c);
    table.case_index.push_back(c.case_index);
    table.base.push_back(c.role == CaseRole::kBase ? 1 : 0);
    if (c.converged())
      table.outcome.push_back(0);
    else if (c.failed())
      table.outcome.push_back(outcome_index(c.failure_code.empty() ? "failed" : c.failure_code));
    else
      table.outcome.push_back(outcome_index("pending"));
    for (size_t v = 0; v < table.variables.size(); ++v) {
      const std::optional<double> x =
          variable_at[v] < 0 ? std::nullopt : c.variable_values[variable_at[v]];
      table.values.push_back(x ? *x : nan);
    }
    for (size_t m = 0; m < table.columns.size(); ++m) {
      const std::optional<double> y =
          metric_at[m] < 0 ? std::nullopt : c.metric_values[metric_at[m]];
      table.values.push_back(c.converged() && y && std::isfinite(*y) ? *y : nan);
    }
  }
  // The per-case counters, a second cursor in the same order.
  table.iterations.assign(table.size(), 0);
  table.rhs_evaluations.assign(table.size(), 0.0f);
  table.wall_s.assign(table.size(), 0.0f);
  Statement counters(store.connection(),
                     "SELECT case_index, COALESCE(iterations, 0), COALESCE(rhs_evaluations, 0),"
                     " COALESCE(wall_s, 0) FROM " +
                         QuotedIdentifier(info->table) + " ORDER BY case_index");
  size_t row = 0;
  while (counters.Step() && row < table.size()) {
    const std::int64_t index = counters.Int(0);
    while (row < table.size() && table.case_index[row] < index) ++row;
    if (row == table.size() || table.case_index[row] != index) continue;
    table.iterations[row] = static_cast<std::int32_t>(counters.Int(1));
    table.rhs_evaluations[row] = static_cast<float>(counters.Double(2));
    table.wall_s[row] = static_cast<float>(counters.Double(3));
  }
  return table;
}

}  // namespace sssp::sweep
