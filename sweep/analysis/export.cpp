#include "sweep/analysis/export.h"

#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <vector>

#include "engine/report/csv_writer.h"
#include "sweep/store/study_reader.h"

namespace sssp::sweep {

// One record per case through the study reader, in the columns of the
// study's table: case_index, identity, role, role_variable, the variables,
// status, failure_code, failure_message, notes, the counters, wall_s, then
// every metric under its column name. NULL is an empty CSV field or JSON null.
std::int64_t ExportStudy(ResultsStore& store, const std::string& name, ExportFormat format,
                         std::ostream& out) {
  std::string error;
  StudySelection selection;
  selection.named = false;
  selection.details = true;
  std::optional<StudyReader> reader = StudyReader::Open(store, name, selection, &error);
  if (!reader) throw std::invalid_argument(error);
  const StudyHeader& header = reader->header();
  std::vector<std::string> names = {"case_index", "identity", "role", "role_variable"};
  for (const std::string& v : header.read_variables) names.push_back(v);
  for (const char* text : {"status", "failure_code", "failure_message", "notes", "iterations",
                           "rhs_evaluations", "integration_steps", "wall_s"})
    names.emplace_back(text);
  for (const std::string& column : header.read_metric_columns) names.push_back(column);

  std::int64_t records = 0;
  StoredCase c;
  if (format == ExportFormat::kCsv) {
    report::CsvWriter csv(out);
    for (const std::string& n : names) csv.Text(n);
    csv.EndRecord();
    auto text = [&](const std::optional<std::string>& v) {
      if (v)
        csv.Text(*v);
      else
        csv.Empty();
    };
    auto integer = [&](const std::optional<std::int64_t>& v) {
      if (v)
        csv.Integer(*v);
      else
        csv.Empty();
    };
    auto real = [&](const std::optional<double>& v) {
      if (v)
        csv.Number(*v);
      else
        csv.Empty();
    };
    while (reader->Next(c)) {
      const StoredCase::Details& d = c.details;
      csv.Integer(c.case_index).Text(c.identity);
      text(d.role);
      text(d.role_variable);
      for (const std::optional<double>& v : c.variable_values) real(v);
      csv.Text(std::string(StatusText(c.status)));
      text(d.failure_code);
      text(d.failure_message);
      text(d.notes);
      integer(d.iterations);
      integer(d.rhs_evaluations);
      integer(d.integration_steps);
      real(d.wall_s);
      for (const std::optional<double>& v : c.metric_values) real(v);
      csv.EndRecord();
      ++records;
    }
  } else {
    using json = nlohmann::ordered_json;
    auto value = [](const auto& v) { return v ? json(*v) : json(nullptr); };
    json row = json::object();
    while (reader->Next(c)) {
      const StoredCase::Details& d = c.details;
      size_t k = 0;
      row[names[k++]] = c.case_index;
      row[names[k++]] = c.identity;
      row[names[k++]] = value(d.role);
      row[names[k++]] = value(d.role_variable);
      // Numbers are written in the shortest form that reads back exactly.
      for (const std::optional<double>& v : c.variable_values) row[names[k++]] = value(v);
      row[names[k++]] = StatusText(c.status);
      row[names[k++]] = value(d.failure_code);
      row[names[k++]] = value(d.failure_message);
      row[names[k++]] = value(d.notes);
      row[names[k++]] = value(d.iterations);
      row[names[k++]] = value(d.rhs_evaluations);
      row[names[k++]] = value(d.integration_steps);
      row[names[k++]] = value(d.wall_s);
      for (const std::optional<double>& v : c.metric_values) row[names[k++]] = value(v);
      out << row.dump() << '\n';
      ++records;
    }
  }
  return records;
}

}  // namespace sssp::sweep
