// Geometry output parameters (EQTNL 2896-3047, TRAJA 1514-1608): downrange
// along the launch great circle, cross range and target miss angle against
// spherical trigonometry, the range angle of Table 4-1, radar coordinates of
// points overhead and on the horizon, the ZOUT vectors and the J1-J2-J3 frame,
// the landing-site block, the GIS block in force per section, the options
// that leave codes untouched, no allocation.
#include "engine/trajectory/geometry_outputs.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <numbers>

#include "engine/model/case_input.h"
#include "engine/trajectory/initial_conditions.h"
#include "tests/support/allocation_counter.h"
#include "tests/support/expect_close.h"

namespace sssp::trajectory {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRad = kPi / 180.0;
constexpr double kDeg = 180.0 / kPi;

// Angles here come from a few double operations on exact inputs: 1e-9 deg
// leaves room for acos near its flat ends (error ~ eps / sin(angle)).
constexpr double kAngleTol_deg = 1e-9;
// Distances of ~1e7 ft from differences of ~2e7 ft vectors: 1e-12 relative.
constexpr double kRel = 1e-12;

// Independent spherical trigonometry (haversine, initial bearing, direct problem).
double CentralAngle_deg(double lat1, double lng1, double lat2, double lng2) {
  const double dphi = (lat2 - lat1) * kRad, dlam = (lng2 - lng1) * kRad;
  const double h =
      std::sin(dphi / 2) * std::sin(dphi / 2) +
      std::cos(lat1 * kRad) * std::cos(lat2 * kRad) * std::sin(dlam / 2) * std::sin(dlam / 2);
  return 2.0 * std::asin(std::sqrt(h)) * kDeg;
}

double Bearing_deg(double lat1, double lng1, double lat2, double lng2) {
  const double p1 = lat1 * kRad, p2 = lat2 * kRad, dl = (lng2 - lng1) * kRad;
  double b = std::atan2(std::sin(dl) * std::cos(p2),
                        std::cos(p1) * std::sin(p2) - std::sin(p1) * std::cos(p2) * std::cos(dl)) *
             kDeg;
  if (b < 0.0) b += 360.0;
  return b;
}

// The 0-180 side-free azimuth the original's arccosine gives.
double Folded(double bearing_deg) {
  return bearing_deg <= 180.0 ? bearing_deg : 360.0 - bearing_deg;
}

struct LatLng {
  double lat, lng;
};
LatLng Travel(double lat1, double lng1, double azimuth_deg, double angle_deg) {
  const double p1 = lat1 * kRad, az = azimuth_deg * kRad, d = angle_deg * kRad;
  const double p2 =
      std::asin(std::sin(p1) * std::cos(d) + std::cos(p1) * std::sin(d) * std::cos(az));
  const double l2 = lng1 * kRad + std::atan2(std::sin(az) * std::sin(d) * std::cos(p1),
                                             std::cos(d) - std::sin(p1) * std::sin(p2));
  return {p2 * kDeg, l2 * kDeg};
}

// Local east, north, up unit vectors at (lat, lng), Earth-fixed components.
Eigen::Vector3d East(double lat, double lng) {
  (void)lat;
  return {-std::sin(lng * kRad), std::cos(lng * kRad), 0.0};
}
Eigen::Vector3d North(double lat, double lng) {
  return {-std::sin(lat * kRad) * std::cos(lng * kRad),
          -std::sin(lat * kRad) * std::sin(lng * kRad), std::cos(lat * kRad)};
}
Eigen::Vector3d Up(double lat, double lng) {
  return {std::cos(lat * kRad) * std::cos(lng * kRad), std::cos(lat * kRad) * std::sin(lng * kRad),
          std::sin(lat * kRad)};
}

constexpr double kLaunchLat = 28.5;
constexpr double kLaunchLng = 279.4;

GeometryDefinition Definition(double launch_azimuth_deg = 90.0) {
  GeometryDefinition d;
  d.launch_latitude_deg = kLaunchLat;
  d.launch_longitude_deg = kLaunchLng;
  d.launch_radius_ft =
      earth::SurfaceRadius_ft(d.earth, kLaunchLat * kRad) + 10.0;  // a pad 10 ft up
  d.launch_azimuth_deg = launch_azimuth_deg;
  d.input_azimuth_deg = launch_azimuth_deg;
  return d;
}

GeometrySetUp Build(const GeometryDefinition& d) {
  std::string error;
  std::optional<GeometrySetUp> s = BuildGeometrySetUp(d, &error);
  EXPECT_TRUE(s.has_value()) << error;
  return s ? *s : GeometrySetUp{};
}

State Vehicle(double lat, double lng, double radius_ft, double v = 20000.0, double gamma = 5.0,
              double beta = 70.0, double weight = 5.0e5) {
  State y = State::Zero();
  y[state::kRadius] = radius_ft;
  y[state::kVelocity] = v;
  y[state::kFlightPathAngle] = gamma;
  y[state::kAzimuth] = beta;
  y[state::kLatitude] = lat;
  y[state::kLongitude] = lng;
  y[state::kWeight] = weight;
  return y;
}

OutputVector Compute(const GeometrySetUp& s, const GeometrySectionSettings& k, const State& y,
                     double t_s = 0.0, double azimuth_rate = 0.0) {
  OutputVector z;
  ComputeGeometryOutputs(s, k, t_s, y, GeometryInputs{azimuth_rate}, &z);
  return z;
}

// --- Downrange (49) ---------------------------------------------------------

TEST(Downrange, PointOnTheLaunchGreatCircleReadsItsCentralAngle) {
  for (double azimuth : {60.0, 250.0}) {
    const GeometrySetUp s = Build(Definition(azimuth));
    for (double angle : {0.5, 10.0, 45.0, 90.0, 135.0, 179.0, 181.0, 200.0, 270.0, 359.0}) {
      const LatLng p = Travel(kLaunchLat, kLaunchLng, azimuth, angle);
      const OutputVector z = Compute(s, {}, Vehicle(p.lat, p.lng, 2.1e7));
      SCOPED_TRACE(::testing::Message() << "AZM " << azimuth << ", angle " << angle);
      SSSP_EXPECT_CLOSE(z[49], angle, kAngleTol_deg, 0.0);
    }
  }
}

TEST(Downrange, IsTheCentralAngleOffTheGreatCircleToo) {
  const GeometrySetUp s = Build(Definition(90.0));
  const double lat = 40.0, lng = 300.0;  // east of the launch meridian
  const OutputVector z = Compute(s, {}, Vehicle(lat, lng, 2.1e7));
  SSSP_EXPECT_CLOSE(z[49], CentralAngle_deg(kLaunchLat, kLaunchLng, lat, lng), kAngleTol_deg, 0.0);
  // West of the launch meridian with an eastward launch: counted the long way round.
  const OutputVector w = Compute(s, {}, Vehicle(lat, 250.0, 2.1e7));
  SSSP_EXPECT_CLOSE(w[49], 360.0 - CentralAngle_deg(kLaunchLat, kLaunchLng, lat, 250.0),
                    kAngleTol_deg, 0.0);
}

TEST(Downrange, SnapsToZeroWithinQargsThresholdOfTheLaunchPoint) {
  // |cos| >= 0.9999999 reads exactly 0 (QARG): any point within 0.0256 deg.
  const GeometrySetUp s = Build(Definition(90.0));
  const LatLng p = Travel(kLaunchLat, kLaunchLng, 90.0, 0.02);
  EXPECT_EQ(Compute(s, {}, Vehicle(p.lat, p.lng, 2.1e7))[49], 0.0);
  const LatLng q = Travel(kLaunchLat, kLaunchLng, 90.0, 0.03);
  SSSP_EXPECT_CLOSE(Compute(s, {}, Vehicle(q.lat, q.lng, 2.1e7))[49], 0.03, 1e-7, 0.0);
}

// --- Cross range (50), target miss angle (51), azimuth from the launch point (52) ---

GeometryDefinition WithTarget(double tlat, double tlng, double crgf = 4.0, double rdalt = 0.0,
                              double launch_azimuth_deg = 90.0) {
  GeometryDefinition d = Definition(launch_azimuth_deg);
  d.targets[0] = {crgf, tlat, tlng, rdalt};
  return d;
}

GeometrySectionSettings Section(double wout, int block = 1) {
  GeometrySectionSettings k;
  k.WOUT = wout;
  k.target_block = block;
  return k;
}

TEST(CrossRange, IsTheDifferenceOfTheAzimuthsAtTheLaunchPoint) {
  const double tlat = 35.0, tlng = 320.0;
  const GeometrySetUp s = Build(WithTarget(tlat, tlng));
  const double target_azimuth = Folded(Bearing_deg(kLaunchLat, kLaunchLng, tlat, tlng));
  SSSP_EXPECT_CLOSE(s.target(1).azimuth_from_launch_deg, target_azimuth, kAngleTol_deg, 0.0);
  for (LatLng v : {LatLng{31.0, 300.0}, LatLng{20.0, 290.0}, LatLng{50.0, 340.0}}) {
    const OutputVector z = Compute(s, Section(0.0), Vehicle(v.lat, v.lng, 2.1e7));
    const double vehicle_azimuth = Bearing_deg(kLaunchLat, kLaunchLng, v.lat, v.lng);
    SSSP_EXPECT_CLOSE(z[52], vehicle_azimuth, kAngleTol_deg, 0.0);
    SSSP_EXPECT_CLOSE(z[50], Folded(vehicle_azimuth) - target_azimuth, kAngleTol_deg, 0.0);
    // The dihedral angle and the distance off the launch-target plane:
    // sin(cross-track) = sin(downrange) sin(cross range).
    const Eigen::Vector3d n =
        EarthFixedUnitVector(kLaunchLat, kLaunchLng).cross(EarthFixedUnitVector(tlat, tlng));
    const double off_plane = std::asin(EarthFixedUnitVector(v.lat, v.lng).dot(n.normalized()));
    SSSP_EXPECT_CLOSE(std::abs(std::sin(off_plane)),
                      std::sin(z[49] * kRad) * std::abs(std::sin(z[50] * kRad)), 1e-12, 0.0);
  }
}

TEST(CrossRange, IsZeroOnTheLaunchTargetGreatCircle) {
  const double tlat = 35.0, tlng = 320.0;
  const GeometrySetUp s = Build(WithTarget(tlat, tlng));
  const double bearing = Bearing_deg(kLaunchLat, kLaunchLng, tlat, tlng);
  for (double angle : {5.0, 20.0, 60.0}) {
    const LatLng p = Travel(kLaunchLat, kLaunchLng, bearing, angle);
    SSSP_EXPECT_CLOSE(Compute(s, Section(0.0), Vehicle(p.lat, p.lng, 2.1e7))[50], 0.0, 1e-7, 0.0);
  }
}

TEST(TargetMissAngle, IsTheCentralAngleToTheTargetAtEveryDistance) {
  const double tlat = 35.0, tlng = 320.0;
  const GeometrySetUp s = Build(WithTarget(tlat, tlng));
  // 60 deg (arccosine), 3 and 1e-4 deg (|cos| > 0.95: arcsine of the cross product),
  // 178 deg (the arcsine on the far side).
  for (double angle : {60.0, 3.0, 1e-4, 178.0}) {
    const LatLng p = Travel(tlat, tlng, 200.0, angle);
    const OutputVector z = Compute(s, Section(0.0), Vehicle(p.lat, p.lng, 2.1e7));
    SCOPED_TRACE(angle);
    SSSP_EXPECT_CLOSE(z[51], CentralAngle_deg(p.lat, p.lng, tlat, tlng), 1e-10, 0.0);
    SSSP_EXPECT_CLOSE(z[51], angle, 1e-9, 0.0);
  }
}

// --- The range angle of Table 4-1 and the end conditions ---------------------

TEST(RangeAngle, Table41PicksTheShortOrTheLongWayByAzm) {
  const LatLng east{10.0, 20.0};   // east of the launch meridian
  const LatLng west{30.0, 150.0};  // west of it (longitude 150 vs 279.4)
  const double d_east = CentralAngle_deg(kLaunchLat, kLaunchLng, east.lat, east.lng);
  const double d_west = CentralAngle_deg(kLaunchLat, kLaunchLng, west.lat, west.lng);
  auto range = [](LatLng t, double azm) {
    return TargetRangeAngle_deg(kLaunchLat, kLaunchLng, t.lat, t.lng, azm);
  };
  SSSP_EXPECT_CLOSE(range(east, 90.0), d_east, kAngleTol_deg, 0.0);           // easterly, short
  SSSP_EXPECT_CLOSE(range(east, 270.0), 360.0 - d_east, kAngleTol_deg, 0.0);  // easterly, long
  SSSP_EXPECT_CLOSE(range(west, 270.0), d_west, kAngleTol_deg, 0.0);          // westerly, short
  SSSP_EXPECT_CLOSE(range(west, 90.0), 360.0 - d_west, kAngleTol_deg, 0.0);   // westerly, long
  SSSP_EXPECT_CLOSE(range(east, 0.0), d_east, kAngleTol_deg, 0.0);
  // AZM = 180 exactly: the original's (AZM - 180) factor is 0 and the short way is taken
  // on both sides (Table 4-1 would say long for a westerly target).
  SSSP_EXPECT_CLOSE(range(west, 180.0), d_west, kAngleTol_deg, 0.0);
  SSSP_EXPECT_CLOSE(range(east, 180.0), d_east, kAngleTol_deg, 0.0);
  // The launch point itself and its antipode: exactly 0 and 180.
  EXPECT_EQ(range({kLaunchLat, kLaunchLng}, 270.0), 0.0);
  EXPECT_EQ(range({-kLaunchLat, kLaunchLng - 180.0}, 270.0), 180.0);
}

TEST(RangeAngle, SetUpUsesTheInputAzimuthAndNamesTheEndCondition) {
  GeometryDefinition d = Definition(90.0);
  d.input_azimuth_deg = 270.0;  // AZM as input; AZMF turned the launch to 90
  d.targets[0] = {1.0, 10.0, 20.0, 0.0};
  d.targets[1] = {2.0, 10.0, 20.0, 0.0};
  d.targets[2] = {4.0, 10.0, 20.0, 0.0};
  d.targets[3] = {0.0, 10.0, 20.0, 0.0};
  const GeometrySetUp s = Build(d);
  const double d_east = CentralAngle_deg(kLaunchLat, kLaunchLng, 10.0, 20.0);
  SSSP_EXPECT_CLOSE(s.target(1).range_angle_deg, 360.0 - d_east, kAngleTol_deg, 0.0);
  EXPECT_EQ(s.target(1).end_condition, 1);
  EXPECT_EQ(s.target(2).end_condition, 2);
  EXPECT_EQ(s.target(3).end_condition, 0);
  EXPECT_TRUE(s.target(3).defined);
  EXPECT_FALSE(s.target(4).defined);
  // The target's azimuth from the launch point, 0-360 and folded.
  const double bearing = Bearing_deg(kLaunchLat, kLaunchLng, 10.0, 20.0);
  SSSP_EXPECT_CLOSE(s.target(1).azimuth_from_launch_360_deg, bearing, kAngleTol_deg, 0.0);
  SSSP_EXPECT_CLOSE(s.target(1).azimuth_from_launch_deg, Folded(bearing), kAngleTol_deg, 0.0);
}

// --- Radar coordinates (79-83) -------------------------------------------------

TEST(Radar, LaunchSiteSeesAPointOverheadAtNinetyDegrees) {
  const GeometryDefinition d = Definition(90.0);
  const GeometrySetUp s = Build(d);
  const OutputVector z =
      Compute(s, Section(1.0, 0), Vehicle(kLaunchLat, kLaunchLng, d.launch_radius_ft + 5.0e4));
  SSSP_EXPECT_CLOSE(z[79], 5.0e4, 0.0, 1e-9);
  EXPECT_EQ(z[80], 90.0);
  EXPECT_EQ(z[52], d.launch_azimuth_deg);  // no plane: the launch azimuth
}

TEST(Radar, LaunchSiteSeesAPointOnTheHorizonAtZeroElevation) {
  const GeometryDefinition d = Definition(90.0);
  const GeometrySetUp s = Build(d);
  const double r0 = d.launch_radius_ft;
  for (double angle : {2.0, 5.0, 15.0}) {
    const double r = r0 / std::cos(angle * kRad);  // the line of sight is horizontal at the site
    // Due north along the launch meridian.
    const OutputVector z = Compute(s, Section(1.0, 0), Vehicle(kLaunchLat + angle, kLaunchLng, r));
    SSSP_EXPECT_CLOSE(z[80], 0.0, 1e-9, 0.0);
    SSSP_EXPECT_CLOSE(z[79], r0 * std::tan(angle * kRad), 0.0, kRel);
    SSSP_EXPECT_CLOSE(z[52], 0.0, 1e-6, 0.0);  // a plain arccosine near 1 (no QARG snap)
    // An intermediate elevation: atan2(r cos(theta) - r0, r sin(theta)).
    const double r2 = r + 3.0e5;
    const OutputVector e = Compute(s, Section(1.0, 0), Vehicle(kLaunchLat + angle, kLaunchLng, r2));
    const double elevation =
        std::atan2(r2 * std::cos(angle * kRad) - r0, r2 * std::sin(angle * kRad));
    SSSP_EXPECT_CLOSE(e[80], elevation * kDeg, kAngleTol_deg, 0.0);
  }
  // Due east of a launch point on the equator.
  GeometryDefinition eq = Definition(90.0);
  eq.launch_latitude_deg = 0.0;
  eq.launch_longitude_deg = 10.0;
  const OutputVector z = Compute(Build(eq), Section(1.0, 0), Vehicle(0.0, 30.0, 2.1e7));
  SSSP_EXPECT_CLOSE(z[52], 90.0, kAngleTol_deg, 0.0);
}

TEST(Radar, TargetSiteOverheadAndOnTheHorizon) {
  const double tlat = 40.0, tlng = 260.0, rdalt = 1000.0;
  const GeometrySetUp s = Build(WithTarget(tlat, tlng, 4.0, rdalt));
  const double site = s.target(1).site_radius_ft;
  SSSP_EXPECT_CLOSE(site, earth::SurfaceRadius_ft(s.definition.earth, tlat * kRad) + rdalt, 0.0,
                    kRel);
  const OutputVector z = Compute(s, Section(2.0), Vehicle(tlat, tlng, site + 2.0e4));
  SSSP_EXPECT_CLOSE(z[82], 2.0e4, 0.0, 1e-9);
  EXPECT_EQ(z[83], 90.0);
  EXPECT_EQ(z[81], 0.0);
  for (double bearing : {90.0, 200.0, 315.0}) {
    const double angle = 3.0;
    const LatLng p = Travel(tlat, tlng, bearing, angle);
    const double r = site / std::cos(angle * kRad);
    const OutputVector h = Compute(s, Section(2.0), Vehicle(p.lat, p.lng, r));
    SCOPED_TRACE(bearing);
    SSSP_EXPECT_CLOSE(h[81], bearing, 1e-8, 0.0);
    SSSP_EXPECT_CLOSE(h[83], 0.0, 1e-9, 0.0);
    SSSP_EXPECT_CLOSE(h[82], site * std::tan(angle * kRad), 0.0, kRel);
  }
}

// --- The landing site (93-95) ----------------------------------------------------

TEST(LandingSite, SurfaceRangeIsTheMissAngleTimesTheTargetSurfaceRadius) {
  const double tlat = 40.0, tlng = 260.0;
  for (double rdalt : {0.0, 5000.0}) {
    const GeometrySetUp s = Build(WithTarget(tlat, tlng, 4.0, rdalt));
    const LatLng p{35.0, 250.0};
    const OutputVector z = Compute(s, Section(3.0), Vehicle(p.lat, p.lng, 2.1e7));
    const double surface = earth::SurfaceRadius_ft(s.definition.earth, tlat * kRad);
    const double expected =
        CentralAngle_deg(p.lat, p.lng, tlat, tlng) * kRad * surface / s.definition.CNV3_ft_per_nmi;
    SSSP_EXPECT_CLOSE(z[95], expected, 0.0, 1e-11);
    // Azimuth of the target from the vehicle and its difference from the heading.
    const double toward = Bearing_deg(p.lat, p.lng, tlat, tlng);
    SSSP_EXPECT_CLOSE(z[93], toward, kAngleTol_deg, 0.0);
    SSSP_EXPECT_CLOSE(z[94], toward - 70.0, kAngleTol_deg, 0.0);
  }
}

TEST(LandingSite, HeadingStraightAtTheTargetGivesZeroDifference) {
  GeometryDefinition d = WithTarget(0.0, 40.0);
  const GeometrySetUp s = Build(d);
  const OutputVector z = Compute(s, Section(3.0), Vehicle(0.0, 20.0, 2.1e7, 2.0e4, 0.0, 90.0));
  SSSP_EXPECT_CLOSE(z[93], 90.0, kAngleTol_deg, 0.0);
  SSSP_EXPECT_CLOSE(z[94], 0.0, kAngleTol_deg, 0.0);
}

TEST(LandingSite, AzimuthDifferenceShiftsAgainstTheTurnRate) {
  // Target to the north-west of a vehicle heading 10 deg: 93 ~ 340, 94 ~ 330.
  const GeometrySetUp s = Build(WithTarget(10.0, 15.0));
  const State y = Vehicle(0.0, 20.0, 2.1e7, 2.0e4, 0.0, 10.0);
  const double raw = Compute(s, Section(3.0), y)[93] - 10.0;
  ASSERT_GT(raw, 60.0);
  SSSP_EXPECT_CLOSE(Compute(s, Section(3.0), y, 0.0, 0.0)[94], raw, kAngleTol_deg, 0.0);
  SSSP_EXPECT_CLOSE(Compute(s, Section(3.0), y, 0.0, -0.1)[94], raw - 360.0, kAngleTol_deg, 0.0);
  SSSP_EXPECT_CLOSE(Compute(s, Section(3.0), y, 0.0, 0.1)[94], raw, kAngleTol_deg, 0.0);
  // Heading 350 with the target at ~20 deg: -330, shifted up when turning right.
  const State y2 = Vehicle(0.0, 20.0, 2.1e7, 2.0e4, 0.0, 350.0);
  const GeometrySetUp s2 = Build(WithTarget(10.0, 24.0));
  const double raw2 = Compute(s2, Section(3.0), y2)[93] - 350.0;
  ASSERT_LT(raw2, -60.0);
  SSSP_EXPECT_CLOSE(Compute(s2, Section(3.0), y2, 0.0, 0.1)[94], raw2 + 360.0, kAngleTol_deg, 0.0);
}

TEST(LandingSite, PrifCycleRuleReadsTheFlightPathAngle) {
  // With PRIF(K) = 1 the original keeps 93 within 360 deg of Z(3) (gamma), not the azimuth.
  const GeometrySetUp s = Build(WithTarget(10.0, 15.0));
  GeometrySectionSettings k = Section(3.0);
  k.keep_angle_cycles = true;
  const State steep = Vehicle(0.0, 20.0, 2.1e7, 2.0e4, -80.0, 10.0);
  const double plain = Compute(s, Section(3.0), steep)[93];
  ASSERT_GT(plain, 280.0);  // >= gamma + 360
  SSSP_EXPECT_CLOSE(Compute(s, k, steep)[93], plain - 360.0, kAngleTol_deg, 0.0);
  const State level = Vehicle(0.0, 20.0, 2.1e7, 2.0e4, 0.0, 10.0);
  EXPECT_EQ(Compute(s, k, level)[93], Compute(s, Section(3.0), level)[93]);
}

// --- ZOUT vectors and the J frame (53-64) -----------------------------------------

// The outputs 15, 16, 41, 42, 44-46, 65 the vector components read, filled independently.
void FillDerived(const GeometryDefinition& d, const State& y, OutputVector* z) {
  (*z)[15] = 31.9;
  (*z)[16] = -0.047;
  (*z)[44] = 1.0e4;
  (*z)[45] = 2.0e6;
  (*z)[46] = -3.0e5;
  InertialVelocity(d.earth, y, &(*z)[41], &(*z)[42]);
  const double lat = y[state::kLatitude] * kRad;
  const double east = y[state::kVelocity] * std::cos(y[state::kFlightPathAngle] * kRad) *
                          std::sin(y[state::kAzimuth] * kRad) +
                      earth::RotationRate_rad_per_s(d.earth) * y[state::kRadius] * std::cos(lat);
  const double north = y[state::kVelocity] * std::cos(y[state::kFlightPathAngle] * kRad) *
                       std::cos(y[state::kAzimuth] * kRad);
  double heading = std::atan2(east, north) * kDeg;
  if (heading < 0.0) heading += 360.0;
  (*z)[65] = heading;
}

Eigen::Vector3d Triple(const OutputVector& z, int first) {
  return {z[first], z[first + 1], z[first + 2]};
}

// The velocity-frame unit vectors in Earth-fixed components.
struct VelocityFrame {
  Eigen::Vector3d along_v, along_beta, along_gamma;
};
VelocityFrame FrameOf(const State& y) {
  const double lat = y[state::kLatitude], lng = y[state::kLongitude];
  const double g = y[state::kFlightPathAngle] * kRad, b = y[state::kAzimuth] * kRad;
  const Eigen::Vector3d e = East(lat, lng), n = North(lat, lng), u = Up(lat, lng);
  return {std::cos(g) * std::sin(b) * e + std::cos(g) * std::cos(b) * n + std::sin(g) * u,
          std::cos(b) * e - std::sin(b) * n,
          -std::sin(g) * std::sin(b) * e - std::sin(g) * std::cos(b) * n + std::cos(g) * u};
}

TEST(VectorComponents, ZoutOneGivesEarthFixedPositionAndRelativeVelocity) {
  GeometryDefinition d = Definition(90.0);
  d.ZOUT = 1.0;
  const GeometrySetUp s = Build(d);
  const State y = Vehicle(20.0, 50.0, 2.12e7, 2.0e4, 5.0, 70.0, 5.0e5);
  OutputVector z;
  FillDerived(d, y, &z);
  const double t = 400.0;
  ComputeGeometryOutputs(s, {}, t, y, {}, &z);
  const Eigen::Vector3d r = Triple(z, 53), v = Triple(z, 56), a = Triple(z, 59);
  SSSP_EXPECT_CLOSE(r.norm(), y[state::kRadius], 0.0, kRel);
  SSSP_EXPECT_CLOSE(v.norm(), y[state::kVelocity], 0.0, kRel);
  const Eigen::Vector3d r_expected = y[state::kRadius] * Up(20.0, 50.0);
  const VelocityFrame f = FrameOf(y);
  const Eigen::Vector3d v_expected = y[state::kVelocity] * f.along_v;
  for (int i = 0; i < 3; ++i) {
    SSSP_EXPECT_CLOSE(r[i], r_expected[i], 1e-6, 0.0);
    SSSP_EXPECT_CLOSE(v[i], v_expected[i], 1e-9, 0.0);
  }
  // The acceleration: g0/W times the applied force plus gravity, in the J frame.
  const double k = d.G0_ft_per_s2 / y[state::kWeight];
  const Eigen::Vector3d accel =
      k * (z[44] * f.along_beta + z[45] * f.along_v + z[46] * f.along_gamma) +
      z[16] * North(20.0, 50.0) - z[15] * Up(20.0, 50.0);
  const Eigen::Vector3d a_expected = EarthFixedToJFrame(s, t) * accel;
  for (int i = 0; i < 3; ++i) SSSP_EXPECT_CLOSE(a[i], a_expected[i], 1e-12, 0.0);
  SSSP_EXPECT_CLOSE(a.norm(), accel.norm(), 0.0, kRel);
}

TEST(VectorComponents, ZoutThreeGivesInertialVectorsInTheJFrame) {
  GeometryDefinition d = Definition(90.0);
  d.ZOUT = 3.0;
  const GeometrySetUp s = Build(d);
  const State y = Vehicle(20.0, 50.0, 2.12e7, 2.0e4, 5.0, 70.0, 5.0e5);
  OutputVector z;
  FillDerived(d, y, &z);
  const double t = 400.0;
  ComputeGeometryOutputs(s, {}, t, y, {}, &z);
  const Eigen::Matrix3d to_j = EarthFixedToJFrame(s, t);
  const Eigen::Vector3d r_ef = y[state::kRadius] * Up(20.0, 50.0);
  const VelocityFrame f = FrameOf(y);
  // Inertial velocity = relative velocity + omega x r.
  const Eigen::Vector3d omega(0.0, 0.0, earth::RotationRate_rad_per_s(d.earth));
  const Eigen::Vector3d vi_ef = y[state::kVelocity] * f.along_v + omega.cross(r_ef);
  SSSP_EXPECT_CLOSE(Triple(z, 53).norm(), y[state::kRadius], 0.0, kRel);
  SSSP_EXPECT_CLOSE(Triple(z, 56).norm(), z[41], 0.0, kRel);
  SSSP_EXPECT_CLOSE(z[41], vi_ef.norm(), 0.0, kRel);
  const Eigen::Vector3d r_j = to_j * r_ef, vi_j = to_j * vi_ef;
  for (int i = 0; i < 3; ++i) {
    SSSP_EXPECT_CLOSE(z[53 + i], r_j[i], 1e-6, 0.0);
    SSSP_EXPECT_CLOSE(z[56 + i], vi_j[i], 1e-8, 0.0);
  }
  const double k = d.G0_ft_per_s2 / y[state::kWeight];
  SSSP_EXPECT_CLOSE(Triple(z, 59).norm(), k * Eigen::Vector3d(z[44], z[45], z[46]).norm(), 0.0,
                    kRel);
  SSSP_EXPECT_CLOSE(Triple(z, 62).norm(), std::hypot(z[15], z[16]), 0.0, kRel);
  const Eigen::Vector3d g_j = to_j * (z[16] * North(20.0, 50.0) - z[15] * Up(20.0, 50.0));
  for (int i = 0; i < 3; ++i) SSSP_EXPECT_CLOSE(z[62 + i], g_j[i], 1e-13, 0.0);
}

void ExpectOrthonormal(const Eigen::Matrix3d& m) {
  const Eigen::Matrix3d product = m * m.transpose();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) SSSP_EXPECT_CLOSE(product(i, j), i == j ? 1.0 : 0.0, 1e-14, 0.0);
  }
  SSSP_EXPECT_CLOSE(m.determinant(), 1.0, 1e-14, 0.0);
}

TEST(JFrame, GivenAzmiAndGtipPlaceTheAxes) {
  GeometryDefinition d = Definition(90.0);
  d.ZOUT = 1.0;
  d.AZMI_deg = 30.0;
  d.GTIP_deg = 5.0;
  const GeometrySetUp s = Build(d);
  const Eigen::Matrix3d m = EarthFixedToJFrame(s, 0.0);
  ExpectOrthonormal(m);
  const Eigen::Vector3d j1 = m.row(0), j3 = m.row(2);
  const Eigen::Vector3d l = Up(kLaunchLat, kLaunchLng), e = East(kLaunchLat, kLaunchLng);
  const Eigen::Vector3d n = North(kLaunchLat, kLaunchLng);
  // J3: GTIP from the initial radius, toward the north in the launch meridian plane.
  SSSP_EXPECT_CLOSE(j3.dot(l), std::cos(5.0 * kRad), 1e-15, 0.0);
  SSSP_EXPECT_CLOSE(j3.dot(n), std::sin(5.0 * kRad), 1e-15, 0.0);
  SSSP_EXPECT_CLOSE(j3.dot(e), 0.0, 1e-15, 0.0);
  // J1: horizontal in the tipped frame, AZMI clockwise from its north.
  const Eigen::Vector3d tipped_north = j3.cross(e);
  const Eigen::Vector3d j1_expected =
      std::cos(30.0 * kRad) * tipped_north + std::sin(30.0 * kRad) * e;
  for (int i = 0; i < 3; ++i) SSSP_EXPECT_CLOSE(j1[i], j1_expected[i], 1e-15, 0.0);
  EXPECT_EQ(s.j_frame.AZMI_deg, 30.0);
  EXPECT_EQ(s.j_frame.GTIP_deg, 5.0);
}

TEST(JFrame, ComputedGtipIsTheEllipsoidNormalAndAzmiTheLaunchAzimuth) {
  GeometryDefinition d = Definition(72.0);
  d.ZOUT = 3.0;  // AZMI, GTIP keep their compiled 1000: both computed
  const GeometrySetUp s = Build(d);
  const Eigen::Matrix3d m = EarthFixedToJFrame(s, 0.0);
  ExpectOrthonormal(m);
  // The ellipsoid normal at the surface point under the launch point: (x/A^2, y/A^2, z/B^2).
  const double a = d.earth.A_ft, b = d.earth.B_ft;
  const Eigen::Vector3d p = Up(kLaunchLat, kLaunchLng);
  const Eigen::Vector3d normal =
      Eigen::Vector3d(p.x() / (a * a), p.y() / (a * a), p.z() / (b * b)).normalized();
  const Eigen::Vector3d j3 = m.row(2), j1 = m.row(0);
  for (int i = 0; i < 3; ++i) SSSP_EXPECT_CLOSE(j3[i], normal[i], 1e-14, 0.0);
  const double geodetic = std::atan(std::tan(kLaunchLat * kRad) * (a / b) * (a / b)) * kDeg;
  SSSP_EXPECT_CLOSE(s.j_frame.GTIP_deg, geodetic - kLaunchLat, 1e-12, 0.0);
  // First order in the eccentricity: (e^2 / 2) sin(2 LAT), e^2 = 1 - B^2/A^2 (0.16 deg here).
  const double e2 = 1.0 - (b / a) * (b / a);
  SSSP_EXPECT_CLOSE(s.j_frame.GTIP_deg, 0.5 * e2 * std::sin(2.0 * kLaunchLat * kRad) * kDeg, 2e-3,
                    0.0);
  const Eigen::Vector3d e = East(kLaunchLat, kLaunchLng);
  const Eigen::Vector3d j1_expected =
      std::cos(72.0 * kRad) * j3.cross(e) + std::sin(72.0 * kRad) * e;
  for (int i = 0; i < 3; ++i) SSSP_EXPECT_CLOSE(j1[i], j1_expected[i], 1e-14, 0.0);
  EXPECT_EQ(s.j_frame.AZMI_deg, 72.0);
}

TEST(JFrame, IsFixedInInertialSpace) {
  GeometryDefinition d = Definition(90.0);
  d.ZOUT = 3.0;
  const GeometrySetUp s = Build(d);
  const double t = 1234.5;
  // A direction fixed in inertial space turns by -omega t in Earth-fixed axes.
  const Eigen::Vector3d x0(0.3, -0.5, 0.81);
  const Eigen::Vector3d xt =
      Eigen::AngleAxisd(-earth::RotationRate_rad_per_s(d.earth) * t, Eigen::Vector3d::UnitZ()) * x0;
  const Eigen::Vector3d at_0 = EarthFixedToJFrame(s, 0.0) * x0;
  const Eigen::Vector3d at_t = EarthFixedToJFrame(s, t) * xt;
  for (int i = 0; i < 3; ++i) SSSP_EXPECT_CLOSE(at_t[i], at_0[i], 1e-14, 0.0);
  ExpectOrthonormal(EarthFixedToJFrame(s, t));
}

TEST(JFrame, PolarLaunchWithComputedGtipTakesThePolarAxis) {
  for (double lat : {89.999, -89.999}) {
    GeometryDefinition d = Definition(90.0);
    d.ZOUT = 1.0;
    d.launch_latitude_deg = lat;
    const GeometrySetUp s = Build(d);
    const Eigen::Matrix3d m = EarthFixedToJFrame(s, 0.0);
    ExpectOrthonormal(m);
    SSSP_EXPECT_CLOSE(m(2, 2), lat > 0 ? 1.0 : -1.0, 1e-15, 0.0);
  }
}

// --- Options: codes whose option is off keep their value --------------------------------

TEST(Options, OnlyWhatIsTurnedOnIsWritten) {
  const double sentinel = -12345.0;
  auto fresh = [&] {
    OutputVector z;
    for (double& slot : z.slots) slot = sentinel;
    z[44] = z[45] = z[46] = 0.0;
    z[41] = 2.0e4;
    return z;
  };
  const State y = Vehicle(31.0, 300.0, 2.1e7);
  // Nothing on: only 49.
  {
    const GeometrySetUp s = Build(WithTarget(35.0, 320.0, 0.0));
    OutputVector z = fresh();
    ComputeGeometryOutputs(s, Section(0.0), 0.0, y, {}, &z);
    for (int code = -1; code <= kLastOutputCode; ++code) {
      if (code == 49 || code == 41 || (code >= 44 && code <= 46)) continue;  // 41, 44-46 inputs
      EXPECT_EQ(z[code], sentinel) << code;
    }
  }
  // A target (CRGF >= 1), WOUT = 0: 50-52 too.
  {
    const GeometrySetUp s = Build(WithTarget(35.0, 320.0, 4.0));
    OutputVector z = fresh();
    ComputeGeometryOutputs(s, Section(0.0), 0.0, y, {}, &z);
    for (int code : {49, 50, 51, 52}) EXPECT_NE(z[code], sentinel) << code;
    for (int code : {53, 62, 79, 80, 81, 82, 83, 93, 94, 95}) EXPECT_EQ(z[code], sentinel) << code;
    // The same target but no block in force for the section: as CRGF = 0.
    OutputVector none = fresh();
    ComputeGeometryOutputs(s, Section(0.0, 0), 0.0, y, {}, &none);
    for (int code : {50, 51, 52}) EXPECT_EQ(none[code], sentinel) << code;
  }
  // WOUT = 3 without a target: 52, 79, 80 only.
  {
    const GeometrySetUp s = Build(WithTarget(35.0, 320.0, 0.0));
    OutputVector z = fresh();
    ComputeGeometryOutputs(s, Section(3.0), 0.0, y, {}, &z);
    for (int code : {49, 52, 79, 80}) EXPECT_NE(z[code], sentinel) << code;
    for (int code : {50, 51, 81, 82, 83, 93, 94, 95}) EXPECT_EQ(z[code], sentinel) << code;
  }
  // WOUT = 2 with a target: no landing site.
  {
    const GeometrySetUp s = Build(WithTarget(35.0, 320.0, 4.0));
    OutputVector z = fresh();
    ComputeGeometryOutputs(s, Section(2.0), 0.0, y, {}, &z);
    for (int code : {81, 82, 83}) EXPECT_NE(z[code], sentinel) << code;
    for (int code : {93, 94, 95}) EXPECT_EQ(z[code], sentinel) << code;
  }
  // ZOUT = 1: 53-61, not the gravity components.
  {
    GeometryDefinition d = Definition(90.0);
    d.ZOUT = 2.0;
    OutputVector z = fresh();
    ComputeGeometryOutputs(Build(d), Section(0.0, 0), 0.0, y, {}, &z);
    for (int code = 53; code <= 61; ++code) EXPECT_NE(z[code], sentinel) << code;
    for (int code = 62; code <= 64; ++code) EXPECT_EQ(z[code], sentinel) << code;
  }
}

// --- Which GIS block is in force (GTSM 1800-1916, manual Figure 4-4) ---------------------

TEST(TargetBlocks, WithoutGisBlocksTheHighestTargetedBlockOfEachPhase) {
  std::array<GisBlockLayout, kTargetBlockCount> b{};
  b[0].CRGF = 1.0;
  b[1].CRGF = 4.0;
  b[2].CRGF = 4.0;
  const auto m = TargetBlocksBySection(b, 10);
  for (int k = 1; k <= 7; ++k) EXPECT_EQ(m[static_cast<std::size_t>(k - 1)], 2) << k;
  for (int k = 8; k <= 10; ++k) EXPECT_EQ(m[static_cast<std::size_t>(k - 1)], 3) << k;
  const auto none = TargetBlocksBySection(std::array<GisBlockLayout, kTargetBlockCount>{}, 10);
  for (int block : none) EXPECT_EQ(block, 0);
}

TEST(TargetBlocks, GisBlocksOwnTheirSectionsAndThoseBefore) {
  std::array<GisBlockLayout, kTargetBlockCount> b{};
  b[0].GIS = 1.0;  // one control variable in section 2, end condition in section 3
  b[0].CRGF = 1.0;
  b[0].CVN = {2.0, 0.0, 0.0};
  b[0].ECN = {3.0, 0.0, 0.0};
  b[1].GIS = 4.0;  // two control variables in 5 and 106 (primary 6), end conditions in 7
  b[1].CVN = {5.0, 106.0, 0.0};
  b[1].ECN = {7.0, 7.0, 0.0};
  const auto m = TargetBlocksBySection(b, 7);
  const int expected[] = {1, 1, 1, 2, 2, 2, 2};
  for (int k = 1; k <= 7; ++k) EXPECT_EQ(m[static_cast<std::size_t>(k - 1)], expected[k - 1]) << k;

  // One GIS block ending in section 3: the rest keep it.
  std::array<GisBlockLayout, kTargetBlockCount> one{};
  one[0] = b[0];
  one[0].CVN = {3.0, 0.0, 0.0};
  const auto m1 = TargetBlocksBySection(one, 7);
  for (int block : std::span(m1).first(7)) EXPECT_EQ(block, 1);

  // A block that only targets (GIS 0) after a GIS block takes the sections that follow.
  std::array<GisBlockLayout, kTargetBlockCount> late = one;
  late[1].CRGF = 4.0;
  const auto m2 = TargetBlocksBySection(late, 7);
  const int expected2[] = {1, 1, 1, 2, 2, 2, 2};
  for (int k = 1; k <= 7; ++k) EXPECT_EQ(m2[static_cast<std::size_t>(k - 1)], expected2[k - 1]);
}

TEST(TargetBlocks, SectionSettingsFromData1) {
  model::ParameterSet data1(model::Block::kData1);
  data1.Set("GIS", {1}, 1.0);  // control variable in section 2, end condition in 3
  data1.Set("CVN1", {1}, 2.0);
  data1.Set("ECN1", {1}, 3.0);
  data1.Set("CRGF", {1}, 1.0);
  data1.Set("GIS", {2}, 1.0);  // control variable in section 5, end condition in 6
  data1.Set("CVN1", {2}, 5.0);
  data1.Set("ECN1", {2}, 6.0);
  data1.Set("WOUT", {5}, 3.0);
  data1.Set("PRIF", {5}, 1.0);
  const GeometrySectionSettings k1 = GeometrySectionSettingsFrom(data1, 1);
  EXPECT_EQ(k1.target_block, 1);
  EXPECT_EQ(k1.WOUT, 0.0);
  EXPECT_FALSE(k1.keep_angle_cycles);
  // Section 4 lies between the blocks: the next block flies it (GTSM flies the
  // sections before a block's first control section with that block).
  EXPECT_EQ(GeometrySectionSettingsFrom(data1, 3).target_block, 1);
  EXPECT_EQ(GeometrySectionSettingsFrom(data1, 4).target_block, 2);
  const GeometrySectionSettings k5 = GeometrySectionSettingsFrom(data1, 5);
  EXPECT_EQ(k5.WOUT, 3.0);
  EXPECT_TRUE(k5.keep_angle_cycles);
  EXPECT_EQ(k5.target_block, 2);
  EXPECT_EQ(GeometrySectionSettingsFrom(data1, 7).target_block, 2);  // after the last block
}

TEST(TargetBlocks, ATargetOnlyBlockBeforeTheFirstGisBlockIsNeverInForce) {
  // CRGF(1) without GIS(1), then a GIS block 2 from section 4: GTSM flies sections 1-3
  // with block 2 as well, so block 1's target applies nowhere (its range angle still
  // goes into EC1(1)).
  std::array<GisBlockLayout, kTargetBlockCount> b{};
  b[0].CRGF = 1.0;
  b[1].GIS = 1.0;
  b[1].CVN = {4.0, 0.0, 0.0};
  b[1].ECN = {6.0, 0.0, 0.0};
  const auto m = TargetBlocksBySection(b, 7);
  for (int k = 1; k <= 7; ++k) EXPECT_EQ(m[static_cast<std::size_t>(k - 1)], 2) << k;
}

// --- Building ----------------------------------------------------------------------------

TEST(SetUp, DefinitionFromData1AndTheInitialState) {
  model::ParameterSet data1(model::Block::kData1);
  data1.Set("CRGF", {3}, 2.0);
  data1.Set("TLAT", {3}, 12.0);
  data1.Set("TLNG", {3}, -30.0);
  data1.Set("RDALT", {3}, 250.0);
  data1.Set("ZOUT", {}, 3.0);
  const State y0 = Vehicle(28.0, 280.0, 2.09e7, 1.0, 90.0, 95.0);
  const GeometryDefinition d = GeometryDefinitionFrom(data1, y0);
  EXPECT_EQ(d.launch_latitude_deg, 28.0);
  EXPECT_EQ(d.launch_longitude_deg, 280.0);
  EXPECT_EQ(d.launch_radius_ft, 2.09e7);
  EXPECT_EQ(d.launch_azimuth_deg, 95.0);
  EXPECT_EQ(d.targets[2].CRGF, 2.0);
  EXPECT_EQ(d.targets[2].RDALT_ft, 250.0);
  EXPECT_EQ(d.ZOUT, 3.0);
  EXPECT_EQ(d.AZMI_deg, 1000.0);
  EXPECT_EQ(d.GTIP_deg, 1000.0);
  EXPECT_EQ(d.CNV3_ft_per_nmi, 6076.1033);
  std::string error;
  const std::optional<GeometrySetUp> s = BuildGeometrySetUp(data1, y0, &error);
  ASSERT_TRUE(s.has_value()) << error;
  EXPECT_TRUE(s->target(3).defined);
  EXPECT_EQ(s->target(3).end_condition, 2);
}

TEST(SetUp, TheCompiledCaseBuildsFromItsInitialConditions) {
  model::ParameterSet data1(model::Block::kData1);
  data1.Set("WGH", {}, 4.0e6);  // the compiled weight is 0 (the synthesis supplies it)
  std::string error;
  const std::optional<InitialConditions> ic = ComputeInitialConditions(data1, &error);
  ASSERT_TRUE(ic.has_value()) << error;
  const std::optional<GeometrySetUp> s = BuildGeometrySetUp(data1, ic->state, &error);
  ASSERT_TRUE(s.has_value()) << error;
  // At the launch point itself: downrange 0, and nothing else is on.
  OutputVector z;
  ComputeGeometryOutputs(*s, GeometrySectionSettingsFrom(data1, 1), ic->t0_s, ic->state, {}, &z);
  EXPECT_EQ(z[49], 0.0);
  for (int block : TargetBlocksBySection(data1)) EXPECT_EQ(block, 0);
}

TEST(SetUp, RejectsWhatCannotDefineAGeometry) {
  std::string error;
  GeometryDefinition d = Definition();
  d.launch_radius_ft = 0.0;
  EXPECT_FALSE(BuildGeometrySetUp(d, &error).has_value());
  EXPECT_NE(error.find("radius"), std::string::npos);
  d = Definition();
  d.targets[1].TLAT_deg = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(d.IsValid(&error));
  d = Definition();
  d.CNV3_ft_per_nmi = 0.0;
  EXPECT_FALSE(d.IsValid(&error));
  EXPECT_TRUE(Definition().IsValid(&error));
}

// --- No allocation in the hot path --------------------------------------------------------

TEST(Geometry, ComputingTheOutputsDoesNotAllocate) {
  GeometryDefinition d = WithTarget(35.0, 320.0, 1.0, 500.0);
  d.ZOUT = 3.0;
  const GeometrySetUp s = Build(d);
  GeometrySectionSettings k = Section(3.0);
  k.keep_angle_cycles = true;
  const State y = Vehicle(31.0, 300.0, 2.1e7);
  OutputVector z;
  FillDerived(d, y, &z);
  const long before = ::sssp::testing::AllocationCount();
  for (int i = 0; i < 100; ++i) ComputeGeometryOutputs(s, k, 10.0 * i, y, {0.01}, &z);
  EXPECT_EQ(::sssp::testing::AllocationCount(), before);
  for (int code : {49, 50, 51, 52, 53, 56, 59, 62, 79, 80, 81, 82, 83, 93, 94, 95}) {
    EXPECT_TRUE(std::isfinite(z[code])) << code;
  }
}

}  // namespace
}  // namespace sssp::trajectory
