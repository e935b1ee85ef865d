// GTSM flown alone: the shipped single-stage deck end to end, determinism,
// and the failures a flight reports as values.
#include "engine/trajectory/flight.h"

#include <gtest/gtest.h>


#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "engine/input/deck.h"
#include "engine/synthesis/synthesis.h"
#include "tests/engine/trajectory/reference_ascent.h"
#include "tests/support/allocation_counter.h"
#include "tests/support/expect_close.h"
#include "tests/support/test_paths.h"

namespace sssp::trajectory {
namespace {

model::ParameterSet SingleStage() {
  return input::ReadDeckFile(testing::SourceDir() / "studies" / "decks" / "gtsm-single-stage.deck")
      .cases[0]
      .trajectory;
}

// Records the end point of every section.
class SectionEnds final : public FlightRecorder {
 public:
  void Record(Point point, int, double, const State& y, const FlightModel& model) override {
    if (point != Point::kSectionEnd) return;
    ends.push_back(y);
    altitude_ft.push_back(model.Output(8));
    q_psf.push_back(model.Output(9));
  }
  std::vector<State> ends;
  std::vector<double> altitude_ft, q_psf;
};

TEST(Flight, SingleStageRocketFliesItsFourSections) {
  SectionEnds ends;
  const TrajectoryResult r = FlyTrajectory(SingleStage(), 0, FlightBudget{}, &ends);
  ASSERT_TRUE(r.succeeded()) << r.input_error << r.message;
  ASSERT_EQ(r.sections.size(), 4u);
  for (const SectionResult& s : r.sections) EXPECT_EQ(s.end, SectionEnd::kTerminated) << s.message;
  ASSERT_EQ(ends.ends.size(), 4u);
  // Section 1: vertical rise for 10 s; section 2: 20 s of pitch-over at 0.5 deg/s;
  // section 3: burn to 30,000 lb; section 4: coast to apogee (gamma = 0).
  SSSP_EXPECT_CLOSE(ends.ends[0][state::kWeight], 100000.0 - 10.0 * 500.0, 1e-6, 0.0);
  SSSP_EXPECT_CLOSE(ends.ends[2][state::kWeight], 30000.0, 1.0, 0.0);
  SSSP_EXPECT_CLOSE(r.y_end[state::kFlightPathAngle], 0.0, 0.001, 0.0);
  SSSP_EXPECT_CLOSE(r.t_end_s, 307.8, 1.0, 0.0);
  EXPECT_GT(ends.ends[2][state::kDragLoss], 0.0);
  EXPECT_GT(ends.ends[2][state::kGravityLoss], 1000.0);
  EXPECT_GT(r.max_q_psf, 300.0);
  EXPECT_LT(r.max_q_psf, 2000.0);
  EXPECT_GT(ends.altitude_ft.back(), 300000.0);  // above the atmosphere at apogee
  EXPECT_EQ(ends.q_psf.back(), 0.0);
  // The ideal velocity is the rocket equation of the burn with the varying Isp bounded
  // by its sea-level and vacuum values.
  const double g0 = 32.174049, ln_ratio = std::log(100000.0 / 30000.0);
  EXPECT_GT(ends.ends[2][state::kIdealVelocity], 260.0 * g0 * ln_ratio);
  EXPECT_LT(ends.ends[2][state::kIdealVelocity], 300.0 * g0 * ln_ratio);
}

TEST(Flight, SameInputsGiveBitIdenticalFlights) {
  const model::ParameterSet d = SingleStage();
  const TrajectoryResult a = FlyTrajectory(d, 0, FlightBudget{}, nullptr);
  const TrajectoryResult b = FlyTrajectory(d, 0, FlightBudget{}, nullptr);
  EXPECT_EQ(a.y_end, b.y_end);
  EXPECT_EQ(a.t_end_s, b.t_end_s);
  EXPECT_EQ(a.derivative_evaluations, b.derivative_evaluations);
}

TEST(Flight, InputsThatCannotFlyAreReportedNotThrown) {
  model::ParameterSet d(model::Block::kData1);  // WGH = 0: nothing to fly
  const TrajectoryResult r = FlyTrajectory(d, 0, FlightBudget{}, nullptr);
  EXPECT_FALSE(r.succeeded());
  EXPECT_NE(r.input_error.find("WGH"), std::string::npos) << r.input_error;
}

TEST(Flight, AtmosphereOutOfRangeEndsTheCaseAtAStepEnd) {
  model::ParameterSet d = SingleStage();
  // A two-point atmosphere up to 20,000 ft with no ceiling below it.
  d.Set("XKA0", {}, 2.0);
  d.Set("ALT", {1}, 0.0);
  d.Set("ALT", {2}, 20000.0);
  d.Set("PRS", {1}, 14.7);
  d.Set("PRS", {2}, 6.75);
  d.Set("VLS", {1}, 1116.0);
  d.Set("VLS", {2}, 1037.0);
  const TrajectoryResult r = FlyTrajectory(d, 0, FlightBudget{}, nullptr);
  EXPECT_EQ(r.failure, FlightFailure::kTableOutOfRange) << r.message;
  EXPECT_NE(r.message.find("atmosphere"), std::string::npos) << r.message;
}

TEST(Flight, BudgetStopsARunawayCase) {
  FlightBudget budget;
  budget.max_derivative_evaluations = 50;
  const TrajectoryResult r = FlyTrajectory(SingleStage(), 0, budget, nullptr);
  EXPECT_EQ(r.failure, FlightFailure::kBudget);
}

TEST(Flight, TheVehicleModelDoesNotAllocateInAStep) {
  std::string error;
  const auto inputs = BuildTrajectoryInputs(SingleStage(), 0, SolidMotors{}, &error);
  ASSERT_TRUE(inputs) << error;
  GtsmModel model(*inputs);
  State y = inputs->initial.state;
  State dydt;
  {  // the counter sees allocations at all
    const long before = ::sssp::testing::AllocationCount();
    auto probe = std::make_unique<int>(1);
    EXPECT_GT(::sssp::testing::AllocationCount(), before);
  }
  for (int k = 1; k <= 4; ++k) {
    model.BeginSection(k, 10.0 * k, y);
    ASSERT_TRUE(model.Finalize(10.0 * k, y));
    const long before = ::sssp::testing::AllocationCount();
    for (int i = 0; i < 100; ++i) {
      y[state::kVelocity] += 10.0;
      y[state::kRadius] += 100.0;
      model.Derivative(10.0 * k + 0.1 * i, y, &dydt);
      model.Finalize(10.0 * k + 0.1 * i, y);
    }
    EXPECT_EQ(::sssp::testing::AllocationCount() - before, 0) << "section " << k;
  }
}

// The inputs a cache brings up to date for one changed element must equal the
// inputs built afresh, for every element of $DATA1 (flags, tables, section
// settings alike) and after any earlier change: a trial changes one element
// from the last trial's set, which also restores the element changed before.
void ExpectUpdatesEqualRebuilds(const model::ParameterSet& base, int fsec, bool return_flight) {
  std::string error;
  TrajectoryInputsCache cache(fsec, SolidMotors{}, return_flight);
  ASSERT_NE(cache.For(base, &error), nullptr) << error;
  const std::span<const double> values = base.storage();
  int rebuilt_failures = 0;
  std::int64_t pieces_before = cache.pieces_built();
  for (size_t e = 0; e < values.size(); ++e) {
    model::ParameterSet trial = base;
    const double v = values[e];
    // A flag goes from 0 to 1; anything else moves by a quarter and a half.
    const double changed = v == 0.0 ? 1.0 : v * 1.25 + 0.5;
    for (const model::ParameterSpec& spec : model::ParameterRegistry::Get().Parameters(
             model::Block::kData1)) {
      const int flat = static_cast<int>(e) - spec.offset;
      if (flat >= 0 && flat < spec.element_count()) trial.Set(spec, flat, changed);
    }
    std::string rebuilt_error, updated_error;
    std::optional<TrajectoryInputs> rebuilt = BuildTrajectoryInputs(trial, fsec, SolidMotors{},
                                                                    &rebuilt_error);
    if (rebuilt) rebuilt->return_flight = return_flight;
    const TrajectoryInputs* updated = cache.For(trial, &updated_error);
    ASSERT_EQ(rebuilt.has_value(), updated != nullptr) << "element " << e << ": " << rebuilt_error
                                                        << " / " << updated_error;
    if (!rebuilt) {
      ++rebuilt_failures;
      EXPECT_EQ(updated_error, rebuilt_error) << "element " << e;
      continue;
    }
    ASSERT_TRUE(*updated == *rebuilt) << "element " << e << " changed from " << v << " to "
                                      << changed;
  }
  ASSERT_NE(cache.For(base, &error), nullptr) << error;
  std::optional<TrajectoryInputs> again = BuildTrajectoryInputs(base, fsec, SolidMotors{}, &error);
  ASSERT_TRUE(again);
  again->return_flight = return_flight;
  EXPECT_TRUE(*cache.For(base, &error) == *again);
  // The cache must have built fewer pieces than a rebuild for every trial
  // would, or it saves nothing.
  const std::int64_t full = static_cast<std::int64_t>(values.size()) * (7 + kMaxSections);
  EXPECT_LT(cache.pieces_built() - pieces_before, full / 2);
  EXPECT_LT(rebuilt_failures, static_cast<int>(values.size()));
}

TEST(Flight, UpdatedInputsEqualRebuiltInputsForEveryElement) {
  ExpectUpdatesEqualRebuilds(SingleStage(), 0, false);
}

TEST(Flight, UpdatedInputsEqualRebuiltInputsForASynthesizedShuttle) {
  const auto cases = input::ReadDeckFile(testing::SourceDir() / "studies" / "decks" /
                                         "option-flyback5-blocks34.deck")
                         .cases;
  ASSERT_FALSE(cases.empty());
  const synthesis::SynthesisResult r = synthesis::Synthesize(cases[0], {}, nullptr);
  ASSERT_TRUE(r.succeeded()) << r.message;
  ExpectUpdatesEqualRebuilds(r.data1, 0, false);
  ExpectUpdatesEqualRebuilds(r.data1, 0, true);
}

// The synthesis carries one cache from pass to pass: between two passes many
// elements change at once (the sizing's weights, flows and areas, the
// converged controls), and a cache may be retargeted to another FSEC,
// strap-on set or kind of flight. Whatever the sequence, the inputs it gives
// equal the inputs built afresh; retargeted to what it already stands for,
// or given the set it stands for, it builds nothing.
TEST(Flight, ACarriedCacheEqualsRebuiltInputsFromPassToPass) {
  auto synthesized = [](const std::filesystem::path& deck) {
    const auto cases = input::ReadDeckFile(deck).cases;
    EXPECT_FALSE(cases.empty()) << deck;
    const synthesis::SynthesisResult r = synthesis::Synthesize(cases.at(0), {}, nullptr);
    EXPECT_TRUE(r.succeeded()) << deck << ": " << r.message;
    return std::pair{cases.at(0).trajectory, r.data1};
  };
  // Two vehicles: the flyback-5 shuttle (with its return) and the trial deck's.
  const auto [flyback_deck, flyback] =
      synthesized(testing::SourceDir() / "studies" / "decks" / "option-flyback5-blocks34.deck");
  const auto [trial_deck, trial] = synthesized(testing::TrialDeck());
  model::ParameterSet halfway = flyback;  // every other element the trial vehicle's
  for (const model::ParameterSpec& spec :
       model::ParameterRegistry::Get().Parameters(model::Block::kData1)) {
    for (int flat = 0; flat < spec.element_count(); ++flat) {
      if ((spec.offset + flat) % 2 == 0) halfway.Set(spec, flat, trial.storage()[spec.offset + flat]);
    }
  }
  SolidMotors solids;
  solids.count = 2.0;
  solids.thrust_constant_lb = 1.2e6;
  solids.thrust_slope_lb_per_s = -5000.0;
  solids.vacuum_isp_s = 285.0;
  solids.exit_area_in2 = 4000.0;
  TrajectoryInputsCache cache(0, SolidMotors{}, false);
  int compared = 0;
  auto expect_rebuilt = [&](const model::ParameterSet& d, int fsec, const SolidMotors& motors,
                            bool return_flight) {
    cache.Retarget(fsec, motors, return_flight);
    std::string rebuilt_error, updated_error;
    std::optional<TrajectoryInputs> rebuilt = BuildTrajectoryInputs(d, fsec, motors, &rebuilt_error);
    if (rebuilt) rebuilt->return_flight = return_flight;
    const TrajectoryInputs* updated = cache.For(d, &updated_error);
    ASSERT_EQ(rebuilt.has_value(), updated != nullptr) << rebuilt_error << " / " << updated_error;
    if (!rebuilt) {
      EXPECT_EQ(updated_error, rebuilt_error);
      return;
    }
    EXPECT_TRUE(*updated == *rebuilt) << "fsec " << fsec << ", return " << return_flight;
    ++compared;
    const std::int64_t built = cache.pieces_built();
    cache.Retarget(fsec, motors, return_flight);
    ASSERT_NE(cache.For(d, &updated_error), nullptr);
    EXPECT_EQ(cache.pieces_built(), built) << "a cache given what it stands for rebuilt";
  };
  for (bool return_flight : {false, true}) {
    expect_rebuilt(flyback_deck, 0, SolidMotors{}, return_flight);
    expect_rebuilt(flyback, 0, SolidMotors{}, return_flight);
    expect_rebuilt(halfway, 0, SolidMotors{}, return_flight);
    expect_rebuilt(trial, 0, SolidMotors{}, return_flight);
    expect_rebuilt(flyback, 0, SolidMotors{}, return_flight);
    expect_rebuilt(trial_deck, 1, SolidMotors{}, return_flight);
    expect_rebuilt(trial, 1, solids, return_flight);
    expect_rebuilt(flyback, 1, solids, return_flight);
    expect_rebuilt(trial, 0, SolidMotors{}, return_flight);
  }
  // Every synthesized and mixed set builds (a deck's own $DATA1, before the
  // synthesis supplies its weights, need not: both ways then fail alike).
  EXPECT_GE(compared, 14);
}

TEST(Flight, SteppingDoesNotDependOnTheRecorder) {
  SectionEnds ends;
  const model::ParameterSet d = SingleStage();
  EXPECT_EQ(FlyTrajectory(d, 0, FlightBudget{}, &ends).y_end,
            FlyTrajectory(d, 0, FlightBudget{}, nullptr).y_end);
}

}  // namespace
}  // namespace sssp::trajectory

namespace sssp::trajectory {
namespace {

// The reference run's ascent through staging, flown alone: the deck
// tests/data/original/trial-25klb/trial-25klb.deck with the values the
// original's synthesis supplied on its converged pass, as its listing
// (original-listing.txt, lines 1116-1276) prints them: liftoff weight
// 2,519,442 lb, weight flow 8,398.1214 lb/s at Isp 450 s vacuum / 390 s sea
// level, booster and orbiter wing areas 4,687.70 and 2,451.49 ft^2, the
// converged pitch-rate factor PITX = 1.0683794, the booster burnout weight
// 839,818.02 lb and the orbiter gross weight 468,606.82 lb.
TEST(Flight, ReproducesTheReferenceAscentThroughStaging) {
  model::ParameterSet d = ReferenceAscentToStaging();
  // The 32-bit and 64-bit runs of the original differ by about 3 ppm: below that,
  // agreement means nothing (tests/data/README.md). We agree to 1.3 ppm or
  // better; the inputs above carry 6 to 8 printed digits.
  constexpr double kFloor = 3e-6;
  SectionEnds ends;
  const TrajectoryResult r = FlyTrajectory(d, /*fsec=*/1, FlightBudget{}, &ends);
  ASSERT_TRUE(r.succeeded()) << r.input_error << r.message;
  ASSERT_EQ(ends.ends.size(), 3u);
  // End of section 1 (t = 20 s, fixed 2 s steps): listing line 1146.
  const State& s1 = ends.ends[0];
  SSSP_EXPECT_CLOSE(ends.altitude_ft[0], 2134.2042, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(s1[state::kVelocity], 226.13943, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(s1[state::kFlightPathAngle], 79.358128, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(s1[state::kWeight], 2351479.6, 0.0, 1e-7);
  // End of section 2 (booster burnout on weight): listing line 1218.
  const State& s2 = ends.ends[1];
  SSSP_EXPECT_CLOSE(ends.altitude_ft[1], 229248.41, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(s2[state::kVelocity], 11255.523, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(s2[state::kFlightPathAngle], 6.8141812, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(s2[state::kIdealVelocity], 15476.246, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(ends.q_psf[1], 11.168820, 0.0, kFloor);
  // Staging, the end of section 3 (2 s coast): listing line 1262.
  SSSP_EXPECT_CLOSE(ends.altitude_ft[2], 231866.77, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(ends.ends[2][state::kVelocity], 11247.960, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(ends.q_psf[2], 9.9933016, 0.0, kFloor);
  // The staging jettison leaves the orbiter.
  SSSP_EXPECT_CLOSE(r.y_end[state::kWeight], 468606.82, 1e-6, 0.0);
}

}  // namespace
}  // namespace sssp::trajectory

namespace sssp::trajectory {
namespace {

TEST(Flight, OrbitOutputsOnRequestAndTheImpactPointOfTheCoast) {
  model::ParameterSet d = SingleStage();
  d.Set("ORB", {4}, 3.0);  // conic elements and the spherical impact point in the coast
  class LastOutputs final : public FlightRecorder {
   public:
    void Record(Point, int section, double, const State&, const FlightModel& model) override {
      if (section != 4) return;
      for (int code : {73, 84, 87, 100}) last[code] = model.Output(code);
    }
    std::map<int, double> last;
  } recorder;
  const TrajectoryResult r = FlyTrajectory(d, 0, FlightBudget{}, &recorder);
  ASSERT_TRUE(r.succeeded()) << r.message;
  EXPECT_GT(recorder.last[73], 0.0);  // eccentricity of the suborbital ellipse
  EXPECT_LT(recorder.last[73], 1.0);
  EXPECT_GT(recorder.last[100], 600000.0);  // apogee altitude, ft: about where the coast ends
  EXPECT_NE(recorder.last[84], 0.0);        // impact latitude
  EXPECT_GT(recorder.last[87], 100.0);      // time to impact, s, from apogee
  // Without ORB nothing of the group is computed.
  const TrajectoryResult plain = FlyTrajectory(SingleStage(), 0, FlightBudget{}, &recorder);
  ASSERT_TRUE(plain.succeeded());
  EXPECT_EQ(plain.y_end, r.y_end);  // outputs do not change the flight
}

}  // namespace
}  // namespace sssp::trajectory

namespace sssp::trajectory {
namespace {

// The orbiter's half of the reference ascent (listing lines 1336-1460): the
// 2 s coast of section 4, then linear-cotangent steering (ALPC 19) from
// psi_1 = 90 - gamma_0 + SALP(5) to PSIDT(5) at t_f, with the converged GIS
// block 2 controls PSIDT(5) = 125.71707 deg and SALP(5) = -45.05784 deg and
// the LCS duration ALPDT(5) = 226.50742 s (recovered from the listing's pitch
// angles: cot psi is linear in time, and its printed values fix K1, K2 to 7
// digits); the orbiter flow 1,457.8819 lb/s at Isp 450 s (SIMPO 6 with the
// 10/10/3 g limits of TWD14), section 5 for 100 s, 6 to 3 g axial load (33),
// 7 to 25,568 ft/s inertial velocity (41, as TRAJC sets STGC(7)).
TEST(Flight, ReproducesTheReferenceAscentToInjection) {
  const model::ParameterSet d = ReferenceAscentToInjection();
  constexpr double kFloor = 3e-6;  // as in the staging test
  SectionEnds ends;
  const TrajectoryResult r = FlyTrajectory(d, /*fsec=*/1, FlightBudget{}, &ends);
  ASSERT_TRUE(r.succeeded()) << r.input_error << r.message;
  ASSERT_EQ(ends.ends.size(), 7u);
  for (const SectionResult& s : r.sections) EXPECT_EQ(s.end, SectionEnd::kTerminated) << s.message;
  // End of section 5 (t = 314.53779 s): listing line 1366.
  SSSP_EXPECT_CLOSE(ends.altitude_ft[4], 416721.96, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(ends.ends[4][state::kVelocity], 15436.164, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(ends.ends[4][state::kWeight], 322818.63, 0.0, kFloor);
  // End of section 6 on 3 g axial load (t = 385.97423 s): line 1410.
  SSSP_EXPECT_CLOSE(r.sections.size() >= 6 ? ends.ends[5][state::kWeight] : 0.0, 218672.73, 0.0,
                    kFloor);
  SSSP_EXPECT_CLOSE(ends.altitude_ft[5], 572749.53, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(ends.ends[5][state::kVelocity], 20722.995, 0.0, kFloor);
  // Injection, the end of section 7 at 25,568 ft/s inertial (t = 426.15032 s): line 1454.
  SSSP_EXPECT_CLOSE(ends.altitude_ft[6], 607628.16, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(ends.ends[6][state::kVelocity], 24192.351, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(ends.ends[6][state::kWeight], 167291.15, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(r.t_end_s, 426.15032, 0.0, kFloor);
  SSSP_EXPECT_CLOSE(ends.ends[6][state::kIdealVelocity], 30389.326, 0.0, kFloor);
}

}  // namespace
}  // namespace sssp::trajectory
