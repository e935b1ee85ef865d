#include "sweep/optimize/optimizer_store.h"

#include <algorithm>
#include <limits>

#include "sweep/optimize/optimize_design.h"
#include "sweep/store/case_status.h"
#include "sweep/store/schema_migration.h"
#include "sweep/store/study_reader.h"

namespace sssp::sweep {

void DeletePendingOptimizerCases(Connection& db, const std::string& table) {
  Statement pending(db,
                    "DELETE FROM " + QuotedIdentifier(table) + " WHERE role = ?1 AND status = ?2");
  pending.Bind(1, std::string(RoleText(CaseRole::kOptimizer)))
      .Bind(2, std::string(StatusText(CaseStatus::kPending)))
      .Run();
}

std::optional<std::vector<StoredEvaluation>> ReadOptimizerEvaluations(
    ResultsStore& store, const std::string& study, const std::vector<std::string>& metrics,
    std::string* error) {
  StudySelection selection;
  selection.metrics = metrics;
  selection.roles = {CaseRole::kOptimizer};
  selection.named = false;
  selection.optimizer = true;
  // Before the first evaluation no case has stored the objective.
  selection.unstored_metrics_missing = true;
  std::optional<StudyReader> reader = StudyReader::Open(store, study, selection, error);
  if (!reader) return std::nullopt;
  // The reader reads the metrics in the engine's order: where each asked-for one is.
  const std::vector<std::string>& read = reader->header().read_metrics;
  std::vector<size_t> positions;
  for (const std::string& m : metrics)
    positions.push_back(static_cast<size_t>(std::find(read.begin(), read.end(), m) - read.begin()));
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::vector<StoredEvaluation> out;
  StoredCase stored;
  while (reader->Next(stored)) {
    StoredEvaluation e;
    e.case_index = stored.case_index;
    e.identity = stored.identity;
    e.status = stored.status;
    e.failure_code = stored.failure_code;
    e.start = static_cast<int>(stored.optimizer_start.value_or(-1));
    e.iteration = static_cast<int>(stored.optimizer_iteration.value_or(-1));
    for (const std::optional<double>& v : stored.variable_values)
      e.values.push_back(v.value_or(kNaN));
    for (size_t p : positions) e.metrics.push_back(stored.metric_values[p].value_or(kNaN));
    out.push_back(std::move(e));
  }
  return out;
}

bool InsertOptimizerCase(Connection& db, const std::string& table,
                         const std::vector<std::string>& variables, std::int64_t case_index,
                         const std::string& identity, const std::string& inputs,
                         const std::vector<double>& values, int start, int iteration) {
  // Every value bound, the role word included (sweep/study/case_role.h).
  Statement insert(db, InsertCaseRowSql(table,
                                        {"case_index", "identity", "role", "inputs",
                                         "optimizer_start", "optimizer_iteration"},
                                        variables));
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
