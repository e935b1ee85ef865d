// Aerodynamic coefficient tables and section forces. See aerodynamics.h and
// docs/aerodynamics.md for the equations and their sources.
#include "engine/trajectory/aerodynamics.h"

#include <algorithm>
#include <cmath>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "engine/math/interval_search.h"
#include "engine/model/format.h"
#include "engine/model/parameter_registry.h"

namespace sssp::trajectory {
namespace {

bool SetError(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
  return false;
}

bool IsWhole(double value) { return std::isfinite(value) && value == std::floor(value); }

const char* AxisName(AeroAxis axis) {
  return axis == AeroAxis::kAxial ? "axial-force" : "normal-force";
}

// Names of the $DATA1 arrays of one axis.
struct AxisNames {
  const char* mach;
  const char* alpha;
  const char* coefficient;
  const char* counts;
};
constexpr AxisNames kAxialNames{"XM2", "A2", "C2", "XKA2"};
constexpr AxisNames kNormalNames{"XM3", "A3", "C3", "XKA3"};

const model::ParameterSpec& Spec(std::string_view name) {
  const model::ParameterSpec* spec =
      model::ParameterRegistry::Get().Find(model::Block::kData1, name);
  // The registry always has the aero rows; a missing one is a build defect.
  if (spec == nullptr) throw std::logic_error("parameter registry lacks " + std::string(name));
  return *spec;
}

// The raw $DATA1 arrays of one axis and one table set L (zero-based `l`).
struct RawTable {
  std::span<const double> mach;         // XM(., L)
  std::span<const double> alpha;        // A(., L)
  std::span<const double> coefficient;  // C(., ., L), Mach index fastest
  std::span<const double> counts;       // XKA(., L): Mach count, alpha count
  int mach_rows = 0;                    // declared Mach extent (25)
  int alpha_rows = 0;                   // declared alpha extent (12)
};

RawTable ReadRaw(const model::ParameterSet& data1, const AxisNames& names, int l) {
  const model::ParameterSpec& mach = Spec(names.mach);
  const model::ParameterSpec& alpha = Spec(names.alpha);
  const model::ParameterSpec& coefficient = Spec(names.coefficient);
  const model::ParameterSpec& counts = Spec(names.counts);
  RawTable raw;
  raw.mach_rows = mach.extents[0];  // XM2 and XM3 are arrays
  raw.alpha_rows = alpha.extents[0];
  const auto mach_rows = static_cast<size_t>(raw.mach_rows);
  const auto alpha_rows = static_cast<size_t>(raw.alpha_rows);
  const auto set = static_cast<size_t>(l);
  raw.mach = data1.Values(mach).subspan(set * mach_rows, mach_rows);
  raw.alpha = data1.Values(alpha).subspan(set * alpha_rows, alpha_rows);
  raw.coefficient =
      data1.Values(coefficient).subspan(set * mach_rows * alpha_rows, mach_rows * alpha_rows);
  raw.counts = data1.Values(counts).subspan(set * 2, 2);
  return raw;
}

bool AnyNonzero(std::span<const double> values) {
  return std::any_of(values.begin(), values.end(), [](double v) { return v != 0.0; });
}

std::string Element2(const char* name, int first, int second) {
  return std::string(name) + "(" + std::to_string(first) + "," + std::to_string(second) + ")";
}

std::string Element3(const char* name, int i, int j, int l) {
  return std::string(name) + "(" + std::to_string(i) + "," + std::to_string(j) + "," +
         std::to_string(l) + ")";
}

// A count XKA2(n, L): 2..max. Returns false with a message otherwise.
bool CheckCount(double value, int n, int set, int max_points, const char* what,
                const std::string& context, std::string* error) {
  if (IsWhole(value) && value >= kAeroMinPoints && value <= max_points) return true;
  return SetError(error, context + ": " + Element2("XKA2", n, set) + " = " +
                             model::FormatNumber(value) + " must be a whole number of " + what +
                             " points from " + std::to_string(kAeroMinPoints) + " to " +
                             std::to_string(max_points));
}

// Arguments finite and strictly increasing over `count` points.
bool CheckArguments(std::span<const double> values, int count, const char* name, int set,
                    const char* what, const std::string& context, std::string* error) {
  for (int i = 0; i < count; ++i) {
    const double v = values[static_cast<size_t>(i)];
    if (!std::isfinite(v)) {
      return SetError(error, context + ": " + Element2(name, i + 1, set) + " = " +
                                 model::FormatNumber(v) + " is not a finite number");
    }
    if (i > 0 && !(v > values[static_cast<size_t>(i) - 1])) {
      return SetError(error, context + ": " + what + " argument " + Element2(name, i + 1, set) +
                                 " = " + model::FormatNumber(v) + " does not increase from " +
                                 Element2(name, i, set) + " = " +
                                 model::FormatNumber(values[static_cast<size_t>(i) - 1]) +
                                 " (arguments must be strictly increasing over the " +
                                 std::to_string(count) + " points in use)");
    }
  }
  return true;
}

// Builds table L (zero-based l) of one axis with the sizes from XKA2 (both
// axes: AERO3 reads XNA2). Leaves `out` empty when the table was not input.
bool BuildTable(const RawTable& raw, std::span<const double> sizes, AeroAxis axis,
                const AxisNames& names, int l, AeroTable* out, std::string* error) {
  const int set = l + 1;
  const bool given = AnyNonzero(raw.counts) || AnyNonzero(raw.mach) || AnyNonzero(raw.alpha) ||
                     AnyNonzero(raw.coefficient);
  if (!given) {
    *out = AeroTable{};
    return true;
  }
  const std::string context =
      std::string("aerodynamic tables: ") + AxisName(axis) + " table " + std::to_string(set);
  if (axis == AeroAxis::kNormal && sizes[0] == 0.0 && sizes[1] == 0.0) {
    return SetError(error, context + " (XM3/A3/C3/XKA3) is input but " + Element2("XKA2", 1, set) +
                               " and " + Element2("XKA2", 2, set) +
                               " are 0: the normal table takes its sizes from the axial "
                               "table's XKA2, not from XKA3 (original AERO3, MSC-13914 lines "
                               "6194-6195); input XKA2(1," +
                               std::to_string(set) + ") and XKA2(2," + std::to_string(set) + ")");
  }
  if (!CheckCount(sizes[0], 1, set, kAeroMaxMachPoints, "Mach", context, error) ||
      !CheckCount(sizes[1], 2, set, kAeroMaxAlphaPoints, "angle-of-attack", context, error)) {
    return false;
  }
  const int mach_count = static_cast<int>(sizes[0]);
  const int alpha_count = static_cast<int>(sizes[1]);
  if (!CheckArguments(raw.mach, mach_count, names.mach, set, "Mach", context, error) ||
      !CheckArguments(raw.alpha, alpha_count, names.alpha, set, "angle-of-attack", context,
                      error)) {
    return false;
  }
  AeroTable table;
  table.mach_count = mach_count;
  table.alpha_count = alpha_count;
  for (int i = 0; i < mach_count; ++i) table.mach[i] = raw.mach[static_cast<size_t>(i)];
  for (int j = 0; j < alpha_count; ++j) table.alpha_deg[j] = raw.alpha[static_cast<size_t>(j)];
  for (int j = 0; j < alpha_count; ++j) {
    for (int i = 0; i < mach_count; ++i) {
      const double c = raw.coefficient[static_cast<size_t>(j * raw.mach_rows + i)];
      if (!std::isfinite(c)) {
        return SetError(error, context + ": " + Element3(names.coefficient, i + 1, j + 1, set) +
                                   " = " + model::FormatNumber(c) + " is not a finite number");
      }
      table.coefficients[static_cast<size_t>(i * kAeroMaxAlphaPoints + j)] = c;
    }
  }
  *out = table;
  return true;
}

void CheckSetNumber(int set) {
  if (set < 1 || set > kAeroTableSets) {
    throw std::out_of_range("aerodynamic table set " + std::to_string(set) + " is outside 1.." +
                            std::to_string(kAeroTableSets));
  }
}

void CheckSectionNumber(int section_number) {
  if (section_number < 1 || section_number > kAeroSections) {
    throw std::out_of_range("simulation section " + std::to_string(section_number) +
                            " is outside 1.." + std::to_string(kAeroSections));
  }
}

}  // namespace

std::optional<AeroTables> AeroTables::FromTrajectoryInput(const model::ParameterSet& data1,
                                                          std::string* error) {
  std::optional<AeroTables> tables(std::in_place);
  if (!BuildFromTrajectoryInput(data1, &*tables, error)) return std::nullopt;
  return tables;
}

bool AeroTables::BuildFromTrajectoryInput(const model::ParameterSet& data1, AeroTables* tables,
                                          std::string* error) {
  if (data1.block() != model::Block::kData1) {
    SetError(error, "aerodynamic tables: the ParameterSet is $" +
                        std::string(model::BlockName(data1.block())) + ", not $DATA1");
    return false;
  }
  // Every table is written, an empty one where none is input.
  for (int l = 0; l < kAeroTableSets; ++l) {
    const RawTable axial = ReadRaw(data1, kAxialNames, l);
    const RawTable normal = ReadRaw(data1, kNormalNames, l);
    // Both axes are sized by XKA2 (AERO2 and AERO3 both read XNA2).
    if (!BuildTable(axial, axial.counts, AeroAxis::kAxial, kAxialNames, l,
                    &tables->axial_[static_cast<size_t>(l)], error) ||
        !BuildTable(normal, axial.counts, AeroAxis::kNormal, kNormalNames, l,
                    &tables->normal_[static_cast<size_t>(l)], error)) {
      return false;
    }
  }
  return true;
}

std::vector<std::string> AeroTables::Warnings(const model::ParameterSet& data1) {
  std::vector<std::string> warnings;
  if (data1.block() != model::Block::kData1) return warnings;
  for (int set = 1; set <= kAeroTableSets; ++set) {
    for (int n = 1; n <= 2; ++n) {
      const double xka2 = data1.Get<"XKA2">({n, set});
      const double xka3 = data1.Get<"XKA3">({n, set});
      if (xka3 != 0.0 && xka3 != xka2) {
        warnings.push_back(Element2("XKA3", n, set) + " = " + model::FormatNumber(xka3) +
                           " differs from " + Element2("XKA2", n, set) + " = " +
                           model::FormatNumber(xka2) + ": normal-force table " +
                           std::to_string(set) +
                           " is read with the axial table's sizes XKA2 (original AERO3, "
                           "MSC-13914 lines 6194-6195), so XKA3 has no effect");
      }
    }
  }
  return warnings;
}

const AeroTable& AeroTables::Table(AeroAxis axis, int set) const {
  CheckSetNumber(set);
  const auto index = static_cast<size_t>(set - 1);
  return axis == AeroAxis::kAxial ? axial_[index] : normal_[index];
}

AeroCoefficient AeroTables::Lookup(AeroAxis axis, int set, double mach, double alpha_deg,
                                   AeroLookupHint* hint) const {
  const AeroTable& table = Table(axis, set);
  AeroCoefficient result;
  if (!table.present()) {
    result.out_of_range = true;
    return result;
  }
  const int nm = table.mach_count;
  const int na = table.alpha_count;
  // Written so that NaN arguments also fail.
  if (!(mach >= table.mach[0] && mach <= table.mach[static_cast<size_t>(nm - 1)]) ||
      !(alpha_deg >= table.alpha_deg[0] &&
        alpha_deg <= table.alpha_deg[static_cast<size_t>(na - 1)])) {
    result.out_of_range = true;
    return result;
  }
  const int i =
      math::FindInterval(std::span<const double>(table.mach).first(static_cast<size_t>(nm)), mach,
                         hint != nullptr ? hint->mach_interval : 0);
  const int j =
      math::FindInterval(std::span<const double>(table.alpha_deg).first(static_cast<size_t>(na)),
                         alpha_deg, hint != nullptr ? hint->alpha_interval : 0);
  if (hint != nullptr) {
    hint->mach_interval = i;
    hint->alpha_interval = j;
  }
  const double m0 = table.mach[static_cast<size_t>(i)];
  const double m1 = table.mach[static_cast<size_t>(i) + 1];
  const double a0 = table.alpha_deg[static_cast<size_t>(j)];
  const double a1 = table.alpha_deg[static_cast<size_t>(j) + 1];
  const double u = (mach - m0) / (m1 - m0);
  const double v = (alpha_deg - a0) / (a1 - a0);
  // std::lerp is a + t (b - a) up to rounding and exact at t = 0 and t = 1,
  // so every table point is reproduced exactly.
  const double at_alpha0 = std::lerp(table.coefficient(i, j), table.coefficient(i + 1, j), u);
  const double at_alpha1 =
      std::lerp(table.coefficient(i, j + 1), table.coefficient(i + 1, j + 1), u);
  result.value = std::lerp(at_alpha0, at_alpha1, v);
  return result;
}

AeroCoefficient AeroTables::LookupAxial(int set, double mach, double alpha_deg,
                                        AeroLookupHint* hint) const {
  return Lookup(AeroAxis::kAxial, set, mach, alpha_deg, hint);
}

AeroCoefficient AeroTables::LookupNormal(int set, double mach, double alpha_deg,
                                         AeroLookupHint* hint) const {
  return Lookup(AeroAxis::kNormal, set, mach, alpha_deg, hint);
}

std::string AeroTables::OutOfRangeMessage(AeroAxis axis, int set, double mach, double alpha_deg,
                                          int section_number) const {
  const AeroTable& table = Table(axis, set);
  const AxisNames& names = axis == AeroAxis::kAxial ? kAxialNames : kNormalNames;
  std::string message =
      "aerodynamic table look-up failed in section " + std::to_string(section_number) + ": ";
  const std::string which = std::string(AxisName(axis)) + " table " + std::to_string(set);
  if (!table.present()) {
    return message + which + " was not input (" + Element2("XKA2", 1, set) + " = " +
           Element2("XKA2", 2, set) + " = 0)";
  }
  const int nm = table.mach_count;
  const int na = table.alpha_count;
  const bool mach_in = mach >= table.mach[0] && mach <= table.mach[static_cast<size_t>(nm - 1)];
  if (!mach_in) {
    message += "Mach " + model::FormatNumber(mach) + " is outside the " + which + " (" +
               Element2(names.mach, 1, set) + " = " + model::FormatNumber(table.mach[0]) + " .. " +
               Element2(names.mach, nm, set) + " = " +
               model::FormatNumber(table.mach[static_cast<size_t>(nm - 1)]) + ")";
  } else {
    message += "angle of attack " + model::FormatNumber(alpha_deg) + " deg is outside the " +
               which + " (" + Element2(names.alpha, 1, set) + " = " +
               model::FormatNumber(table.alpha_deg[0]) + " .. " + Element2(names.alpha, na, set) +
               " = " + model::FormatNumber(table.alpha_deg[static_cast<size_t>(na - 1)]) + " deg)";
  }
  return message;
}

bool SectionAero::IsValid(std::string* error) const {
  const std::pair<const char*, double> areas[] = {{"AREF2(K)", aref2_ft2},
                                                  {"AREF3(K)", aref3_ft2},
                                                  {"AREF2(K+3)", orbiter_aref2_ft2},
                                                  {"AREF3(K+3)", orbiter_aref3_ft2}};
  for (const auto& [name, area] : areas) {
    if (!(std::isfinite(area) && area >= 0.0)) {
      return SetError(error, std::string("section aerodynamics: reference area ") + name + " = " +
                                 model::FormatNumber(area) +
                                 " ft^2 must be finite and not negative");
    }
  }
  const std::pair<const char*, int> selectors[] = {{"AC1", ac1}, {"AC2", ac2}, {"AC3", ac3}};
  for (const auto& [name, value] : selectors) {
    if (value < 0 || value > kAeroTableSets) {
      return SetError(error, std::string("section aerodynamics: ") + name +
                                 "(K) = " + std::to_string(value) + " is not a table number 0..5");
    }
  }
  if (atmc < 0 || atmc > 2) {
    return SetError(error, "section aerodynamics: ATMC(K) = " + std::to_string(atmc) +
                               " is not 0 (no atmosphere), 1 or 2 (with GIMAC)");
  }
  if (std::isnan(altq_ft)) return SetError(error, "section aerodynamics: ALTQ is not a number");
  return true;
}

std::optional<SectionAero> SectionAero::FromTrajectoryInput(const model::ParameterSet& data1,
                                                            int section_number,
                                                            std::string* error) {
  if (data1.block() != model::Block::kData1) {
    SetError(error, "section aerodynamics: the ParameterSet is $" +
                        std::string(model::BlockName(data1.block())) + ", not $DATA1");
    return std::nullopt;
  }
  if (section_number < 1 || section_number > kAeroSections) {
    SetError(error, "section aerodynamics: section " + std::to_string(section_number) +
                        " is outside 1.." + std::to_string(kAeroSections));
    return std::nullopt;
  }
  const int k = section_number;
  SectionAero section;
  section.aref2_ft2 = data1.Get<"AREF2">({k});
  section.aref3_ft2 = data1.Get<"AREF3">({k});
  if (k <= kLastMatedSection) {
    section.orbiter_aref2_ft2 = data1.Get<"AREF2">({k + kMatedOrbiterAreaSectionOffset});
    section.orbiter_aref3_ft2 = data1.Get<"AREF3">({k + kMatedOrbiterAreaSectionOffset});
  }
  const std::pair<const char*, int*> flags[] = {
      {"AC1", &section.ac1}, {"AC2", &section.ac2}, {"AC3", &section.ac3}, {"ATMC", &section.atmc}};
  for (const auto& [name, target] : flags) {
    const double value = data1.Get(name, {k});
    if (!IsWhole(value) || std::abs(value) > 1000.0) {
      SetError(error, "section aerodynamics: " + std::string(name) + "(" + std::to_string(k) +
                          ") = " + model::FormatNumber(value) + " must be a whole number");
      return std::nullopt;
    }
    *target = static_cast<int>(value);
  }
  section.altq_ft = data1.Get<"ALTQ">();
  if (!section.IsValid(error)) return std::nullopt;
  return section;
}

AeroSectionPlan PlanSectionAero(const SectionAero& section, int section_number,
                                bool return_flight) {
  CheckSectionNumber(section_number);
  AeroSectionPlan plan;
  if (section.atmc < 1) return plan;  // EQTNL 2350: ATMC(K) < .5, no atmosphere
  plan.axial_reference_area_ft2 = section.aref2_ft2;
  plan.normal_reference_area_ft2 = section.aref3_ft2;
  if (section_number <= kLastMatedSection) {
    // EQTNL 2380-2410: booster tables with the section's areas plus orbiter
    // tables with the areas of section K+3, on ascent and return alike.
    plan.aerodynamics = true;
    plan.mated = true;
    plan.axial = {AeroTerm{kMatedBoosterTableSet, section.aref2_ft2},
                  AeroTerm{kMatedOrbiterTableSet, section.orbiter_aref2_ft2}};
    plan.normal = {AeroTerm{kMatedBoosterTableSet, section.aref3_ft2},
                   AeroTerm{kMatedOrbiterTableSet, section.orbiter_aref3_ft2}};
    return plan;
  }
  if (!return_flight) {
    // EQTNL 2414-2416: the orbiter alone uses table 3; AC1..AC3 are ignored.
    plan.aerodynamics = true;
    plan.axial[0] = AeroTerm{kOrbiterAscentTableSet, section.aref2_ft2};
    plan.normal[0] = AeroTerm{kOrbiterAscentTableSet, section.aref3_ft2};
    return plan;
  }
  // EQTNL 2417-2422: return sections take the tables AC2(K), AC3(K); an axis
  // with AC = 0 has no force. A nonzero AC1 alone still counts as
  // aerodynamics (IEQ = 1) with no force.
  plan.aerodynamics = section.ac1 > 0 || section.ac2 > 0 || section.ac3 > 0;
  if (section.ac2 > 0) plan.axial[0] = AeroTerm{section.ac2, section.aref2_ft2};
  if (section.ac3 > 0) plan.normal[0] = AeroTerm{section.ac3, section.aref3_ft2};
  return plan;
}

AeroForces SectionForces(const AeroTables& tables, const SectionAero& section, int section_number,
                         bool return_flight, double q_psf, double mach, double alpha_deg,
                         double altitude_ft, AeroLookupHints* hints) {
  const AeroSectionPlan plan = PlanSectionAero(section, section_number, return_flight);
  AeroForces forces;
  // EQTNL 2350: at or above ALTQ there is neither atmosphere nor aerodynamics.
  if (!plan.aerodynamics || altitude_ft >= section.altq_ft) return forces;
  forces.aerodynamics = true;

  // One axis: the force sum over the plan's terms, the raw coefficient of the
  // last table used, and the first table that was out of range.
  const auto axis_forces = [&](AeroAxis axis, const std::array<AeroTerm, 2>& terms,
                               double reference_area_ft2, double* force_lb,
                               double* printed_coefficient, double* table_coefficient,
                               int* out_of_range_set) {
    double sum = 0.0;
    double last = 0.0;
    bool used = false;
    for (const AeroTerm& term : terms) {
      if (term.set == 0) continue;
      CheckSetNumber(term.set);
      AeroLookupHint* hint = nullptr;
      if (hints != nullptr) {
        auto& row = axis == AeroAxis::kAxial ? hints->axial : hints->normal;
        hint = &row[static_cast<size_t>(term.set - 1)];
      }
      const AeroCoefficient c = tables.Lookup(axis, term.set, mach, alpha_deg, hint);
      if (c.out_of_range) {
        forces.out_of_range = true;
        if (*out_of_range_set == 0) *out_of_range_set = term.set;
      }
      sum += c.value * term.area_ft2 * q_psf;
      last = c.value;
      used = true;
    }
    *force_lb = sum;
    *table_coefficient = last;
    if (!used) {
      *printed_coefficient = 0.0;
    } else if (plan.mated) {
      // EQTNL 2404-2406: the sum referred to the section's own area.
      const double q_area = q_psf * reference_area_ft2;
      *printed_coefficient = q_area == 0.0 ? 0.0 : sum / q_area;
    } else {
      *printed_coefficient = last;  // EQTNL 2435-2436
    }
  };
  axis_forces(AeroAxis::kAxial, plan.axial, plan.axial_reference_area_ft2, &forces.axial_force_lb,
              &forces.axial_coefficient, &forces.axial_table_coefficient,
              &forces.axial_out_of_range_set);
  axis_forces(AeroAxis::kNormal, plan.normal, plan.normal_reference_area_ft2,
              &forces.normal_force_lb, &forces.normal_coefficient, &forces.normal_table_coefficient,
              &forces.normal_out_of_range_set);
  return forces;
}

}  // namespace sssp::trajectory
