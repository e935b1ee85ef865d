// The general iteration flown: the reference run's two ascent blocks converge
// to the original's answers from the deck's starting guesses.
#include "engine/trajectory/gis_flight.h"

#include <gtest/gtest.h>

#include <cmath>

#include "tests/engine/trajectory/reference_ascent.h"
#include "tests/support/expect_close.h"

namespace sssp::trajectory {
namespace {

// The blocks as the compiled ascent profile sets them up (TRAJC) around the
// deck's own items (ECC1(1)=92, EC1(1)=1, ECT1(1)=.002, CVM1(1)=20, CVL1(1)=.05;
// CVC1/CVC2(2)=35/45, EC1(2)=607610 ft, EC2(2)=0, ECT=200 ft/.01 deg, limits, DCV=.2).
void SetUpAscentBlocks(model::ParameterSet* d) {
  d->Set("GIS", {1}, 1.0);
  d->Set("CVC1", {1}, 62.0);   // PITX
  d->Set("CVN1", {1}, 201.0);  // primary in section 1, secondary in section 2
  d->Set("ECN1", {1}, 3.0);    // staging
  d->Set("GIS", {2}, 4.0);
  d->Set("CVN1", {2}, 5.0);
  d->Set("CVN2", {2}, 5.0);
  d->Set("ECC1", {2}, 8.0);   // altitude
  d->Set("ECC2", {2}, 42.0);  // inertial flight-path angle
  d->Set("ECN1", {2}, 7.0);
  d->Set("ECN2", {2}, 7.0);
}

TEST(GisFlight, OneByOneTargetsTheStagingDynamicPressureThroughLog10Q) {
  auto reference = ReferenceAscentToStaging();
  if (!reference) GTEST_SKIP() << "no ../shared/reference beside the checkout";
  model::ParameterSet& d = *reference;
  SetUpAscentBlocks(&d);
  d.Set("GIS", {2}, 0.0);   // block 1 alone, to staging
  d.Set("PITX", {1}, 1.0);  // a guess: the original converged on 1.0683794
  d.Set("PITX", {2}, 1.0);
  // The first slope d(log10 q)/d(PITX): the synthesis estimates it (TAMPER's
  // predictor gives about 20 for this vehicle); the secant takes over after.
  const IteratedFlightResult r = FlyWithIteration(d, 1, FlightBudget{}, 20.0, nullptr);
  ASSERT_TRUE(r.succeeded()) << r.input_error << (r.blocks.empty() ? "" : r.blocks[0].message);
  ASSERT_EQ(r.blocks.size(), 1u);
  const GisBlockOutcome& b = r.blocks[0];
  EXPECT_LE(std::fabs(b.end_conditions[0] - 1.0), 0.002);  // log10 q = 1 within ECT
  SSSP_EXPECT_CLOSE(r.data1.Get("PITX", {1}), 1.0683794, 0.005, 0.0);
  EXPECT_EQ(r.data1.Get("PITX", {2}), r.data1.Get("PITX", {1}));  // the secondary follows
  EXPECT_LE(b.trajectories, 6);
}

TEST(GisFlight, TwoByTwoConvergesTheAscentToInjection) {
  auto reference = ReferenceAscentToInjection();
  if (!reference) GTEST_SKIP() << "no ../shared/reference beside the checkout";
  model::ParameterSet& d = *reference;
  SetUpAscentBlocks(&d);
  d.Set("PSIDT", {5}, 100.0);  // the deck's guesses
  d.Set("SALP", {5}, -15.0);
  const IteratedFlightResult r = FlyWithIteration(d, 1, FlightBudget{}, 20.0, nullptr);
  ASSERT_EQ(r.blocks.size(), 2u) << r.input_error;
  for (const GisBlockOutcome& b : r.blocks) {
    EXPECT_EQ(b.result, GisStepType::kConverged) << b.message;
  }
  ASSERT_TRUE(r.succeeded());
  const GisBlockOutcome& block2 = r.blocks[1];
  EXPECT_LE(std::fabs(block2.end_conditions[0] - 607610.0), 200.0);  // injection altitude
  EXPECT_LE(std::fabs(block2.end_conditions[1]), 0.01);              // horizontal, inertial
  // The original's converged controls: PSIDT(5) = 125.71707, SALP(5) = -45.05784.
  SSSP_EXPECT_CLOSE(r.data1.Get("PSIDT", {5}), 125.71707, 0.5, 0.0);
  SSSP_EXPECT_CLOSE(r.data1.Get("SALP", {5}), -45.05784, 0.5, 0.0);
  ASSERT_TRUE(r.flight.succeeded());
  EXPECT_EQ(r.flight.sections.size(), 7u);
  // The Newton-Broyden convergence shows in the predictions' misses (every
  // trajectory after the base point and the two Jacobian columns), scaled by
  // the tolerances: the last prediction cuts the miss by more than 10x, far
  // faster than the first one did.
  std::vector<double> misses;
  for (size_t i = 3; i < block2.residual_history.size(); ++i) {
    const auto& res = block2.residual_history[i];
    misses.push_back(std::hypot(res[0] / 200.0, res[1] / 0.01));
  }
  ASSERT_GE(misses.size(), 3u);
  EXPECT_LT(misses.back(), 1.0);
  const double last_ratio = misses[misses.size() - 1] / misses[misses.size() - 2];
  const double first_ratio = misses[1] / misses[0];
  EXPECT_LT(last_ratio, 0.1);
  EXPECT_LT(last_ratio, first_ratio);
}

TEST(GisFlight, CrgfSetsTheEndConditionToTheRangeAngle) {
  model::ParameterSet d(model::Block::kData1);
  d.Set("WGH", {}, 1e5);
  d.Set("LAT", {}, 0.0);
  d.Set("LNG", {}, 0.0);
  d.Set("AZM", {}, 90.0);  // eastward: the short way round to an eastern target
  d.Set("CRGF", {3}, 1.0);
  d.Set("TLAT", {3}, 0.0);
  d.Set("TLNG", {3}, 25.0);
  d.Set("CRGF", {4}, 2.0);
  d.Set("TLAT", {4}, 30.0);
  d.Set("TLNG", {4}, 0.0);
  d.Set("SEC", {}, 1.0);
  d.Set("STGV", {1}, 1.0);
  const IteratedFlightResult r = FlyWithIteration(d, 0, FlightBudget{}, 100.0, nullptr);
  EXPECT_TRUE(r.input_error.empty()) << r.input_error;
  SSSP_EXPECT_CLOSE(r.data1.Get("EC1", {3}), 25.0, 1e-9, 0.0);  // along the equator
  SSSP_EXPECT_CLOSE(r.data1.Get("EC2", {4}), 30.0, 1e-9, 0.0);  // along the meridian
  EXPECT_EQ(r.data1.Get("EC1", {4}), 0.0);
}

TEST(GisFlight, AnInconsistentBlockIsAnInputError) {
  model::ParameterSet d(model::Block::kData1);
  d.Set("WGH", {}, 1e5);
  d.Set("GIS", {1}, 1.0);  // no control variable given
  const IteratedFlightResult r = FlyWithIteration(d, 0, FlightBudget{}, 100.0, nullptr);
  EXPECT_FALSE(r.succeeded());
  EXPECT_FALSE(r.input_error.empty());
}

}  // namespace
}  // namespace sssp::trajectory
