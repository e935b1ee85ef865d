// What MPI ranks send each other (docs/sweep.md §MPI).
//
// Rank 0 hands a worker a chunk of cases as their placements: each case's
// index, role and variable values, in bytes, from which the worker resolves
// the case's input itself (PlacedInput); no case travels as JSON, and no
// rank but rank 0 expands the study. A worker sends back its finished cases
// as JSON text in which every number reads back bit for bit; a non-finite
// metric (NaN, ±inf), which JSON cannot hold as a number, travels as the
// string "nan", "inf" or "-inf".
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sweep/store/results_store.h"
#include "sweep/study/expansion.h"

namespace sssp::sweep {

/// A message that is not what the Encode functions write.
class WireError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A chunk of cases for a worker: per case its index (8 bytes), role and role
/// variable (4 bytes each) and one double per study variable, in this
/// machine's byte order (every rank of a job runs the same sssp build). An
/// empty chunk says there are no more.
std::string EncodeChunk(const std::vector<CasePlacement>& cases);
/// The chunk EncodeChunk wrote for a study of `variables` variables; throws
/// WireError on anything else (a size that is no whole number of cases, a
/// role that is none of CaseRole's).
std::vector<CasePlacement> DecodeChunk(std::string_view bytes, size_t variables);

/// What an evaluating rank tells rank 0: the cases it finished since its
/// last report, and what it wants next.
struct WorkerReport {
  bool wants_chunk = false;  ///< asks for another chunk (exactly one reply comes)
  bool stopping = false;     ///< it was signalled: rank 0 should hand out no more
  bool done = false;         ///< its last report: nothing in flight, nothing more to ask
  int threads = 1;           ///< the threads it evaluates on (sizes its chunks)
  /// Each by its case_index; the identity is rank 0's to fill (the worker
  /// does not compute it).
  std::vector<CaseOutcome> outcomes;
};

std::string EncodeReport(const WorkerReport& report);

/// The report EncodeReport wrote; throws WireError on anything else.
WorkerReport DecodeReport(std::string_view text);

}  // namespace sssp::sweep
