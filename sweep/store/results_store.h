// The SQLite results database of studies (schemas/results.sql, docs/sweep.md):
// opening it (refusing another application's file or a newer schema,
// converting an old one, WAL mode) and the parts that work on its one
// connection, each with one job:
//   StudyRegistry (study_registry.h)    the studies: names, definitions, digests, metric columns
//   RegisterStudy (study_registration.h) storing a study and its pending cases, or checking it
//   RunLease (run_lease.h)              a run's lease, heartbeat and claims
//   CaseWriter (case_writer.h)          the CaseSink (case_sink.h) that writes finished cases
// ResultsStore owns the connection and keeps the registry and the lease on
// it; during a run the connection belongs to the runner's writer thread alone.
//
// A study keeps its base case once; each case is one row of the study's own
// table study_<canonical name> (created when the study is registered) with
// its variable values, the inputs where it differs from the base, its
// status, counters and one column per metric.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/model/case_input.h"
#include "sweep/store/case_sink.h"
#include "sweep/store/case_writer.h"
#include "sweep/store/results_schema.h"
#include "sweep/store/run_lease.h"
#include "sweep/store/sqlite.h"
#include "sweep/store/study_registration.h"
#include "sweep/store/study_registry.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"

namespace sssp::sweep {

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
  /// What opening the database did that its user should hear of (a schema 1
  /// conversion, ConvertSchema1), a line starting "note: "; empty when
  /// nothing. The program prints it; the store prints nothing.
  const std::string& open_note() const { return open_note_; }
  /// The studies it holds (study_registry.h).
  StudyRegistry& registry() { return registry_; }
  /// The leases and claims of its studies (run_lease.h).
  RunLease& lease() { return lease_; }

  /// Registers the study (study_registration.h), its rows made from
  /// `expansion` (sweep/study/case_rows.h), streaming through it.
  RegisterResult RegisterStudy(const Study& study, const Expansion& expansion,
                               const RegisterOptions& options);

  /// RunLease::StartRun and FinishRun. The run's CaseWriter (case_writer.h)
  /// must have no batch open when it finishes.
  std::int64_t StartRun(std::int64_t study_id, const Provenance& provenance) {
    return lease_.StartRun(study_id, provenance);
  }
  bool FinishRun(std::int64_t study_id, std::int64_t writer_id, bool ran_clean) {
    return lease_.FinishRun(study_id, writer_id, ran_clean);
  }
  std::int64_t PendingCount(std::int64_t study_id) { return lease_.PendingCount(study_id); }

  /// The registry's answers (StudyRegistry).
  std::vector<std::string> StudyNames() { return registry_.StudyNames(); }
  std::optional<StudyInfo> Info(const std::string& name) { return registry_.Info(name); }
  std::optional<StudyReport> Report(const std::string& name) {
    return registry_.Report(name, lease_);
  }
  std::optional<model::CaseInput> StoredCaseInput(const std::string& study_name,
                                                  std::int64_t case_index) {
    return registry_.StoredCaseInput(study_name, case_index);
  }
  static std::string CanonicalName(const std::string& study_name) {
    return StudyRegistry::CanonicalName(study_name);
  }
  static std::string TableName(const std::string& study_name) {
    return StudyRegistry::TableName(study_name);
  }

 private:
  ResultsStore(std::unique_ptr<Connection> db, bool writable);
  void Open(bool writable);

  std::unique_ptr<Connection> db_;
  StudyRegistry registry_{*db_};
  RunLease lease_{*db_};
  std::string open_note_;
};

}  // namespace sssp::sweep
