#include "sweep/analysis/export.h"

#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "engine/report/csv_writer.h"
#include "sweep/analysis/printed_table.h"
#include "sweep/store/study_reader.h"

namespace sssp::sweep {

namespace {

// The columns of the study's table: case_index, identity, role,
// role_variable, the variables, status, failure_code, failure_message, notes,
// the counters, wall_s, then every metric under its column name.
std::vector<std::string> ExportColumns(const StudyHeader& header) {
  std::vector<std::string> names = {"case_index", "identity", "role", "role_variable"};
  for (const std::string& v : header.read_variables) names.push_back(v);
  for (const char* text : {"status", "failure_code", "failure_message", "notes", "iterations",
                           "rhs_evaluations", "integration_steps", "wall_s"})
    names.emplace_back(text);
  for (const std::string& column : header.read_metric_columns) names.push_back(column);
  return names;
}

// A field of a CSV record, or an empty field for NULL.
void CsvField(report::CsvWriter& csv, const std::optional<std::string>& v) {
  if (v)
    csv.Text(*v);
  else
    csv.Empty();
}
void CsvField(report::CsvWriter& csv, const std::optional<std::int64_t>& v) {
  if (v)
    csv.Integer(*v);
  else
    csv.Empty();
}
void CsvField(report::CsvWriter& csv, const std::optional<double>& v) {
  if (v)
    csv.Number(*v);
  else
    csv.Empty();
}

std::int64_t WriteCsv(StudyReader& reader, const std::vector<std::string>& names,
                      std::ostream& out) {
  report::CsvWriter csv(out);
  for (const std::string& n : names) csv.Text(n);
  csv.EndRecord();
  std::int64_t records = 0;
  StoredCase c;
  while (reader.Next(c)) {
    const StoredCase::Details& d = c.details;
    csv.Integer(c.case_index).Text(c.identity);
    CsvField(csv, d.role);
    CsvField(csv, d.role_variable);
    for (const std::optional<double>& v : c.variable_values) CsvField(csv, v);
    csv.Text(std::string(StatusText(c.status)));
    CsvField(csv, d.failure_code);
    CsvField(csv, d.failure_message);
    CsvField(csv, d.notes);
    CsvField(csv, d.iterations);
    CsvField(csv, d.rhs_evaluations);
    CsvField(csv, d.integration_steps);
    CsvField(csv, d.wall_s);
    for (const std::optional<double>& v : c.metric_values) CsvField(csv, v);
    csv.EndRecord();
    ++records;
  }
  return records;
}

std::int64_t WriteJsonLines(StudyReader& reader, const std::vector<std::string>& names,
                            std::ostream& out) {
  using json = nlohmann::ordered_json;
  json row = json::object();
  std::int64_t records = 0;
  StoredCase c;
  while (reader.Next(c)) {
    const StoredCase::Details& d = c.details;
    size_t k = 0;
    row[names[k++]] = c.case_index;
    row[names[k++]] = c.identity;
    row[names[k++]] = JsonMeasure(d.role);
    row[names[k++]] = JsonMeasure(d.role_variable);
    // Numbers are written in the shortest form that reads back exactly.
    for (const std::optional<double>& v : c.variable_values) row[names[k++]] = JsonMeasure(v);
    row[names[k++]] = StatusText(c.status);
    row[names[k++]] = JsonMeasure(d.failure_code);
    row[names[k++]] = JsonMeasure(d.failure_message);
    row[names[k++]] = JsonMeasure(d.notes);
    row[names[k++]] = JsonMeasure(d.iterations);
    row[names[k++]] = JsonMeasure(d.rhs_evaluations);
    row[names[k++]] = JsonMeasure(d.integration_steps);
    row[names[k++]] = JsonMeasure(d.wall_s);
    for (const std::optional<double>& v : c.metric_values) row[names[k++]] = JsonMeasure(v);
    out << row.dump() << '\n';
    ++records;
  }
  return records;
}

}  // namespace

// One record per case through the study reader, in the columns of the
// study's table (ExportColumns). NULL is an empty CSV field or JSON null.
std::optional<std::int64_t> ExportStudy(ResultsStore& store, const std::string& name,
                                        ExportFormat format, std::ostream& out,
                                        std::string* error) {
  StudySelection selection;
  selection.named = false;
  selection.details = true;
  std::optional<StudyReader> reader = StudyReader::Open(store, name, selection, error);
  if (!reader) return std::nullopt;
  const std::vector<std::string> names = ExportColumns(reader->header());
  return format == ExportFormat::kCsv ? WriteCsv(*reader, names, out)
                                      : WriteJsonLines(*reader, names, out);
}

}  // namespace sssp::sweep
