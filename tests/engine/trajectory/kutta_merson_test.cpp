// Kutta–Merson integrator: the method against closed forms (exactness, order,
// error estimate), the original's step control (INTGRT 3637–3884) rule by rule,
// termination on NaN, Kepler invariants, evaluation counts, no allocation.
#include "engine/trajectory/kutta_merson.h"

#include <gtest/gtest.h>

#include <atomic>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <new>
#include <numbers>

#include "tests/support/allocation_counter.h"
#include "tests/support/expect_close.h"

namespace sssp::trajectory {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

template <int N>
using Vec = Eigen::Matrix<double, N, 1>;

template <int N>
StepControl<N> Control(double upper, double lower) {
  StepControl<N> control;
  control.upper_tolerance.fill(upper);
  control.lower_tolerance.fill(lower);
  return control;
}

// y_i' = c_i t^3. The rule behind y5 (Simpson) integrates cubics exactly and
// the one behind y4 integrates quadratics exactly, so for any t and h
//   e_i = |c_i| h^4 / 90   (y4 - y5 = -c_i h^4/18 from the t^3 term alone).
// This gives each component an error estimate chosen by c_i.
struct Cubic2 {
  double c0 = 0.0;
  double c1 = 0.0;
  int* calls = nullptr;
  bool operator()(double t, const Vec<2>& /*y*/, Vec<2>* dydt) const {
    if (calls != nullptr) ++*calls;
    (*dydt)[0] = c0 * t * t * t;
    (*dydt)[1] = c1 * t * t * t;
    return true;
  }
};

// ---------------------------------------------------------------------------
// The method.

TEST(KuttaMersonStep, ErrorEstimateEqualsTheTextbookCombination) {
  // |y4 - y5|/5 == |h/30 (2k0 - 9k2 + 8k3 - k4)| (2k1 - 9k3 + 8k4 - k5 one-based),
  // checked on a nonlinear non-autonomous system.
  auto f = [](double t, const Vec<2>& y, Vec<2>* dydt) {
    (*dydt)[0] = y[1] * y[1] + std::sin(t);
    (*dydt)[1] = -y[0] * y[1] + std::cos(3.0 * t);
    return true;
  };
  KuttaMersonScratch<2> scratch;
  Vec<2> y(0.7, -1.3), y_end, error;
  const double h = 0.3;
  const KuttaMersonOutcome outcome = KuttaMersonStep(f, 0.4, y, h, &scratch, &y_end, &error);
  ASSERT_EQ(outcome.status, StepStatus::kAccepted);
  EXPECT_EQ(outcome.derivative_evaluations, 5);
  const Vec<2> textbook =
      (h / 30.0 * (2.0 * scratch.k0 - 9.0 * scratch.k2 + 8.0 * scratch.k3 - scratch.k4)).cwiseAbs();
  for (int i = 0; i < 2; ++i) {
    EXPECT_GT(error[i], 1e-6);  // a real, non-trivial estimate
    SSSP_EXPECT_CLOSE(error[i], textbook[i], 0.0, 1e-12);
  }
  // And y5 is the stated combination.
  const Vec<2> y5 = y + h / 6.0 * (scratch.k0 + 4.0 * scratch.k3 + scratch.k4);
  SSSP_EXPECT_CLOSE(y_end[0], y5[0], 0.0, 4 * kEps);
  SSSP_EXPECT_CLOSE(y_end[1], y5[1], 0.0, 4 * kEps);
}

TEST(KuttaMersonStep, ExactForPolynomialsInTimeUpToDegreeFour) {
  // y' = d/dt t^n, y(t0) = t0^n: one step lands on (t0+h)^n for n <= 4.
  for (int n = 0; n <= 4; ++n) {
    auto f = [n](double t, const Vec<1>& /*y*/, Vec<1>* dydt) {
      (*dydt)[0] = n == 0 ? 0.0 : n * std::pow(t, n - 1);
      return true;
    };
    KuttaMersonScratch<1> scratch;
    const double t0 = 0.3, h = 0.7;
    Vec<1> y(std::pow(t0, n)), y_end, error;
    ASSERT_EQ(KuttaMersonStep(f, t0, y, h, &scratch, &y_end, &error).status, StepStatus::kAccepted);
    SSSP_EXPECT_CLOSE(y_end[0], std::pow(t0 + h, n), 8 * kEps, 8 * kEps) << "degree " << n;
    if (n <= 3) {
      EXPECT_LE(error[0], 8 * kEps) << "degree " << n;  // y4 is exact there too
    } else {
      // y4 misses the t^3 term of y': e = 4 h^4 / 90 although y5 is exact.
      SSSP_EXPECT_CLOSE(error[0], 4.0 * std::pow(h, 4) / 90.0, 0.0, 1e-12);
    }
  }
}

TEST(KuttaMersonStep, ExactForPolynomialSolutionsOfALinearChainUpToDegreeFour) {
  // y0' = 1, y_i' = y_{i-1}: y_i = t^(i+1)/(i+1)!. Exact through degree 4
  // (states 0..3); degree 5 (state 4) is not, since y5 carries z^5/144.
  auto f = [](double /*t*/, const Vec<5>& y, Vec<5>* dydt) {
    (*dydt)[0] = 1.0;
    for (int i = 1; i < 5; ++i) (*dydt)[i] = y[i - 1];
    return true;
  };
  KuttaMersonScratch<5> scratch;
  Vec<5> y = Vec<5>::Zero(), y_end, error;
  const double h = 1.5;
  ASSERT_EQ(KuttaMersonStep(f, 0.0, y, h, &scratch, &y_end, &error).status, StepStatus::kAccepted);
  double factorial = 1.0;
  for (int i = 0; i < 4; ++i) {
    factorial *= i + 1;
    SSSP_EXPECT_CLOSE(y_end[i], std::pow(h, i + 1) / factorial, 0.0, 4 * kEps) << i;
  }
  const double exact5 = std::pow(h, 5) / 120.0;
  SSSP_EXPECT_CLOSE(y_end[4], std::pow(h, 5) / 144.0, 0.0, 4 * kEps);
  EXPECT_GT(std::fabs(y_end[4] - exact5), 1e-3);
}

// Global error at t = t_end after n equal steps.
template <int N, typename F, typename Exact>
double GlobalError(F f, Vec<N> y, double t_end, int n, Exact exact) {
  KuttaMersonScratch<N> scratch;
  Vec<N> y_end = Vec<N>::Zero(), error = Vec<N>::Zero();
  const double h = t_end / n;
  for (int i = 0; i < n; ++i) {
    EXPECT_EQ(KuttaMersonStep(f, i * h, y, h, &scratch, &y_end, &error).status,
              StepStatus::kAccepted);
    y = y_end;
  }
  return (y - exact(t_end)).norm();
}

TEST(KuttaMersonStep, FourthOrderOnExponentialGrowth) {
  auto f = [](double, const Vec<1>& y, Vec<1>* dydt) {
    *dydt = y;
    return true;
  };
  auto exact = [](double t) { return Vec<1>(std::exp(t)); };
  const double e10 = GlobalError<1>(f, Vec<1>(1.0), 1.0, 10, exact);
  const double e20 = GlobalError<1>(f, Vec<1>(1.0), 1.0, 20, exact);
  const double e40 = GlobalError<1>(f, Vec<1>(1.0), 1.0, 40, exact);
  // Halving the step shrinks the global error by 2^4 = 16.
  EXPECT_NEAR(std::log2(e10 / e20), 4.0, 0.15) << e10 << " " << e20;
  EXPECT_NEAR(std::log2(e20 / e40), 4.0, 0.1) << e20 << " " << e40;
}

TEST(KuttaMersonStep, FourthOrderOnHarmonicOscillator) {
  auto f = [](double, const Vec<2>& y, Vec<2>* dydt) {
    (*dydt)[0] = y[1];
    (*dydt)[1] = -y[0];
    return true;
  };
  auto exact = [](double t) { return Vec<2>(std::cos(t), -std::sin(t)); };
  const double t_end = 2.0 * std::numbers::pi;
  const double e16 = GlobalError<2>(f, Vec<2>(1.0, 0.0), t_end, 16, exact);
  const double e32 = GlobalError<2>(f, Vec<2>(1.0, 0.0), t_end, 32, exact);
  const double e64 = GlobalError<2>(f, Vec<2>(1.0, 0.0), t_end, 64, exact);
  EXPECT_NEAR(std::log2(e16 / e32), 4.0, 0.15) << e16 << " " << e32;
  EXPECT_NEAR(std::log2(e32 / e64), 4.0, 0.1) << e32 << " " << e64;
}

TEST(KuttaMersonStep, ErrorEstimateMatchesTrueLocalErrorOnLinearProblems) {
  // For y' = y the estimate is h^5/720 and the true error h^5/720 + h^6/720 + ...
  auto f = [](double, const Vec<1>& y, Vec<1>* dydt) {
    *dydt = y;
    return true;
  };
  KuttaMersonScratch<1> scratch;
  for (double h : {0.2, 0.1, 0.05}) {
    Vec<1> y(1.0), y_end = Vec<1>::Zero(), error = Vec<1>::Zero();
    ASSERT_EQ(KuttaMersonStep(f, 0.0, y, h, &scratch, &y_end, &error).status,
              StepStatus::kAccepted);
    const double true_error = std::exp(h) - y_end[0];
    SSSP_EXPECT_CLOSE(error[0], std::pow(h, 5) / 720.0, 0.0, 1e-6);
    // estimate / true = 1/(1 + h + ...): right size, slightly low.
    SSSP_EXPECT_CLOSE(error[0] / true_error, 1.0 / (1.0 + h), 0.0, 0.03) << "h = " << h;
  }
}

TEST(KuttaMersonStep, ErrorEstimateBoundsTrueLocalErrorOnANonlinearProblem) {
  // y' = y^2, y(0) = 1: y = 1/(1 - t). The estimate is O(h^4), the error O(h^5).
  auto f = [](double, const Vec<1>& y, Vec<1>* dydt) {
    (*dydt)[0] = y[0] * y[0];
    return true;
  };
  KuttaMersonScratch<1> scratch;
  double previous_estimate = 0.0;
  double previous_true = 0.0;
  for (double h : {0.04, 0.02, 0.01}) {
    Vec<1> y(1.0), y_end = Vec<1>::Zero(), error = Vec<1>::Zero();
    ASSERT_EQ(KuttaMersonStep(f, 0.0, y, h, &scratch, &y_end, &error).status,
              StepStatus::kAccepted);
    const double true_error = std::fabs(1.0 / (1.0 - h) - y_end[0]);
    EXPECT_GE(error[0], true_error) << "h = " << h;
    EXPECT_LE(error[0], 100.0 * true_error) << "h = " << h;  // same size, not wildly off
    if (previous_estimate > 0.0) {
      EXPECT_NEAR(std::log2(previous_estimate / error[0]), 4.0, 0.3);
      EXPECT_NEAR(std::log2(previous_true / true_error), 5.0, 0.3);
    }
    previous_estimate = error[0];
    previous_true = true_error;
  }
}

// ---------------------------------------------------------------------------
// Step control.

TEST(KuttaMersonIntegrator, GrowsWhenEveryErrorIsBelowItsLowerTolerance) {
  // e = (1, 0.5) at h = 1; lower tolerances (1.5, 0.6).
  StepControl<2> control = Control<2>(2.0, 1.5);
  control.lower_tolerance[1] = 0.6;
  control.growth_factor = 3.0;
  KuttaMersonIntegrator<2> integrator(Cubic2{90.0, 45.0}, control);
  Vec<2> y = Vec<2>::Zero();
  const StepResult<2> result = integrator.Step(2.0, &y, 1.0);
  EXPECT_EQ(result.status, StepStatus::kAccepted);
  EXPECT_EQ(result.step_taken_s, 1.0);
  EXPECT_EQ(result.next_step_s, 3.0);  // HCOEF * h
  EXPECT_EQ(result.reductions, 0);
  SSSP_EXPECT_CLOSE(result.error_estimate[0], 1.0, 0.0, 1e-12);
  SSSP_EXPECT_CLOSE(result.error_estimate[1], 0.5, 0.0, 1e-12);
  SSSP_EXPECT_CLOSE(y[0], 90.0 / 4.0 * (std::pow(3.0, 4) - std::pow(2.0, 4)), 0.0, 1e-14);
}

TEST(KuttaMersonIntegrator, KeepsTheStepWhenOneErrorIsBetweenItsTolerances) {
  // e = (1, 0.5): state 1 sits between 0.4 and 2; state 0 is below its lower 1.5.
  StepControl<2> control = Control<2>(2.0, 1.5);
  control.lower_tolerance[1] = 0.4;
  KuttaMersonIntegrator<2> integrator(Cubic2{90.0, 45.0}, control);
  Vec<2> y = Vec<2>::Zero();
  const StepResult<2> result = integrator.Step(0.0, &y, 1.0);
  EXPECT_EQ(result.status, StepStatus::kAccepted);
  EXPECT_EQ(result.step_taken_s, 1.0);
  EXPECT_EQ(result.next_step_s, 1.0);
}

TEST(KuttaMersonIntegrator, HalvesWhenAnyErrorIsAboveItsUpperTolerance) {
  // e = (1, 0.5) at h = 1: state 1 breaks its upper tolerance 0.25, state 0 does not.
  // At h = 0.5: e = (1/16, 1/32): both below the lower tolerances, so it then grows.
  StepControl<2> control = Control<2>(2.0, 0.1);
  control.upper_tolerance[1] = 0.25;
  int calls = 0;
  KuttaMersonIntegrator<2> integrator(Cubic2{90.0, 45.0, &calls}, control);
  Vec<2> y = Vec<2>::Zero();
  const StepResult<2> result = integrator.Step(1.0, &y, 1.0);
  EXPECT_EQ(result.status, StepStatus::kAccepted);
  EXPECT_EQ(result.reductions, 1);
  EXPECT_EQ(result.step_taken_s, 0.5);
  EXPECT_EQ(result.next_step_s, 1.0);
  SSSP_EXPECT_CLOSE(result.error_estimate[0], 1.0 / 16.0, 0.0, 1e-12);
  SSSP_EXPECT_CLOSE(result.error_estimate[1], 1.0 / 32.0, 0.0, 1e-12);
  // The retry reuses k0: 1 + 4 + 4 evaluations.
  EXPECT_EQ(result.derivative_evaluations, 9);
  EXPECT_EQ(calls, 9);
  SSSP_EXPECT_CLOSE(y[1], 45.0 / 4.0 * (std::pow(1.5, 4) - 1.0), 0.0, 1e-14);
}

TEST(KuttaMersonIntegrator, RcoefScalesTheReduction) {
  // The manual's RCOEF (the original always halves).
  StepControl<2> control = Control<2>(0.5, 0.0);
  control.reduction_factor = 0.25;
  KuttaMersonIntegrator<2> integrator(Cubic2{90.0, 0.0}, control);
  Vec<2> y = Vec<2>::Zero();
  const StepResult<2> result = integrator.Step(0.0, &y, 1.0);
  EXPECT_EQ(result.status, StepStatus::kAccepted);
  EXPECT_EQ(result.step_taken_s, 0.25);
}

TEST(KuttaMersonIntegrator, FixedStepNeverChangesTheStep) {
  // Sections 1..FSEC: no growth when tiny, no halving when too large.
  for (double c0 : {0.0, 45.0, 900.0}) {  // e0 = 0, between, above (at h = 1)
    StepControl<2> control = Control<2>(2.0, 0.1);
    control.fixed_step = true;
    KuttaMersonIntegrator<2> integrator(Cubic2{c0, 0.0}, control);
    Vec<2> y = Vec<2>::Zero();
    double t = 0.0;
    for (int i = 0; i < 20; ++i) {
      const StepResult<2> result = integrator.Step(t, &y, 1.0);
      ASSERT_TRUE(result.succeeded());
      EXPECT_EQ(result.step_taken_s, 1.0);
      EXPECT_EQ(result.next_step_s, 1.0);
      EXPECT_EQ(result.reductions, 0);
      EXPECT_EQ(result.status,
                c0 > 100.0 ? StepStatus::kBelowMinimumContinued : StepStatus::kAccepted);
      t += result.step_taken_s;
    }
    EXPECT_EQ(integrator.statistics().below_minimum_events, c0 > 100.0 ? 20 : 0);
  }
}

TEST(KuttaMersonIntegrator, FixedStepAboveToleranceCountsTowardStpf) {
  // INTGRT 3759: in sections <= FSEC a tolerance violation is the same event.
  StepControl<2> control = Control<2>(2.0, 0.1);
  control.fixed_step = true;
  control.abort_on_min_step = 1;
  KuttaMersonIntegrator<2> integrator(Cubic2{900.0, 0.0}, control);
  Vec<2> y = Vec<2>::Zero();
  EXPECT_EQ(integrator.Step(0.0, &y, 1.0).status, StepStatus::kBelowMinimumContinued);
  EXPECT_EQ(integrator.Step(1.0, &y, 1.0).status, StepStatus::kBelowMinimumAbort);
}

// e0 = h^4 at any h; upper tolerance 1e-6 would need h <= 0.0316.
StepControl<2> HminControl(double hmin, int stpf) {
  StepControl<2> control = Control<2>(1e-6, 1e-7);
  control.min_step_s = hmin;
  control.abort_on_min_step = stpf;
  return control;
}

TEST(KuttaMersonIntegrator, HminWithStpfZeroContinuesWithTheSmallestHalvedStep) {
  KuttaMersonIntegrator<2> integrator(Cubic2{90.0, 0.0}, HminControl(0.1, 0));
  Vec<2> y = Vec<2>::Zero();
  // 1 -> 0.5 -> 0.25 -> 0.125; 0.0625 < HMIN, so 0.125 is taken.
  const StepResult<2> result = integrator.Step(0.0, &y, 1.0);
  EXPECT_EQ(result.status, StepStatus::kBelowMinimumContinued);
  EXPECT_TRUE(result.succeeded());
  EXPECT_EQ(result.step_taken_s, 0.125);
  EXPECT_EQ(result.reductions, 3);
  EXPECT_EQ(result.derivative_evaluations, 1 + 4 * 4);
  SSSP_EXPECT_CLOSE(result.error_estimate[0], std::pow(0.125, 4), 0.0, 1e-12);
  SSSP_EXPECT_CLOSE(y[0], 90.0 / 4.0 * std::pow(0.125, 4), 0.0, 1e-14);
  EXPECT_EQ(integrator.below_minimum_events(), 1);
  // The original's quirk: the offending state does not count as "between",
  // and state 1 (e = 0) meets its lower tolerance, so the step grows.
  EXPECT_EQ(result.next_step_s, 0.25);
  // Many more such steps never abort with STPF = 0.
  double t = result.step_taken_s, h = result.next_step_s;
  for (int i = 0; i < 50; ++i) {
    const StepResult<2> next = integrator.Step(t, &y, h);
    ASSERT_EQ(next.status, StepStatus::kBelowMinimumContinued);
    t += next.step_taken_s;
    h = next.next_step_s;
  }
  EXPECT_EQ(integrator.below_minimum_events(), 51);
}

TEST(KuttaMersonIntegrator, HminEventKeepsTheStepWhenAnotherStateIsBetween) {
  StepControl<2> control = HminControl(0.1, 0);
  control.upper_tolerance[1] = 1.0;
  control.lower_tolerance[1] = 1e-9;
  // State 1: e1 = 1e-3 * h^4 = 2.4e-7 at h = 0.125, between 1e-9 and 1.
  KuttaMersonIntegrator<2> integrator(Cubic2{90.0, 0.09}, control);
  Vec<2> y = Vec<2>::Zero();
  const StepResult<2> result = integrator.Step(0.0, &y, 1.0);
  EXPECT_EQ(result.status, StepStatus::kBelowMinimumContinued);
  EXPECT_EQ(result.step_taken_s, 0.125);
  EXPECT_EQ(result.next_step_s, 0.125);
}

TEST(KuttaMersonIntegrator, HminBoundIsInclusive) {
  // h/2 >= HMIN allows the halving: 0.2 -> 0.1 (= HMIN) is taken.
  KuttaMersonIntegrator<2> integrator(Cubic2{90.0, 0.0}, HminControl(0.1, 0));
  Vec<2> y = Vec<2>::Zero();
  const StepResult<2> result = integrator.Step(0.0, &y, 0.2);
  EXPECT_EQ(result.status, StepStatus::kBelowMinimumContinued);
  EXPECT_EQ(result.step_taken_s, 0.1);
  EXPECT_EQ(result.reductions, 1);
}

TEST(KuttaMersonIntegrator, HminWithStpfOneAbortsOnTheSecondEvent) {
  // The original tolerates STPF events and aborts on the next one (the manual
  // says STPF = 1 terminates at the first).
  KuttaMersonIntegrator<2> integrator(Cubic2{90.0, 0.0}, HminControl(0.1, 1));
  Vec<2> y = Vec<2>::Zero();
  const StepResult<2> first = integrator.Step(0.0, &y, 1.0);
  EXPECT_EQ(first.status, StepStatus::kBelowMinimumContinued);
  const Vec<2> before = y;
  const StepResult<2> second = integrator.Step(first.step_taken_s, &y, first.next_step_s);
  EXPECT_EQ(second.status, StepStatus::kBelowMinimumAbort);
  EXPECT_FALSE(second.succeeded());
  EXPECT_EQ(second.step_taken_s, 0.0);
  EXPECT_EQ(y, before);  // state unchanged
  EXPECT_EQ(integrator.statistics().below_minimum_events, 2);
  // Still aborting until the count is reset (per GIS block in the original).
  EXPECT_EQ(integrator.Step(first.step_taken_s, &y, 1.0).status, StepStatus::kBelowMinimumAbort);
  integrator.ResetBelowMinimumEvents();
  EXPECT_EQ(integrator.Step(first.step_taken_s, &y, 1.0).status,
            StepStatus::kBelowMinimumContinued);
}

TEST(KuttaMersonIntegrator, StpfCountsEventsAcrossSections) {
  KuttaMersonIntegrator<2> integrator(Cubic2{90.0, 0.0}, HminControl(0.1, 2));
  Vec<2> y = Vec<2>::Zero();
  EXPECT_EQ(integrator.Step(0.0, &y, 1.0).status, StepStatus::kBelowMinimumContinued);
  integrator.set_control(HminControl(0.2, 2));  // a new section keeps the count
  EXPECT_EQ(integrator.Step(1.0, &y, 1.0).status, StepStatus::kBelowMinimumContinued);
  EXPECT_EQ(integrator.Step(2.0, &y, 1.0).status, StepStatus::kBelowMinimumAbort);
}

TEST(KuttaMersonIntegrator, HalvingCapBoundsTheLoopWhenHminIsZero) {
  // HMIN = 0 and a tolerance no step can meet: the cap ends it.
  StepControl<2> control = HminControl(0.0, 0);
  control.upper_tolerance[0] = 1e-300;
  control.lower_tolerance[0] = 0.0;
  KuttaMersonIntegrator<2> integrator(Cubic2{90.0, 0.0}, control);
  Vec<2> y = Vec<2>::Zero();
  const StepResult<2> result = integrator.Step(0.0, &y, 1.0);
  EXPECT_EQ(result.status, StepStatus::kBelowMinimumContinued);
  EXPECT_EQ(result.reductions, 60);
  EXPECT_EQ(result.step_taken_s, std::ldexp(1.0, -60));
  EXPECT_EQ(result.derivative_evaluations, 1 + 61 * 4);
}

TEST(KuttaMersonIntegrator, GrowthIsCappedByMaxStepAndNeverOverflows) {
  auto still = [](double, const Vec<1>&, Vec<1>* dydt) {
    dydt->setZero();
    return true;
  };
  StepControl<1> control = Control<1>(1.0, 0.1);
  control.max_step_s = 3.0;
  KuttaMersonIntegrator<1> capped(still, control);
  Vec<1> y(1.0);
  EXPECT_EQ(capped.Step(0.0, &y, 2.0).next_step_s, 3.0);

  KuttaMersonIntegrator<1> uncapped(still, Control<1>(1.0, 0.1));
  const StepResult<1> huge = uncapped.Step(0.0, &y, 1e308);
  EXPECT_EQ(huge.status, StepStatus::kAccepted);
  EXPECT_EQ(huge.next_step_s, 1e308);  // 2e308 overflows: the step is kept
}

// ---------------------------------------------------------------------------
// Termination on undefined derivatives.

TEST(KuttaMersonIntegrator, NaNCannotMakeItRunForever) {
  // The derivative turns NaN past t = 0.5. Drive the integrator the way a
  // section loop would, with a hard cap far above what is needed; it must stop
  // by itself with a failure status, the state left finite.
  for (bool hmin_zero : {false, true}) {
    auto f = [](double t, const Vec<1>& y, Vec<1>* dydt) {
      (*dydt)[0] = t > 0.5 ? kNaN : -y[0];
      return true;
    };
    StepControl<1> control = Control<1>(1e-8, 1e-10);
    if (hmin_zero) control.min_step_s = 0.0;
    KuttaMersonIntegrator<1> integrator(f, control);
    Vec<1> y(1.0);
    double t = 0.0, h = 0.1;
    StepResult<1> result;
    int calls = 0;
    for (; calls < 100000; ++calls) {
      result = integrator.Step(t, &y, h);
      if (!result.succeeded()) break;
      t += result.step_taken_s;
      h = result.next_step_s;
      ASSERT_LT(t, 10.0);
    }
    EXPECT_LT(calls, 1000);
    EXPECT_EQ(result.status, StepStatus::kNonFinite);
    EXPECT_TRUE(y.allFinite());
    EXPECT_LE(t, 0.5);
    EXPECT_LT(integrator.statistics().derivative_evaluations, 10000);
  }
}

TEST(KuttaMersonIntegrator, NaNAtAnyStageEndsTheStepAtOnce) {
  // NaN only at the last stage (t + h): no retry, no loop.
  for (int bad_stage = 0; bad_stage < 5; ++bad_stage) {
    int calls = 0;
    auto f = [&calls, bad_stage](double, const Vec<1>&, Vec<1>* dydt) {
      (*dydt)[0] = calls == bad_stage ? kNaN : 1.0;
      ++calls;
      return true;
    };
    KuttaMersonIntegrator<1> integrator(f, Control<1>(1.0, 0.1));
    Vec<1> y(2.0);
    const StepResult<1> result = integrator.Step(0.0, &y, 1.0);
    EXPECT_EQ(result.status, StepStatus::kNonFinite) << "stage " << bad_stage;
    EXPECT_EQ(result.derivative_evaluations, bad_stage + 1);
    EXPECT_EQ(result.step_taken_s, 0.0);
    EXPECT_EQ(y[0], 2.0);
  }
}

TEST(KuttaMersonIntegrator, UndefinedDerivativeIsReportedNotRetried) {
  int calls = 0;
  auto f = [&calls](double t, const Vec<1>&, Vec<1>* dydt) {
    ++calls;
    (*dydt)[0] = 1.0;
    return t < 0.4;  // undefined from t = 0.4 on
  };
  KuttaMersonIntegrator<1> integrator(f, Control<1>(1.0, 0.1));
  Vec<1> y(0.0);
  const StepResult<1> result = integrator.Step(0.0, &y, 1.0);  // stage at t = 0.5 fails
  EXPECT_EQ(result.status, StepStatus::kDerivativeFailed);
  EXPECT_EQ(result.derivative_evaluations, 4);
  EXPECT_EQ(calls, 4);
  EXPECT_EQ(y[0], 0.0);
  EXPECT_EQ(integrator.Step(0.5, &y, 0.1).status, StepStatus::kDerivativeFailed);
}

TEST(KuttaMersonIntegrator, NonFiniteInputsAreRejectedWithoutEvaluating) {
  int calls = 0;
  auto f = [&calls](double, const Vec<1>&, Vec<1>* dydt) {
    ++calls;
    (*dydt)[0] = 1.0;
    return true;
  };
  KuttaMersonIntegrator<1> integrator(f, Control<1>(1.0, 0.1));
  Vec<1> y(0.0);
  Vec<1> bad(kNaN);
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(integrator.Step(0.0, &y, kNaN).status, StepStatus::kNonFinite);
  EXPECT_EQ(integrator.Step(0.0, &y, inf).status, StepStatus::kNonFinite);
  EXPECT_EQ(integrator.Step(kNaN, &y, 1.0).status, StepStatus::kNonFinite);
  EXPECT_EQ(integrator.Step(0.0, &bad, 1.0).status, StepStatus::kNonFinite);
  EXPECT_EQ(integrator.StepOfSize(0.0, &y, kNaN).status, StepStatus::kNonFinite);
  EXPECT_EQ(integrator.StepOfSize(0.0, &bad, 1.0).status, StepStatus::kNonFinite);
  EXPECT_EQ(calls, 0);
  EXPECT_THROW(integrator.Step(0.0, &y, 0.0), std::invalid_argument);
  EXPECT_THROW(integrator.Step(0.0, &y, -1.0), std::invalid_argument);
}

TEST(KuttaMersonIntegrator, ErrorEstimateOverflowIsNonFinite) {
  // Finite stages whose combination overflows.
  auto f = [](double, const Vec<1>& y, Vec<1>* dydt) {
    (*dydt)[0] = 1e300 * y[0];
    return true;
  };
  KuttaMersonIntegrator<1> integrator(f, Control<1>(1.0, 0.1));
  Vec<1> y(1.0);
  EXPECT_EQ(integrator.Step(0.0, &y, 1.0).status, StepStatus::kNonFinite);
  EXPECT_EQ(y[0], 1.0);
}

// ---------------------------------------------------------------------------
// Invariants over many adaptive steps.

struct Kepler {
  double mu = 1.0;
  bool operator()(double, const Vec<4>& s, Vec<4>* dydt) const {
    const double r = std::hypot(s[0], s[1]);
    const double k = -mu / (r * r * r);
    *dydt << s[2], s[3], k * s[0], k * s[1];
    return true;
  }
  double Energy(const Vec<4>& s) const {
    return 0.5 * (s[2] * s[2] + s[3] * s[3]) - mu / std::hypot(s[0], s[1]);
  }
  static double AngularMomentum(const Vec<4>& s) { return s[0] * s[3] - s[1] * s[2]; }
};

// Integrates to t_end with adaptive steps, landing exactly with StepOfSize.
template <typename Check>
void FlyKepler(const Kepler& kepler, const StepControl<4>& control, Vec<4>* state, double t_end,
               Check check, double* min_step, double* max_step) {
  KuttaMersonIntegrator<4> integrator(kepler, control);
  double t = 0.0, h = control.step_s;
  *min_step = std::numeric_limits<double>::infinity();
  *max_step = 0.0;
  int steps = 0;
  while (t < t_end) {
    ASSERT_LT(++steps, 200000);
    StepResult<4> result;
    if (t + h >= t_end) {
      result = integrator.StepOfSize(t, state, t_end - t);
      ASSERT_EQ(result.status, StepStatus::kAccepted);
      t = t_end;
    } else {
      result = integrator.Step(t, state, h);
      ASSERT_EQ(result.status, StepStatus::kAccepted) << StepStatusName(result.status);
      t += result.step_taken_s;
      h = result.next_step_s;
      *min_step = std::min(*min_step, result.step_taken_s);
      *max_step = std::max(*max_step, result.step_taken_s);
    }
    check(*state);
  }
  EXPECT_EQ(integrator.statistics().below_minimum_events, 0);
}

TEST(KuttaMersonIntegrator, KeplerOrbitConservesEnergyAndAngularMomentum) {
  // e = 0.5, a = 1, mu = 1: periapsis 0.5, speed sqrt(3) there, period 2 pi.
  const Kepler kepler;
  StepControl<4> control = Control<4>(1e-9, 1e-11);
  control.step_s = 0.01;
  control.min_step_s = 1e-6;
  Vec<4> state(0.5, 0.0, 0.0, std::sqrt(3.0));
  const double energy = kepler.Energy(state);  // -mu/(2a) = -0.5
  const double momentum = Kepler::AngularMomentum(state);
  SSSP_EXPECT_CLOSE(energy, -0.5, 0.0, 1e-15);
  double worst_energy = 0.0, worst_momentum = 0.0;
  double min_step = 0.0, max_step = 0.0;
  const int orbits = 10;
  FlyKepler(
      kepler, control, &state, orbits * 2.0 * std::numbers::pi,
      [&](const Vec<4>& s) {
        worst_energy = std::max(worst_energy, std::fabs(kepler.Energy(s) - energy));
        worst_momentum = std::max(worst_momentum, std::fabs(Kepler::AngularMomentum(s) - momentum));
      },
      &min_step, &max_step);
  // Local errors below 1e-9 per state over a few thousand steps.
  EXPECT_LT(worst_energy / std::fabs(energy), 1e-6);
  EXPECT_LT(worst_momentum / momentum, 1e-6);
  // Back at periapsis after whole periods.
  SSSP_EXPECT_CLOSE(state[0], 0.5, 1e-5, 0.0);
  SSSP_EXPECT_CLOSE(state[1], 0.0, 1e-5, 0.0);
  // The control really adapted: short steps at periapsis, long at apoapsis.
  EXPECT_GE(max_step / min_step, 4.0) << min_step << " " << max_step;
}

TEST(KuttaMersonIntegrator, CircularEarthOrbitWithCompiledTolerances) {
  // Feet and seconds, the program's mu (CK) and the compiled TOL1/HTL1 (ft),
  // TOL2/HTL2 (ft/s), STEP = 5 s, HMIN = 0.05 s, HCOEF = 2: one orbit at
  // 100 n.mi. keeps its radius and energy.
  const Kepler kepler{1.407654e16};
  const double radius_ft = 20925741.0 + 100.0 * 6076.1155;
  const double speed_fps = std::sqrt(kepler.mu / radius_ft);
  const double period_s = 2.0 * std::numbers::pi * radius_ft / speed_fps;
  StepControl<4> control;
  control.upper_tolerance = {1.0, 1.0, 0.5, 0.5};
  control.lower_tolerance = {0.1, 0.1, 0.05, 0.05};
  Vec<4> state(radius_ft, 0.0, 0.0, speed_fps);
  const double energy = kepler.Energy(state);
  double worst_radius_ft = 0.0, min_step = 0.0, max_step = 0.0;
  FlyKepler(
      kepler, control, &state, period_s,
      [&](const Vec<4>& s) {
        worst_radius_ft = std::max(worst_radius_ft, std::fabs(std::hypot(s[0], s[1]) - radius_ft));
      },
      &min_step, &max_step);
  EXPECT_LT(worst_radius_ft, 50.0);
  EXPECT_LT(std::fabs(kepler.Energy(state) / energy - 1.0), 1e-6);
  SSSP_EXPECT_CLOSE(state[0], radius_ft, 200.0, 0.0);
  EXPECT_GT(max_step, control.step_s);  // the step grew from STEP
}

// ---------------------------------------------------------------------------
// Counting and allocation.

TEST(KuttaMersonIntegrator, CountsEveryDerivativeEvaluation) {
  int calls = 0;
  StepControl<2> control = Control<2>(0.01, 0.001);
  KuttaMersonIntegrator<2> integrator(Cubic2{90.0, 0.0, &calls}, control);
  Vec<2> y = Vec<2>::Zero();
  // e = h^4. Accepted at once (0.0039 <= 0.01): 5 (k0 + four stages).
  EXPECT_EQ(integrator.Step(0.0, &y, 0.25).derivative_evaluations, 5);
  // Two halvings (1 -> 0.5 -> 0.25): 1 + 3 * 4.
  EXPECT_EQ(integrator.Step(0.25, &y, 1.0).derivative_evaluations, 13);
  // Prescribed step: 5; with k0 supplied: 4.
  EXPECT_EQ(integrator.StepOfSize(0.5, &y, 0.1).derivative_evaluations, 5);
  Vec<2> k0;
  ASSERT_TRUE(integrator.EvaluateDerivative(0.6, y, &k0));
  EXPECT_EQ(integrator.StepOfSize(0.6, &y, 0.1, k0).derivative_evaluations, 4);
  EXPECT_EQ(integrator.statistics().derivative_evaluations, 5 + 13 + 5 + 1 + 4);
  EXPECT_EQ(integrator.statistics().derivative_evaluations, calls);
  EXPECT_EQ(integrator.statistics().steps_taken, 4);
  EXPECT_EQ(integrator.statistics().reductions, 2);
  integrator.ResetStatistics();
  EXPECT_EQ(integrator.statistics().derivative_evaluations, 0);

  // Over a long adaptive run the total equals the derivative's own count.
  calls = 0;
  int kepler_calls = 0;
  const Kepler kepler;
  KuttaMersonIntegrator<4> orbit(
      [&](double t, const Vec<4>& s, Vec<4>* d) {
        ++kepler_calls;
        return kepler(t, s, d);
      },
      Control<4>(1e-8, 1e-10));
  Vec<4> state(1.0, 0.0, 0.0, 1.0);
  double t = 0.0, h = 0.1;
  std::int64_t summed = 0;
  for (int i = 0; i < 500; ++i) {
    const StepResult<4> r = orbit.Step(t, &state, h);
    ASSERT_TRUE(r.succeeded());
    summed += r.derivative_evaluations;
    t += r.step_taken_s;
    h = r.next_step_s;
  }
  EXPECT_EQ(orbit.statistics().derivative_evaluations, kepler_calls);
  EXPECT_EQ(summed, kepler_calls);
  EXPECT_EQ(kepler_calls, 5 * 500 + 4 * orbit.statistics().reductions);
}

// The derivative's type is the integrator's template parameter: the same
// system through a std::function and through its own type steps the same
// states, bit for bit.
TEST(KuttaMersonIntegrator, ADerivativeOfItsOwnTypeStepsAsAStdFunction) {
  const Kepler kepler;
  KuttaMersonIntegrator<4> through_function(kepler, Control<4>(1e-8, 1e-10));
  KuttaMersonIntegrator<4, Kepler> direct(kepler, Control<4>(1e-8, 1e-10));
  Vec<4> a(1.0, 0.0, 0.0, 1.2), b = a;
  double t = 0.0, h = 0.1;
  for (int i = 0; i < 300; ++i) {
    const StepResult<4> ra = through_function.Step(t, &a, h);
    const StepResult<4> rb = direct.Step(t, &b, h);
    ASSERT_TRUE(ra.succeeded());
    ASSERT_EQ(ra.step_taken_s, rb.step_taken_s);
    ASSERT_EQ(ra.next_step_s, rb.next_step_s);
    for (int j = 0; j < 4; ++j)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a[j]), std::bit_cast<std::uint64_t>(b[j]));
    t += ra.step_taken_s;
    h = ra.next_step_s;
  }
  EXPECT_EQ(through_function.statistics().derivative_evaluations,
            direct.statistics().derivative_evaluations);
}

TEST(KuttaMersonIntegrator, SteppingDoesNotAllocate) {
  const Kepler kepler;
  TrajectoryStepControl unused_trajectory_control;  // instantiate the 12-state types too
  (void)unused_trajectory_control;
  KuttaMersonIntegrator<4> integrator(kepler, Control<4>(1e-8, 1e-10));
  Vec<4> state(1.0, 0.0, 0.0, 1.2);
  double t = 0.0, h = 0.1;
  const long before = ::sssp::testing::AllocationCount();
  for (int i = 0; i < 1000; ++i) {
    const StepResult<4> r = integrator.Step(t, &state, h);
    if (!r.succeeded()) break;
    t += r.step_taken_s;
    h = r.next_step_s;
  }
  integrator.StepOfSize(t, &state, 0.01);
  const long after = ::sssp::testing::AllocationCount();
  EXPECT_EQ(after - before, 0);
  EXPECT_GT(integrator.statistics().steps_taken, 1000);
}

// ---------------------------------------------------------------------------
// Settings.

TEST(StepControl, CompiledDefaultsAreValidAndSpreadAsTheOriginal) {
  const TrajectoryStepControl control;
  std::string error;
  EXPECT_TRUE(control.IsValid(&error)) << error;
  EXPECT_EQ(control.step_s, 5.0);
  EXPECT_EQ(control.min_step_s, 0.05);
  EXPECT_EQ(control.growth_factor, 2.0);
  EXPECT_EQ(control.reduction_factor, 0.5);
  EXPECT_FALSE(control.fixed_step);
  EXPECT_EQ(control.abort_on_min_step, 0);
  const std::array<double, 12> upper = {1.0, 0.5, 0.1, 0.1, 0.1, 0.1,
                                        1.0, 0.5, 0.5, 0.5, 0.5, 5.0e7};
  const std::array<double, 12> lower = {0.1, 0.05, 0.01, 0.01, 0.01, 0.01,
                                        0.1, 0.05, 0.05, 0.05, 0.05, 1.0e7};
  EXPECT_EQ(control.upper_tolerance, upper);
  EXPECT_EQ(control.lower_tolerance, lower);
  // TOL1..TOL8 -> 12 states: 1-7 direct, the four velocity integrals take TOL2, heat TOL8.
  const std::array<double, 12> spread =
      ExpandSectionTolerances({1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0});
  const std::array<double, 12> expected = {1, 2, 3, 4, 5, 6, 7, 2, 2, 2, 2, 8};
  EXPECT_EQ(spread, expected);
}

TEST(StepControl, IsValidNamesWhatIsWrong) {
  auto problem = [](auto mutate) {
    TrajectoryStepControl control;
    mutate(control);
    std::string error;
    const bool valid = control.IsValid(&error);
    EXPECT_FALSE(valid);
    EXPECT_FALSE(control.IsValid(nullptr));
    return error;
  };
  using C = TrajectoryStepControl;
  EXPECT_NE(problem([](C& c) { c.step_s = 0.0; }).find("STEP"), std::string::npos);
  EXPECT_NE(problem([](C& c) { c.min_step_s = -1.0; }).find("HMIN"), std::string::npos);
  EXPECT_NE(problem([](C& c) { c.growth_factor = 0.5; }).find("HCOEF"), std::string::npos);
  EXPECT_NE(problem([](C& c) { c.reduction_factor = 1.0; }).find("RCOEF"), std::string::npos);
  EXPECT_NE(problem([](C& c) { c.upper_tolerance[3] = kNaN; }).find("state 3"), std::string::npos);
  EXPECT_NE(problem([](C& c) { c.lower_tolerance[11] = 6e7; }).find("exceeds"), std::string::npos);
  EXPECT_NE(problem([](C& c) { c.abort_on_min_step = -1; }).find("STPF"), std::string::npos);
  EXPECT_NE(problem([](C& c) { c.max_halvings = -1; }).find("max_halvings"), std::string::npos);
  // Systems other than the trajectory have no compiled tolerances.
  std::string error;
  EXPECT_FALSE(StepControl<2>().IsValid(&error));
  EXPECT_NE(error.find("tolerance"), std::string::npos);
  EXPECT_THROW(KuttaMersonIntegrator<2>(Cubic2{}, StepControl<2>()), std::invalid_argument);
  EXPECT_THROW(TrajectoryIntegrator(TrajectoryIntegrator::Derivative(), TrajectoryStepControl()),
               std::invalid_argument);
}

TEST(StepStatus, HasStableNames) {
  EXPECT_STREQ(StepStatusName(StepStatus::kAccepted), "accepted");
  EXPECT_STREQ(StepStatusName(StepStatus::kBelowMinimumContinued), "below_minimum_continued");
  EXPECT_STREQ(StepStatusName(StepStatus::kBelowMinimumAbort), "below_minimum_abort");
  EXPECT_STREQ(StepStatusName(StepStatus::kDerivativeFailed), "derivative_failed");
  EXPECT_STREQ(StepStatusName(StepStatus::kNonFinite), "non_finite");
}

}  // namespace
}  // namespace sssp::trajectory
