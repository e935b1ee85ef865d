// A run's lease on a study and its claims (the `writers` table and the
// `claim` column of a study table; docs/sweep.md): a run records itself as a
// writer, beats its heartbeat at every commit, claims the pending cases it
// evaluates a piece at a time, and releases what it did not store when it
// finishes. A writer whose heartbeat is older than kLeaseSeconds, or whose
// process is gone from this host, holds nothing: its claims are taken over.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sweep/store/sqlite.h"
#include "sweep/study/case_role.h"

namespace sssp::sweep {

/// A writer whose heartbeat is older than this holds nothing, on any host.
inline constexpr double kLeaseSeconds = 120.0;
/// How often a live run beats at least (a commit beats too): well inside the
/// lease, so that a run that is slow for a while never loses its cases.
inline constexpr double kHeartbeatSeconds = kLeaseSeconds / 12.0;

/// Who evaluates: recorded on the study row for each run.
struct Provenance {
  std::string sssp_version;  ///< also the engine version a study is checked against
  std::string sssp_commit, build_type, compiler, host;
  int threads = 0;
  int ranks = 1;
};

/// This process's provenance (version and build from the build, the host name).
Provenance CurrentProvenance(int threads, int ranks);

/// This machine's name as provenance and messages give it ("unknown" when
/// the system cannot say).
std::string HostName();

/// A pending case to evaluate, as stored.
struct PendingCase {
  std::int64_t case_index = 0;
  std::string identity;
  CaseRole role = CaseRole::kNone;
  int role_variable = -1;
  std::string inputs;  ///< JSON delta from the base ("" when none)
  /// One per study variable, in study order and its unit, as the study's
  /// table stores them (bit for bit the placement's, also for cases an
  /// --extend numbered after the first registration); nullopt where the
  /// table holds NULL. Empty for a case that was not read from a table.
  std::vector<std::optional<double>> values;
};

/// The leases and claims of a database's studies, on a connection it borrows.
class RunLease {
 public:
  explicit RunLease(Connection& db) : db_(db) {}

  /// Records a run of this process on the study (status running, the
  /// provenance, a writer row whose heartbeat is every commit). Returns the writer id.
  std::int64_t StartRun(std::int64_t study_id, const Provenance& provenance);
  /// Ends the run in one transaction: status complete when the run ended
  /// cleanly (`ran_clean`: not interrupted, no store error) and no case is
  /// pending, else running while another live run is on the study, else
  /// interrupted; finished time. Returns whether the study is complete.
  bool FinishRun(std::int64_t study_id, std::int64_t writer_id, bool ran_clean);
  /// Refreshes the heartbeat of `writer_id` (inside the caller's transaction).
  void Heartbeat(std::int64_t writer_id);

  /// Up to `max_cases` pending cases after `after_index`, in case_index order
  /// (a cursor in pieces: memory is bounded by the piece).
  std::vector<PendingCase> PendingCases(std::int64_t study_id, std::int64_t after_index,
                                        int max_cases);
  /// The same, claimed for `writer_id` in one transaction: cases claimed by
  /// another live writer are left to it, those of a dead one are taken over.
  /// Two runs on one study so split the work.
  std::vector<PendingCase> ClaimPending(std::int64_t study_id, std::int64_t writer_id,
                                        std::int64_t after_index, int max_cases);

  /// The study's pending cases.
  std::int64_t PendingCount(std::int64_t study_id);
  /// The study's largest case_index (-1 when it has none), and the cases
  /// after a case_index: those an --extend registered since it was read.
  /// Both walk the case_index key only (cheap on a study of any size).
  std::int64_t LastCaseIndex(std::int64_t study_id);
  std::int64_t CasesAfter(std::int64_t study_id, std::int64_t case_index);

  /// A live run holds the study; another run than `writer_id` does.
  bool WriterAlive(std::int64_t study_id);
  bool OtherWriterAlive(std::int64_t study_id, std::int64_t writer_id);
  /// The writer ids of the study's live runs.
  std::vector<std::int64_t> LiveWriters(std::int64_t study_id);

 private:
  /// The statement of `sql`, prepared at its first use and kept: the feed
  /// asks for a piece of cases many times with the same statements, and a
  /// prepare allocates more than the piece's rows. Returned reset, its
  /// bindings cleared.
  Statement& Prepared(const std::string& sql);

  Connection& db_;
  std::unique_ptr<Statement> heartbeat_;  ///< Heartbeat's, prepared once
  std::map<std::string, std::unique_ptr<Statement>, std::less<>> prepared_;  ///< by SQL text
  /// LiveWriters' statement text (whether the writers table has pid_start),
  /// read once: a database's schema is migrated before any lease reads it.
  std::string live_writers_sql_;
};

}  // namespace sssp::sweep
