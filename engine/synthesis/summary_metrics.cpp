#include "engine/synthesis/summary_metrics.h"

#include <cmath>
#include <iterator>
#include <utility>

namespace sssp::synthesis {

SummaryQuantities DeriveSummary(const SynthesisResult& r) {
  const auto& o = r.orbiter;
  const auto& b = r.booster;
  SummaryQuantities s;
  const double orbiter_secondary = o.secondary_fuel_lb + o.secondary_oxidizer_lb;  // WOP
  s.orbit_maneuver = orbiter_secondary;
  s.booster_propellant_less_fpr = b.ascent_propellant_lb;
  s.orbiter_propellant_less_fpr = o.ascent_propellant_lb - orbiter_secondary;
  s.booster_fpr = b.fuel_reserve_lb + b.oxidizer_reserve_lb;
  s.orbiter_fpr = o.fuel_reserve_lb + o.oxidizer_reserve_lb;
  s.booster_ascent_total = s.booster_propellant_less_fpr + s.booster_fpr;
  s.orbiter_ascent_total = s.orbiter_propellant_less_fpr + s.orbiter_fpr;
  s.booster_total_propellant = s.booster_ascent_total;
  s.orbiter_total_propellant = o.ascent_propellant_lb + s.orbiter_fpr;
  s.booster_flyback_fuel = std::abs(b.flyback_fuel_lb);
  s.orbiter_flyback_fuel = std::abs(o.flyback_fuel_lb);
  s.payload = o.payload_lb;
  s.booster_structure = b.dry_lb;
  s.orbiter_structure = o.dry_lb;
  s.booster_contingency = b.contingency_lb;
  s.orbiter_contingency = o.contingency_lb;
  // The booster's own weight: its gross less the orbiter it carries, WBOO =
  // WGROSS - WPASS (PRINTW 7621; WPASS = C(104) NPASS + C(105), the orbiter).
  // A booster cargo C(103) stays in it (and in OTHER).
  s.booster_gross = b.gross_weight_lb - b.passengers_lb;
  s.orbiter_gross = o.gross_weight_lb;
  // With solid strap-ons the vehicle total includes them (the original's omits
  // them while its liftoff T/W includes them: the original's SUMOUT).
  s.vehicle_gross = s.booster_gross + s.orbiter_gross + r.solid_weight_lb;
  s.booster_other = s.booster_gross - b.ascent_propellant_lb - s.booster_flyback_fuel - b.dry_lb -
                    s.booster_fpr - b.contingency_lb;
  s.orbiter_other = o.gross_weight_lb - o.ascent_propellant_lb - s.orbiter_flyback_fuel -
                    o.payload_lb - o.dry_lb - s.orbiter_fpr - o.contingency_lb;
  s.orbiter_in_orbit = o.phase_weight_lb[3];
  // The original's sheet shows the booster's W4 (after the orbiter leaves) on
  // the RETURN CONDITION line, not the WETURN of its weight statement.
  s.booster_return = b.phase_weight_lb[3];
  s.orbiter_return = o.phase_weight_lb[4];
  s.booster_entry = b.phase_weight_lb[5];
  s.orbiter_entry = o.phase_weight_lb[5];
  s.booster_landing = b.phase_weight_lb[6];
  s.orbiter_landing = o.phase_weight_lb[6];
  s.booster_fuel_tank = b.fuel_tank_volume_ft3;
  s.orbiter_fuel_tank = o.fuel_tank_volume_ft3;
  s.booster_ox_tank = b.oxidizer_tank_volume_ft3;
  s.orbiter_ox_tank = o.oxidizer_tank_volume_ft3;
  s.orbiter_cargo_volume = o.cargo_volume_ft3;
  s.booster_volume = b.body_volume_ft3;
  s.orbiter_volume = o.body_volume_ft3;
  s.booster_other_volume = b.body_volume_ft3 - b.fuel_tank_volume_ft3 - b.oxidizer_tank_volume_ft3;
  s.orbiter_other_volume =
      o.body_volume_ft3 - o.cargo_volume_ft3 - o.oxidizer_tank_volume_ft3 - o.fuel_tank_volume_ft3;
  s.orbiter_tw = o.total_vacuum_thrust_lb / o.gross_weight_lb;
  const auto& opt = r.options;
  const double n_o = o.inputs.NENGS, n_b = b.inputs.NENGS;
  s.orbiter_vac_thrust_per_engine = n_o > 0 ? o.total_vacuum_thrust_lb / n_o : 0.0;
  s.booster_vac_thrust_per_engine = n_b > 0 ? b.total_vacuum_thrust_lb / n_b : 0.0;
  s.orbiter_sl_thrust_per_engine = s.orbiter_vac_thrust_per_engine * opt.ISLO[2] / opt.IVACO[2];
  s.booster_sl_thrust_per_engine = s.booster_vac_thrust_per_engine * opt.ISLB[2] / opt.IVACB[2];
  s.orbiter_char_velocity = r.total_ideal_velocity_fps - r.booster_ideal_velocity_fps;
  return s;
}

std::vector<Metric> SummaryMetrics(const SynthesisResult& r) {
  std::vector<Metric> metrics;
  SummaryMetrics(r, &metrics);
  return metrics;
}

void SummaryMetrics(const SynthesisResult& r, std::vector<Metric>* metrics) {
  const SummaryQuantities s = DeriveSummary(r);
  // Names as literals, assigned over the names already there (a name's
  // storage is reused when it fits), in a vector of the right size.
  const std::pair<const char*, double> values[] = {
      {"glow_lb", r.glow_lb},
      {"vehicle_gross_lb", s.vehicle_gross},
      {"booster_gross_lb", s.booster_gross},
      {"orbiter_gross_lb", s.orbiter_gross},
      {"payload_lb", s.payload},
      {"booster_ascent_propellant_less_fpr_lb", s.booster_propellant_less_fpr},
      {"orbiter_ascent_propellant_less_fpr_lb", s.orbiter_propellant_less_fpr},
      {"booster_fpr_lb", s.booster_fpr},
      {"orbiter_fpr_lb", s.orbiter_fpr},
      {"orbiter_orbit_maneuver_propellant_lb", s.orbit_maneuver},
      {"booster_flyback_fuel_lb", s.booster_flyback_fuel},
      {"booster_structure_lb", s.booster_structure},
      {"orbiter_structure_lb", s.orbiter_structure},
      {"booster_contingency_lb", s.booster_contingency},
      {"orbiter_contingency_lb", s.orbiter_contingency},
      {"booster_other_lb", s.booster_other},
      {"orbiter_other_lb", s.orbiter_other},
      {"orbiter_in_orbit_lb", s.orbiter_in_orbit},
      {"booster_return_lb", s.booster_return},
      {"orbiter_return_lb", s.orbiter_return},
      {"booster_entry_lb", s.booster_entry},
      {"orbiter_entry_lb", s.orbiter_entry},
      {"booster_landing_lb", s.booster_landing},
      {"orbiter_landing_lb", s.orbiter_landing},
      {"booster_volume_ft3", s.booster_volume},
      {"orbiter_volume_ft3", s.orbiter_volume},
      {"booster_length_ft", r.booster.body_length_ft},
      {"orbiter_length_ft", r.orbiter.body_length_ft},
      {"booster_wing_area_ft2", r.booster.wing_area_ft2},
      {"orbiter_wing_area_ft2", r.orbiter.wing_area_ft2},
      {"booster_vacuum_thrust_lb", r.booster_vacuum_thrust_lb},
      {"orbiter_vacuum_thrust_lb", r.orbiter_vacuum_thrust_lb},
      {"liftoff_tw_sea_level", r.liftoff_tw_sea_level},
      {"orbiter_tw_vacuum", s.orbiter_tw},
      {"booster_mass_ratio", r.booster_mass_ratio},
      {"orbiter_mass_ratio", r.orbiter_mass_ratio},
      {"booster_char_velocity_fps", r.booster_ideal_velocity_fps},
      {"orbiter_char_velocity_fps", s.orbiter_char_velocity},
      {"total_char_velocity_fps", r.total_ideal_velocity_fps},
      {"max_q_psf", r.max_q_psf},
      {"staging_q_psf", r.staging.q_psf},
      {"staging_velocity_fps", r.staging.velocity_relative_fps},
      {"staging_altitude_ft", r.staging.altitude_ft},
      {"staging_flight_path_angle_deg", r.staging.flight_path_angle_relative_deg},
      {"injection_velocity_fps", r.injection.velocity_inertial_fps},
      {"injection_altitude_ft", r.injection.altitude_ft},
      {"injection_flight_path_angle_deg", r.injection.flight_path_angle_inertial_deg},
      {"injection_inclination_deg", r.injection.inclination_deg},
      {"flyback_range_nmi", r.flyback_range_nmi},
      {"booster_burn_time_s", r.booster_burn_time_s},
      {"orbiter_burn_time_s", r.orbiter_burn_time_s},
      {"synthesis_passes", static_cast<double>(r.passes.size())},
      {"stage_sizings", static_cast<double>(r.sizings)},
      {"trajectories_flown", static_cast<double>(r.trajectories)},
  };
  metrics->resize(std::size(values));
  for (size_t i = 0; i < std::size(values); ++i) {
    (*metrics)[i].name.assign(values[i].first);
    (*metrics)[i].value = values[i].second;
  }
}

}  // namespace sssp::synthesis
