// Tests of the Earth model by closed forms and physics: the ellipsoid, the
// point-mass limit, J2-J4 against the numerical gradient of the zonal
// potential, parity in latitude, the original's equator quirk, rotation.
#include "engine/earth/earth_model.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <type_traits>

#include "tests/support/expect_close.h"

namespace sssp::earth {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kRadPerDeg = kPi / 180.0;
constexpr double kEps = std::numeric_limits<double>::epsilon();

static_assert(std::is_trivially_copyable_v<EarthConstants>);
static_assert(std::is_trivially_copyable_v<Gravity>);

// Latitudes that stay clear of the equator skip (|phi| <= 1e-7 deg).
constexpr std::array<double, 16> kLatitudes_deg = {-90.0, -89.5, -75.0, -60.0, -45.0, -33.3,
                                                   -20.0, -5.0,  -0.01, 0.01,  7.5,   28.5,
                                                   45.0,  63.4,  89.5,  90.0};
// From the polar surface to well beyond geostationary.
constexpr std::array<double, 6> kRadiusFactors = {0.99, 1.0, 1.05, 1.5, 3.0, 10.0};

EarthConstants OnlyHarmonics(double j2, double j3, double j4) {
  EarthConstants earth;
  earth.D2 = j2;
  earth.D3 = j3;
  earth.D4 = j4;
  return earth;
}

// Legendre polynomial P_n(x) by Bonnet's recursion (n+1) P_{n+1} = (2n+1) x P_n - n P_{n-1},
// deliberately a different route from the model's expanded polynomials.
double Legendre(int n, double x) {
  double previous = 1.0;  // P_0
  double current = x;     // P_1
  if (n == 0) return previous;
  for (int k = 1; k < n; ++k) {
    const double next = ((2.0 * k + 1.0) * x * current - k * previous) / (k + 1.0);
    previous = current;
    current = next;
  }
  return current;
}

// The zonal part of the potential energy per unit mass, ft^2/s^2:
//   U = -mu/r + U_zonal,  U_zonal = (mu/r) sum_n Jn (a/r)^n Pn(sin phi).
double ZonalPotential_ft2_per_s2(const EarthConstants& earth, double r_ft, double phi_rad) {
  const std::array<double, 3> j = {earth.D2, earth.D3, earth.D4};
  double sum = 0.0;
  for (int n = 2; n <= 4; ++n) {
    sum += j[n - 2] * std::pow(earth.A_ft / r_ft, n) * Legendre(n, std::sin(phi_rad));
  }
  return earth.CK_ft3_per_s2 / r_ft * sum;
}

double FullPotential_ft2_per_s2(const EarthConstants& earth, double r_ft, double phi_rad) {
  return -earth.CK_ft3_per_s2 / r_ft + ZonalPotential_ft2_per_s2(earth, r_ft, phi_rad);
}

// g = -grad U: downward component dU/dr, northward component -(1/r) dU/dphi,
// both by central differences.
template <typename Potential>
Gravity NumericalGravity(Potential potential, double r_ft, double phi_rad, double dr_ft,
                         double dphi_rad) {
  Gravity g;
  g.radial_ft_per_s2 =
      (potential(r_ft + dr_ft, phi_rad) - potential(r_ft - dr_ft, phi_rad)) / (2.0 * dr_ft);
  g.meridional_ft_per_s2 =
      -(potential(r_ft, phi_rad + dphi_rad) - potential(r_ft, phi_rad - dphi_rad)) /
      (2.0 * dphi_rad * r_ft);
  return g;
}

// ---------------------------------------------------------------- constants

TEST(EarthConstantsTest, DefaultsAreTheCompiledValues) {
  const EarthConstants earth;
  EXPECT_EQ(earth.A_ft, 20925741.);
  EXPECT_EQ(earth.B_ft, 20855591.);
  EXPECT_EQ(earth.CK_ft3_per_s2, 1.407654e16);
  EXPECT_EQ(earth.WE_deg_per_s, 0.0041780746);
  EXPECT_EQ(earth.D2, 1082.30e-6);
  EXPECT_EQ(earth.D3, -2.30e-6);
  EXPECT_EQ(earth.D4, -1.80e-6);
  std::string error;
  EXPECT_TRUE(earth.IsValid(&error)) << error;
  EXPECT_TRUE(earth.IsValid(nullptr));
}

TEST(EarthConstantsTest, FlatteningIsTheEarths) {
  // (A - B)/A of the compiled ellipsoid, close to 1/298.3 (the 1960s reference ellipsoids).
  const EarthConstants earth;
  SSSP_EXPECT_CLOSE(earth.A_ft / (earth.A_ft - earth.B_ft), 298.3, 0.05, 0.0);
}

TEST(EarthConstantsTest, AcceptsSphereNonRotatingAndNoHarmonics) {
  EarthConstants earth;
  earth.B_ft = earth.A_ft;
  earth.WE_deg_per_s = 0.0;
  earth.D2 = earth.D3 = earth.D4 = 0.0;
  std::string error;
  EXPECT_TRUE(earth.IsValid(&error)) << error;
  earth.WE_deg_per_s = -0.001;  // retrograde rotation is physics, not an error
  EXPECT_TRUE(earth.IsValid(&error)) << error;
}

TEST(EarthConstantsTest, RejectsPolarRadiusAboveEquatorial) {
  EarthConstants earth;
  earth.B_ft = earth.A_ft + 1.0;
  std::string error;
  EXPECT_FALSE(earth.IsValid(&error));
  EXPECT_NE(error.find("B (polar radius"), std::string::npos) << error;
  EXPECT_FALSE(earth.IsValid(nullptr));
}

TEST(EarthConstantsTest, RejectsNonPositiveAndNonFiniteValues) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  struct Case {
    const char* name;
    double EarthConstants::*field;
    double value;
    const char* expected_in_message;
  };
  const std::array<Case, 13> cases = {{
      {"A zero", &EarthConstants::A_ft, 0.0, "A (equatorial radius)"},
      {"A negative", &EarthConstants::A_ft, -20925741., "A (equatorial radius)"},
      {"A NaN", &EarthConstants::A_ft, nan, "A (equatorial radius)"},
      {"A infinite", &EarthConstants::A_ft, inf, "A (equatorial radius)"},
      {"B zero", &EarthConstants::B_ft, 0.0, "B (polar radius)"},
      {"B negative", &EarthConstants::B_ft, -1.0, "B (polar radius)"},
      {"CK zero", &EarthConstants::CK_ft3_per_s2, 0.0, "CK"},
      {"CK negative", &EarthConstants::CK_ft3_per_s2, -1.407654e16, "CK"},
      {"WE NaN", &EarthConstants::WE_deg_per_s, nan, "WE"},
      {"WE infinite", &EarthConstants::WE_deg_per_s, inf, "WE"},
      {"D2 NaN", &EarthConstants::D2, nan, "D2"},
      {"D3 infinite", &EarthConstants::D3, -inf, "D2, D3, D4"},
      {"D4 NaN", &EarthConstants::D4, nan, "D2, D3, D4"},
  }};
  for (const Case& c : cases) {
    EarthConstants earth;
    earth.*c.field = c.value;
    std::string error;
    EXPECT_FALSE(earth.IsValid(&error)) << c.name;
    EXPECT_NE(error.find(c.expected_in_message), std::string::npos) << c.name << ": " << error;
  }
}

// ---------------------------------------------------------------- surface radius

TEST(SurfaceRadiusTest, EquatorIsAAndPoleIsB) {
  const EarthConstants earth;
  EXPECT_EQ(SurfaceRadius_ft(earth, 0.0), earth.A_ft);
  // cos(pi/2) ~ 6e-17 leaves B to rounding.
  SSSP_EXPECT_CLOSE(SurfaceRadius_ft(earth, kPi / 2.0), earth.B_ft, 0.0, 4.0 * kEps);
  SSSP_EXPECT_CLOSE(SurfaceRadius_ft(earth, -kPi / 2.0), earth.B_ft, 0.0, 4.0 * kEps);
}

TEST(SurfaceRadiusTest, PointLiesOnTheEllipseAndMatchesTheClosedForm) {
  const EarthConstants earth;
  const double a = earth.A_ft;
  const double b = earth.B_ft;
  double previous_ft = a + 1.0;
  for (double lat_deg = 0.0; lat_deg <= 90.0; lat_deg += 2.5) {
    const double phi = lat_deg * kRadPerDeg;
    const double radius = SurfaceRadius_ft(earth, phi);
    // On the meridian ellipse x^2/a^2 + z^2/b^2 = 1 with x = R cos(phi), z = R sin(phi).
    const double x = radius * std::cos(phi);
    const double z = radius * std::sin(phi);
    SSSP_EXPECT_CLOSE(x * x / (a * a) + z * z / (b * b), 1.0, 8.0 * kEps, 0.0) << lat_deg;
    // The same radius written another way: R = a b / sqrt(b^2 cos^2 + a^2 sin^2).
    const double closed_form = a * b / std::hypot(b * std::cos(phi), a * std::sin(phi));
    SSSP_EXPECT_CLOSE(radius, closed_form, 0.0, 4.0 * kEps) << lat_deg;
    // Even in latitude, and decreasing from equator to pole on an oblate body.
    EXPECT_EQ(radius, SurfaceRadius_ft(earth, -phi)) << lat_deg;
    EXPECT_LT(radius, previous_ft) << lat_deg;
    previous_ft = radius;
  }
}

TEST(SurfaceRadiusTest, SphereWhenRadiiDifferByLessThanOneFoot) {
  EarthConstants earth;
  earth.B_ft = earth.A_ft - 0.999;
  for (double lat_deg : kLatitudes_deg) {
    EXPECT_EQ(SurfaceRadius_ft(earth, lat_deg * kRadPerDeg), earth.A_ft) << lat_deg;
  }
  // |A - B| = 1 ft exactly is an ellipsoid (the test is strict).
  earth.B_ft = earth.A_ft - 1.0;
  SSSP_EXPECT_CLOSE(SurfaceRadius_ft(earth, kPi / 2.0), earth.B_ft, 0.0, 4.0 * kEps);
}

TEST(SurfaceRadiusTest, EquatorSpecialCaseBelowOneTenMillionthDegree) {
  const EarthConstants earth;
  EXPECT_EQ(SurfaceRadius_ft(earth, 0.5e-7 * kRadPerDeg), earth.A_ft);
  EXPECT_EQ(SurfaceRadius_ft(earth, -0.5e-7 * kRadPerDeg), earth.A_ft);
  // Just outside, the ellipsoid formula, which differs from A only by ~1e-20 relative.
  SSSP_EXPECT_CLOSE(SurfaceRadius_ft(earth, 2e-7 * kRadPerDeg), earth.A_ft, 0.0, 4.0 * kEps);
}

TEST(AltitudeTest, IsRadiusMinusSurfaceRadius) {
  const EarthConstants earth;
  for (double lat_deg : kLatitudes_deg) {
    const double phi = lat_deg * kRadPerDeg;
    const double surface_ft = SurfaceRadius_ft(earth, phi);
    // r ~ 2e7 ft: the difference is exact to a few ulp of r.
    SSSP_EXPECT_CLOSE(Altitude_ft(earth, surface_ft + 400000.0, phi), 400000.0, 1e-8, 0.0)
        << lat_deg;
    EXPECT_EQ(Altitude_ft(earth, surface_ft, phi), 0.0) << lat_deg;
  }
  // At the pole the altitude of r = A is A - B.
  SSSP_EXPECT_CLOSE(Altitude_ft(earth, earth.A_ft, kPi / 2.0), earth.A_ft - earth.B_ft, 1e-7, 0.0);
}

// ---------------------------------------------------------------- gravity

TEST(ZonalGravityTest, PointMassWhenNoHarmonics) {
  const EarthConstants earth = OnlyHarmonics(0.0, 0.0, 0.0);
  for (double factor : kRadiusFactors) {
    const double r = factor * earth.A_ft;
    for (double lat_deg : kLatitudes_deg) {
      const Gravity g = ZonalGravity(earth, r, lat_deg * kRadPerDeg);
      const double mu_over_r2 = earth.CK_ft3_per_s2 / (r * r);
      SSSP_EXPECT_CLOSE(g.radial_ft_per_s2, mu_over_r2, 0.0, 2.0 * kEps);
      EXPECT_EQ(g.meridional_ft_per_s2, 0.0);
      EXPECT_EQ(g.magnitude_ft_per_s2, g.radial_ft_per_s2);
    }
  }
}

TEST(ZonalGravityTest, RadialIsMinusDUdrAndMeridionalIsMinusGradientNorth) {
  // Each harmonic alone and all together, against central differences of the zonal
  // potential: g_r - mu/r^2 = dU_zonal/dr, g_phi = -(1/r) dU_zonal/dphi.
  const std::array<EarthConstants, 4> bodies = {
      OnlyHarmonics(1082.30e-6, 0.0, 0.0), OnlyHarmonics(0.0, -2.30e-6, 0.0),
      OnlyHarmonics(0.0, 0.0, -1.80e-6), EarthConstants{}};
  for (const EarthConstants& earth : bodies) {
    const auto zonal = [&earth](double r, double phi) {
      return ZonalPotential_ft2_per_s2(earth, r, phi);
    };
    for (double factor : kRadiusFactors) {
      const double r = factor * earth.A_ft;
      const double mu_over_r2 = earth.CK_ft3_per_s2 / (r * r);
      // Size of the zonal terms at this radius, ft/s^2, to scale the absolute tolerance.
      const double zonal_scale = mu_over_r2 * (std::fabs(earth.D2) * std::pow(earth.A_ft / r, 2) +
                                               std::fabs(earth.D3) * std::pow(earth.A_ft / r, 3) +
                                               std::fabs(earth.D4) * std::pow(earth.A_ft / r, 4));
      for (double lat_deg : kLatitudes_deg) {
        const double phi = lat_deg * kRadPerDeg;
        // Steps: truncation ~ (step)^2 ~ 1e-10 relative; rounding ~ eps/1e-5 ~ 2e-11.
        const Gravity expected = NumericalGravity(zonal, r, phi, 1e-5 * r, 1e-5);
        const Gravity g = ZonalGravity(earth, r, phi);
        // g_r carries its zonal part as mu/r^2 (1 + sum): rounding of ~eps mu/r^2 remains.
        SSSP_EXPECT_CLOSE(g.radial_ft_per_s2 - mu_over_r2, expected.radial_ft_per_s2,
                          1e-8 * zonal_scale + 4.0 * kEps * mu_over_r2, 1e-7)
            << "D=" << earth.D2 << "," << earth.D3 << "," << earth.D4 << " r/a=" << factor
            << " lat=" << lat_deg;
        SSSP_EXPECT_CLOSE(g.meridional_ft_per_s2, expected.meridional_ft_per_s2, 1e-8 * zonal_scale,
                          1e-7)
            << "D=" << earth.D2 << "," << earth.D3 << "," << earth.D4 << " r/a=" << factor
            << " lat=" << lat_deg;
        SSSP_EXPECT_CLOSE(g.magnitude_ft_per_s2,
                          std::hypot(g.radial_ft_per_s2, g.meridional_ft_per_s2), 0.0, 2.0 * kEps);
      }
    }
  }
}

TEST(ZonalGravityTest, FullPotentialGradientFixesTheSigns) {
  // The whole potential, point mass included: gravity points down (g_r > 0) and, for J2,
  // toward the equator (g_phi < 0 north, > 0 south).
  const EarthConstants earth;
  const auto full = [&earth](double r, double phi) {
    return FullPotential_ft2_per_s2(earth, r, phi);
  };
  for (double lat_deg : kLatitudes_deg) {
    const double phi = lat_deg * kRadPerDeg;
    const double r = earth.A_ft + 300000.0;
    // dr = 100 ft: truncation ~ 1e-9, rounding ~ eps |U| / dr ~ 1.5e-9 ft/s^2.
    const Gravity expected = NumericalGravity(full, r, phi, 100.0, 1e-5);
    const Gravity g = ZonalGravity(earth, r, phi);
    SSSP_EXPECT_CLOSE(g.radial_ft_per_s2, expected.radial_ft_per_s2, 1e-7, 0.0) << lat_deg;
    SSSP_EXPECT_CLOSE(g.meridional_ft_per_s2, expected.meridional_ft_per_s2, 1e-7, 0.0) << lat_deg;
    EXPECT_GT(g.radial_ft_per_s2, 0.0);
    // Within ~0.1 deg of the equator J3 (g_phi = 1.5 J3 mu/r^2 < 0) outweighs J2.
    if (std::fabs(lat_deg) > 1.0 && std::fabs(lat_deg) < 89.0) {
      EXPECT_EQ(std::signbit(g.meridional_ft_per_s2), lat_deg > 0.0) << lat_deg;
    }
  }
}

TEST(ZonalGravityTest, EvenHarmonicsAreEvenInLatitude) {
  // U even in phi: g_r even, g_phi (a derivative in phi) odd.
  const EarthConstants earth = OnlyHarmonics(1082.30e-6, 0.0, -1.80e-6);
  for (double factor : kRadiusFactors) {
    const double r = factor * earth.A_ft;
    for (double lat_deg : kLatitudes_deg) {
      const Gravity north = ZonalGravity(earth, r, lat_deg * kRadPerDeg);
      const Gravity south = ZonalGravity(earth, r, -lat_deg * kRadPerDeg);
      EXPECT_EQ(north.radial_ft_per_s2, south.radial_ft_per_s2) << lat_deg;
      EXPECT_EQ(north.meridional_ft_per_s2, -south.meridional_ft_per_s2) << lat_deg;
      EXPECT_EQ(north.magnitude_ft_per_s2, south.magnitude_ft_per_s2) << lat_deg;
    }
  }
}

TEST(ZonalGravityTest, ThirdHarmonicIsOddInLatitude) {
  // U_J3 odd in phi: its radial part odd, g_phi even.
  const EarthConstants earth = OnlyHarmonics(0.0, -2.30e-6, 0.0);
  for (double factor : kRadiusFactors) {
    const double r = factor * earth.A_ft;
    const double mu_over_r2 = earth.CK_ft3_per_s2 / (r * r);
    for (double lat_deg : kLatitudes_deg) {
      const Gravity north = ZonalGravity(earth, r, lat_deg * kRadPerDeg);
      const Gravity south = ZonalGravity(earth, r, -lat_deg * kRadPerDeg);
      // Subtracting mu/r^2 (~32) leaves a few ulp of 32 of noise.
      SSSP_EXPECT_CLOSE(north.radial_ft_per_s2 - mu_over_r2, -(south.radial_ft_per_s2 - mu_over_r2),
                        8.0 * kEps * mu_over_r2, 0.0)
          << lat_deg;
      EXPECT_EQ(north.meridional_ft_per_s2, south.meridional_ft_per_s2) << lat_deg;
    }
  }
}

TEST(ZonalGravityTest, PoleHasNoMeridionalComponent) {
  const EarthConstants earth;
  for (double factor : kRadiusFactors) {
    const double r = factor * earth.A_ft;
    const double mu_over_r2 = earth.CK_ft3_per_s2 / (r * r);
    const Gravity g = ZonalGravity(earth, r, kPi / 2.0);
    SSSP_EXPECT_CLOSE(g.meridional_ft_per_s2, 0.0, 1e-15 * mu_over_r2, 0.0);
    // At s = 1: Pn* = -(n+1), so g_r = (mu/r^2)(1 - 3 J2 q^2 - 4 J3 q^3 - 5 J4 q^4), q = a/r.
    const double q = earth.A_ft / r;
    const double closed_form =
        mu_over_r2 * (1.0 - 3.0 * earth.D2 * q * q - 4.0 * earth.D3 * q * q * q -
                      5.0 * earth.D4 * q * q * q * q);
    SSSP_EXPECT_CLOSE(g.radial_ft_per_s2, closed_form, 0.0, 8.0 * kEps);
  }
}

TEST(ZonalGravityTest, SurfaceGravitationAtTheEquatorMatchesWgs84) {
  // Just off the equator (outside the skip). WGS 84 normal gravity at the equator,
  // 9.7803253359 m/s^2, plus the centrifugal part omega^2 a = (7.292115e-5)^2 * 6378137 m
  // is the gravitation 9.8142414 m/s^2 = 32.198955 ft/s^2. Different constants: 2e-5.
  const EarthConstants earth;
  const Gravity g = ZonalGravity(earth, earth.A_ft, 1e-3 * kRadPerDeg);
  SSSP_EXPECT_CLOSE(g.magnitude_ft_per_s2, 9.8142414 / 0.3048, 0.0, 2e-5);
}

// The original's quirk, kept for the reference results: no zonal correction on the equator.
TEST(ZonalGravityTest, QuirkCorrectionSkippedOnTheEquator) {
  const EarthConstants earth;
  for (double factor : kRadiusFactors) {
    const double r = factor * earth.A_ft;
    const double mu_over_r2 = earth.CK_ft3_per_s2 / (r * r);
    for (double lat_deg : {0.0, -0.0, 0.5e-7, -0.5e-7, 0.99e-7}) {
      const Gravity g = ZonalGravity(earth, r, lat_deg * kRadPerDeg);
      EXPECT_EQ(g.radial_ft_per_s2, mu_over_r2) << lat_deg;
      EXPECT_EQ(g.meridional_ft_per_s2, 0.0) << lat_deg;
      EXPECT_EQ(g.magnitude_ft_per_s2, mu_over_r2) << lat_deg;
    }
    // Just outside, the full field: at s ~ 0, g_r = (mu/r^2)(1 + 1.5 J2 q^2 - 1.875 J4 q^4),
    // a jump of ~1.6e-3 relative across 2e-7 deg.
    const double q = earth.A_ft / r;
    const Gravity g = ZonalGravity(earth, r, 2e-7 * kRadPerDeg);
    SSSP_EXPECT_CLOSE(
        g.radial_ft_per_s2,
        mu_over_r2 * (1.0 + 1.5 * earth.D2 * q * q - 1.875 * earth.D4 * q * q * q * q), 0.0, 1e-12);
    // And g_phi there is the J3 term: (mu/r^2) * 1.5 J3 q^3 (J2, J4 terms vanish with s).
    SSSP_EXPECT_CLOSE(g.meridional_ft_per_s2, mu_over_r2 * 1.5 * earth.D3 * q * q * q,
                      1e-7 * mu_over_r2 * earth.D2, 0.0);
  }
}

TEST(ZonalGravityTest, QuirkHarmonicsBelowOneTenMillionthCountAsZero) {
  const double phi = 45.0 * kRadPerDeg;
  const EarthConstants tiny = OnlyHarmonics(0.9e-7, -0.9e-7, 0.9e-7);
  const double r = tiny.A_ft;
  const double mu_over_r2 = tiny.CK_ft3_per_s2 / (r * r);
  const Gravity skipped = ZonalGravity(tiny, r, phi);
  EXPECT_EQ(skipped.radial_ft_per_s2, mu_over_r2);
  EXPECT_EQ(skipped.meridional_ft_per_s2, 0.0);
  // One harmonic at the threshold switches the whole correction on, small ones included.
  const EarthConstants at_threshold = OnlyHarmonics(0.9e-7, 0.0, 1e-7);
  const Gravity applied = ZonalGravity(at_threshold, r, phi);
  EXPECT_NE(applied.radial_ft_per_s2, mu_over_r2);
  EXPECT_LT(applied.meridional_ft_per_s2, 0.0);  // J2 q^2 (-3 s) + J4 (...) at 45 deg
}

TEST(ZonalGravityTest, SphereStillUsesTheHarmonicsReferredToA) {
  // A sphere (|A - B| < 1 ft) changes the surface only, not the field.
  EarthConstants sphere;
  sphere.B_ft = sphere.A_ft;
  const EarthConstants oblate;
  const double phi = 30.0 * kRadPerDeg;
  const Gravity a = ZonalGravity(sphere, 1.2 * sphere.A_ft, phi);
  const Gravity b = ZonalGravity(oblate, 1.2 * oblate.A_ft, phi);
  EXPECT_EQ(a.radial_ft_per_s2, b.radial_ft_per_s2);
  EXPECT_EQ(a.meridional_ft_per_s2, b.meridional_ft_per_s2);
}

// ---------------------------------------------------------------- rotation

TEST(RotationTest, RateIsOneTurnPerSiderealDay) {
  const EarthConstants earth;
  const double omega = RotationRate_rad_per_s(earth);
  SSSP_EXPECT_CLOSE(omega, earth.WE_deg_per_s * kPi / 180.0, 0.0, kEps);
  // Sidereal day 86164.0905 s (IERS); WE gives 86164.091 s.
  SSSP_EXPECT_CLOSE(2.0 * kPi / omega, 86164.0905, 0.01, 0.0);
}

TEST(RotationTest, SurfaceSpeedIsOmegaRCosLatitude) {
  const EarthConstants earth;
  const double omega = RotationRate_rad_per_s(earth);
  // ~1525.9 ft/s at the equator.
  SSSP_EXPECT_CLOSE(RotationSpeed_ft_per_s(earth, earth.A_ft, 0.0), omega * earth.A_ft, 0.0, kEps);
  SSSP_EXPECT_CLOSE(RotationSpeed_ft_per_s(earth, earth.A_ft, 0.0), 1525.9, 0.1, 0.0);
  const double phi = 28.5 * kRadPerDeg;
  SSSP_EXPECT_CLOSE(RotationSpeed_ft_per_s(earth, 2.1e7, phi), omega * 2.1e7 * std::cos(phi), 0.0,
                    2.0 * kEps);
  SSSP_EXPECT_CLOSE(RotationSpeed_ft_per_s(earth, earth.B_ft, kPi / 2.0), 0.0, 1e-9, 0.0);
}

}  // namespace
}  // namespace sssp::earth
