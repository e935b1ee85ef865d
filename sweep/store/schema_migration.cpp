#include "sweep/store/schema_migration.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "engine/input/json_case.h"
#include "sweep/store/results_schema.h"
#include "sweep/study/expansion.h"

namespace sssp::sweep::embedded {
std::string_view results();  // schemas/results.sql, embedded at build time
}  // namespace sssp::sweep::embedded

namespace sssp::sweep {
namespace {

using json = nlohmann::ordered_json;

bool HasTable(Connection& db, const std::string& name) {
  Statement find(db, "SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?1");
  find.Bind(1, name);
  return find.Step();
}

model::CaseInput ReadOne(const std::string& text, const std::string& where) {
  input::JsonCases read = input::ReadJsonCases(text, where);
  if (read.cases.size() != 1) throw StoreError(where + ": not one JSON case");
  return std::move(read.cases.front());
}

// A schema-1 study's row, as the conversion reads it.
struct SchemaOneStudy {
  std::string name, definition, digest, mode, variables_text, created, updated, status;
  std::vector<std::string> variables;
};

SchemaOneStudy ReadSchemaOneStudy(Connection& db, std::int64_t old_id) {
  SchemaOneStudy study;
  Statement s(db,
              "SELECT name, definition, definition_hash, mode, variables, created, updated,"
              " status FROM schema1_studies WHERE study_id = ?1");
  s.Bind(1, old_id);
  s.Step();
  study.name = s.Text(0);
  study.definition = s.Text(1);
  study.digest = s.Text(2);
  study.mode = s.Text(3);
  study.variables_text = s.Text(4);
  study.created = s.Text(5);
  study.updated = s.Text(6);
  study.status = s.Text(7);
  for (const json& v : json::parse(study.variables_text, nullptr, false)) {
    if (v.is_string()) study.variables.push_back(v.get<std::string>());
  }
  return study;
}

// The study's canonical name, numbered past the names other studies took.
std::string UniqueCanonicalName(const std::string& name, std::set<std::string>& canonical_taken) {
  std::string canonical = CanonicalStudyName(name);
  for (int n = 2; canonical_taken.count(canonical); ++n)
    canonical = CanonicalStudyName(name) + "_" + std::to_string(n);
  canonical_taken.insert(canonical);
  return canonical;
}

// The base's JSON: the one-at-a-time base case, else the first case.
std::string SchemaOneBaseText(Connection& db, std::int64_t old_id) {
  std::string base_text;
  Statement s(db,
              "SELECT inputs FROM cases WHERE study_id = ?1"
              " ORDER BY role = 'base' DESC, case_index LIMIT 1");
  s.Bind(1, old_id);
  if (s.Step()) base_text = s.Text(0);
  if (base_text.empty()) base_text = input::CaseToJson(model::CaseInput{}).dump();
  return base_text;
}

// The study's row in `studies`; returns its study_id.
std::int64_t InsertConvertedStudy(Connection& db, const SchemaOneStudy& study,
                                  const std::string& canonical, const std::string& table,
                                  const std::string& base_text) {
  Statement insert_study(db,
                         "INSERT INTO studies (name, canonical_name, table_name, definition,"
                         " definition_hash, mode, variables, base_input, base_identity,"
                         " engine_version, created, updated, status)"
                         " VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, '', '0.1.0', ?9, ?10, ?11)");
  insert_study.Bind(1, study.name).Bind(2, canonical).Bind(3, table).Bind(4, study.definition);
  insert_study.Bind(5, study.digest).Bind(6, study.mode).Bind(7, study.variables_text);
  insert_study.Bind(8, base_text).Bind(9, study.created).Bind(10, study.updated);
  insert_study.Bind(11, study.status == "running" ? "interrupted" : study.status);
  insert_study.Run();
  return db.LastInsertRowId();
}

// Every case of the study into its table, its inputs as a delta from `base`
// and its variables' values out of the case's stored JSON.
void CopySchemaOneCases(Connection& db, std::int64_t old_id, const std::string& table,
                        const std::vector<std::string>& variables, const model::CaseInput& base,
                        const std::string& where) {
  std::string sql = "INSERT INTO " + QuotedIdentifier(table) +
                    " (case_index, identity, role, role_variable, status, failure_code,"
                    " failure_message, iterations, rhs_evaluations, integration_steps, wall_s,"
                    " inputs";
  std::string values = "?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12";
  for (size_t k = 0; k < variables.size(); ++k) {
    sql += ", " + QuotedIdentifier(variables[k]);
    values += ", ?" + std::to_string(13 + k);
  }
  Statement insert(db, sql + ") VALUES (" + values + ")");
  Statement cases(db,
                  "SELECT case_index, identity, role, role_variable, status, failure_code,"
                  " failure_message, iterations, rhs_evaluations, integration_steps, wall_s,"
                  " inputs, variables FROM cases WHERE study_id = ?1 ORDER BY case_index");
  cases.Bind(1, old_id);
  while (cases.Step()) {
    insert.Bind(1, cases.Int(0)).Bind(2, cases.Text(1));
    for (int c = 2; c <= 6; ++c) {
      if (cases.IsNull(c))
        insert.BindNull(c + 1);
      else
        insert.Bind(c + 1, cases.Text(c));
    }
    for (int c = 7; c <= 9; ++c) {
      if (cases.IsNull(c))
        insert.BindNull(c + 1);
      else
        insert.Bind(c + 1, cases.Int(c));
    }
    insert.Bind(11, cases.OptionalDouble(10));
    const json delta = InputDelta(ReadOne(cases.Text(11), where + " case " + cases.Text(1)), base);
    if (delta.empty())
      insert.BindNull(12);
    else
      insert.Bind(12, delta.dump());
    const json stored = json::parse(cases.Text(12), nullptr, false);
    for (size_t k = 0; k < variables.size(); ++k) {
      const int slot = static_cast<int>(13 + k);
      if (stored.is_object() && stored.contains(variables[k]) && stored[variables[k]].is_number())
        insert.Bind(slot, stored[variables[k]].get<double>());
      else
        insert.BindNull(slot);
    }
    insert.Run();
  }
}

// Each metric of the study as a column of its table, recorded in
// metric_columns in the order schema 1 first stored them, and filled.
void CopySchemaOneMetrics(Connection& db, std::int64_t old_id, std::int64_t study_id,
                          const std::string& table, const std::vector<std::string>& variables) {
  std::set<std::string> taken;
  for (const std::string& c : StudyTableFixedColumns()) taken.insert(c);
  for (const std::string& v : variables) taken.insert(LowerAscii(v));
  Statement metrics(db,
                    "SELECT name FROM metrics WHERE study_id = ?1 GROUP BY name"
                    " ORDER BY MIN(ordinal), name");
  metrics.Bind(1, old_id);
  std::int64_t position = 0;
  while (metrics.Step()) {
    const std::string metric = metrics.Text(0);
    const std::string column = MetricColumnName(metric, taken);
    taken.insert(LowerAscii(column));
    db.Exec("ALTER TABLE " + QuotedIdentifier(table) + " ADD COLUMN " + QuotedIdentifier(column) +
            " REAL");
    Statement record(db,
                     "INSERT INTO metric_columns (study_id, position, metric, column_name)"
                     " VALUES (?1, ?2, ?3, ?4)");
    record.Bind(1, study_id).Bind(2, position++).Bind(3, metric).Bind(4, column).Run();
    Statement fill(db, "UPDATE " + QuotedIdentifier(table) + " SET " + QuotedIdentifier(column) +
                           " = (SELECT m.value FROM metrics m WHERE m.study_id = ?1"
                           " AND m.identity = " +
                           QuotedIdentifier(table) + ".identity AND m.name = ?2)");
    fill.Bind(1, old_id).Bind(2, metric).Run();
  }
}

// One schema-1 study into its schema-2 table.
void ConvertStudy(Connection& db, std::int64_t old_id, std::set<std::string>& canonical_taken) {
  const SchemaOneStudy study = ReadSchemaOneStudy(db, old_id);
  const std::string canonical = UniqueCanonicalName(study.name, canonical_taken);
  const std::string table = "study_" + canonical;
  const std::string where = db.path().string() + ": schema-1 study '" + study.name + "'";
  const std::string base_text = SchemaOneBaseText(db, old_id);
  const model::CaseInput base = ReadOne(base_text, where + " base");
  const std::int64_t study_id = InsertConvertedStudy(db, study, canonical, table, base_text);
  CreateStudyTable(db, table, study.variables);
  CopySchemaOneCases(db, old_id, table, study.variables, base, where);
  CopySchemaOneMetrics(db, old_id, study_id, table, study.variables);
}

}  // namespace

std::string_view ResultsSchemaSql() { return embedded::results(); }

std::string CanonicalStudyName(const std::string& study_name) {
  std::string out;
  for (char c : study_name) {
    const auto u = static_cast<unsigned char>(c);
    out += std::isalnum(u) ? static_cast<char>(std::tolower(u)) : '_';
  }
  return out;
}

const std::vector<std::string>& StudyTableFixedColumns() {
  // The last two the optimizer adds to its studies' tables (optimizer_store.h).
  static const std::vector<std::string> columns = {
      "case_index",         "identity",        "role",   "role_variable", "status",
      "failure_code",       "failure_message", "notes",  "iterations",    "rhs_evaluations",
      "integration_steps",  "wall_s",          "inputs", "claim",         "optimizer_start",
      "optimizer_iteration"};
  return columns;
}

std::string LowerAscii(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

int StoredSchemaVersion(Connection& db) {
  Statement version(db, "PRAGMA user_version");
  version.Step();
  const int user_version = static_cast<int>(version.Int(0));
  if (user_version != 0) return user_version;
  // Reading sqlite_master is what tells a file that is not SQLite (or is
  // damaged) apart: SQLite opens such a file lazily.
  return HasTable(db, "cases") && HasTable(db, "metrics") ? 1 : 0;
}

namespace {

std::int64_t PragmaValue(Connection& db, const std::string& pragma) {
  Statement read(db, "PRAGMA " + pragma);
  return read.Step() ? read.Int(0) : 0;
}

bool HasColumns(Connection& db, const std::string& table,
                std::initializer_list<const char*> columns) {
  if (!HasTable(db, table)) return false;
  for (const char* column : columns) {
    if (!HasColumn(db, table, column)) return false;
  }
  return true;
}

// The tables of sssp 0.1.0 (schema 1), as tests/data/store/schema1.sqlite has them.
bool HasSchema1Tables(Connection& db) {
  return HasColumns(db, "studies",
                    {"study_id", "name", "definition", "definition_hash", "mode", "variables"}) &&
         HasColumns(db, "cases", {"study_id", "identity", "case_index", "inputs", "variables"}) &&
         HasColumns(db, "metrics", {"study_id", "identity", "name", "ordinal", "value"});
}

// The tables every schema-2 database has had since sssp 0.2.0 wrote the first.
bool HasSchema2Tables(Connection& db) {
  return HasColumns(db, "studies",
                    {"study_id", "name", "canonical_name", "table_name", "definition",
                     "definition_hash", "base_input", "engine_version"}) &&
         HasColumns(db, "metric_columns", {"study_id", "metric", "column_name"}) &&
         HasColumns(db, "writers", {"writer_id", "study_id", "host", "pid", "heartbeat_s"}) &&
         HasTable(db, "database_info");
}

std::string HexId(std::uint32_t id) {
  char text[16];
  std::snprintf(text, sizeof text, "0x%08X", id);
  return text;
}

// "a, b, c and 4 more": the tables a foreign file holds, for its message.
std::string SomeTables(Connection& db) {
  Statement select(db,
                   "SELECT name FROM sqlite_master WHERE type = 'table' AND name NOT LIKE"
                   " 'sqlite\\_%' ESCAPE '\\' ORDER BY name");
  std::vector<std::string> names;
  while (select.Step()) names.push_back(select.Text(0));
  if (names.empty()) return "no tables";
  constexpr size_t kShown = 5;
  std::string out = names.size() == 1 ? "the table " : "the tables ";
  for (size_t i = 0; i < names.size() && i < kShown; ++i) out += (i ? ", " : "") + names[i];
  if (names.size() > kShown) out += " and " + std::to_string(names.size() - kShown) + " more";
  return out;
}

}  // namespace

DatabaseIdentity IdentifyDatabase(Connection& db) {
  using Kind = DatabaseIdentity::Kind;
  DatabaseIdentity out;
  // Reading sqlite_master first tells a file that is not SQLite (or is
  // damaged) apart: SQLite opens such a file lazily.
  Statement count(db, "SELECT COUNT(*) FROM sqlite_master");
  count.Step();
  const bool holds_nothing = count.Int(0) == 0;
  const auto application_id = static_cast<std::uint32_t>(PragmaValue(db, "application_id"));
  const int user_version = static_cast<int>(PragmaValue(db, "user_version"));
  if (application_id == kResultsApplicationId) {
    out.kind = holds_nothing ? Kind::kNew : Kind::kOurs;
    out.has_application_id = true;
    out.schema_version = user_version != 0 ? user_version : HasSchema1Tables(db) ? 1 : 0;
    return out;
  }
  if (application_id != 0) {
    out.kind = Kind::kForeign;
    out.why_foreign = "its application_id is " + HexId(application_id) + ", not sssp's " +
                      HexId(kResultsApplicationId) + "; it holds " + SomeTables(db);
    return out;
  }
  if (holds_nothing && user_version == 0) return out;  // kNew
  // No application_id: ours only when written by sssp 0.2.0 or before, told by its schema.
  if (user_version == 0 && HasSchema1Tables(db)) {
    out.kind = Kind::kOurs;
    out.schema_version = 1;
    return out;
  }
  if (user_version >= 2 && HasSchema2Tables(db)) {
    out.kind = Kind::kOurs;
    out.schema_version = user_version;
    return out;
  }
  out.kind = Kind::kForeign;
  out.why_foreign =
      "it has no sssp application_id, and " + SomeTables(db) +
      (user_version != 0 ? " (user_version " + std::to_string(user_version) + ")" : std::string()) +
      ", not the schema of an sssp results database";
  return out;
}

DatabaseIdentity ProbeDatabase(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec) || std::filesystem::file_size(path, ec) == 0)
    return {};
  Connection probe(path, OpenMode::kProbe);
  return IdentifyDatabase(probe);
}

void RefuseForeign(const DatabaseIdentity& identity, const std::filesystem::path& path) {
  if (identity.kind != DatabaseIdentity::Kind::kForeign) return;
  throw StoreError(path.string() + ": not an sssp results database (" + identity.why_foreign +
                   "): sssp neither reads nor changes it; name a new file or an sssp results "
                   "database");
}

std::string StoredWriterVersion(Connection& db) {
  try {
    if (HasTable(db, "database_info")) {
      Statement s(db, "SELECT value FROM database_info WHERE key = 'written_by'");
      if (s.Step()) return "sssp " + s.Text(0);
    }
  } catch (const StoreError&) {
  }
  return "a newer sssp";
}

void RecordWriterVersion(Connection& db, std::string_view version) {
  Statement s(db, "INSERT OR REPLACE INTO database_info (key, value) VALUES ('written_by', ?1)");
  s.Bind(1, version).Run();
}

void CreateStudyTable(Connection& db, const std::string& table,
                      const std::vector<std::string>& variables) {
  std::string sql = "CREATE TABLE " + QuotedIdentifier(table) +
                    " (case_index INTEGER PRIMARY KEY, identity TEXT NOT NULL UNIQUE,"
                    " role TEXT, role_variable TEXT";
  for (const std::string& v : variables) sql += ", " + QuotedIdentifier(v) + " REAL";
  sql +=
      ", status TEXT NOT NULL DEFAULT 'pending', failure_code TEXT, failure_message TEXT,"
      " notes TEXT,"
      " iterations INTEGER, rhs_evaluations INTEGER, integration_steps INTEGER, wall_s REAL,"
      " inputs TEXT, claim INTEGER)";
  db.Exec(sql);
  // Status counts and the pending cursor; the one-at-a-time roles for sensitivity.
  db.Exec("CREATE INDEX " + QuotedIdentifier(table + "_by_status") + " ON " +
          QuotedIdentifier(table) + " (status, failure_code)");
  db.Exec("CREATE INDEX " + QuotedIdentifier(table + "_by_role") + " ON " +
          QuotedIdentifier(table) + " (role, role_variable) WHERE role IS NOT NULL");
}

std::string MetricColumnName(const std::string& metric, const std::set<std::string>& taken_lower) {
  std::string column = metric;
  if (taken_lower.count(LowerAscii(column))) column = "metric_" + metric;
  for (int n = 2; taken_lower.count(LowerAscii(column)); ++n)
    column = "metric_" + metric + "_" + std::to_string(n);
  return column;
}

void ResetForRerun(Connection& db, std::int64_t study_id, const std::string& table,
                   const std::string& engine_version) {
  std::string sql = "UPDATE " + QuotedIdentifier(table) +
                    " SET status = 'pending', failure_code = NULL, failure_message = NULL,"
                    " iterations = NULL, rhs_evaluations = NULL, integration_steps = NULL,"
                    " wall_s = NULL, claim = NULL";
  Statement metrics(db, "SELECT column_name FROM metric_columns WHERE study_id = ?1");
  metrics.Bind(1, study_id);
  while (metrics.Step()) sql += ", " + QuotedIdentifier(metrics.Text(0)) + " = NULL";
  db.Exec(sql);
  Statement update(db, "UPDATE studies SET engine_version = ?2 WHERE study_id = ?1");
  update.Bind(1, study_id).Bind(2, engine_version).Run();
}

bool HasColumn(Connection& db, const std::string& table, const std::string& column) {
  Statement s(db, "SELECT 1 FROM pragma_table_info(?1) WHERE name = ?2");
  s.Bind(1, table).Bind(2, column);
  return s.Step();
}

void EnsureOptimizerColumns(Connection& db, const std::string& table) {
  for (const char* column : {"optimizer_start", "optimizer_iteration"}) {
    if (!HasColumn(db, table, column))
      db.Exec("ALTER TABLE " + QuotedIdentifier(table) + " ADD COLUMN " + column + " INTEGER");
  }
}

bool ReadableAsIs(int stored_version) {
  // Schema 2 has schema 3's columns, or lacks only nullable ones its readers
  // read as NULL (HasColumn); the analysis tables are read where they exist.
  return stored_version == 0 || stored_version == 2 || stored_version == kResultsSchemaVersion;
}

std::string ConvertSchema1(Connection& db) {
  const std::string path = db.path().string();
  std::string backup = path + ".schema1.bak";
  for (int n = 2; std::filesystem::exists(backup); ++n)
    backup = path + ".schema1.bak." + std::to_string(n);
  {
    Statement vacuum(db, "VACUUM INTO ?1");
    vacuum.Bind(1, backup).Run();
  }
  // Outside the transaction: SQLite ignores PRAGMA foreign_keys inside one.
  // The old tables go while the new ones refer to `studies`.
  db.SetForeignKeys(false);
  {
    Transaction transaction(db);
    std::vector<std::string> views;
    {
      Statement s(db, "SELECT name FROM sqlite_master WHERE type = 'view' AND name LIKE 'study\\_%'"
                      " ESCAPE '\\'");
      while (s.Step()) views.push_back(s.Text(0));
    }
    for (const std::string& v : views) db.Exec("DROP VIEW " + QuotedIdentifier(v));
    db.Exec("ALTER TABLE studies RENAME TO schema1_studies");
    db.Exec(std::string(ResultsSchemaSql()));
    std::vector<std::int64_t> ids;
    {
      Statement s(db, "SELECT study_id FROM schema1_studies ORDER BY study_id");
      while (s.Step()) ids.push_back(s.Int(0));
    }
    std::set<std::string> canonical_taken;
    for (std::int64_t id : ids) ConvertStudy(db, id, canonical_taken);
    db.Exec("DROP TABLE metrics");
    db.Exec("DROP TABLE cases");
    db.Exec("DROP TABLE schema1_studies");
    db.Exec("PRAGMA user_version = " + std::to_string(kResultsSchemaVersion));
    Statement violations(db, "PRAGMA foreign_key_check");
    if (violations.Step()) {
      throw StoreError(path + ": converting from results schema 1 left a row of " +
                       violations.Text(0) + " without its study; the database is unchanged");
    }
    transaction.Commit();
  }
  db.SetForeignKeys(true);
  return "note: " + path + ": converted from results schema 1 to " +
         std::to_string(kResultsSchemaVersion) + "; the original is kept as " + backup;
}

namespace {

// The tables of schemas/results.sql as this sssp creates them: each name and
// its CREATE statement as SQLite stores it (sqlite_master.sql), read from
// the schema applied to a scratch in-memory database attached as `fresh`.
std::vector<std::pair<std::string, std::string>> FreshTables(Connection& db) {
  db.Exec("ATTACH DATABASE ':memory:' AS fresh");
  std::vector<std::pair<std::string, std::string>> tables;
  try {
    // Every statement of the schema is "CREATE TABLE IF NOT EXISTS name": made in `fresh`.
    std::string sql(ResultsSchemaSql());
    const std::string create = "CREATE TABLE IF NOT EXISTS ";
    for (size_t at = sql.find(create); at != std::string::npos;
         at = sql.find(create, at + create.size())) {
      sql.insert(at + create.size(), "fresh.");
    }
    db.Exec(sql);
    Statement select(db,
                     "SELECT name, sql FROM fresh.sqlite_master WHERE type = 'table'"
                     " ORDER BY rowid");
    while (select.Step()) tables.emplace_back(select.Text(0), select.Text(1));
  } catch (...) {
    db.Exec("DETACH DATABASE fresh");
    throw;
  }
  db.Exec("DETACH DATABASE fresh");
  return tables;
}

std::vector<std::string> ColumnNames(Connection& db, const std::string& table) {
  Statement select(db, "SELECT name FROM pragma_table_info(?1) ORDER BY cid");
  select.Bind(1, table);
  std::vector<std::string> names;
  while (select.Step()) names.push_back(select.Text(0));
  return names;
}

// Rebuilds `table` as schema 3 creates it (`fresh_sql`), keeping every row
// of the columns both have: a column schema 2 gained after its release sits
// where schema 3 has it, not last, and the stored CREATE statement is
// schema 3's own. Inside the caller's transaction, with foreign keys off and
// legacy_alter_table on (so that the rename leaves the other tables'
// REFERENCES studies (...) as they are).
void RebuildTable(Connection& db, const std::string& table, const std::string& fresh_sql) {
  const std::string old_table = table + "_schema2";
  const std::vector<std::string> old_columns = ColumnNames(db, table);
  db.Exec("ALTER TABLE " + QuotedIdentifier(table) + " RENAME TO " + QuotedIdentifier(old_table));
  db.Exec(fresh_sql);
  std::string common;
  for (const std::string& column : ColumnNames(db, table)) {
    if (std::find(old_columns.begin(), old_columns.end(), column) == old_columns.end()) continue;
    common += (common.empty() ? "" : ", ") + QuotedIdentifier(column);
  }
  if (!common.empty()) {
    db.Exec("INSERT INTO " + QuotedIdentifier(table) + " (" + common + ") SELECT " + common +
            " FROM " + QuotedIdentifier(old_table));
  }
  db.Exec("DROP TABLE " + QuotedIdentifier(old_table));
}

// Schema 2 -> 3: every table of schemas/results.sql whose stored CREATE
// statement is not schema 3's (columns added after sssp 0.2.0's release, the
// analysis tables as the analyses created them, an older comment) is
// rebuilt as schema 3 creates it; the missing ones are created. The study
// tables (study_<name>) are the same in both and are not touched. One
// transaction: a failure leaves the database as it was.
void MigrateSchema2(Connection& db) {
  const std::vector<std::pair<std::string, std::string>> fresh = FreshTables(db);
  // Outside the transaction: SQLite ignores both pragmas inside one.
  db.SetForeignKeys(false);
  db.Exec("PRAGMA legacy_alter_table = ON");
  try {
    Transaction transaction(db);
    for (const auto& [table, fresh_sql] : fresh) {
      std::optional<std::string> stored_sql;
      {
        // Finished before a rebuild: SQLite drops no table a statement still reads.
        Statement stored(db, "SELECT sql FROM sqlite_master WHERE type = 'table' AND name = ?1");
        stored.Bind(1, table);
        if (stored.Step()) stored_sql = stored.Text(0);
      }
      // A missing table is created by the schema below.
      if (stored_sql && *stored_sql != fresh_sql) RebuildTable(db, table, fresh_sql);
    }
    db.Exec(std::string(ResultsSchemaSql()));
    db.Exec("PRAGMA user_version = " + std::to_string(kResultsSchemaVersion));
    Statement violations(db, "PRAGMA foreign_key_check");
    if (violations.Step()) {
      throw StoreError(db.path().string() + ": migrating from results schema 2 left a row of " +
                       violations.Text(0) + " without its study; the database is unchanged");
    }
    transaction.Commit();
  } catch (...) {
    db.Exec("PRAGMA legacy_alter_table = OFF");
    db.SetForeignKeys(true);
    throw;
  }
  db.Exec("PRAGMA legacy_alter_table = OFF");
  db.SetForeignKeys(true);
}

}  // namespace

std::string MigrateSchema(Connection& db, int stored_version) {
  std::string note;
  if (stored_version == 1) note = ConvertSchema1(db);  // writes schema 3's tables itself
  if (stored_version == 2) MigrateSchema2(db);
  db.Exec(std::string(ResultsSchemaSql()));
  if (stored_version != kResultsSchemaVersion) {
    db.Exec("PRAGMA user_version = " + std::to_string(kResultsSchemaVersion));
  }
  return note;
}

}  // namespace sssp::sweep
