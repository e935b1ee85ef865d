#include "sweep/store/study_registry.h"

#include <algorithm>
#include <cctype>
#include <limits>
#include <nlohmann/json.hpp>

#include "engine/input/diagnostics.h"
#include "engine/input/json_case.h"
#include "sweep/store/case_status.h"
#include "sweep/store/run_lease.h"
#include "sweep/store/schema_migration.h"
#include "sweep/study/expansion.h"

namespace sssp::sweep {
namespace {

using json = nlohmann::ordered_json;

std::vector<std::string> JsonStrings(const std::string& text) {
  std::vector<std::string> out;
  const json j = json::parse(text, nullptr, false);
  if (j.is_array()) {
    for (const json& v : j) {
      if (v.is_string()) out.push_back(v.get<std::string>());
    }
  }
  return out;
}

std::string JsonArrayText(const std::vector<std::string>& names) {
  json out = json::array();
  for (const std::string& name : names) out.push_back(name);
  return out.dump();
}

model::CaseInput ParseStoredCase(const std::string& text, const std::string& where) {
  input::JsonCases read = input::ReadJsonCases(text, where);
  if (read.cases.size() != 1) {
    throw StoreError(where + ": the stored base case is not one JSON case");
  }
  return std::move(read.cases.front());
}

// The provenance columns of the study's row.
void ReadProvenance(Connection& db, std::int64_t study_id, StudyReport* report) {
  Statement find(db,
                 "SELECT name, table_name, mode, status, created, updated,"
                 " definition_hash, definition, engine_version, COALESCE(sssp_commit, ''),"
                 " COALESCE(build_type, ''), COALESCE(compiler, ''), COALESCE(host, ''),"
                 " COALESCE(started, ''), COALESCE(finished, ''), COALESCE(threads, 0),"
                 " COALESCE(ranks, 0) FROM studies WHERE study_id = ?1");
  find.Bind(1, study_id);
  find.Step();
  report->name = find.Text(0);
  report->table = find.Text(1);
  report->mode = find.Text(2);
  report->status = find.Text(3);
  report->created = find.Text(4);
  report->updated = find.Text(5);
  report->digest = find.Text(6);
  report->definition = find.Text(7);
  report->engine_version = find.Text(8);
  report->sssp_commit = find.Text(9);
  report->build_type = find.Text(10);
  report->compiler = find.Text(11);
  report->host = find.Text(12);
  report->started = find.Text(13);
  report->finished = find.Text(14);
  report->threads = find.Int(15);
  report->ranks = find.Int(16);
}

// The cases of the study's table by status, and the failed ones by code.
void CountCases(Connection& db, const std::string& table, StudyReport* report) {
  Statement counts(db, "SELECT status, COALESCE(failure_code, ''), COUNT(*) FROM " +
                           QuotedIdentifier(table) + " GROUP BY 1, 2 ORDER BY 1, 2");
  while (counts.Step()) {
    const std::optional<CaseStatus> status = ParseStatus(counts.Text(0));
    const std::int64_t n = counts.Int(2);
    report->total += n;
    if (!status) continue;  // a word the schema does not know counts in the total only
    switch (*status) {
      case CaseStatus::kConverged:
        report->converged += n;
        break;
      case CaseStatus::kPending:
        report->pending += n;
        break;
      case CaseStatus::kFailed:
        report->failed += n;
        report->failures[counts.Text(1)] += n;
        break;
    }
  }
}

}  // namespace

std::string StudyRegistry::CanonicalName(const std::string& study_name) {
  return CanonicalStudyName(study_name);  // the schema's rule (schema_migration.h)
}

std::string StudyRegistry::TableName(const std::string& study_name) {
  return "study_" + CanonicalName(study_name);
}

std::vector<std::string> StudyRegistry::StudyNames() {
  Statement select(db_, "SELECT name FROM studies ORDER BY study_id");
  std::vector<std::string> out;
  while (select.Step()) out.push_back(select.Text(0));
  return out;
}

std::optional<StudyInfo> StudyRegistry::Info(const std::string& name) {
  StudyInfo info;
  {
    Statement find(db_, std::string("SELECT study_id, name, table_name, mode, status, definition,"
                                    " base_input, engine_version, variables,"
                                    " COALESCE(shard_index, 1), COALESCE(shard_count, 1), ") +
                            (HasColumn(db_, "studies", "warm_start") ? "COALESCE(warm_start, 'off')"
                                                                     : "'off'") +
                            " FROM studies WHERE name = ?1");
    find.Bind(1, name);
    if (!find.Step()) return std::nullopt;
    info.study_id = find.Int(0);
    info.name = find.Text(1);
    info.table = find.Text(2);
    info.mode = find.Text(3);
    info.status = find.Text(4);
    info.definition = find.Text(5);
    info.base_input = find.Text(6);
    info.engine_version = find.Text(7);
    info.variables = JsonStrings(find.Text(8));
    info.shard = {static_cast<int>(find.Int(9)), static_cast<int>(find.Int(10))};
    info.warm_start = find.Text(11);
  }
  Statement metrics(db_,
                    "SELECT metric, column_name FROM metric_columns WHERE study_id = ?1"
                    " ORDER BY position");
  metrics.Bind(1, info.study_id);
  while (metrics.Step()) info.metric_columns.emplace_back(metrics.Text(0), metrics.Text(1));
  return info;
}

std::optional<StudyInfo> StudyRegistry::InfoById(std::int64_t study_id) {
  Statement find(db_, "SELECT name FROM studies WHERE study_id = ?1");
  find.Bind(1, study_id);
  if (!find.Step()) return std::nullopt;
  return Info(find.Text(0));
}

std::string StudyRegistry::TableOf(std::int64_t study_id) {
  Statement find(db_, "SELECT table_name FROM studies WHERE study_id = ?1");
  find.Bind(1, study_id);
  if (!find.Step())
    throw StoreError(db_.path().string() + ": no study with id " + std::to_string(study_id));
  return find.Text(0);
}

std::optional<StudyReport> StudyRegistry::Report(const std::string& name, RunLease& lease) {
  const std::optional<StudyInfo> info = Info(name);
  if (!info) return std::nullopt;
  StudyReport report;
  ReadProvenance(db_, info->study_id, &report);
  report.shard = info->shard;
  report.warm_start = info->warm_start;
  report.writer_alive = lease.WriterAlive(info->study_id);
  if (report.status == "running" && !report.writer_alive) report.status = "interrupted";
  CountCases(db_, info->table, &report);
  return report;
}

std::optional<model::CaseInput> StudyRegistry::StoredCaseInput(const std::string& study_name,
                                                               std::int64_t case_index) {
  const std::optional<StudyInfo> info = Info(study_name);
  if (!info) return std::nullopt;
  Statement select(db_, "SELECT COALESCE(inputs, '') FROM " + QuotedIdentifier(info->table) +
                            " WHERE case_index = ?1");
  select.Bind(1, case_index);
  if (!select.Step()) return std::nullopt;
  const std::string where =
      db_.path().string() + ": " + info->table + " case " + std::to_string(case_index);
  const model::CaseInput base = ParseStoredCase(info->base_input, where + " (base)");
  const std::string inputs = select.Text(0);
  if (inputs.empty()) return base;
  const json delta = json::parse(inputs, nullptr, false);
  if (delta.is_discarded()) throw StoreError(where + ": the stored inputs are not JSON");
  return ApplyInputDelta(base, delta, where);
}

std::optional<StoredStudyRow> StudyRegistry::FindByCanonicalName(
    const std::string& canonical_name) {
  Statement find(db_,
                 "SELECT study_id, name, definition_hash, variables, base_identity,"
                 " engine_version, definition_key, COALESCE(shard_index, 1),"
                 " COALESCE(shard_count, 1), COALESCE(warm_start, 'off'), definition,"
                 " base_input FROM studies WHERE canonical_name = ?1");
  find.Bind(1, canonical_name);
  if (!find.Step()) return std::nullopt;
  StoredStudyRow row;
  row.study_id = find.Int(0);
  row.name = find.Text(1);
  row.digest = find.Text(2);
  row.variables = find.Text(3);
  row.base_identity = find.Text(4);
  row.engine_version = find.Text(5);
  row.key = find.Text(6);
  row.shard = {static_cast<int>(find.Int(7)), static_cast<int>(find.Int(8))};
  row.warm_start = find.Text(9);
  row.definition = find.Text(10);
  row.base_input = find.Text(11);
  return row;
}

std::int64_t StudyRegistry::InsertStudy(const StudyRecord& record,
                                        const std::string& engine_version, const Shard& shard) {
  Statement insert(db_,
                   "INSERT INTO studies (name, canonical_name, table_name, definition,"
                   " definition_hash, mode, variables, base_input, base_identity,"
                   " engine_version, definition_key, shard_index, shard_count, warm_start)"
                   " VALUES (?1, ?2, ?3, ?4, '', ?6, ?7, ?8, ?9, ?10, ?5, ?11, ?12, ?13)");
  insert.Bind(1, record.name)
      .Bind(2, CanonicalName(record.name))
      .Bind(3, TableName(record.name))
      .Bind(4, record.definition)
      .Bind(5, record.key)
      .Bind(6, record.mode)
      .Bind(7, JsonArrayText(record.variables))
      .Bind(8, record.base_input)
      .Bind(9, record.base_identity)
      .Bind(10, engine_version);
  if (shard.count > 1)
    insert.Bind(11, shard.index).Bind(12, shard.count);
  else
    insert.BindNull(11).BindNull(12);
  // NULL is cold, as in the databases written before warm starts existed.
  if (record.warm_start != WarmStartModeName(WarmStartMode::kOff))
    insert.Bind(13, record.warm_start);
  else
    insert.BindNull(13);
  insert.Run();
  return db_.LastInsertRowId();
}

void StudyRegistry::CreateCaseTable(const std::string& table,
                                    const std::vector<std::string>& variables) {
  CreateStudyTable(db_, table, variables);
}

void StudyRegistry::SetDigest(std::int64_t study_id, const std::string& digest) {
  Statement set(db_, "UPDATE studies SET definition_hash = ?2 WHERE study_id = ?1");
  set.Bind(1, study_id).Bind(2, digest).Run();
}

void StudyRegistry::SetKey(std::int64_t study_id, const std::string& key) {
  Statement set(db_, "UPDATE studies SET definition_key = ?2 WHERE study_id = ?1");
  set.Bind(1, study_id).Bind(2, key).Run();
}

void StudyRegistry::SetDefinition(std::int64_t study_id, const StudyRecord& record,
                                  const std::string& digest) {
  Statement update(db_, std::string("UPDATE studies SET definition = ?2, definition_hash = ?3,"
                                    " definition_key = ?4, updated = ") +
                            kSqlNow + " WHERE study_id = ?1");
  update.Bind(1, study_id).Bind(2, record.definition).Bind(3, digest).Bind(4, record.key);
  update.Run();
}

std::int64_t StudyRegistry::InsertPendingCases(const std::string& table,
                                               const std::vector<std::string>& variables,
                                               const std::vector<CaseRow>& rows,
                                               bool keep_positions, std::int64_t* next) {
  Statement insert(db_, InsertCaseRowSql(
                            table, {"case_index", "identity", "role", "role_variable", "inputs"},
                            variables));
  std::int64_t added = 0;
  // Texts bound uncopied (BindUncopied): `rows` and `variables` are the
  // caller's and unchanged while this runs, RoleText's words are static, and
  // every parameter is bound again for each row before its insert.Run().
  for (const CaseRow& row : rows) {
    insert.Bind(1, *next).BindUncopied(2, row.identity);
    if (row.role == CaseRole::kNone)
      insert.BindNull(3);
    else
      insert.BindUncopied(3, RoleText(row.role));
    if (row.role_variable < 0)
      insert.BindNull(4);
    else
      insert.BindUncopied(4, variables[static_cast<size_t>(row.role_variable)]);
    if (row.inputs.empty())
      insert.BindNull(5);
    else
      insert.BindUncopied(5, row.inputs);
    for (size_t k = 0; k < row.values.size(); ++k)
      insert.Bind(static_cast<int>(6 + k), row.values[k]);
    insert.Run();
    const bool inserted = db_.Changes() > 0;
    if (inserted) ++added;
    if (inserted || keep_positions) ++*next;
  }
  return added;
}

std::int64_t StudyRegistry::DeleteOtherShards(const std::string& table, const Shard& shard) {
  Statement others(db_, "DELETE FROM " + QuotedIdentifier(table) + " WHERE case_index % ?1 != ?2");
  others.Bind(1, shard.count).Bind(2, shard.index - 1).Run();
  return db_.Changes();
}

std::int64_t StudyRegistry::CaseCount(const std::string& table) {
  Statement count(db_, "SELECT COUNT(*) FROM " + QuotedIdentifier(table));
  count.Step();
  return count.Int(0);
}

std::int64_t StudyRegistry::NextCaseIndex(const std::string& table) {
  Statement max(db_, "SELECT COALESCE(MAX(case_index) + 1, 0) FROM " + QuotedIdentifier(table));
  max.Step();
  return max.Int(0);
}

void StudyRegistry::AddMetricColumn(const std::string& table, std::int64_t position,
                                    const std::string& metric, const std::string& column) {
  db_.Exec("ALTER TABLE " + QuotedIdentifier(table) + " ADD COLUMN " + QuotedIdentifier(column) +
           " REAL");
  Statement insert(db_,
                   "INSERT INTO metric_columns (study_id, position, metric, column_name)"
                   " SELECT study_id, ?2, ?3, ?4 FROM studies WHERE table_name = ?1");
  insert.Bind(1, table).Bind(2, position).Bind(3, metric).Bind(4, column);
  insert.Run();
}

std::string InsertCaseRowSql(const std::string& table, const std::vector<std::string>& fixed,
                             const std::vector<std::string>& variables) {
  std::string columns, parameters;
  int n = 0;
  for (const std::vector<std::string>* names : {&fixed, &variables}) {
    for (const std::string& name : *names) {
      const char* separator = n == 0 ? "" : ", ";
      ++n;
      columns += separator + QuotedIdentifier(name);
      parameters += separator + ("?" + std::to_string(n));
    }
  }
  return "INSERT OR IGNORE INTO " + QuotedIdentifier(table) + " (" + columns + ") VALUES (" +
         parameters + ")";
}

std::string ValueColumnsSql(const StudyInfo& info, const std::vector<std::string>& variables,
                            const std::vector<std::string>& metrics) {
  std::string sql;
  for (const std::string& v : variables) sql += ", " + QuotedIdentifier(v);
  for (const std::string& m : metrics) {
    const auto stored = std::find_if(info.metric_columns.begin(), info.metric_columns.end(),
                                     [&](const auto& entry) { return entry.first == m; });
    sql += ", " + (stored == info.metric_columns.end() ? std::string("NULL")
                                                       : QuotedIdentifier(stored->second));
  }
  return sql;
}

Study ReadStoredStudy(const std::string& name, const std::string& definition,
                      const std::string& base_input, const std::filesystem::path& db) {
  const std::string where = db.string() + ": study '" + name + "'";
  json doc = json::parse(definition, nullptr, false);
  if (doc.is_discarded() || !doc.is_object())
    throw StoreError(where + ": the stored definition (studies.definition) is not a JSON object");
  json base = json::parse(base_input, nullptr, false);
  if (base.is_discarded())
    throw StoreError(where + ": the stored base case (studies.base_input) is not JSON");
  doc["base"] = std::move(base);
  doc.erase("base_case");  // it picks a case of a base file; the base is inline now
  // Whatever the stored study had, it passed --max-cases when it was run.
  StudyLimits limits;
  limits.max_cases = std::numeric_limits<std::uint64_t>::max();
  try {
    return ReadStudy(doc.dump(), db, limits);
  } catch (const input::InputError& e) {
    const std::string why = e.errors().empty() ? e.what() : e.errors().front().Format();
    throw StoreError(where + ": the stored definition is not a study: " + why);
  }
}

bool IsValidVariableName(const std::string& name, std::string* why) {
  auto ident = [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '(' ||
           c == ')' || c == ',';
  };
  if (name.empty() || name.size() > 64 ||
      !(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_') ||
      !std::all_of(name.begin(), name.end(), ident)) {
    *why =
        "a variable name must match [A-Za-z_][A-Za-z0-9_.(),]* (at most 64 characters): it "
        "names a database column";
    return false;
  }
  const std::string lower = LowerAscii(name);
  for (const std::string& fixed : StudyTableFixedColumns()) {
    if (lower == fixed) {
      *why = "'" + name +
             "' is one of the fixed columns of a study table; name the variable "
             "otherwise";
      return false;
    }
  }
  if (lower.rfind("metric_", 0) == 0) {
    *why = "a variable name may not start with 'metric_' (kept for metrics named like a variable)";
    return false;
  }
  return true;
}

}  // namespace sssp::sweep
