// The optimizer's part of an optimize study's section of `sssp report`
// (docs/optimize.md, docs/report.md): the optimum with its constraints
// (value, margin, active, shadow price) and the objective's derivatives
// there, each start's end, each start's convergence (best feasible objective
// against iteration) and the optimum among every evaluated design.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "sweep/report/charts.h"
#include "sweep/store/results_store.h"

namespace sssp::sweep {

/// Appends the section of study `name` to `html` and its figures (ids
/// starting with `id_prefix`) to `figures`; nothing when the study has no
/// stored optimizer result.
void AddOptimizeSection(ResultsStore& store, const std::string& name, const std::string& id_prefix,
                        std::ostream& html, std::vector<Figure>& figures);

}  // namespace sssp::sweep
