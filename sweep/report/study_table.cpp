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

namespace {

// The table's description of the study, and the metrics of `columns` it stores.
StudyTable EmptyTable(const StudyInfo& info, const StudyHeader& header,
                      const std::vector<std::string>& columns) {
  StudyTable table;
  table.name = header.name;
  table.mode = header.mode;
  table.status = header.status;
  table.design_type = header.design_type;
  table.definition = info.definition;
  table.variables = header.variables;
  table.metrics = header.metrics;
  table.levels = header.levels;
  table.base_values = header.base_values;
  for (const std::string& c : columns) {
    if (header.HasMetric(c) && table.ColumnOf(c) < 0) table.columns.push_back(c);
  }
  return table;
}

// The position of each of `wanted` in `read`, -1 where it is not read.
std::vector<int> PositionsIn(const std::vector<std::string>& wanted,
                             const std::vector<std::string>& read) {
  std::vector<int> at(wanted.size(), -1);
  for (size_t k = 0; k < wanted.size(); ++k) {
    const auto it = std::find(read.begin(), read.end(), wanted[k]);
    if (it != read.end()) at[k] = static_cast<int>(it - read.begin());
  }
  return at;
}

// Room for every case of the study's table, counted first.
void ReserveRows(ResultsStore& store, const StudyInfo& info, StudyTable& table) {
  Statement count(store.connection(), "SELECT COUNT(*) FROM " + QuotedIdentifier(info.table));
  const std::int64_t n = count.Step() ? count.Int(0) : 0;
  table.values.reserve(static_cast<size_t>(n) * table.width());
  for (auto* v : {&table.outcome, &table.base}) v->reserve(static_cast<size_t>(n));
  table.case_index.reserve(static_cast<size_t>(n));
}

// Appends each case the reader gives to the table, in the table's column order.
class CaseAppender {
 public:
  CaseAppender(StudyTable& table, const StudyHeader& read)
      : table_(table),
        metric_at_(PositionsIn(table.columns, read.read_metrics)),
        variable_at_(PositionsIn(table.variables, read.read_variables)) {}

  void Append(const StoredCase& c) {
    table_.case_index.push_back(c.case_index);
    table_.base.push_back(c.role == CaseRole::kBase ? 1 : 0);
    if (c.converged())
      table_.outcome.push_back(0);
    else if (c.failed())
      table_.outcome.push_back(OutcomeIndex(c.failure_code.empty() ? "failed" : c.failure_code));
    else
      table_.outcome.push_back(OutcomeIndex("pending"));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (size_t v = 0; v < table_.variables.size(); ++v) {
      const std::optional<double> x =
          variable_at_[v] < 0 ? std::nullopt : c.variable_values[variable_at_[v]];
      table_.values.push_back(x ? *x : nan);
    }
    for (size_t m = 0; m < table_.columns.size(); ++m) {
      const std::optional<double> y =
          metric_at_[m] < 0 ? std::nullopt : c.metric_values[metric_at_[m]];
      table_.values.push_back(c.converged() && y && std::isfinite(*y) ? *y : nan);
    }
  }

 private:
  std::uint8_t OutcomeIndex(const std::string& word) {
    auto it = outcome_of_.find(word);
    if (it != outcome_of_.end()) return it->second;
    // More than 255 distinct failure codes share the last colour and name.
    if (table_.outcome_names.size() >= 255) return 254;
    const auto index = static_cast<std::uint8_t>(table_.outcome_names.size());
    table_.outcome_names.push_back(word);
    outcome_of_[word] = index;
    return index;
  }

  StudyTable& table_;
  const std::vector<int> metric_at_, variable_at_;
  std::map<std::string, std::uint8_t> outcome_of_ = {{"converged", 0}};
};

// The per-case counters, a second cursor in the same order.
void ReadCounters(ResultsStore& store, const StudyInfo& info, StudyTable& table) {
  table.iterations.assign(table.size(), 0);
  table.rhs_evaluations.assign(table.size(), 0.0f);
  table.wall_s.assign(table.size(), 0.0f);
  Statement counters(store.connection(),
                     "SELECT case_index, COALESCE(iterations, 0), COALESCE(rhs_evaluations, 0),"
                     " COALESCE(wall_s, 0) FROM " +
                         QuotedIdentifier(info.table) + " ORDER BY case_index");
  size_t row = 0;
  while (counters.Step() && row < table.size()) {
    const std::int64_t index = counters.Int(0);
    while (row < table.size() && table.case_index[row] < index) ++row;
    if (row == table.size() || table.case_index[row] != index) continue;
    table.iterations[row] = static_cast<std::int32_t>(counters.Int(1));
    table.rhs_evaluations[row] = static_cast<float>(counters.Double(2));
    table.wall_s[row] = static_cast<float>(counters.Double(3));
  }
}

}  // namespace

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
  StudyTable table = EmptyTable(*info, *header, columns);
  StudySelection selection;
  selection.variables = table.variables;
  // An empty list reads every metric; a study read for its variables only
  // still names one column so that the cursor stays narrow.
  selection.metrics = table.columns;
  if (selection.metrics.empty() && !table.metrics.empty())
    selection.metrics.push_back(table.metrics.front());
  std::optional<StudyReader> reader = StudyReader::Open(store, name, selection, error);
  if (!reader) return std::nullopt;
  if (start) start(reader->header());
  // The read columns in the table's order (the reader gives its own order).
  CaseAppender appender(table, reader->header());
  ReserveRows(store, *info, table);
  StoredCase c;
  while (reader->Next(c)) {
    if (also) also(c);
    appender.Append(c);
  }
  ReadCounters(store, *info, table);
  return table;
}

}  // namespace sssp::sweep
