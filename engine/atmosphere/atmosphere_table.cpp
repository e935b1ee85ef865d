// Atmosphere table look-up and air data. See atmosphere_table.h and
// docs/atmosphere.md for the equations and their sources.
#include "engine/atmosphere/atmosphere_table.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "engine/math/interval_search.h"
#include "engine/model/format.h"
#include "engine/model/parameter_registry.h"

namespace sssp::atmosphere {
namespace {

std::string Element(const char* name, int zero_based) {
  return std::string(name) + "(" + std::to_string(zero_based + 1) + ")";
}

bool SetError(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
  return false;
}

// The rules of AtmosphereTable::Create; true when the first `n` points and the
// ceiling make a valid table.
bool CheckTable(std::span<const double> alt, std::span<const double> prs,
                std::span<const double> vls, int n, double ceiling_ft, std::string* error) {
  if (n < kMinTablePoints || n > kMaxTablePoints) {
    return SetError(error, "atmosphere table: XKA0 = " + std::to_string(n) +
                               " points; the table takes " + std::to_string(kMinTablePoints) +
                               " to " + std::to_string(kMaxTablePoints));
  }
  const auto count = static_cast<size_t>(n);
  if (alt.size() < count || prs.size() < count || vls.size() < count) {
    return SetError(error, "atmosphere table: XKA0 = " + std::to_string(n) +
                               " points, but ALT, PRS, VLS hold " + std::to_string(alt.size()) +
                               ", " + std::to_string(prs.size()) + ", " +
                               std::to_string(vls.size()));
  }
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<size_t>(i);
    const std::pair<const char*, double> values[] = {
        {"ALT", alt[k]}, {"PRS", prs[k]}, {"VLS", vls[k]}};
    for (const auto& [name, value] : values) {
      if (!std::isfinite(value)) {
        return SetError(error, "atmosphere table: " + Element(name, i) + " = " +
                                   model::FormatNumber(value) + " is not a finite number");
      }
    }
    if (i > 0 && !(alt[k] > alt[k - 1])) {
      return SetError(error, "atmosphere table: altitude " + Element("ALT", i) + " = " +
                                 model::FormatNumber(alt[k]) + " ft does not increase from " +
                                 Element("ALT", i - 1) + " = " + model::FormatNumber(alt[k - 1]) +
                                 " ft (altitudes must be strictly increasing)");
    }
    if (prs[k] < 0.0) {
      return SetError(error, "atmosphere table: pressure " + Element("PRS", i) + " = " +
                                 model::FormatNumber(prs[k]) + " psia is negative");
    }
    if (!(vls[k] > 0.0)) {
      return SetError(error, "atmosphere table: speed of sound " + Element("VLS", i) + " = " +
                                 model::FormatNumber(vls[k]) + " ft/s must be positive");
    }
  }
  if (std::isnan(ceiling_ft)) {
    return SetError(error, "atmosphere ceiling ALTQ is not a number");
  }
  return true;
}

}  // namespace

std::optional<AtmosphereTable> AtmosphereTable::Create(
    std::span<const double> altitude_ft, std::span<const double> pressure_psia,
    std::span<const double> speed_of_sound_ft_per_s, int point_count, std::string* error,
    double ceiling_ft) {
  if (!CheckTable(altitude_ft, pressure_psia, speed_of_sound_ft_per_s, point_count, ceiling_ft,
                  error)) {
    return std::nullopt;
  }
  const auto n = static_cast<size_t>(point_count);
  AtmosphereTable table;
  table.altitude_ft_.assign(altitude_ft.begin(), altitude_ft.begin() + n);
  table.pressure_psia_.assign(pressure_psia.begin(), pressure_psia.begin() + n);
  table.speed_of_sound_ft_per_s_.assign(speed_of_sound_ft_per_s.begin(),
                                        speed_of_sound_ft_per_s.begin() + n);
  table.ceiling_ft_ = ceiling_ft;
  return table;
}

std::optional<AtmosphereTable> AtmosphereTable::FromTrajectoryInput(
    const model::ParameterSet& data1, std::string* error) {
  if (data1.block() != model::Block::kData1) {
    SetError(error, "atmosphere table: the ParameterSet is $" +
                        std::string(model::BlockName(data1.block())) + ", not $DATA1");
    return std::nullopt;
  }
  const double xka0 = data1.Get<"XKA0">();
  if (!(xka0 >= kMinTablePoints && xka0 <= kMaxTablePoints && xka0 == std::floor(xka0))) {
    SetError(error, "atmosphere table: XKA0 = " + model::FormatNumber(xka0) +
                        " must be a whole number from " + std::to_string(kMinTablePoints) + " to " +
                        std::to_string(kMaxTablePoints));
    return std::nullopt;
  }
  const model::ParameterRegistry& registry = model::ParameterRegistry::Get();
  const model::ParameterSpec* alt = registry.Find(model::Block::kData1, "ALT");
  const model::ParameterSpec* prs = registry.Find(model::Block::kData1, "PRS");
  const model::ParameterSpec* vls = registry.Find(model::Block::kData1, "VLS");
  if (alt == nullptr || prs == nullptr || vls == nullptr) {
    // The registry always has them; a missing row is a build defect.
    throw std::logic_error("parameter registry lacks ALT, PRS or VLS");
  }
  return Create(data1.Values(*alt), data1.Values(*prs), data1.Values(*vls), static_cast<int>(xka0),
                error, data1.Get<"ALTQ">());
}

AtmosphereTable::AtmosphereTable(std::span<const double> altitude_ft,
                                 std::span<const double> pressure_psia,
                                 std::span<const double> speed_of_sound_ft_per_s,
                                 double ceiling_ft) {
  std::string error;
  const int n = static_cast<int>(altitude_ft.size());
  if (pressure_psia.size() != altitude_ft.size() ||
      speed_of_sound_ft_per_s.size() != altitude_ft.size()) {
    throw std::invalid_argument("atmosphere table: ALT, PRS and VLS differ in length");
  }
  std::optional<AtmosphereTable> table =
      Create(altitude_ft, pressure_psia, speed_of_sound_ft_per_s, n, &error, ceiling_ft);
  if (!table) throw std::invalid_argument(error);
  *this = std::move(*table);
}

AtmosphereSample AtmosphereTable::Sample(double altitude_ft, int* bracket_hint) const {
  AtmosphereSample sample;
  if (!std::isfinite(altitude_ft)) {
    sample.status = AtmosphereStatus::kOutOfRange;
    return sample;
  }
  if (altitude_ft >= ceiling_ft_) {
    sample.status = AtmosphereStatus::kNoAtmosphere;
    return sample;
  }
  if (altitude_ft < altitude_ft_.front() || altitude_ft > altitude_ft_.back()) {
    sample.status = AtmosphereStatus::kOutOfRange;
    return sample;
  }
  const int i =
      math::FindInterval(altitude_ft_, altitude_ft, bracket_hint != nullptr ? *bracket_hint : 0);
  if (bracket_hint != nullptr) *bracket_hint = i;
  const auto k = static_cast<size_t>(i);
  const double h0 = altitude_ft_[k];
  const double h1 = altitude_ft_[k + 1];
  const double t = (altitude_ft - h0) / (h1 - h0);
  // std::lerp is a + t (b - a) up to rounding, exact at t = 0 and t = 1, so a
  // table point is reproduced exactly.
  sample.pressure_psia = std::lerp(pressure_psia_[k], pressure_psia_[k + 1], t);
  sample.speed_of_sound_ft_per_s =
      std::lerp(speed_of_sound_ft_per_s_[k], speed_of_sound_ft_per_s_[k + 1], t);
  const double a = sample.speed_of_sound_ft_per_s;
  sample.density_slug_per_ft3 =
      kRatioOfSpecificHeats * kPsfPerPsia * sample.pressure_psia / (a * a);
  sample.status = AtmosphereStatus::kInTable;
  return sample;
}

std::string AtmosphereTable::OutOfRangeMessage(double altitude_ft) const {
  return "atmosphere table argument out of range: altitude " + model::FormatNumber(altitude_ft) +
         " ft is outside ALT(1) = " + model::FormatNumber(min_altitude_ft()) + " ft .. " +
         Element("ALT", point_count() - 1) + " = " + model::FormatNumber(max_altitude_ft()) + " ft";
}

double MachNumber(double velocity_ft_per_s, double speed_of_sound_ft_per_s) {
  if (!(speed_of_sound_ft_per_s > 0.0)) return 0.0;
  return velocity_ft_per_s / speed_of_sound_ft_per_s;
}

double DynamicPressure_psf(double pressure_psia, double mach) {
  return kDynamicPressureFactor * pressure_psia * mach * mach;
}

double LogDynamicPressure(double q_psf, double altitude_ft, double velocity_ft_per_s) {
  if (q_psf > kLogDynamicPressureFloor_psf) return std::log10(q_psf);
  // Fictitious exponential atmosphere: 9.6 psf at 260,000 ft and 25,799 ft/s,
  // one decade per 51,000 ft either side of 260,000 ft.
  constexpr double kPeakQ_psf = 9.6;
  constexpr double kPeakAltitude_ft = 260000.0;
  constexpr double kDecade_ft = 51000.0;
  constexpr double kReferenceVelocity_ft_per_s = 25800.0;
  const double speed =
      std::max(std::abs(velocity_ft_per_s + 1.0), std::numeric_limits<double>::min());
  return std::log10(kPeakQ_psf) - std::abs(altitude_ft - kPeakAltitude_ft) / kDecade_ft +
         2.0 * std::log10(speed / kReferenceVelocity_ft_per_s);
}

}  // namespace sssp::atmosphere
