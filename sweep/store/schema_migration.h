// The results schema's versions (results_schema.h) and the migrations of
// older databases to this one: a schema-1 database (sssp 0.1.0: a `cases`
// table holding every case's whole input and a long `metrics` table) is
// converted in place after a backup copy beside it; a schema-2 one (sssp
// 0.2.0, and the columns it gained after its release) is migrated to schema 3
// in one transaction.
#pragma once

#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "sweep/store/sqlite.h"

namespace sssp::sweep {

/// ASCII lower case (SQLite compares identifiers so).
std::string LowerAscii(std::string text);

/// 0 for a file without tables (new), 1 for a schema-1 database, else its
/// PRAGMA user_version. A file that is not SQLite throws StoreError.
int StoredSchemaVersion(Connection& db);

/// What a database is to this sssp, told before anything is written to it.
struct DatabaseIdentity {
  enum class Kind {
    kNew,      ///< no file, an empty file, or an SQLite file holding nothing: ours to create
    kOurs,     ///< an sssp results database (of any schema version)
    kForeign,  ///< another application's database: never written
  };
  Kind kind = Kind::kNew;
  int schema_version = 0;           ///< kOurs: 1 for schema 1, else its user_version
  bool has_application_id = false;  ///< kOurs: carries kResultsApplicationId already
  std::string why_foreign;          ///< kForeign: what tells it apart, for the message
};

/// Ours by PRAGMA application_id (kResultsApplicationId), or, for the files
/// of sssp 0.2.0 and before, which carry none, by schema: schema 1 (user_version 0;
/// `studies`, `cases`, `metrics`) or schema 2 (user_version 2; `studies` with
/// our columns, `metric_columns`, `writers`, `database_info`). A file that is
/// not SQLite throws StoreError.
DatabaseIdentity IdentifyDatabase(Connection& db);
/// IdentifyDatabase of the file at `path` on a connection of its own that
/// changes nothing, makes no -wal or -shm and is closed on return
/// (OpenMode::kProbe); kNew when there is no file or it is empty.
DatabaseIdentity ProbeDatabase(const std::filesystem::path& path);
/// Throws StoreError for a foreign database, naming the file and what tells it apart.
void RefuseForeign(const DatabaseIdentity& identity, const std::filesystem::path& path);
/// "sssp X" as database_info records it, or "a newer sssp" where it does not.
std::string StoredWriterVersion(Connection& db);
void RecordWriterVersion(Connection& db, std::string_view version);

/// The fixed columns of a study table, in lower case; no variable takes these names.
const std::vector<std::string>& StudyTableFixedColumns();

/// Creates a study's table (docs/sweep.md) with one REAL column per variable.
void CreateStudyTable(Connection& db, const std::string& table,
                      const std::vector<std::string>& variables);
/// The column a metric takes: its name, or metric_<name> where that is taken
/// (compared in lower case, as SQLite compares column names).
std::string MetricColumnName(const std::string& metric, const std::set<std::string>& taken_lower);
/// Every case of the study pending again, its outcome cleared, under `engine_version`.
void ResetForRerun(Connection& db, std::int64_t study_id, const std::string& table,
                   const std::string& engine_version);

/// Brings a database of ours, written with results schema `stored_version`
/// (StoredSchemaVersion; 0 for a new one), to kResultsSchemaVersion, on a
/// connection open for writing outside any transaction: schema 1 is converted
/// (ConvertSchema1), schema 2 migrated in one transaction (every table of
/// schemas/results.sql whose CREATE statement is not schema 3's is rebuilt as
/// schema 3 creates it, its rows kept; the study tables are the same in
/// both), and the schema is applied. Returns what its user should hear of
/// ("note: FILE: converted from results schema 1 ..."), empty when nothing:
/// the program prints it (ResultsStore::open_note).
std::string MigrateSchema(Connection& db, int stored_version);
/// Whether a database of `stored_version` is read, without migrating it, by
/// a read-only command: a new one, schema 2 and this schema.
bool ReadableAsIs(int stored_version);
/// The canonical form of a study name, which names its table: lower case,
/// every character outside [a-z0-9] as '_'. Two names with one canonical form
/// cannot share a database.
std::string CanonicalStudyName(const std::string& study_name);
/// Whether `table` has `column` (a read-only database of sssp 0.2.0 may lack one).
bool HasColumn(Connection& db, const std::string& table, const std::string& column);
/// Gives a study's table the optimizer's columns (optimizer_start,
/// optimizer_iteration; docs/optimize.md) when it lacks them: the optimizer
/// before its first evaluation, and a merge of an optimize study's shards.
void EnsureOptimizerColumns(Connection& db, const std::string& table);

/// Converts a schema-1 database in place; first writes `<file>.schema1.bak`
/// (or .schema1.bak.2, ...) and says so on stderr. Leaves user_version to the caller.
std::string ConvertSchema1(Connection& db);

}  // namespace sssp::sweep
