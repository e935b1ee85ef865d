// `sssp study run` and `sssp study status` of an optimize study
// (docs/optimize.md): the run registers the study, runs or resumes NLopt's
// starts into the store and prints the optimum, every constraint's value,
// margin and whether it is active, and the evaluations used; the status
// prints the stored result. Exit codes as `sssp study run`'s: 0 an optimum
// was found; 2 bad input (the design, a metric no case reports, a changed
// design without --extend); 3 no start found a feasible point; 4
// interrupted (rerun to resume); 5 the database.
#pragma once

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "sweep/optimize/optimize_design.h"
#include "sweep/optimize/optimizer.h"
#include "sweep/runner/study_runner.h"
#include "sweep/store/results_store.h"
#include "sweep/study/study.h"

namespace sssp::sweep {

/// Runs the optimize study `study` (read from `file`) into `db`. `options`
/// and `registration` as `sssp study run` builds them for any study.
int RunOptimizeStudy(const Study& study, const std::string& file, const std::string& db,
                     const RunOptions& options, const RegisterOptions& registration);

/// The case_index of the stored optimum of study `name`; nullopt, with the
/// reason in *error, when the study has no stored optimum (not an optimize
/// study, not finished, or no feasible point).
std::optional<std::int64_t> StoredOptimumCase(ResultsStore& store, const std::string& name,
                                              std::string* error);

/// Prints the stored optimization result of study `name`, when it has one.
void PrintOptimizeStatus(ResultsStore& store, const std::string& name, std::ostream& out);

/// Whether the registered optimize study may run with this design: the
/// stored design, or (registration.extend) a changed one, which it stores,
/// moving the stored evaluations up a block (ShiftOptimizerCases). False,
/// after the error on standard error, for a changed design without --extend.
/// (sssp-mpi registers an optimize study through it too.)
bool AcceptOptimizeDesign(ResultsStore& store, const Study& study, const std::string& file,
                          const RegisterResult& registered, const RegisterOptions& registration);

/// Prints a whole run's result (or its error) as `sssp study run` does and
/// returns its exit code (sssp-mpi's rank 0 reports through it too).
int ReportOptimizeResult(const Study& study, const OptimizeDesign& design, const std::string& file,
                         const std::string& db, const OptimizeResult& result);

}  // namespace sssp::sweep
