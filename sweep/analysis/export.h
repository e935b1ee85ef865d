// `sssp export`: one stored study streamed as CSV or JSON Lines, one record
// per case in case order, read with a cursor (memory does not grow with the
// study). Columns: case_index, identity, role, role_variable, the variables,
// status, failure_code, failure_message, the counters, then every metric at
// full precision (docs/exports.md).
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "sweep/store/results_store.h"

namespace sssp::sweep {

enum class ExportFormat { kCsv, kJsonLines };

/// Writes every case of study `name`; returns the number of records, or
/// nothing with `error` set when no study is named `name` (nothing is
/// written then). Throws StoreError (a database fault).
std::optional<std::int64_t> ExportStudy(ResultsStore& store, const std::string& name,
                                        ExportFormat format, std::ostream& out, std::string* error);

}  // namespace sssp::sweep
