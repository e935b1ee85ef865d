// The Earth model of the trajectory simulation: the surface ellipsoid, the
// zonal (J2-J4) gravity field and the rotation rate, as the original SSSP
// computes them in EQTNL (MSC-13914, lines 2314-2348) from the $DATA1
// constants of manual §4.2.3.1. Every formula, its source and the original's
// quirks are in docs/earth.md.
//
// Units inside: ft, s, rad. Latitudes are geocentric. Every function is pure
// (no state, no allocation), so any number of threads may call them at once.
#pragma once

#include <string>

namespace sssp::earth {

/// The central-body constants of $DATA1 (manual §4.2.3.1, "Constants"), named
/// after the manual's acronyms; member initialisers are the compiled values
/// (the original's DATA statements in MSCC).
struct EarthConstants {
  /// A: equatorial surface radius, semi-major axis of the surface ellipsoid, ft. (V(49))
  double A_ft = 20925741.;
  /// B: polar surface radius, semi-minor axis of the surface ellipsoid, ft. (V(50))
  double B_ft = 20855591.;
  /// CK: gravitational parameter mu of the central body, ft^3/s^2. (V(36))
  double CK_ft3_per_s2 = 1.407654e16;
  /// WE: rotation rate of the central body, deg/s (the manual's unit). (V(37))
  double WE_deg_per_s = 0.0041780746;
  /// D2: second zonal harmonic J2, dimensionless. (V(38))
  double D2 = 1082.30e-6;
  /// D3: third zonal harmonic J3, dimensionless. (V(39))
  double D3 = -2.30e-6;
  /// D4: fourth zonal harmonic J4, dimensionless. (V(40))
  double D4 = -1.80e-6;

  /// True when the constants describe a usable body:
  ///   A_ft, B_ft, CK_ft3_per_s2 finite and > 0;  B_ft <= A_ft (oblate or a sphere);
  ///   WE_deg_per_s, D2, D3, D4 finite (any sign: WE < 0 is retrograde rotation).
  /// Otherwise false, with the reason in `*error` when `error` is not null.
  /// (The original silently replaced B by A when B > A - 1 or B < 1, TRAJA line 1276;
  /// we reject B > A and B <= 0 instead of flying a sphere the user did not ask for.)
  bool IsValid(std::string* error) const;

  bool operator==(const EarthConstants&) const = default;
};

/// |A - B| below which the body is a sphere of radius A, ft (EQTNL line 2315).
inline constexpr double kSphereThreshold_ft = 1.0;

/// Latitude threshold of the original's equator special cases, deg (EQTNL TEST1,
/// lines 2280, 2316, 2331). It is compared with the latitude in degrees.
inline constexpr double kEquatorThreshold_deg = 1.0e-7;

/// |Jn| below which a harmonic counts as zero for the skip of the zonal
/// correction (the same TEST1 constant, EQTNL lines 2325-2327).
inline constexpr double kZeroHarmonicThreshold = 1.0e-7;

/// Radius of the surface ellipsoid at geocentric latitude phi, ft (EQTNL lines 2314-2320):
///   R_s = [cos^2(phi)/A^2 + sin^2(phi)/B^2]^(-1/2)
/// with two special cases, both returning exactly A:
///   * |A - B| < kSphereThreshold_ft (1 ft): a sphere of radius A;
///   * |phi| < kEquatorThreshold_deg (1e-7 deg, strict inequality): the equator.
double SurfaceRadius_ft(const EarthConstants& earth, double geocentric_latitude_rad) noexcept;

/// As above with sin(phi) and cos(phi) already computed (std::sin and std::cos
/// of the same geocentric_latitude_rad): the same value, bit for bit, without
/// the trigonometry (the equations of motion compute them once an evaluation).
double SurfaceRadius_ft(const EarthConstants& earth, double geocentric_latitude_rad,
                        double sin_latitude, double cos_latitude) noexcept;

/// Altitude above the surface ellipsoid measured along the geocentric radius, ft
/// (EQTNL line 2322):  h = r - R_s(phi). Not the geodetic (normal) height.
double Altitude_ft(const EarthConstants& earth, double radius_ft,
                   double geocentric_latitude_rad) noexcept;

/// Gravitational acceleration (no centrifugal part) in the local geocentric
/// frame at radius r, geocentric latitude phi. The vector is
///   g = -radial_ft_per_s2 * e_up + meridional_ft_per_s2 * e_north,
/// e_up along the geocentric radius vector, e_north along increasing latitude:
struct Gravity {
  /// Component toward the centre, ft/s^2: positive DOWN (g_r, Z(15)). mu/r^2 for a point mass.
  double radial_ft_per_s2 = 0.0;
  /// Component along increasing geocentric latitude, ft/s^2: positive NORTH (g_phi, Z(16)).
  /// J2 makes it negative in the northern hemisphere (pull toward the equatorial bulge).
  double meridional_ft_per_s2 = 0.0;
  /// |g| = sqrt(g_r^2 + g_phi^2), ft/s^2 (Z(10)).
  double magnitude_ft_per_s2 = 0.0;
};

/// Zonal gravity through J4 (EQTNL lines 2323-2348), s = sin(phi), mu = CK, a = A:
///   g_r   = (mu/r^2) [1 + sum_{n=2..4} Jn (a/r)^n Pn*(s)],   Pn* = -(n+1) Pn(s):
///           P2* = 1.5 - 4.5 s^2,  P3* = s (6 - 10 s^2),  P4* = -21.875 s^4 + 18.75 s^2 - 1.875
///   g_phi = (mu/r^2) cos(phi) sum_{n=2..4} Jn (a/r)^n Pn'(s),   Pn' = -dPn/ds:
///           P2' = -3 s,  P3' = 1.5 - 7.5 s^2,  P4' = s (7.5 - 17.5 s^2)
/// i.e. g = -grad U for U = -(mu/r) [1 - sum Jn (a/r)^n Pn(sin phi)], with
///   g_r = dU/dr and g_phi = -(1/r) dU/dphi.
/// The original's quirk, kept because the reference results were computed with it:
/// the whole zonal correction (radial part too) is skipped, giving the point mass
/// g_r = mu/r^2, g_phi = 0, when every |Jn| < kZeroHarmonicThreshold (1e-7) OR when
/// |phi| <= kEquatorThreshold_deg (1e-7 deg). Exactly on the equator, g_r is therefore
/// mu/r^2 instead of (mu/r^2)(1 + 1.5 J2 (a/r)^2 - 1.875 J4 (a/r)^4).
Gravity ZonalGravity(const EarthConstants& earth, double radius_ft,
                     double geocentric_latitude_rad) noexcept;

/// As above with sin(phi) and cos(phi) already computed (see SurfaceRadius_ft).
Gravity ZonalGravity(const EarthConstants& earth, double radius_ft, double geocentric_latitude_rad,
                     double sin_latitude, double cos_latitude) noexcept;

/// Rotation rate omega of the central body, rad/s:  omega = WE * pi/180.
/// (The original divides by its input CNV2 = 57.29578 deg/rad; the compiled
/// CNV2 differs from 180/pi by 8.5e-9 relative, see docs/earth.md.)
double RotationRate_rad_per_s(const EarthConstants& earth) noexcept;

/// Eastward speed of a point fixed to the rotating body at radius r, geocentric
/// latitude phi, ft/s:  v_rot = omega r cos(phi). Relative-to-inertial velocity
/// conversions and the centripetal terms omega^2 r cos(phi) of EQTNL use it.
double RotationSpeed_ft_per_s(const EarthConstants& earth, double radius_ft,
                              double geocentric_latitude_rad) noexcept;

}  // namespace sssp::earth
