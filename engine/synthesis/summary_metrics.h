// The synthesis result's summary quantities: what the summary sheet (original
// SUMOUT, MSC-13914 lines 387-729) derives from the final pass, and the same
// quantities as named metrics with units for the JSON result and the results
// database. Printing them is engine/report's job. docs/report.md.
#pragma once

#include <vector>

#include "engine/synthesis/case_evaluation.h"
#include "engine/synthesis/synthesis.h"

namespace sssp::synthesis {

/// The quantities the summary sheet (original SUMOUT) derives from the final
/// pass. Weights in lb, volumes in ft3, thrusts in lb, velocity in ft/s;
/// `orbiter_tw` is vacuum thrust over gross weight. docs/report.md.
struct SummaryQuantities {
  double booster_propellant_less_fpr = 0, orbiter_propellant_less_fpr = 0;
  double booster_fpr = 0, orbiter_fpr = 0;
  double booster_ascent_total = 0, orbiter_ascent_total = 0;
  double orbit_maneuver = 0, booster_total_propellant = 0, orbiter_total_propellant = 0;
  double booster_flyback_fuel = 0, orbiter_flyback_fuel = 0, payload = 0;
  double booster_structure = 0, orbiter_structure = 0;
  double booster_contingency = 0, orbiter_contingency = 0;
  double booster_other = 0, orbiter_other = 0;
  double booster_gross = 0, orbiter_gross = 0, vehicle_gross = 0;
  double orbiter_in_orbit = 0, booster_return = 0, orbiter_return = 0;
  double booster_entry = 0, orbiter_entry = 0, booster_landing = 0, orbiter_landing = 0;
  double booster_fuel_tank = 0, orbiter_fuel_tank = 0, booster_ox_tank = 0, orbiter_ox_tank = 0;
  double orbiter_cargo_volume = 0, booster_other_volume = 0, orbiter_other_volume = 0;
  double booster_volume = 0, orbiter_volume = 0;
  double orbiter_tw = 0;
  double booster_sl_thrust_per_engine = 0, orbiter_sl_thrust_per_engine = 0;
  double booster_vac_thrust_per_engine = 0, orbiter_vac_thrust_per_engine = 0;
  double orbiter_char_velocity = 0;
};

/// The sheet's quantities from the final pass (as SUMOUT forms them).
SummaryQuantities DeriveSummary(const SynthesisResult& result);

/// Every summary-sheet quantity as a metric whose name carries its unit
/// (`glow_lb`, `staging_q_psf`), in the sheet's order.
std::vector<Metric> SummaryMetrics(const SynthesisResult& result);
/// The same into *metrics, reusing the storage of the metrics (and of their
/// names) it holds: a vector filled by the last case allocates nothing.
void SummaryMetrics(const SynthesisResult& result, std::vector<Metric>* metrics);

}  // namespace sssp::synthesis
