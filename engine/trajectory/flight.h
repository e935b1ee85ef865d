// GTSM flight: the vehicle model of one case (atmosphere, aerodynamics,
// propulsion, attitude and the equations of motion, as EQTNL puts them
// together) and the flight of the $DATA1 sections in order, as TRAJB does.
// This is the trajectory the manual's §4.2.3 describes, flown as given: the
// synthesis (later) supplies weights, thrust and areas through the same
// $DATA1 parameters. Formulas and the order of evaluation: docs/flight.md.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/atmosphere/atmosphere_table.h"
#include "engine/model/case_input.h"
#include "engine/trajectory/aerodynamics.h"
#include "engine/trajectory/attitude.h"
#include "engine/trajectory/equations_of_motion.h"
#include "engine/trajectory/geometry_outputs.h"
#include "engine/trajectory/initial_conditions.h"
#include "engine/trajectory/orbit_outputs.h"
#include "engine/trajectory/output_parameters.h"
#include "engine/trajectory/propulsion.h"
#include "engine/trajectory/sections.h"

namespace sssp::trajectory {

inline constexpr int kMaxSections = 15;

/// Everything of $DATA1 the flight reads, checked and built once per case.
struct TrajectoryInputs {
  MotionConstants motion;
  std::optional<atmosphere::AtmosphereTable> atmosphere;  ///< always set by BuildTrajectoryInputs
  AeroTables aero;
  ThrustTables thrust;
  PitchTables pitch;
  InitialConditions initial;
  int section_count = 7;       ///< SEC
  bool return_flight = false;  ///< sections flown as the booster return (AC1-AC3 choose tables)
  std::array<SectionSettings, kMaxSections> sections;
  std::array<SectionAero, kMaxSections> section_aero;
  std::array<SectionPropulsion, kMaxSections> section_propulsion;
  std::array<SectionAttitude, kMaxSections> section_attitude;
  std::optional<GeometrySetUp> geometry;  ///< launch point, targets, J frame; always set
  std::array<GeometrySectionSettings, kMaxSections> section_geometry;  ///< WOUT, target block
  std::array<OrbitOutputSettings, kMaxSections> section_orbit;         ///< ORB, HANM ...
};

/// Builds the inputs from a $DATA1 set. `fsec` is $DATA2 FSEC (0 when the
/// trajectory flies alone); `solids` the $DATA2 strap-ons (none alone).
/// nullopt with the reason in *error when a model cannot be built.
std::optional<TrajectoryInputs> BuildTrajectoryInputs(const model::ParameterSet& data1, int fsec,
                                                      const SolidMotors& solids,
                                                      std::string* error);

/// The vehicle model of one case. Holds the per-case state the original keeps
/// in COMMON (section start times and attitudes, the latest attitude, the
/// previous thrust, the linear-cotangent law, look-up hints, the maximum
/// dynamic pressure); nothing global.
class GtsmModel final : public FlightModel {
 public:
  explicit GtsmModel(const TrajectoryInputs& inputs);

  void BeginSection(int section, double t_s, const State& y) override;
  bool Derivative(double t_s, const State& y, State* dydt) override;
  bool Finalize(double t_s, const State& y) override;
  double Output(int code) const override { return outputs_.EndValue(code); }
  std::string FinalizeProblem() const override { return problem_; }

  const OutputVector& outputs() const { return outputs_; }
  /// Largest dynamic pressure seen in sections 1-3, psf, and when (the design q).
  double max_q_psf() const { return max_q_psf_; }
  double max_q_time_s() const { return max_q_time_s_; }

 private:
  // One evaluation of the model at (t, y). At the end of a step (`end_of_step`) it
  // also fills every output parameter and returns false when a table argument is
  // out of range there.
  bool Evaluate(double t_s, const State& y, bool end_of_step, State* dydt);
  AppliedForces ForcesAt(double t_s, const State& y, const AttitudeAngles& angles);

  const TrajectoryInputs& in_;
  int section_ = 1;
  std::array<double, kMaxSections> section_start_time_s_{};
  std::array<double, kMaxSections> section_start_psi_deg_{};
  double section_start_gamma_deg_ = 0.0;
  double section_start_azimuth_deg_ = 0.0;
  AttitudeAngles entry_;   // attitude at the end of the previous section
  AttitudeAngles latest_;  // attitude of the latest evaluation
  LcsState lcs_;
  PitchTableHints pitch_hints_;
  AeroLookupHints aero_hints_;
  int atmosphere_hint_ = 0;
  int thrust_hint_ = 0;
  double previous_thrust_lb_ = 0.0;
  double last_mach_ = 0.0;  // the attitude laws read the Mach of the previous evaluation
  double finalized_t_s_ = 0.0;
  double finalized_psi_deg_ = 0.0;
  bool have_finalized_ = false;
  double max_q_psf_ = 0.0;
  double max_q_time_s_ = 0.0;

  // Scratch of the current evaluation.
  OutputVector outputs_;
  std::string problem_;
  struct Evaluation {
    atmosphere::AtmosphereSample air;
    double mach = 0.0, q_psf = 0.0;
    AeroForces aero;
    PropulsionResult propulsion;
    AttitudeResult attitude;
    bool out_of_range = false;
  } now_;
};

/// How a flight ended.
struct TrajectoryResult {
  bool succeeded() const { return failure == FlightFailure::kNone && input_error.empty(); }
  std::string input_error;  ///< the inputs could not define a flight
  FlightFailure failure = FlightFailure::kNone;
  std::string message;
  double t_end_s = 0.0;
  State y_end = State::Zero();
  std::vector<SectionResult> sections;  ///< one per section flown
  std::int64_t derivative_evaluations = 0;
  std::int64_t steps = 0;
  double max_q_psf = 0.0;
};

/// Flies sections 1..SEC of $DATA1 as given, with fixed steps through section
/// `fsec` ($DATA2 FSEC; 0 for none); `recorder` (may be null) sees every
/// printed point.
TrajectoryResult FlyTrajectory(const model::ParameterSet& data1, int fsec,
                               const FlightBudget& budget, FlightRecorder* recorder);

}  // namespace sssp::trajectory
