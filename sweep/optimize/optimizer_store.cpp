#include "sweep/optimize/optimizer_store.h"

#include <limits>
#include <map>

#include "sweep/optimize/optimize_design.h"
#include "sweep/store/case_status.h"
#include "sweep/store/schema_migration.h"

namespace sssp::sweep {

void EnsureOptimizerColumns(Connection& db, const std::string& table) {
  for (const char* column : {"optimizer_start", "optimizer_iteration"}) {
    if (!HasColumn(db, table, column))
      db.Exec("ALTER TABLE " + QuotedIdentifier(table) + " ADD COLUMN " + column + " INTEGER");
  }
}

std::vector<StoredEvaluation> ReadOptimizerEvaluations(Connection& db, const StudyInfo& info,
                                                       const std::vector<std::string>& metrics) {
  std::map<std::string, std::string> columns(info.metric_columns.begin(),
                                             info.metric_columns.end());
  const bool has_start = HasColumn(db, info.table, "optimizer_start");
  std::string sql = "SELECT case_index, identity, status, COALESCE(failure_code, ''), ";
  sql += has_start ? "COALESCE(optimizer_start, -1), COALESCE(optimizer_iteration, -1)" : "-1, -1";
  for (const std::string& v : info.variables) sql += ", " + QuotedIdentifier(v);
  for (const std::string& m : metrics) {
    auto it = columns.find(m);
    sql += ", " + (it == columns.end() ? std::string("NULL") : QuotedIdentifier(it->second));
  }
  sql += " FROM " + QuotedIdentifier(info.table) + " WHERE role = 'optimizer' ORDER BY case_index";
  Statement select(db, sql);
  std::vector<StoredEvaluation> out;
  const int first_value = 6;
  const int first_metric = first_value + static_cast<int>(info.variables.size());
  while (select.Step()) {
    StoredEvaluation e;
    e.case_index = select.Int(0);
    e.identity = select.Text(1);
    e.status = ParseStatus(select.Text(2)).value_or(CaseStatus::kPending);
    e.failure_code = select.Text(3);
    e.start = static_cast<int>(select.Int(4));
    e.iteration = static_cast<int>(select.Int(5));
    for (size_t k = 0; k < info.variables.size(); ++k)
      e.values.push_back(select.OptionalDouble(first_value + static_cast<int>(k))
                             .value_or(std::numeric_limits<double>::quiet_NaN()));
    for (size_t k = 0; k < metrics.size(); ++k)
      e.metrics.push_back(select.OptionalDouble(first_metric + static_cast<int>(k))
                              .value_or(std::numeric_limits<double>::quiet_NaN()));
    out.push_back(std::move(e));
  }
  return out;
}

bool InsertOptimizerCase(Connection& db, const std::string& table,
                         const std::vector<std::string>& variables, std::int64_t case_index,
                         const std::string& identity, const std::string& inputs,
                         const std::vector<double>& values, int start, int iteration) {
  std::string sql = "INSERT OR IGNORE INTO " + QuotedIdentifier(table) +
                    " (case_index, identity, role, inputs, optimizer_start, optimizer_iteration";
  // Every value bound, the role word included (sweep/store/case_status.h).
  std::string parameters = "?1, ?2, ?3, ?4, ?5, ?6";
  for (size_t k = 0; k < variables.size(); ++k) {
    sql += ", " + QuotedIdentifier(variables[k]);
    parameters += ", ?" + std::to_string(7 + k);
  }
  Statement insert(db, sql + ") VALUES (" + parameters + ")");
  insert.Bind(1, case_index).Bind(2, identity).Bind(3, std::string(RoleText(CaseRole::kOptimizer)));
  if (inputs.empty())
    insert.BindNull(4);
  else
    insert.Bind(4, inputs);
  insert.Bind(5, start).Bind(6, iteration);
  for (size_t k = 0; k < values.size(); ++k) insert.Bind(static_cast<int>(7 + k), values[k]);
  insert.Run();
  return db.Changes() > 0;
}

bool ReattributeOptimizerCase(Connection& db, const std::string& table, std::int64_t case_index,
                              const std::string& identity, std::int64_t new_case_index, int start,
                              int iteration) {
  Statement move(db, "UPDATE OR IGNORE " + QuotedIdentifier(table) +
                         " SET case_index = ?3, optimizer_start = ?4, optimizer_iteration = ?5"
                         " WHERE case_index = ?1 AND identity = ?2");
  move.Bind(1, case_index).Bind(2, identity).Bind(3, new_case_index).Bind(4, start);
  move.Bind(5, iteration).Run();
  return db.Changes() > 0;
}

void ShiftOptimizerCases(Connection& db, const std::string& table) {
  Statement largest(db, "SELECT MAX(case_index) FROM " + QuotedIdentifier(table));
  if (!largest.Step() || largest.IsNull(0)) return;
  const std::int64_t shift =
      (largest.Int(0) / kOptimizerGenerationStride + 1) * kOptimizerGenerationStride;
  // Every new index is above every old one: no row collides while the update runs.
  Statement move(db, "UPDATE " + QuotedIdentifier(table) +
                         " SET case_index = case_index + ?1 WHERE role = ?2");
  move.Bind(1, shift).Bind(2, std::string(RoleText(CaseRole::kOptimizer))).Run();
}

void StoreOptimizeResult(Connection& db, std::int64_t study_id,
                         const nlohmann::ordered_json& result) {
  Statement replace(db, std::string("INSERT OR REPLACE INTO optimizer_results (study_id, result,"
                                    " updated) VALUES (?1, ?2, ") +
                            kSqlNow + ")");
  replace.Bind(1, study_id).Bind(2, result.dump()).Run();
}

std::optional<nlohmann::ordered_json> ReadOptimizeResult(Connection& db, std::int64_t study_id) {
  if (!HasColumn(db, "optimizer_results", "result")) return std::nullopt;
  Statement select(db, "SELECT result FROM optimizer_results WHERE study_id = ?1");
  select.Bind(1, study_id);
  if (!select.Step()) return std::nullopt;
  nlohmann::ordered_json out = nlohmann::ordered_json::parse(select.Text(0), nullptr, false);
  if (out.is_discarded()) return std::nullopt;
  return out;
}

}  // namespace sssp::sweep
