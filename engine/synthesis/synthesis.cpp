#include "engine/synthesis/synthesis.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>

#include "engine/math/flags.h"
#include "engine/model/format.h"
#include "engine/model/parameter_registry.h"

namespace sssp::synthesis {
namespace {

namespace tr = sssp::trajectory;
using weights::StageRole;
using weights::StageSizing;

constexpr double kG0 = 32.174049;                 // ft/s^2, VEHDF's ΔV split
constexpr double kG0Wtvol = 32.174;               // ft/s^2, WTVOL's T/W feedback slope
constexpr double kFirstPayloadSlope = -21.1;      // WTVOL 4552, lb GLOW per lb payload^-1
constexpr double kGwreqTolerance = 5e-5;          // BIB
constexpr double kStageWeightTolerance = 2.5e-4;  // BOB
constexpr int kMaxGwreqTries = 6;
constexpr int kMaxStageLoopTries = 6;
constexpr int kAscentSections = 7;
constexpr int kStagingSection = 3;

// Output parameters at the end of every section of the ascent, and the state
// there (the staging state starts the booster return).
class SectionEndRecorder final : public tr::FlightRecorder {
 public:
  struct End {
    bool reached = false;
    double t_s = 0.0;
    tr::State y = tr::State::Zero();
    std::array<double, 104> z{};  // output codes 0..103
  };
  void Record(Point point, int section, double t_s, const tr::State& y,
              const tr::FlightModel& model) override {
    if (point != Point::kSectionEnd || section < 1 || section > tr::kMaxSections) return;
    End& e = ends_[static_cast<size_t>(section - 1)];
    e.reached = true;
    e.t_s = t_s;
    e.y = y;
    for (int code = 1; code <= 103; ++code) e.z[static_cast<size_t>(code)] = model.Output(code);
  }
  const End& at(int section) const { return ends_[static_cast<size_t>(section - 1)]; }

 private:
  std::array<End, tr::kMaxSections> ends_{};
};

// Passes every point to two recorders.
class TeeRecorder final : public tr::FlightRecorder {
 public:
  TeeRecorder(tr::FlightRecorder* a, tr::FlightRecorder* b) : a_(a), b_(b) {}
  void Record(Point point, int section, double t_s, const tr::State& y,
              const tr::FlightModel& model) override {
    if (a_ != nullptr) a_->Record(point, section, t_s, y, model);
    if (b_ != nullptr) b_->Record(point, section, t_s, y, model);
  }

 private:
  tr::FlightRecorder* a_;
  tr::FlightRecorder* b_;
};

FlightPoint PointFrom(const SectionEndRecorder::End& e) {
  FlightPoint p;
  p.time_s = e.t_s;
  p.velocity_relative_fps = e.z[2];
  p.flight_path_angle_relative_deg = e.z[3];
  p.weight_lb = e.z[7];
  p.altitude_ft = e.z[8];
  p.q_psf = e.z[9];
  p.ideal_velocity_fps = e.z[17];
  p.gravity_loss_fps = e.z[18];
  p.drag_loss_fps = e.z[19];
  p.misalignment_loss_fps = e.z[20];
  p.velocity_inertial_fps = e.z[41];
  p.flight_path_angle_inertial_deg = e.z[42];
  p.downrange_angle_deg = e.z[49];
  p.inclination_deg = e.z[66];
  p.impact_angle_deg = e.z[89];
  p.perigee_altitude_ft = e.z[99];
  p.apogee_altitude_ft = e.z[100];
  return p;
}

// Everything the synthesis carries from one sizing to the next: the stage
// data as ORBSTO/BOOSTO keep them, and the WTVOL/ITER8/RANGE memory.
struct Run {
  // The three sets live in the worker's workspace, whose storage a copy of
  // the case's own (of the same sizes) reuses.
  Run(const model::CaseInput& case_input, const SynthesisOptions& options,
      const SynthesisBudget& case_budget, SynthesisWorkspace* case_workspace)
      : input(case_input),
        opt(options),
        budget(case_budget),
        orbiter(case_workspace->orbiter),
        booster(case_workspace->booster),
        data1(case_workspace->data1),
        workspace(case_workspace) {
    orbiter = case_input.orbiter;
    booster = case_input.booster;
    data1 = case_input.trajectory;
  }
  const model::CaseInput& input;
  SynthesisOptions opt;
  SynthesisBudget budget;
  model::ParameterSet& orbiter;  // TO*/SCO
  model::ParameterSet& booster;  // TB*/SCB
  std::optional<weights::SizingState> orbiter_state, booster_state;
  model::ParameterSet& data1;
  double mu_o = 1.0;          // TO34(3)
  double mu_b = 1.0;          // TB34(3)
  double isp_o = 0.0;         // TO27(3) = TO27(4) = IVACO(5)
  double isp_b = 0.0;         // TB27(3), the booster's effective Isp
  double design_q_psf = 0.0;  // SE(9)
  int pass = 0;               // SW(3)
  enum class PassState { kIterating, kLast, kDone } state = PassState::kIterating;  // SW(2)
  double gwreq_slope = 0.0;                                                         // SW(8)
  double stage_slope = 0.0;                                                         // SQ(11,1)
  std::array<double, 2> tw_history{0.0, 1.0};                                       // SQ(15,1..2)
  double fbpar = 250.0;                                                             // SE(8)
  double range_previous_nmi = 0.0, mu_b_range_previous = 0.0;                       // SQ(19,1..2)
  double range_factor_nmi = 0.0;                                                    // SQ(19,3)
  double range_nmi = 0.0;                                                           // SW(15)
  double orbiter_burned_before_staging_lb = 0.0;                                    // SE(40)
  PitchPredictor predictor;
  std::optional<tr::ReturnStart> staging_start;  // the booster return's start
  // The trajectory inputs of the ascent and of the return, carried from one
  // pass to the next (and from the worker's previous case): a pass rebuilds
  // only the pieces whose $DATA1 elements the sizing or the previous pass
  // changed.
  SynthesisWorkspace* workspace;
  // Last sizing and hand-off.
  StageSizing orbiter_sizing, booster_sizing;
  double liftoff_tw_vac = 0.0, liftoff_tw_sl = 0.0;  // SV(11), SV(13)
  double glow_lb = 0.0;                              // V(7)
  SynthesisResult result;
};

// The solid strap-on constants (VEHDF 187-194).
struct Solids {
  double propellant_lb = 0.0, sea_level_thrust_lb = 0.0, weight_lb = 0.0;
};
Solids SolidConstants(const SynthesisOptions& o) {
  Solids s;
  const tr::SolidMotors& m = o.solids;
  if (!m.present()) return s;
  s.propellant_lb = (m.count / m.vacuum_isp_s) * o.TSBO_s *
                    (m.thrust_constant_lb + 0.5 * m.thrust_slope_lb_per_s * o.TSBO_s);
  s.sea_level_thrust_lb =
      (m.thrust_constant_lb - kSolidSeaLevelPressure_psia * m.exit_area_in2) * m.count;
  s.weight_lb = o.SINERT_lb * m.count + s.propellant_lb;
  return s;
}

bool Fail(Run& run, SynthesisFailure failure, std::string message) {
  run.result.failure = failure;
  run.result.message = std::move(message);
  return false;
}

// A stage sizing kept as ORBSTO/BOOSTO keep it: the next sizing of the stage
// starts from its state, gross weight and body volume. False (the case fails)
// when the sizing did not close.
bool KeepSizing(Run& run, const char* stage, const StageSizing& sizing, model::ParameterSet& d,
                std::optional<weights::SizingState>* state) {
  if (sizing.abf_negative_gallon_evaluations > 0) {
    if (run.result.abf_negative_gallon_evaluations == 0) {
      run.result.notes.push_back(std::string(stage) +
                                 " sizing: the flyback-fuel gallon count went negative at trial gross "
                                 "weight " +
                                 model::FormatNumber(sizing.abf_negative_gallon_trial_gross_lb) +
                                 " lb; the ABF tankage powers were skipped there, where the "
                                 "original takes a power of a negative number and fails "
                                 "(docs/weights.md)");
    }
    run.result.abf_negative_gallon_evaluations += sizing.abf_negative_gallon_evaluations;
  }
  if (!sizing.succeeded()) {
    return Fail(run, SynthesisFailure::kSizing,
                std::string(stage) + " sizing: " + weights::SizingFailureName(sizing.failure) +
                    ": " + sizing.message);
  }
  *state = sizing.state;
  d.Set("WGROSS", {}, sizing.gross_weight_lb);
  d.Set("VBODY", {}, sizing.body_volume_ft3);
  return true;
}

// One stage sized with the values the synthesis supplies.
bool SizeOrbiter(Run& run) {
  model::ParameterSet& d = run.orbiter;
  d.Set("MR", {3}, run.mu_o);
  d.Set("ISP", {3}, run.isp_o);
  d.Set("ISP", {4}, run.isp_o);
  d.Set("Q", {}, run.design_q_psf);
  weights::SizingOptions options;
  options.warm_start = run.orbiter_state;
  run.orbiter_sizing = weights::SizeStage(d, StageRole::kOrbiter, options);
  return KeepSizing(run, "orbiter", run.orbiter_sizing, d, &run.orbiter_state);
}

bool SizeBooster(Run& run) {
  model::ParameterSet& d = run.booster;
  const StageSizing& o = run.orbiter_sizing;
  // BOOCAL: the orbiter is the booster's payload.
  d.Set("C", {105}, o.gross_weight_lb);
  const double cthrst_input = d.Get<"CTHRST">();
  if (run.opt.BOOTW != 0) {
    // Fixed liftoff T/W: CTHRST is the sea-level liftoff T/W, sized in vacuum.
    d.Set("C", {129}, 0.0);
    d.Set("CTHRST", {}, cthrst_input * run.opt.IVACB[0] / run.opt.ISLB[0]);
  } else {
    // Common engines: per-engine booster thrust TRATIO x the orbiter's.
    d.Set("CTHRST", {}, 0.0);
    const double n_o = run.orbiter.Get<"NENGS">();
    d.Set("C", {129}, run.opt.TRATIO * o.total_vacuum_thrust_lb / n_o);
  }
  d.Set("MR", {3}, run.mu_b);
  d.Set("ISP", {3}, run.isp_b);
  d.Set("Q", {}, run.design_q_psf);
  weights::SizingOptions options;
  options.warm_start = run.booster_state;
  options.orbiter_total_vacuum_thrust_lb = o.total_vacuum_thrust_lb;
  options.orbiter_separation_system_lb = o.separation_lb;
  run.booster_sizing = weights::SizeStage(d, StageRole::kBooster, options);
  if (run.opt.BOOTW != 0) d.Set("CTHRST", {}, cthrst_input);
  return KeepSizing(run, "booster", run.booster_sizing, d, &run.booster_state);
}

// TAMPER(1): weights, areas, thrust and flow rates into $DATA1; liftoff T/W.
void HandToTrajectory(Run& run) {
  const SynthesisOptions& o = run.opt;
  model::ParameterSet& d1 = run.data1;
  const StageSizing& ob = run.orbiter_sizing;
  const StageSizing& bs = run.booster_sizing;
  const double ottot = ob.total_vacuum_thrust_lb, bttot = bs.total_vacuum_thrust_lb;
  double wgh = bs.gross_weight_lb;
  d1.Set("WGH", {}, wgh);
  for (int k = 1; k <= tr::kMaxSections; ++k) {
    const double area = (k >= 4 && k <= 7) ? ob.wing_area_ft2 : bs.wing_area_ft2;
    d1.Set("AREF2", {k}, area);
    d1.Set("AREF3", {k}, area);
  }
  double jetw3 = -bs.payload_lb;
  double stgv2 = wgh - bs.ascent_propellant_lb;
  for (int k = 5; k <= 7; ++k) {
    d1.Set("TWD11", {k}, ottot * o.TFCTRO[static_cast<size_t>(k - 1)]);
    d1.Set("TWD12", {k}, o.IVACO[static_cast<size_t>(k - 1)]);
    d1.Set("TWD13", {k}, o.ISLO[static_cast<size_t>(k - 1)]);
  }
  const double bwdot1 = bttot * o.TFCTRB[0] / o.IVACB[0];
  const double bwdot2 = bttot * o.TFCTRB[1] / o.IVACB[1];
  run.orbiter_burned_before_staging_lb = 0.0;
  std::array<double, 2> thrust{}, isp_vac{}, isp_sl{};
  if (o.FIRE == 1) {
    // Simultaneous burn: both stages' engines in sections 1-2.
    for (size_t k = 0; k < 2; ++k) {
      const double owdot = ottot * o.TFCTRO[k] / o.IVACO[k];
      const double bwdot = k == 0 ? bwdot1 : bwdot2;
      thrust[k] = ottot * o.TFCTRO[k] + bttot * o.TFCTRB[k];
      isp_vac[k] = thrust[k] / (owdot + bwdot);
      isp_sl[k] = (owdot * o.ISLO[k] + bwdot * o.ISLB[k]) / (owdot + bwdot);
    }
    if (o.NXFOB != 0) {
      // No crossfeed: the orbiter burns its own propellant before staging.
      const double stgv1 = d1.Get<"STGV">({1});
      const double t2 = (bs.ascent_propellant_lb - bwdot1 * stgv1) / bwdot2;
      const double owdot1 = ottot * o.TFCTRO[0] / o.IVACO[0];
      const double owdot2 = ottot * o.TFCTRO[1] / o.IVACO[1];
      run.orbiter_burned_before_staging_lb = owdot1 * stgv1 + owdot2 * t2;
      jetw3 += run.orbiter_burned_before_staging_lb;
      stgv2 -= run.orbiter_burned_before_staging_lb;
    }
  } else {
    thrust = {bttot * o.TFCTRB[0], bttot * o.TFCTRB[1]};
    isp_vac = {thrust[0] / bwdot1, thrust[1] / bwdot2};
    isp_sl = {o.ISLB[0], o.ISLB[1]};
  }
  for (int k = 1; k <= 2; ++k) {
    const size_t i = static_cast<size_t>(k - 1);
    d1.Set("TWD11", {k}, thrust[i]);
    d1.Set("TWD12", {k}, isp_vac[i]);
    d1.Set("TWD13", {k}, isp_sl[i]);
  }
  d1.Set("JETW", {3}, jetw3);
  d1.Set("STGV", {2}, stgv2);
  run.liftoff_tw_vac = thrust[0] / wgh;
  run.liftoff_tw_sl = run.liftoff_tw_vac * isp_sl[0] / isp_vac[0];
  const Solids solids = SolidConstants(o);
  if (o.solids.present()) {
    wgh += solids.weight_lb;
    d1.Set("WGH", {}, wgh);
    run.liftoff_tw_sl = (thrust[0] * isp_sl[0] / isp_vac[0] + solids.sea_level_thrust_lb) / wgh;
  }
  run.glow_lb = wgh;
}

// TAMPER(2): the PITX and GIS-1 slope predictor and the orbiter burn-time
// estimate for the steering (5728-5783).
void PredictSteering(Run& run) {
  const SynthesisOptions& o = run.opt;
  model::ParameterSet& d1 = run.data1;
  PitchPredictor& p = run.predictor;
  const double pitx = d1.Get<"PITX">({1});
  double x = run.liftoff_tw_sl - 1.0;
  if (o.NXFOB != 0) {
    // No crossfeed: the mean of the section-2 and liftoff sea-level T/W, less one (5731-5732).
    x = 0.5 * d1.Get<"TWD11">({2}) / run.glow_lb * d1.Get<"TWD13">({2}) / d1.Get<"TWD12">({2}) +
        0.5 * run.liftoff_tw_sl - 1.0;
  }
  const double f = (1.0 + 2.80 * x * (run.mu_b - 2.5)) * (1.0 + 0.0072 / std::pow(x, 5));
  double y = 0.0;
  if (run.pass <= 1) {
    const double tau = std::sqrt(std::sin(d1.Get<"AZM">() * 0.01745329251));
    p.c = 0.18 - 0.10 * tau;
    y = x - p.c;
    const double p50 = (30.0 - 15.0 * tau) * std::pow(y, 2.15);
    const double dqdp = p.dlogq_dpitx_factor * f;
    const double dmu = run.mu_b - 2.90;
    const double dgdq = -6.0 + 7.2 * dmu;
    const int code = math::FlagValue(d1.Get<"ECC1">({1}));
    if (code == 92) p.slope = dqdp;
    if (code == 3) p.slope = dqdp * dgdq;
    double target = d1.Get<"EC1">({1});
    if (code == 3) target = 2.1 - dmu + target / dgdq;
    if (std::abs(p.slope) < 0.001) p.slope = 100.0;
    if (pitx <= 0.0) d1.Set("PITX", {1}, p50 + (target - 1.700) / dqdp);
  } else {
    p.dlogq_dpitx_factor = p.slope / p.f_previous;
    p.slope = p.dlogq_dpitx_factor * f;
    y = x - p.c;
    d1.Set("PITX", {1},
           pitx * std::pow(y / p.y_previous, 2.15) * (1.0 + 0.10 * (run.mu_b - p.mu_b_previous)));
  }
  d1.Set("PITX", {2}, d1.Get<"PITX">({1}));
  // Orbiter burn time for linear-cotangent steering: constant thrust to the
  // axial-load limit TWD14(7), then throttled at constant acceleration.
  const double w1 = -d1.Get<"JETW">({3});
  const double w3 =
      w1 - run.orbiter_sizing.ascent_propellant_lb + run.orbiter_burned_before_staging_lb;
  const double thrust6 = run.orbiter_sizing.total_vacuum_thrust_lb * o.TFCTRO[5];
  const double g_limit = d1.Get<"TWD14">({7});
  const double isp7 = d1.Get<"TWD12">({7});
  if (g_limit > 0.0 && isp7 > 0.0 && thrust6 > 0.0 && w3 > 0.0) {
    const double ws = thrust6 / g_limit;
    const double wdot = thrust6 / isp7;
    const double burn_s = (w1 - ws) / wdot + isp7 / g_limit * std::log(ws / w3);
    const double alpha_rate = -d1.Get<"SALP">({6}) / (burn_s - d1.Get<"STGV">({5})) * 0.7;
    d1.Set("ALPDT", {7}, alpha_rate);
    d1.Set("ALPDT", {6}, alpha_rate);
    d1.Set("ALPDT", {5}, burn_s);
  }
  p.y_previous = y;
  p.mu_b_previous = run.mu_b;
  p.f_previous = f;
}

// WTVOL: one sizing pass with the option loops.
bool SizingPass(Run& run) {
  const SynthesisOptions& o = run.opt;
  if (run.pass < 1) run.tw_history[1] = 1.0;
  ++run.pass;
  bool last = false;
  int gus = 0, acel = 0, acnt = 0;
  double sdiff = 0.0, sapay = 0.0, sdw = 0.0, smr = 0.0;
  PassRecord record;
  record.pass = run.pass;
  record.mu_sized = run.mu_o;
  for (;;) {
    ++acnt;
    ++record.sizings;
    if (!SizeOrbiter(run) || !SizeBooster(run)) return false;
    if (o.WTOUT != 0) {
      run.result.intermediate_sizings.emplace_back(run.orbiter_sizing, run.booster_sizing);
    }
    HandToTrajectory(run);
    if (last) break;
    // TWLO loop: orbiter CTHRST scaled to the liftoff T/W (common engines).
    if (o.BOOTW == 0 && acnt < o.TWLOI) {
      const double tol = run.state == Run::PassState::kLast ? o.TOLTW : 0.5 * o.TOLTW;
      if (std::abs(run.liftoff_tw_sl - o.TWLO) > tol) {
        run.orbiter.Set("CTHRST", {}, run.orbiter.Get<"CTHRST">() / run.liftoff_tw_sl * o.TWLO);
        continue;
      }
    }
    acnt = 0;
    ++acel;
    bool resize = false;
    if (o.GWREQ_lb > 0.0) {
      // Payload adjusted to the required gross liftoff weight.
      const double diff = o.GWREQ_lb - run.booster_sizing.gross_weight_lb;
      if (std::abs(diff / o.GWREQ_lb) >= kGwreqTolerance) {
        double slope;
        if (acel > 1) {
          slope = (diff - sdiff) / (run.orbiter.Get<"C">({103}) - sapay);
        } else {
          slope = (run.pass > 1 || gus > 0) ? run.gwreq_slope : kFirstPayloadSlope;
        }
        run.gwreq_slope = slope;
        sdiff = diff;
        sapay = run.orbiter.Get<"C">({103});
        run.orbiter.Set("C", {103}, sapay - diff / slope);
        if (acel > kMaxGwreqTries) {
          run.result.notes.push_back("GWREQ: iteration count exceeded");
        } else {
          resize = true;
        }
      }
    } else if (o.BOOTW == 0 && o.TWLOI <= 0) {
      // Orbiter mass ratio corrected for the liftoff T/W drift.
      run.tw_history[0] = run.tw_history[1];
      run.tw_history[1] = run.liftoff_tw_sl - 1.0;
      const bool first_visit = acel == 1 && run.pass <= 1 && gus == 0;
      const double diff = run.tw_history[1] - run.tw_history[0];
      if (acel < 2 && !first_visit && std::abs(diff) >= kGwreqTolerance) {
        const double sigma = 500.0 / o.IVACO[6] / kG0Wtvol;
        double x = run.mu_o * sigma / run.tw_history[1] - 0.2;
        if (x >= 0.88) {
          Fail(run, SynthesisFailure::kFixedThrustLow,
               "fixed thrust low: the T/W feedback estimate X = " + model::FormatNumber(x) +
                   " >= 0.88 (WTVOL); raise the booster thrust or TRATIO");
          return false;
        }
        x = std::min(x, 0.44);
        const double dtw = diff / (1.0 - x);
        run.mu_o *= std::pow(1.0 + dtw / run.tw_history[1], -2.0 * sigma);
        record.mu_sized = run.mu_o;
        run.design_q_psf += o.QMXS_psf * dtw;
        resize = true;
      }
    }
    if (!resize && acel <= kMaxGwreqTries) {
      acel = 0;
      // Booster mass ratio adjusted to a required orbiter gross weight or
      // orbiter propellant, holding mu_o mu_b.
      const bool woreq = o.WOREQ_lb > 0.0;
      const bool wporeq = !woreq && o.WPOREQ_lb > 0.0;
      if (woreq || wporeq) {
        const double required = woreq ? o.WOREQ_lb : o.WPOREQ_lb;
        const double actual =
            woreq ? run.orbiter_sizing.gross_weight_lb : run.orbiter_sizing.ascent_propellant_lb;
        const double dw = required - actual;
        const double err = std::abs(dw / required);
        const bool converged = woreq ? err < kStageWeightTolerance : err <= kStageWeightTolerance;
        if (!converged) {
          double s;
          if (gus > 0) {
            s = (dw - sdw) / (run.mu_b - smr);
          } else {
            s = (woreq ? 0.54 : 0.690) * actual * run.mu_o / run.mu_b;
            if (run.pass > 1) s = run.stage_slope;
          }
          run.stage_slope = s;
          sdw = dw;
          smr = run.mu_b;
          run.mu_b -= dw / s;
          if (run.range_factor_nmi > 100.0) {
            run.booster.Set(
                "C", {214},
                run.booster.Get<"C">({214}) + run.fbpar * (run.mu_b - smr) / run.range_factor_nmi);
          }
          run.mu_o = run.mu_o * smr / run.mu_b;
          record.mu_sized = run.mu_o;
          if (gus > kMaxStageLoopTries) {
            run.result.notes.push_back(std::string(woreq ? "WOREQ" : "WPOREQ") +
                                       ": iteration count exceeded");
          } else {
            ++gus;
            resize = true;
          }
        }
      }
    }
    if (resize) continue;
    if (run.state == Run::PassState::kLast) {
      last = true;  // one more sizing, the printing one
      continue;
    }
    break;
  }
  PredictSteering(run);
  record.glow_lb = run.glow_lb;
  run.result.sizings += record.sizings;
  run.result.passes.push_back(record);
  return true;
}

bool BudgetLeft(const Run& run, tr::FlightBudget* flight_budget) {
  flight_budget->max_steps = run.budget.max_integration_steps - run.result.integration_steps;
  flight_budget->max_derivative_evaluations =
      run.budget.max_rhs_evaluations - run.result.rhs_evaluations;
  flight_budget->deadline = run.budget.deadline;
  return flight_budget->max_steps > 0 && flight_budget->max_derivative_evaluations > 0;
}

// The wall-clock budget is spent (reads the clock only when there is one).
bool DeadlinePassed(const Run& run) {
  return run.budget.deadline != std::chrono::steady_clock::time_point::max() &&
         std::chrono::steady_clock::now() >= run.budget.deadline;
}

// A flight that failed on, or after, the case's deadline failed for want of
// time: a GIS block stopped by it reports its own end, not the deadline.
bool OutOfTime(const Run& run, const tr::IteratedFlightResult& flight) {
  return flight.flight.failure == tr::FlightFailure::kWallTime || DeadlinePassed(run);
}

constexpr const char* kWallTimeSpent = "the case's wall-clock budget (max_wall_s) was spent";

void Account(Run& run, const tr::IteratedFlightResult& flight, PassRecord* record) {
  run.result.rhs_evaluations += flight.flight.derivative_evaluations;
  for (const auto& b : flight.blocks) run.result.rhs_evaluations += b.derivative_evaluations;
  run.result.integration_steps += flight.flight.steps;
  int trajectories = 1;
  for (const auto& b : flight.blocks) trajectories += b.trajectories;
  run.result.trajectories += trajectories;
  if (record != nullptr) record->trajectories += trajectories;
}

// The original's subterranean exit (GTSM 998): a block's trajectory, or the
// flight after the blocks, went below -10,000 ft.
bool WentSubterranean(const tr::IteratedFlightResult& flight) {
  for (const auto& b : flight.blocks) {
    if (b.result == tr::GisStepType::kSubterranean) return true;
  }
  return flight.flight.failure == tr::FlightFailure::kSubterranean;
}

std::string FlightProblem(const tr::IteratedFlightResult& flight) {
  if (!flight.input_error.empty()) return flight.input_error;
  if (!flight.flight.input_error.empty()) return flight.flight.input_error;
  for (const auto& b : flight.blocks) {
    if (b.result != tr::GisStepType::kConverged) {
      // What a person needs to act: where the controls ended and how far off
      // the end conditions were, after how many trajectories.
      std::string text = "GIS block " + std::to_string(b.block) + ": " +
                         std::string(tr::ToString(b.result)) +
                         (b.message.empty() ? "" : " (" + b.message + ")") + " after " +
                         std::to_string(b.trajectories) + " trajectories";
      if (!b.controls.empty()) {
        text += "; last controls";
        for (double c : b.controls) text += " " + model::FormatNumber(c);
      }
      if (!b.residual_history.empty()) {
        text += "; misses";
        for (double r : b.residual_history.back()) text += " " + model::FormatNumber(r);
      }
      return text;
    }
  }
  if (!flight.flight.succeeded()) {
    return std::string(tr::FlightFailureName(flight.flight.failure)) + ": " + flight.flight.message;
  }
  return "";
}

// GTSM ascent (sections 1-7, GIS blocks 1-2) and TRAJB's synthesis bookkeeping.
bool FlyAscent(Run& run, SectionEndRecorder* ends, tr::FlightRecorder* final_ascent) {
  tr::FlightBudget flight_budget;
  if (!BudgetLeft(run, &flight_budget)) {
    return Fail(run, SynthesisFailure::kBudget, "the case's step or evaluation budget was spent");
  }
  if (DeadlinePassed(run)) return Fail(run, SynthesisFailure::kWallTime, kWallTimeSpent);
  tr::IterationOptions options;
  options.initial_slope = run.predictor.slope;
  options.solids = run.opt.solids;
  options.inputs = &run.workspace->ascent;
  options.scratch = &run.workspace->gis;
  // The last pass's ascent, or every pass's with $DATA2 PRNTX(2) != 0 (the
  // original prints the ascent of each synthesis iteration then).
  const bool print_ascent = run.state == Run::PassState::kLast || run.opt.PRNTX[1] != 0;
  TeeRecorder both(ends, print_ascent ? final_ascent : nullptr);
  // Flown into the workspace's result, whose storage the last pass left there.
  tr::IteratedFlightResult& flight = run.workspace->ascent_flight;
  tr::FlyWithIteration(run.data1, run.opt.FSEC, flight_budget, options, &both, &flight);
  Account(run, flight, &run.result.passes.back());
  const std::string problem = FlightProblem(flight);
  if (!problem.empty()) {
    const bool budget = flight.flight.failure == tr::FlightFailure::kBudget ||
                        run.result.rhs_evaluations >= run.budget.max_rhs_evaluations ||
                        run.result.integration_steps >= run.budget.max_integration_steps;
    if (OutOfTime(run, flight))
      return Fail(run, SynthesisFailure::kWallTime, std::string("ascent: ") + kWallTimeSpent);
    return Fail(run,
                budget                      ? SynthesisFailure::kBudget
                : WentSubterranean(flight) ? SynthesisFailure::kSubterranean
                                            : SynthesisFailure::kAscent,
                "ascent: " + problem);
  }
  // The converged controls carry into the next pass (the original's Q and V
  // arrays keep them); block 1's last slope seeds the next 1x1 iteration.
  // Swapped, not moved: the flight's set keeps storage for the next pass.
  std::swap(run.data1, flight.data1);  // nothing below reads flight.data1
  // XNEW1 keeps its last slope for the next 1x1 iteration (SV(24)).
  run.predictor.slope = flight.xnew1_slope;
  run.staging_start = tr::StagingStateOf(flight.flight, run.booster_sizing.entry_weight_lb);
  run.workspace->gis.Recycle(&run.result.ascent_blocks);
  std::swap(run.result.ascent_blocks, flight.blocks);  // the last read of them
  run.result.max_q_psf = flight.flight.max_q_psf;
  run.design_q_psf = flight.flight.max_q_psf;
  if (!ends->at(kAscentSections).reached || !ends->at(kStagingSection).reached) {
    return Fail(run, SynthesisFailure::kAscent, "ascent: the flight ended before section 7");
  }
  run.result.staging = PointFrom(ends->at(kStagingSection));
  run.result.injection = PointFrom(ends->at(kAscentSections));
  run.result.total_ideal_velocity_fps = run.result.injection.ideal_velocity_fps;
  run.result.booster_ideal_velocity_fps = run.result.staging.ideal_velocity_fps;
  run.result.orbiter_burn_time_s = run.result.injection.time_s - ends->at(4).t_s;
  run.result.booster_burn_time_s = ends->at(2).t_s;
  run.result.orbiter_ignition_weight_lb = -run.data1.Get<"JETW">({3});
  return true;
}

// The range method's reference flyback range (RANGE).
void UpdateRange(Run& run) {
  if (run.opt.range.FLYBCK == 5) return;
  RangeInputs in = run.opt.range;
  in.target_log10_q = run.data1.Get<"EC1">({1});
  StagingConditions s;
  s.velocity_fps = run.result.staging.velocity_relative_fps;
  s.altitude_ft = run.result.staging.altitude_ft;
  s.flight_path_angle_deg = run.result.staging.flight_path_angle_relative_deg;
  s.downrange_angle_deg = run.result.staging.downrange_angle_deg;
  s.impact_angle_deg = run.result.staging.impact_angle_deg;
  const RangeResult r = FlybackRange(in, s);
  run.result.entry_bank_deg = r.entry_bank_deg;
  run.range_nmi = r.range_nmi;
  if (!r.warnings.empty()) run.result.notes.push_back("flyback range: " + r.warnings);
}

// FLYBCK 5: sections 8..SEC from the staging state at the booster entry
// weight, GIS blocks 3-4; the range is output 95 at the end plus DRNG.
bool FlyReturn(Run& run, tr::FlightRecorder* recorder) {
  tr::FlightBudget flight_budget;
  if (!BudgetLeft(run, &flight_budget)) {
    return Fail(run, SynthesisFailure::kBudget, "the case's step or evaluation budget was spent");
  }
  if (DeadlinePassed(run)) return Fail(run, SynthesisFailure::kWallTime, kWallTimeSpent);
  if (!run.staging_start) {
    return Fail(run, SynthesisFailure::kReturnFlight,
                "booster return: the ascent has no staging state");
  }
  tr::IterationOptions options;
  options.initial_slope = run.predictor.slope;
  options.inputs = &run.workspace->return_flight;
  options.scratch = &run.workspace->gis;
  tr::IteratedFlightResult& flight = run.workspace->return_flight_result;
  tr::FlyReturnWithIteration(run.data1, run.opt.FSEC, *run.staging_start, flight_budget, options,
                             recorder, &flight);
  Account(run, flight, nullptr);
  const std::string problem = FlightProblem(flight);
  if (!problem.empty()) {
    if (OutOfTime(run, flight)) {
      return Fail(run, SynthesisFailure::kWallTime,
                  std::string("booster return: ") + kWallTimeSpent);
    }
    return Fail(run,
                WentSubterranean(flight) ? SynthesisFailure::kSubterranean
                                         : SynthesisFailure::kReturnFlight,
                "booster return: " + problem);
  }
  // The return's converged controls carry into the next pass, as the ascent's
  // do, and so does the 1x1 slope its blocks left: TAMPER(2) and the next
  // ascent's block 1 start from it, as they start from SV(24).
  std::swap(run.data1, flight.data1);  // nothing below reads flight.data1
  run.predictor.slope = flight.xnew1_slope;
  run.workspace->gis.Recycle(&run.result.return_blocks);
  std::swap(run.result.return_blocks, flight.blocks);  // the last read of them
  run.range_nmi = flight.flight.end_outputs[95] + run.opt.range.DRNG_nmi;
  SynthesisResult::ReturnEnd& end = run.result.return_end;
  end.surface_range_nmi = flight.flight.end_outputs[95];
  end.altitude_ft = flight.flight.end_outputs[8];
  end.latitude_deg = flight.flight.end_outputs[5];
  end.longitude_deg = flight.flight.end_outputs[6];
  end.azimuth_difference_deg = flight.flight.end_outputs[94];
  end.max_load_g = flight.flight.max_load_g;
  return true;
}

// MAIN 6118-6160: the cruise fuel of the flyback range -> booster C(214).
void UpdateFlybackFuel(Run& run) {
  const double w6 = run.booster_sizing.entry_weight_lb;
  if (run.opt.cruise.FBFUEL == 1) {
    const double dmu = run.mu_b - run.mu_b_range_previous;
    if (run.pass > 1 && std::abs(dmu) > 0.001) {
      run.fbpar = (run.range_nmi - run.range_previous_nmi) / dmu;
    }
    run.range_previous_nmi = run.range_nmi;
    run.mu_b_range_previous = run.mu_b;
  }
  const CruiseFuel fuel = FlybackFuel(run.opt.cruise, w6, run.range_nmi);
  run.range_factor_nmi = fuel.range_factor_nmi;
  run.booster.Set("C", {214}, fuel.C214);
  run.result.flyback = fuel;
}

std::string ValidateOptions(const model::CaseInput& input, const SynthesisOptions& o) {
  if (!(o.IDVEL_fps > 0.0)) return "$DATA2 IDVEL: must be input (> 0 ft/s): it seeds the ΔV split";
  if (o.FIRE != 1 && o.FIRE != 2) return "$DATA2 FIRE: must be 1 (simultaneous) or 2 (sequential)";
  if (o.range.FLYBCK < 1 || o.range.FLYBCK > 5) return "$DATA2 FLYBCK: must be 1..5";
  if (o.cruise.FBFUEL < 1 || o.cruise.FBFUEL > 3) return "$DATA2 FBFUEL: must be 1..3";
  for (size_t k = 0; k < 2; ++k) {
    if (!(o.IVACB[k] > 0.0)) return "$DATA2 IVACB(" + std::to_string(k + 1) + "): must be > 0";
  }
  if (!(o.ISLB[0] > 0.0)) return "$DATA2 ISLB(1): must be > 0";
  for (size_t k = 4; k < 7; ++k) {
    if (!(o.IVACO[k] > 0.0)) return "$DATA2 IVACO(" + std::to_string(k + 1) + "): must be > 0";
  }
  if (o.FIRE == 1) {
    for (size_t k = 0; k < 2; ++k) {
      if (!(o.IVACO[k] > 0.0))
        return "$DATA2 IVACO(" + std::to_string(k + 1) + "): must be > 0 with FIRE=1";
    }
  }
  if (o.SYNIT < 1) return "$DATA2 SYNIT: must be at least 1";
  if (o.BOOTW == 0 && !(input.orbiter.Get<"NENGS">() > 0.0)) {
    return "orbiter $DATA3 NENGS: must be > 0 with BOOTW=0 (booster thrust per orbiter engine)";
  }
  const double mu_b = input.booster.Get<"MR">({3});
  if (!(mu_b > 1.0)) return "booster $DATA3 MR(3): the booster main-impulse mass ratio must be > 1";
  if (o.solids.present() && !(o.solids.vacuum_isp_s > 0.0))
    return "$DATA2 SISP: must be > 0 with SOLID > 0";
  return "";
}

// The $DATA1 elements the hand-off (TAMPER) writes on every pass, resolved
// once a process: a case looks none of them up by name.
const std::vector<std::pair<const model::ParameterSpec*, int>>& HandedOffElements() {
  static const std::vector<std::pair<const model::ParameterSpec*, int>> elements = [] {
    std::vector<std::pair<const model::ParameterSpec*, int>> out;
    auto handed = [&](std::string_view name, std::initializer_list<int> subscripts) {
      const model::ParameterSpec* spec =
          model::ParameterRegistry::Get().Find(model::Block::kData1, name);
      const auto flat =
          spec ? spec->FlatIndex(std::span<const int>(subscripts.begin(), subscripts.size()))
               : std::nullopt;
      if (flat) out.emplace_back(spec, *flat);
    };
    handed("WGH", {});
    handed("JETW", {3});
    handed("STGV", {2});
    for (int k = 1; k <= tr::kMaxSections; ++k) {
      handed("AREF2", {k});
      handed("AREF3", {k});
    }
    for (int k : {1, 2, 5, 6, 7}) {
      handed("TWD11", {k});
      handed("TWD12", {k});
      handed("TWD13", {k});
    }
    for (int k : {5, 6, 7}) handed("ALPDT", {k});
    return out;
  }();
  return elements;
}

// The $DATA1 inputs a user gave that the synthesis does not use: those the
// compiled ascent profile replaces, and those the hand-off writes every pass
// (weights, thrust, flow rates, areas, the staging weight). One note each, so
// that nobody believes a value in the deck that the run ignored.
void NoteOverriddenInputs(const model::ParameterSet& given, const model::ParameterSet& profile,
                          const SynthesisOptions& o, std::vector<std::string>* notes) {
  std::vector<std::string> names;
  // Over the storage, element by element: a given value that is not its
  // compiled one (ParameterSet::IsDefault) and that the profile replaced.
  const std::span<const double> given_values = given.storage();
  const std::span<const double> profile_values = profile.storage();
  for (const model::ParameterSpec& spec :
       model::ParameterRegistry::Get().Parameters(model::Block::kData1)) {
    for (int i = 0; i < spec.element_count(); ++i) {
      const auto at = static_cast<size_t>(spec.offset + i);
      if (given_values[at] == spec.defaults[static_cast<size_t>(i)]) continue;
      if (given_values[at] != profile_values[at]) names.push_back(spec.ElementName(i));
    }
  }
  for (const auto& [spec, flat] : HandedOffElements())
    if (!given.IsDefault(*spec, flat)) names.push_back(spec->ElementName(flat));
  // GIS blocks 3-4 belong to the integrated booster return alone.
  const bool return_flown = o.range.FLYBCK == 5 && profile.Get<"SEC">() > 7.5;
  for (int block : {3, 4}) {
    if (profile.Get<"GIS">({block}) > 0.5 && !return_flown) {
      notes->push_back("$DATA1 GIS(" + std::to_string(block) +
                       "): blocks 3-4 iterate only on the integrated booster return "
                       "(FLYBCK = 5 with SEC > 7); this block is not flown");
    }
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  if (names.empty()) return;
  std::string text = "$DATA1 inputs the synthesis sets itself (the values given are not used):";
  for (const std::string& n : names) text += " " + n;
  notes->push_back(text);
}

// The stage elements a warm start carries (WarmStart::orbiter_elements).
std::vector<CarriedElement> OrbiterCarried(const model::ParameterSet& input,
                                           const model::ParameterSet& converged) {
  return NamedElements(input, converged, {{"WGROSS", 0}, {"VBODY", 0}, {"CTHRST", 0}, {"C", 103}});
}
std::vector<CarriedElement> BoosterCarried(const model::ParameterSet& input,
                                           const model::ParameterSet& converged) {
  return NamedElements(input, converged, {{"WGROSS", 0}, {"VBODY", 0}, {"C", 214}});
}

// Seeds the first pass with the base case's converged state (docs/synthesis.md,
// "Warm starts"). Every seed is a start value only: the passes, the sizing
// closures and the GIS blocks iterate from it to this case's own tolerances.
void SeedFromBase(Run& run, const WarmStart& warm) {
  const model::CaseInput& in = run.input;
  SeedElements(warm.steering, in.trajectory, &run.data1);
  SeedElements(warm.orbiter_elements, in.orbiter, &run.orbiter);
  SeedElements(warm.booster_elements, in.booster, &run.booster);
  run.orbiter_state = warm.orbiter_state;
  run.booster_state = warm.booster_state;
  if (run.opt.QMAX_psf == warm.qmax_input_psf) run.design_q_psf = warm.design_q_psf;
  if (warm.orbiter_mass_ratio_estimate > 0.0 && warm.orbiter_mass_ratio > 0.0) {
    run.mu_o = warm.orbiter_mass_ratio * (run.mu_o / warm.orbiter_mass_ratio_estimate);
  }
  // The seeded PITX(1) (> 0) is kept by the first pass's predictor, as the
  // original's second case keeps the first's; the predictor's learnt
  // d(log10 q)/d(PITX) factor SV(17), which MAIN sets once per run, carries too.
  run.predictor.dlogq_dpitx_factor = warm.predictor.dlogq_dpitx_factor;
}

// The converged state of this case for others to start from.
WarmStart ConvergedState(const Run& run, double mu_o_estimate) {
  WarmStart w;
  w.steering = GisSteering(run.input.trajectory, run.data1);
  w.xnew1_slope = run.predictor.slope;
  w.has_synthesis_state = true;
  w.predictor = run.predictor;
  if (run.orbiter_state) w.orbiter_state = *run.orbiter_state;
  if (run.booster_state) w.booster_state = *run.booster_state;
  w.orbiter_elements = OrbiterCarried(run.input.orbiter, run.orbiter);
  w.booster_elements = BoosterCarried(run.input.booster, run.booster);
  w.design_q_psf = run.design_q_psf;
  w.qmax_input_psf = run.opt.QMAX_psf;
  w.orbiter_mass_ratio = run.result.orbiter_mass_ratio;
  w.orbiter_mass_ratio_estimate = mu_o_estimate;
  return w;
}

}  // namespace

const char* SynthesisFailureName(SynthesisFailure failure) {
  switch (failure) {
    case SynthesisFailure::kNone:
      return "none";
    case SynthesisFailure::kInvalidInput:
      return "invalid_input";
    case SynthesisFailure::kSizing:
      return "sizing_failed";
    case SynthesisFailure::kFixedThrustLow:
      return "fixed_thrust_low";
    case SynthesisFailure::kAscent:
      return "ascent_failed";
    case SynthesisFailure::kReturnFlight:
      return "return_flight_failed";
    case SynthesisFailure::kNotConverged:
      return "synthesis_not_converged";
    case SynthesisFailure::kBudget:
      return "budget_exceeded";
    case SynthesisFailure::kWallTime:
      return "wall_time_exceeded";
    case SynthesisFailure::kSubterranean:
      return "subterranean_flight";
  }
  return "unknown";
}

SynthesisOptions ReadSynthesisOptions(const model::ParameterSet& d) {
  SynthesisOptions o;
  o.IDVEL_fps = d.Get<"IDVEL">();
  for (int k = 1; k <= 4; ++k) {
    const size_t i = static_cast<size_t>(k - 1);
    o.IVACB[i] = d.Get<"IVACB">({k});
    o.ISLB[i] = d.Get<"ISLB">({k});
    o.TFCTRB[i] = d.Get<"TFCTRB">({k});
  }
  for (int k = 1; k <= 7; ++k) {
    const size_t i = static_cast<size_t>(k - 1);
    o.IVACO[i] = d.Get<"IVACO">({k});
    o.ISLO[i] = d.Get<"ISLO">({k});
    o.TFCTRO[i] = d.Get<"TFCTRO">({k});
  }
  o.PERISP = d.Get<"PERISP">();
  o.QMAX_psf = d.Get<"QMAX">();
  o.QMXS_psf = d.Get<"QMXS">();
  o.SYNIT = math::FlagValue(d.Get<"SYNIT">());
  o.TOLMU = d.Get<"TOLMU">();
  o.TRATIO = d.Get<"TRATIO">();
  o.TWLO = d.Get<"TWLO">();
  o.TOLTW = d.Get<"TOLTW">();
  o.TWLOI = math::FlagValue(d.Get<"TWLOI">());
  o.FIRE = math::FlagValue(d.Get<"FIRE">());
  o.BOOTW = math::FlagValue(d.Get<"BOOTW">());
  o.NXFOB = math::FlagValue(d.Get<"NXFOB">());
  o.FSEC = math::FlagValue(d.Get<"FSEC">());
  o.WOREQ_lb = d.Get<"WOREQ">();
  o.WPOREQ_lb = d.Get<"WPOREQ">();
  o.GWREQ_lb = d.Get<"GWREQ">();
  o.FBPAR = d.Get<"FBPAR">();
  o.SLVOUT = math::FlagValue(d.Get<"SLVOUT">());
  o.WTOUT = math::FlagValue(d.Get<"WTOUT">());
  o.COPIES = math::FlagValue(d.Get<"COPIES">());
  for (int i = 1; i <= 3; ++i)
    o.PRNTX[static_cast<size_t>(i - 1)] = math::FlagValue(d.Get<"PRNTX">({i}));
  o.range.FLYBCK = math::FlagValue(d.Get<"FLYBCK">());
  o.range.CLVG = d.Get<"CLVG">();
  o.range.DRNG_nmi = d.Get<"DRNG">();
  CruiseInputs& c = o.cruise;
  c.FBFUEL = math::FlagValue(d.Get<"FBFUEL">());
  c.ALD = d.Get<"ALD">();
  c.SFC_per_h = d.Get<"SFC">();
  c.VCRUSE_fps = d.Get<"VCRUSE">();
  c.CA = d.Get<"CA">();
  c.CB = d.Get<"CB">();
  c.WFLYX_lb = d.Get<"WFLYX">();
  c.RT_nmi = d.Get<"RT">();
  c.R1_nmi = d.Get<"R1">();
  c.R3_nmi = d.Get<"R3">();
  c.SFC1 = d.Get<"SFC1">();
  c.SFC2 = d.Get<"SFC2">();
  c.SFC3 = d.Get<"SFC3">();
  c.ALD1 = d.Get<"ALD1">();
  c.ALD2 = d.Get<"ALD2">();
  c.ALD3 = d.Get<"ALD3">();
  c.VFLY1_fps = d.Get<"VFLY1">();
  c.VFLY2_fps = d.Get<"VFLY2">();
  c.VFLY3_fps = d.Get<"VFLY3">();
  o.solids = tr::SolidMotorsFromData2(d);
  o.SINERT_lb = d.Get<"SINERT">();
  o.TSBO_s = d.Get<"TSBO">();
  return o;
}

void ApplyAscentProfile(const SynthesisOptions& o, model::ParameterSet& d1) {
  d1.Set("RFCN", {}, 7.0);
  d1.Set("CVC1", {1}, 62.0);   // PITX
  d1.Set("CVN1", {1}, 201.0);  // primary in section 1, secondary in section 2
  d1.Set("DCV1", {1}, 0.01);
  d1.Set("CVN1", {2}, 5.0);
  d1.Set("ECC1", {2}, 8.0);   // altitude
  d1.Set("ECC2", {2}, 42.0);  // inertial flight-path angle
  d1.Set("ECN1", {1}, 3.0);
  d1.Set("ECN1", {2}, 7.0);
  d1.Set("ECN2", {2}, 7.0);
  d1.Set("GIS", {1}, 1.0);
  d1.Set("GIS", {2}, 4.0);
  if (d1.Get<"SEC">() < 7.0) d1.Set("SEC", {}, 7.0);
  const std::array<double, 4> alpc{8.0, 8.0, 1.0, 1.0};
  for (int k = 1; k <= 4; ++k) d1.Set("ALPC", {k}, alpc[static_cast<size_t>(k - 1)]);
  d1.Set("SALP", {7}, 0.0);
  const std::array<double, 7> twc{6.0, 6.0, 0.0, 0.0, 6.0, 6.0, 6.0};
  for (int k = 1; k <= 7; ++k) d1.Set("TWC", {k}, twc[static_cast<size_t>(k - 1)]);
  d1.Set("STGC", {2}, 7.0);
  d1.Set("STGC", {3}, 0.0);
  d1.Set("STGC", {4}, 0.0);
  d1.Set("STGC", {5}, 0.0);
  d1.Set("STGC", {7}, 41.0);
  d1.Set("STGT", {2}, 1.0);
  d1.Set("STGT", {3}, 0.001);
  d1.Set("STGT", {4}, 0.001);
  d1.Set("STGT", {5}, 0.001);
  d1.Set("STGT", {7}, 1.0);
  d1.Set("STGD", {2}, -1.0);
  for (int k : {3, 4, 5, 7}) d1.Set("STGD", {k}, 1.0);
  d1.Set("PLD", {}, 0.0);
  if (d1.Get<"HANM">() > 0.0) {
    // Orbit targeting: insertion on apogee, perigee and true anomaly.
    if (d1.Get<"ORB">({7}) < 1.0) d1.Set("ORB", {7}, 1.0);
    d1.Set("ECC1", {2}, 101.0);
    d1.Set("ECC2", {2}, 102.0);
    d1.Set("STGC", {7}, 103.0);
    d1.Set("EC1", {2}, 0.0);
    d1.Set("EC2", {2}, 0.0);
    d1.Set("STGV", {7}, 0.0);
  }
  // TRAJA: the ballistic-impact range needs the oblate impact point at staging.
  if (o.range.FLYBCK == 4) d1.Set("ORB", {3}, 2.0);
  if (o.solids.present()) {
    // Solid strap-ons: section 1 ends at their burnout and drops their inert weight.
    d1.Set("STGV", {1}, o.TSBO_s);
    d1.Set("STGC", {1}, 0.0);
    d1.Set("STGD", {1}, 1.0);
    d1.Set("STGT", {1}, 0.001);
    d1.Set("JETW", {1}, o.SINERT_lb * o.solids.count);
  }
}

SynthesisResult Synthesize(const model::CaseInput& input, const SynthesisBudget& budget,
                           tr::FlightRecorder* final_ascent, SynthesisWorkspace* workspace,
                           const WarmStart* warm_start, WarmStart* converged_state) {
  // On the heap: the run is 38 KB, which a process's first case would
  // otherwise fault in page by page at the bottom of its stack.
  std::optional<SynthesisWorkspace> own_workspace;
  const auto owned_run = std::make_unique<Run>(input, ReadSynthesisOptions(input.synthesis), budget,
                                               workspace ? workspace : &own_workspace.emplace());
  Run& run = *owned_run;
  const SynthesisOptions& o = run.opt;
  if (const std::string why = ValidateOptions(input, o); !why.empty()) {
    Fail(run, SynthesisFailure::kInvalidInput, why);
    return std::move(run.result);
  }
  if (o.FIRE == 1 && math::FlagValue(input.trajectory.Get<"STGC">({1})) == 1) {
    // Manual §4.3.2.2 asks for STGC(1) = 1 to end section 1 on time, but code 1
    // is the geocentric radius: the original then fails the section-1
    // termination at t = 0. Section 1 ends on time, as the manual means.
    run.data1.Set("STGC", {1}, 0.0);
    run.result.notes.push_back(
        "warning: $DATA1 STGC(1) = 1 (manual §4.3.2.2) is the geocentric radius; section 1 "
        "ends on time STGV(1) = " +
        model::FormatNumber(input.trajectory.Get<"STGV">({1})) + " s from liftoff (STGC(1) = 0)");
  }
  ApplyAscentProfile(o, run.data1);
  NoteOverriddenInputs(input.trajectory, run.data1, o, &run.result.notes);
  run.fbpar = o.range.FLYBCK == 3 ? 0.0 : o.FBPAR;
  run.design_q_psf = o.QMAX_psf;
  // VEHDF: the ΔV split between the stages.
  run.isp_o = o.IVACO[4];
  run.isp_b = (1.0 - o.PERISP) * o.ISLB[0] + o.PERISP * o.IVACB[1];
  run.mu_b = input.booster.Get<"MR">({3});
  run.mu_o = std::exp((o.IDVEL_fps - run.isp_b * kG0 * std::log(run.mu_b)) / (run.isp_o * kG0));
  if (o.cruise.FBFUEL == 1) {
    run.range_factor_nmi = o.cruise.ALD / o.cruise.SFC_per_h * o.cruise.VCRUSE_fps / 1.689;
  } else {
    run.range_factor_nmi = o.cruise.VFLY2_fps / 1.689 * o.cruise.ALD2 / o.cruise.SFC2;
  }
  const double mu_o_estimate = run.mu_o;
  if (warm_start != nullptr && warm_start->has_synthesis_state) SeedFromBase(run, *warm_start);
  const Solids solids = SolidConstants(o);
  run.result.options = o;
  // The passes: at most SYNIT + 1 iterating ones and the printing one.
  run.result.passes.reserve(static_cast<size_t>(std::max(0, o.SYNIT)) + 2);
  run.result.solid_propellant_lb = solids.propellant_lb;
  run.result.solid_weight_lb = solids.weight_lb;

  bool converged = false;
  while (run.state != Run::PassState::kDone) {
    if (!SizingPass(run)) return std::move(run.result);
    SectionEndRecorder ends;
    if (!FlyAscent(run, &ends, final_ascent)) return std::move(run.result);
    // ITER8: the orbiter mass ratio the ascent needed.
    const double ignition = run.result.orbiter_ignition_weight_lb;
    const double end_weight = run.result.injection.weight_lb;
    double mu_flown = ignition / end_weight;
    if (o.NXFOB != 0) mu_flown = (ignition + run.orbiter_burned_before_staging_lb) / end_weight;
    PassRecord& record = run.result.passes.back();
    record.mu_flown = mu_flown;
    record.tolerance = std::abs(run.mu_o - mu_flown) / mu_flown;
    run.result.orbiter_mass_ratio = mu_flown;
    bool fly_return = false;
    if (run.state == Run::PassState::kLast) {
      run.state = Run::PassState::kDone;
      fly_return = o.range.FLYBCK == 5;
    } else {
      if (run.pass > o.SYNIT) {
        run.state = Run::PassState::kLast;
        run.result.notes.push_back("synthesis iteration counter exceeded at pass " +
                                   std::to_string(run.pass));
      }
      if (record.tolerance < o.TOLMU && run.pass >= 2) {
        run.state = Run::PassState::kLast;
        converged = true;
      }
      run.mu_o = mu_flown;
      UpdateRange(run);
      fly_return = o.range.FLYBCK == 5;
    }
    // The return is recorded after its ascent: the last pass's, or every
    // pass's with PRNTX(2) != 0 (sections 8..SEC follow sections 1-7).
    const bool print_return = run.state == Run::PassState::kDone || o.PRNTX[1] != 0;
    if (fly_return && !FlyReturn(run, print_return ? final_ascent : nullptr))
      return std::move(run.result);
    // The sheet (SUMOUT) is printed before this last update unless the return
    // is integrated (MAIN 6101-6166): keep the pieces the final sizing used.
    const CruiseFuel before = run.result.flyback;
    UpdateFlybackFuel(run);
    run.result.flyback_printed =
        run.state == Run::PassState::kDone && o.range.FLYBCK != 5 ? before : run.result.flyback;
  }
  // Moved, not copied (their solve histories): nothing below reads run's.
  run.result.orbiter = std::move(run.orbiter_sizing);
  run.result.booster = std::move(run.booster_sizing);
  run.result.booster_mass_ratio = run.mu_b;
  run.result.glow_lb = run.glow_lb;
  run.result.liftoff_tw_vacuum = run.liftoff_tw_vac;
  run.result.liftoff_tw_sea_level = run.liftoff_tw_sl;
  run.result.orbiter_vacuum_thrust_lb = run.result.orbiter.total_vacuum_thrust_lb;
  run.result.booster_vacuum_thrust_lb = run.result.booster.total_vacuum_thrust_lb;
  run.result.flyback_range_nmi = run.range_nmi;
  run.result.orbiter_propellant_burned_before_staging_lb = run.orbiter_burned_before_staging_lb;
  if (converged && converged_state != nullptr) {
    *converged_state = ConvergedState(run, mu_o_estimate);
  }
  run.result.data1 = run.data1;  // a copy: the workspace's set keeps its storage
  if (!converged) {
    const PassRecord& last = run.result.passes.back();
    Fail(run, SynthesisFailure::kNotConverged,
         "no convergence in SYNIT = " + std::to_string(o.SYNIT) +
             " passes: |mu_W - mu_G| / mu_G = " + model::FormatNumber(last.tolerance) +
             " > TOLMU = " + model::FormatNumber(o.TOLMU));
  }
  return std::move(run.result);
}

}  // namespace sssp::synthesis
