// The 3-DOF equations of motion of GTSM over a rotating oblate Earth, in the
// twelve state variables of manual §4.2.3.3, as the original EQTNL writes
// them (MSC-13914 lines 2480-2600). Every formula is in
// docs/equations-of-motion.md with its source.
//
// States (the manual's units: ft, ft/s, deg, lb):
//   0 r     geocentric radius, ft                       (output parameter 1)
//   1 V     velocity relative to the rotating Earth, ft/s (2)
//   2 gamma relative flight-path angle, deg, + above the local horizontal (3)
//   3 beta  relative azimuth, deg, clockwise from north   (4)
//   4 phi   geocentric latitude, deg, + north            (5)
//   5 lam   longitude, deg, + east of Greenwich          (6)
//   6 W     weight, lb                                    (7)
//   7 ideal velocity: integral of g0 T/W, ft/s            (17)
//   8 velocity loss to gravity, ft/s                      (18)
//   9 velocity loss to aerodynamic drag, ft/s             (19)
//  10 velocity loss to thrust misalignment, ft/s          (20)
//  11 heating parameter: integral of V q, ft lb/(ft^2)   (39)
#pragma once

#include <Eigen/Core>
#include <bit>
#include <cstdint>

#include "engine/earth/earth_model.h"

namespace sssp::trajectory {

inline constexpr int kStateCount = 12;
using State = Eigen::Matrix<double, kStateCount, 1>;

/// Index of each state in State.
namespace state {
inline constexpr int kRadius = 0;
inline constexpr int kVelocity = 1;
inline constexpr int kFlightPathAngle = 2;
inline constexpr int kAzimuth = 3;
inline constexpr int kLatitude = 4;
inline constexpr int kLongitude = 5;
inline constexpr int kWeight = 6;
inline constexpr int kIdealVelocity = 7;
inline constexpr int kGravityLoss = 8;
inline constexpr int kDragLoss = 9;
inline constexpr int kMisalignmentLoss = 10;
inline constexpr int kHeating = 11;
}  // namespace state

/// The constants and program controls the equations use ($DATA1 §4.2.3.1).
struct MotionConstants {
  earth::EarthConstants earth;
  double G0_ft_per_s2 = 32.174049;  ///< G0: weight-to-mass conversion
  double AGQ_deg = 85.0;            ///< AGQ: beta-dot is zero while |gamma| > AGQ
  double ATQ_s = 0.0;               ///< ATQ: beta-dot is zero while the absolute time t < ATQ
  double VELQ_ft_per_s = 10.0;      ///< VELQ: |V| below which V is replaced by VELQ in divisions
  bool operator==(const MotionConstants&) const = default;
};

/// Forces and attitude at one instant, from the aerodynamic, propulsion and
/// attitude models. Body axes: xi the roll axis (forward), eta the pitch axis,
/// zeta the yaw axis; the aerodynamic forces are the components along them.
struct AppliedForces {
  double thrust_lb = 0.0;             ///< T along the roll axis (output 27)
  double axial_aero_lb = 0.0;         ///< F_xi along the roll axis, + forward (25; drag < 0)
  double normal_aero_lb = 0.0;        ///< F_zeta (26), signed as the normal-force tables
  double yaw_aero_lb = 0.0;           ///< F_eta (24); the original's yaw model is always 0
  double weight_flow_lb_per_s = 0.0;  ///< w-dot consumed, incl. GIMAC flow (47)
  double roll_deg = 0.0;              ///< sigma (11)
  double alpha_deg = 0.0;             ///< pitch angle of attack (12)
  double yaw_deg = 0.0;               ///< yaw angle of attack lambda (13)
  bool propulsion_on = false;         ///< TWC(K) > 0: the misalignment loss accrues
};

/// Quantities the equations compute on the way (output parameters).
struct MotionValues {
  double surface_radius_ft = 0.0;               ///< 14
  double altitude_ft = 0.0;                     ///< 8, above the ellipsoid along the radius
  earth::Gravity gravity;                       ///< 15 radial (+ down), 16 meridional (+ north), 10
  double force_azimuth_lb = 0.0;                ///< 44: applied force toward increasing azimuth
  double force_velocity_lb = 0.0;               ///< 45: along the relative velocity
  double force_flight_path_lb = 0.0;            ///< 46: toward increasing flight-path angle
  double drag_lb = 0.0;                         ///< aerodynamic force opposing the velocity
  double inertial_velocity_ft_per_s = 0.0;      ///< 41
  double inertial_flight_path_angle_deg = 0.0;  ///< 42
};

/// The state derivative dy/dt at absolute time t_s (manual §4.2.3.3, EQTNL
/// lines 2540-2600), with q_psf the dynamic pressure for the heating
/// parameter. Pure; no allocation; writes every element of *dydt. `values`
/// may be null.
///
///   dr/dt     = V sin(gamma)
///   dV/dt     = g_phi cos(gamma) cos(beta) - g_r sin(gamma) + g0 F_V / W
///               + w^2 r cos(phi) (sin(gamma) cos(phi) - cos(gamma) cos(beta) sin(phi))
///   dgamma/dt = [V cos(gamma) / r + (g0 F_gamma / W + 2 w V sin(beta) cos(phi)
///               + w^2 r cos(phi) (cos(gamma) cos(phi) + sin(gamma) cos(beta) sin(phi))
///               - g_phi sin(gamma) cos(beta) - g_r cos(gamma)) / V*]
///   dbeta/dt  = [V^2 cos^2(gamma) sin(beta) tan(phi) / r - g_phi sin(beta) + g0 F_beta / W
///               + 2 w V (cos(gamma) sin(phi) - sin(gamma) cos(beta) cos(phi))
///               + w^2 r sin(beta) sin(phi) cos(phi)] / (V* cos(gamma))
///   dphi/dt   = V cos(gamma) cos(beta) / r;  dlam/dt = V cos(gamma) sin(beta) / (r cos(phi))
///   dW/dt     = -w-dot
///   ideal, gravity, drag, misalignment: g0 T/W, g_r sin(gamma) - g_phi cos(gamma) cos(beta),
///               g0 D/W, g0 (T/W)(1 - cos(lambda) cos(alpha));  heating: V q
/// (angles in radians, rates converted to deg/s), V* = V when |V| >= VELQ, else VELQ.
/// Singularities as the original: at |gamma| = 90 deg (within 5e-5 deg) beta, phi
/// and lam are frozen; at |phi| = 90 deg beta and lam; beta-dot is 0 while
/// |gamma| > AGQ or t < ATQ.
void StateDerivative(const MotionConstants& constants, double t_s, const State& y,
                     const AppliedForces& forces, double q_psf, State* dydt, MotionValues* values);

/// Sines and cosines of the state's flight-path angle gamma, azimuth beta and
/// geocentric latitude phi: std::sin and std::cos of y[i] * pi/180, computed
/// once an evaluation and shared by the equations, the surface radius, the
/// gravity and the output parameters (each would otherwise compute them again).
struct StateTrig {
  double sin_gamma = 0.0, cos_gamma = 1.0;
  double sin_beta = 0.0, cos_beta = 1.0;
  double sin_phi = 0.0, cos_phi = 1.0;
};
StateTrig TrigOf(const State& y);

/// The sine and cosine of one angle, given in degrees, remembered with the
/// angle: std::sin and std::cos of angle_deg * pi/180 are computed only when
/// the angle differs, bit for bit, from the last one. The same argument gives
/// the same values, so a remembered pair is exactly the pair computed afresh
/// (every printed digit stays). A flight's angles repeat often: the roll and
/// the yaw angle of attack are constant through most sections, and a step's
/// end point is evaluated for the output parameters and again as the next
/// step's first stage. Starts at 0 deg (sin 0 = 0 and cos 0 = 1 exactly).
class SinCosMemo {
 public:
  void Of(double angle_deg, double* sin_value, double* cos_value) {
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(angle_deg);
    if (bits != bits_) Compute(angle_deg, bits);
    *sin_value = sin_;
    *cos_value = cos_;
  }

 private:
  void Compute(double angle_deg, std::uint64_t bits);

  std::uint64_t bits_ = 0;  // the bits of +0.0
  double sin_ = 0.0, cos_ = 1.0;
};

/// One flight's remembered sines and cosines: the state's angles (TrigOf) and
/// the body angles the forces are resolved with (Resolve).
struct TrigMemo {
  SinCosMemo gamma, beta, phi;  ///< the state's flight-path angle, azimuth, latitude
  SinCosMemo roll, alpha, yaw;  ///< sigma, alpha, lambda of the applied forces
};

/// TrigOf(y), bit for bit, computing only the sines and cosines whose angle
/// changed since the memo's last use.
StateTrig TrigOf(const State& y, TrigMemo* memo);

/// As StateDerivative above, with the state's sines and cosines given
/// (`trig` must be TrigOf(y)): the same derivative, bit for bit. `values`
/// may be null, and should be where they are not needed: they cost the
/// inertial velocity's square root and arcsine.
void StateDerivative(const MotionConstants& constants, double t_s, const State& y,
                     const StateTrig& trig, const AppliedForces& forces, double q_psf, State* dydt,
                     MotionValues* values);

/// As above, resolving the forces with `memo`'s body angles (Resolve(forces,
/// memo)): the same derivative, bit for bit.
void StateDerivative(const MotionConstants& constants, double t_s, const State& y,
                     const StateTrig& trig, const AppliedForces& forces, double q_psf, State* dydt,
                     MotionValues* values, TrigMemo* memo);

/// The applied force resolved into the velocity frame (EQTNL lines 2525-2535):
/// F_beta, F_V, F_gamma from T + F_xi, F_eta, F_zeta and the angles sigma, alpha, lambda.
void ResolveForces(const AppliedForces& forces, double* f_beta_lb, double* f_velocity_lb,
                   double* f_gamma_lb, double* drag_lb);

/// What ResolveForces gives, with cos(lambda) cos(alpha) beside it (the
/// misalignment loss's factor), from one sine and cosine of each angle.
struct ResolvedForces {
  double f_beta_lb = 0.0, f_velocity_lb = 0.0, f_gamma_lb = 0.0, drag_lb = 0.0;
  double cos_yaw_cos_alpha = 1.0;
};
ResolvedForces Resolve(const AppliedForces& forces);
/// Resolve(forces), bit for bit, with the body angles' sines and cosines
/// computed only where an angle changed since the memo's last use.
ResolvedForces Resolve(const AppliedForces& forces, TrigMemo* memo);

/// Velocity relative to inertial space from the relative state (EQTNL 2615-2620):
/// east = V cos(gamma) sin(beta) + w r cos(phi), north = V cos(gamma) cos(beta),
/// up = V sin(gamma).
void InertialVelocity(const earth::EarthConstants& earth, const State& y, double* speed_ft_per_s,
                      double* flight_path_angle_deg);

/// The inertial velocity's components in the local frame, ft/s: east =
/// V cos(gamma) sin(beta) + w r cos(phi), north = V cos(gamma) cos(beta),
/// up = V sin(gamma) (`trig` = TrigOf(y)); the inertial azimuth (output 65)
/// is taken from them too.
struct InertialComponents {
  double east_ft_per_s = 0.0, north_ft_per_s = 0.0, up_ft_per_s = 0.0;
};
InertialComponents InertialVelocityComponents(const earth::EarthConstants& earth, const State& y,
                                              const StateTrig& trig);

/// As above with the state's sines and cosines given (`trig` = TrigOf(y)).
void InertialVelocity(const earth::EarthConstants& earth, const State& y, const StateTrig& trig,
                      double* speed_ft_per_s, double* flight_path_angle_deg);

}  // namespace sssp::trajectory
