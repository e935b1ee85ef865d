// Stage sizing: WTSCH's equations and SOLVE's closure (see stage_sizing.h and
// docs/weights.md for every formula and its source line).
#include "engine/weights/stage_sizing.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "engine/model/format.h"

namespace sssp::weights {
namespace {

using model::FormatNumber;

/// WTSCH's degrees-to-radians divisor RTOD (6548): 57.3, not 180/π.
constexpr double kRtod = 57.3;
/// Standard gravity of the ΔV -> mass-ratio conversion (WTSCH 6563).
constexpr double kG0_ftps2 = 32.174;
/// JP-4 density of the gallon count (WTSCH 7187): lb/gal.
constexpr double kJp4_lb_per_gal = 6.5;
/// SOLVE's convergence bound on the body volume change (6399): ft^3.
constexpr double kBodyVolumeTolerance_ft3 = 5.0;
/// SOLVE's iteration cap: it stops after the 16th trial (ITER > 15, 6400).
constexpr int kMaxSolveIterations = 16;
/// SOLVE's blowup bounds on a trial gross weight, times the first estimate (6372-6373).
constexpr double kBlowupHigh = 2.5, kBlowupLow = 0.4;
/// SOLVE's clamp of the secant gain (6402-6403).
constexpr double kGainMax = 5.0, kGainMin = 2.0;
/// WTSCH's stop on an absurd stage (7372-7373): lb.
constexpr double kOrbiterGrossLimit_lb = 1.0e7, kBoosterGrossLimit_lb = 2.0e7;
/// WTSCH's body-volume sum iteration ends when successive sums agree to 2 ft^3
/// (6866); the original has no cap, we stop after this many sums.
constexpr int kMaxBodyVolumeSums = 500;
constexpr double kBodyVolumeSumTolerance_ft3 = 2.0;

/// c * x^e, zero when the coefficient is zero (so that an unused term never
/// turns a negative or zero base into NaN).
double Term(double c, double x, double e) { return c == 0.0 ? 0.0 : c * std::pow(x, e); }

double Get(const model::ParameterSet& set, const char* name) { return set.Get(name); }

// Elements 1..N of the array `name`, by one look-up of the name.
template <std::size_t N>
void ReadArray(const model::ParameterSet& set, const char* name, std::array<double, N>* out) {
  const std::span<const double> values = set.Values(name);
  if (values.size() < N) {
    throw std::out_of_range(std::string("$DATA3 array ") + name + " has fewer than " +
                            std::to_string(N) + " elements");
  }
  std::copy_n(values.begin(), N, out->begin());
}

}  // namespace

const char* SizingFailureName(SizingFailure failure) {
  switch (failure) {
    case SizingFailure::kNone:
      return "none";
    case SizingFailure::kNotConverged:
      return "not_converged";
    case SizingFailure::kBlowup:
      return "blowup";
    case SizingFailure::kGrossWeightLimit:
      return "gross_weight_limit";
    case SizingFailure::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

StageInputs ReadStageInputs(const model::ParameterSet& data3) {
  StageInputs in;
  ReadArray(data3, "C", &in.C);
  ReadArray(data3, "K", &in.K);
  ReadArray(data3, "CFUEL", &in.CFUEL);
  ReadArray(data3, "ISP", &in.ISP);
  ReadArray(data3, "MR", &in.MR);
  in.ANENGS = Get(data3, "ANENGS");
  in.ANTANK = Get(data3, "ANTANK");
  in.ASRATO = Get(data3, "ASRATO");
  in.ASWEEP_deg = Get(data3, "ASWEEP");
  in.CBBODY = Get(data3, "CBBODY");
  in.CHBODY = Get(data3, "CHBODY");
  in.CLBODY = Get(data3, "CLBODY");
  in.CSBODY = Get(data3, "CSBODY");
  in.CSFAIR = Get(data3, "CSFAIR");
  in.CSFUTK = Get(data3, "CSFUTK");
  in.CSHORZ = Get(data3, "CSHORZ");
  in.CSOXTK = Get(data3, "CSOXTK");
  in.CSPLAN = Get(data3, "CSPLAN");
  in.CSVERT = Get(data3, "CSVERT");
  in.CSWING_ft2 = Get(data3, "CSWING");
  in.CTHRST = Get(data3, "CTHRST");
  in.CTHST2 = Get(data3, "CTHST2");
  in.FXWOVS_psf = Get(data3, "FXWOVS");
  in.ITPS = static_cast<int>(Get(data3, "ITPS"));
  in.LF = Get(data3, "LF");
  in.NCREW = Get(data3, "NCREW");
  in.NENGS = Get(data3, "NENGS");
  in.NPASS = Get(data3, "NPASS");
  in.NWL = static_cast<int>(Get(data3, "NWL"));
  in.PCHAM_psia = Get(data3, "PCHAM");
  in.Q_psf = Get(data3, "Q");
  in.RHOFU = Get(data3, "RHOFU");
  in.RHOFU2 = Get(data3, "RHOFU2");
  in.RHOX = Get(data3, "RHOX");
  in.RHOX2 = Get(data3, "RHOX2");
  in.TOL_lb = Get(data3, "TOL");
  in.TOVERC = Get(data3, "TOVERC");
  in.TPRATO = Get(data3, "TPRATO");
  in.VBODY_ft3 = Get(data3, "VBODY");
  in.WGROSS_lb = Get(data3, "WGROSS");

  // STORE (5272-5283): areas and lengths input above a threshold become coefficients.
  const double swing = in.CSWING_ft2;
  if (in.CSHORZ > 20.0 && swing != 0.0) in.CSHORZ /= swing;
  if (in.VBODY_ft3 > 0.0) {
    const double inv_v23 = 1.0 / std::pow(in.VBODY_ft3, 0.666667);
    if (in.CSBODY > 20.0) in.CSBODY *= inv_v23;
    if (in.CSPLAN > 20.0) in.CSPLAN *= inv_v23;
    if (in.CSVERT > 5.0) in.CSVERT *= inv_v23;
    if (in.CSFAIR > 20.0 && in.CSBODY != 0.0) in.CSFAIR /= in.CSBODY / inv_v23;
    const double inv_v13 = std::sqrt(inv_v23);
    if (in.CBBODY > 5.0) in.CBBODY *= inv_v13;
    if (in.CHBODY > 5.0) in.CHBODY *= inv_v13;
    if (in.CLBODY > 20.0) in.CLBODY *= inv_v13;
  }
  // WTSCH 6556-6566: O/F to fuel fraction, ΔV to mass ratio, 0 to 1.
  for (std::size_t i = 0; i < 6; ++i) {
    if (in.CFUEL[i] >= 1.0) in.CFUEL[i] = 1.0 / (in.CFUEL[i] + 1.0);
    if (in.ISP[i] != 0.0 && in.MR[i] > 15.0) in.MR[i] = std::exp(in.MR[i] / kG0_ftps2 / in.ISP[i]);
    if (in.MR[i] == 0.0) in.MR[i] = 1.0;
  }
  if (in.TOL_lb < 1.0 || in.TOL_lb > 100.0) in.TOL_lb = 5.0;  // SOLVE 6369
  if (in.NWL <= 0 || in.NWL >= 8) in.NWL = 6;                 // WTSCH 6884
  if (in.ITPS < 1 || in.ITPS > 8) in.ITPS = 1;                // WTSCH 6968
  return in;
}

std::string ValidateStageInputs(const StageInputs& in, StageRole role) {
  auto finite = [](double x) { return std::isfinite(x); };
  for (int i = 1; i <= 300; ++i)
    if (!finite(in.c(i))) return "C(" + std::to_string(i) + ") is not a finite number";
  for (int i = 1; i <= 30; ++i)
    if (!finite(in.k(i))) return "K(" + std::to_string(i) + ") is not a finite number";
  if (!finite(in.WGROSS_lb) || in.WGROSS_lb <= 0.0)
    return "WGROSS (the first gross weight estimate) must be positive, got " +
           FormatNumber(in.WGROSS_lb);
  if (!finite(in.VBODY_ft3)) return "VBODY is not a finite number";
  for (int i = 0; i < 6; ++i) {
    if (!finite(in.MR[static_cast<std::size_t>(i)]) || in.MR[static_cast<std::size_t>(i)] < 1.0)
      return "MR(" + std::to_string(i + 1) +
             ") must be a mass ratio >= 1 (or a delta-V > 15 ft/s"
             " with its ISP), got " +
             FormatNumber(in.MR[static_cast<std::size_t>(i)]);
    if (!finite(in.CFUEL[static_cast<std::size_t>(i)]) || in.CFUEL[static_cast<std::size_t>(i)] < 0)
      return "CFUEL(" + std::to_string(i + 1) + ") must be a fuel fraction or an O/F ratio >= 0";
  }
  if (in.c(109) > 1.0 || in.c(111) > 1.0)
    return "C(109) and C(111), the trapped fractions, must not exceed 1";
  if (in.c(214) == -1.0) return "C(214), the flyback mass ratio minus 1, must not be -1";
  if (role == StageRole::kBooster && in.c(105) < 0.0)
    return "C(105), the booster payload (orbiter gross weight), must not be negative";
  return {};
}

StageSizing EvaluateStage(const StageInputs& in, StageRole role, double trial_gross_lb,
                          double body_volume_ft3, SizingState& st) {
  StageSizing r;
  r.role = role;
  const auto c = [&in](int i) { return in.c(i); };
  const auto k = [&in](int i) { return in.k(i); };
  const bool booster = role == StageRole::kBooster;
  auto& W = r.phase_weight_lb;
  auto& jet = r.jettison_lb;
  auto& fuel = r.fuel_lb;
  auto& ox = r.oxidizer_lb;

  // --- propellant and the weight chain (WTSCH 6546-6770) ---
  double wto = trial_gross_lb;  // WTO enters as the trial gross weight
  r.preignition_lb = c(134);
  W[0] = trial_gross_lb - r.preignition_lb;
  jet[2] = booster ? c(105) + c(78) : st.frost_lb;
  jet[3] = st.trapped_fuel_lb + st.trapped_oxidizer_lb + st.trapped_service_lb +
           st.thrust_decay_lb + st.fuel_reserve_lb + st.oxidizer_reserve_lb;
  jet[4] = st.acs_propellant_lb + st.fuel_vented_lb + st.oxidizer_vented_lb +
           st.power_propellant_lb + st.pressurant_gas_lb + st.acs_reserve_lb + st.power_reserve_lb;
  double main_fuel = 0, main_ox = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double mr = in.MR[i];
    double burned = W[i] * (mr - 1.0) / mr;
    fuel[i] = burned * in.CFUEL[i];
    ox[i] = burned - fuel[i];
    if (i == 0) {  // thrust build-up propellant
      fuel[i] += c(132);
      ox[i] += c(133);
      burned = fuel[i] + ox[i];
    }
    if (i == 3) break;  // phase 4 (reserves) is booked in the reserves, not the chain
    W[i + 1] = W[i] - burned - jet[i];
    main_fuel += fuel[i];
    main_ox += ox[i];
  }
  W[4] = W[3] - jet[3];
  r.total_vacuum_thrust_lb = in.CTHRST * W[2] + c(129) * in.NENGS + c(232);
  const double T = r.total_vacuum_thrust_lb;
  r.secondary_thrust_lb = W[3] * in.CTHST2 + c(158);
  r.acs_propellant_lb = c(173) * wto + c(174) * W[3] + c(175);
  r.power_propellant_lb = c(38) * st.entry_weight_lb + c(127);
  r.service_losses_lb = c(130) * T + c(131);
  r.fuel_reserve_lb = c(115) * fuel[2] + c(116) + fuel[3];
  r.oxidizer_reserve_lb = c(117) * ox[2] + c(118) + ox[3];
  r.acs_reserve_lb = c(172) * r.acs_propellant_lb + c(73);
  r.power_reserve_lb = c(119) * r.power_propellant_lb + c(120);
  r.service_reserve_lb = c(121) * r.service_losses_lb + c(122);
  r.reserves_lb = r.fuel_reserve_lb + r.oxidizer_reserve_lb + r.acs_reserve_lb +
                  r.power_reserve_lb + r.service_reserve_lb;
  // Secondary propulsion on W4 (MR(5)); MR is never 0 after preprocessing.
  const double secondary = W[3] * (in.MR[4] - 1.0) / in.MR[4];
  r.secondary_fuel_lb = secondary * in.CFUEL[4];
  r.secondary_oxidizer_lb = secondary * (1.0 - in.CFUEL[4]);
  fuel[4] = r.secondary_fuel_lb;
  ox[4] = r.secondary_oxidizer_lb;
  // Main tank loads: usable + reserves over (1 - trapped fraction), then vented, trapped, decay.
  double fuel_total = c(109) != 1.0 ? (main_fuel + r.fuel_reserve_lb + c(110)) / (1.0 - c(109)) : 0;
  double ox_total = c(111) != 1.0 ? (main_ox + r.oxidizer_reserve_lb + c(112)) / (1.0 - c(111)) : 0;
  double wp = fuel_total + ox_total;
  r.fuel_vented_lb = c(123) * fuel_total + c(229) * wp + c(124);
  r.oxidizer_vented_lb = c(125) * ox_total + c(230) * wp + c(126);
  fuel_total += r.fuel_vented_lb;
  ox_total += r.oxidizer_vented_lb;
  wp = fuel_total + ox_total;
  r.usable_propellant_lb = wp;
  r.trapped_fuel_lb = c(109) * fuel_total + c(225) * wp + c(226) * T + c(110);
  r.trapped_oxidizer_lb = c(111) * ox_total + c(227) * wp + c(228) * T + c(112);
  r.thrust_decay_lb = c(166) * T + c(167);
  r.thrust_decay_fuel_lb = r.thrust_decay_lb * in.CFUEL[2];
  r.thrust_decay_oxidizer_lb = r.thrust_decay_lb - r.thrust_decay_fuel_lb;
  fuel_total += r.trapped_fuel_lb + r.thrust_decay_fuel_lb;
  ox_total += r.trapped_oxidizer_lb + r.thrust_decay_oxidizer_lb;
  r.fuel_loaded_lb = fuel_total;
  r.oxidizer_loaded_lb = ox_total;
  r.pressurant_gas_lb =
      c(106) * st.fuel_tank_volume_ft3 + c(107) * st.oxidizer_tank_volume_ft3 + c(108);
  r.trapped_service_lb = c(113) * W[0] + c(114);
  r.frost_lb = c(78);
  W[5] = W[4] - fuel[4] - ox[4] - jet[4];
  r.flyback_fuel_lb = c(215) + c(214) / (1.0 + c(214)) * W[5];
  if (in.RHOFU != 0.0 && W[5] != 0.0 && (c(212) != 0.0 || c(213) != 0.0)) {
    st.flyback_tank_volume_ft3 = r.flyback_fuel_lb / in.RHOFU;
    st.flyback_tank_volume_set = true;
  }
  const double k28 = st.flyback_tank_volume_set ? st.flyback_tank_volume_ft3 : k(28);
  W[6] = W[5] - r.flyback_fuel_lb;
  wto = W[0] - fuel[0] - ox[0];
  r.main_fuel_lb = main_fuel;
  r.main_oxidizer_lb = main_ox;
  r.ascent_propellant_lb = main_fuel + main_ox + r.secondary_fuel_lb + r.secondary_oxidizer_lb;
  r.residuals_lb =
      r.trapped_fuel_lb + r.trapped_oxidizer_lb + r.pressurant_gas_lb + r.trapped_service_lb;
  r.in_flight_losses_lb = r.fuel_vented_lb + r.oxidizer_vented_lb + r.acs_propellant_lb +
                          r.power_propellant_lb + r.service_losses_lb + r.flyback_fuel_lb +
                          r.frost_lb;

  // --- volumes (WTSCH 6776-6882) ---
  double vbody = body_volume_ft3 <= 0.0 ? 1.0 : body_volume_ft3;
  double vbody23 = std::pow(std::cbrt(vbody), 2);
  r.oxidizer_tank_volume_ft3 = in.RHOX != 0.0 ? ox_total / in.RHOX * (k(2) + 1.0) + k(29) : 0.0;
  r.fuel_tank_volume_ft3 =
      in.RHOFU != 0.0 ? fuel_total / in.RHOFU * (k(1) + 1.0) + k28 + k(21) : 0.0;
  const double vfu = r.fuel_tank_volume_ft3, vox = r.oxidizer_tank_volume_ft3;
  r.fuel_tank_area_ft2 = vfu > 0.0 ? in.CSFUTK * std::pow(vfu, 2.0 / 3.0) : 0.0;
  r.oxidizer_tank_area_ft2 = vox > 0.0 ? in.CSOXTK * std::pow(vox, 2.0 / 3.0) : 0.0;
  r.tank_insulation_volume_ft3 =
      k(3) * r.fuel_tank_area_ft2 + k(4) + k(25) * r.oxidizer_tank_area_ft2;
  r.secondary_fuel_tank_volume_ft3 = in.RHOFU2 != 0.0 ? r.secondary_fuel_lb / in.RHOFU2 : k(7);
  r.secondary_oxidizer_tank_volume_ft3 =
      in.RHOX2 != 0.0 ? r.secondary_oxidizer_lb / in.RHOX2 : k(8);
  r.propulsion_bay_volume_ft3 = k(16) * T + k(17);
  r.cargo_volume_ft3 = k(9);
  r.crew_volume_ft3 = k(5) * in.NCREW + k(6);
  r.gear_bay_volume_ft3 = k(12) * st.landing_gear_lb + k(13);
  const double fixed_volumes = vfu + vox + r.tank_insulation_volume_ft3 + r.crew_volume_ft3 +
                               r.cargo_volume_ft3 + r.gear_bay_volume_ft3 +
                               r.propulsion_bay_volume_ft3 + r.secondary_fuel_tank_volume_ft3 +
                               r.secondary_oxidizer_tank_volume_ft3;
  if (k(18) > 1.0) {
    // Body volume scaled on the main tanks; "other" is what is left (with last call's VSTRUC).
    vbody = k(18) * (vfu + vox) + k(23);
    r.other_volume_ft3 = vbody - fixed_volumes - st.structure_volume_ft3;
    r.structure_volume_ft3 = k(10) * in.CSBODY * std::pow(vbody, 2.0 / 3.0) + k(11);
  } else {
    // Body volume as the sum of its parts, "other" a fraction K(18) of it.
    double previous = vbody;
    bool settled = false;
    for (int n = 0; n < kMaxBodyVolumeSums; ++n) {
      r.structure_volume_ft3 = k(10) * in.CSBODY * vbody23 + k(11);
      r.other_volume_ft3 = k(18) * (vbody - r.cargo_volume_ft3 - r.structure_volume_ft3) + k(19);
      vbody = fixed_volumes + r.structure_volume_ft3 + r.other_volume_ft3;
      if (vbody <= 0.0) vbody = 1.0;
      if (std::abs(previous - vbody) <= kBodyVolumeSumTolerance_ft3) {
        settled = true;
        break;
      }
      previous = vbody;
      vbody23 = std::pow(vbody, 2.0 / 3.0);
    }
    if (!settled) {
      r.failure = SizingFailure::kNotConverged;
      r.message = "the body volume sum (K(18) <= 1) does not settle to 2 ft^3 in " +
                  std::to_string(kMaxBodyVolumeSums) + " sums; K(18) = " + FormatNumber(k(18));
    }
  }
  r.body_volume_ft3 = vbody;
  const double vbody13 = std::cbrt(vbody);
  vbody23 = vbody13 * vbody13;

  // --- wing and body geometry (WTSCH 6884-6966) ---
  const int nwl = in.NWL;
  double swing = in.CSWING_ft2;
  if (in.FXWOVS_psf != 0.0) {
    swing = W[static_cast<std::size_t>(nwl - 1)] / in.FXWOVS_psf;
    r.wing_loading_psf = in.FXWOVS_psf;
  } else {
    r.wing_loading_psf = swing != 0.0 ? W[static_cast<std::size_t>(nwl - 1)] / swing : 0.0;
  }
  r.wing_area_ft2 = swing;
  r.aero_span_ft = in.ASRATO * swing > 0.0 ? std::sqrt(in.ASRATO * swing) : 0.0;
  const double span = r.aero_span_ft;
  // The original divides by the span unguarded; with no span there is no chord.
  r.root_chord_ft =
      (in.TPRATO != -1.0 && span > 0.0) ? 2.0 * swing / ((1.0 + in.TPRATO) * span) : 0.0;
  r.tip_chord_ft = r.root_chord_ft * in.TPRATO;
  const double tan_sweep = std::tan(in.ASWEEP_deg / kRtod);
  r.structural_span_ft =
      span != 0.0 ? span / std::cos(std::atan(tan_sweep - 0.5 * r.root_chord_ft *
                                                              (1.0 + in.TPRATO) / (span / 2.0)))
                  : 0.0;
  r.root_thickness_ft = in.TOVERC * r.root_chord_ft;
  r.body_width_ft = in.CBBODY * vbody13;
  r.exposed_wing_area_ft2 = 0.5 * r.body_width_ft > 0.0
                                ? swing - (r.root_chord_ft * r.body_width_ft -
                                           std::pow(0.5 * r.body_width_ft, 2) * tan_sweep)
                                : 0.0;
  r.horizontal_tail_area_ft2 = in.CSHORZ * swing;
  r.body_wetted_area_ft2 = in.CSBODY * vbody23;
  r.vertical_tail_area_ft2 = in.CSVERT * vbody23;
  r.fairing_area_ft2 = in.CSFAIR * r.body_wetted_area_ft2;
  r.planform_area_ft2 = in.CSPLAN * vbody23;
  r.body_height_ft = in.CHBODY * vbody13;
  r.body_length_ft = in.CLBODY * vbody13;
  const double sb = r.body_wetted_area_ft2, sh = r.horizontal_tail_area_ft2;
  const double sv = r.vertical_tail_area_ft2;
  switch (in.ITPS) {
    case 2:
      r.tps_area_ft2 = sb;
      break;
    case 3:
      r.tps_area_ft2 = sb + sh;
      break;
    case 4:
      r.tps_area_ft2 = sb + sh + sv;
      break;
    case 5:
      r.tps_area_ft2 = sb + sh + sv + swing;
      break;
    case 6:
      r.tps_area_ft2 = sh + sv + swing;
      break;
    case 7:
      r.tps_area_ft2 = sb + swing;
      break;
    case 8:
      r.tps_area_ft2 = sb + sv;
      break;
    default:
      r.tps_area_ft2 = 0.0;
      break;
  }

  // --- weights (WTSCH 7006-7361) ---
  const double L = r.body_length_ft, bs = r.structural_span_ft;
  r.wing_lb = r.root_thickness_ft != 0.0
                  ? Term(c(1), W[5] * in.LF * bs * swing / r.root_thickness_ft / 1.0e9, c(12)) +
                        c(2) * swing + c(3)
                  : 0.0;
  r.vertical_tail_lb =
      (sv > 0.0 && c(135) > 0.0) ? Term(c(4), sv, c(135)) + c(24) * sv + c(5) : 0.0;
  r.horizontal_tail_lb = (r.wing_loading_psf > 0.0 && sh > 0.0 && in.Q_psf > 0.0 && c(176) > 0.0)
                             ? Term(c(6),
                                    std::pow(r.wing_loading_psf, 1.21) * std::pow(sh, 0.814) *
                                        std::pow(in.Q_psf, 0.467),
                                    c(176)) +
                                   c(25) * sh + c(7)
                             : 0.0;
  r.fairing_lb = c(8) * r.fairing_area_ft2 + c(9);
  r.aero_surfaces_lb = r.wing_lb + r.vertical_tail_lb + r.horizontal_tail_lb + r.fairing_lb;

  r.integral_fuel_tank_lb = c(10) * vfu + c(11);
  r.integral_oxidizer_tank_lb = c(138) * vox + c(139);
  r.basic_body_lb = c(13) * sb + c(14) * vbody + c(15);
  r.secondary_structure_lb = c(23) * sb + c(169);
  r.thrust_structure_lb = c(168) * T + c(163);
  r.body_structure_lb = r.integral_fuel_tank_lb + r.integral_oxidizer_tank_lb + r.basic_body_lb +
                        r.secondary_structure_lb + r.thrust_structure_lb;

  r.tps_insulation_lb = c(180) * r.tps_area_ft2 + c(26);
  r.tps_cover_lb = c(181) * r.tps_area_ft2 + c(27);
  r.tps_lb = r.tps_insulation_lb + r.tps_cover_lb;

  r.launch_gear_lb = c(143) * wto + c(144);
  r.landing_gear_lb =
      (trial_gross_lb > 0.0 && c(182) > 0.0) ? Term(c(30), W[6], c(182)) + c(31) : 0.0;
  r.docking_lb = c(147) * W[4] + c(148);
  r.deployable_devices_lb = c(145) * W[6] + c(146);
  r.launch_recovery_lb =
      r.launch_gear_lb + r.landing_gear_lb + r.docking_lb + r.deployable_devices_lb;

  r.crew_lb = c(97) * in.NCREW + c(98);

  r.engine_mounts_lb = c(183) * T + c(184);
  r.gimbal_torque = (in.NENGS != 0.0 && in.PCHAM_psia != 0.0)
                        ? 750.0 * std::pow(T / in.NENGS / in.PCHAM_psia, 1.25)
                        : 0.0;
  r.gimbal_system_lb = (r.gimbal_torque > 0.0 && c(160) > 0.0)
                           ? in.NENGS * Term(c(28), r.gimbal_torque, c(160)) + c(161)
                           : 0.0;
  r.secondary_engines_lb = c(140) * r.secondary_thrust_lb + c(141);
  r.airbreathing_engines_lb = c(210) * W[5] + c(211);
  r.nacelles_lb = c(36) * r.airbreathing_engines_lb + c(37);
  const bool jp4 = c(212) == 0.0 && c(213) == 0.0;  // JP-4 flyback fuel system equations
  if (jp4) {
    r.abf_pumps_lb = c(149) * in.ANENGS * (1.75 + 0.266 * in.ANENGS) / 1000.0;
    r.abf_pressure_system_lb = 0.0009 * c(149) * in.ANENGS * in.ANTANK;
    r.abf_engine_distribution_lb = in.ANENGS * c(191) * std::sqrt(std::max(c(149), 0.0));
  }
  r.engines_lb = c(221) > 0.0 ? c(32) * T + c(219) * T * std::pow(c(220), c(221)) +
                                    c(33) * in.NENGS + r.engine_mounts_lb
                              : 0.0;
  r.nonstructural_fuel_tank_lb = c(39) * vfu + c(40);
  r.nonstructural_oxidizer_tank_lb = c(41) * vox + c(42);
  r.secondary_fuel_tank_lb = c(170) * r.secondary_fuel_tank_volume_ft3 + c(136);
  r.secondary_oxidizer_tank_lb = c(171) * r.secondary_oxidizer_tank_volume_ft3 + c(137);
  r.tank_insulation_lb = c(43) * r.fuel_tank_area_ft2 + c(77) * r.oxidizer_tank_area_ft2 + c(44);
  r.fuel_system_lb = c(45) * T + c(46) * L + c(47);
  r.oxidizer_system_lb = c(48) * T + c(49) * L + c(50);
  r.pressurization_system_lb = c(51) * vfu + c(52) * vox + c(187);
  if (jp4) {
    const double gal = r.flyback_fuel_lb / kJp4_lb_per_gal;
    r.abf_gallons = gal;
    const double at = in.ANTANK;
    if (gal < 0.0) {
      r.abf_negative_gallon_evaluations = 1;
      r.abf_negative_gallon_trial_gross_lb = trial_gross_lb;
    }
    if (gal > 0.0) {  // the original takes powers of the gallon count unguarded
      if (at != 0.0) r.abf_tanks_lb = Term(c(189), gal / at, 0.6) * at + c(190);
      r.abf_tank_distribution_lb = 0.255 * std::pow(gal, 0.7) * std::pow(std::max(at, 0.0), 0.25);
      r.abf_controls_lb = 0.169 * at * std::sqrt(gal);
      r.abf_refuel_lb = at * (3.0 + 0.45 * std::cbrt(gal));
      r.abf_drain_lb = 0.159 * std::pow(gal, 0.65);
      if (at != 0.0) r.abf_sealing_lb = 0.045 * at * std::pow(gal / at, 0.75);
    } else if (at != 0.0) {
      r.abf_tanks_lb = c(190);
      r.abf_refuel_lb = at * 3.0;
    }
    r.abf_systems_lb = r.abf_pumps_lb + r.abf_engine_distribution_lb + r.abf_tank_distribution_lb +
                       r.abf_controls_lb + r.abf_refuel_lb + r.abf_drain_lb + r.abf_sealing_lb +
                       r.abf_tanks_lb + r.abf_pressure_system_lb;
    r.abf_systems_less_tanks_lb = r.abf_systems_lb - r.abf_tanks_lb;
  }
  r.abf_tankage_lb = c(212) * r.flyback_fuel_lb + c(213) + r.abf_systems_lb;
  r.propulsion_lb = r.engines_lb + r.nacelles_lb + r.nonstructural_fuel_tank_lb +
                    r.nonstructural_oxidizer_tank_lb + r.tank_insulation_lb + r.fuel_system_lb +
                    r.oxidizer_system_lb + r.pressurization_system_lb + r.secondary_engines_lb +
                    r.secondary_fuel_tank_lb + r.secondary_oxidizer_tank_lb +
                    r.airbreathing_engines_lb + r.abf_tankage_lb;

  r.aero_controls_lb =
      (W[4] > 0.0 && L + bs > 0.0 && c(185) > 0.0)
          ? Term(c(55), std::pow(W[4], 0.689) * std::pow(L + bs, 0.287), c(185)) + c(56)
          : 0.0;
  r.separation_lb = (booster ? c(153) * st.payload_lb : c(153) * wto) + c(154);
  r.acs_system_lb = (wto > 0.0 && c(155) > 0.0) ? Term(c(156), W[3], c(155)) + c(157) : 0.0;
  r.acs_tanks_lb = c(164) * (r.acs_propellant_lb + r.acs_reserve_lb) + c(165);
  r.orientation_lb =
      r.gimbal_system_lb + r.acs_system_lb + r.aero_controls_lb + r.separation_lb + r.acs_tanks_lb;

  r.guidance_lb = c(68);
  r.instrumentation_lb = c(69) * L + c(70);
  r.communications_lb = c(71) * in.NCREW + c(72);
  const double avionics = r.guidance_lb + r.instrumentation_lb + r.communications_lb;
  r.power_source_lb =
      avionics > 0.0 ? Term(c(62), avionics + r.abf_systems_less_tanks_lb, c(63)) + c(64) : 0.0;
  r.power_tankage_lb = c(29) * r.power_propellant_lb + c(60);
  r.prime_power_lb = r.power_source_lb + r.power_tankage_lb;
  const double hinge = (swing + sh + sv) * in.Q_psf / 1000.0;
  r.hydraulics_lb =
      (hinge > 0.0 && L + bs > 0.0)
          ? Term(c(65), std::pow(hinge, 1.3125) + std::pow(L + bs, 1.06125), c(66)) + c(67)
          : 0.0;
  r.personnel_provisions_lb = c(74) * W[6] + c(75) * in.NCREW + c(76);

  r.dry_lb = r.aero_surfaces_lb + r.body_structure_lb + r.tps_lb + r.launch_recovery_lb +
             r.propulsion_lb + r.orientation_lb + r.hydraulics_lb + r.guidance_lb +
             r.instrumentation_lb + r.communications_lb + r.personnel_provisions_lb +
             r.prime_power_lb;
  r.contingency_lb = c(96) * r.dry_lb + c(162);
  r.empty_lb = r.dry_lb + r.contingency_lb;
  r.cargo_lb = c(102) * in.NPASS + c(103);
  r.passengers_lb = c(104) * in.NPASS + c(105);
  r.payload_lb = r.passengers_lb + r.cargo_lb;
  r.operating_empty_lb = r.empty_lb + r.residuals_lb + r.crew_lb + r.payload_lb + r.reserves_lb;
  r.zero_fuel_lb = r.operating_empty_lb + r.fuel_vented_lb + r.oxidizer_vented_lb +
                   r.acs_propellant_lb + r.power_propellant_lb + r.service_losses_lb +
                   r.flyback_fuel_lb + r.frost_lb;
  r.takeoff_weight_lb =
      r.zero_fuel_lb + r.ascent_propellant_lb + r.thrust_decay_lb - fuel[0] - ox[0];
  r.gross_weight_lb = r.takeoff_weight_lb + r.preignition_lb + fuel[0] + ox[0];
  W[0] = r.gross_weight_lb - r.preignition_lb;
  r.gross_less_payload_lb = r.gross_weight_lb - r.payload_lb;
  r.entry_weight_lb = W[5];
  r.landing_weight_lb = W[6];

  // What the next call reads.
  st.frost_lb = r.frost_lb;
  st.trapped_fuel_lb = r.trapped_fuel_lb;
  st.trapped_oxidizer_lb = r.trapped_oxidizer_lb;
  st.trapped_service_lb = r.trapped_service_lb;
  st.thrust_decay_lb = r.thrust_decay_lb;
  st.fuel_reserve_lb = r.fuel_reserve_lb;
  st.oxidizer_reserve_lb = r.oxidizer_reserve_lb;
  st.acs_propellant_lb = r.acs_propellant_lb;
  st.fuel_vented_lb = r.fuel_vented_lb;
  st.oxidizer_vented_lb = r.oxidizer_vented_lb;
  st.power_propellant_lb = r.power_propellant_lb;
  st.pressurant_gas_lb = r.pressurant_gas_lb;
  st.acs_reserve_lb = r.acs_reserve_lb;
  st.power_reserve_lb = r.power_reserve_lb;
  st.entry_weight_lb = W[5];
  st.landing_gear_lb = r.landing_gear_lb;
  st.structure_volume_ft3 = r.structure_volume_ft3;
  st.fuel_tank_volume_ft3 = vfu;
  st.oxidizer_tank_volume_ft3 = vox;
  st.payload_lb = r.payload_lb;

  if (r.succeeded()) {
    const double limit = booster ? kBoosterGrossLimit_lb : kOrbiterGrossLimit_lb;
    if (!std::isfinite(r.gross_weight_lb) || !std::isfinite(r.body_volume_ft3)) {
      r.failure = SizingFailure::kBlowup;
      r.message = "the weight equations gave a non-finite gross weight or body volume";
    } else if (r.gross_weight_lb > limit) {
      r.failure = SizingFailure::kGrossWeightLimit;
      r.message = "gross weight " + FormatNumber(r.gross_weight_lb) + " lb exceeds the " +
                  (booster ? "booster" : "orbiter") + " limit of " + FormatNumber(limit) + " lb";
    }
  }
  return r;
}

StageSizing SizeStage(const model::ParameterSet& data3, StageRole role,
                      const SizingOptions& options) {
  return SizeStage(ReadStageInputs(data3), role, options);
}

StageSizing SizeStage(const StageInputs& given, StageRole role, const SizingOptions& options) {
  StageInputs in = given;
  if (role == StageRole::kBooster) {
    // BOOCAL 5586-5587: stage rules that need the orbiter.
    if (in.CTHRST == 0.0 && in.c(129) == 0.0 && options.orbiter_total_vacuum_thrust_lb != 0.0)
      in.C[128] = options.orbiter_total_vacuum_thrust_lb * in.NENGS;
    if (in.c(153) == 0.0) in.C[153] = options.orbiter_separation_system_lb * in.c(263);
  }
  // Negative gallon counts over every evaluation of this sizing, in order.
  int negative_gallons = 0;
  double negative_gallons_trial_lb = 0.0;
  auto count_negative_gallons = [&](const StageSizing& e) {
    if (e.abf_negative_gallon_evaluations == 0) return;
    if (negative_gallons == 0) negative_gallons_trial_lb = e.abf_negative_gallon_trial_gross_lb;
    negative_gallons += e.abf_negative_gallon_evaluations;
  };
  auto with_negative_gallons = [&](StageSizing r) {
    r.abf_negative_gallon_evaluations = negative_gallons;
    r.abf_negative_gallon_trial_gross_lb = negative_gallons_trial_lb;
    return r;
  };
  auto fail = [&](SizingFailure code, std::string message, StageSizing r) {
    r = with_negative_gallons(std::move(r));
    r.failure = code;
    r.message = std::move(message);
    r.inputs = in;
    return r;
  };
  if (std::string why = ValidateStageInputs(in, role); !why.empty()) {
    StageSizing r;
    r.role = role;
    return fail(SizingFailure::kInvalidInput, why, r);
  }
  SizingState state = options.warm_start.value_or(SizingState{});
  // ORBCAL/BOOCAL (5466-5468, 5537-5539) clear the main tank volumes before each pass.
  state.fuel_tank_volume_ft3 = 0.0;
  state.oxidizer_tank_volume_ft3 = 0.0;
  // WTVOL evaluates the stage once at the given gross weight and body volume
  // (4471, 4498) before SOLVE; SOLVE then starts from what that evaluation
  // computed (6405-6413): its limits are 0.4 and 2.5 times that weight.
  const StageSizing first = EvaluateStage(in, role, in.WGROSS_lb, in.VBODY_ft3, state);
  count_negative_gallons(first);
  if (!first.succeeded()) return fail(first.failure, first.message, first);
  const double w_estimate = first.gross_weight_lb;
  const double w_max = kBlowupHigh * w_estimate, w_min = kBlowupLow * w_estimate;
  double gain = in.MR[2];
  double w1 = w_estimate, v1 = first.body_volume_ft3;
  StageSizing last = EvaluateStage(in, role, w1, v1, state);
  count_negative_gallons(last);
  if (!last.succeeded()) return fail(last.failure, last.message, last);
  double dw1 = last.gross_weight_lb - w1;
  std::vector<SolveIteration> history;
  history.reserve(kMaxSolveIterations);  // one allocation a sizing, not one a doubling
  for (int iter = 1;; ++iter) {
    const double w2 = last.gross_weight_lb + gain * dw1;
    const double v2 = last.body_volume_ft3 * (w2 / last.gross_weight_lb);
    StageSizing next = EvaluateStage(in, role, w2, v2, state);
    count_negative_gallons(next);
    const double dw2 = next.gross_weight_lb - w2;
    const double dv2 = next.body_volume_ft3 - v2;
    SolveIteration row{iter, w2, dw2, v2, dv2, gain};
    auto finish = [&](SizingFailure code, std::string message) {
      history.push_back(row);
      next.history = std::move(history);
      next.iterations = iter;
      next.state = state;
      if (code != SizingFailure::kNone) return fail(code, std::move(message), next);
      next.inputs = in;
      return with_negative_gallons(std::move(next));
    };
    if (!next.succeeded()) return finish(next.failure, next.message);
    if (!std::isfinite(w2) || w2 > w_max || w2 < w_min)
      return finish(SizingFailure::kBlowup, "blowup in SOLVE: trial gross weight " +
                                                FormatNumber(w2) +
                                                " lb outside [0.4, 2.5] x the estimate " +
                                                FormatNumber(w_estimate) + " lb");
    if (std::abs(dw2) < in.TOL_lb && std::abs(dv2) < kBodyVolumeTolerance_ft3)
      return finish(SizingFailure::kNone, {});
    if (iter >= kMaxSolveIterations)
      return finish(SizingFailure::kNotConverged,
                    "gross weight not closed after " + std::to_string(iter) +
                        " SOLVE passes: last error " + FormatNumber(dw2) + " lb (TOL " +
                        FormatNumber(in.TOL_lb) + "), body volume change " + FormatNumber(dv2) +
                        " ft^3");
    // Clamped secant gain; a flat secant (equal errors) takes the upper bound.
    const double denom = dw1 - dw2;
    gain = denom != 0.0 ? (w2 - w1) / denom - 1.0 : kGainMax;
    if (!std::isfinite(gain) || gain > kGainMax) gain = kGainMax;
    if (gain < kGainMin) gain = kGainMin;
    row.gain = gain;
    history.push_back(row);
    w1 = w2;
    dw1 = dw2;
    last = std::move(next);
  }
}

}  // namespace sssp::weights
