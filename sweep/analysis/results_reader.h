// A whole stored study in memory, for the analyses of small studies (one-at-
// a-time derivatives, Sobol groups, the expectations of `sssp check`): a
// collector over the one streaming reader (sweep/store/study_reader.h). An
// analysis of a study of any size reads through StudyReader instead.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "sweep/store/results_store.h"
#include "sweep/store/study_reader.h"

namespace sssp::sweep {

/// One stored study: its header and the cases read, in case_index order.
struct StoredStudy : StudyHeader {
  std::vector<StoredCase> cases;
};

/// Loads one study with the selected cases and columns. nullopt with *error
/// set when there is no such study or the selection names a column it lacks
/// (a database fault throws StoreError).
std::optional<StoredStudy> LoadStudy(ResultsStore& store, const std::string& name,
                                     std::string* error, const StudySelection& selection = {});

}  // namespace sssp::sweep
