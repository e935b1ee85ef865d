// Kutta–Merson integration with the step control of the original SSSP
// (MSC-13914 routine INTGRT, lines 3637–3884; manual Vol. I Part 2
// §4.2.3.3 "Integration Control", Table 4-2). Formulas and the exact rules
// are restated in docs/integration.md.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace sssp::trajectory {

/// Number of integrated trajectory states (manual §4.2.3.3 a–l): geocentric
/// radius ft, relative velocity ft/s, relative flight-path angle deg,
/// relative azimuth deg, geocentric latitude deg, longitude deg, weight lb,
/// ideal velocity ft/s, gravity loss ft/s, drag loss ft/s, misalignment loss
/// ft/s, heating parameter lb/(ft·s).
inline constexpr int kKuttaMersonTrajectoryStates = 12;

/// The eight per-section tolerance inputs TOL1..TOL8 (or HTL1..HTL8) spread
/// over the twelve states as INTGRT 3675–3682 does: states 0–6 take inputs
/// 1–7; the ideal velocity and the three velocity losses (states 7–10) take
/// input 2 (the relative-velocity tolerance); the heating parameter (state
/// 11) takes input 8.
std::array<double, kKuttaMersonTrajectoryStates> ExpandSectionTolerances(
    const std::array<double, 8>& tolerance_by_input);

/// True when every element of v is finite. Each element's test is
/// independent of the others and the results are combined with a bitwise
/// and: neither a short-circuit nor a floating-point sum of the elements
/// times zero, whose dependent additions made it the slower check (the
/// integrator's share of a study, 6.9 % before, 5.4 % after:
/// docs/performance.md).
template <typename Derived>
inline bool AllFinite(const Eigen::MatrixBase<Derived>& v) {
  bool finite = true;
  for (Eigen::Index i = 0; i < v.size(); ++i) finite &= std::isfinite(v.coeff(i));
  return finite;
}

namespace internal {

/// Compiled TOL1..TOL8 and HTL1..HTL8 (BLDA DATA statements; manual §4.2.3.3
/// prints TOL8 = 1e7, the program compiles 5e7).
inline constexpr std::array<double, 8> kCompiledUpperTolerance = {1.0, 0.5, 0.1, 0.1,
                                                                  0.1, 0.1, 1.0, 5.0e7};
inline constexpr std::array<double, 8> kCompiledLowerTolerance = {0.1,  0.05, 0.01, 0.01,
                                                                  0.01, 0.01, 0.1,  1.0e7};

template <int N>
constexpr std::array<double, N> DefaultTolerance(const std::array<double, 8>& by_input) {
  std::array<double, N> out{};
  if constexpr (N == kKuttaMersonTrajectoryStates) {
    for (int i = 0; i < 7; ++i) out[i] = by_input[i];
    for (int i = 7; i < 11; ++i) out[i] = by_input[1];
    out[11] = by_input[7];
  } else {
    // Only the trajectory has compiled tolerances; any other system must set
    // its own (IsValid says so).
    out.fill(std::numeric_limits<double>::quiet_NaN());
  }
  return out;
}

}  // namespace internal

/// Per-section integration settings. Member initializers are the compiled
/// values of sections 2–15 (section 1 compiles STEP = 2 s).
///
/// With e_i the error estimate of state i (see KuttaMersonStep), one attempt
/// of size h in an adaptive section (fixed_step == false) is judged by:
///
///   reduce and retry  if  e_i > upper_tolerance[i] for some i,
///                     and reduction_factor * h >= min_step_s,
///                     and fewer than max_halvings reductions were made;
///   accept "below minimum" (an event)
///                     if  e_i > upper_tolerance[i] for some i otherwise;
///   accept            if  e_i <= upper_tolerance[i] for every i.
///
/// After an accepted step the next step is
///
///   h                 if  lower_tolerance[i] < e_i <= upper_tolerance[i]
///                         for some i,
///   growth_factor * h otherwise (capped by max_step_s).
///
/// A state above its upper tolerance does not count as "between", so the step
/// also grows after a "below minimum" acceptance when every other state met
/// its lower tolerance (INTGRT 3755–3760, 3823–3824).
template <int N>
struct StepControl {
  /// STEP(K), s: the step the section starts with. The integrator itself
  /// steps with the h its caller passes; this is the caller's first h.
  double step_s = 5.0;

  /// HMIN(K), s: a step is reduced only while reduction_factor * h >= min_step_s.
  double min_step_s = 0.05;

  /// HCOEF(K): next step = growth_factor * h when every e_i <= lower_tolerance[i].
  double growth_factor = 2.0;

  /// RCOEF(K) of the manual. The original has no such input and always
  /// halves; 0.5 reproduces it.
  double reduction_factor = 0.5;

  /// TOL1..TOL8 per state (units of the state): e_i > upper_tolerance[i]
  /// rejects the attempt.
  std::array<double, N> upper_tolerance =
      internal::DefaultTolerance<N>(internal::kCompiledUpperTolerance);

  /// HTL1..HTL8 per state: the step grows only when e_i <= lower_tolerance[i]
  /// for every i.
  std::array<double, N> lower_tolerance =
      internal::DefaultTolerance<N>(internal::kCompiledLowerTolerance);

  /// True for sections 1..FSEC: the step is never reduced nor grown; an
  /// attempt above an upper tolerance is accepted as a "below minimum" event
  /// (INTGRT 3759: the reduction also needs NSEC > FSEC).
  bool fixed_step = false;

  /// STPF. 0: "below minimum" events never stop the case. n > 0: n events are
  /// tolerated (each continues), the next one aborts; the count runs from the
  /// last ResetBelowMinimumEvents() (the original resets it per GIS block,
  /// GTSM 1815, and aborts when 0.6 + count > STPF + 0.1, INTGRT 3806).
  int abort_on_min_step = 0;

  /// Reductions allowed in one Step() call: an effective minimum step of
  /// h * reduction_factor^max_halvings, so that HMIN = 0 still terminates.
  /// Not in the original (HMIN alone bounds it there); 60 is never reached
  /// with the compiled STEP and HMIN (at most 6 halvings).
  int max_halvings = 60;

  /// HMAX, named in the manual's STEP entry but absent from the original:
  /// growth never goes beyond it. Infinity reproduces the original.
  double max_step_s = std::numeric_limits<double>::infinity();

  /// False (with the reason in *error when error is not null) unless every
  /// setting is usable: step_s > 0 finite, min_step_s >= 0 finite,
  /// growth_factor >= 1 finite, 0 < reduction_factor < 1,
  /// 0 <= lower_tolerance[i] <= upper_tolerance[i] finite, upper > 0,
  /// abort_on_min_step >= 0, 0 <= max_halvings <= 1100, max_step_s > 0.
  bool IsValid(std::string* error) const;
  bool operator==(const StepControl&) const = default;
};

using TrajectoryStepControl = StepControl<kKuttaMersonTrajectoryStates>;

/// How a step ended. Only kAccepted and kBelowMinimumContinued advance the state.
enum class StepStatus {
  kAccepted,               ///< every e_i <= upper_tolerance[i]; state advanced
  kBelowMinimumContinued,  ///< some e_i above tolerance at the smallest step allowed
                           ///< (or at a fixed step); state advanced, event counted
  kBelowMinimumAbort,      ///< same, but STPF events were already tolerated: the case
                           ///< ends (state unchanged)
  kDerivativeFailed,       ///< the derivative reported itself undefined (state unchanged)
  kNonFinite,              ///< a time, step, state, derivative or error estimate was
                           ///< not finite (state unchanged)
};

/// Stable lower-case name of a status ("accepted", "below_minimum_abort", ...).
const char* StepStatusName(StepStatus status);

/// The value a step returns.
template <int N>
struct StepResult {
  StepStatus status = StepStatus::kAccepted;
  /// s; the state advanced by this much (0 when it did not advance).
  double step_taken_s = 0.0;
  /// s; the h to pass to the next Step() (the h tried, when the step failed).
  double next_step_s = 0.0;
  /// Per-state error estimate e_i of the last attempt, units of the state
  /// (zero when no attempt got that far).
  Eigen::Matrix<double, N, 1> error_estimate = Eigen::Matrix<double, N, 1>::Zero();
  /// Calls of the derivative made by this step, failed ones included.
  int derivative_evaluations = 0;
  /// Attempts rejected and retried with a reduced step.
  int reductions = 0;

  /// True when the state advanced (kAccepted or kBelowMinimumContinued).
  bool succeeded() const {
    return status == StepStatus::kAccepted || status == StepStatus::kBelowMinimumContinued;
  }
};

/// Stage storage of one Kutta–Merson step; own one and reuse it.
template <int N>
struct KuttaMersonScratch {
  using State = Eigen::Matrix<double, N, 1>;
  State k0, k1, k2, k3, k4;  ///< stage derivatives, state units per s
  State stage_state;         ///< argument of the stage being evaluated
  State y4;                  ///< the third-order companion used by the error estimate
};

/// What KuttaMersonStep did.
struct KuttaMersonOutcome {
  /// kAccepted (the step was computed; nothing was judged), kDerivativeFailed or kNonFinite.
  StepStatus status = StepStatus::kAccepted;
  int derivative_evaluations = 0;
};

/// One Kutta–Merson step of size h (R. H. Merson, "An operational method for
/// the study of integration processes", Proc. Symp. Data Processing, Weapons
/// Research Establishment, Salisbury, South Australia, 1957; G. N. Lance,
/// "Numerical Methods for High Speed Computers", Iliffe, 1960; Hairer,
/// Nørsett, Wanner, "Solving Ordinary Differential Equations I", §II.4).
/// With k0 = f(t, y):
///
///   y1 = y + h/3 k0                      k1 = f(t + h/3, y1)
///   y2 = y + h/6 (k0 + k1)               k2 = f(t + h/3, y2)
///   y3 = y + h/8 (k0 + 3 k2)             k3 = f(t + h/2, y3)
///   y4 = y + h/2 (k0 - 3 k2 + 4 k3)      k4 = f(t + h,   y4)
///   y5 = y + h/6 (k0 + 4 k3 + k4)        result (fourth order)
///   e  = |y4 - y5| / 5 = |h/30 (2 k0 - 9 k2 + 8 k3 - k4)|  per component
///
/// Butcher tableau:
///     0  |
///    1/3 | 1/3
///    1/3 | 1/6   1/6
///    1/2 | 1/8    0   3/8
///     1  | 1/2    0  -3/2   2
///   -----+---------------------------
///    y5  | 1/6    0    0   2/3  1/6
///    y4  | 1/2    0  -3/2   2    0
///
/// y4 - y5 = h (1/3 k0 - 3/2 k2 + 4/3 k3 - 1/6 k4) = h/6 (2 k0 - 9 k2 + 8 k3 - k4),
/// so e equals the textbook (2k1 - 9k3 + 8k4 - k5) h/30 in 1-based stage names.
/// For y' = λy the estimate is |λh|^5/720 |y|, the leading term of y5's
/// true local error (expand both); in general y4 is only third order, so
/// the estimate is O(h^4) and overstates the O(h^5) error of y5.
///
/// `f(t_s, y, dydt)` writes dy/dt into *dydt and returns false where the
/// derivative is undefined. On success writes y5 to *y_end and e to *error.
/// Makes 4 calls of f (k0 is given); stops at the first failed or non-finite
/// stage.
template <int N, typename Derivative>
KuttaMersonOutcome KuttaMersonStepFrom(Derivative&& f, double t_s,
                                       const Eigen::Matrix<double, N, 1>& y,
                                       const Eigen::Matrix<double, N, 1>& k0, double h_s,
                                       KuttaMersonScratch<N>* scratch,
                                       Eigen::Matrix<double, N, 1>* y_end,
                                       Eigen::Matrix<double, N, 1>* error) {
  KuttaMersonOutcome outcome;
  KuttaMersonScratch<N>& s = *scratch;
  // Each stage: form its argument, evaluate, check.
  auto stage = [&](double t_stage_s, Eigen::Matrix<double, N, 1>* k) {
    ++outcome.derivative_evaluations;
    if (!AllFinite(s.stage_state)) {
      outcome.status = StepStatus::kNonFinite;
      return false;
    }
    if (!f(t_stage_s, static_cast<const Eigen::Matrix<double, N, 1>&>(s.stage_state), k)) {
      outcome.status = StepStatus::kDerivativeFailed;
      return false;
    }
    if (!AllFinite(*k)) {
      outcome.status = StepStatus::kNonFinite;
      return false;
    }
    return true;
  };
  const double h3 = h_s / 3.0;
  const double h6 = h_s / 6.0;
  const double h8 = h_s / 8.0;
  const double h2 = h_s / 2.0;

  s.stage_state = y + h3 * k0;
  if (!stage(t_s + h3, &s.k1)) return outcome;
  s.stage_state = y + h6 * (k0 + s.k1);
  if (!stage(t_s + h3, &s.k2)) return outcome;
  s.stage_state = y + h8 * (k0 + 3.0 * s.k2);
  if (!stage(t_s + h2, &s.k3)) return outcome;
  s.y4 = y + h2 * (k0 - 3.0 * s.k2 + 4.0 * s.k3);
  s.stage_state = s.y4;
  if (!stage(t_s + h_s, &s.k4)) return outcome;
  *y_end = y + h6 * (k0 + 4.0 * s.k3 + s.k4);
  *error = (0.2 * (s.y4 - *y_end)).cwiseAbs();
  if (!AllFinite(*y_end) || !AllFinite(*error)) outcome.status = StepStatus::kNonFinite;
  return outcome;
}

/// As KuttaMersonStepFrom, evaluating k0 = f(t, y) into scratch->k0 first
/// (5 calls of f).
template <int N, typename Derivative>
KuttaMersonOutcome KuttaMersonStep(Derivative&& f, double t_s, const Eigen::Matrix<double, N, 1>& y,
                                   double h_s, KuttaMersonScratch<N>* scratch,
                                   Eigen::Matrix<double, N, 1>* y_end,
                                   Eigen::Matrix<double, N, 1>* error) {
  KuttaMersonOutcome outcome;
  outcome.derivative_evaluations = 1;
  if (!AllFinite(y)) {
    outcome.status = StepStatus::kNonFinite;
    return outcome;
  }
  if (!f(t_s, y, &scratch->k0)) {
    outcome.status = StepStatus::kDerivativeFailed;
    return outcome;
  }
  if (!AllFinite(scratch->k0)) {
    outcome.status = StepStatus::kNonFinite;
    return outcome;
  }
  const KuttaMersonOutcome rest =
      KuttaMersonStepFrom<N>(f, t_s, y, scratch->k0, h_s, scratch, y_end, error);
  outcome.status = rest.status;
  outcome.derivative_evaluations += rest.derivative_evaluations;
  return outcome;
}

/// Running totals of one integrator (the project reports "RHS evaluations per case").
struct IntegratorStatistics {
  std::int64_t derivative_evaluations = 0;  ///< every call of the derivative
  std::int64_t steps_taken = 0;             ///< steps that advanced the state
  std::int64_t reductions = 0;              ///< attempts rejected and retried smaller
  std::int64_t below_minimum_events = 0;    ///< kBelowMinimumContinued + kBelowMinimumAbort
};

/// The general derivative type: dy/dt at (t_s, y) into *dydt; false where undefined.
template <int N>
using DerivativeFunction = std::function<bool(double t_s, const Eigen::Matrix<double, N, 1>& y,
                                              Eigen::Matrix<double, N, 1>* dydt)>;

/// Adaptive Kutta–Merson integrator with the original's step control (see
/// StepControl for the exact rules). `DerivativeT` is what the stages call:
/// any callable with DerivativeFunction's signature, held by value. The
/// default, std::function, suits tests and one-off systems; a flight names
/// its model's own type (trajectory::ModelDerivative), so that every stage
/// calls the model directly, with no indirect call through a std::function.
/// Every Step() call terminates: each retry reduces h, at most max_halvings
/// times and never below min_step_s; a failed or non-finite derivative,
/// state, step or error ends the call at once (no retry). Stepping does not
/// allocate.
///
/// The derivative's first stage is evaluated at the start of every call, so
/// an accepted step costs 5 evaluations and each retry 4 more, as in the
/// original (which evaluated it at the end of the previous step instead).
template <int N, typename DerivativeT = DerivativeFunction<N>>
class KuttaMersonIntegrator final {
 public:
  using State = Eigen::Matrix<double, N, 1>;
  /// dy/dt at (t_s, y) into *dydt; false where undefined.
  using Derivative = DerivativeT;

  /// Throws std::invalid_argument when derivative is empty (a derivative that
  /// tests as a bool: std::function, a function pointer, ModelDerivative) or
  /// control is invalid.
  KuttaMersonIntegrator(Derivative derivative, const StepControl<N>& control)
      : derivative_(std::move(derivative)) {
    if constexpr (std::is_constructible_v<bool, const Derivative&>) {
      if (!static_cast<bool>(derivative_)) {
        throw std::invalid_argument("KuttaMersonIntegrator: empty derivative");
      }
    }
    set_control(control);
  }

  /// New section settings. Throws std::invalid_argument when invalid. Keeps
  /// the "below minimum" count (STPF counts across sections).
  void set_control(const StepControl<N>& control) {
    std::string error;
    if (!control.IsValid(&error)) {
      throw std::invalid_argument("KuttaMersonIntegrator: " + error);
    }
    control_ = control;
  }
  const StepControl<N>& control() const { return control_; }

  /// One step from (t_s, *y) starting with the trial step h_s (> 0), under
  /// the section's step control. On success *y holds the state at
  /// t_s + result.step_taken_s; otherwise *y is unchanged.
  /// Throws std::invalid_argument for a finite h_s <= 0 (a programming error:
  /// next_step_s is always positive); a non-finite h_s gives kNonFinite.
  StepResult<N> Step(double t_s, State* y, double h_s);

  /// One step of exactly h_s (any finite sign; used to land on a section
  /// end) with no tolerance judgement, as the original's section-end
  /// corrections (INTGRT 3754). The result carries the error estimate;
  /// status is kAccepted, kDerivativeFailed or kNonFinite.
  StepResult<N> StepOfSize(double t_s, State* y, double h_s);

  /// As above with k0 = f(t_s, *y) supplied by the caller (4 evaluations):
  /// for repeated landing attempts from one start point.
  StepResult<N> StepOfSize(double t_s, State* y, double h_s, const State& dydt_at_start);

  /// Evaluates the derivative (counted) for callers that reuse it.
  bool EvaluateDerivative(double t_s, const State& y, State* dydt) {
    ++statistics_.derivative_evaluations;
    return derivative_(t_s, y, dydt) && AllFinite(*dydt);
  }

  /// "Below minimum" events tolerated so far (compared with STPF).
  int below_minimum_events() const { return below_minimum_events_; }
  /// Starts a new STPF count (the original does so per GIS block).
  void ResetBelowMinimumEvents() { below_minimum_events_ = 0; }
  /// Takes up the count of a flight restarted part way (a saved state).
  void set_below_minimum_events(int events) { below_minimum_events_ = events; }

  const IntegratorStatistics& statistics() const { return statistics_; }
  void ResetStatistics() { statistics_ = IntegratorStatistics{}; }

 private:
  StepResult<N> FromSize(double t_s, State* y, double h_s, bool have_k0);

  Derivative derivative_;
  StepControl<N> control_;
  IntegratorStatistics statistics_;
  int below_minimum_events_ = 0;
  // Scratch, allocated with the object.
  KuttaMersonScratch<N> scratch_;
  State y_end_;
  State error_;
};

using TrajectoryIntegrator = KuttaMersonIntegrator<kKuttaMersonTrajectoryStates>;

// ---------------------------------------------------------------------------
// Implementation.

template <int N>
bool StepControl<N>::IsValid(std::string* error) const {
  auto fail = [error](std::string message) {
    if (error != nullptr) *error = std::move(message);
    return false;
  };
  if (!(std::isfinite(step_s) && step_s > 0.0)) {
    return fail("STEP must be positive and finite, got " + std::to_string(step_s));
  }
  if (!(std::isfinite(min_step_s) && min_step_s >= 0.0)) {
    return fail("HMIN must be non-negative and finite, got " + std::to_string(min_step_s));
  }
  if (!(std::isfinite(growth_factor) && growth_factor >= 1.0)) {
    return fail("HCOEF must be at least 1 and finite, got " + std::to_string(growth_factor));
  }
  if (!(reduction_factor > 0.0 && reduction_factor < 1.0)) {
    return fail("RCOEF must lie strictly between 0 and 1, got " + std::to_string(reduction_factor));
  }
  for (int i = 0; i < N; ++i) {
    const double upper = upper_tolerance[i];
    const double lower = lower_tolerance[i];
    // The state's name only for a message: every section start validates.
    auto state = [i] { return "state " + std::to_string(i) + ": "; };
    if (!(std::isfinite(upper) && upper > 0.0)) {
      return fail(state() + "upper tolerance (TOL) must be positive and finite, got " +
                  std::to_string(upper));
    }
    if (!(std::isfinite(lower) && lower >= 0.0)) {
      return fail(state() + "lower tolerance (HTL) must be non-negative and finite, got " +
                  std::to_string(lower));
    }
    if (lower > upper) {
      return fail(state() + "lower tolerance (HTL) " + std::to_string(lower) +
                  " exceeds upper tolerance (TOL) " + std::to_string(upper));
    }
  }
  if (abort_on_min_step < 0) {
    return fail("STPF must be non-negative, got " + std::to_string(abort_on_min_step));
  }
  if (max_halvings < 0 || max_halvings > 1100) {
    return fail("max_halvings must lie in [0, 1100], got " + std::to_string(max_halvings));
  }
  if (!(max_step_s > 0.0)) {
    return fail("max_step_s must be positive, got " + std::to_string(max_step_s));
  }
  return true;
}

template <int N, typename DerivativeT>
StepResult<N> KuttaMersonIntegrator<N, DerivativeT>::Step(double t_s, State* y, double h_s) {
  StepResult<N> result;
  result.next_step_s = h_s;
  if (!std::isfinite(t_s) || !std::isfinite(h_s) || !AllFinite(*y) || !std::isfinite(t_s + h_s)) {
    result.status = StepStatus::kNonFinite;
    return result;
  }
  if (h_s <= 0.0) {
    throw std::invalid_argument("KuttaMersonIntegrator::Step: trial step must be positive, got " +
                                std::to_string(h_s));
  }

  ++result.derivative_evaluations;
  if (!derivative_(t_s, *y, &scratch_.k0)) {
    result.status = StepStatus::kDerivativeFailed;
  } else if (!AllFinite(scratch_.k0)) {
    result.status = StepStatus::kNonFinite;
  }
  if (result.status != StepStatus::kAccepted) {
    statistics_.derivative_evaluations += result.derivative_evaluations;
    return result;
  }

  double h = h_s;
  // Terminates: every pass returns or reduces h, at most max_halvings times.
  for (;;) {
    const KuttaMersonOutcome attempt =
        KuttaMersonStepFrom<N>(derivative_, t_s, *y, scratch_.k0, h, &scratch_, &y_end_, &error_);
    result.derivative_evaluations += attempt.derivative_evaluations;
    result.next_step_s = h;
    if (attempt.status != StepStatus::kAccepted) {
      result.status = attempt.status;
      break;
    }
    result.error_estimate = error_;

    bool above_upper = false;  // some e_i > upper_tolerance[i]
    bool between = false;      // some lower_tolerance[i] < e_i <= upper_tolerance[i]
    for (int i = 0; i < N; ++i) {
      if (error_[i] > control_.upper_tolerance[i]) {
        above_upper = true;
      } else if (error_[i] > control_.lower_tolerance[i]) {
        between = true;
      }
    }

    if (above_upper) {
      const double reduced = h * control_.reduction_factor;
      if (!control_.fixed_step && reduced >= control_.min_step_s &&
          result.reductions < control_.max_halvings) {
        h = reduced;
        ++result.reductions;
        continue;
      }
      ++statistics_.below_minimum_events;
      if (control_.abort_on_min_step > 0 && below_minimum_events_ >= control_.abort_on_min_step) {
        result.status = StepStatus::kBelowMinimumAbort;
        break;
      }
      ++below_minimum_events_;
      result.status = StepStatus::kBelowMinimumContinued;
    } else {
      result.status = StepStatus::kAccepted;
    }

    *y = y_end_;
    result.step_taken_s = h;
    ++statistics_.steps_taken;
    if (!control_.fixed_step && !between) {
      const double grown = h * control_.growth_factor;
      // An overflowing product keeps the step.
      if (std::isfinite(grown)) result.next_step_s = grown;
      if (result.next_step_s > control_.max_step_s) {
        result.next_step_s = std::max(h, control_.max_step_s);
      }
    }
    break;
  }
  statistics_.derivative_evaluations += result.derivative_evaluations;
  statistics_.reductions += result.reductions;
  return result;
}

template <int N, typename DerivativeT>
StepResult<N> KuttaMersonIntegrator<N, DerivativeT>::StepOfSize(double t_s, State* y, double h_s) {
  return FromSize(t_s, y, h_s, /*have_k0=*/false);
}

template <int N, typename DerivativeT>
StepResult<N> KuttaMersonIntegrator<N, DerivativeT>::StepOfSize(double t_s, State* y, double h_s,
                                                                const State& dydt_at_start) {
  scratch_.k0 = dydt_at_start;
  return FromSize(t_s, y, h_s, /*have_k0=*/true);
}

template <int N, typename DerivativeT>
StepResult<N> KuttaMersonIntegrator<N, DerivativeT>::FromSize(double t_s, State* y, double h_s,
                                                              bool have_k0) {
  StepResult<N> result;
  result.next_step_s = h_s;
  if (!std::isfinite(t_s) || !std::isfinite(h_s) || !AllFinite(*y) || !std::isfinite(t_s + h_s) ||
      (have_k0 && !AllFinite(scratch_.k0))) {
    result.status = StepStatus::kNonFinite;
    return result;
  }
  const KuttaMersonOutcome attempt =
      have_k0 ? KuttaMersonStepFrom<N>(derivative_, t_s, *y, scratch_.k0, h_s, &scratch_, &y_end_,
                                       &error_)
              : KuttaMersonStep<N>(derivative_, t_s, *y, h_s, &scratch_, &y_end_, &error_);
  result.derivative_evaluations = attempt.derivative_evaluations;
  statistics_.derivative_evaluations += attempt.derivative_evaluations;
  result.status = attempt.status;
  if (attempt.status == StepStatus::kAccepted) {
    result.error_estimate = error_;
    result.step_taken_s = h_s;
    *y = y_end_;
    ++statistics_.steps_taken;
  }
  return result;
}

extern template struct StepControl<kKuttaMersonTrajectoryStates>;
extern template class KuttaMersonIntegrator<kKuttaMersonTrajectoryStates>;

}  // namespace sssp::trajectory
