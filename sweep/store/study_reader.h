// The one reader of a stored study (schemas/results.sql): its header (name,
// design, variables, levels, base case, metrics), then its cases one at a
// time through a cursor over the study's table, in case_index order. Memory
// follows one case, not the study's size, so every analysis command and the
// report read a million-case study as they read a small one. Reads work while
// a study writes (WAL): the cursor sees the rows committed when it started.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "sweep/store/case_status.h"

namespace sssp::sweep {

class ResultsStore;
class Statement;

/// One stored case as the analyses read it.
struct StoredCase {
  std::string identity;
  std::int64_t case_index = 0;
  CaseRole role = CaseRole::kNone;
  std::string role_variable;  ///< the variable a minus/plus/sample_ab case moves; "" for none
  CaseStatus status = CaseStatus::kPending;
  std::string failure_code;  ///< "" unless failed
  /// variable name -> value, in its unit (a NULL value is left out).
  std::map<std::string, double> variables;
  /// metric name -> value; nullopt where the engine gave a non-finite number.
  /// Empty for a pending case.
  std::map<std::string, std::optional<double>> metrics;
  /// The same values by position, for readers that aggregate many cases: one
  /// per StudyHeader::read_variables / read_metrics, as stored (nullopt for
  /// NULL). A pending case's metrics are NULL unless a rerun left old values:
  /// check the status before using them.
  std::vector<std::optional<double>> variable_values, metric_values;
  /// The columns an export writes beyond the analyses' (read when
  /// StudySelection::details), each nullopt where the database holds NULL.
  struct Details {
    std::optional<std::string> role, role_variable, failure_code, failure_message, notes;
    std::optional<std::int64_t> iterations, rhs_evaluations, integration_steps;
    std::optional<double> wall_s;
  } details;
  /// An optimizer's evaluation's start and iteration (read when
  /// StudySelection::optimizer); nullopt where NULL or the study's table has
  /// no such column (no optimizer has stored an evaluation in it).
  std::optional<std::int64_t> optimizer_start, optimizer_iteration;

  bool converged() const { return status == CaseStatus::kConverged; }
  bool failed() const { return status == CaseStatus::kFailed; }
};

/// What a study is, read once before its cases.
struct StudyHeader {
  std::int64_t study_id = 0;
  std::string name, mode, status;
  std::string design_type;             ///< the definition's design.type, e.g. "grid"
  std::vector<std::string> variables;  ///< every variable, in study order
  std::vector<std::string> metrics;    ///< every stored metric name, in the engine's order
  /// A grid's or zip's levels of each variable, ascending and distinct, in
  /// the variable's unit as the cases store them; empty for a sampled or
  /// one-at-a-time variable (no levels in its definition).
  std::map<std::string, std::vector<double>> levels;
  /// Each variable's value in the base case (the study's base deck).
  std::map<std::string, double> base_values;
  /// The columns the cursor reads (the selection's, in study / engine order).
  std::vector<std::string> read_variables, read_metrics;
  /// The table column of each of read_metrics (a metric named like a
  /// variable is stored as "metric_<name>"); "" for a metric of no column
  /// (StudySelection::unstored_metrics_missing), which read_metrics lists
  /// after the stored ones, in the selection's order.
  std::vector<std::string> read_metric_columns;

  bool HasVariable(const std::string& name) const;
  bool HasMetric(const std::string& name) const;
};

/// What to read of a study's cases. Empty lists select everything.
struct StudySelection {
  std::vector<std::string> variables, metrics;  ///< only these columns
  std::vector<CaseRole> roles;                  ///< only cases with one of these roles
  std::vector<CaseStatus> statuses;             ///< only cases with one of these statuses
  /// Also fill StoredCase::variables and ::metrics (by name). False: the
  /// value vectors alone, for long reads that index by position.
  bool named = true;
  bool details = false;  ///< also read StoredCase::details (the export's columns)
  /// Also read StoredCase::optimizer_start and ::optimizer_iteration.
  bool optimizer = false;
  /// A metric of `metrics` that no case has stored yet (the study has no
  /// column of it) reads as missing, nullopt in every case, instead of
  /// refusing the selection: an optimizer asks for its objective and
  /// constraints before its first evaluation. An analysis leaves it false, so
  /// that a misspelt metric is refused.
  bool unstored_metrics_missing = false;
};

/// A study's cases, one at a time. Open it, read header(), then call Next
/// until it returns false. Movable, not copyable; holds a statement on the
/// store's connection, so it must not outlive the store.
class StudyReader {
 public:
  /// Opens the study `name` with `selection`. nullopt with *error set when
  /// there is no such study or the selection names a variable or metric the
  /// study lacks (a metric only without unstored_metrics_missing; a database
  /// fault throws StoreError).
  static std::optional<StudyReader> Open(ResultsStore& store, const std::string& name,
                                         const StudySelection& selection, std::string* error);
  /// The header alone (no cursor).
  static std::optional<StudyHeader> ReadHeader(ResultsStore& store, const std::string& name,
                                               std::string* error);

  StudyReader(StudyReader&&) noexcept;
  StudyReader& operator=(StudyReader&&) noexcept;
  ~StudyReader();

  const StudyHeader& header() const { return header_; }
  /// The next selected case into `out` (its containers reused); false at the end.
  bool Next(StoredCase& out);

 private:
  StudyReader();
  StudyHeader header_;
  std::unique_ptr<Statement> select_;
  bool named_ = true, details_ = false, optimizer_ = false;
};

/// The study to analyse: `name` when given, else the only stored one. Empty
/// with *error set when it is absent or ambiguous.
std::string ResolveStudyName(ResultsStore& store, const std::string& name, std::string* error);

}  // namespace sssp::sweep
