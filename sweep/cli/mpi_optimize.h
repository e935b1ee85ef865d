// sssp-mpi's steps of an optimize study (docs/sweep.md §MPI, docs/optimize.md
// "Shards and MPI ranks"): the starts are the work. Rank 0 registers the
// study and evaluates every start's first point (which each start's penalty
// needs); each worker w of W runs the starts s with s mod W = w - 1 into a
// copy of rank 0's database, replaying what is stored; rank 0 takes every
// worker's evaluations back (each once, under the lowest start and
// iteration), replays every start, runs the post-optimal steps and stores
// the result: the rows and the optimum of one `sssp study run`.
#pragma once

#include "sweep/distributed/mpi_study.h"

namespace sssp::sweep {

/// The steps for a job of `ranks` ranks; `options` outlives them.
MpiDatabaseSteps OptimizeStepsOnRanks(const MpiStudyOptions& options, int ranks);

}  // namespace sssp::sweep
