// A study written straight into a results database, without an engine: the
// analysis tests give each case its variables and metrics by formula.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sweep/store/results_store.h"
#include "sweep/store/schema_migration.h"

namespace sssp::sweep {

struct SyntheticRow {
  std::string identity;
  std::string role;           ///< "" outside one-at-a-time
  std::string role_variable;  ///< "" for none
  std::vector<double> values;  ///< one per variable
  std::string failure_code;   ///< "" for a converged case
  std::vector<synthesis::Metric> metrics;
};

inline void WriteSyntheticStudy(const std::filesystem::path& db, const std::string& name,
                                const std::string& design_type,
                                const std::vector<std::string>& variables,
                                const std::vector<SyntheticRow>& rows) {
  ResultsStore store(db);
  Connection& c = store.connection();
  nlohmann::json names = variables;
  Statement study(c,
                  "INSERT INTO studies (name, canonical_name, table_name, definition,"
                  " definition_hash, mode, variables, base_input, base_identity, engine_version)"
                  " VALUES (?1, ?2, ?3, ?4, 'x', 'synthesis', ?5, '{}', '', 'test')");
  study.Bind(1, name)
      .Bind(2, ResultsStore::CanonicalName(name))
      .Bind(3, ResultsStore::TableName(name))
      .Bind(4, nlohmann::json{{"design", {{"type", design_type}}}}.dump())
      .Bind(5, names.dump());
  study.Run();
  const std::int64_t study_id = c.LastInsertRowId();
  const std::string table = ResultsStore::TableName(name);
  CreateStudyTable(c, table, variables);
  std::string sql = "INSERT INTO " + QuotedIdentifier(table) +
                    " (case_index, identity, role, role_variable";
  std::string values = "?1, ?2, ?3, ?4";
  for (size_t k = 0; k < variables.size(); ++k) {
    sql += ", " + QuotedIdentifier(variables[k]);
    values += ", ?" + std::to_string(5 + k);
  }
  Statement insert(c, sql + ") VALUES (" + values + ")");
  CaseWriter writer(c, study_id);
  writer.Begin();  // the rows and their outcomes in one transaction
  for (size_t i = 0; i < rows.size(); ++i) {
    const SyntheticRow& r = rows[i];
    insert.Bind(1, static_cast<std::int64_t>(i)).Bind(2, r.identity);
    if (r.role.empty())
      insert.BindNull(3);
    else
      insert.Bind(3, r.role);
    if (r.role_variable.empty())
      insert.BindNull(4);
    else
      insert.Bind(4, r.role_variable);
    for (size_t k = 0; k < r.values.size(); ++k) insert.Bind(static_cast<int>(5 + k), r.values[k]);
    insert.Run();
    CaseOutcome outcome;
    outcome.case_index = static_cast<std::int64_t>(i);
    outcome.identity = r.identity;
    outcome.result.failure_code = r.failure_code;
    outcome.result.metrics = r.metrics;
    writer.Write(outcome);
  }
  writer.Commit();
}

}  // namespace sssp::sweep
