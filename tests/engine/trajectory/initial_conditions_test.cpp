#include "engine/trajectory/initial_conditions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "tests/support/expect_close.h"

namespace sssp::trajectory {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

model::ParameterSet Data1() {
  model::ParameterSet d(model::Block::kData1);
  d.Set("WGH", {}, 1e6);
  return d;
}

TEST(InitialConditions, RadiusFromAltitudeOrAltitudeFromRadius) {
  model::ParameterSet d = Data1();
  d.Set("LAT", {}, 28.5);
  d.Set("ALT0", {}, 1000.0);
  auto ic = ComputeInitialConditions(d, nullptr);
  ASSERT_TRUE(ic);
  const MotionConstants c = MotionConstantsFrom(d);
  const double surface = earth::SurfaceRadius_ft(c.earth, 28.5 * kRad);
  SSSP_EXPECT_CLOSE(ic->state[state::kRadius], surface + 1000.0, 1e-6, 0.0);
  d.Set("ALTF", {}, 1.0);
  d.Set("RAD", {}, surface + 5000.0);
  ic = ComputeInitialConditions(d, nullptr);
  SSSP_EXPECT_CLOSE(ic->altitude_ft, 5000.0, 1e-6, 0.0);
  SSSP_EXPECT_CLOSE(ic->state[state::kRadius], surface + 5000.0, 0.0, 0.0);
}

TEST(InitialConditions, CompiledValuesGiveAVerticalLaunchFromTheWesternTestRange) {
  auto ic = ComputeInitialConditions(Data1(), nullptr);
  ASSERT_TRUE(ic);
  EXPECT_EQ(ic->state[state::kFlightPathAngle], 90.0);
  EXPECT_EQ(ic->state[state::kAzimuth], 270.0);
  EXPECT_EQ(ic->state[state::kLatitude], 34.5815);
  SSSP_EXPECT_CLOSE(ic->state[state::kLongitude], 360.0 - 120.6233, 1e-9, 0.0);  // cycle check
  EXPECT_EQ(ic->state[state::kWeight], 1e6);
  EXPECT_EQ(ic->pitch_attitude_deg, 0.0);  // PSIF = 1, PSI = 0
  EXPECT_EQ(ic->alpha_deg, 0.0);           // 90 - PSI - GAM
}

TEST(InitialConditions, PitchAttitudeOrAngleOfAttack) {
  model::ParameterSet d = Data1();
  d.Set("GAM", {}, 80.0);
  d.Set("PSI", {}, 4.0);
  auto ic = ComputeInitialConditions(d, nullptr);
  EXPECT_EQ(ic->alpha_deg, 6.0);
  d.Set("PSIF", {}, 0.0);
  d.Set("ALP", {}, 5.0);
  ic = ComputeInitialConditions(d, nullptr);
  EXPECT_EQ(ic->pitch_attitude_deg, 5.0);
}

TEST(InitialConditions, PrifKeepsAnglesOutsideTheCycle) {
  model::ParameterSet d = Data1();
  d.Set("AZM", {}, -90.0);
  auto ic = ComputeInitialConditions(d, nullptr);
  EXPECT_EQ(ic->state[state::kAzimuth], 270.0);
  d.Set("PRIF", {2}, 1.0);
  ic = ComputeInitialConditions(d, nullptr);
  EXPECT_EQ(ic->state[state::kAzimuth], -90.0);
  EXPECT_EQ(ic->state[state::kLongitude], -120.6233);
}

TEST(InitialConditions, InertialVelocityIsConvertedToTheRotatingEarth) {
  model::ParameterSet d = Data1();
  d.Set("LAT", {}, 0.0);
  d.Set("GAM", {}, 0.0);
  d.Set("AZM", {}, 90.0);
  d.Set("VEL", {}, 25000.0);
  d.Set("VGAI", {}, 1.0);
  auto ic = ComputeInitialConditions(d, nullptr);
  ASSERT_TRUE(ic);
  const double omega = d.Get("WE") * kRad;
  SSSP_EXPECT_CLOSE(ic->state[state::kVelocity], 25000.0 - omega * d.Get("A"), 1e-6, 0.0);
  SSSP_EXPECT_CLOSE(ic->state[state::kAzimuth], 90.0, 1e-9, 0.0);
  SSSP_EXPECT_CLOSE(ic->state[state::kFlightPathAngle], 0.0, 1e-12, 0.0);
  // And back: the inertial velocity of the converted state is the input.
  double vi = 0.0, gi = 0.0;
  InertialVelocity(MotionConstantsFrom(d).earth, ic->state, &vi, &gi);
  SSSP_EXPECT_CLOSE(vi, 25000.0, 1e-6, 0.0);
}

TEST(InitialConditions, AzimuthFromAnInclination) {
  model::ParameterSet d = Data1();
  d.Set("LAT", {}, 28.5);
  d.Set("GAM", {}, 0.0);
  d.Set("VEL", {}, 25000.0);
  d.Set("AZM", {}, 50.0);  // inclination, deg
  d.Set("VGAI", {}, 2.0);
  auto ic = ComputeInitialConditions(d, nullptr);
  ASSERT_TRUE(ic);
  // The inertial azimuth satisfies sin(beta_i) = cos(i) / cos(phi).
  const State& y = ic->state;
  const double omega = d.Get("WE") * kRad;
  const double east = y[state::kVelocity] * std::sin(y[state::kAzimuth] * kRad) +
                      omega * y[state::kRadius] * std::cos(28.5 * kRad);
  const double north = y[state::kVelocity] * std::cos(y[state::kAzimuth] * kRad);
  SSSP_EXPECT_CLOSE(east / std::hypot(east, north), std::cos(50.0 * kRad) / std::cos(28.5 * kRad),
                    1e-9, 0.0);
  EXPECT_GT(north, 0.0);  // VGAI = 2: the ascending (northbound) branch
  d.Set("VGAI", {}, 3.0);
  ic = ComputeInitialConditions(d, nullptr);
  EXPECT_LT(std::cos(ic->state[state::kAzimuth] * kRad), 0.0);  // descending
}

TEST(InitialConditions, RejectsAWeightlessVehicle) {
  model::ParameterSet d(model::Block::kData1);
  std::string error;
  EXPECT_FALSE(ComputeInitialConditions(d, &error));
  EXPECT_NE(error.find("WGH"), std::string::npos);
}

TEST(InitialConditions, CycleAngle) {
  EXPECT_EQ(CycleAngle_deg(-80.55), 279.45);
  EXPECT_EQ(CycleAngle_deg(720.0), 0.0);
  EXPECT_EQ(CycleAngle_deg(359.0), 359.0);
}

}  // namespace
}  // namespace sssp::trajectory

namespace sssp::trajectory {
namespace {

// Great-circle initial bearing from (lat1, lng1) to (lat2, lng2), deg in [0, 360).
double Bearing(double lat1, double lng1, double lat2, double lng2) {
  const double p1 = lat1 * kRad, p2 = lat2 * kRad, dl = (lng2 - lng1) * kRad;
  const double b =
      std::atan2(std::sin(dl) * std::cos(p2),
                 std::cos(p1) * std::sin(p2) - std::sin(p1) * std::cos(p2) * std::cos(dl));
  return std::fmod(b / kRad + 360.0, 360.0);
}

TEST(InitialConditions, AzimuthPredictorAimsAtTheTarget) {
  model::ParameterSet d = Data1();
  d.Set("LAT", {}, 10.0);
  d.Set("LNG", {}, 20.0);
  d.Set("AZM", {}, 0.0);
  d.Set("TLAT", {2}, 40.0);
  d.Set("TLNG", {2}, 60.0);
  d.Set("TWE", {}, 0.0);   // no Earth turn while flying
  d.Set("AZMF", {}, 2.0);  // block 2's target, the short way
  auto ic = ComputeInitialConditions(d, nullptr);
  ASSERT_TRUE(ic);
  SSSP_EXPECT_CLOSE(ic->state[state::kAzimuth], Bearing(10, 20, 40, 60), 1e-9, 0.0);
  EXPECT_EQ(ic->input_azimuth_deg, 0.0);  // Table 4-1 still reads the input AZM
  // The target moves east by WE * TWE in the time of flight.
  d.Set("TWE", {}, 1800.0);
  ic = ComputeInitialConditions(d, nullptr);
  SSSP_EXPECT_CLOSE(ic->state[state::kAzimuth], Bearing(10, 20, 40, 60 + d.Get("WE") * 1800.0),
                    1e-9, 0.0);
  // AZMF 5-8: the long way, as the original computes it (the short azimuth mirrored).
  d.Set("TWE", {}, 0.0);
  d.Set("AZMF", {}, 6.0);
  ic = ComputeInitialConditions(d, nullptr);
  SSSP_EXPECT_CLOSE(ic->state[state::kAzimuth], 360.0 - Bearing(10, 20, 40, 60), 1e-9, 0.0);
}

}  // namespace
}  // namespace sssp::trajectory
