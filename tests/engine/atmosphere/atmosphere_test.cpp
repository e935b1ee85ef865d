#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "engine/atmosphere/atmosphere_table.h"
#include "engine/model/case_input.h"
#include "tests/support/expect_close.h"

namespace sssp::atmosphere {
namespace {

// Machine epsilon bounds the rounding of one linear interpolation (a few
// operations on values of the size of the table entries).
constexpr double kInterpolationRelTol = 8 * std::numeric_limits<double>::epsilon();

AtmosphereTable DefaultTable() {
  std::string error;
  std::optional<AtmosphereTable> table =
      AtmosphereTable::FromTrajectoryInput(model::ParameterSet(model::Block::kData1), &error);
  if (!table) ADD_FAILURE() << error;
  return table.value();
}

TEST(AtmosphereTable, DefaultIsThePatrickReferenceAtmosphere) {
  const AtmosphereTable table = DefaultTable();
  EXPECT_EQ(table.point_count(), 193);
  EXPECT_EQ(table.min_altitude_ft(), -3.0e7);  // sentinel below the surface
  EXPECT_EQ(table.max_altitude_ft(), 5.0e9);   // sentinel far above the atmosphere
  EXPECT_EQ(table.ceiling_ft(), 300000.0);     // ALTQ
}

TEST(AtmosphereTable, ReproducesItsOwnPointsExactly) {
  const AtmosphereTable table = DefaultTable();
  int hint = 0;
  for (int i = 0; i < table.point_count(); ++i) {
    const auto k = static_cast<size_t>(i);
    const double h = table.altitudes_ft()[k];
    if (h >= table.ceiling_ft()) continue;  // no atmosphere above ALTQ by definition
    for (int* h_ptr : {&hint, static_cast<int*>(nullptr)}) {
      const AtmosphereSample s = table.Sample(h, h_ptr);
      ASSERT_EQ(s.status, AtmosphereStatus::kInTable) << "ALT(" << i + 1 << ")";
      EXPECT_EQ(s.pressure_psia, table.pressures_psia()[k]) << "ALT(" << i + 1 << ")";
      EXPECT_EQ(s.speed_of_sound_ft_per_s, table.speeds_of_sound_ft_per_s()[k]);
    }
  }
}

TEST(AtmosphereTable, ReproducesEveryPointWithoutCeiling) {
  const AtmosphereTable d = DefaultTable();
  const AtmosphereTable table(d.altitudes_ft(), d.pressures_psia(), d.speeds_of_sound_ft_per_s());
  for (int i = 0; i < table.point_count(); ++i) {
    const auto k = static_cast<size_t>(i);
    const AtmosphereSample s = table.Sample(table.altitudes_ft()[k], nullptr);
    ASSERT_TRUE(s.in_table());
    EXPECT_EQ(s.pressure_psia, table.pressures_psia()[k]);
    EXPECT_EQ(s.speed_of_sound_ft_per_s, table.speeds_of_sound_ft_per_s()[k]);
  }
}

TEST(AtmosphereTable, InterpolatesLinearlyBetweenPoints) {
  const AtmosphereTable table = DefaultTable();
  const auto alt = table.altitudes_ft();
  const auto prs = table.pressures_psia();
  const auto vls = table.speeds_of_sound_ft_per_s();
  int hint = 0;
  for (size_t k = 0; k + 1 < alt.size(); ++k) {
    for (double t : {0.25, 0.5, 0.75}) {
      const double h = alt[k] + t * (alt[k + 1] - alt[k]);
      if (h >= table.ceiling_ft()) continue;
      const double t_exact = (h - alt[k]) / (alt[k + 1] - alt[k]);
      const AtmosphereSample s = table.Sample(h, &hint);
      ASSERT_TRUE(s.in_table()) << h;
      SSSP_EXPECT_CLOSE(s.pressure_psia, prs[k] + t_exact * (prs[k + 1] - prs[k]), 1e-300,
                        kInterpolationRelTol);
      SSSP_EXPECT_CLOSE(s.speed_of_sound_ft_per_s, vls[k] + t_exact * (vls[k + 1] - vls[k]), 0.0,
                        kInterpolationRelTol);
    }
  }
  // Linear, not logarithmic, in pressure: midway between 0 and 1000 ft.
  const AtmosphereSample mid = table.Sample(500.0, nullptr);
  SSSP_EXPECT_CLOSE(mid.pressure_psia, 0.5 * (14.751 + 14.244), 0.0, kInterpolationRelTol);
  SSSP_EXPECT_CLOSE(mid.speed_of_sound_ft_per_s, 0.5 * (1138.0 + 1133.7), 0.0,
                    kInterpolationRelTol);
}

TEST(AtmosphereTable, SeaLevelValuesAndDensity) {
  const AtmosphereSample s = DefaultTable().Sample(0.0, nullptr);
  ASSERT_TRUE(s.in_table());
  EXPECT_EQ(s.pressure_psia, 14.751);
  EXPECT_EQ(s.speed_of_sound_ft_per_s, 1138.0);
  // rho = 1.4 * 144 p / a^2 = 0.0022963 slug/ft^3: the Patrick sea level is
  // warm (a = 1138 ft/s, T = a^2 / (1.4 R) = 539 R = 299 K), so about 3.4%
  // below the 1976 US standard 0.0023769 slug/ft^3 (a = 1116.45 ft/s).
  SSSP_EXPECT_CLOSE(s.density_slug_per_ft3, 1.4 * 144.0 * 14.751 / (1138.0 * 1138.0), 0.0, 1e-15);
  SSSP_EXPECT_CLOSE(s.density_slug_per_ft3, 0.0022963, 0.0, 1e-4);
  SSSP_EXPECT_CLOSE(s.density_slug_per_ft3, 0.0023769, 0.0, 0.04);  // physics sanity
  // Perfect gas: rho = p / (R T) with R = 1716.49 ft lbf / (slug R) and T from a.
  const double gas_constant = 1716.49;
  const double temperature_r = 1138.0 * 1138.0 / (1.4 * gas_constant);
  SSSP_EXPECT_CLOSE(s.density_slug_per_ft3, 144.0 * 14.751 / (gas_constant * temperature_r), 0.0,
                    1e-12);
}

TEST(AtmosphereTable, StoredPressureNeverIncreasesAboveTheSurface) {
  const AtmosphereTable table = DefaultTable();
  const auto alt = table.altitudes_ft();
  const auto prs = table.pressures_psia();
  // Row 1 (-3e7 ft, 14.75055 psia) is a sentinel that extends the sea-level
  // values below the surface; from row 2 (0 ft) on pressure falls, reaching 0
  // at 2,300,000 ft.
  EXPECT_LT(prs[0], prs[1]);
  for (size_t k = 2; k < prs.size(); ++k) {
    EXPECT_LE(prs[k], prs[k - 1]) << "PRS(" << k + 1 << ") at " << alt[k] << " ft";
    if (prs[k - 1] > 0.0) {
      EXPECT_LT(prs[k], prs[k - 1]) << "PRS(" << k + 1 << ")";
    }
  }
  // Densities of the interpolated table also fall with altitude up to ALTQ.
  double previous = std::numeric_limits<double>::infinity();
  int hint = 0;
  for (double h = 0.0; h < 300000.0; h += 250.0) {
    const AtmosphereSample s = table.Sample(h, &hint);
    EXPECT_LT(s.density_slug_per_ft3, previous) << h;
    previous = s.density_slug_per_ft3;
  }
}

TEST(AtmosphereTable, OutOfRangeAndNoAtmosphere) {
  const double alt[] = {0.0, 100000.0};
  const double prs[] = {14.7, 0.16};
  const double vls[] = {1116.0, 968.0};
  const AtmosphereTable table(alt, prs, vls, 300000.0);
  int hint = 0;
  for (double h : {-1.0, 100000.5, std::nan(""), -std::numeric_limits<double>::infinity()}) {
    const AtmosphereSample s = table.Sample(h, &hint);
    EXPECT_EQ(s.status, AtmosphereStatus::kOutOfRange) << h;
    EXPECT_TRUE(s.out_of_range());
    EXPECT_EQ(s.pressure_psia, 0.0);
    EXPECT_EQ(s.speed_of_sound_ft_per_s, 0.0);
    EXPECT_EQ(s.density_slug_per_ft3, 0.0);
  }
  EXPECT_EQ(hint, 0);  // not updated by a failed look-up
  EXPECT_EQ(table.OutOfRangeMessage(-1.0),
            "atmosphere table argument out of range: altitude -1 ft is outside ALT(1) = 0 ft .. "
            "ALT(2) = 100000 ft");
  // At and above ALTQ there is no atmosphere: not an error.
  for (double h : {300000.0, 1.0e6}) {
    const AtmosphereSample s = table.Sample(h, &hint);
    EXPECT_EQ(s.status, AtmosphereStatus::kNoAtmosphere) << h;
    EXPECT_FALSE(s.out_of_range());
    EXPECT_EQ(s.pressure_psia, 0.0);
    EXPECT_EQ(s.speed_of_sound_ft_per_s, 0.0);
  }
  // The stored table reaches -3e7 ft and 5e9 ft; below the first sentinel is out of range.
  const AtmosphereTable patrick = DefaultTable();
  EXPECT_TRUE(patrick.Sample(-3.0e7 - 1.0, nullptr).out_of_range());
  EXPECT_TRUE(patrick.Sample(-1.0e4, nullptr).in_table());
  EXPECT_EQ(patrick.Sample(3.0e5, nullptr).status, AtmosphereStatus::kNoAtmosphere);
}

TEST(AtmosphereTable, BracketHintGivesTheColdSearchAnswer) {
  const AtmosphereTable d = DefaultTable();
  // Without a ceiling so the whole table, sentinels included, is exercised.
  const AtmosphereTable table(d.altitudes_ft(), d.pressures_psia(), d.speeds_of_sound_ft_per_s());
  std::mt19937_64 rng(19630101);
  std::uniform_real_distribution<double> anywhere(-3.0e7, 5.0e9);
  std::uniform_real_distribution<double> ascent(-1000.0, 2.5e6);
  std::uniform_int_distribution<int> any_hint(-50, 300);
  std::normal_distribution<double> step_ft(0.0, 3000.0);
  int hint = 0;
  double h_walk = 0.0;
  for (int n = 0; n < 20000; ++n) {
    double h;
    switch (n % 4) {
      case 0:
        h = anywhere(rng);
        break;
      case 1:
        h = ascent(rng);
        break;
      case 2:
        h = table.altitudes_ft()[static_cast<size_t>(n / 4 % table.point_count())];
        break;
      default:
        h_walk = std::clamp(h_walk + step_ft(rng), 0.0, 2.5e6);
        h = h_walk;
        break;
    }
    if (n % 97 == 0) hint = any_hint(rng);  // stale or nonsense hints are harmless
    const AtmosphereSample warm = table.Sample(h, &hint);
    const AtmosphereSample cold = table.Sample(h, nullptr);
    ASSERT_EQ(warm.status, cold.status) << h;
    ASSERT_EQ(warm.pressure_psia, cold.pressure_psia) << h;
    ASSERT_EQ(warm.speed_of_sound_ft_per_s, cold.speed_of_sound_ft_per_s) << h;
    ASSERT_EQ(warm.density_slug_per_ft3, cold.density_slug_per_ft3) << h;
    ASSERT_GE(hint, 0);
    ASSERT_LE(hint, table.point_count() - 2);
    ASSERT_LE(table.altitudes_ft()[static_cast<size_t>(hint)], h);
    ASSERT_LE(h, table.altitudes_ft()[static_cast<size_t>(hint) + 1]);
  }
}

TEST(AirData, DynamicPressureIsSevenTenthsPMachSquaredInPsf) {
  const AtmosphereSample s = DefaultTable().Sample(0.0, nullptr);
  const double mach = MachNumber(1138.0, s.speed_of_sound_ft_per_s);
  EXPECT_EQ(mach, 1.0);
  SSSP_EXPECT_CLOSE(DynamicPressure_psf(s.pressure_psia, mach), 1486.9, 0.01, 0.0);
  SSSP_EXPECT_CLOSE(DynamicPressure_psf(s.pressure_psia, mach), 0.7 * 144.0 * 14.751, 0.0, 1e-15);
  // Equal to 0.5 rho V^2 with rho = 1.4 (144 p) / a^2.
  const AtmosphereSample h = DefaultTable().Sample(40000.0, nullptr);
  const double v = 2400.0;
  SSSP_EXPECT_CLOSE(DynamicPressure_psf(h.pressure_psia, MachNumber(v, h.speed_of_sound_ft_per_s)),
                    0.5 * h.density_slug_per_ft3 * v * v, 0.0, 1e-13);
  EXPECT_EQ(MachNumber(7000.0, 0.0), 0.0);  // no atmosphere: M = 0 as the original
  EXPECT_EQ(DynamicPressure_psf(0.0, 0.0), 0.0);
}

TEST(AirData, LogDynamicPressureAndItsFallback) {
  EXPECT_EQ(LogDynamicPressure(1000.0, 50000.0, 3000.0), 3.0);
  SSSP_EXPECT_CLOSE(LogDynamicPressure(0.0011, 2.0e5, 1.0e4), std::log10(0.0011), 0.0, 1e-15);
  // q <= 0.001 psf: fictitious q = 9.6 10^(-|h - 260000| / 51000) ((V + 1) / 25800)^2.
  SSSP_EXPECT_CLOSE(LogDynamicPressure(0.0, 260000.0, 25799.0), std::log10(9.6), 1e-14, 0.0);
  const double fictitious =
      9.6 * std::pow(10.0, -40000.0 / 51000.0) * std::pow(7001.0 / 25800.0, 2);
  SSSP_EXPECT_CLOSE(LogDynamicPressure(0.001, 300000.0, 7000.0), std::log10(fictitious), 1e-13,
                    0.0);
  SSSP_EXPECT_CLOSE(LogDynamicPressure(0.0, 220000.0, 7000.0),
                    LogDynamicPressure(0.0, 300000.0, 7000.0), 1e-13, 0.0);  // symmetric
  // Defined everywhere above the atmosphere (orbit, deep space, on the pad at V = 0).
  for (double h : {3.0e5, 1.0e6, 1.0e8, 5.0e9}) {
    for (double v : {0.0, 1.0, 25000.0, 1.0e5}) {
      EXPECT_TRUE(std::isfinite(LogDynamicPressure(0.0, h, v))) << h << " " << v;
    }
  }
  EXPECT_TRUE(std::isfinite(LogDynamicPressure(0.0, 1.0e6, -1.0)));
  // Continuous and decreasing in altitude above 260,000 ft: a decade per 51,000 ft.
  SSSP_EXPECT_CLOSE(
      LogDynamicPressure(0.0, 311000.0, 9000.0) - LogDynamicPressure(0.0, 362000.0, 9000.0), 1.0,
      1e-12, 0.0);
  // Continuous-ish across ALTQ: for the stored table the real log10 q just
  // below 300,000 ft and the fictitious one just above agree within 0.02
  // decade at every speed (both scale as V^2).
  const AtmosphereTable table = DefaultTable();
  const AtmosphereSample below = table.Sample(299999.0, nullptr);
  ASSERT_TRUE(below.in_table());
  for (double v : {3000.0, 8000.0, 15000.0, 25000.0}) {
    const double q =
        DynamicPressure_psf(below.pressure_psia, MachNumber(v, below.speed_of_sound_ft_per_s));
    const double above = table.Sample(300001.0, nullptr).pressure_psia;  // no atmosphere: 0
    SSSP_EXPECT_CLOSE(LogDynamicPressure(DynamicPressure_psf(above, 0.0), 300001.0, v),
                      LogDynamicPressure(q, 299999.0, v), 0.02, 0.0);
  }
}

TEST(AtmosphereTable, UserTableOfTwoPoints) {
  const std::vector<double> alt = {-1000.0, 200000.0};
  const std::vector<double> prs = {15.0, 0.0};
  const std::vector<double> vls = {1120.0, 980.0};
  std::string error;
  const std::optional<AtmosphereTable> table =
      AtmosphereTable::Create(alt, prs, vls, 2, &error, 300000.0);
  ASSERT_TRUE(table) << error;
  const AtmosphereSample s = table->Sample(99500.0, nullptr);
  ASSERT_TRUE(s.in_table());
  SSSP_EXPECT_CLOSE(s.pressure_psia, 7.5, 0.0, kInterpolationRelTol);
  SSSP_EXPECT_CLOSE(s.speed_of_sound_ft_per_s, 1050.0, 0.0, kInterpolationRelTol);
  EXPECT_EQ(table->Sample(200000.0, nullptr).pressure_psia, 0.0);
  EXPECT_TRUE(table->Sample(200001.0, nullptr).out_of_range());  // below ALTQ, above the table

  // The same through $DATA1: XKA0 = 2 uses ALT(1..2), whatever follows.
  model::ParameterSet data1(model::Block::kData1);
  for (int i = 0; i < 2; ++i) {
    data1.Set("ALT", {i + 1}, alt[static_cast<size_t>(i)]);
    data1.Set("PRS", {i + 1}, prs[static_cast<size_t>(i)]);
    data1.Set("VLS", {i + 1}, vls[static_cast<size_t>(i)]);
  }
  data1.Set("XKA0", {}, 2.0);
  data1.Set("ALTQ", {}, 250000.0);
  const std::optional<AtmosphereTable> from_input =
      AtmosphereTable::FromTrajectoryInput(data1, &error);
  ASSERT_TRUE(from_input) << error;
  EXPECT_EQ(from_input->point_count(), 2);
  EXPECT_EQ(from_input->ceiling_ft(), 250000.0);
  EXPECT_EQ(from_input->Sample(99500.0, nullptr).pressure_psia, s.pressure_psia);
}

TEST(AtmosphereTable, RejectsInvalidTables) {
  std::string error;
  const std::vector<double> prs = {14.7, 10.0, 5.0};
  const std::vector<double> vls = {1116.0, 1100.0, 1080.0};
  // Not increasing: equal and decreasing altitudes.
  for (const std::vector<double>& alt :
       {std::vector<double>{0.0, 1000.0, 1000.0}, std::vector<double>{0.0, 2000.0, 1000.0}}) {
    EXPECT_FALSE(AtmosphereTable::Create(alt, prs, vls, 3, &error));
    EXPECT_NE(error.find("ALT(3)"), std::string::npos) << error;
    EXPECT_NE(error.find("strictly increasing"), std::string::npos) << error;
    EXPECT_THROW(AtmosphereTable(alt, prs, vls), std::invalid_argument);
  }
  const std::vector<double> alt = {0.0, 1000.0, 2000.0};
  EXPECT_TRUE(AtmosphereTable::Create(alt, prs, vls, 3, nullptr));
  // The first two points alone are valid even if a later one is not.
  const std::vector<double> bad_tail = {0.0, 1000.0, -5.0};
  EXPECT_TRUE(AtmosphereTable::Create(bad_tail, prs, vls, 2, nullptr));
  // Point counts.
  EXPECT_FALSE(AtmosphereTable::Create(alt, prs, vls, 1, &error));
  EXPECT_NE(error.find("XKA0"), std::string::npos) << error;
  EXPECT_FALSE(AtmosphereTable::Create(alt, prs, vls, 4, &error));
  EXPECT_FALSE(AtmosphereTable::Create(std::vector<double>(201, 0.0), std::vector<double>(201, 1.0),
                                       std::vector<double>(201, 1.0), 201, &error));
  // Values.
  EXPECT_FALSE(AtmosphereTable::Create(alt, std::vector<double>{14.7, -1.0, 0.0}, vls, 3, &error));
  EXPECT_NE(error.find("PRS(2)"), std::string::npos) << error;
  EXPECT_FALSE(AtmosphereTable::Create(alt, prs, std::vector<double>{1116.0, 0.0, 1.0}, 3, &error));
  EXPECT_NE(error.find("VLS(2)"), std::string::npos) << error;
  EXPECT_FALSE(
      AtmosphereTable::Create(std::vector<double>{0.0, std::nan(""), 3.0}, prs, vls, 3, &error));
  EXPECT_FALSE(AtmosphereTable::Create(alt, prs, vls, 3, &error, std::nan("")));
  // Through $DATA1.
  model::ParameterSet data1(model::Block::kData1);
  data1.Set("ALT", {5}, data1.Get("ALT", {4}));
  EXPECT_FALSE(AtmosphereTable::FromTrajectoryInput(data1, &error));
  EXPECT_NE(error.find("ALT(5)"), std::string::npos) << error;
  data1 = model::ParameterSet(model::Block::kData1);
  data1.Set("XKA0", {}, 192.5);
  EXPECT_FALSE(AtmosphereTable::FromTrajectoryInput(data1, &error));
  EXPECT_NE(error.find("whole number"), std::string::npos) << error;
  data1.Set("XKA0", {}, 194.0);  // ALT(194) is 0 after the stored 193 points
  EXPECT_FALSE(AtmosphereTable::FromTrajectoryInput(data1, &error));
  EXPECT_FALSE(
      AtmosphereTable::FromTrajectoryInput(model::ParameterSet(model::Block::kData2), &error));
}

}  // namespace
}  // namespace sssp::atmosphere
