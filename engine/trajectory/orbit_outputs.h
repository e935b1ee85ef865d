// The orbit-related output parameters of the trajectory, as the original
// EQTNL computes them at every accepted point (MSC-13914 lines 2626-2895;
// the target orbit of the HANM option from TRAJC 893-909):
//
//   ORB(K) >= 1            the osculating conic: 66-77, 91, 96-100
//   ORB(K) >= 1, HANM > 0  the misses against the HANM x HPNM orbit at TRANOM: 101-103
//   ORB(K) = 2             the instantaneous impact point on the ellipsoid: 84-90
//   ORB(K) = 3             the same on a sphere of the initial radius RAD: 84-90
//
// Every formula with its lines, the validity conditions and the original's
// quirks: docs/orbit-outputs.md. Manual: Vol. I Part 2 §4.2.3.2 (HANM, HPNM,
// TRANOM), §4.2.3.5 (ORBK, PRIF, the impact conditions).
//
// Units: the output vector's (ft, ft/s, deg, s); radians only inside.
// Everything here is pure and allocation-free: the one state the original
// carries from point to point (the impact latitude that seeds the oblate
// iteration) is read back from the output vector, as the original reads Z(84).
#pragma once

#include <string>
#include <string_view>

#include "engine/model/case_input.h"
#include "engine/trajectory/equations_of_motion.h"
#include "engine/trajectory/output_parameters.h"

namespace sssp::trajectory {

/// The $DATA1 inputs of the orbit outputs for one section. Member initialisers
/// are the compiled values (MSCC DATA statements, parameters_data1.csv).
struct OrbitOutputSettings {
  /// ORB(K) (alias ORBK, Q(56,K)): 0 none, 1 the conic elements, 2 plus the impact
  /// point on the ellipsoid, 3 plus the impact point on the sphere of radius RAD_ft.
  /// Read as the original does, through Q(56,K) = ORB(K) + 0.1 (TRAJA 1353):
  /// elements when ORB + 0.1 >= 0.5, impact when >= 1.5, spherical when > 2.5.
  double ORB = 0.0;
  /// HTL5(K) (Q(19,K)), deg: the oblate impact-latitude iteration has converged when
  ///   |latitude computed - latitude assumed| <= HTL5_deg   (EQTNL 2827-2828).
  /// The same input is the integrator's lower tolerance on the latitude.
  double HTL5_deg = 0.01;
  /// PRIF(K) = 1 (Q(65,K) = PRIF + 0.1 > 0.5): the argument of perigee (91) is not
  /// reduced to 0-360 and the longitude is reduced before the impact geometry.
  bool keep_angle_cycles = false;
  /// HANM (SQ(3,1) = HANM * CNV3), n.mi.: > 0 turns the orbit targeting on and is the
  /// target apogee altitude above the ellipsoid at the current perigee latitude.
  double HANM_nmi = 0.0;
  /// HPNM (SQ(3,2)), n.mi.: target perigee altitude (same reference).
  double HPNM_nmi = 0.0;
  /// TRANOM (SQ(3,3)), deg: true anomaly of the injection point on the target orbit.
  double TRANOM_deg = 0.0;
  /// V(1), ft: the initial geocentric radius as TRAJA uses it (RAD, or ALT0 plus the
  /// surface radius at LAT when ALTF = 0; InitialConditions::state[state::kRadius]).
  /// The ORB = 3 sphere has this radius (EQTNL 2766), not the surface radius at LAT
  /// that the manual states.
  double RAD_ft = 0.0;
  /// CNV3 (V(46)), ft per n.mi.: converts HANM and HPNM.
  double CNV3_ft_per_nmi = 6076.1033;
  /// CNV4 (V(79)), km per ft: code 72 = code 68 * CNV4^2.
  double CNV4_km_per_ft = 0.00030480061;

  /// ORB + 0.1 >= 0.5: codes 66-77, 91, 96-100 are computed (EQTNL 2626).
  bool conic_elements() const { return ORB + 0.1 >= 0.5; }
  /// ORB + 0.1 >= 1.5 (and the elements): codes 84-90 are computed (EQTNL 2744).
  bool impact_point() const { return ORB + 0.1 >= 1.5; }
  /// ORB + 0.1 > 2.5: the impact surface is the sphere of radius RAD_ft (EQTNL 2752).
  bool spherical_impact() const { return ORB + 0.1 > 2.5; }
  /// HANM * CNV3 > 0 and the elements: codes 101-103 are computed (EQTNL 2723).
  bool orbit_targeting() const { return conic_elements() && HANM_nmi * CNV3_ft_per_nmi > 0.0; }

  /// True when the settings can be evaluated: every member finite; HTL5_deg >= 0 when
  /// the impact point is on; RAD_ft > 0 when the spherical impact is on; CNV3 > 0.
  /// Otherwise false with the reason in `*error` (when not null).
  bool IsValid(std::string* error) const;

  bool operator==(const OrbitOutputSettings&) const = default;
};

/// The settings of section K (1..15) from $DATA1: ORB(K), HTL5(K), PRIF(K), HANM,
/// HPNM, TRANOM, CNV3, CNV4; `initial_radius_ft` is V(1) (see RAD_ft). The values are
/// taken as given: the overrides the original applies after reading $DATA1 (TRAJC
/// 897-898 raises ORB(7) to 1 when HANM > 0; TRAJA 1249 sets ORB(3) = 2 when $DATA2
/// FLYBCK = 4) belong to whoever applies the rest of TRAJC and TRAJA.
OrbitOutputSettings OrbitOutputSettingsFrom(const model::ParameterSet& data1, int section,
                                            double initial_radius_ft);

/// Where the point lies in its section. The oblate impact iteration starts from
/// +-30 deg (the sign of the latitude) at the start of a section (EQTNL IFLAG = 2,
/// line 2757) and from the previous point's impact latitude, z[84], elsewhere.
enum class OrbitPoint {
  kSectionStart,  ///< the evaluation at the start of a section (IFLAG = 2)
  kStepEnd,       ///< the end of an accepted or judged step (IFLAG = 1)
};

/// How the impact point came out. The original prints a message for the last
/// three and goes on with the values it has (EQTNL 2844-2852); so do we.
enum class ImpactStatus {
  kNotRequested,    ///< ORB(K) < 2: codes 84-90 untouched
  kNoImpact,        ///< e < 0.0001, e > 0.9999, r_a < B or r_p > 0.999 B: 84-90 set to 0
  kComputed,        ///< the spherical impact, or the oblate iteration converged
  kIterationLimit,  ///< oblate: not converged after 11 surface-radius evaluations (FORMAT 1001)
  kInvariant,       ///< oblate: the latitude correction stopped changing (FORMAT 1002)
  kLatitudeLimit,   ///< oblate: the extrapolated latitude passed +-100 deg (FORMAT 1003)
};

/// Stable lower-case name of a status ("computed", "iteration_limit", ...).
std::string_view ImpactStatusName(ImpactStatus status);

/// What one evaluation computed.
struct OrbitOutputOutcome {
  bool elements = false;   ///< 66-77, 91, 96-100 written
  bool targeting = false;  ///< 101-103 written
  ImpactStatus impact = ImpactStatus::kNotRequested;
  /// Surface radii the oblate iteration evaluated (the original's KCYC); 0 when the
  /// impact surface is a sphere (ORB = 3, A - B < 1 ft, or the vehicle on the equator).
  int impact_cycles = 0;
};

/// Fills the orbit output parameters of one accepted point (t_s, y) into *z, which
/// must already hold codes 1-48 and 65 of the same point (EQTNL reads 5, 6, 8, 14,
/// 41, 42 and 65) and, for the oblate impact iteration, the previous point's 84.
/// Codes whose option is off are left as they are (the original never clears Z);
/// the impact block is set to 0 when the impact conditions fail (EQTNL 2894-2895).
///
/// Conic (EQTNL 2629-2655), V_i = z[41], gamma_i = z[42], mu = CK, v_E, v_N the east
/// and north inertial components:
///   h = r sqrt(v_E^2 + v_N^2) (75);  C = V_i^2 - 2 mu / r (68), C CNV4^2 (72);
///   p = h^2 / mu (74);  e = sqrt(1 + p C / mu) (73);  sqrt(mu / r) (69);
///   nu = acos((p / r - 1) / e), 360 - nu when gamma_i < 0 (76);
///   ellipse (C <= -1e-6): a = -mu / C, r_a = a (1 + e) (70),
///   v_a = sqrt(mu (1 - e) / r_a) (71), period 2 pi a sqrt(a / mu) (77).
/// Plane (2656-2705): i = acos(cos(phi) sin(beta_i)) (66); node (67) =
///   lambda -+ acos(cos(beta_i) / sin(i)); argument of perigee u - nu (91) with
///   cos(u) = cos(phi) cos(node - lambda).
/// Apsides (2706-2717): r_p = p / (1 + e) (96); phi_p = asin(sin(i) sin(omega)) (97),
///   -phi_p (98); r_p - R(phi_p) (99); r_a - R(phi_p) (100).
/// Targeting (2723-2737): r_aT = R(phi_p) + HANM CNV3, a_T = R(phi_p) + (HANM + HPNM)
///   CNV3 / 2, e_T = r_aT / a_T - 1, r_T = r_aT (1 - e_T) / (1 + e_T cos(TRANOM)),
///   v_T = sqrt(mu (2 / r_T - 1 / a_T)), gamma_T = +-acos(v_aT r_aT / (v_T r_T));
///   101 = z[8] - (r_T - z[14]), 102 = gamma_i - gamma_T, 103 = V_i - v_T.
/// Impact (2744-2892): nu_I = 360 - acos((p / R_I - 1) / e) (90), 89 = nu_I - nu,
///   latitude (84) and non-rotating longitude (88) by spherical trigonometry from the
///   node, time to impact (87) by Kepler's equation, 85 = 88 - WE * 87; R_I (86) the
///   ellipsoid radius at the impact latitude (ORB = 2, iterated), RAD_ft (ORB = 3), A
///   when the body is a sphere or the vehicle is on the equator.
/// The arcsines and arccosines snap to their end values for arguments at or beyond
/// +-0.9999999 (the original's QARG); angle reductions to 0-360 stop after 11 turns
/// (QUAD). Pure; no allocation.
OrbitOutputOutcome ComputeOrbitOutputs(const MotionConstants& constants,
                                       const OrbitOutputSettings& settings, OrbitPoint point,
                                       const State& y, OutputVector* z);

/// The same, with the point's place in its section read from the output vector: the
/// section start is the point whose section time z[0] is exactly 0 (GtsmModel writes
/// z[0] = t - TS(K) before the orbit outputs; only the section-start evaluation has
/// t = TS(K)). `t_s`, the absolute time of the point, is not read by the original's
/// orbit block; it is there for symmetry with the model's other output routines.
OrbitOutputOutcome ComputeOrbitOutputs(const MotionConstants& constants,
                                       const OrbitOutputSettings& settings, double t_s,
                                       const State& y, OutputVector* z);

}  // namespace sssp::trajectory
