// The equations of motion by invariants and closed forms: Kepler orbits,
// J2 nodal regression, the rocket equation, the velocity-loss bookkeeping,
// vertical flight through the gamma = 90 deg singularity.
#include "engine/trajectory/equations_of_motion.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <random>

#include "engine/trajectory/kutta_merson.h"
#include "tests/support/expect_close.h"

namespace sssp::trajectory {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRad = kPi / 180.0;

MotionConstants PointMass(bool rotating) {
  MotionConstants c;
  c.earth.D2 = c.earth.D3 = c.earth.D4 = 0.0;
  if (!rotating) c.earth.WE_deg_per_s = 0.0;
  return c;
}

// Integrates flight with fixed Kutta-Merson steps; the forces may depend on the state
// (an attitude law).
using ForceLaw = std::function<AppliedForces(const State&)>;
State Fly(const MotionConstants& c, const ForceLaw& law, State y, double t0_s, double duration_s,
          double step_s, double q_psf = 0.0) {
  auto f = [&](double t, const State& s, State* dydt) {
    StateDerivative(c, t, s, law(s), q_psf, dydt, nullptr);
    return true;
  };
  KuttaMersonScratch<kStateCount> scratch;
  State next, error;
  const int steps = static_cast<int>(std::ceil(duration_s / step_s));
  const double h = duration_s / steps;
  for (int i = 0; i < steps; ++i) {
    KuttaMersonOutcome outcome = KuttaMersonStep(f, t0_s + i * h, y, h, &scratch, &next, &error);
    EXPECT_EQ(outcome.status, StepStatus::kAccepted);
    y = next;
  }
  return y;
}

// Inertial specific energy and angular momentum magnitude of a state.
void Invariants(const MotionConstants& c, const State& y, double* energy, double* momentum) {
  double vi = 0.0, gi_deg = 0.0;
  InertialVelocity(c.earth, y, &vi, &gi_deg);
  const double r = y[state::kRadius];
  *energy = 0.5 * vi * vi - c.earth.CK_ft3_per_s2 / r;
  *momentum = r * vi * std::cos(gi_deg * kRad);
}

State Fly(const MotionConstants& c, const AppliedForces& forces, State y, double t0_s,
          double duration_s, double step_s, double q_psf = 0.0) {
  return Fly(c, ForceLaw([&](const State&) { return forces; }), y, t0_s, duration_s, step_s, q_psf);
}

State Orbit(double radius_ft, double speed_ft_per_s, double azimuth_deg, double latitude_deg) {
  State y = State::Zero();
  y[state::kRadius] = radius_ft;
  y[state::kVelocity] = speed_ft_per_s;
  y[state::kAzimuth] = azimuth_deg;
  y[state::kLatitude] = latitude_deg;
  y[state::kWeight] = 100000.0;
  return y;
}

TEST(EquationsOfMotion, KeplerOrbitReturnsAfterOnePeriod) {
  const MotionConstants c = PointMass(false);
  const double mu = c.earth.CK_ft3_per_s2;
  const double r0 = c.earth.A_ft + 100.0 * 6076.1033;
  const double v0 = 1.05 * std::sqrt(mu / r0);  // at perigee of an ellipse
  const State y0 = Orbit(r0, v0, 60.0, 10.0);   // inclined, away from the poles
  const double a = 1.0 / (2.0 / r0 - v0 * v0 / mu);
  const double period_s = 2.0 * kPi * std::sqrt(a * a * a / mu);
  const State y1 = Fly(c, AppliedForces{}, y0, 0.0, period_s, 1.0);
  SSSP_EXPECT_CLOSE(y1[state::kRadius], r0, 0.5, 0.0);  // ft
  SSSP_EXPECT_CLOSE(y1[state::kVelocity], v0, 1e-3, 0.0);
  SSSP_EXPECT_CLOSE(y1[state::kFlightPathAngle], 0.0, 1e-6, 0.0);
  SSSP_EXPECT_CLOSE(y1[state::kLatitude], 10.0, 1e-6, 0.0);
  SSSP_EXPECT_CLOSE(y1[state::kAzimuth], 60.0, 1e-6, 0.0);
  SSSP_EXPECT_CLOSE(y1[state::kLongitude], 360.0, 1e-6, 0.0);  // one revolution east-ish
}

TEST(EquationsOfMotion, EnergyAndAngularMomentumAreConservedOnARotatingEarth) {
  // The equations are written relative to the rotating Earth; the inertial
  // invariants must hold all the same.
  const MotionConstants c = PointMass(true);
  const double mu = c.earth.CK_ft3_per_s2;
  const double r0 = c.earth.A_ft + 150.0 * 6076.1033;
  State y0 = Orbit(r0, 0.97 * std::sqrt(mu / r0), 45.0, 20.0);
  y0[state::kFlightPathAngle] = 2.0;
  double e0, h0, e1, h1;
  Invariants(c, y0, &e0, &h0);
  const State y1 = Fly(c, AppliedForces{}, y0, 0.0, 6000.0, 1.0);
  Invariants(c, y1, &e1, &h1);
  SSSP_EXPECT_CLOSE(e1, e0, 0.0, 1e-7);
  SSSP_EXPECT_CLOSE(h1, h0, 0.0, 1e-7);
}

// Longitude of the ascending node when latitude crosses zero going north.
std::vector<double> AscendingNodes(const MotionConstants& c, State y, int count) {
  std::vector<double> nodes;
  auto f = [&](double t, const State& s, State* dydt) {
    StateDerivative(c, t, s, {}, 0.0, dydt, nullptr);
    return true;
  };
  KuttaMersonScratch<kStateCount> scratch;
  State next, error;
  double t = 0.0;
  const double h = 2.0;
  while (static_cast<int>(nodes.size()) < count && t < 1e6) {
    KuttaMersonStep(f, t, y, h, &scratch, &next, &error);
    if (y[state::kLatitude] < 0.0 && next[state::kLatitude] >= 0.0) {
      const double frac = -y[state::kLatitude] / (next[state::kLatitude] - y[state::kLatitude]);
      nodes.push_back(y[state::kLongitude] +
                      frac * (next[state::kLongitude] - y[state::kLongitude]));
    }
    y = next;
    t += h;
  }
  return nodes;
}

TEST(EquationsOfMotion, J2NodalRegressionMatchesTheAnalyticRate) {
  MotionConstants c = PointMass(false);
  c.earth.D2 = 1082.30e-6;
  const double mu = c.earth.CK_ft3_per_s2;
  const double r0 = c.earth.A_ft + 200.0 * 6076.1033;
  const double inclination_deg = 50.0;
  // Start on the equator heading at the azimuth of the inclination: sin(beta) = cos(i).
  State y0 =
      Orbit(r0, std::sqrt(mu / r0), std::asin(std::cos(inclination_deg * kRad)) / kRad, -1.0);
  const std::vector<double> nodes = AscendingNodes(c, y0, 6);
  ASSERT_EQ(nodes.size(), 6u);
  const double per_orbit_deg = (nodes.back() - nodes.front()) / 5.0 - 360.0;
  // dOmega per revolution = -3 pi J2 (R/p)^2 cos(i), first order in J2.
  const double analytic_deg = -3.0 * kPi * c.earth.D2 * std::pow(c.earth.A_ft / r0, 2) *
                              std::cos(inclination_deg * kRad) / kRad;
  SSSP_EXPECT_CLOSE(per_orbit_deg, analytic_deg, 0.0, 0.01);
}

TEST(EquationsOfMotion, IdealVelocityIsTheRocketEquationWithoutGravity) {
  MotionConstants c = PointMass(false);
  c.earth.CK_ft3_per_s2 = 0.0;                                  // no gravity
  const double w0 = 100000.0, thrust = 150000.0, flow = 350.0;  // Isp = 428.57 s
  AppliedForces forces;
  forces.thrust_lb = thrust;
  forces.weight_flow_lb_per_s = flow;
  forces.propulsion_on = true;
  State y0 = Orbit(c.earth.A_ft + 1e5, 1000.0, 90.0, 28.5);
  y0[state::kWeight] = w0;
  y0[state::kFlightPathAngle] = 30.0;
  const double burn_s = 150.0;
  const State y1 = Fly(c, forces, y0, 0.0, burn_s, 0.5);
  const double isp = thrust / flow;
  const double rocket = isp * c.G0_ft_per_s2 * std::log(w0 / (w0 - flow * burn_s));
  SSSP_EXPECT_CLOSE(y1[state::kWeight], w0 - flow * burn_s, 1e-6, 0.0);
  SSSP_EXPECT_CLOSE(y1[state::kIdealVelocity], rocket, 1e-6, 1e-10);
  SSSP_EXPECT_CLOSE(y1[state::kVelocity] - 1000.0, rocket, 1e-6, 1e-10);
  EXPECT_EQ(y1[state::kGravityLoss], 0.0);
  EXPECT_EQ(y1[state::kMisalignmentLoss], 0.0);
}

TEST(EquationsOfMotion, VelocityChangeIsIdealVelocityLessTheLosses) {
  // With a non-rotating Earth dV/dt = d(ideal)/dt - d(gravity)/dt - d(drag)/dt -
  // d(misalignment)/dt exactly; check it at random states and along a flight.
  const MotionConstants c = [] {
    MotionConstants m;
    m.earth.WE_deg_per_s = 0.0;
    return m;
  }();
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    AppliedForces forces;
    forces.thrust_lb = 2e6 * (1.0 + u(rng));
    forces.axial_aero_lb = -1e5 * (1.0 + u(rng));
    forces.normal_aero_lb = 5e4 * u(rng);
    forces.yaw_aero_lb = 1e4 * u(rng);
    forces.roll_deg = 60.0 * u(rng);
    forces.alpha_deg = 20.0 * u(rng);
    forces.yaw_deg = 10.0 * u(rng);
    forces.propulsion_on = true;
    State y = Orbit(c.earth.A_ft + 1e5 * (1.5 + u(rng)), 5000.0 * (1.2 + u(rng)), 180.0 * u(rng),
                    60.0 * u(rng));
    y[state::kFlightPathAngle] = 40.0 * u(rng);
    y[state::kWeight] = 1e6 * (1.5 + u(rng));
    State f;
    StateDerivative(c, 0.0, y, forces, 100.0, &f, nullptr);
    const double sum = f[state::kIdealVelocity] - f[state::kGravityLoss] - f[state::kDragLoss] -
                       f[state::kMisalignmentLoss];
    SSSP_EXPECT_CLOSE(f[state::kVelocity], sum, 1e-9, 1e-12);
  }
  AppliedForces forces;
  forces.thrust_lb = 3e6;
  forces.axial_aero_lb = -2e5;
  forces.normal_aero_lb = 3e4;
  forces.alpha_deg = 5.0;
  forces.weight_flow_lb_per_s = 8000.0;
  forces.propulsion_on = true;
  State y0 = Orbit(c.earth.A_ft + 2e4, 800.0, 90.0, 28.5);
  y0[state::kWeight] = 2.5e6;
  y0[state::kFlightPathAngle] = 60.0;
  const State y1 = Fly(c, forces, y0, 0.0, 100.0, 0.5);
  SSSP_EXPECT_CLOSE(y1[state::kVelocity] - y0[state::kVelocity],
                    y1[state::kIdealVelocity] - y1[state::kGravityLoss] - y1[state::kDragLoss] -
                        y1[state::kMisalignmentLoss],
                    1e-6, 1e-9);
  EXPECT_GT(y1[state::kGravityLoss], 0.0);
  EXPECT_GT(y1[state::kDragLoss], 0.0);
  EXPECT_GT(y1[state::kMisalignmentLoss], 0.0);
}

TEST(EquationsOfMotion, VerticalLaunchPassesTheGammaSingularityWithoutNan) {
  const MotionConstants c;  // rotating oblate Earth, compiled constants
  AppliedForces forces;
  forces.thrust_lb = 3.5e6;
  forces.weight_flow_lb_per_s = 8000.0;
  forces.propulsion_on = true;
  State y0 = Orbit(c.earth.A_ft, 0.0, 90.0, 0.0);
  y0[state::kLatitude] = 28.5;
  y0[state::kRadius] = earth::SurfaceRadius_ft(c.earth, 28.5 * kRad);
  y0[state::kFlightPathAngle] = 90.0;  // GAM = 90, the compiled default
  y0[state::kWeight] = 2.5e6;
  State f;
  StateDerivative(c, 0.0, y0, forces, 0.0, &f, nullptr);
  EXPECT_TRUE(f.allFinite());
  EXPECT_EQ(f[state::kAzimuth], 0.0);
  EXPECT_EQ(f[state::kLatitude], 0.0);
  // Ten seconds of vertical rise with the roll axis held vertical (pitch attitude
  // psi = 0, so alpha = 90 - gamma): the Earth's rotation (Coriolis) tips the
  // relative velocity only slightly; no NaN at gamma = 90 deg and V = 0.
  const ForceLaw vertical_attitude = [&](const State& s) {
    AppliedForces held = forces;
    held.alpha_deg = 90.0 - s[state::kFlightPathAngle];
    return held;
  };
  const State y10 = Fly(c, vertical_attitude, y0, 0.0, 10.0, 0.5);
  EXPECT_TRUE(y10.allFinite());
  EXPECT_GT(y10[state::kRadius], y0[state::kRadius] + 500.0);
  SSSP_EXPECT_CLOSE(y10[state::kFlightPathAngle], 90.0, 0.1, 0.0);
  EXPECT_EQ(y10[state::kAzimuth], 90.0);  // frozen while |gamma| > AGQ
  // Left alone (thrust along the velocity), the flight turns over under gravity and
  // stays finite through and past the vertical.
  const State y120 = Fly(c, forces, y0, 0.0, 120.0, 0.5);
  EXPECT_TRUE(y120.allFinite());
}

TEST(EquationsOfMotion, AzimuthRateHeldByAgqAndAtq) {
  MotionConstants c;
  State y = Orbit(c.earth.A_ft + 1e5, 3000.0, 45.0, 30.0);
  y[state::kFlightPathAngle] = 87.0;  // above AGQ = 85
  State f;
  StateDerivative(c, 0.0, y, {}, 0.0, &f, nullptr);
  EXPECT_EQ(f[state::kAzimuth], 0.0);
  y[state::kFlightPathAngle] = 80.0;
  StateDerivative(c, 0.0, y, {}, 0.0, &f, nullptr);
  EXPECT_NE(f[state::kAzimuth], 0.0);
  c.ATQ_s = 10.0;  // no azimuth change before t = ATQ
  StateDerivative(c, 5.0, y, {}, 0.0, &f, nullptr);
  EXPECT_EQ(f[state::kAzimuth], 0.0);
  StateDerivative(c, 10.0, y, {}, 0.0, &f, nullptr);
  EXPECT_NE(f[state::kAzimuth], 0.0);
}

TEST(ResolveForces, BodyAxesToTheVelocityFrame) {
  AppliedForces f;
  f.thrust_lb = 1000.0;
  f.axial_aero_lb = -100.0;
  f.normal_aero_lb = 50.0;
  double fb, fv, fg, drag;
  ResolveForces(f, &fb, &fv, &fg, &drag);
  SSSP_EXPECT_CLOSE(fv, 900.0, 1e-12, 0.0);  // thrust less drag along the velocity
  SSSP_EXPECT_CLOSE(fg, -50.0, 1e-12, 0.0);  // the normal force acts along -gamma at alpha = 0
  SSSP_EXPECT_CLOSE(fb, 0.0, 1e-12, 0.0);
  SSSP_EXPECT_CLOSE(drag, 100.0, 1e-12, 0.0);
  f.alpha_deg = 90.0;  // nose up: thrust turns the velocity upward
  f.axial_aero_lb = f.normal_aero_lb = 0.0;
  ResolveForces(f, &fb, &fv, &fg, &drag);
  SSSP_EXPECT_CLOSE(fg, 1000.0, 1e-9, 0.0);
  SSSP_EXPECT_CLOSE(fv, 0.0, 1e-9, 0.0);
  f.roll_deg = 90.0;  // banked right: the lift turns toward increasing azimuth
  ResolveForces(f, &fb, &fv, &fg, &drag);
  SSSP_EXPECT_CLOSE(fb, 1000.0, 1e-9, 0.0);
}

TEST(EquationsOfMotion, NanStateGivesNanDerivativeForTheIntegratorToCatch) {
  const MotionConstants c;
  State y = Orbit(c.earth.A_ft + 1e5, 3000.0, 45.0, 30.0);
  y[state::kVelocity] = std::nan("");
  State f;
  StateDerivative(c, 0.0, y, {}, 0.0, &f, nullptr);
  EXPECT_FALSE(f.allFinite());
}

// The remembered sines and cosines are the ones computed afresh, bit for bit:
// angles that repeat, that change by one unit in the last place, +0 and -0,
// and NaN.
TEST(TrigMemo, GivesTheSinesAndCosinesComputedAfresh) {
  auto bits = [](double x) { return std::bit_cast<std::uint64_t>(x); };
  const double angles[] = {
      0.0,   0.0,     -0.0,   -0.0,         30.0, 30.0, std::nextafter(30.0, 31.0), 30.0, 90.0,
      -90.0, 179.999, 1e-300, std::nan(""), 0.0,  12.5};
  TrigMemo memo;
  const MotionConstants c;
  for (double gamma : angles) {
    for (double alpha : {0.0, -0.0, 2.5, 2.5, gamma}) {
      State y = Orbit(c.earth.A_ft + 1e5, 3000.0, 45.0, 30.0);
      y[state::kFlightPathAngle] = gamma;
      y[state::kLatitude] = alpha;  // the latitude takes the other sequence
      const StateTrig fresh = TrigOf(y), remembered = TrigOf(y, &memo);
      EXPECT_EQ(bits(remembered.sin_gamma), bits(fresh.sin_gamma)) << gamma;
      EXPECT_EQ(bits(remembered.cos_gamma), bits(fresh.cos_gamma)) << gamma;
      EXPECT_EQ(bits(remembered.sin_beta), bits(fresh.sin_beta));
      EXPECT_EQ(bits(remembered.cos_beta), bits(fresh.cos_beta));
      EXPECT_EQ(bits(remembered.sin_phi), bits(fresh.sin_phi)) << alpha;
      EXPECT_EQ(bits(remembered.cos_phi), bits(fresh.cos_phi)) << alpha;
      AppliedForces f;
      f.thrust_lb = 1e6;
      f.axial_aero_lb = -2e4;
      f.normal_aero_lb = 3e3;
      f.yaw_aero_lb = 10.0;
      f.roll_deg = gamma;
      f.alpha_deg = alpha;
      f.yaw_deg = -alpha;
      const ResolvedForces a = Resolve(f), b = Resolve(f, &memo);
      EXPECT_EQ(bits(b.f_beta_lb), bits(a.f_beta_lb));
      EXPECT_EQ(bits(b.f_velocity_lb), bits(a.f_velocity_lb));
      EXPECT_EQ(bits(b.f_gamma_lb), bits(a.f_gamma_lb));
      EXPECT_EQ(bits(b.drag_lb), bits(a.drag_lb));
      EXPECT_EQ(bits(b.cos_yaw_cos_alpha), bits(a.cos_yaw_cos_alpha));
      State fresh_dydt, memo_dydt;
      StateDerivative(c, 10.0, y, fresh, f, 300.0, &fresh_dydt, nullptr);
      StateDerivative(c, 10.0, y, remembered, f, 300.0, &memo_dydt, nullptr, &memo);
      for (int i = 0; i < kStateCount; ++i) {
        EXPECT_EQ(bits(memo_dydt[i]), bits(fresh_dydt[i])) << "state " << i;
      }
    }
  }
}

}  // namespace
}  // namespace sssp::trajectory
