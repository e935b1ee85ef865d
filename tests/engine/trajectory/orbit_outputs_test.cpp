// The orbit outputs against closed forms and independent vector computations:
// the elements of circular and elliptic orbits, an inclined orbit against
// h = r x v and the eccentricity vector, elements -> state -> elements round
// trips, the impact point of ballistic arcs against Kepler's equation and a
// rotation in the orbit plane (sphere, ellipsoid, polar, retrograde), the
// original's validity conditions and quirks, the HANM targeting errors on the
// target orbit, the $DATA1 settings, no allocation.
#include "engine/trajectory/orbit_outputs.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include "engine/earth/earth_model.h"
#include "tests/support/allocation_counter.h"
#include "tests/support/expect_close.h"

namespace sssp::trajectory {
namespace {

using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
constexpr double kRad = kPi / 180.0;
constexpr double kDeg = 180.0 / kPi;
constexpr double kFtPerNmi = 6076.1033;

// Angles computed by two routes agree to about 1e-12 rad where the original's
// formulas are well conditioned; the arccosines of cosines near 1 cost a few
// digits (sqrt of the rounding), so the comparisons allow 1e-7 deg.
constexpr double kAngleTol_deg = 1e-7;

MotionConstants Constants(bool rotating = true) {
  MotionConstants c;
  if (!rotating) c.earth.WE_deg_per_s = 0.0;
  return c;
}

double Mu(const MotionConstants& c) { return c.earth.CK_ft3_per_s2; }

// Difference of two angles folded into [-180, 180).
double AngleDiff_deg(double a, double b) { return std::remainder(a - b, 360.0); }

#define EXPECT_ANGLE_CLOSE(actual, expected, tol) \
  SSSP_EXPECT_CLOSE(AngleDiff_deg((actual), (expected)), 0.0, (tol), 0.0)

State MakeState(double r_ft, double v_ft_per_s, double gamma_deg, double beta_deg, double phi_deg,
                double lambda_deg) {
  State y = State::Zero();
  y[state::kRadius] = r_ft;
  y[state::kVelocity] = v_ft_per_s;
  y[state::kFlightPathAngle] = gamma_deg;
  y[state::kAzimuth] = beta_deg;
  y[state::kLatitude] = phi_deg;
  y[state::kLongitude] = lambda_deg;
  y[state::kWeight] = 1.0e5;
  return y;
}

// Local east, north, up unit vectors on Earth-fixed axes (x to longitude 0, z north).
void LocalAxes(double phi_deg, double lambda_deg, Vector3d* east, Vector3d* north, Vector3d* up) {
  const double p = phi_deg * kRad, l = lambda_deg * kRad;
  *east = Vector3d(-std::sin(l), std::cos(l), 0.0);
  *north = Vector3d(-std::sin(p) * std::cos(l), -std::sin(p) * std::sin(l), std::cos(p));
  *up = Vector3d(std::cos(p) * std::cos(l), std::cos(p) * std::sin(l), std::sin(p));
}

// Inertial position and velocity on the Earth-fixed axes of this instant.
void InertialVectors(const MotionConstants& c, const State& y, Vector3d* r, Vector3d* v) {
  Vector3d east, north, up;
  LocalAxes(y[state::kLatitude], y[state::kLongitude], &east, &north, &up);
  const double g = y[state::kFlightPathAngle] * kRad, b = y[state::kAzimuth] * kRad;
  const double rr = y[state::kRadius], vv = y[state::kVelocity];
  const double omega = c.earth.WE_deg_per_s * kRad;
  *r = rr * up;
  *v = (vv * std::cos(g) * std::sin(b) + omega * rr * std::cos(y[state::kLatitude] * kRad)) * east +
       vv * std::cos(g) * std::cos(b) * north + vv * std::sin(g) * up;
}

// The codes the flight fills before the orbit outputs (1-6, 8, 14, 41, 42, 65),
// computed here from the inertial velocity vector.
OutputVector PointOutputs(const MotionConstants& c, const State& y) {
  OutputVector z;
  z[-1] = 100.0;
  z[0] = 10.0;  // not a section start
  for (int s = 0; s < 7; ++s) z[s + 1] = y[s];
  const double surface = earth::SurfaceRadius_ft(c.earth, y[state::kLatitude] * kRad);
  z[14] = surface;
  z[8] = y[state::kRadius] - surface;
  Vector3d r, v, east, north, up;
  InertialVectors(c, y, &r, &v);
  LocalAxes(y[state::kLatitude], y[state::kLongitude], &east, &north, &up);
  z[41] = v.norm();
  z[42] = std::asin(v.dot(up) / v.norm()) * kDeg;
  double azimuth = std::atan2(v.dot(east), v.dot(north)) * kDeg;
  if (azimuth < 0.0) azimuth += 360.0;
  z[65] = azimuth;
  return z;
}

// The state at true anomaly nu on the orbit (a, e, i, node, argument of perigee),
// the node an Earth-fixed longitude of this instant: the inverse of the elements.
State StateFromElements(const MotionConstants& c, double a_ft, double e, double i_deg,
                        double node_deg, double argp_deg, double nu_deg) {
  const double mu = Mu(c);
  const double p = a_ft * (1.0 - e * e);
  const double nu = nu_deg * kRad;
  const double r = p / (1.0 + e * std::cos(nu));
  const Vector3d r_pf(r * std::cos(nu), r * std::sin(nu), 0.0);
  const Vector3d v_pf = std::sqrt(mu / p) * Vector3d(-std::sin(nu), e + std::cos(nu), 0.0);
  const Eigen::Matrix3d rot = (Eigen::AngleAxisd(node_deg * kRad, Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(i_deg * kRad, Vector3d::UnitX()) *
                               Eigen::AngleAxisd(argp_deg * kRad, Vector3d::UnitZ()))
                                  .toRotationMatrix();
  const Vector3d rv = rot * r_pf, vv = rot * v_pf;
  const double phi_deg = std::asin(rv.z() / rv.norm()) * kDeg;
  double lambda_deg = std::atan2(rv.y(), rv.x()) * kDeg;
  if (lambda_deg < 0.0) lambda_deg += 360.0;
  Vector3d east, north, up;
  LocalAxes(phi_deg, lambda_deg, &east, &north, &up);
  const double omega = c.earth.WE_deg_per_s * kRad;
  const double ve = vv.dot(east) - omega * rv.norm() * std::cos(phi_deg * kRad);
  const double vn = vv.dot(north), vu = vv.dot(up);
  const double speed = std::sqrt(ve * ve + vn * vn + vu * vu);
  double beta_deg = std::atan2(ve, vn) * kDeg;
  if (beta_deg < 0.0) beta_deg += 360.0;
  return MakeState(rv.norm(), speed, std::asin(vu / speed) * kDeg, beta_deg, phi_deg, lambda_deg);
}

// Classical elements from r and v (the node an Earth-fixed longitude of this instant).
struct Elements {
  double p_ft, e, a_ft, i_deg, node_deg, argp_deg, nu_deg;
  Vector3d r, v, h_hat, e_vec;
};

double Wrap360(double x) {
  x = std::fmod(x, 360.0);
  return x < 0.0 ? x + 360.0 : x;
}

Elements ElementsFromVectors(const MotionConstants& c, const State& y) {
  Elements el;
  const double mu = Mu(c);
  InertialVectors(c, y, &el.r, &el.v);
  const Vector3d h = el.r.cross(el.v);
  el.h_hat = h.normalized();
  el.e_vec = el.v.cross(h) / mu - el.r.normalized();
  el.e = el.e_vec.norm();
  el.p_ft = h.squaredNorm() / mu;
  el.a_ft = 1.0 / (2.0 / el.r.norm() - el.v.squaredNorm() / mu);
  el.i_deg = std::acos(el.h_hat.z()) * kDeg;
  const Vector3d n = Vector3d::UnitZ().cross(h);
  el.node_deg = Wrap360(std::atan2(n.y(), n.x()) * kDeg);
  // Angles in the direction of motion: from x to y about h.
  auto angle = [&](const Vector3d& from, const Vector3d& to) {
    return Wrap360(std::atan2(el.h_hat.dot(from.cross(to)), from.dot(to)) * kDeg);
  };
  el.argp_deg = angle(n, el.e_vec);
  el.nu_deg = angle(el.e_vec, el.r);
  return el;
}

// The impact point on a sphere of radius R by a rotation in the orbit plane and
// Kepler's equation (independent of the original's spherical trigonometry).
struct Impact {
  double latitude_deg, longitude_deg, longitude_nonrotating_deg, time_s, central_angle_deg,
      true_anomaly_deg;
};

Vector3d RotateInPlane(const Elements& el, double angle_deg) {
  const Vector3d r_hat = el.r.normalized();
  return std::cos(angle_deg * kRad) * r_hat + std::sin(angle_deg * kRad) * el.h_hat.cross(r_hat);
}

double MeanAnomaly(double e, double nu_deg) {
  const double nu = nu_deg * kRad;
  double ecc = 2.0 * std::atan2(std::sqrt(1.0 - e) * std::sin(0.5 * nu),
                                std::sqrt(1.0 + e) * std::cos(0.5 * nu));
  if (ecc < 0.0) ecc += 2.0 * kPi;
  return ecc - e * std::sin(ecc);
}

Impact ImpactAtTrueAnomaly(const MotionConstants& c, const Elements& el, double nu_impact_deg) {
  Impact imp;
  imp.true_anomaly_deg = nu_impact_deg;
  imp.central_angle_deg = nu_impact_deg - el.nu_deg;
  const Vector3d u = RotateInPlane(el, imp.central_angle_deg);
  imp.latitude_deg = std::asin(u.z()) * kDeg;
  imp.longitude_nonrotating_deg = Wrap360(std::atan2(u.y(), u.x()) * kDeg);
  const double n = std::sqrt(Mu(c) / (el.a_ft * el.a_ft * el.a_ft));
  imp.time_s = (MeanAnomaly(el.e, nu_impact_deg) - MeanAnomaly(el.e, el.nu_deg)) / n;
  imp.longitude_deg = Wrap360(imp.longitude_nonrotating_deg - c.earth.WE_deg_per_s * imp.time_s);
  return imp;
}

Impact SphericalImpact(const MotionConstants& c, const State& y, double radius_ft) {
  const Elements el = ElementsFromVectors(c, y);
  const double nu_impact = 360.0 - std::acos((el.p_ft / radius_ft - 1.0) / el.e) * kDeg;
  return ImpactAtTrueAnomaly(c, el, nu_impact);
}

// The descending crossing of the ellipsoid, by bisection on the true anomaly.
Impact EllipsoidImpact(const MotionConstants& c, const State& y) {
  const Elements el = ElementsFromVectors(c, y);
  auto height = [&](double nu_deg) {
    const double r = el.p_ft / (1.0 + el.e * std::cos(nu_deg * kRad));
    const Vector3d u = RotateInPlane(el, nu_deg - el.nu_deg);
    return r - earth::SurfaceRadius_ft(c.earth, std::asin(u.z()));
  };
  double lo = std::max(el.nu_deg, 180.0), hi = 360.0;
  EXPECT_GT(height(lo), 0.0);
  EXPECT_LT(height(hi), 0.0);
  for (int k = 0; k < 100; ++k) {
    const double mid = 0.5 * (lo + hi);
    (height(mid) > 0.0 ? lo : hi) = mid;
  }
  return ImpactAtTrueAnomaly(c, el, 0.5 * (lo + hi));
}

OrbitOutputSettings Orb(double orb, double initial_radius_ft = 0.0) {
  OrbitOutputSettings s;
  s.ORB = orb;
  s.RAD_ft = initial_radius_ft;
  return s;
}

void ExpectImpact(const OutputVector& z, const Impact& ref, double angle_tol_deg,
                  double time_tol_s) {
  EXPECT_ANGLE_CLOSE(z[84], ref.latitude_deg, angle_tol_deg);
  EXPECT_ANGLE_CLOSE(z[85], ref.longitude_deg, angle_tol_deg);
  EXPECT_ANGLE_CLOSE(z[88], ref.longitude_nonrotating_deg, angle_tol_deg);
  SSSP_EXPECT_CLOSE(z[87], ref.time_s, time_tol_s, 0.0);
  SSSP_EXPECT_CLOSE(z[89], ref.central_angle_deg, angle_tol_deg, 0.0);
  SSSP_EXPECT_CLOSE(z[90], ref.true_anomaly_deg, angle_tol_deg, 0.0);
  EXPECT_GE(z[85], 0.0);
  EXPECT_LT(z[85], 360.0);
  EXPECT_GE(z[88], 0.0);
  EXPECT_LT(z[88], 360.0);
}

// ---------------------------------------------------------------------------
// Conic elements.

TEST(OrbitOutputs, CircularOrbit) {
  const MotionConstants c = Constants(/*rotating=*/false);
  const double mu = Mu(c);
  const double r = c.earth.A_ft + 200.0 * kFtPerNmi;
  const double vc = std::sqrt(mu / r);
  const State y = MakeState(r, vc, 0.0, 70.0, 10.0, 45.0);
  OutputVector z = PointOutputs(c, y);
  OrbitOutputSettings s = Orb(2.0);
  const OrbitOutputOutcome out = ComputeOrbitOutputs(c, s, OrbitPoint::kStepEnd, y, &z);
  EXPECT_TRUE(out.elements);
  EXPECT_FALSE(out.targeting);
  // e = sqrt(1 + p C / mu) with p C / mu = -1 up to rounding: e is the square root
  // of a few ulps, below 1e-7.
  SSSP_EXPECT_CLOSE(z[73], 0.0, 1e-7, 0.0);
  SSSP_EXPECT_CLOSE(z[68], -mu / r, 0.0, 1e-14);
  SSSP_EXPECT_CLOSE(z[72], z[68] * s.CNV4_km_per_ft * s.CNV4_km_per_ft, 0.0, 1e-15);
  SSSP_EXPECT_CLOSE(z[69], vc, 0.0, 1e-15);
  SSSP_EXPECT_CLOSE(z[74], r, 0.0, 1e-14);
  SSSP_EXPECT_CLOSE(z[75], r * vc, 0.0, 1e-14);
  SSSP_EXPECT_CLOSE(z[70], r, 0.0, 1e-7);
  SSSP_EXPECT_CLOSE(z[96], r, 0.0, 1e-7);
  SSSP_EXPECT_CLOSE(z[71], vc, 0.0, 1e-7);
  SSSP_EXPECT_CLOSE(z[77], 2.0 * kPi * std::sqrt(r * r * r / mu), 0.0, 1e-13);
  SSSP_EXPECT_CLOSE(z[66], std::acos(std::cos(10.0 * kRad) * std::sin(70.0 * kRad)) * kDeg, 1e-12,
                    0.0);
  // e < 0.0001: no impact point, the block is cleared.
  EXPECT_EQ(out.impact, ImpactStatus::kNoImpact);
  for (int code = 84; code <= 90; ++code) EXPECT_EQ(z[code], 0.0) << code;
}

TEST(OrbitOutputs, EllipseFromItsPerigee) {
  // At perigee the vehicle's latitude is the perigee latitude and its argument of
  // latitude the argument of perigee.
  const MotionConstants c = Constants(/*rotating=*/false);
  const double mu = Mu(c);
  const double rp = c.earth.A_ft + 100.0 * kFtPerNmi, e = 0.2;
  const double a = rp / (1.0 - e), ra = a * (1.0 + e);
  const double phi = 15.0, beta = 60.0;
  const State y = MakeState(rp, std::sqrt(mu * (1.0 + e) / rp), 0.0, beta, phi, 300.0);
  OutputVector z = PointOutputs(c, y);
  ComputeOrbitOutputs(c, Orb(1.0), OrbitPoint::kStepEnd, y, &z);
  SSSP_EXPECT_CLOSE(z[73], e, 1e-14, 0.0);
  EXPECT_EQ(z[76], 0.0);  // (p / r - 1) / e = 1 up to rounding: QARG's arccosine gives 0
  SSSP_EXPECT_CLOSE(z[74], a * (1.0 - e * e), 0.0, 1e-14);
  SSSP_EXPECT_CLOSE(z[96], rp, 0.0, 1e-14);
  SSSP_EXPECT_CLOSE(z[70], ra, 0.0, 1e-13);
  SSSP_EXPECT_CLOSE(z[71], std::sqrt(mu * (1.0 - e) / ra), 0.0, 1e-13);
  SSSP_EXPECT_CLOSE(z[77], 2.0 * kPi * std::sqrt(a * a * a / mu), 0.0, 1e-13);
  SSSP_EXPECT_CLOSE(z[68], -mu / a, 0.0, 1e-13);
  SSSP_EXPECT_CLOSE(z[97], phi, 1e-11, 0.0);
  SSSP_EXPECT_CLOSE(z[98], -phi, 1e-11, 0.0);
  const double rs = earth::SurfaceRadius_ft(c.earth, phi * kRad);
  SSSP_EXPECT_CLOSE(z[99], rp - rs, 1e-6, 0.0);
  SSSP_EXPECT_CLOSE(z[100], ra - rs, 1e-6, 0.0);
  const double i = std::acos(std::cos(phi * kRad) * std::sin(beta * kRad)) * kDeg;
  SSSP_EXPECT_CLOSE(z[66], i, 1e-12, 0.0);
  // Argument of latitude u with sin(u) = sin(phi) / sin(i), in (0, 90) here.
  const double u = std::asin(std::sin(phi * kRad) / std::sin(i * kRad)) * kDeg;
  SSSP_EXPECT_CLOSE(z[91], u, 1e-9, 0.0);
  const Elements ref = ElementsFromVectors(c, y);
  EXPECT_ANGLE_CLOSE(z[67], ref.node_deg, 1e-9);
}

TEST(OrbitOutputs, InclinedEllipseAgainstTheVectorElements) {
  // Rotating Earth; states on both sides of the equator, ascending and descending,
  // prograde and retrograde.
  const MotionConstants c = Constants();
  const double r0 = c.earth.A_ft + 150.0 * kFtPerNmi;
  const std::vector<State> states = {
      MakeState(r0, 24000.0, 2.0, 50.0, 20.0, 280.0),
      MakeState(r0, 25500.0, -3.0, 120.0, 35.0, 10.0),
      MakeState(r0, 23000.0, 5.0, 80.0, -25.0, 170.0),
      MakeState(r0, 26000.0, -1.5, 140.0, -40.0, 355.0),
      MakeState(r0, 25000.0, 4.0, 300.0, 30.0, 90.0),     // retrograde, northbound
      MakeState(r0, 24500.0, -2.5, 230.0, -15.0, 200.0),  // retrograde, southbound
  };
  for (const State& y : states) {
    SCOPED_TRACE(::testing::Message() << "beta " << y[3] << " phi " << y[4]);
    OutputVector z = PointOutputs(c, y);
    ComputeOrbitOutputs(c, Orb(1.0), OrbitPoint::kStepEnd, y, &z);
    const Elements ref = ElementsFromVectors(c, y);
    SSSP_EXPECT_CLOSE(z[66], ref.i_deg, kAngleTol_deg, 0.0);
    EXPECT_ANGLE_CLOSE(z[67], ref.node_deg, kAngleTol_deg);
    EXPECT_ANGLE_CLOSE(z[91], ref.argp_deg, kAngleTol_deg);
    EXPECT_ANGLE_CLOSE(z[76], ref.nu_deg, kAngleTol_deg);
    SSSP_EXPECT_CLOSE(z[73], ref.e, 1e-12, 0.0);
    SSSP_EXPECT_CLOSE(z[74], ref.p_ft, 0.0, 1e-12);
    SSSP_EXPECT_CLOSE(z[75], ref.r.cross(ref.v).norm(), 0.0, 1e-12);
    SSSP_EXPECT_CLOSE(z[70], ref.a_ft * (1.0 + ref.e), 0.0, 1e-12);
    SSSP_EXPECT_CLOSE(z[96], ref.a_ft * (1.0 - ref.e), 0.0, 1e-10);
    // Perigee latitude from the eccentricity vector.
    SSSP_EXPECT_CLOSE(z[97], std::asin(ref.e_vec.z() / ref.e) * kDeg, kAngleTol_deg, 0.0);
    EXPECT_GE(z[67], 0.0);
    EXPECT_LE(z[67], 360.0);
    EXPECT_GE(z[91], 0.0);
    EXPECT_LT(z[91], 360.0);
  }
}

TEST(OrbitOutputs, ElementsStateElementsRoundTrip) {
  const MotionConstants c = Constants();
  std::mt19937 rng(1970);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  while (checked < 40) {
    const double rp = c.earth.A_ft + (100.0 + 900.0 * unit(rng)) * kFtPerNmi;
    const double e = 0.01 + 0.69 * unit(rng);
    const double a = rp / (1.0 - e);
    const double i = 2.0 + 176.0 * unit(rng);
    const double node = 360.0 * unit(rng), argp = 360.0 * unit(rng), nu = 360.0 * unit(rng);
    // Keep away from the original's snaps (QARG) and the branch seams: inclination
    // near 90, true anomaly near 0 or 180, the vehicle near a node or the poles.
    const double u = Wrap360(argp + nu);
    if (std::fabs(i - 90.0) < 1.0 || std::fabs(std::remainder(nu, 180.0)) < 1.0 ||
        std::fabs(std::remainder(u, 180.0)) < 1.0) {
      continue;
    }
    ++checked;
    const State y = StateFromElements(c, a, e, i, node, argp, nu);
    SCOPED_TRACE(::testing::Message() << "a " << a << " e " << e << " i " << i << " node " << node
                                      << " argp " << argp << " nu " << nu);
    OutputVector z = PointOutputs(c, y);
    ComputeOrbitOutputs(c, Orb(1.0), OrbitPoint::kStepEnd, y, &z);
    SSSP_EXPECT_CLOSE(z[73], e, 1e-11, 0.0);
    SSSP_EXPECT_CLOSE(-Mu(c) / z[68], a, 0.0, 1e-11);
    SSSP_EXPECT_CLOSE(z[96], rp, 0.0, 1e-11);
    SSSP_EXPECT_CLOSE(z[70], a * (1.0 + e), 0.0, 1e-11);
    SSSP_EXPECT_CLOSE(z[66], i, kAngleTol_deg, 0.0);
    EXPECT_ANGLE_CLOSE(z[67], node, kAngleTol_deg);
    EXPECT_ANGLE_CLOSE(z[91], argp, kAngleTol_deg);
    EXPECT_ANGLE_CLOSE(z[76], nu, kAngleTol_deg);
    SSSP_EXPECT_CLOSE(z[77], 2.0 * kPi * std::sqrt(a * a * a / Mu(c)), 0.0, 1e-11);
  }
}

TEST(OrbitOutputs, HyperbolaHasNoApogeePeriodOrImpact) {
  const MotionConstants c = Constants(/*rotating=*/false);
  const double r = c.earth.A_ft + 100.0 * kFtPerNmi;
  const State y = MakeState(r, 1.2 * std::sqrt(2.0 * Mu(c) / r), -5.0, 90.0, 0.0, 0.0);
  OutputVector z = PointOutputs(c, y);
  for (int code = 84; code <= 90; ++code) z[code] = 123.0;
  const OrbitOutputOutcome out = ComputeOrbitOutputs(c, Orb(2.0), OrbitPoint::kStepEnd, y, &z);
  EXPECT_GT(z[68], 0.0);
  EXPECT_GT(z[73], 1.0);
  EXPECT_EQ(z[70], 0.0);
  EXPECT_EQ(z[71], 0.0);
  EXPECT_EQ(z[77], 0.0);
  EXPECT_EQ(z[100], 0.0);
  SSSP_EXPECT_CLOSE(z[99], z[96] - c.earth.A_ft, 1e-6, 0.0);  // equatorial perigee
  EXPECT_EQ(out.impact, ImpactStatus::kNoImpact);
  for (int code = 84; code <= 90; ++code) EXPECT_EQ(z[code], 0.0) << code;
}

TEST(OrbitOutputs, ImpactNeedsAnOrbitThatReachesTheSurface) {
  const MotionConstants c = Constants();
  // Perigee above 0.999 B: no impact, whatever ORB.
  const double b = c.earth.B_ft;
  const State high = StateFromElements(c, 1.2 * b / (1.0 - 0.05), 0.05, 30.0, 10.0, 20.0, 200.0);
  for (double orb : {2.0, 3.0}) {
    OutputVector z = PointOutputs(c, high);
    for (int code = 84; code <= 90; ++code) z[code] = 7.0;
    EXPECT_EQ(ComputeOrbitOutputs(c, Orb(orb, b), OrbitPoint::kStepEnd, high, &z).impact,
              ImpactStatus::kNoImpact);
    for (int code = 84; code <= 90; ++code) EXPECT_EQ(z[code], 0.0) << code;
  }
  // Apogee below B: no impact either (the whole orbit is underground).
  const State low = StateFromElements(c, 0.6 * b, 0.3, 30.0, 10.0, 20.0, 200.0);
  OutputVector z = PointOutputs(c, low);
  EXPECT_EQ(ComputeOrbitOutputs(c, Orb(2.0), OrbitPoint::kStepEnd, low, &z).impact,
            ImpactStatus::kNoImpact);
}

TEST(OrbitOutputs, OptionsOffLeaveTheirCodesAsTheyWere) {
  const MotionConstants c = Constants();
  const State y = MakeState(c.earth.A_ft + 400000.0, 18000.0, 15.0, 100.0, 30.0, 250.0);
  OutputVector z = PointOutputs(c, y);
  for (int code = 66; code <= 103; ++code) z[code] = 1000.0 + code;
  const OutputVector before = z;
  OrbitOutputOutcome out = ComputeOrbitOutputs(c, Orb(0.0), OrbitPoint::kStepEnd, y, &z);
  EXPECT_FALSE(out.elements);
  EXPECT_EQ(out.impact, ImpactStatus::kNotRequested);
  EXPECT_EQ(z.slots, before.slots);
  out = ComputeOrbitOutputs(c, Orb(1.0), OrbitPoint::kStepEnd, y, &z);
  EXPECT_TRUE(out.elements);
  EXPECT_FALSE(out.targeting);
  EXPECT_EQ(out.impact, ImpactStatus::kNotRequested);
  for (int code :
       {78, 79, 80, 81, 82, 83, 84, 85, 86, 87, 88, 89, 90, 92, 93, 94, 95, 101, 102, 103}) {
    EXPECT_EQ(z[code], before[code]) << code;
  }
  for (int code : {66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 91, 96, 97, 98, 99, 100}) {
    EXPECT_NE(z[code], before[code]) << code;
  }
}

TEST(OrbitOutputs, KeepAngleCyclesLeavesTheArgumentOfPerigeeUnreduced) {
  const MotionConstants c = Constants();
  // Argument of latitude 20 deg (ascending, north), true anomaly 100 deg: u - nu < 0.
  const State y = StateFromElements(c, 2.3e7, 0.1, 40.0, 50.0, 280.0, 100.0);
  OutputVector reduced = PointOutputs(c, y);
  OutputVector kept = reduced;
  OrbitOutputSettings s = Orb(1.0);
  ComputeOrbitOutputs(c, s, OrbitPoint::kStepEnd, y, &reduced);
  s.keep_angle_cycles = true;
  ComputeOrbitOutputs(c, s, OrbitPoint::kStepEnd, y, &kept);
  SSSP_EXPECT_CLOSE(reduced[91], 280.0, kAngleTol_deg, 0.0);
  // North: the code's angle is 360 - 20, so 360 - 340 - nu = 20 - 100 = -80, kept.
  SSSP_EXPECT_CLOSE(kept[91], -80.0, kAngleTol_deg, 0.0);
  // Southern hemisphere: u = 200 (the arccosine gives 160), nu = 350.
  const State south = StateFromElements(c, 2.3e7, 0.1, 40.0, 50.0, 210.0, 350.0);
  OutputVector zs = PointOutputs(c, south);
  ComputeOrbitOutputs(c, s, OrbitPoint::kStepEnd, south, &zs);
  // South: the code's angle is 160 = 360 - u, so 360 - 160 - nu = 200 - 350 = -150, kept.
  SSSP_EXPECT_CLOSE(zs[91], -150.0, kAngleTol_deg, 0.0);
  s.keep_angle_cycles = false;
  ComputeOrbitOutputs(c, s, OrbitPoint::kStepEnd, south, &zs);
  SSSP_EXPECT_CLOSE(zs[91], 210.0, kAngleTol_deg, 0.0);
}

// ---------------------------------------------------------------------------
// Impact point.

// Ballistic arcs above the launch latitudes: the original's spherical
// trigonometry against the rotation in the orbit plane.
std::vector<State> BallisticArcs(const MotionConstants& c) {
  const double r = c.earth.A_ft + 400000.0;
  // Decaying orbits: perigee 1 % under B, just past perigee; the impact comes most of
  // a revolution later, past the next node by more than 180 deg (prograde) and past it
  // by less (retrograde).
  const double rp = 0.99 * c.earth.B_ft, e = 0.05, a = rp / (1.0 - e);
  return {
      MakeState(r, 18000.0, 15.0, 100.0, 30.0, 250.0),  // north, prograde, eastward
      MakeState(r, 17000.0, 25.0, 40.0, 28.5, 279.4),   // northeast, up to the apex
      MakeState(r, 19000.0, 10.0, 150.0, -20.0, 10.0),  // south, toward the southern apex
      MakeState(r, 16000.0, 20.0, 250.0, 45.0, 120.0),  // retrograde
      MakeState(r, 20500.0, 5.0, 160.0, 10.0, 340.0),   // across the descending node
      MakeState(r, 15000.0, 30.0, 300.0, -35.0, 60.0),  // retrograde, southern
      StateFromElements(c, a, e, 51.6, 100.0, 165.0, 10.0),
      StateFromElements(c, a, e, 140.0, 300.0, 200.0, 15.0),
  };
}

TEST(OrbitOutputs, SphericalImpactMatchesKeplerAndTheOrbitPlane) {
  const MotionConstants c = Constants();
  // ORB = 3: the sphere of the initial radius RAD (not A, not the surface at LAT).
  const double rad = c.earth.B_ft + 20000.0;
  for (const State& y : BallisticArcs(c)) {
    SCOPED_TRACE(::testing::Message() << "beta " << y[3] << " phi " << y[4]);
    OutputVector z = PointOutputs(c, y);
    const OrbitOutputOutcome out =
        ComputeOrbitOutputs(c, Orb(3.0, rad), OrbitPoint::kStepEnd, y, &z);
    ASSERT_EQ(out.impact, ImpactStatus::kComputed);
    EXPECT_EQ(out.impact_cycles, 0);
    EXPECT_EQ(z[86], rad);
    const Impact ref = SphericalImpact(c, y, rad);
    EXPECT_GT(ref.time_s, 0.0);
    ExpectImpact(z, ref, kAngleTol_deg, 1e-6);
  }
}

TEST(OrbitOutputs, PolarImpactOverThePole) {
  // Non-rotating Earth, due north: inclination exactly 90, the polar branch; the arc
  // passes over the north pole and lands on the opposite meridian.
  const MotionConstants c = Constants(/*rotating=*/false);
  const double rad = c.earth.A_ft;
  const State y = MakeState(c.earth.A_ft + 400000.0, 21000.0, 20.0, 0.0, 70.0, 30.0);
  OutputVector z = PointOutputs(c, y);
  const OrbitOutputOutcome out = ComputeOrbitOutputs(c, Orb(3.0, rad), OrbitPoint::kStepEnd, y, &z);
  ASSERT_EQ(out.impact, ImpactStatus::kComputed);
  EXPECT_EQ(z[66], 90.0);
  const Impact ref = SphericalImpact(c, y, rad);
  ASSERT_LT(ref.latitude_deg, 70.0);
  EXPECT_ANGLE_CLOSE(ref.longitude_deg, 210.0, 1e-9);  // over the pole
  ExpectImpact(z, ref, 1e-9, 1e-6);
  // Southbound, not reaching the pole.
  const State s = MakeState(c.earth.A_ft + 400000.0, 15000.0, 20.0, 180.0, 10.0, 30.0);
  z = PointOutputs(c, s);
  ASSERT_EQ(ComputeOrbitOutputs(c, Orb(3.0, rad), OrbitPoint::kStepEnd, s, &z).impact,
            ImpactStatus::kComputed);
  ExpectImpact(z, SphericalImpact(c, s, rad), 1e-9, 1e-6);
}

TEST(OrbitOutputs, SphereWhenAEqualsBAndTheOblateIterationNearIt) {
  MotionConstants c = Constants();
  c.earth.B_ft = c.earth.A_ft;
  for (const State& y : BallisticArcs(c)) {
    SCOPED_TRACE(::testing::Message() << "beta " << y[3] << " phi " << y[4]);
    // A = B: EQTNL's ISURF = 0, so both ORB = 2 and ORB = 3 use the sphere A (ORB = 3
    // does not read RAD then) and nothing is iterated.
    const Impact ref = SphericalImpact(c, y, c.earth.A_ft);
    for (double orb : {2.0, 3.0}) {
      OutputVector z = PointOutputs(c, y);
      const OrbitOutputOutcome out =
          ComputeOrbitOutputs(c, Orb(orb, c.earth.A_ft + 5000.0), OrbitPoint::kStepEnd, y, &z);
      ASSERT_EQ(out.impact, ImpactStatus::kComputed);
      EXPECT_EQ(out.impact_cycles, 0);
      EXPECT_EQ(z[86], c.earth.A_ft);
      ExpectImpact(z, ref, kAngleTol_deg, 1e-6);
    }
    // A - B = 20 ft: the ellipsoid is iterated, and lands within what 20 ft of radius
    // moves the impact (about 1e-4 deg, 0.01 s at these slopes).
    MotionConstants near = c;
    near.earth.B_ft = c.earth.A_ft - 20.0;
    OutputVector z = PointOutputs(near, y);
    const OrbitOutputOutcome out =
        ComputeOrbitOutputs(near, Orb(2.0), OrbitPoint::kSectionStart, y, &z);
    ASSERT_EQ(out.impact, ImpactStatus::kComputed);
    EXPECT_GE(out.impact_cycles, 2);
    EXPECT_LE(z[86], near.earth.A_ft);
    EXPECT_GE(z[86], near.earth.B_ft);
    ExpectImpact(z, ref, 1e-3, 0.05);
  }
}

TEST(OrbitOutputs, OblateIterationFindsTheEllipsoidCrossing) {
  const MotionConstants c = Constants();
  for (const State& y : BallisticArcs(c)) {
    SCOPED_TRACE(::testing::Message() << "beta " << y[3] << " phi " << y[4]);
    const Impact ref = EllipsoidImpact(c, y);
    // Tight tolerance: the root itself. The radius is the one at the latitude the last
    // cycle assumed; after an extrapolation that is not the latitude the convergence
    // test compares with (two successive computed latitudes), so it may lie further
    // than HTL5 from the one returned: about 1e-5 deg, 0.01 ft here.
    OrbitOutputSettings tight = Orb(2.0);
    tight.HTL5_deg = 1e-6;
    OutputVector z = PointOutputs(c, y);
    OrbitOutputOutcome out = ComputeOrbitOutputs(c, tight, OrbitPoint::kSectionStart, y, &z);
    ASSERT_EQ(out.impact, ImpactStatus::kComputed);
    EXPECT_LE(out.impact_cycles, 11);
    ExpectImpact(z, ref, 1e-5, 1e-3);
    SSSP_EXPECT_CLOSE(z[86], earth::SurfaceRadius_ft(c.earth, z[84] * kRad), 0.1, 0.0);
    // The compiled HTL5 (0.01 deg) from the section start, then warm-started from the
    // previous point's latitude: one cycle when nothing moved.
    OrbitOutputSettings compiled = Orb(2.0);
    z = PointOutputs(c, y);
    out = ComputeOrbitOutputs(c, compiled, OrbitPoint::kSectionStart, y, &z);
    ASSERT_EQ(out.impact, ImpactStatus::kComputed);
    SSSP_EXPECT_CLOSE(z[84], ref.latitude_deg, compiled.HTL5_deg, 0.0);
    const double first = z[84];
    out = ComputeOrbitOutputs(c, compiled, OrbitPoint::kStepEnd, y, &z);
    ASSERT_EQ(out.impact, ImpactStatus::kComputed);
    EXPECT_EQ(out.impact_cycles, 1);
    SSSP_EXPECT_CLOSE(z[84], first, compiled.HTL5_deg, 0.0);
  }
}

TEST(OrbitOutputs, SectionStartIsReadFromTheSectionTime) {
  const MotionConstants c = Constants();
  const State y = BallisticArcs(c)[0];
  OrbitOutputSettings s = Orb(2.0);
  OutputVector start = PointOutputs(c, y);
  start[0] = 0.0;
  start[84] = ElementsFromVectors(c, y).i_deg;  // a stale value the start must ignore
  OutputVector explicit_start = start;
  const OrbitOutputOutcome a = ComputeOrbitOutputs(c, s, /*t_s=*/100.0, y, &start);
  const OrbitOutputOutcome b =
      ComputeOrbitOutputs(c, s, OrbitPoint::kSectionStart, y, &explicit_start);
  EXPECT_EQ(a.impact_cycles, b.impact_cycles);
  EXPECT_EQ(start.slots, explicit_start.slots);
  // Later in the section the same call warm-starts from z[84].
  start[0] = 12.5;
  const OrbitOutputOutcome c2 = ComputeOrbitOutputs(c, s, 112.5, y, &start);
  EXPECT_EQ(c2.impact_cycles, 1);
}

TEST(OrbitOutputs, EquatorQuirkUsesTheSphereA) {
  // On the equator (|phi| < 1e-7 deg) EQTNL's ISURF is 0: ORB = 3 takes A instead
  // of RAD and ORB = 2 does not iterate.
  const MotionConstants c = Constants();
  const State y = MakeState(c.earth.A_ft + 400000.0, 18000.0, 15.0, 60.0, 0.0, 250.0);
  for (double orb : {2.0, 3.0}) {
    OutputVector z = PointOutputs(c, y);
    const OrbitOutputOutcome out =
        ComputeOrbitOutputs(c, Orb(orb, c.earth.B_ft), OrbitPoint::kStepEnd, y, &z);
    ASSERT_EQ(out.impact, ImpactStatus::kComputed);
    EXPECT_EQ(out.impact_cycles, 0);
    EXPECT_EQ(z[86], c.earth.A_ft);
    ExpectImpact(z, SphericalImpact(c, y, c.earth.A_ft), kAngleTol_deg, 1e-6);
  }
}

TEST(OrbitOutputs, OblateIterationThatCannotMeetAZeroToleranceStillAnswers) {
  // HTL5 = 0 asks for an exact fixed point: the iteration ends on its safeguards
  // (the correction stops changing, or 11 cycles) with the values it has.
  const MotionConstants c = Constants();
  const State y = BallisticArcs(c)[1];
  OrbitOutputSettings s = Orb(2.0);
  s.HTL5_deg = 0.0;
  OutputVector z = PointOutputs(c, y);
  const OrbitOutputOutcome out = ComputeOrbitOutputs(c, s, OrbitPoint::kSectionStart, y, &z);
  EXPECT_TRUE(out.impact == ImpactStatus::kComputed || out.impact == ImpactStatus::kInvariant ||
              out.impact == ImpactStatus::kIterationLimit)
      << ImpactStatusName(out.impact);
  EXPECT_LE(out.impact_cycles, 11);
  ExpectImpact(z, EllipsoidImpact(c, y), 1e-5, 1e-3);
}

// ---------------------------------------------------------------------------
// Orbit targeting (HANM).

TEST(OrbitOutputs, TargetingErrorsVanishOnTheTargetOrbit) {
  const MotionConstants c = Constants();
  const double rp = c.earth.A_ft + 50.0 * kFtPerNmi, ra = c.earth.A_ft + 200.0 * kFtPerNmi;
  const double a = 0.5 * (rp + ra), e = (ra - rp) / (ra + rp);
  for (double nu : {35.0, 150.0, 250.0, 330.0}) {
    SCOPED_TRACE(::testing::Message() << "nu " << nu);
    const double argp = 40.0;
    const State y = StateFromElements(c, a, e, 38.0, 120.0, argp, nu);
    // The target altitudes are above the ellipsoid at the current perigee latitude.
    const double sin_perigee_latitude = std::sin(38.0 * kRad) * std::sin(argp * kRad);
    const double sin2 = sin_perigee_latitude * sin_perigee_latitude;
    const double rea = 1.0 / std::sqrt((1.0 - sin2) / (c.earth.A_ft * c.earth.A_ft) +
                                       sin2 / (c.earth.B_ft * c.earth.B_ft));
    OrbitOutputSettings s = Orb(1.0);
    s.HANM_nmi = (ra - rea) / s.CNV3_ft_per_nmi;
    s.HPNM_nmi = (rp - rea) / s.CNV3_ft_per_nmi;
    s.TRANOM_deg = nu;
    OutputVector z = PointOutputs(c, y);
    const OrbitOutputOutcome out = ComputeOrbitOutputs(c, s, OrbitPoint::kStepEnd, y, &z);
    EXPECT_TRUE(out.targeting);
    SSSP_EXPECT_CLOSE(z[101], 0.0, 1e-5, 0.0);
    SSSP_EXPECT_CLOSE(z[102], 0.0, 1e-8, 0.0);
    SSSP_EXPECT_CLOSE(z[103], 0.0, 1e-7, 0.0);
    // 10 n.mi. more apogee: the misses against that orbit at the same true anomaly,
    // with its flight-path angle from tan(gamma) = e sin(nu) / (1 + e cos(nu)).
    s.HANM_nmi += 10.0;
    ComputeOrbitOutputs(c, s, OrbitPoint::kStepEnd, y, &z);
    const double ra2 = ra + 10.0 * s.CNV3_ft_per_nmi;
    const double a2 = 0.5 * (ra2 + rp), e2 = (ra2 - rp) / (ra2 + rp);
    const double r2 = a2 * (1.0 - e2 * e2) / (1.0 + e2 * std::cos(nu * kRad));
    const double v2 = std::sqrt(Mu(c) * (2.0 / r2 - 1.0 / a2));
    const double g2 = std::atan(e2 * std::sin(nu * kRad) / (1.0 + e2 * std::cos(nu * kRad))) * kDeg;
    SSSP_EXPECT_CLOSE(z[101], z[1] - r2, 1e-5, 0.0);
    EXPECT_LT(z[101], 0.0);  // the target point is higher at every true anomaly
    SSSP_EXPECT_CLOSE(z[102], z[42] - g2, 1e-8, 0.0);
    SSSP_EXPECT_CLOSE(z[103], z[41] - v2, 1e-7, 0.0);
  }
  // No HANM: 101-103 untouched; targeting without ORB: nothing at all.
  const State y = StateFromElements(c, a, e, 38.0, 120.0, 40.0, 35.0);
  OutputVector z = PointOutputs(c, y);
  z[101] = z[102] = z[103] = 5.0;
  EXPECT_FALSE(ComputeOrbitOutputs(c, Orb(1.0), OrbitPoint::kStepEnd, y, &z).targeting);
  EXPECT_EQ(z[101], 5.0);
  OrbitOutputSettings off = Orb(0.0);
  off.HANM_nmi = 100.0;
  EXPECT_FALSE(off.orbit_targeting());
  EXPECT_FALSE(ComputeOrbitOutputs(c, off, OrbitPoint::kStepEnd, y, &z).targeting);
  EXPECT_EQ(z[103], 5.0);
}

TEST(OrbitOutputs, TargetAtPerigeeHasZeroFlightPathAngle) {
  // TRANOM = 0: the target point is the target perigee, gamma_T = 0 (the ratio of the
  // angular momenta is 1 up to rounding; the original's unguarded ACOS, clamped here).
  const MotionConstants c = Constants(/*rotating=*/false);
  const double rp = c.earth.A_ft + 60.0 * kFtPerNmi;
  const State y = MakeState(rp, std::sqrt(Mu(c) * 1.05 / rp), 0.0, 90.0, 0.0, 0.0);
  OrbitOutputSettings s = Orb(1.0);
  s.HANM_nmi = 300.0;
  s.HPNM_nmi = 60.0;
  OutputVector z = PointOutputs(c, y);
  ComputeOrbitOutputs(c, s, OrbitPoint::kStepEnd, y, &z);
  SSSP_EXPECT_CLOSE(z[102], 0.0, 1e-6, 0.0);
  SSSP_EXPECT_CLOSE(z[101], 0.0, 1e-6, 0.0);  // perigee radius = A + 60 n.mi. (equator)
  EXPECT_TRUE(std::isfinite(z[103]));
}

// ---------------------------------------------------------------------------
// Settings.

TEST(OrbitOutputSettings, FromData1) {
  model::ParameterSet d(model::Block::kData1);
  OrbitOutputSettings s = OrbitOutputSettingsFrom(d, 4, 2.1e7);
  EXPECT_EQ(s.ORB, 0.0);
  EXPECT_EQ(s.HTL5_deg, 0.01);
  EXPECT_FALSE(s.keep_angle_cycles);
  EXPECT_EQ(s.CNV3_ft_per_nmi, 6076.1033);
  EXPECT_EQ(s.CNV4_km_per_ft, 0.00030480061);
  EXPECT_EQ(s.RAD_ft, 2.1e7);
  EXPECT_FALSE(s.conic_elements());
  EXPECT_EQ(s, OrbitOutputSettings{.RAD_ft = 2.1e7});
  d.Set("ORB", {4}, 3.0);
  d.Set("HTL5", {4}, 0.002);
  d.Set("PRIF", {4}, 1.0);
  d.Set("HANM", {}, 150.0);
  d.Set("HPNM", {}, 50.0);
  d.Set("TRANOM", {}, 10.0);
  s = OrbitOutputSettingsFrom(d, 4, 2.1e7);
  EXPECT_EQ(s.ORB, 3.0);
  EXPECT_EQ(s.HTL5_deg, 0.002);
  EXPECT_TRUE(s.keep_angle_cycles);
  EXPECT_EQ(s.HANM_nmi, 150.0);
  EXPECT_EQ(s.HPNM_nmi, 50.0);
  EXPECT_EQ(s.TRANOM_deg, 10.0);
  EXPECT_TRUE(s.conic_elements() && s.impact_point() && s.spherical_impact());
  EXPECT_TRUE(s.orbit_targeting());
  EXPECT_TRUE(s.IsValid(nullptr));
  // Section 5 keeps its own ORB(5) = 0; HANM is not per section.
  EXPECT_FALSE(OrbitOutputSettingsFrom(d, 5, 2.1e7).conic_elements());
}

TEST(OrbitOutputSettings, FlagsReadAsTheOriginal) {
  // Q(56,K) = ORB(K) + 0.1 against 0.5, 1.5 and 2.5.
  EXPECT_FALSE(Orb(0.0).conic_elements());
  EXPECT_TRUE(Orb(1.0).conic_elements());
  EXPECT_FALSE(Orb(1.0).impact_point());
  EXPECT_TRUE(Orb(2.0).impact_point());
  EXPECT_FALSE(Orb(2.0).spherical_impact());
  EXPECT_TRUE(Orb(3.0).spherical_impact());
  EXPECT_TRUE(Orb(4.0).spherical_impact());
  EXPECT_TRUE(Orb(0.45).conic_elements());
  EXPECT_FALSE(Orb(-1.0).conic_elements());
}

TEST(OrbitOutputSettings, IsValidSaysWhy) {
  std::string why;
  EXPECT_TRUE(OrbitOutputSettings{}.IsValid(&why));
  OrbitOutputSettings s = Orb(3.0, 0.0);
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("initial radius"), std::string::npos) << why;
  s = Orb(2.0);
  s.HTL5_deg = -1.0;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("HTL5"), std::string::npos) << why;
  s = Orb(1.0);
  s.HANM_nmi = std::nan("");
  EXPECT_FALSE(s.IsValid(&why));
  s = Orb(1.0);
  s.CNV3_ft_per_nmi = 0.0;
  EXPECT_FALSE(s.IsValid(&why));
  EXPECT_NE(why.find("CNV3"), std::string::npos) << why;
}

TEST(OrbitOutputs, StatusNames) {
  EXPECT_EQ(ImpactStatusName(ImpactStatus::kComputed), "computed");
  EXPECT_EQ(ImpactStatusName(ImpactStatus::kNoImpact), "no_impact");
  EXPECT_EQ(ImpactStatusName(ImpactStatus::kIterationLimit), "iteration_limit");
  EXPECT_EQ(ImpactStatusName(ImpactStatus::kInvariant), "invariant");
  EXPECT_EQ(ImpactStatusName(ImpactStatus::kLatitudeLimit), "latitude_limit");
  EXPECT_EQ(ImpactStatusName(ImpactStatus::kNotRequested), "not_requested");
}

TEST(OrbitOutputs, DoesNotAllocate) {
  const MotionConstants c = Constants();
  const std::vector<State> arcs = BallisticArcs(c);
  std::vector<OutputVector> zs;
  for (const State& y : arcs) zs.push_back(PointOutputs(c, y));
  OrbitOutputSettings s = Orb(2.0);
  s.HANM_nmi = 100.0;
  s.HPNM_nmi = 50.0;
  const long before = ::sssp::testing::AllocationCount();
  double sum = 0.0;
  for (std::size_t k = 0; k < arcs.size(); ++k) {
    for (double orb : {1.0, 2.0, 3.0}) {
      s.ORB = orb;
      s.RAD_ft = c.earth.A_ft;
      ComputeOrbitOutputs(c, s, OrbitPoint::kSectionStart, arcs[k], &zs[k]);
      sum += zs[k][84] + zs[k][101];
    }
  }
  EXPECT_EQ(::sssp::testing::AllocationCount() - before, 0);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace sssp::trajectory
