#include "engine/trajectory/equations_of_motion.h"

#include <cmath>
#include <numbers>

#include "engine/math/angles.h"
#include "engine/math/guarded_trig.h"

namespace sssp::trajectory {

using math::kDegPerRad;
using math::kRadPerDeg;
namespace {

// Within this many degrees of +-90, gamma or phi count as vertical or polar
// (the original's TEST3, EQTNL line 2285).
constexpr double kSingularity_deg = 5e-5;

// The resolution of Resolve from the body angles' sines and cosines.
ResolvedForces ResolveWith(const AppliedForces& f, double ss, double cs, double sa, double ca,
                           double sl, double cl) {
  const double f_eta = f.yaw_aero_lb;
  const double f_x = f.thrust_lb + f.axial_aero_lb;  // output 28: thrust + axial aero force
  const double f_zeta = f.normal_aero_lb;
  ResolvedForces r;
  r.f_beta_lb =
      (cl * cs - sl * sa * ss) * f_eta + (cl * sa * ss + sl * cs) * f_x - ca * ss * f_zeta;
  r.f_velocity_lb = -sl * ca * f_eta + cl * ca * f_x + sa * f_zeta;
  r.f_gamma_lb =
      (-sl * sa * cs - cl * ss) * f_eta + (-sl * ss + cl * sa * cs) * f_x - ca * cs * f_zeta;
  // Aerodynamic force opposing the velocity (EQTNL 2585): the drag loss integrand.
  r.drag_lb = f_eta * sl * ca - f.axial_aero_lb * cl * ca - f_zeta * sa;
  r.cos_yaw_cos_alpha = cl * ca;
  return r;
}

}  // namespace

ResolvedForces Resolve(const AppliedForces& f) {
  const double ss = std::sin(f.roll_deg * kRadPerDeg), cs = std::cos(f.roll_deg * kRadPerDeg);
  const double sa = std::sin(f.alpha_deg * kRadPerDeg), ca = std::cos(f.alpha_deg * kRadPerDeg);
  const double sl = std::sin(f.yaw_deg * kRadPerDeg), cl = std::cos(f.yaw_deg * kRadPerDeg);
  return ResolveWith(f, ss, cs, sa, ca, sl, cl);
}

ResolvedForces Resolve(const AppliedForces& f, TrigMemo* memo) {
  double ss, cs, sa, ca, sl, cl;
  memo->roll.Of(f.roll_deg, &ss, &cs);
  memo->alpha.Of(f.alpha_deg, &sa, &ca);
  memo->yaw.Of(f.yaw_deg, &sl, &cl);
  return ResolveWith(f, ss, cs, sa, ca, sl, cl);
}

void ResolveForces(const AppliedForces& f, double* f_beta_lb, double* f_velocity_lb,
                   double* f_gamma_lb, double* drag_lb) {
  const ResolvedForces r = Resolve(f);
  *f_beta_lb = r.f_beta_lb;
  *f_velocity_lb = r.f_velocity_lb;
  *f_gamma_lb = r.f_gamma_lb;
  *drag_lb = r.drag_lb;
}

StateTrig TrigOf(const State& y) {
  const double gamma = y[state::kFlightPathAngle] * kRadPerDeg;
  const double beta = y[state::kAzimuth] * kRadPerDeg;
  const double phi = y[state::kLatitude] * kRadPerDeg;
  StateTrig t;
  t.sin_gamma = std::sin(gamma);
  t.cos_gamma = std::cos(gamma);
  t.sin_beta = std::sin(beta);
  t.cos_beta = std::cos(beta);
  t.sin_phi = std::sin(phi);
  t.cos_phi = std::cos(phi);
  return t;
}

void SinCosMemo::Compute(double angle_deg, std::uint64_t bits) {
  const double angle_rad = angle_deg * kRadPerDeg;
  sin_ = std::sin(angle_rad);
  cos_ = std::cos(angle_rad);
  bits_ = bits;
}

StateTrig TrigOf(const State& y, TrigMemo* memo) {
  StateTrig t;
  memo->gamma.Of(y[state::kFlightPathAngle], &t.sin_gamma, &t.cos_gamma);
  memo->beta.Of(y[state::kAzimuth], &t.sin_beta, &t.cos_beta);
  memo->phi.Of(y[state::kLatitude], &t.sin_phi, &t.cos_phi);
  return t;
}

void InertialVelocity(const earth::EarthConstants& earth, const State& y, double* speed_ft_per_s,
                      double* flight_path_angle_deg) {
  InertialVelocity(earth, y, TrigOf(y), speed_ft_per_s, flight_path_angle_deg);
}

InertialComponents InertialVelocityComponents(const earth::EarthConstants& earth, const State& y,
                                              const StateTrig& trig) {
  const double v = y[state::kVelocity], r = y[state::kRadius];
  InertialComponents c;
  c.east_ft_per_s =
      v * trig.cos_gamma * trig.sin_beta + r * earth::RotationRate_rad_per_s(earth) * trig.cos_phi;
  c.north_ft_per_s = v * trig.cos_gamma * trig.cos_beta;
  c.up_ft_per_s = v * trig.sin_gamma;
  return c;
}

void InertialVelocity(const earth::EarthConstants& earth, const State& y, const StateTrig& trig,
                      double* speed_ft_per_s, double* flight_path_angle_deg) {
  const InertialComponents c = InertialVelocityComponents(earth, y, trig);
  const double east = c.east_ft_per_s, north = c.north_ft_per_s, up = c.up_ft_per_s;
  // The original floors the speed at 1e-7 ft/s before dividing (EQTNL 2618).
  const double speed = std::max(std::sqrt(east * east + north * north + up * up), 1e-7);
  *speed_ft_per_s = speed;
  *flight_path_angle_deg = math::AsinSnapped_deg(up / speed);  // QARG's snap at +-90 deg
}

void StateDerivative(const MotionConstants& c, double t_s, const State& y,
                     const AppliedForces& forces, double q_psf, State* dydt, MotionValues* values) {
  StateDerivative(c, t_s, y, TrigOf(y), forces, q_psf, dydt, values);
}

namespace {

// The equations from the state's and the forces' resolved values: one body
// for both overloads below, inlined into each so that neither pays a call.
[[gnu::always_inline]] inline void Equations(const MotionConstants& c, double t_s, const State& y,
                                             const StateTrig& trig, const AppliedForces& forces,
                                             const ResolvedForces& resolved, double q_psf,
                                             State* dydt, MotionValues* values) {
  const double r = y[state::kRadius];
  const double v = y[state::kVelocity];
  const double gamma_deg = y[state::kFlightPathAngle];
  const double phi_deg = y[state::kLatitude];
  const double weight = y[state::kWeight];
  const double phi = phi_deg * kRadPerDeg;
  const double sg = trig.sin_gamma, cg = trig.cos_gamma;
  const double sb = trig.sin_beta, cb = trig.cos_beta;
  const double sp = trig.sin_phi, cp = trig.cos_phi;
  const double w = earth::RotationRate_rad_per_s(c.earth);
  const double w2 = w * w;
  const double g0 = c.G0_ft_per_s2;

  const earth::Gravity g = earth::ZonalGravity(c.earth, r, phi, sp, cp);
  const double gr = g.radial_ft_per_s2, gphi = g.meridional_ft_per_s2;

  const double f_beta = resolved.f_beta_lb, f_v = resolved.f_velocity_lb;
  const double f_gamma = resolved.f_gamma_lb, drag = resolved.drag_lb;
  // V* replaces V in the divisions while |V| < VELQ (EQTNL 2552-2555).
  const double v_star = std::fabs(v) < c.VELQ_ft_per_s ? c.VELQ_ft_per_s : v;

  State& f = *dydt;
  f[state::kRadius] = v * sg;
  f[state::kVelocity] =
      gphi * cg * cb - gr * sg + f_v * g0 / weight + w2 * r * cp * (sg * cp - cg * cb * sp);
  f[state::kFlightPathAngle] =
      kDegPerRad *
      (cg * v / r + (f_gamma * g0 / weight + 2.0 * w * v * sb * cp +
                     w2 * r * cp * (cg * cp + sg * cb * sp) - gphi * sg * cb - gr * cg) /
                        v_star);
  const double phi_dot = kDegPerRad * v * cg * cb / r;
  if (std::fabs(std::fabs(gamma_deg) - 90.0) < kSingularity_deg) {
    // Vertical flight: azimuth, latitude and longitude are frozen.
    f[state::kAzimuth] = 0.0;
    f[state::kLatitude] = 0.0;
    f[state::kLongitude] = 0.0;
  } else if (std::fabs(std::fabs(phi_deg) - 90.0) < kSingularity_deg) {
    // Over a pole: azimuth and longitude are undefined and frozen.
    f[state::kAzimuth] = 0.0;
    f[state::kLatitude] = phi_dot;
    f[state::kLongitude] = 0.0;
  } else {
    if (std::fabs(gamma_deg) > c.AGQ_deg || t_s < c.ATQ_s) {
      f[state::kAzimuth] = 0.0;
    } else {
      f[state::kAzimuth] =
          kDegPerRad *
          (v * v * cg * cg * sb * std::tan(phi) / r - gphi * sb + f_beta * g0 / weight +
           2.0 * w * v * (cg * sp - sg * cb * cp) + w2 * r * sb * sp * cp) /
          (v_star * cg);
    }
    f[state::kLatitude] = phi_dot;
    f[state::kLongitude] = kDegPerRad * v * cg * sb / (r * cp);
  }
  f[state::kWeight] = -forces.weight_flow_lb_per_s;
  const double thrust_to_weight = forces.thrust_lb / weight;  // output 32
  f[state::kIdealVelocity] = g0 * thrust_to_weight;
  f[state::kGravityLoss] = gr * sg - gphi * cg * cb;
  f[state::kDragLoss] = g0 * drag / weight;
  f[state::kMisalignmentLoss] =
      forces.propulsion_on ? g0 * thrust_to_weight * (1.0 - resolved.cos_yaw_cos_alpha) : 0.0;
  f[state::kHeating] = v * q_psf;

  if (values) {
    values->surface_radius_ft = earth::SurfaceRadius_ft(c.earth, phi, sp, cp);
    values->altitude_ft = r - values->surface_radius_ft;
    values->gravity = g;
    values->force_azimuth_lb = f_beta;
    values->force_velocity_lb = f_v;
    values->force_flight_path_lb = f_gamma;
    values->drag_lb = drag;
    InertialVelocity(c.earth, y, trig, &values->inertial_velocity_ft_per_s,
                     &values->inertial_flight_path_angle_deg);
  }
}

}  // namespace

void StateDerivative(const MotionConstants& c, double t_s, const State& y, const StateTrig& trig,
                     const AppliedForces& forces, double q_psf, State* dydt, MotionValues* values) {
  Equations(c, t_s, y, trig, forces, Resolve(forces), q_psf, dydt, values);
}

void StateDerivative(const MotionConstants& c, double t_s, const State& y, const StateTrig& trig,
                     const AppliedForces& forces, double q_psf, State* dydt, MotionValues* values,
                     TrigMemo* memo) {
  Equations(c, t_s, y, trig, forces, Resolve(forces, memo), q_psf, dydt, values);
}

}  // namespace sssp::trajectory
