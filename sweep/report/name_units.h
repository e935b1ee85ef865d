// The unit a result's name carries: the metrics and the study columns name
// their unit at their end ("glow_lb", "staging_q_psf", "orbiter_isp_vac_s";
// engine/synthesis/case_evaluation.h, Metric). The report's axis labels and
// the Python module's units (docs/python.md) read it from the one table of
// suffixes (sweep/report/charts.cpp).
#pragma once

#include <string>

namespace sssp::sweep {

/// The unit `name` ends in ("glow_lb" -> "lb", "max_q_psf" -> "psf",
/// "booster_flow_lb_s" -> "lb/s"), "-" when it ends in none (dimensionless:
/// "liftoff_tw"). A manual parameter's name ("orbiter.C(103)") carries no
/// unit: "as input".
std::string UnitOfName(const std::string& name);

}  // namespace sssp::sweep
