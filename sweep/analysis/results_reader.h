// Read access to the results database (schemas/results.sql) for the
// analysis commands: one study with the cases and columns an analysis needs,
// read with a cursor over the study's table, so that memory follows what the
// analysis shows, not the study's size. Reads work while a study writes (WAL).
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sweep/store/results_store.h"

namespace sssp::sweep {

/// One stored case as the analysis reads it.
struct StoredCase {
  std::string identity;
  std::int64_t case_index = 0;
  std::string role;           ///< "base", "minus", "plus", or "" outside one-at-a-time
  std::string role_variable;  ///< the variable a minus/plus case moves
  std::string status;         ///< "pending", "converged", "failed"
  std::string failure_code;
  std::map<std::string, double> variables;  ///< variable name -> value, in its unit
  /// metric name -> value; nullopt where the engine gave a non-finite number.
  std::map<std::string, std::optional<double>> metrics;
  bool converged() const { return status == "converged"; }
};

/// One stored study.
struct StoredStudy {
  std::int64_t study_id = 0;
  std::string name, mode, status;
  std::string design_type;             ///< the definition's design.type, e.g. "one_at_a_time"
  std::vector<std::string> variables;  ///< in study order
  std::vector<std::string> metrics;    ///< every stored metric name, in the engine's order
  std::vector<StoredCase> cases;       ///< the cases read, in case_index order
};

/// What to read of a study's cases.
struct StudySelection {
  bool roles_only = false;  ///< only one-at-a-time cases (base, minus, plus)
  /// Only these variables and metrics (empty: every one).
  std::vector<std::string> variables, metrics;
};

/// The study to analyse: `name` when given, else the only stored one. Empty
/// with *error set when it is absent or ambiguous.
std::string ResolveStudyName(ResultsStore& store, const std::string& name, std::string* error);

/// Loads one study with the selected cases and columns. nullopt with *error
/// set when there is no such study (a database fault throws StoreError).
std::optional<StoredStudy> LoadStudy(ResultsStore& store, const std::string& name,
                                     std::string* error, const StudySelection& selection = {});

}  // namespace sssp::sweep
