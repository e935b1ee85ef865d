// The studies a results database holds (the `studies` and `metric_columns`
// tables, docs/sweep.md): their names and tables, definitions, digests and
// metric columns, and what a stored study is read back as. The registry
// reads and writes rows it is given; deciding what a registration does is
// study_registration.h's, and making a study's rows is sweep/study's.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/case_input.h"
#include "sweep/store/sqlite.h"
#include "sweep/study/case_rows.h"
#include "sweep/study/shard.h"
#include "sweep/study/study.h"

namespace sssp::sweep {

class RunLease;

/// Counts and definition of one stored study (`sssp study status`).
struct StudyReport {
  std::string name, table, mode, status, created, updated, digest, definition;
  std::string engine_version, sssp_commit, build_type, compiler, host, started, finished;
  std::int64_t threads = 0, ranks = 0;
  Shard shard;                     ///< {1, 1}: the whole study
  std::string warm_start = "off";  ///< "base": a warm-started study
  std::int64_t total = 0, converged = 0, failed = 0, pending = 0;
  std::map<std::string, std::int64_t> failures;  ///< failure code -> cases
  bool writer_alive = false;  ///< a live process holds the study (status running)
};

/// The stored facts of one study that readers need.
struct StudyInfo {
  std::int64_t study_id = 0;
  std::string name, table, mode, status, definition, base_input, engine_version;
  Shard shard;                         ///< the cases this database holds; {1, 1}: the whole study
  std::string warm_start = "off";      ///< "base": a warm-started study (WarmStartModeName)
  std::vector<std::string> variables;  ///< = their column names, in study order
  /// metric -> column, in the engine's order.
  std::vector<std::pair<std::string, std::string>> metric_columns;
};

/// What registration compares a study with: its stored row.
struct StoredStudyRow {
  std::int64_t study_id = 0;
  std::string name, digest, variables, base_identity, engine_version, key, warm_start;
  std::string definition, base_input;
  Shard shard;  ///< {1, 1}: the whole study
};

class StudyRegistry {
 public:
  /// On a connection the caller keeps.
  explicit StudyRegistry(Connection& db) : db_(db) {}

  /// The canonical form of a study name: lower case, every character outside
  /// [a-z0-9] as '_'. Two names with one canonical form cannot share a database.
  static std::string CanonicalName(const std::string& study_name);
  /// "study_" + CanonicalName(name): the study's table.
  static std::string TableName(const std::string& study_name);

  std::vector<std::string> StudyNames();
  std::optional<StudyInfo> Info(const std::string& name);
  std::optional<StudyInfo> InfoById(std::int64_t study_id);
  /// The study's table (throws StoreError for no such study).
  std::string TableOf(std::int64_t study_id);
  /// Counts, definition and provenance; a study whose status is running
  /// with no live writer (`lease`) reads as interrupted.
  std::optional<StudyReport> Report(const std::string& name, RunLease& lease);
  /// The full input of one stored case (the base with the case's stored
  /// inputs applied). nullopt when there is no such case.
  std::optional<model::CaseInput> StoredCaseInput(const std::string& study_name,
                                                  std::int64_t case_index);

  // Registration's reads and writes, inside its transaction.

  /// The study stored under `canonical_name`, if any.
  std::optional<StoredStudyRow> FindByCanonicalName(const std::string& canonical_name);
  /// Inserts the study's row, without a digest yet; returns its study_id.
  std::int64_t InsertStudy(const StudyRecord& record, const std::string& engine_version,
                           const Shard& shard);
  /// Creates the study's table of cases (schema_migration.h), one REAL column a variable.
  void CreateCaseTable(const std::string& table, const std::vector<std::string>& variables);
  void SetDigest(std::int64_t study_id, const std::string& digest);
  void SetKey(std::int64_t study_id, const std::string& key);
  /// An extended study's new definition, digest and key.
  void SetDefinition(std::int64_t study_id, const StudyRecord& record, const std::string& digest);
  /// Inserts `rows` as pending cases from case_index *next on; a row whose
  /// identity is stored already is skipped, and takes no index unless
  /// `keep_positions` (a first registration keeps the design's position: a
  /// repeat leaves a gap). Returns the rows added.
  std::int64_t InsertPendingCases(const std::string& table,
                                  const std::vector<std::string>& variables,
                                  const std::vector<CaseRow>& rows, bool keep_positions,
                                  std::int64_t* next);
  /// Deletes the cases another shard holds; returns how many.
  std::int64_t DeleteOtherShards(const std::string& table, const Shard& shard);
  std::int64_t CaseCount(const std::string& table);
  /// One past the largest case_index (0 for none).
  std::int64_t NextCaseIndex(const std::string& table);

  /// A metric's new column: added to the study's table and recorded at
  /// `position` of metric_columns (inside the caller's transaction).
  void AddMetricColumn(const std::string& table, std::int64_t position, const std::string& metric,
                       const std::string& column);

 private:
  Connection& db_;
};

/// "INSERT OR IGNORE INTO "table" (fixed..., variables...) VALUES (?1, ...)":
/// a case row's insert, the fixed columns' parameters first (?1 on), then
/// one per variable in its order.
std::string InsertCaseRowSql(const std::string& table, const std::vector<std::string>& fixed,
                             const std::vector<std::string>& variables);

/// The value columns a statement on the study's table lists after its fixed
/// ones: ", " and the quoted column of each of `variables` (a variable's
/// column is its name), then of each of `metrics` in the order given, "NULL"
/// for a metric the study has no column of (no case has stored it).
std::string ValueColumnsSql(const StudyInfo& info, const std::vector<std::string>& variables,
                            const std::vector<std::string>& metrics);

/// The study as a database stored it: its definition (studies.definition)
/// with the stored base case (studies.base_input) inline in place of its
/// base file. Throws StoreError naming `db` and the study when either is not
/// JSON or the two are not a study.
Study ReadStoredStudy(const std::string& name, const std::string& definition,
                      const std::string& base_input, const std::filesystem::path& db);

/// True when `name` may be a variable (a column) of a study: it matches
/// [A-Za-z_][A-Za-z0-9_.(),]* (at most 64 characters), is not one of the
/// fixed column names and does not start with "metric_" (any case). Else
/// *why says what is wrong.
bool IsValidVariableName(const std::string& name, std::string* why);

}  // namespace sssp::sweep
