#include "engine/trajectory/orbit_outputs.h"

#include <cmath>
#include <numbers>

#include "engine/earth/earth_model.h"
#include "engine/math/angles.h"
#include "engine/math/guarded_trig.h"

namespace sssp::trajectory {

using math::kDegPerRad;
using math::kRadPerDeg;
namespace {

constexpr double kPi = std::numbers::pi;

// EQTNL's TEST1 and TEST2 (lines 2280-2281); QARG has its own TEST2 of the same value.
constexpr double kTest1 = 1.0e-7;
constexpr double kTest2 = 0.9999999;

// The conic is an ellipse when the energy is at or below this, ft^2/s^2 (EQTNL 2645, 2714).
constexpr double kEllipseEnergy_ft2_per_s2 = -1.0e-6;
// Impact conditions (EQTNL 2746-2748).
constexpr double kMinImpactEccentricity = 0.0001;
constexpr double kMaxImpactEccentricity = 0.9999;
constexpr double kMaxPerigeeOverB = 0.999;
// Oblate iteration (EQTNL 2755, 2827-2843): the cycle cap, the difference of
// successive corrections below which the extrapolation is skipped, the latitude limit.
constexpr int kMaxImpactCycles = 10;
constexpr double kMinCorrectionChange_deg = kTest1;
constexpr double kImpactLatitudeLimit_deg = 100.0;
constexpr double kStartImpactLatitude_deg = 30.0;

// QUAD mode 1: adds or subtracts 360 until 0 <= angle < 360, at most 11 times (the
// original then prints a message and returns the angle as it stands).
double Reduce360_deg(double angle_deg) {
  double y = angle_deg;
  for (int n = 1;; ++n) {
    if (y < 0.0) {
      y += 360.0;
    } else if (y < 360.0) {
      return y;
    } else {
      y -= 360.0;
    }
    if (n > 10) return y;
  }
}

// Ellipsoid radius from cos^2 and sin^2 of the geocentric latitude (one of them
// computed as 1 minus the other, as the original does), without SurfaceRadius_ft's
// special cases (EQTNL 2710-2712, 2759-2762).
double EllipsoidRadius_ft(double a_ft, double b_ft, double cos2, double sin2) {
  return 1.0 / std::sqrt(cos2 / (a_ft * a_ft) + sin2 / (b_ft * b_ft));
}

// What the impact geometry needs of the conic and the vehicle.
struct ImpactFrame {
  double latitude_deg, longitude_deg;  // phi (z[5]) and lambda reduced as EQTNL's Z6
  double cos_latitude;
  double inclination_deg, node_deg, inertial_azimuth_deg;
  double semi_latus_rectum_ft, eccentricity, true_anomaly_deg;
  bool polar;  // |i - 90| < TEST1 or |phi| > 90 - TEST1 (EQTNL 2775, 2854)
};

// The impact point on the conic at radius R (EQTNL 2770-2824): the true anomaly at
// impact, the central angle to it, the latitude, and what the longitude needs.
struct ImpactGeometry {
  double radius_ft = 0.0;
  double true_anomaly_deg = 0.0;   // 90
  double central_angle_deg = 0.0;  // 89
  double latitude_deg = 0.0;       // 84
  // Non-polar: the node the arc is measured to (XPA), the arc from the impact point to
  // it (XDD) and which side of the node the impact lies (XKF3: 0 before it, 1 past it,
  // 2 past it by more than 180 deg).
  double node_ahead_deg = 0.0;
  double arc_to_node_deg = 0.0;
  int side = 0;
  // Polar: |latitude + central angle| along the meridian (AARG1).
  double meridian_arc_deg = 0.0;
};

ImpactGeometry ImpactAt(const ImpactFrame& f, double radius_ft) {
  ImpactGeometry g;
  g.radius_ft = radius_ft;
  g.true_anomaly_deg =
      360.0 - math::AcosSnapped_deg((f.semi_latus_rectum_ft / radius_ft - 1.0) / f.eccentricity);
  g.central_angle_deg = g.true_anomaly_deg - f.true_anomaly_deg;
  if (!f.polar) {
    // The node ahead of the vehicle: descending in the north, ascending in the south.
    double hemisphere = 1.0;
    if (f.latitude_deg < 0.0) {
      hemisphere = -1.0;
      g.node_ahead_deg = f.node_deg;
    } else {
      g.node_ahead_deg = Reduce360_deg(f.node_deg - 180.0);
    }
    double dlon = g.node_ahead_deg - f.longitude_deg;
    if (f.inertial_azimuth_deg >= 180.0) dlon = -dlon;
    dlon = Reduce360_deg(dlon);
    // Arc from the vehicle to that node: the hypotenuse of the right spherical
    // triangle with legs phi and the longitude difference.
    const double to_node = math::AcosSnapped_deg(f.cos_latitude * std::cos(dlon * kRadPerDeg));
    const double remaining = to_node - g.central_angle_deg;
    double sense = 1.0;
    if (remaining >= 0.0) {
      g.arc_to_node_deg = remaining;
      g.side = 0;
    } else if (remaining <= -180.0) {
      g.arc_to_node_deg = -remaining - 180.0;
      g.side = 2;
    } else {
      g.arc_to_node_deg = -remaining;
      g.side = 1;
      sense = -1.0;
    }
    g.latitude_deg =
        math::AsinSnapped_deg(sense * hemisphere * std::sin(f.inclination_deg * kRadPerDeg) *
                              std::sin(g.arc_to_node_deg * kRadPerDeg));
  } else {
    // Along the meridian, north (azimuth 0/360) or south (180).
    double sense = 1.0;
    double arc = f.latitude_deg + g.central_angle_deg;
    if (std::fabs(f.inertial_azimuth_deg - 180.0) < 90.0) {
      sense = -1.0;
      arc = f.latitude_deg - g.central_angle_deg;
    }
    g.meridian_arc_deg = std::fabs(arc);
    if (g.meridian_arc_deg < 90.0) {
      g.latitude_deg = arc;
    } else if (g.meridian_arc_deg >= 270.0) {
      g.latitude_deg = arc - sense * 360.0;
    } else {
      g.latitude_deg = sense * 180.0 - arc;
    }
  }
  return g;
}

// Non-rotating impact longitude (EQTNL 2854-2875) for the latitude finally taken.
double ImpactLongitude_deg(const ImpactFrame& f, const ImpactGeometry& g, double latitude_deg) {
  if (f.polar) {
    if (g.meridian_arc_deg < 90.0 || g.meridian_arc_deg >= 270.0) return f.longitude_deg;
    return Reduce360_deg(f.longitude_deg + 180.0);
  }
  double dlon = math::AcosSnapped_deg(std::cos(g.arc_to_node_deg * kRadPerDeg) /
                                      std::cos(latitude_deg * kRadPerDeg));
  if (g.side == 0) {
    dlon = -dlon;
  } else if (g.side == 2) {
    dlon += 180.0;
  }
  if (f.inertial_azimuth_deg > 180.0) dlon = -dlon;
  return Reduce360_deg(g.node_ahead_deg + dlon);
}

// Eccentric anomaly in [0, 2 pi) of a true anomaly (EQTNL 2877-2886).
double EccentricAnomaly_rad(double true_anomaly_deg, double half_angle_factor) {
  double half = std::atan(half_angle_factor * std::tan(0.5 * true_anomaly_deg * kRadPerDeg));
  if (half < 0.0) half += kPi;
  return 2.0 * half;
}

}  // namespace

bool OrbitOutputSettings::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  if (!std::isfinite(ORB)) return fail("ORB must be finite");
  if (!std::isfinite(HTL5_deg)) return fail("HTL5 must be finite");
  if (impact_point() && HTL5_deg < 0.0) return fail("HTL5 must be >= 0 for the impact point");
  if (!std::isfinite(HANM_nmi) || !std::isfinite(HPNM_nmi) || !std::isfinite(TRANOM_deg)) {
    return fail("HANM, HPNM and TRANOM must be finite");
  }
  if (!std::isfinite(RAD_ft)) return fail("the initial radius must be finite");
  if (spherical_impact() && !(RAD_ft > 0.0)) {
    return fail("ORB = 3 needs a positive initial radius (the impact sphere)");
  }
  if (!(std::isfinite(CNV3_ft_per_nmi) && CNV3_ft_per_nmi > 0.0)) {
    return fail("CNV3 must be finite and > 0");
  }
  if (!std::isfinite(CNV4_km_per_ft)) return fail("CNV4 must be finite");
  return true;
}

OrbitOutputSettings OrbitOutputSettingsFrom(const model::ParameterSet& d, int k,
                                            double initial_radius_ft) {
  OrbitOutputSettings s;
  s.ORB = d.Get<"ORB">({k});
  s.HTL5_deg = d.Get<"HTL5">({k});
  s.keep_angle_cycles = d.Get<"PRIF">({k}) + 0.1 > 0.5;  // Q(65,K) = PRIF(K) + .1
  s.HANM_nmi = d.Get<"HANM">();
  s.HPNM_nmi = d.Get<"HPNM">();
  s.TRANOM_deg = d.Get<"TRANOM">();
  s.RAD_ft = initial_radius_ft;
  s.CNV3_ft_per_nmi = d.Get<"CNV3">();
  s.CNV4_km_per_ft = d.Get<"CNV4">();
  return s;
}

std::string_view ImpactStatusName(ImpactStatus status) {
  switch (status) {
    case ImpactStatus::kNotRequested:
      return "not_requested";
    case ImpactStatus::kNoImpact:
      return "no_impact";
    case ImpactStatus::kComputed:
      return "computed";
    case ImpactStatus::kIterationLimit:
      return "iteration_limit";
    case ImpactStatus::kInvariant:
      return "invariant";
    case ImpactStatus::kLatitudeLimit:
      return "latitude_limit";
  }
  return "unknown";
}

OrbitOutputOutcome ComputeOrbitOutputs(const MotionConstants& constants,
                                       const OrbitOutputSettings& settings, double /*t_s*/,
                                       const State& y, OutputVector* z) {
  const OrbitPoint point = (*z)[0] == 0.0 ? OrbitPoint::kSectionStart : OrbitPoint::kStepEnd;
  return ComputeOrbitOutputs(constants, settings, point, y, z);
}

OrbitOutputOutcome ComputeOrbitOutputs(const MotionConstants& constants,
                                       const OrbitOutputSettings& settings, OrbitPoint point,
                                       const State& y, OutputVector* out) {
  OrbitOutputOutcome outcome;
  if (!settings.conic_elements()) return outcome;
  OutputVector& z = *out;
  const earth::EarthConstants& earth = constants.earth;
  const double mu = earth.CK_ft3_per_s2;
  const double a_ft = earth.A_ft;
  // TRAJA 1276 takes B = A when B > A - 1 ft; EQTNL reads that B.
  const double b_ft = earth.B_ft > a_ft - earth::kSphereThreshold_ft ? a_ft : earth.B_ft;

  const double r = y[state::kRadius];
  const double v = y[state::kVelocity];
  const double gamma = y[state::kFlightPathAngle] * kRadPerDeg;
  const double beta = y[state::kAzimuth] * kRadPerDeg;
  const double phi_deg = y[state::kLatitude];
  const double lambda_deg = y[state::kLongitude];
  const double cos_phi = std::cos(phi_deg * kRadPerDeg);
  const double inertial_speed = z[41];
  const double inertial_gamma_deg = z[42];
  const double inertial_azimuth_deg = z[65];

  // Inertial velocity east and north (EQTNL 2611-2612) and the horizontal part.
  const double v_east =
      r * earth::RotationRate_rad_per_s(earth) * cos_phi + v * std::cos(gamma) * std::sin(beta);
  const double v_north = v * std::cos(gamma) * std::cos(beta);
  const double horizontal = inertial_speed * std::cos(inertial_gamma_deg * kRadPerDeg);
  const bool has_heading = std::fabs(horizontal) >= kTest1;
  // cos(beta_i). Without a horizontal velocity the original reads the value left from
  // its previous call; we take 1 (due north), which makes the argument of latitude phi.
  const double cos_beta_i = has_heading ? v_north / horizontal : 1.0;

  // ---- Conic (EQTNL 2629-2655).
  const double angular_momentum = r * std::sqrt(v_east * v_east + v_north * v_north);
  const double energy = inertial_speed * inertial_speed - 2.0 * mu / r;
  const double p = (angular_momentum / mu) * angular_momentum;
  const double radicand = 1.0 + p * energy / mu;
  double e = 0.0, circular_speed = 0.0, nu_deg = 0.0;
  if (radicand > 0.0) {
    e = std::sqrt(radicand);
    circular_speed = std::sqrt(mu / r);
    nu_deg = math::AcosSnapped_deg((p / r - 1.0) / e);
    if (inertial_gamma_deg < 0.0) nu_deg = 360.0 - nu_deg;
  } else {
    circular_speed = inertial_speed;
  }
  const bool ellipse = energy <= kEllipseEnergy_ft2_per_s2;
  double semi_major = 0.0, apogee_radius = 0.0, apogee_speed = 0.0, period = 0.0;
  if (ellipse) {
    semi_major = -mu / energy;
    apogee_radius = semi_major * (1.0 + e);
    const double apogee_speed2 = mu * (1.0 - e) / apogee_radius;
    if (apogee_speed2 >= kTest1) {
      apogee_speed = std::sqrt(apogee_speed2);
      period = 2.0 * kPi * semi_major * std::sqrt(semi_major / mu);
    }
  }

  // ---- Inclination and nodal longitude (EQTNL 2656-2691).
  double inclination_deg = 0.0, node_deg = 0.0;
  bool reduce_node = true;
  if (!has_heading) {
    // Vertical inertial velocity: the original puts the latitude and the longitude.
    inclination_deg = phi_deg;
    node_deg = lambda_deg;
    reduce_node = false;
  } else if (std::fabs(cos_beta_i) > kTest2) {
    // Due north or south: a polar orbit through the vehicle's meridian.
    inclination_deg = 90.0;
    node_deg = cos_beta_i < 0.0 ? lambda_deg + 180.0 : lambda_deg;
  } else {
    const double cos_i = cos_phi * std::sin(inertial_azimuth_deg * kRadPerDeg);
    if (std::fabs(cos_i) > kTest2) {
      // Equatorial: the node is taken under the vehicle.
      inclination_deg = cos_i < 0.0 ? 180.0 : 0.0;
      node_deg = lambda_deg;
      reduce_node = false;
    } else {
      inclination_deg = std::acos(cos_i) * kDegPerRad;
      const double to_node =
          math::AcosSnapped_deg(cos_beta_i / std::sin(inclination_deg * kRadPerDeg));
      const bool west = (inclination_deg > 90.0) == (phi_deg < 0.0);
      node_deg = west ? lambda_deg - to_node : lambda_deg + to_node;
    }
  }
  if (reduce_node) {
    // One turn either way, 360 itself kept (EQTNL 2674-2675).
    if (node_deg < 0.0) node_deg += 360.0;
    if (node_deg > 360.0) node_deg -= 360.0;
  }

  // ---- Argument of perigee (EQTNL 2692-2705): argument of latitude - true anomaly.
  double perigee_argument_deg = 0.0;
  if (std::fabs(cos_beta_i) > kTest2) {
    perigee_argument_deg = cos_beta_i < 0.0 ? 180.0 - phi_deg - nu_deg : phi_deg - nu_deg;
  } else {
    const double dlon = Reduce360_deg(node_deg - lambda_deg) * kRadPerDeg;
    double u = math::AcosSnapped_deg(cos_phi * std::cos(dlon));
    if (phi_deg >= 0.0) u = 360.0 - u;
    perigee_argument_deg = 360.0 - u - nu_deg;
  }
  if (!settings.keep_angle_cycles) perigee_argument_deg = Reduce360_deg(perigee_argument_deg);

  // ---- Apsides (EQTNL 2706-2717).
  const double perigee_radius = p / (1.0 + e);
  const double sin_perigee_latitude =
      std::sin(inclination_deg * kRadPerDeg) * std::sin(perigee_argument_deg * kRadPerDeg);
  const double perigee_latitude_deg = math::AsinSnapped_deg(sin_perigee_latitude);
  const double sin2_perigee_latitude = sin_perigee_latitude * sin_perigee_latitude;
  const double perigee_surface_radius =
      EllipsoidRadius_ft(a_ft, b_ft, 1.0 - sin2_perigee_latitude, sin2_perigee_latitude);

  z[66] = inclination_deg;
  z[67] = node_deg;
  z[68] = energy;
  z[69] = circular_speed;
  z[70] = ellipse ? apogee_radius : 0.0;
  z[71] = apogee_speed;
  z[72] = energy * settings.CNV4_km_per_ft * settings.CNV4_km_per_ft;
  z[73] = e;
  z[74] = p;
  z[75] = angular_momentum;
  z[76] = nu_deg;
  z[77] = period;
  z[91] = perigee_argument_deg;
  z[96] = perigee_radius;
  z[97] = perigee_latitude_deg;
  z[98] = -perigee_latitude_deg;
  z[99] = perigee_radius - perigee_surface_radius;
  z[100] = ellipse ? apogee_radius - perigee_surface_radius : 0.0;
  outcome.elements = true;

  // ---- Orbit targeting (EQTNL 2723-2737; the target from TRAJC 905-909).
  if (settings.orbit_targeting()) {
    const double target_apogee_altitude = settings.HANM_nmi * settings.CNV3_ft_per_nmi;
    const double target_perigee_altitude = settings.HPNM_nmi * settings.CNV3_ft_per_nmi;
    const double tranom = settings.TRANOM_deg * kRadPerDeg;
    const double target_apogee = perigee_surface_radius + target_apogee_altitude;
    const double target_semi_major =
        perigee_surface_radius + 0.5 * (target_apogee_altitude + target_perigee_altitude);
    const double target_e = target_apogee / target_semi_major - 1.0;
    const double target_radius =
        target_apogee * (1.0 - target_e) / (1.0 + target_e * std::cos(tranom));
    const double sqrt_mu = std::sqrt(mu);
    const double target_speed = sqrt_mu * std::sqrt(2.0 / target_radius - 1.0 / target_semi_major);
    const double target_apogee_speed =
        sqrt_mu * std::sqrt(2.0 / target_apogee - 1.0 / target_semi_major);
    // The original's ACOS is unguarded; at an apsis rounding can put the ratio a few
    // ulps past 1, which we clamp.
    const double ratio = target_apogee_speed * target_apogee / target_speed / target_radius;
    double target_gamma_deg = std::acos(std::fmax(-1.0, std::fmin(1.0, ratio))) * kDegPerRad;
    if (std::sin(tranom) < 0.0) target_gamma_deg = -target_gamma_deg;
    z[101] = z[8] - (target_radius - z[14]);
    z[102] = inertial_gamma_deg - target_gamma_deg;
    z[103] = inertial_speed - target_speed;
    outcome.targeting = true;
  }

  // ---- Instantaneous impact point (EQTNL 2744-2895).
  if (!settings.impact_point()) return outcome;
  const bool intersects =
      !(e < kMinImpactEccentricity || e > kMaxImpactEccentricity || z[70] < b_ft) &&
      !(semi_major * (1.0 - e) > kMaxPerigeeOverB * b_ft);
  if (!intersects) {
    for (int code = 84; code <= 90; ++code) z[code] = 0.0;
    outcome.impact = ImpactStatus::kNoImpact;
    return outcome;
  }
  ImpactFrame frame;
  frame.latitude_deg = phi_deg;
  frame.longitude_deg = settings.keep_angle_cycles ? Reduce360_deg(lambda_deg) : lambda_deg;
  frame.cos_latitude = cos_phi;
  frame.inclination_deg = inclination_deg;
  frame.node_deg = node_deg;
  frame.inertial_azimuth_deg = inertial_azimuth_deg;
  frame.semi_latus_rectum_ft = p;
  frame.eccentricity = e;
  frame.true_anomaly_deg = nu_deg;
  frame.polar = std::fabs(inclination_deg - 90.0) < kTest1 || std::fabs(phi_deg) > 90.0 - kTest1;
  // EQTNL's ISURF (2315-2321): the ellipsoid is in use unless the body is a sphere or
  // the vehicle is on the equator; without it the impact surface is the sphere A.
  const bool ellipsoid = !(std::fabs(a_ft - b_ft) < earth::kSphereThreshold_ft ||
                           std::fabs(phi_deg) < earth::kEquatorThreshold_deg);

  ImpactGeometry g;
  double latitude_deg = 0.0;
  outcome.impact = ImpactStatus::kComputed;
  if (!ellipsoid || settings.spherical_impact()) {
    g = ImpactAt(frame, ellipsoid ? settings.RAD_ft : a_ft);
    latitude_deg = g.latitude_deg;
  } else {
    // Fixed-point steps on the latitude, then an extrapolation from the last two
    // corrections (EQTNL 2753-2764, 2825-2843). `assumed` is the latitude the last correction is
    // measured from; `latitude` the one the next surface radius is taken at.
    latitude_deg = point == OrbitPoint::kSectionStart
                       ? (phi_deg < 0.0 ? -kStartImpactLatitude_deg : kStartImpactLatitude_deg)
                       : z[84];
    double assumed_deg = latitude_deg;
    double previous_correction_deg = 0.0;
    bool retried = false;
    int cycles = 0;
    for (;;) {
      const double c = std::cos(latitude_deg * kRadPerDeg);
      const double radius = EllipsoidRadius_ft(a_ft, b_ft, c * c, 1.0 - c * c);
      ++cycles;
      g = ImpactAt(frame, radius);
      latitude_deg = g.latitude_deg;
      const double correction_deg = latitude_deg - assumed_deg;
      if (std::fabs(correction_deg) <= settings.HTL5_deg) break;
      if (cycles > kMaxImpactCycles) {
        outcome.impact = ImpactStatus::kIterationLimit;
        break;
      }
      if (cycles > 2) {
        const double change = correction_deg - previous_correction_deg;
        if (std::fabs(change) >= kMinCorrectionChange_deg) {
          const double extrapolated = latitude_deg - correction_deg * correction_deg / change;
          assumed_deg = latitude_deg;
          previous_correction_deg = correction_deg;
          latitude_deg = extrapolated;
          if (std::fabs(latitude_deg) > kImpactLatitudeLimit_deg) {
            outcome.impact = ImpactStatus::kLatitudeLimit;
            break;
          }
          continue;
        }
        if (retried) {
          outcome.impact = ImpactStatus::kInvariant;
          break;
        }
        retried = true;
      }
      assumed_deg = latitude_deg;
      previous_correction_deg = correction_deg;
    }
    outcome.impact_cycles = cycles;
  }

  const double longitude_deg = ImpactLongitude_deg(frame, g, latitude_deg);
  const double half_angle_factor = std::sqrt((1.0 - e) / (1.0 + e));
  const double e_now = EccentricAnomaly_rad(nu_deg, half_angle_factor);
  const double e_impact = EccentricAnomaly_rad(g.true_anomaly_deg, half_angle_factor);
  const double time_to_impact =
      0.5 * (e_impact - e_now - e * (std::sin(e_impact) - std::sin(e_now))) * period / kPi;
  z[84] = latitude_deg;
  z[85] = Reduce360_deg(longitude_deg - earth.WE_deg_per_s * time_to_impact);
  z[86] = g.radius_ft;
  z[87] = time_to_impact;
  z[88] = longitude_deg;
  z[89] = g.central_angle_deg;
  z[90] = g.true_anomaly_deg;
  return outcome;
}

}  // namespace sssp::trajectory
