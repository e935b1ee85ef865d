// Where finished cases go: the one interface the threaded runner
// (sweep/runner) and sssp-mpi's rank 0 (sweep/distributed) write their
// outcomes through. The store's CaseWriter (case_writer.h) is the sink of a
// results database; a test gives the runner a fake one.
#pragma once

#include <cstdint>
#include <string>

#include "engine/synthesis/case_evaluation.h"
#include "sweep/store/case_status.h"

namespace sssp::sweep {

/// One finished case as a sink stores it.
struct CaseOutcome {
  std::int64_t case_index = 0;
  std::string identity;
  synthesis::CaseResult result;
  double wall_s = 0.0;
};

/// The status an outcome is stored with: converged or failed (never pending).
inline CaseStatus OutcomeStatus(const CaseOutcome& outcome) {
  return outcome.result.succeeded() ? CaseStatus::kConverged : CaseStatus::kFailed;
}

/// Finished cases of one study's run, written in batches: what Write() takes
/// becomes visible (and counts as committed) at the next Commit(). A sink
/// belongs to one thread at a time.
class CaseSink {
 public:
  virtual ~CaseSink() = default;

  /// Adds one finished case to the open batch (opening one when none is).
  /// A case that is no longer pending where it is stored (another run
  /// stored it) is kept as it was and counted in already_stored().
  virtual void Write(const CaseOutcome& outcome) = 0;
  /// Commits the open batch, and refreshes the run's heartbeat (its lease):
  /// a Commit() without a Write() before it only beats. Throws StoreError;
  /// the batch is then rolled back.
  virtual void Commit() = 0;
  /// Drops the open batch, if any; never throws.
  virtual void Rollback() noexcept = 0;

  /// Cases Commit() has made stored so far.
  virtual std::int64_t committed_cases() const = 0;
  /// Outcomes Write() found stored already (by another run), kept as they were.
  virtual std::int64_t already_stored() const = 0;
};

}  // namespace sssp::sweep
