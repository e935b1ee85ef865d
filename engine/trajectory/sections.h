// Simulation sections: one section is flown from its start state until its
// termination parameter STGC(K) crosses STGV(K) in the direction of STGD(K),
// the last step corrected until it lands within STGT(K), or until the backup
// time BCKT(K) — as the original INTGRT does it (MSC-13914 lines 3637-3884;
// manual §4.2.3.5). Then the jettison JETW(K) and the ideal-velocity reset
// VSET(K)/VINC(K) apply (TRAJB 2150-2175). Formulas and rules are in
// docs/sections.md.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>

#include "engine/model/case_input.h"
#include "engine/trajectory/equations_of_motion.h"
#include "engine/trajectory/kutta_merson.h"

namespace sssp::trajectory {

/// What a section's model gives the runner. The runner calls Derivative
/// inside steps and Finalize at the start of the section and at the end of
/// every step it keeps or judges; Output(code) returns an output parameter
/// (code >= 8) as the last Finalize computed it.
class FlightModel {
 public:
  virtual ~FlightModel() = default;
  /// Section K begins at (t_s, y): the model takes up the section's data.
  virtual void BeginSection(int section, double t_s, const State& y) = 0;
  /// dy/dt; false where undefined (the step then fails).
  virtual bool Derivative(double t_s, const State& y, State* dydt) = 0;
  /// Every output parameter at (t_s, y). False when a table argument is
  /// outside its table at this point: at the successful end of a step that
  /// ends the case (manual §4.2.3.6).
  virtual bool Finalize(double t_s, const State& y) = 0;
  virtual double Output(int code) const = 0;
  /// Why Finalize last failed (for the case's failure message).
  virtual std::string FinalizeProblem() const = 0;
};

/// Receives the printed points of a flight (XOUT(K) cadence, section starts and ends).
class FlightRecorder {
 public:
  virtual ~FlightRecorder() = default;
  enum class Point { kSectionStart, kStep, kSectionEnd };
  virtual void Record(Point point, int section, double t_s, const State& y,
                      const FlightModel& model) = 0;
};

/// The $DATA1 settings of one section.
struct SectionSettings {
  int number = 1;                 ///< K, 1..15
  TrajectoryStepControl control;  ///< STEP, HMIN, HCOEF, TOL*, HTL*, fixed through FSEC
  int termination_code = 0;       ///< STGC: <0 absolute time, 0 section time, 1-7 state, >=8 output
  double termination_value = 0.0;        ///< STGV, in the unit of the termination parameter
  double termination_tolerance = 0.001;  ///< STGT
  double termination_direction = 1.0;    ///< sign of STGD: +1 the parameter increases to STGV
  double backup_time_s = 500.0;  ///< BCKT: > 0 relative to the section start, <= 0 absolute -BCKT
  double backup_tolerance_s = 0.001;  ///< BCKTT
  int print_every = 1;                ///< XOUT: record every XOUT-th step
  double jettison_lb = 0.0;           ///< JETW: > 0 dropped; < 0 the weight becomes PLD + |JETW|
  int ideal_velocity_reset = 0;       ///< VSET 0-6
  double ideal_velocity_increment = 0.0;  ///< VINC, ft/s
  double payload_lb = 0.0;                ///< PLD (added to STGV when STGC = 7)
  bool keep_angle_cycles = false;         ///< PRIF(K) = 1: no reduction of azimuth, longitude
  bool operator==(const SectionSettings&) const = default;
};

/// Section settings from the $DATA1 set for section K, with FSEC (from $DATA2, 0 = none).
SectionSettings SectionSettingsFrom(const model::ParameterSet& data1, int section, int fsec);

/// How a section ended (the original's LOUT).
enum class SectionEnd {
  kTerminated,         ///< STGC reached STGV within STGT
  kBackupTime,         ///< ended on the backup time BCKT (message in the original)
  kBackupFailed,       ///< could not land on the backup time in 10 corrections
  kTerminationFailed,  ///< could not land within STGT in 10 corrections, or the
                       ///< condition was already passed at the section start
  kAborted,            ///< the case ends (see FlightFailure)
};

/// Why a flight could not go on.
enum class FlightFailure {
  kNone,
  kMinimumStep,       ///< step below HMIN more often than STPF allows
  kNonFinite,         ///< a state, derivative or error estimate not finite
  kDerivativeFailed,  ///< the model could not evaluate the derivative
  kTableOutOfRange,   ///< a table argument outside its table at the end of a step
  kSubterranean,      ///< altitude at or below -10,000 ft
  kBudget,            ///< the case's step or evaluation budget was spent
  kWallTime,          ///< the case's wall-clock deadline passed (FlightBudget::deadline)
};
const char* FlightFailureName(FlightFailure failure);  ///< stable code, e.g. "table_out_of_range"

/// Limits that keep one case from running forever.
struct FlightBudget {
  std::int64_t max_steps = 2'000'000;
  std::int64_t max_derivative_evaluations = 20'000'000;
  /// When the case must stop (the wall-clock budget); the default, max(), is
  /// none and reads no clock. The one input that makes a flight depend on
  /// more than its arguments: the clock is read every kDeadlineCheckSteps
  /// steps, and a flight past it fails with kWallTime.
  std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max();
  bool has_deadline() const { return deadline != std::chrono::steady_clock::time_point::max(); }
};
/// Steps between two readings of the clock against FlightBudget::deadline: a
/// step is several equations-of-motion evaluations, each far dearer than a
/// reading, so a case overruns its deadline by a few steps at most.
inline constexpr int kDeadlineCheckSteps = 8;

struct SectionResult {
  int number = 0;  ///< K
  SectionEnd end = SectionEnd::kTerminated;
  FlightFailure failure = FlightFailure::kNone;
  std::string message;  ///< human-readable, for ends other than kTerminated
  int steps = 0;        ///< steps kept
  int corrections = 0;  ///< re-steps to land on STGV or the backup time
  /// Where the section ended, before its jettison and ideal-velocity reset
  /// (for kAborted: the last point kept).
  double t_end_s = 0.0;
  State y_end = State::Zero();
};

/// What a flight's integrator calls at every stage: `Model`'s Derivative,
/// named by its type. For a final model (GtsmModel) the call is direct and
/// may be inlined into the stage; no std::function stands between them.
template <typename Model>
struct ModelDerivative {
  Model* model = nullptr;
  bool operator()(double t_s, const State& y, State* dydt) const {
    return model->Derivative(t_s, y, dydt);
  }
  explicit operator bool() const { return model != nullptr; }
};

/// The integrator of a flight of `Model`.
template <typename Model>
using ModelIntegrator = KuttaMersonIntegrator<kStateCount, ModelDerivative<Model>>;

/// Flies one section from (*t_s, *y), leaving the end point there. The
/// integrator's derivative must be `model`'s. Does not allocate. (The
/// flight of the vehicle model has its own overload, flight.h, whose
/// integrator calls the model directly; this one serves any FlightModel.)
SectionResult FlySection(const SectionSettings& settings, FlightModel& model,
                         TrajectoryIntegrator& integrator, const FlightBudget& budget, double* t_s,
                         State* y, FlightRecorder* recorder);

/// After every step: over a pole latitude folds back (phi -> +-180 - phi) and
/// azimuth and longitude turn by 180 deg; then, unless PRIF(K) = 1, both are
/// reduced into [0, 360) (INTGRT 3763-3786).
void NormalizeAngles(bool keep_angle_cycles, State* y);

/// The end-of-section weight jettison and ideal-velocity reset (TRAJB 2150-2175).
void ApplySectionEnd(const SectionSettings& settings, State* y);

}  // namespace sssp::trajectory
