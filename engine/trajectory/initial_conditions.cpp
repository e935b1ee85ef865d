#include "engine/trajectory/initial_conditions.h"

#include <cmath>
#include <numbers>

#include "engine/math/angles.h"
#include "engine/math/guarded_trig.h"

namespace sssp::trajectory {

using math::kDegPerRad;
using math::kRadPerDeg;
namespace {

// TRAJA takes the sphere A whenever B is not a usable polar radius, and at the
// equator within 5e-5 deg (TRAJA 1436-1440; EQTNL's own threshold is 1e-7 deg).
double InitialSurfaceRadius_ft(const earth::EarthConstants& e, double latitude_deg) {
  if (e.B_ft > e.A_ft || e.B_ft < 1.0 || std::fabs(latitude_deg) < 5e-5) return e.A_ft;
  const double c = std::cos(latitude_deg * kRadPerDeg) / e.A_ft;
  const double s = std::sin(latitude_deg * kRadPerDeg) / e.B_ft;
  return 1.0 / std::sqrt(c * c + s * s);
}

}  // namespace

double CycleAngle_deg(double angle_deg) {
  for (int turns = 0; turns < 24; ++turns) {
    if (angle_deg < 0.0) {
      angle_deg += 360.0;
    } else if (angle_deg >= 360.0) {
      angle_deg -= 360.0;
    } else {
      break;
    }
  }
  return angle_deg;
}

MotionConstants MotionConstantsFrom(const model::ParameterSet& d) {
  MotionConstants c;
  c.earth.A_ft = d.Get<"A">();
  c.earth.B_ft = d.Get<"B">();
  c.earth.CK_ft3_per_s2 = d.Get<"CK">();
  c.earth.WE_deg_per_s = d.Get<"WE">();
  c.earth.D2 = d.Get<"D2">();
  c.earth.D3 = d.Get<"D3">();
  c.earth.D4 = d.Get<"D4">();
  c.G0_ft_per_s2 = d.Get<"G0">();
  c.AGQ_deg = d.Get<"AGQ">();
  c.ATQ_s = d.Get<"ATQ">();
  c.VELQ_ft_per_s = d.Get<"VELQ">();
  return c;
}

std::optional<InitialConditions> ComputeInitialConditions(const model::ParameterSet& d,
                                                          std::string* error) {
  auto fail = [&](std::string message) -> std::optional<InitialConditions> {
    if (error) *error = std::move(message);
    return std::nullopt;
  };
  const earth::EarthConstants earth = MotionConstantsFrom(d).earth;
  InitialConditions ic;
  double azimuth_deg = d.Get<"AZM">();
  double longitude_deg = d.Get<"LNG">();
  // Cycle check of AZM and LNG unless some section asks to keep angles as they are.
  const int sections = static_cast<int>(d.Get<"SEC">());
  bool keep_cycles = false;
  for (int k = 1; k <= sections && k <= 15; ++k) keep_cycles |= d.Get<"PRIF">({k}) > 0.5;
  if (!keep_cycles) {
    azimuth_deg = CycleAngle_deg(azimuth_deg);
    longitude_deg = CycleAngle_deg(longitude_deg);
  }
  const double latitude_deg = d.Get<"LAT">();
  const double surface_ft = InitialSurfaceRadius_ft(earth, latitude_deg);
  double radius_ft = d.Get<"RAD">();
  if (d.Get<"ALTF">() > 0.5) {
    ic.altitude_ft = radius_ft - surface_ft;
  } else {
    ic.altitude_ft = d.Get<"ALT0">();
    radius_ft = ic.altitude_ft + surface_ft;
  }
  if (!(radius_ft > 0.0)) return fail("the initial radius is not positive (RAD, ALT0, ALTF)");

  double velocity = d.Get<"VEL">();
  double gamma_deg = d.Get<"GAM">();
  const double vgai = d.Get<"VGAI">();
  if (vgai >= 0.5) {
    // VEL, GAM and AZM are inertial (VGAI = 1), or AZM is the orbit inclination
    // (VGAI = 2 ascending, 3 descending): convert to the rotating Earth.
    const double cos_lat = std::cos(latitude_deg * kRadPerDeg);
    const double sg = std::sin(gamma_deg * kRadPerDeg), cg = std::cos(gamma_deg * kRadPerDeg);
    double sb = 0.0, cb = 0.0;
    if (vgai < 1.5) {
      sb = std::sin(azimuth_deg * kRadPerDeg);
      cb = std::cos(azimuth_deg * kRadPerDeg);
    } else if (std::fabs(cos_lat) < 1e-6) {
      sb = vgai > 2.5 ? -1.0 : 1.0;
    } else {
      double s = std::cos(azimuth_deg * kRadPerDeg) / cos_lat;  // sin(beta) = cos(i) / cos(phi)
      if (std::fabs(s) > 0.99999) {
        sb = s < 0.0 ? -1.0 : 1.0;
      } else {
        double beta = std::asin(s);
        if (vgai > 2.5) beta = std::numbers::pi - beta;
        if (azimuth_deg < 0.0) beta += 2.0 * std::numbers::pi;
        sb = std::sin(beta);
        cb = std::cos(beta);
      }
    }
    const double omega = earth::RotationRate_rad_per_s(earth);
    const double east = velocity * cg * sb - radius_ft * omega * cos_lat;
    const double north = velocity * cg * cb;
    const double up = velocity * sg;
    const double relative = std::sqrt(east * east + north * north + up * up);
    velocity = relative;
    if (relative >= 1e-6) {
      const double s = up / relative;
      if (std::fabs(s) > 0.99999) {
        gamma_deg = s < 0.0 ? -90.0 : 90.0;
        azimuth_deg = 0.0;
      } else {
        gamma_deg = std::asin(s) * kDegPerRad;
        const double horizontal = relative * std::cos(gamma_deg * kRadPerDeg);
        const double c = horizontal < 1e-6 ? 1.0 : north / horizontal;
        azimuth_deg = std::fabs(c) > 0.99999 ? (c < 0.0 ? 180.0 : 0.0) : std::acos(c) * kDegPerRad;
        if (east < 0.0 && std::fabs(c) <= 0.99999) azimuth_deg = 360.0 - azimuth_deg;
      }
    }
  }
  // The pitch attitude from the angle of attack, or the reverse (PSIF).
  if (d.Get<"PSIF">() > 0.5) {
    ic.pitch_attitude_deg = d.Get<"PSI">();
    ic.alpha_deg = 90.0 - ic.pitch_attitude_deg - gamma_deg;
  } else {
    ic.alpha_deg = d.Get<"ALP">();
    ic.pitch_attitude_deg = 90.0 - ic.alpha_deg - gamma_deg;
  }
  ic.roll_deg = d.Get<"SIG">();
  ic.yaw_deg = d.Get<"LAM">();
  const double weight = d.Get<"WGH">() + d.Get<"PLD">();
  if (!(weight > 0.0)) return fail("the initial weight WGH + PLD is not positive");
  ic.t0_s = d.Get<"T0">();
  ic.state[state::kRadius] = radius_ft;
  ic.state[state::kVelocity] = velocity;
  ic.state[state::kFlightPathAngle] = gamma_deg;
  ic.input_azimuth_deg = azimuth_deg;
  // AZMF 1-4 (5-8): the azimuth of the great circle to target TLAT, TLNG of
  // block AZMF (AZMF - 4), the target moved east by the Earth's turn in the
  // estimated flight time TWE, the short (long) way (TRAJA 1573-1594). The
  // original's long way mirrors the short azimuth (360 - beta) rather than
  // reversing it; kept.
  if (const double azmf = d.Get<"AZMF">(); azmf >= 0.5) {
    const int code = static_cast<int>(azmf + 0.1);
    const int block = code > 4 ? code - 4 : code;
    const double target_lat = d.Get<"TLAT">({block}) * kRadPerDeg;
    const double target_lng =
        (d.Get<"TLNG">({block}) + d.Get<"WE">() * d.Get<"TWE">()) * kRadPerDeg;
    const double lat = latitude_deg * kRadPerDeg, lng = longitude_deg * kRadPerDeg;
    const double lx = std::cos(lat) * std::cos(lng), ly = std::cos(lat) * std::sin(lng);
    const double lz = std::sin(lat);
    const double tx = std::cos(target_lat) * std::cos(target_lng);
    const double ty = std::cos(target_lat) * std::sin(target_lng), tz = std::sin(target_lat);
    const double nx = ly * tz - ty * lz, ny = tx * lz - lx * tz, nz = lx * ty - tx * ly;
    const double norm = std::sqrt(nx * nx + ny * ny + nz * nz);
    if (norm > 1e-12) {  // a target at the launch point defines no direction
      azimuth_deg = math::AcosClamped_deg((nx * std::sin(lng) - ny * std::cos(lng)) / norm);
      const double side = code > 4 ? -1.0 : 1.0;
      if (side * nz < 0.0) azimuth_deg = 360.0 - azimuth_deg;
    }
  }
  ic.state[state::kAzimuth] = azimuth_deg;
  ic.state[state::kLatitude] = latitude_deg;
  ic.state[state::kLongitude] = longitude_deg;
  ic.state[state::kWeight] = weight;
  return ic;
}

}  // namespace sssp::trajectory
