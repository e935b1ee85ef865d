// The synthesis driver: the iteration that makes the sized stages and the
// flown ascent agree (manual §2.3.1 and §4.3; original MAIN 6069-6173, WTVOL
// 4387-4676, TAMPER 5593-5847, TRAJC 792-924, ITER8 730-791, VEHDF 38-199,
// RANGE 200-386). Every step, option and override: docs/synthesis.md.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "engine/model/case_input.h"
#include "engine/synthesis/flyback.h"
#include "engine/synthesis/warm_start.h"
#include "engine/trajectory/gis_flight.h"
#include "engine/weights/stage_sizing.h"

namespace sssp::synthesis {

/// Ambient pressure (psia) the solid strap-ons' sea-level thrust is taken at,
/// AS - 14.69 SAE (VEHDF; not the trajectory's P0).
inline constexpr double kSolidSeaLevelPressure_psia = 14.69;

/// Stable failure codes of a synthesis.
enum class SynthesisFailure {
  kNone,
  kInvalidInput,    ///< the case cannot be synthesized as given (message names the input)
  kSizing,          ///< a stage sizing failed (message carries its code)
  kFixedThrustLow,  ///< WTVOL: the T/W feedback estimate X >= 0.88 (thrust too low)
  kAscent,          ///< the ascent (GIS block or a section) failed
  kReturnFlight,    ///< the integrated booster return (FLYBCK 5) failed
  kNotConverged,    ///< SYNIT passes without |mu_W - mu_G| / mu_G < TOLMU
  kBudget,          ///< the case's step or evaluation budget was spent
  kWallTime,        ///< the case's wall-clock deadline passed (SynthesisBudget::deadline)
  kSubterranean,    ///< a trajectory went below -10,000 ft (GTSM: "VEHICLE ATTEMPTED SUBTERRANEAN
                    ///< FLIGHT")
};
const char* SynthesisFailureName(SynthesisFailure failure);  ///< e.g. "synthesis_not_converged"

/// The $DATA2 inputs, typed (manual §4.2.2).
struct SynthesisOptions {
  double IDVEL_fps = 0.0;
  std::array<double, 4> IVACB{}, ISLB{},
      TFCTRB{};  ///< booster Isp (s) and thrust factors, sections 1-4
  std::array<double, 7> IVACO{}, ISLO{}, TFCTRO{};  ///< orbiter, sections 1-7
  double PERISP = 0.81;
  double QMAX_psf = 550.0, QMXS_psf = 900.0;
  int SYNIT = 5;
  double TOLMU = 5e-4;
  double TRATIO = 1.0, TWLO = 1.371, TOLTW = 0.001;
  int TWLOI = -1;
  int FIRE = 2, BOOTW = 0, NXFOB = 0;
  int FSEC = 0;
  double WOREQ_lb = 0.0, WPOREQ_lb = 0.0, GWREQ_lb = 3.5e6;
  double FBPAR = 250.0;
  int SLVOUT = 0, WTOUT = 0;
  int COPIES = 6;
  std::array<int, 3> PRNTX{};
  RangeInputs range;    ///< FLYBCK, CLVG, DRNG (target log10 q filled from $DATA1 EC1(1))
  CruiseInputs cruise;  ///< FBFUEL and its inputs
  // Solid strap-ons (SOLID > 0): the motors as the trajectory flies them
  // (SOLID, AS, BS, SISP, SAE), their inert weight and burn time.
  trajectory::SolidMotors solids;
  double SINERT_lb = 0.0, TSBO_s = 0.0;
};
SynthesisOptions ReadSynthesisOptions(const model::ParameterSet& data2);

/// One basic synthesis pass (WTVOL sizing, ascent, ITER8).
struct PassRecord {
  int pass = 0;
  double mu_sized = 0.0;   ///< orbiter MR(3) the stages were sized with (WTVOL MU)
  double mu_flown = 0.0;   ///< orbiter mass ratio the ascent needed (GTSM MU)
  double tolerance = 0.0;  ///< |mu_sized - mu_flown| / mu_flown
  double glow_lb = 0.0;
  int sizings = 0;       ///< stage-pair sizings in this pass (option loops included)
  int trajectories = 0;  ///< trajectories flown by the GIS blocks
};

/// Conditions at one point of the ascent (from the section-end outputs).
struct FlightPoint {
  double time_s = 0.0, altitude_ft = 0.0, velocity_relative_fps = 0.0;
  double flight_path_angle_relative_deg = 0.0, velocity_inertial_fps = 0.0;
  double flight_path_angle_inertial_deg = 0.0, inclination_deg = 0.0, q_psf = 0.0;
  double weight_lb = 0.0, ideal_velocity_fps = 0.0, downrange_angle_deg = 0.0;
  double impact_angle_deg = 0.0;
  /// Perigee and apogee altitudes (outputs 99, 100; need ORB >= 1 in the section).
  double perigee_altitude_ft = 0.0, apogee_altitude_ft = 0.0;
  double gravity_loss_fps = 0.0, drag_loss_fps = 0.0, misalignment_loss_fps = 0.0;
};

struct SynthesisResult {
  bool succeeded() const { return failure == SynthesisFailure::kNone; }
  SynthesisOptions options;  ///< the $DATA2 inputs the case ran with
  SynthesisFailure failure = SynthesisFailure::kNone;
  std::string message;
  /// What the original would print as messages, and where this case parts
  /// from the original (e.g. the negative flyback-fuel gallon guard).
  std::vector<std::string> notes;
  /// Stage sizing evaluations, all passes, whose JP-4 flyback-fuel gallon
  /// count was negative (StageSizing::abf_negative_gallon_evaluations): the
  /// original fails there, this case went on. The summary sheet says so.
  int abf_negative_gallon_evaluations = 0;

  std::vector<PassRecord> passes;
  int sizings = 0;       ///< stage-pair sizings, all passes
  int trajectories = 0;  ///< trajectories flown, all passes
  std::int64_t rhs_evaluations = 0, integration_steps = 0;

  weights::StageSizing orbiter, booster;  ///< the final (printing-pass) sizings
  /// $DATA2 WTOUT != 0: every stage-pair sizing of every pass, in order (the
  /// original prints each one); empty otherwise.
  std::vector<std::pair<weights::StageSizing, weights::StageSizing>> intermediate_sizings;
  double orbiter_mass_ratio = 0.0;  ///< GTSM mu of the last pass
  double booster_mass_ratio = 0.0;  ///< booster MR(3)
  double orbiter_ignition_weight_lb = 0.0;
  double glow_lb = 0.0;  ///< stack liftoff weight incl. solids
  double liftoff_tw_vacuum = 0.0, liftoff_tw_sea_level = 0.0;
  double booster_vacuum_thrust_lb = 0.0, orbiter_vacuum_thrust_lb = 0.0;
  double max_q_psf = 0.0;  ///< largest q of sections 1-3 (the next design q)
  FlightPoint staging, injection;
  double total_ideal_velocity_fps = 0.0;  ///< ideal velocity at the end of section RFCN = 7
  double booster_ideal_velocity_fps = 0.0;
  double orbiter_burn_time_s = 0.0, booster_burn_time_s = 0.0;
  double flyback_range_nmi = 0.0;
  /// The cruise fuel of the last flyback-fuel update (after the last pass).
  CruiseFuel flyback;
  /// The pieces as the summary sheet prints them: those the final sizing's
  /// C(214) came from (FLYBCK 5: the final update, made before the sheet).
  CruiseFuel flyback_printed;
  double entry_bank_deg = 0.0;  ///< FLYBCK 1: the entry bank angle of the range method
  /// FLYBCK 5: the end of the integrated return (output codes 95, 8, 5, 6, 94)
  /// and its largest load factor.
  struct ReturnEnd {
    double surface_range_nmi = 0.0, altitude_ft = 0.0, latitude_deg = 0.0, longitude_deg = 0.0;
    double azimuth_difference_deg = 0.0, max_load_g = 0.0;
  } return_end;
  double solid_propellant_lb = 0.0, solid_weight_lb = 0.0;
  double orbiter_propellant_burned_before_staging_lb = 0.0;  ///< SE(40), NXFOB != 0
  std::vector<trajectory::GisBlockOutcome> ascent_blocks;    ///< GIS blocks of the final ascent
  std::vector<trajectory::GisBlockOutcome> return_blocks;
  model::ParameterSet data1{model::Block::kData1};  ///< $DATA1 as the final ascent flew it
};

struct SynthesisBudget {
  std::int64_t max_integration_steps = 2'000'000;
  std::int64_t max_rhs_evaluations = 20'000'000;
  /// When the case must stop; max(), the default, is none (no clock is read).
  /// Checked before every flight and every few steps inside it
  /// (trajectory::FlightBudget::deadline).
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
};

/// What one worker keeps from one case to the next: the trajectory inputs of
/// the ascent and of the return (their tables, section settings and the
/// readers of every $DATA1 element), which the next case brings up to date,
/// rebuilding only the pieces whose elements differ from the last pass of
/// the case before, and whose storage it reuses. A result never depends on
/// the workspace: the inputs it gives equal a fresh build
/// (tests/engine/trajectory/flight_test.cpp), so a case gives the same
/// result, bit for bit, whichever worker ran what before it
/// (tests/engine/synthesis/synthesis_test.cpp). One case at a time uses it.
struct SynthesisWorkspace {
  trajectory::TrajectoryInputsCache ascent{0, trajectory::SolidMotors{}, false};
  trajectory::TrajectoryInputsCache return_flight{0, trajectory::SolidMotors{}, true};
  /// Storage only, no values a case reads: the GIS blocks' trials, and the
  /// last ascent's and return's iterated flights, reused by the next pass and
  /// case so that a warm worker's flights allocate (almost) nothing.
  trajectory::GisScratch gis;
  trajectory::IteratedFlightResult ascent_flight, return_flight_result;
  /// The case's stage sets and $DATA1 as the synthesis changes them, each
  /// pass; a case copies its own over them first.
  model::ParameterSet orbiter{model::Block::kData3}, booster{model::Block::kData3};
  model::ParameterSet data1{model::Block::kData1};
};

/// Runs the synthesis of one case. Never throws for anything the input can do.
/// `warm_start` (may be null: a cold start, as the original's first case)
/// seeds the first pass with a base case's converged state; a case that
/// converges writes its own into `converged_state` (may be null). Every warm
/// seed is a start value only (docs/synthesis.md, "Warm starts").
/// `final_ascent` (may be null) sees every printed point of the last pass's
/// ascent, the one the summary sheet reports, followed with FLYBCK = 5 by its
/// booster return (sections 8..SEC) — and with $DATA2 PRNTX(2) != 0 every
/// pass's ascent (and return) before it, in order (each ascent starts at
/// section 1). `workspace` (may be null: the case uses one of its own) is
/// the worker's, carried from its previous case.
SynthesisResult Synthesize(const model::CaseInput& input, const SynthesisBudget& budget,
                           trajectory::FlightRecorder* final_ascent = nullptr,
                           SynthesisWorkspace* workspace = nullptr,
                           const WarmStart* warm_start = nullptr,
                           WarmStart* converged_state = nullptr);

/// The compiled-in ascent profile (TRAJC): what the synthesis writes over the
/// user's $DATA1 before the first pass. Exposed for tests and docs.
void ApplyAscentProfile(const SynthesisOptions& options, model::ParameterSet& data1);

}  // namespace sssp::synthesis
