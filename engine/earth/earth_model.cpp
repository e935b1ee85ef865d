// Earth model: ellipsoid radius, zonal gravity, rotation (see earth_model.h and docs/earth.md).
#include "engine/earth/earth_model.h"

#include <cmath>
#include <numbers>
#include <string>
#include <utility>

#include "engine/math/angles.h"

namespace sssp::earth {

using math::kDegPerRad;
using math::kRadPerDeg;
namespace {

bool Fail(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
  return false;
}

bool IsPositiveFinite(double value) { return std::isfinite(value) && value > 0.0; }

// The original compares the latitude in degrees with TEST1, so do we.
double AbsLatitude_deg(double geocentric_latitude_rad) {
  return std::fabs(geocentric_latitude_rad) * kDegPerRad;
}

}  // namespace

bool EarthConstants::IsValid(std::string* error) const {
  if (!IsPositiveFinite(A_ft)) {
    return Fail(error,
                "A (equatorial radius) must be a finite value > 0 ft, got " + std::to_string(A_ft));
  }
  if (!IsPositiveFinite(B_ft)) {
    return Fail(error,
                "B (polar radius) must be a finite value > 0 ft, got " + std::to_string(B_ft));
  }
  if (B_ft > A_ft) {
    return Fail(error, "B (polar radius, " + std::to_string(B_ft) +
                           " ft) must not exceed A (equatorial radius, " + std::to_string(A_ft) +
                           " ft): the surface ellipsoid is oblate or a sphere");
  }
  if (!IsPositiveFinite(CK_ft3_per_s2)) {
    return Fail(error, "CK (gravitational parameter) must be a finite value > 0 ft^3/s^2, got " +
                           std::to_string(CK_ft3_per_s2));
  }
  if (!std::isfinite(WE_deg_per_s)) {
    return Fail(error, "WE (rotation rate) must be finite (deg/s)");
  }
  if (!std::isfinite(D2) || !std::isfinite(D3) || !std::isfinite(D4)) {
    return Fail(error, "D2, D3, D4 (zonal harmonics) must be finite");
  }
  return true;
}

double SurfaceRadius_ft(const EarthConstants& earth, double geocentric_latitude_rad) noexcept {
  return SurfaceRadius_ft(earth, geocentric_latitude_rad, std::sin(geocentric_latitude_rad),
                          std::cos(geocentric_latitude_rad));
}

double SurfaceRadius_ft(const EarthConstants& earth, double geocentric_latitude_rad,
                        double sin_latitude, double cos_latitude) noexcept {
  if (std::fabs(earth.A_ft - earth.B_ft) < kSphereThreshold_ft ||
      AbsLatitude_deg(geocentric_latitude_rad) < kEquatorThreshold_deg) {
    return earth.A_ft;
  }
  const double cos_over_a = cos_latitude / earth.A_ft;
  const double sin_over_b = sin_latitude / earth.B_ft;
  return 1.0 / std::sqrt(cos_over_a * cos_over_a + sin_over_b * sin_over_b);
}

double Altitude_ft(const EarthConstants& earth, double radius_ft,
                   double geocentric_latitude_rad) noexcept {
  return radius_ft - SurfaceRadius_ft(earth, geocentric_latitude_rad);
}

Gravity ZonalGravity(const EarthConstants& earth, double radius_ft,
                     double geocentric_latitude_rad) noexcept {
  return ZonalGravity(earth, radius_ft, geocentric_latitude_rad, std::sin(geocentric_latitude_rad),
                      std::cos(geocentric_latitude_rad));
}

Gravity ZonalGravity(const EarthConstants& earth, double radius_ft, double geocentric_latitude_rad,
                     double sin_latitude, double cos_latitude) noexcept {
  const double point_mass_ft_per_s2 = earth.CK_ft3_per_s2 / (radius_ft * radius_ft);

  const bool any_harmonic = std::fabs(earth.D2) >= kZeroHarmonicThreshold ||
                            std::fabs(earth.D3) >= kZeroHarmonicThreshold ||
                            std::fabs(earth.D4) >= kZeroHarmonicThreshold;
  // The original's skip (kept for the reference results): no harmonics, or on the equator.
  if (!any_harmonic || AbsLatitude_deg(geocentric_latitude_rad) <= kEquatorThreshold_deg) {
    return Gravity{point_mass_ft_per_s2, 0.0, point_mass_ft_per_s2};
  }

  const double s = sin_latitude;
  const double s2 = s * s;
  // Radial factors Pn* = -(n+1) Pn(s).
  const double p2_star = -4.5 * s2 + 1.5;
  const double p3_star = s * (6.0 - 10.0 * s2);
  const double p4_star = -21.875 * s2 * s2 + 18.75 * s2 - 1.875;
  // Meridional factors Pn' = -dPn/ds.
  const double p2_prime = -3.0 * s;
  const double p3_prime = -7.5 * s2 + 1.5;
  const double p4_prime = s * (7.5 - 17.5 * s2);

  const double ratio = earth.A_ft / radius_ft;
  const double ratio2 = ratio * ratio;
  const double ratio3 = ratio2 * ratio;
  const double ratio4 = ratio2 * ratio2;
  const double j2 = earth.D2 * ratio2;
  const double j3 = earth.D3 * ratio3;
  const double j4 = earth.D4 * ratio4;

  const double radial_sum = j2 * p2_star + j3 * p3_star + j4 * p4_star;
  const double meridional_sum = j2 * p2_prime + j3 * p3_prime + j4 * p4_prime;

  Gravity gravity;
  gravity.radial_ft_per_s2 = point_mass_ft_per_s2 * (1.0 + radial_sum);
  gravity.meridional_ft_per_s2 = point_mass_ft_per_s2 * meridional_sum * cos_latitude;
  gravity.magnitude_ft_per_s2 =
      std::sqrt(gravity.radial_ft_per_s2 * gravity.radial_ft_per_s2 +
                gravity.meridional_ft_per_s2 * gravity.meridional_ft_per_s2);
  return gravity;
}

double RotationRate_rad_per_s(const EarthConstants& earth) noexcept {
  return earth.WE_deg_per_s * kRadPerDeg;
}

double RotationSpeed_ft_per_s(const EarthConstants& earth, double radius_ft,
                              double geocentric_latitude_rad) noexcept {
  return RotationRate_rad_per_s(earth) * radius_ft * std::cos(geocentric_latitude_rad);
}

}  // namespace sssp::earth
