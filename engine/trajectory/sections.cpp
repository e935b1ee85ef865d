#include "engine/trajectory/sections.h"

#include <cmath>

#include "engine/math/flags.h"
#include "engine/trajectory/flight.h"
#include "engine/trajectory/initial_conditions.h"

namespace sssp::trajectory {
namespace {

// The original allows ten corrections of the last step to land on STGV and
// ten to land on the backup time (INTGRT ICYC, KCYC).
constexpr int kMaxCorrections = 10;
// Below this altitude the flight is underground and the case ends (INTGRT 3821).
constexpr double kSubterranean_ft = -10000.0;

}  // namespace

const char* FlightFailureName(FlightFailure failure) {
  switch (failure) {
    case FlightFailure::kNone:
      return "none";
    case FlightFailure::kMinimumStep:
      return "step_below_minimum";
    case FlightFailure::kNonFinite:
      return "non_finite_state";
    case FlightFailure::kDerivativeFailed:
      return "derivative_failed";
    case FlightFailure::kTableOutOfRange:
      return "table_out_of_range";
    case FlightFailure::kSubterranean:
      return "subterranean";
    case FlightFailure::kBudget:
      return "budget_exceeded";
    case FlightFailure::kWallTime:
      return "wall_time_exceeded";
  }
  return "unknown";
}

SectionSettings SectionSettingsFrom(const model::ParameterSet& d, int k, int fsec) {
  SectionSettings s;
  s.number = k;
  s.control.step_s = d.Get<"STEP">({k});
  s.control.min_step_s = d.Get<"HMIN">({k});
  s.control.growth_factor = d.Get<"HCOEF">({k});
  s.control.reduction_factor = d.Get<"RCOEF">({k});
  const std::array<double, 8> tol = {d.Get<"TOL1">({k}), d.Get<"TOL2">({k}), d.Get<"TOL3">({k}),
                                     d.Get<"TOL4">({k}), d.Get<"TOL5">({k}), d.Get<"TOL6">({k}),
                                     d.Get<"TOL7">({k}), d.Get<"TOL8">({k})};
  const std::array<double, 8> htl = {d.Get<"HTL1">({k}), d.Get<"HTL2">({k}), d.Get<"HTL3">({k}),
                                     d.Get<"HTL4">({k}), d.Get<"HTL5">({k}), d.Get<"HTL6">({k}),
                                     d.Get<"HTL7">({k}), d.Get<"HTL8">({k})};
  s.control.upper_tolerance = ExpandSectionTolerances(tol);
  s.control.lower_tolerance = ExpandSectionTolerances(htl);
  s.control.fixed_step = k <= fsec;
  s.control.abort_on_min_step = std::max(0, math::FlagValue(d.Get<"STPF">()));
  s.termination_code = math::FlagValue(d.Get<"STGC">({k}));
  s.termination_value = d.Get<"STGV">({k});
  s.termination_tolerance = d.Get<"STGT">({k});
  s.termination_direction = d.Get<"STGD">({k}) < 0.0 ? -1.0 : 1.0;
  s.backup_time_s = d.Get<"BCKT">({k});
  s.backup_tolerance_s = d.Get<"BCKTT">({k});
  s.print_every = std::max(1, math::FlagValue(d.Get<"XOUT">({k})));
  s.jettison_lb = d.Get<"JETW">({k});
  s.ideal_velocity_reset = math::FlagValue(d.Get<"VSET">({k}));
  s.ideal_velocity_increment = d.Get<"VINC">({k});
  s.payload_lb = d.Get<"PLD">();
  s.keep_angle_cycles = d.Get<"PRIF">({k}) > 0.5;
  return s;
}

void NormalizeAngles(bool keep_angle_cycles, State* y) {
  State& s = *y;
  if (std::fabs(s[state::kLatitude]) >= 90.0) {
    s[state::kLatitude] = (s[state::kLatitude] < 0.0 ? -180.0 : 180.0) - s[state::kLatitude];
    s[state::kAzimuth] += 180.0;
    s[state::kLongitude] += 180.0;
  }
  if (keep_angle_cycles) return;
  s[state::kAzimuth] = CycleAngle_deg(s[state::kAzimuth]);
  s[state::kLongitude] = CycleAngle_deg(s[state::kLongitude]);
}

void ApplySectionEnd(const SectionSettings& settings, State* y) {
  State& s = *y;
  if (std::fabs(settings.jettison_lb) >= 1e-5) {
    s[state::kWeight] = settings.jettison_lb > 0.0 ? s[state::kWeight] - settings.jettison_lb
                                                   : settings.payload_lb - settings.jettison_lb;
  }
  const double vinc = settings.ideal_velocity_increment;
  switch (settings.ideal_velocity_reset) {
    case 1:
    case 6:
      s[state::kIdealVelocity] = vinc;
      break;
    case 2:
      s[state::kGravityLoss] = s[state::kDragLoss] = s[state::kMisalignmentLoss] = 0.0;
      s[state::kIdealVelocity] = vinc;
      break;
    case 3:
      s[state::kIdealVelocity] += vinc;
      break;
    case 4:
      s[state::kGravityLoss] += vinc;
      s[state::kDragLoss] += vinc;
      s[state::kMisalignmentLoss] += vinc;
      s[state::kIdealVelocity] += vinc;
      break;
    case 5:
      s[state::kGravityLoss] = s[state::kDragLoss] = s[state::kMisalignmentLoss] = 0.0;
      s[state::kIdealVelocity] += vinc;
      break;
    default:
      break;
  }
}

namespace {

// One body for every model and integrator type: the vehicle model's flight
// instantiates it with its own types, so that its derivative is called directly.
template <typename Model, typename Integrator>
SectionResult FlySectionSteps(const SectionSettings& settings, Model& model, Integrator& integrator,
                              const FlightBudget& budget, double* t_s, State* y,
                              FlightRecorder* recorder) {
  SectionResult result;
  integrator.set_control(settings.control);
  const double t_start = *t_s;
  model.BeginSection(settings.number, t_start, *y);
  auto abort = [&](FlightFailure failure, std::string message) {
    result.end = SectionEnd::kAborted;
    result.failure = failure;
    result.message = "section " + std::to_string(settings.number) + ": " + std::move(message);
    return result;
  };
  if (!model.Finalize(t_start, *y)) {
    return abort(FlightFailure::kTableOutOfRange, model.FinalizeProblem());
  }
  if (recorder)
    recorder->Record(FlightRecorder::Point::kSectionStart, settings.number, *t_s, *y, model);

  const int code = settings.termination_code;
  const double direction = settings.termination_direction;
  const double tolerance = settings.termination_tolerance;
  double target = settings.termination_value;
  if (code == 0) target += t_start;              // section time
  if (code == 7) target += settings.payload_lb;  // weight: STGV excludes PLD
  const double backup_time =
      settings.backup_time_s > 0.0 ? settings.backup_time_s + t_start : -settings.backup_time_s;
  auto parameter = [&](double t, const State& s) {
    if (code <= 0) return t;
    if (code <= 7) return s[code - 1];
    return model.Output(code);
  };
  // Already past the condition at the section start: the section fails at once.
  if ((code > 0 && direction * (parameter(t_start, *y) - target) > tolerance) ||
      (code < 0 && t_start - target > tolerance)) {
    result.end = SectionEnd::kTerminationFailed;
    result.message = "section " + std::to_string(settings.number) +
                     ": the termination condition was already passed at the section start";
    if (recorder)
      recorder->Record(FlightRecorder::Point::kSectionEnd, settings.number, *t_s, *y, model);
    return result;
  }

  double h = settings.control.step_s;
  double previous_parameter = code >= 8 ? model.Output(code) : 0.0;  // QQ of the original
  bool correcting = false;         // the last step passed STGV: re-step from the same start
  bool backup_correcting = false;  // the last step passed the backup time
  int corrections_left = kMaxCorrections, backup_corrections_left = kMaxCorrections;
  State start_derivative;  // k0 at the start point while correcting
  State end_derivative;
  State candidate;
  for (int step_count = 0;; ++step_count) {
    const IntegratorStatistics& stats = integrator.statistics();
    if (stats.steps_taken >= budget.max_steps ||
        stats.derivative_evaluations >= budget.max_derivative_evaluations) {
      return abort(FlightFailure::kBudget, "the case's budget of steps or evaluations is spent");
    }
    if (budget.has_deadline() && step_count % kDeadlineCheckSteps == 0 &&
        std::chrono::steady_clock::now() >= budget.deadline) {
      return abort(FlightFailure::kWallTime, "the case's wall-clock budget is spent");
    }
    // A step under the step control, or, while landing on STGV, a re-step of the
    // corrected size from the same start with no tolerance judgement (INTGRT 3754).
    // A correction starts from the step the trial actually took (INTGRT's H,
    // halved by the error control if it had to be), not the one proposed.
    candidate = *y;
    const StepResult<kStateCount> step =
        correcting ? integrator.StepOfSize(*t_s, &candidate, h, start_derivative)
                   : integrator.Step(*t_s, &candidate, h);
    switch (step.status) {
      case StepStatus::kAccepted:
      case StepStatus::kBelowMinimumContinued:
        break;
      case StepStatus::kBelowMinimumAbort:
        return abort(FlightFailure::kMinimumStep,
                     "the step needed is below HMIN more often than STPF allows");
      case StepStatus::kDerivativeFailed:
        return abort(FlightFailure::kDerivativeFailed, "the derivative is undefined");
      case StepStatus::kNonFinite:
        return abort(FlightFailure::kNonFinite, "a state or derivative is not finite");
    }
    const double t1 = *t_s + step.step_taken_s;
    NormalizeAngles(settings.keep_angle_cycles, &candidate);
    if (!model.Finalize(t1, candidate)) {
      return abort(FlightFailure::kTableOutOfRange, model.FinalizeProblem());
    }
    auto finish = [&](SectionEnd end, const char* message) {
      *t_s = t1;
      *y = candidate;
      result.end = end;
      result.steps += 1;
      if (*message) result.message = "section " + std::to_string(settings.number) + ": " + message;
      if (recorder)
        recorder->Record(FlightRecorder::Point::kSectionEnd, settings.number, *t_s, *y, model);
      return result;
    };
    // Re-steps start from the kept point; the first one needs its derivative.
    auto start_correcting = [&]() {
      if (correcting) return true;
      correcting = true;
      return integrator.EvaluateDerivative(*t_s, *y, &start_derivative);
    };
    const double value = parameter(t1, candidate);
    if (code <= 0) {
      // Time: land within STGT of the target time (INTGRT label 27).
      if (std::fabs(target - t1) <= tolerance) return finish(SectionEnd::kTerminated, "");
      if (t1 > target || correcting) {
        if (!start_correcting())
          return abort(FlightFailure::kDerivativeFailed, "the derivative is undefined");
        if (corrections_left-- <= 0) {
          return finish(SectionEnd::kTerminationFailed, "could not land on the section's end time");
        }
        ++result.corrections;
        h = step.step_taken_s + (target - t1);
        continue;
      }
    } else {
      const bool short_of =
          direction * (value - target) < 0.0 && std::fabs(value - target) > tolerance;
      // The backup time ends the section when the condition has not come first.
      if (std::fabs(backup_time - t1) <= settings.backup_tolerance_s && short_of) {
        return finish(SectionEnd::kBackupTime, "ended on the backup time BCKT");
      }
      if ((t1 > backup_time && short_of) || backup_correcting) {
        backup_correcting = true;
        if (backup_corrections_left-- <= 0) {
          return finish(SectionEnd::kBackupFailed, "could not land on the backup time BCKT");
        }
        ++result.corrections;
        h = step.step_taken_s + (backup_time - t1);
        if (!(h > 0.0)) return finish(SectionEnd::kBackupFailed, "the backup time is behind");
        continue;
      }
      if (std::fabs(target - value) <= tolerance) return finish(SectionEnd::kTerminated, "");
      if (direction * (value - target) > 0.0 || correcting) {
        if (!start_correcting())
          return abort(FlightFailure::kDerivativeFailed, "the derivative is undefined");
        if (corrections_left-- <= 0) {
          return finish(SectionEnd::kTerminationFailed,
                        "could not land within STGT of STGV in 10 corrections");
        }
        ++result.corrections;
        double slope = 0.0;
        if (code <= 7) {
          // A state: Newton on its derivative at the end of the trial step.
          if (!integrator.EvaluateDerivative(t1, candidate, &end_derivative)) {
            return abort(FlightFailure::kDerivativeFailed, "the derivative is undefined");
          }
          slope = end_derivative[code - 1];
        } else {
          // An output parameter: secant from the last kept point.
          slope = (value - previous_parameter) / step.step_taken_s;
        }
        if (slope == 0.0 || !std::isfinite(slope)) {
          return finish(SectionEnd::kTerminationFailed,
                        "the termination parameter does not change");
        }
        // The corrected step may come out negative (the derivative at the trial
        // end is much smaller than over the step, e.g. thrust throttled with the
        // weight): the original keeps it (INTGRT label 35), so the next re-step
        // runs back from the kept point and the next correction comes forward.
        h = step.step_taken_s - (value - target) / slope;
        if (h == 0.0 || !std::isfinite(h)) {
          return finish(SectionEnd::kTerminationFailed, "the corrected step is zero or undefined");
        }
        continue;
      }
    }
    // Keep the step.
    previous_parameter = value;
    *t_s = t1;
    *y = candidate;
    ++result.steps;
    if (recorder && result.steps % settings.print_every == 0) {
      recorder->Record(FlightRecorder::Point::kStep, settings.number, *t_s, *y, model);
    }
    if (model.Output(8) <= kSubterranean_ft) {
      return abort(FlightFailure::kSubterranean, "the altitude is below -10,000 ft");
    }
    h = step.next_step_s;
  }
}

template <typename Model, typename Integrator>
SectionResult FlySectionOf(const SectionSettings& settings, Model& model, Integrator& integrator,
                           const FlightBudget& budget, double* t_s, State* y,
                           FlightRecorder* recorder) {
  SectionResult result = FlySectionSteps(settings, model, integrator, budget, t_s, y, recorder);
  result.number = settings.number;
  result.t_end_s = *t_s;
  result.y_end = *y;
  return result;
}

}  // namespace

SectionResult FlySection(const SectionSettings& settings, FlightModel& model,
                         TrajectoryIntegrator& integrator, const FlightBudget& budget, double* t_s,
                         State* y, FlightRecorder* recorder) {
  return FlySectionOf(settings, model, integrator, budget, t_s, y, recorder);
}

SectionResult FlySection(const SectionSettings& settings, GtsmModel& model,
                         GtsmIntegrator& integrator, const FlightBudget& budget, double* t_s,
                         State* y, FlightRecorder* recorder) {
  return FlySectionOf(settings, model, integrator, budget, t_s, y, recorder);
}

}  // namespace sssp::trajectory
