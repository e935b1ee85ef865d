// The SQLite results database of studies (schemas/results.sql, docs/sweep.md).
// One ResultsStore owns one connection; during a run it belongs to the
// runner's writer thread alone. WAL mode lets readers (queries, reports)
// work while a study writes; results are committed in batched BEGIN
// IMMEDIATE transactions with prepared statements.
//
// A study keeps its base case once; each case is one row of the study's own
// table study_<canonical name> (created when the study is registered) with
// its variable values, the inputs where it differs from the base, its
// status, counters and one column per metric.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/synthesis/case_evaluation.h"
#include "sweep/store/run_lease.h"
#include "sweep/store/sqlite.h"
#include "sweep/study/expansion.h"
#include "sweep/study/shard.h"
#include "sweep/study/study.h"

namespace sssp::sweep {

/// The schema this sssp writes (PRAGMA user_version). 1 is the schema of
/// sssp 0.1.0 (a `cases` and a `metrics` table), converted on first open.
inline constexpr int kResultsSchemaVersion = 2;

/// PRAGMA application_id of every results database sssp writes: "SSSP" in
/// ASCII (0x53535350 = 1397969744; schemas/results.sql). A database with
/// another application_id, or none and not our schema, is another
/// application's: refused, never written.
inline constexpr std::uint32_t kResultsApplicationId = 0x53535350;

/// The schema text applied to every database (schemas/results.sql).
std::string_view ResultsSchemaSql();

/// What registering a study found.
enum class Registration {
  kNew,       ///< the study was not stored: it and all its cases are added as pending
  kSame,      ///< stored with the same digest: resume
  kExtended,  ///< stored with another digest and extend was asked: new cases added
  kRerun,     ///< stored by another engine version and rerun was asked: every case pending again
  kRefused,   ///< nothing changed: see message (exit 2)
};

struct RegisterOptions {
  bool extend = false;  ///< accept a changed design with the same variables and base
  bool rerun = false;   ///< accept another engine version: every case is evaluated again
  std::string engine_version;  ///< the version that will evaluate (Provenance::sssp_version)
  /// The cases this database holds: a shard (count > 1) registers only the
  /// placements whose index it holds; a stored study registered as another
  /// shard, or as the whole study, is refused. extend cannot be combined with it.
  Shard shard;
};

struct RegisterResult {
  Registration outcome = Registration::kNew;
  std::int64_t study_id = 0;
  std::string message;  ///< for kRefused: what differs and what to do
  /// Else, when non-empty: what the run should say before it starts (a
  /// --rerun that found every stored case from this engine already).
  std::string note;
  std::int64_t added_cases = 0;
  std::int64_t total_cases = 0;  ///< stored cases of the study after registration
};

/// One finished case as the writer stores it.
struct CaseOutcome {
  std::int64_t case_index = 0;
  std::string identity;
  synthesis::CaseResult result;
  double wall_s = 0.0;
};

/// Counts and definition of one stored study (`sssp study status`).
struct StudyReport {
  std::string name, table, mode, status, created, updated, digest, definition;
  std::string engine_version, sssp_commit, build_type, compiler, host, started, finished;
  std::int64_t threads = 0, ranks = 0;
  Shard shard;  ///< {1, 1}: the whole study
  std::string warm_start = "off";  ///< "base": a warm-started study
  std::int64_t total = 0, converged = 0, failed = 0, pending = 0;
  std::map<std::string, std::int64_t> failures;  ///< failure code -> cases
  bool writer_alive = false;  ///< a live process holds the study (status running)
};

/// The stored facts of one study that readers need.
struct StudyInfo {
  std::int64_t study_id = 0;
  std::string name, table, mode, status, definition, base_input, engine_version;
  Shard shard;  ///< the cases this database holds; {1, 1}: the whole study
  std::string warm_start = "off";      ///< "base": a warm-started study (WarmStartModeName)
  std::vector<std::string> variables;  ///< = their column names, in study order
  /// metric -> column, in the engine's order.
  std::vector<std::pair<std::string, std::string>> metric_columns;
};

class ResultsStore {
 public:
  /// Opens (creating when absent), converts a schema-1 database (after a
  /// backup copy `<file>.schema1.bak`), refuses a newer schema, applies the
  /// schema; WAL mode. Throws StoreError.
  explicit ResultsStore(const std::filesystem::path& path, int busy_timeout_ms = 10000);
  /// Opens an existing database for reading only (no schema change, no WAL
  /// switch; immutable in a read-only place, see Connection). A schema-1
  /// database is converted first where it can be written, else refused.
  static std::unique_ptr<ResultsStore> OpenReadOnly(const std::filesystem::path& path);
  ~ResultsStore();
  ResultsStore(const ResultsStore&) = delete;
  ResultsStore& operator=(const ResultsStore&) = delete;

  Connection& connection() { return *db_; }

  /// Stores the study and its cases as pending, or checks the stored one
  /// against it (digest, variables, base, engine version); see Registration.
  /// Streams through the expansion.
  RegisterResult RegisterStudy(const Study& study, const Expansion& expansion,
                               const RegisterOptions& options);

  /// The leases and claims of this database's studies (run_lease.h).
  RunLease& lease() { return lease_; }
  /// RunLease::StartRun; FinishRun rolls back an open batch first.
  std::int64_t StartRun(std::int64_t study_id, const Provenance& provenance) {
    return lease_.StartRun(study_id, provenance);
  }
  bool FinishRun(std::int64_t study_id, std::int64_t writer_id, bool ran_clean);

  std::int64_t PendingCount(std::int64_t study_id);
  /// The study's largest case_index (-1 when it has none), and the cases
  /// after a case_index: those an --extend registered since it was read.
  /// Both walk the case_index key only (cheap on a study of any size).
  std::int64_t LastCaseIndex(std::int64_t study_id);
  std::int64_t CasesAfter(std::int64_t study_id, std::int64_t case_index);

  /// Writes finished cases; they become visible to readers at Commit().
  void Begin();
  void Write(std::int64_t study_id, const CaseOutcome& outcome);
  /// Commits, refreshing the heartbeat of `writer_id` (0: none).
  void Commit(std::int64_t writer_id = 0);
  void Rollback();
  /// Cases committed by Commit() so far, and outcomes Write() found stored already.
  std::int64_t committed_cases() const { return committed_cases_; }
  std::int64_t already_stored() const { return already_stored_; }

  /// A merge has written the study: records its sources (merged_shards, one
  /// row per source, replaced on a later merge), sets the study's provenance
  /// to the first source's and its status to complete when no case is pending.
  struct MergedSource {
    std::string source;
    Shard shard;  ///< {1, 1}: a whole-study database
    std::int64_t cases = 0, copied = 0;
    StudyReport report;  ///< the source's study, for its provenance
  };
  void RecordMerge(std::int64_t study_id, const std::vector<MergedSource>& sources);

  std::vector<std::string> StudyNames();
  std::optional<StudyInfo> Info(const std::string& name);
  std::optional<StudyReport> Report(const std::string& name);

  /// The full input of one stored case as a JSON case (the base with the
  /// case's stored inputs applied). nullopt when there is no such case.
  std::optional<model::CaseInput> StoredCaseInput(const std::string& study_name,
                                                  std::int64_t case_index);

  /// The canonical form of a study name: lower case, every character outside
  /// [a-z0-9] as '_'. Two names with one canonical form cannot share a database.
  static std::string CanonicalName(const std::string& study_name);
  /// "study_" + CanonicalName(name): the study's table.
  static std::string TableName(const std::string& study_name);

 private:
  ResultsStore(std::unique_ptr<Connection> db, bool writable);
  void Open(bool writable);
  struct StudyWriter;
  std::optional<StudyInfo> InfoById(std::int64_t study_id);
  StudyWriter& WriterFor(std::int64_t study_id);
  /// The study's table, read now (throws StoreError for no such study).
  std::string TableOf(std::int64_t study_id);
  void AddMetricColumn(StudyWriter& w, const std::string& metric);
  /// Inserts every placement as a pending case (a repeated identity is
  /// skipped); *digest receives StudyDigest, computed on the way.
  std::int64_t InsertCases(const std::string& table, const Study& study,
                           const Expansion& expansion, std::int64_t first_index,
                           std::string* digest);

  std::unique_ptr<Connection> db_;
  std::map<std::int64_t, std::unique_ptr<StudyWriter>> writers_;
  RunLease lease_{*db_};
  std::optional<Transaction> batch_;  ///< the open batch of Begin()
  std::int64_t in_transaction_cases_ = 0;
  std::int64_t committed_cases_ = 0;
  std::int64_t already_stored_ = 0;
};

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
