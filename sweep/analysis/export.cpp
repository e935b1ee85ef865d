#include "sweep/analysis/export.h"

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <vector>

#include "engine/report/csv_writer.h"

namespace sssp::sweep {
namespace {

enum class Kind { kText, kInteger, kReal };

struct Column {
  std::string header;  ///< the name a user reads (a metric's own name)
  std::string sql;     ///< its column in the study's table
  Kind kind;
};

std::vector<Column> ExportColumns(const StudyInfo& info) {
  std::vector<Column> columns = {{"case_index", "case_index", Kind::kInteger},
                                 {"identity", "identity", Kind::kText},
                                 {"role", "role", Kind::kText},
                                 {"role_variable", "role_variable", Kind::kText}};
  for (const std::string& v : info.variables) columns.push_back({v, v, Kind::kReal});
  for (const char* text : {"status", "failure_code", "failure_message", "notes"})
    columns.push_back({text, text, Kind::kText});
  for (const char* counter : {"iterations", "rhs_evaluations", "integration_steps"})
    columns.push_back({counter, counter, Kind::kInteger});
  columns.push_back({"wall_s", "wall_s", Kind::kReal});
  for (const auto& [metric, column] : info.metric_columns)
    columns.push_back({column, column, Kind::kReal});
  return columns;
}

}  // namespace

std::int64_t ExportStudy(ResultsStore& store, const std::string& name, ExportFormat format,
                         std::ostream& out) {
  const std::optional<StudyInfo> info = store.Info(name);
  if (!info) throw std::invalid_argument("no study named '" + name + "'");
  const std::vector<Column> columns = ExportColumns(*info);
  std::string sql = "SELECT ";
  for (size_t i = 0; i < columns.size(); ++i)
    sql += (i ? ", " : "") + QuotedIdentifier(columns[i].sql);
  sql += " FROM " + QuotedIdentifier(info->table) + " ORDER BY case_index";
  Statement select(store.connection(), sql);
  std::int64_t records = 0;
  if (format == ExportFormat::kCsv) {
    report::CsvWriter csv(out);
    for (const Column& c : columns) csv.Text(c.header);
    csv.EndRecord();
    while (select.Step()) {
      for (size_t i = 0; i < columns.size(); ++i) {
        const int k = static_cast<int>(i);
        if (select.IsNull(k)) {
          csv.Empty();
        } else if (columns[i].kind == Kind::kText) {
          csv.Text(select.Text(k));
        } else if (columns[i].kind == Kind::kInteger) {
          csv.Integer(select.Int(k));
        } else {
          csv.Number(select.Double(k));
        }
      }
      csv.EndRecord();
      ++records;
    }
  } else {
    nlohmann::ordered_json row = nlohmann::ordered_json::object();
    while (select.Step()) {
      for (size_t i = 0; i < columns.size(); ++i) {
        const int k = static_cast<int>(i);
        nlohmann::ordered_json& field = row[columns[i].header];
        if (select.IsNull(k))
          field = nullptr;
        else if (columns[i].kind == Kind::kText)
          field = select.Text(k);
        else if (columns[i].kind == Kind::kInteger)
          field = select.Int(k);
        else
          field = select.Double(k);  // written in the shortest form that reads back exactly
      }
      out << row.dump() << '\n';
      ++records;
    }
  }
  return records;
}

}  // namespace sssp::sweep
