// GTSM flight: the vehicle model of one case (atmosphere, aerodynamics,
// propulsion, attitude and the equations of motion, as EQTNL puts them
// together) and the flight of the $DATA1 sections in order, as TRAJB does.
// This is the trajectory the manual's §4.2.3 describes, flown as given: the
// synthesis (later) supplies weights, thrust and areas through the same
// $DATA1 parameters. Formulas and the order of evaluation: docs/flight.md.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <span>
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
  bool operator==(const TrajectoryInputs&) const = default;
};

/// Builds the inputs from a $DATA1 set. `fsec` is $DATA2 FSEC (0 when the
/// trajectory flies alone); `solids` the $DATA2 strap-ons (none alone).
/// nullopt with the reason in *error when a model cannot be built.
std::optional<TrajectoryInputs> BuildTrajectoryInputs(const model::ParameterSet& data1, int fsec,
                                                      const SolidMotors& solids,
                                                      std::string* error);

/// The trajectory inputs of one pass, built once and then brought up to date
/// for each trial $DATA1 of a GIS block: only the pieces (the Earth and
/// motion constants, atmosphere, aerodynamic, thrust and pitch tables, the
/// initial conditions and geometry, SEC, each section's settings) that read
/// an element the trial changed are built again. Which elements a piece read
/// is recorded while it is built (model::ParameterSet::RecordReads), so the
/// result equals BuildTrajectoryInputs of the same set, whatever changed
/// (tests/engine/trajectory/flight_test.cpp holds them equal). docs/flight.md.
class TrajectoryInputsCache final {
 public:
  TrajectoryInputsCache(int fsec, const SolidMotors& solids, bool return_flight);

  /// The inputs of another FSEC, strap-on set or kind of flight: the next
  /// call builds everything afresh unless all three are unchanged (then the
  /// cache carries on, rebuilding only what changed).
  void Retarget(int fsec, const SolidMotors& solids, bool return_flight);

  /// The inputs for `data1`, valid until the next call; null with the
  /// reason in *error (as BuildTrajectoryInputs gives it) when they cannot
  /// be built.
  const TrajectoryInputs* For(const model::ParameterSet& data1, std::string* error);
  /// Pieces built by the calls so far (a full build is 7 + kMaxSections).
  std::int64_t pieces_built() const { return pieces_built_; }

 private:
  bool BuildPieces(std::uint32_t pieces, std::string* error);

  int fsec_;
  SolidMotors solids_;
  bool return_flight_;
  std::optional<model::ParameterSet> data1_;  ///< the set the inputs stand for; none: unbuilt
  std::unique_ptr<TrajectoryInputs> inputs_;  ///< made by the first full build
  std::vector<std::uint32_t> readers_;  ///< per $DATA1 element: the pieces that read it
  std::int64_t pieces_built_ = 0;
};

/// The linear-cotangent bookkeeping of one iterated GIS block (TRAJB
/// 2090-2104): a law set up in a section first_section..last_section takes its
/// end time by LinearCotangentEndTime with the block's L; elsewhere L = 0.
struct LcsBlockContext {
  int first_section = 0;             ///< the sections of the block's trajectories
  int last_section = 0;              ///< (the block's restart section .. its largest ECN)
  int control_variables = 0;         ///< L, 1..3
  bool first_trajectory = true;      ///< the first trajectory of the block (W(9) <= 1.5)
  double previous_end_time_s = 0.0;  ///< t_f of the block's previous trajectory, absolute s
  /// The block of section k among `blocks`, or null.
  static const LcsBlockContext* Of(std::span<const LcsBlockContext> blocks, int section);
};

/// The vehicle model of one case. Holds the per-case state the original keeps
/// in COMMON (section start times and attitudes, the latest attitude, the
/// previous thrust, the linear-cotangent law, look-up hints, the maximum
/// dynamic pressure); nothing global.
class GtsmModel final : public FlightModel {
 public:
  /// What carries from one section to the next: a flight restarted at a
  /// section with this memory and the state there flies on exactly as the
  /// uninterrupted flight would.
  struct Memory {
    int section = 1;
    std::array<double, kMaxSections> section_start_time_s{};   ///< TS(K)
    std::array<double, kMaxSections> section_start_psi_deg{};  ///< PS(K)
    double section_start_gamma_deg = 0.0;
    double section_start_azimuth_deg = 0.0;
    AttitudeAngles entry;   ///< attitude at the end of the previous section
    AttitudeAngles latest;  ///< attitude of the latest evaluation
    LcsState lcs;
    PitchTableHints pitch_hints;
    AeroLookupHints aero_hints;
    int atmosphere_hint = 0;
    int thrust_hint = 0;
    double previous_thrust_lb = 0.0;
    double last_mach = 0.0;  ///< the attitude laws read the Mach of the previous evaluation
    double finalized_t_s = 0.0;
    double finalized_psi_deg = 0.0;
    bool have_finalized = false;
    double max_q_psf = 0.0;
    double max_q_time_s = 0.0;
    double max_load_g = 0.0;  ///< largest output 35 of the return flight (SV(42))
    OutputVector outputs;     ///< the output parameters keep what they had (the original's Z)
  };
  /// The memory at the launch: the attitude from the initial conditions.
  static Memory LaunchMemory(const TrajectoryInputs& inputs);

  explicit GtsmModel(const TrajectoryInputs& inputs);
  GtsmModel(const TrajectoryInputs& inputs, const Memory& memory);

  void BeginSection(int section, double t_s, const State& y) override;
  bool Derivative(double t_s, const State& y, State* dydt) override;
  bool Finalize(double t_s, const State& y) override;
  double Output(int code) const override { return m_.outputs.EndValue(code); }
  std::string FinalizeProblem() const override { return problem_; }

  /// The iterated blocks of this flight (the span must outlive the flight).
  void set_lcs_blocks(std::span<const LcsBlockContext> blocks) { lcs_blocks_ = blocks; }

  const Memory& memory() const { return m_; }
  const OutputVector& outputs() const { return m_.outputs; }
  /// Largest dynamic pressure seen in sections 1-3, psf, and when (the design q).
  double max_q_psf() const { return m_.max_q_psf; }
  double max_q_time_s() const { return m_.max_q_time_s; }
  /// The linear-cotangent law last set up.
  const LcsState& lcs() const { return m_.lcs; }

 private:
  // One evaluation of the model at (t, y). At the end of a step (`end_of_step`) it
  // also fills every output parameter and returns false when a table argument is
  // out of range there.
  bool Evaluate(double t_s, const State& y, bool end_of_step, State* dydt);
  AppliedForces ForcesAt(double t_s, const State& y, const AttitudeAngles& angles);

  const TrajectoryInputs& in_;
  Memory m_;
  std::span<const LcsBlockContext> lcs_blocks_;

  // Scratch of the current evaluation.
  std::string problem_;
  // The sines and cosines of the last evaluation's angles (results do not
  // depend on it: a remembered value is the value computed afresh).
  TrigMemo trig_memo_;
  struct Evaluation {
    atmosphere::AtmosphereSample air;
    double mach = 0.0, q_psf = 0.0;
    AeroForces aero;
    PropulsionResult propulsion;
    AttitudeResult attitude;
    bool out_of_range = false;
  } now_;
};

/// The integrator of the vehicle model's flight: every stage calls
/// GtsmModel::Derivative directly.
using GtsmIntegrator = ModelIntegrator<GtsmModel>;

/// FlySection (sections.h) for the vehicle model.
SectionResult FlySection(const SectionSettings& settings, GtsmModel& model,
                         GtsmIntegrator& integrator, const FlightBudget& budget, double* t_s,
                         State* y, FlightRecorder* recorder);

/// A flight stopped at the start of section `next_section`: what a GIS block
/// restarts from, and the booster return's start (GTSM, TRAJB's ST/ZS save).
struct FlightCheckpoint {
  int next_section = 1;
  double t_s = 0.0;
  State y = State::Zero();
  GtsmModel::Memory model;
  int below_minimum_events = 0;  ///< the STPF count so far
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
  /// The attitude at the end of each section flown (sigma, alpha, lambda, psi).
  std::vector<AttitudeAngles> section_end_attitudes;
  /// Every output parameter at the end of the flight (e.g. 95, the range to the target).
  OutputVector end_outputs;
  std::int64_t derivative_evaluations = 0;
  std::int64_t steps = 0;
  double max_q_psf = 0.0;
  double max_load_g = 0.0;  ///< largest total load factor (output 35) of a return flight, g
  /// t_f of the last linear-cotangent law set up, absolute s (NaN: none).
  double lcs_end_time_s = std::numeric_limits<double>::quiet_NaN();
};

/// Which sections a flight flies and from where.
struct FlightPlan {
  int first_section = 1;
  int last_section = 1;
  /// null: from the launch (first_section must be 1); else from this state,
  /// whose next_section must be first_section.
  const FlightCheckpoint* start = nullptr;
  std::vector<LcsBlockContext> lcs_blocks;  ///< the iterated blocks among the sections
};

/// `*result` as a default TrajectoryResult, keeping the storage of its vectors
/// and strings for the next flight.
void ClearKeepingStorage(TrajectoryResult* result);

/// Flies `plan` with built inputs; *end_state (may be null) receives the state
/// at the start of the section after the last one flown (after its jettison
/// and ideal-velocity reset), when the flight succeeded.
TrajectoryResult FlySections(const TrajectoryInputs& inputs, const FlightPlan& plan,
                             const FlightBudget& budget, FlightRecorder* recorder,
                             FlightCheckpoint* end_state);

/// As above, into *result, whose vectors keep their storage: a caller that
/// flies trial after trial (a GIS block) reuses one result and allocates
/// nothing per flight. *result is overwritten whole.
void FlySections(const TrajectoryInputs& inputs, const FlightPlan& plan, const FlightBudget& budget,
                 FlightRecorder* recorder, FlightCheckpoint* end_state, TrajectoryResult* result);

/// Flies the ascent of $DATA1 as given, sections 1..min(SEC, 7) (sections
/// 8..SEC are the booster return, flown from the staging state by
/// FlyReturnWithIteration), with fixed steps through section `fsec` ($DATA2
/// FSEC; 0 for none); `recorder` (may be null) sees every printed point.
TrajectoryResult FlyTrajectory(const model::ParameterSet& data1, int fsec,
                               const FlightBudget& budget, FlightRecorder* recorder);

}  // namespace sssp::trajectory
