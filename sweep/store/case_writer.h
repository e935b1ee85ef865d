// The CaseSink of a results database: writes one study's finished cases into
// its table (study_<name>), adding a metric's column when the engine first
// reports it, in batched BEGIN IMMEDIATE transactions with one prepared
// UPDATE; each Commit() beats the run's heartbeat (run_lease.h).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "sweep/store/case_sink.h"
#include "sweep/store/run_lease.h"
#include "sweep/store/sqlite.h"
#include "sweep/store/study_registry.h"

namespace sssp::sweep {

class CaseWriter final : public CaseSink {
 public:
  /// Writes the cases of study `study_id` through `db`, which the caller
  /// keeps and does not use for anything else while a batch is open.
  /// `writer_id` (RunLease::StartRun; 0: none) beats at every Commit().
  CaseWriter(Connection& db, std::int64_t study_id, std::int64_t writer_id = 0);
  ~CaseWriter() override;
  CaseWriter(const CaseWriter&) = delete;
  CaseWriter& operator=(const CaseWriter&) = delete;

  /// Opens a batch now (Write opens one when none is), so that the caller's
  /// own statements on the connection commit or roll back with the batch's
  /// cases: the optimizer inserts a case's row in the batch that writes it.
  void Begin();
  void Write(const CaseOutcome& outcome) override;
  /// Without a batch and without a writer_id there is nothing to do.
  void Commit() override;
  void Rollback() noexcept override;
  std::int64_t committed_cases() const override { return committed_cases_; }
  std::int64_t already_stored() const override { return already_stored_; }

 private:
  struct Columns;
  /// The study's columns, read at the first Write, under the write lock, so
  /// that two runs never both add one.
  Columns& StudyColumns();
  /// Where each of `result`'s metrics goes, adding the columns it lacks.
  void PlaceMetrics(const synthesis::CaseResult& result);
  void AddMetricColumn(const std::string& metric);
  Statement& Update();

  Connection& db_;
  StudyRegistry registry_;
  RunLease lease_;
  std::int64_t study_id_ = 0;
  std::int64_t writer_id_ = 0;
  std::unique_ptr<Columns> columns_;
  std::optional<Transaction> batch_;
  std::int64_t in_batch_ = 0;
  std::int64_t committed_cases_ = 0;
  std::int64_t already_stored_ = 0;
};

}  // namespace sssp::sweep
