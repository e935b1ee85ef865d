// What an optimize study keeps in the results database beside its cases
// (schemas/results.sql, docs/optimize.md): each evaluation is a row of the
// study's table with role `optimizer` and its `optimizer_start` and
// `optimizer_iteration`; the result (the optimum, each start's end, the
// constraints at the optimum) is one JSON document in `optimizer_results`.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sweep/store/case_status.h"
#include "sweep/store/results_store.h"
#include "sweep/store/sqlite.h"

namespace sssp::sweep {

/// One stored evaluation, with the metrics the optimizer asked for.
struct StoredEvaluation {
  std::int64_t case_index = 0;
  std::string identity;
  int start = -1, iteration = -1;  ///< -1: not recorded
  CaseStatus status = CaseStatus::kPending;
  std::string failure_code;
  std::vector<double> values;   ///< the study's variables
  std::vector<double> metrics;  ///< as asked for; NaN where NULL or not stored
};

/// Deletes the study's pending evaluations. The optimizer inserts a row and
/// writes its result in one transaction, so a pending one is what a merge
/// stopped between placing the shards' rows and copying their results left
/// (sweep/store/merge.h), possibly under another case_index than the start
/// that evaluates it again would write: it goes, and is evaluated anew.
void DeletePendingOptimizerCases(Connection& db, const std::string& table);

/// The evaluations (role optimizer) of the stored study `study`, read
/// through its StudyReader in case_index order, with `metrics` in the order
/// given (NaN where a metric has no column yet). nullopt with *error set
/// when there is no such study (a database fault throws StoreError).
std::optional<std::vector<StoredEvaluation>> ReadOptimizerEvaluations(
    ResultsStore& store, const std::string& study, const std::vector<std::string>& metrics,
    std::string* error);

/// Inserts a pending evaluation row (kept as it is when its identity is stored already);
/// true when a row was added.
bool InsertOptimizerCase(Connection& db, const std::string& table,
                         const std::vector<std::string>& variables, std::int64_t case_index,
                         const std::string& identity, const std::string& inputs,
                         const std::vector<double>& values, int start, int iteration);

/// Moves the evaluation at `case_index` with `identity` to `new_case_index`
/// with its `start` and `iteration` (the lowest that asked for it); true when
/// moved (false when no such row, or another row holds the new index).
bool ReattributeOptimizerCase(Connection& db, const std::string& table, std::int64_t case_index,
                              const std::string& identity, std::int64_t new_case_index, int start,
                              int iteration);

/// Moves every stored evaluation of `table` past the largest case_index, by
/// whole blocks of kOptimizerGenerationStride, so that a changed design's
/// evaluations (run with --extend) find their own case indices free; the
/// stored ones are still answered by identity.
void ShiftOptimizerCases(Connection& db, const std::string& table);

/// Replaces the study's stored result.
void StoreOptimizeResult(Connection& db, std::int64_t study_id,
                         const nlohmann::ordered_json& result);
/// The stored result; nullopt when none is (or the database predates the table).
std::optional<nlohmann::ordered_json> ReadOptimizeResult(Connection& db, std::int64_t study_id);

}  // namespace sssp::sweep
