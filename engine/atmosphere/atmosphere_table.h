// The atmosphere model of GTSM: ambient pressure and speed of sound as
// functions of altitude from a table (manual Vol. I Part 2 §4.2.3.2,
// "Atmosphere model", Figure 4-5; original routine ATMOS, MSC-13914 file.1
// lines 3233-3274), and the air data derived from them (density, Mach number,
// dynamic pressure and its logarithm, output parameters 9, 36, 37, 40, 92;
// original EQTNL lines 2350-2356 and 2605-2609). Formulas and sources are
// collected in docs/atmosphere.md.
//
// The default table is the 1963 Patrick AFB (Cape Kennedy) reference
// atmosphere the original stores in DATA statements (193 points, the first at
// -3e7 ft and the last at 5e9 ft being sentinels); it reaches the engine as the
// compiled values of ALT, PRS, VLS and XKA0 in $DATA1.
//
// Units: altitude ft, pressure psia (lb/in^2) at the interface as in the
// manual, speed of sound and velocity ft/s, dynamic pressure psf (lb/ft^2),
// density slug/ft^3.
#pragma once

#include <limits>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/model/case_input.h"

namespace sssp::atmosphere {

/// Ratio of specific heats of air assumed by the original (EQTNL's 100.8 =
/// 0.5 * 1.4 * 144 and rho = 1.4 p / a^2).
inline constexpr double kRatioOfSpecificHeats = 1.4;
/// Square inches per square foot: psia -> psf.
inline constexpr double kPsfPerPsia = 144.0;
/// q [psf] = kDynamicPressureFactor * p [psia] * M^2; the original's 100.8
/// (EQTNL line 2355) = 0.5 * 1.4 * 144.
inline constexpr double kDynamicPressureFactor = 100.8;
/// Below this dynamic pressure (psf) output parameter 92 uses the fictitious
/// q of the original (EQTNL line 2607: "IF (q .LE. .001)").
inline constexpr double kLogDynamicPressureFloor_psf = 0.001;
/// Table size limits of the manual (XKA0, §4.2.3.2: 2 <= XKA0 <= 200).
inline constexpr int kMinTablePoints = 2;
inline constexpr int kMaxTablePoints = 200;

/// Outcome of one look-up.
enum class AtmosphereStatus {
  /// Altitude within [ALT(1), ALT(XKA0)] and below the ceiling: p and a are
  /// interpolated.
  kInTable,
  /// Altitude at or above the ceiling ALTQ: by definition there is no
  /// atmosphere (p = a = rho = 0). Not an error (manual: ALTQ; EQTNL line 2350
  /// skips ATMOS when h >= ALTQ).
  kNoAtmosphere,
  /// Altitude below ALT(1), above ALT(XKA0) or not a number: the table
  /// argument is out of range; p = a = rho = 0 as in the original (ATMOS
  /// lines 3263-3264). The trajectory terminates the case only when this
  /// happens at the successful end of an integration step (manual §4.2.3.2).
  kOutOfRange,
};

/// One look-up result. Every field is zero unless status is kInTable.
struct AtmosphereSample {
  double pressure_psia = 0.0;            ///< ambient pressure p (output parameter 36)
  double speed_of_sound_ft_per_s = 0.0;  ///< speed of sound a (output parameter 37)
  /// rho = 1.4 * (144 p) / a^2, from a^2 = gamma p / rho (perfect gas).
  double density_slug_per_ft3 = 0.0;
  AtmosphereStatus status = AtmosphereStatus::kNoAtmosphere;

  bool in_table() const { return status == AtmosphereStatus::kInTable; }
  bool out_of_range() const { return status == AtmosphereStatus::kOutOfRange; }
};

/// The atmosphere table: ALT(I) strictly increasing (ft), PRS(I) >= 0 (psia),
/// VLS(I) > 0 (ft/s), I = 1..XKA0 with 2 <= XKA0 <= 200, plus the ceiling ALTQ
/// (ft) above which there is no atmosphere. Immutable once built; safe to share
/// between threads (the look-up state is the caller's bracket hint).
///
/// Look-up (ATMOS): for ALT(i) <= h <= ALT(i+1),
///   t = (h - ALT(i)) / (ALT(i+1) - ALT(i)),
///   p = PRS(i) + t (PRS(i+1) - PRS(i)),   a = VLS(i) + t (VLS(i+1) - VLS(i)),
/// both linear in altitude (pressure is not interpolated logarithmically).
class AtmosphereTable {
 public:
  /// Validates and builds a table from the first `point_count` entries of each
  /// array (the arrays may be longer, as ALT(200) is with XKA0 = 193). Returns
  /// nullopt and, when `error` is not null, a message naming the first broken
  /// rule: point_count in [2, 200] and within every array; every value finite;
  /// altitudes strictly increasing; pressures >= 0; speeds of sound > 0;
  /// ceiling not NaN.
  static std::optional<AtmosphereTable> Create(
      std::span<const double> altitude_ft, std::span<const double> pressure_psia,
      std::span<const double> speed_of_sound_ft_per_s, int point_count, std::string* error,
      double ceiling_ft = std::numeric_limits<double>::infinity());

  /// The table of a $DATA1 block: ALT, PRS, VLS, XKA0 (a whole number) and the
  /// ceiling ALTQ. With compiled values this is the 193-point 1963 Patrick
  /// reference atmosphere with ALTQ = 300,000 ft.
  static std::optional<AtmosphereTable> FromTrajectoryInput(const model::ParameterSet& data1,
                                                            std::string* error);

  /// Same rules as Create, for data known to be valid (compiled tables, tests):
  /// throws std::invalid_argument (a programmer error) when they are not.
  AtmosphereTable(std::span<const double> altitude_ft, std::span<const double> pressure_psia,
                  std::span<const double> speed_of_sound_ft_per_s,
                  double ceiling_ft = std::numeric_limits<double>::infinity());

  /// Pressure, speed of sound and density at `altitude_ft` (above the
  /// ellipsoid, output parameter 8).
  ///
  /// `bracket_hint` (may be null) is the caller's memory of the last interval
  /// used, the state the original kept in a static: start a trajectory with 0
  /// (or any value) and pass the same int on every call. It only speeds up the
  /// search: the interval is always the unique i with ALT(i) <= h < ALT(i+1)
  /// (the last interval for h = ALT(XKA0)), so the answer is bit-for-bit the
  /// same with any hint or none. It is updated only for kInTable. No allocation.
  AtmosphereSample Sample(double altitude_ft, int* bracket_hint) const;

  int point_count() const { return static_cast<int>(altitude_ft_.size()); }
  double min_altitude_ft() const { return altitude_ft_.front(); }  ///< ALT(1)
  double max_altitude_ft() const { return altitude_ft_.back(); }   ///< ALT(XKA0)
  double ceiling_ft() const { return ceiling_ft_; }                ///< ALTQ
  std::span<const double> altitudes_ft() const { return altitude_ft_; }
  std::span<const double> pressures_psia() const { return pressure_psia_; }
  std::span<const double> speeds_of_sound_ft_per_s() const { return speed_of_sound_ft_per_s_; }

  /// Message for a kOutOfRange sample at `altitude_ft` (allocates: for the
  /// failure path only), e.g. "atmosphere table argument out of range: altitude
  /// -12000 ft is outside ALT(1) = 0 ft .. ALT(2) = 1000 ft".
  std::string OutOfRangeMessage(double altitude_ft) const;

  bool operator==(const AtmosphereTable& other) const = default;

 private:
  AtmosphereTable() = default;

  std::vector<double> altitude_ft_;
  std::vector<double> pressure_psia_;
  std::vector<double> speed_of_sound_ft_per_s_;
  double ceiling_ft_ = std::numeric_limits<double>::infinity();
};

/// Mach number M = V / a (output parameter 40; EQTNL line 2354). Zero where
/// there is no atmosphere (a <= 0), as the original sets Z(40) = 0 there.
double MachNumber(double velocity_ft_per_s, double speed_of_sound_ft_per_s);

/// Dynamic pressure q = 0.5 gamma (144 p) M^2 = 100.8 p M^2 [psf] with p in
/// psia (output parameter 9; EQTNL line 2355; equal to 0.5 rho V^2 for
/// rho = 1.4 (144 p) / a^2).
double DynamicPressure_psf(double pressure_psia, double mach);

/// Output parameter 92, log10 q (EQTNL lines 2605-2609): log10(q) when
/// q > 0.001 psf; otherwise log10 of the fictitious dynamic pressure
///   q_f = 9.6 * 10^(-|h - 260000| / 51000) * ((V + 1) / 25800)^2   [psf],
/// which keeps the parameter defined and varying with h and V above the
/// atmosphere (GIS targeting of staging q). h in ft, V relative speed in ft/s.
/// The fallback is evaluated as a sum of logarithms,
///   log10 q_f = log10 9.6 - |h - 260000| / 51000 + 2 log10(|V + 1| / 25800),
/// so that it does not underflow far from 260,000 ft (the product form reaches
/// zero near h = 1.6e7 ft); |V + 1| is floored at the smallest normal double
/// (V = -1 ft/s exactly), so the result is finite for finite inputs.
double LogDynamicPressure(double q_psf, double altitude_ft, double velocity_ft_per_s);

}  // namespace sssp::atmosphere
