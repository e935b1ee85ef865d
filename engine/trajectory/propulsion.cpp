// Propulsion models of GTSM (PRPSN, MSC-13914 lines 3437-3636). See
// propulsion.h and docs/propulsion.md.
#include "engine/trajectory/propulsion.h"

#include <cmath>
#include <numbers>
#include <string>

#include "engine/math/angles.h"
#include "engine/math/interval_search.h"
#include "engine/model/format.h"

namespace sssp::trajectory {

using math::kDegPerRad;
using math::kRadPerDeg;
namespace {

bool IsZero(double value) { return std::abs(value) < kPropulsionZeroTolerance; }

// a / b, or 0 where the original treats b as zero (PRPSN labels 10, 16, 22).
double QuotientOrZero(double numerator, double denominator) {
  return IsZero(denominator) ? 0.0 : numerator / denominator;
}

bool Fail(std::string* error, std::string message) {
  if (error != nullptr) *error = std::move(message);
  return false;
}

// I(p) = I_vac - (I_vac - I_SL) p / P0: linear in ambient pressure between
// the vacuum value (p = 0) and the sea-level value (p = P0).
double PressureIsp_s(double vacuum_isp_s, double sea_level_isp_s, double pressure_psia,
                     double reference_pressure_psia) {
  return vacuum_isp_s - (vacuum_isp_s - sea_level_isp_s) * pressure_psia / reference_pressure_psia;
}

bool IsLoadLimitOption(SimpoOption option) {
  return option == SimpoOption::kVacuumThrustAxialLoadLimit ||
         option == SimpoOption::kSeaLevelThrustAxialLoadLimit ||
         option == SimpoOption::kVacuumThrustToWeightLimit ||
         option == SimpoOption::kSeaLevelThrustToWeightLimit;
}

bool IsVacuumReferenced(SimpoOption option) {
  return option == SimpoOption::kVacuumThrustAxialLoadLimit ||
         option == SimpoOption::kVacuumThrustToWeightLimit;
}

bool LimitsAxialLoad(SimpoOption option) {
  return option == SimpoOption::kVacuumThrustAxialLoadLimit ||
         option == SimpoOption::kSeaLevelThrustAxialLoadLimit;
}

// Interval of the table containing t, time[0] <= t <= time[n-1], one-based as
// the original: the i (1 <= i <= n-1) with time[i-1] <= t < time[i], or n-1 at
// t = time[n-1]. The hint is a starting guess only.
int FindInterval(const ThrustTable& table, double t_s, int hint) {
  const std::span<const double> time(table.time_s.data(), static_cast<size_t>(table.points));
  return math::FindInterval(time, t_s, hint - 1) + 1;
}

double Interpolate(const std::array<double, kThrustTableMaxPoints>& values, int i, double f) {
  const double lo = values[static_cast<size_t>(i - 1)];
  const double hi = values[static_cast<size_t>(i)];
  return lo + f * (hi - lo);
}

struct Part {
  double thrust_lb = 0.0;
  double weight_flow_lb_per_s = 0.0;
  double isp_s = 0.0;
};

// The table part (PRPSN 3571-3621): zero before TWD7(1), a failure after the
// last point.
PropulsionStatus TablePart(const SectionPropulsion& section, const ThrustTable& table,
                           const PropulsionState& state, Part* part) {
  *part = Part{};
  const double t_s = ThrustTableTime_s(section, state);
  // "Not yet out in": strictly before the first point (PRPSN 3584).
  if (t_s < table.time_s[0]) return PropulsionStatus::kOk;
  const int n = table.points;
  if (n < kThrustTableMinPoints || n > kThrustTableMaxPoints ||
      t_s > table.time_s[static_cast<size_t>(n - 1)] || std::isnan(t_s)) {
    return PropulsionStatus::kTableTimeAfterLastPoint;
  }
  const int hint = state.table_interval_hint != nullptr ? *state.table_interval_hint : 1;
  const int i = FindInterval(table, t_s, hint);
  if (state.table_interval_hint != nullptr) *state.table_interval_hint = i;

  const double t0 = table.time_s[static_cast<size_t>(i - 1)];
  const double t1 = table.time_s[static_cast<size_t>(i)];
  const double f = (t_s - t0) / (t1 - t0);
  const double vacuum_thrust_lb = Interpolate(table.vacuum_thrust_lb, i, f);
  const double flow_lb_per_s = IsZero(section.table_vacuum_isp_s)
                                   ? Interpolate(table.weight_flow_lb_per_s, i, f)
                                   : vacuum_thrust_lb / section.table_vacuum_isp_s;
  const double cos_cant = std::cos(section.cant_angle_deg * kRadPerDeg);
  part->thrust_lb = section.motor_groups * cos_cant *
                    (vacuum_thrust_lb - state.ambient_pressure_psia * section.exit_area_in2);
  part->weight_flow_lb_per_s = section.motor_groups * flow_lb_per_s;
  part->isp_s = QuotientOrZero(part->thrust_lb, part->weight_flow_lb_per_s);
  return PropulsionStatus::kOk;
}

// Options 6-9 (PRPSN 3517-3563 with the solids block 3539-3551 and the
// throttled solids block 3488-3503).
PropulsionStatus LoadLimitedPart(const SectionPropulsion& s, const PropulsionState& state,
                                 double previous_thrust_lb, Part* part, bool* throttled,
                                 SolidSplit* split) {
  const double p = state.ambient_pressure_psia;
  double vacuum_isp_s = s.twd12;
  double sea_level_isp_s = s.twd13;
  double reference_flow_lb_per_s = 0.0;
  if (IsVacuumReferenced(s.simpo)) {
    if (IsZero(vacuum_isp_s)) return PropulsionStatus::kZeroSpecificImpulse;
    if (IsZero(sea_level_isp_s)) sea_level_isp_s = vacuum_isp_s;
    reference_flow_lb_per_s = s.twd11 / vacuum_isp_s;
  } else {
    if (IsZero(sea_level_isp_s)) return PropulsionStatus::kZeroSpecificImpulse;
    if (IsZero(vacuum_isp_s)) vacuum_isp_s = sea_level_isp_s;
    reference_flow_lb_per_s = s.twd11 / sea_level_isp_s;
  }
  if (IsZero(state.weight_lb)) return PropulsionStatus::kZeroWeight;

  const double main_isp_s =
      PressureIsp_s(vacuum_isp_s, sea_level_isp_s, p, s.reference_pressure_psia);
  const double main_thrust_lb = reference_flow_lb_per_s * main_isp_s;
  double thrust_lb = main_thrust_lb;
  double flow_lb_per_s = reference_flow_lb_per_s;
  double isp_s = main_isp_s;

  const bool solids = s.solids_active();
  if (solids) {
    const SolidMotors& m = s.solids;
    const double solid_vacuum_thrust_lb =
        m.count * (m.thrust_constant_lb + m.thrust_slope_lb_per_s * state.time_s);
    split->solid_weight_flow_lb_per_s = solid_vacuum_thrust_lb / m.vacuum_isp_s;
    split->solid_thrust_lb = solid_vacuum_thrust_lb - m.count * p * m.exit_area_in2;
    split->main_thrust_lb = main_thrust_lb;
    split->unthrottled_main_thrust_lb = main_thrust_lb;
    split->main_weight_flow_lb_per_s = reference_flow_lb_per_s;
    split->unthrottled_main_weight_flow_lb_per_s = reference_flow_lb_per_s;
    thrust_lb += split->solid_thrust_lb;
    flow_lb_per_s += split->solid_weight_flow_lb_per_s;
    // The combined Isp (the original divides without a guard).
    isp_s = QuotientOrZero(thrust_lb, flow_lb_per_s);
  }

  const double limit_g = s.twd14_g;
  double limited_thrust_lb = 0.0;
  if (LimitsAxialLoad(s.simpo)) {
    if ((thrust_lb + state.axial_aero_force_lb) / state.weight_lb <= limit_g) {
      *part = {thrust_lb, flow_lb_per_s, isp_s};
      return PropulsionStatus::kOk;
    }
    limited_thrust_lb = state.weight_lb * limit_g - state.axial_aero_force_lb;
  } else {
    if (thrust_lb / state.weight_lb <= limit_g) {
      *part = {thrust_lb, flow_lb_per_s, isp_s};
      return PropulsionStatus::kOk;
    }
    limited_thrust_lb = s.thrust_to_weight_rule == ThrustToWeightLimitRule::kOriginalPreviousThrust
                            ? previous_thrust_lb * limit_g
                            : state.weight_lb * limit_g;
  }
  *throttled = true;

  if (!solids || s.solid_flow_rule == SolidThrottleFlowRule::kOriginalCombinedIsp) {
    // PRPSN label 46: w = T / Isp, with Isp the (combined) value above; a zero
    // Isp gives zero flow and skips the solids block (label 16).
    if (IsZero(isp_s)) {
      *part = {limited_thrust_lb, 0.0, isp_s};
      return PropulsionStatus::kOk;
    }
    double limited_flow_lb_per_s = limited_thrust_lb / isp_s;
    if (solids) {
      split->main_thrust_lb = limited_thrust_lb - split->solid_thrust_lb;
      split->main_weight_flow_lb_per_s = limited_flow_lb_per_s - split->solid_weight_flow_lb_per_s;
      // The main engines cannot run backwards: off, solids alone (PRPSN 3497).
      if (split->main_weight_flow_lb_per_s < 0.0) {
        split->main_thrust_lb = 0.0;
        split->main_weight_flow_lb_per_s = 0.0;
        limited_thrust_lb = split->solid_thrust_lb;
        limited_flow_lb_per_s = split->solid_weight_flow_lb_per_s;
        isp_s = QuotientOrZero(limited_thrust_lb, limited_flow_lb_per_s);
      }
    }
    *part = {limited_thrust_lb, limited_flow_lb_per_s, isp_s};
    return PropulsionStatus::kOk;
  }

  // kMainEngineIsp: only the main engines throttle, at their own Isp.
  double main_limited_lb = limited_thrust_lb - split->solid_thrust_lb;
  if (main_limited_lb < 0.0) main_limited_lb = 0.0;
  split->main_thrust_lb = main_limited_lb;
  split->main_weight_flow_lb_per_s = QuotientOrZero(main_limited_lb, main_isp_s);
  const double total_thrust_lb = main_limited_lb + split->solid_thrust_lb;
  const double total_flow_lb_per_s =
      split->main_weight_flow_lb_per_s + split->solid_weight_flow_lb_per_s;
  *part = {total_thrust_lb, total_flow_lb_per_s,
           QuotientOrZero(total_thrust_lb, total_flow_lb_per_s)};
  return PropulsionStatus::kOk;
}

// The SIMPO option alone (PRPSN 3458-3563).
PropulsionStatus SimpoPart(const SectionPropulsion& s, const PropulsionState& state,
                           double previous_thrust_lb, Part* part, bool* throttled,
                           SolidSplit* split) {
  const double p = state.ambient_pressure_psia;
  const double p0 = s.reference_pressure_psia;
  *part = Part{};
  switch (s.simpo) {
    case SimpoOption::kWeightFlowOnly:
      // EQTNL 2439-2442 (TWC = 0) and the table's A = 10 (PRPSN 3634).
      part->weight_flow_lb_per_s = s.twd13;
      return PropulsionStatus::kOk;
    case SimpoOption::kVacuumAndSeaLevelThrust:
      part->thrust_lb = IsZero(s.twd12) ? s.twd11 : s.twd11 - (s.twd11 - s.twd12) * p / p0;
      part->weight_flow_lb_per_s = s.twd13;
      part->isp_s = QuotientOrZero(part->thrust_lb, part->weight_flow_lb_per_s);
      return PropulsionStatus::kOk;
    case SimpoOption::kVacuumThrustConstantFlow:
      part->isp_s = IsZero(s.twd13) ? s.twd12 : PressureIsp_s(s.twd12, s.twd13, p, p0);
      part->weight_flow_lb_per_s = QuotientOrZero(s.twd11, s.twd12);
      part->thrust_lb = part->weight_flow_lb_per_s * part->isp_s;
      return PropulsionStatus::kOk;
    case SimpoOption::kConstantThrust:
      part->isp_s = IsZero(s.twd13) ? s.twd12 : PressureIsp_s(s.twd12, s.twd13, p, p0);
      part->thrust_lb = s.twd11;
      part->weight_flow_lb_per_s = QuotientOrZero(part->thrust_lb, part->isp_s);
      return PropulsionStatus::kOk;
    case SimpoOption::kVacuumThrustExitArea:
      part->thrust_lb = s.twd11 - p * s.twd13;
      part->weight_flow_lb_per_s = s.twd12;
      part->isp_s = QuotientOrZero(part->thrust_lb, part->weight_flow_lb_per_s);
      return PropulsionStatus::kOk;
    case SimpoOption::kSeaLevelThrustExitArea:
      part->thrust_lb = s.twd11 + (p0 - p) * s.twd13;
      part->weight_flow_lb_per_s = s.twd12;
      part->isp_s = QuotientOrZero(part->thrust_lb, part->weight_flow_lb_per_s);
      return PropulsionStatus::kOk;
    case SimpoOption::kVacuumThrustAxialLoadLimit:
    case SimpoOption::kSeaLevelThrustAxialLoadLimit:
    case SimpoOption::kVacuumThrustToWeightLimit:
    case SimpoOption::kSeaLevelThrustToWeightLimit:
      return LoadLimitedPart(s, state, previous_thrust_lb, part, throttled, split);
  }
  return PropulsionStatus::kOk;
}

}  // namespace

PropulsionControl DecodeTwc(double twc) {
  PropulsionControl control;
  if (!std::isfinite(twc) || twc != std::floor(twc) || twc < 0.0 || twc > 102.0) {
    control.message = "TWC = " + model::FormatNumber(twc) +
                      " is not a propulsion option 10A+B (a whole number 0..9, 11..92 with "
                      "B = 1 or 2, 101 or 102; manual Tables 4-8, 4-9)";
    return control;
  }
  const int value = static_cast<int>(twc);
  if (value <= 9) {
    control.simpo = static_cast<SimpoOption>(value);
    return control;
  }
  const int a = value / 10;
  const int b = value % 10;
  if (b != 1 && b != 2) {
    control.message = "TWC = " + model::FormatNumber(twc) +
                      ": with a thrust-time table (A = " + std::to_string(a) +
                      ") B must name table 1 or 2 (manual Table 4-9)";
    return control;
  }
  control.table_index = b - 1;
  control.simpo = a == 10 ? SimpoOption::kWeightFlowOnly : static_cast<SimpoOption>(a);
  return control;
}

bool ThrustTable::IsValid(bool need_weight_flow, std::string* error) const {
  if (points < kThrustTableMinPoints || points > kThrustTableMaxPoints) {
    return Fail(error,
                "thrust-time table needs 2 to 25 points (TWD5), has " + std::to_string(points));
  }
  for (int i = 0; i < points; ++i) {
    const auto k = static_cast<size_t>(i);
    if (!std::isfinite(time_s[k]) || !std::isfinite(vacuum_thrust_lb[k]) ||
        !std::isfinite(weight_flow_lb_per_s[k])) {
      return Fail(error, "thrust-time table point " + std::to_string(i + 1) + " is not finite");
    }
    if (i > 0 && !(time_s[k] > time_s[k - 1])) {
      return Fail(error, "thrust-time table times (TWD7) must increase: point " +
                             std::to_string(i + 1) + " = " + model::FormatNumber(time_s[k]) +
                             " s after " + model::FormatNumber(time_s[k - 1]) + " s");
    }
  }
  if (need_weight_flow && !weight_flow_given) {
    return Fail(error,
                "the weight-flow table (TWD9) was not input but TWD10 = 0 selects it; give "
                "TWD9 or a constant vacuum Isp TWD10");
  }
  return true;
}

ThrustTables ThrustTablesFromData1(const model::ParameterSet& data1) {
  ThrustTables tables;
  for (int l = 0; l < kThrustTableCount; ++l) {
    ThrustTable& table = tables.tables[static_cast<size_t>(l)];
    // TRAJA 1408: XNP(L) = TWD5(L) + .1, truncated where used.
    const double points = data1.Get<"TWD5">({l + 1}) + 0.1;
    table.points = points >= 0.0 && points < 1000.0 ? static_cast<int>(points) : 0;
    for (int i = 0; i < kThrustTableMaxPoints; ++i) {
      const auto k = static_cast<size_t>(i);
      table.time_s[k] = data1.Get<"TWD7">({i + 1, l + 1});
      table.vacuum_thrust_lb[k] = data1.Get<"TWD8">({i + 1, l + 1});
      table.weight_flow_lb_per_s[k] = data1.Get<"TWD9">({i + 1, l + 1});
      if (table.weight_flow_lb_per_s[k] != 0.0) table.weight_flow_given = true;
    }
  }
  return tables;
}

SolidMotors SolidMotorsFromData2(const model::ParameterSet& data2) {
  SolidMotors solids;
  solids.count = data2.Get<"SOLID">();
  solids.thrust_constant_lb = data2.Get<"AS">();
  solids.thrust_slope_lb_per_s = data2.Get<"BS">();
  solids.vacuum_isp_s = data2.Get<"SISP">();
  solids.exit_area_in2 = data2.Get<"SAE">();
  return solids;
}

bool SectionPropulsion::IsValid(const ThrustTables& tables, std::string* error) const {
  const std::string where = "section " + std::to_string(section_number) + ": ";
  const PropulsionControl control = DecodeTwc(twc);
  if (!control.ok()) return Fail(error, where + control.message);
  if (control.simpo != simpo || control.table_index != table_index) {
    return Fail(error, where + "simpo/table_index do not match TWC = " + model::FormatNumber(twc));
  }
  const double constants[] = {twd11,
                              twd12,
                              twd13,
                              twd14_g,
                              twd2_s,
                              motor_groups,
                              cant_angle_deg,
                              exit_area_in2,
                              table_vacuum_isp_s,
                              gimac.k1_ft3_per_s2,
                              gimac.k2_ft3_per_s2,
                              gimac.k3_ft3_per_s2,
                              gimac.k4_ft3_per_s2};
  for (double value : constants) {
    if (!std::isfinite(value)) return Fail(error, where + "a propulsion constant is not finite");
  }
  if (!(std::isfinite(reference_pressure_psia) && reference_pressure_psia > 0.0)) {
    return Fail(error,
                where + "P0 must be positive, got " + model::FormatNumber(reference_pressure_psia));
  }
  if (IsLoadLimitOption(simpo)) {
    if (IsVacuumReferenced(simpo) && IsZero(twd12)) {
      return Fail(error, where + "input specific impulse is zero: SIMPO option " +
                             std::to_string(static_cast<int>(simpo)) + " needs TWD12 (I_vac)");
    }
    if (!IsVacuumReferenced(simpo) && IsZero(twd13)) {
      return Fail(error, where + "input specific impulse is zero: SIMPO option " +
                             std::to_string(static_cast<int>(simpo)) + " needs TWD13 (I_SL)");
    }
    if (solids_active()) {
      const double solid_values[] = {solids.count, solids.thrust_constant_lb,
                                     solids.thrust_slope_lb_per_s, solids.vacuum_isp_s,
                                     solids.exit_area_in2};
      for (double value : solid_values) {
        if (!std::isfinite(value)) return Fail(error, where + "a solid-motor input is not finite");
      }
      if (!(solids.vacuum_isp_s > 0.0)) {
        return Fail(error, where + "solid motors need SISP > 0, got " +
                               model::FormatNumber(solids.vacuum_isp_s));
      }
    }
  }
  if (uses_table()) {
    if (reference_section < 1 || reference_section > section_number) {
      return Fail(error, where + "TWD1 = " + std::to_string(reference_section) +
                             " must name this or an earlier section (1.." +
                             std::to_string(section_number) + ")");
    }
    std::string table_error;
    const ThrustTable& table = tables.tables[static_cast<size_t>(table_index)];
    if (!table.IsValid(IsZero(table_vacuum_isp_s), &table_error)) {
      return Fail(error, where + "table " + std::to_string(table_index + 1) + ": " + table_error);
    }
  }
  return true;
}

SectionPropulsionBuild MakeSectionPropulsion(const model::ParameterSet& data1, int section_number,
                                             const ThrustTables& tables,
                                             const SolidMotors& solids) {
  SectionPropulsionBuild build;
  SectionPropulsion& s = build.section;
  if (section_number < 1 || section_number > 15) {
    build.message = "section number " + std::to_string(section_number) + " is not 1..15";
    return build;
  }
  const int k = section_number;
  s.section_number = k;
  s.twc = data1.Get<"TWC">({k});
  const PropulsionControl control = DecodeTwc(s.twc);
  if (!control.ok()) {
    build.message = "section " + std::to_string(k) + ": " + control.message;
    return build;
  }
  s.simpo = control.simpo;
  s.table_index = control.table_index;
  s.twd11 = data1.Get<"TWD11">({k});
  s.twd12 = data1.Get<"TWD12">({k});
  s.twd13 = data1.Get<"TWD13">({k});
  s.twd14_g = data1.Get<"TWD14">({k});
  // TRAJA 1344: Q(47,K) = TWD1 + .1, truncated in PRPSN, at least 1 (3581-3582).
  // Sections beyond 15 are kept as 16 so that IsValid names them.
  const double reference = data1.Get<"TWD1">({k}) + 0.1;
  s.reference_section = !(reference >= 1.0) ? 1
                        : reference >= 16.0 ? 16
                                            : static_cast<int>(reference);
  s.twd2_s = data1.Get<"TWD2">({k});
  s.motor_groups = data1.Get<"TWD3">({k});
  s.cant_angle_deg = data1.Get<"TWD4">({k});
  s.exit_area_in2 = data1.Get<"TWD6">({k});
  s.table_vacuum_isp_s = data1.Get<"TWD10">({k});
  s.reference_pressure_psia = data1.Get<"P0">();
  s.solids = solids;
  // TRAJA: Q(27,K) = ATMC + .1; EQTNL 2570 tests Q(27,K) > 1.5.
  s.gimac_flow = data1.Get<"ATMC">({k}) + 0.1 > 1.5;
  s.gimac = {data1.Get<"GMC1">({k}), data1.Get<"GMC2">({k}), data1.Get<"GMC3">({k}),
             data1.Get<"GMC4">({k})};
  std::string error;
  if (!s.IsValid(tables, &error)) build.message = error;
  return build;
}

const char* PropulsionStatusName(PropulsionStatus status) {
  switch (status) {
    case PropulsionStatus::kOk:
      return "ok";
    case PropulsionStatus::kTableTimeAfterLastPoint:
      return "table_time_after_last_point";
    case PropulsionStatus::kZeroSpecificImpulse:
      return "zero_specific_impulse";
    case PropulsionStatus::kZeroWeight:
      return "zero_weight";
  }
  return "unknown";
}

double ThrustTableTime_s(const SectionPropulsion& section, const PropulsionState& state) {
  return state.time_since_reference_start_s - section.twd2_s;
}

PropulsionResult Evaluate(const SectionPropulsion& section, const ThrustTables& tables,
                          const PropulsionState& state) {
  PropulsionResult result;
  Part table_part;
  PropulsionStatus table_status = PropulsionStatus::kOk;
  double previous_thrust_lb = state.previous_thrust_lb;
  const bool table =
      section.uses_table() && section.table_index >= 0 && section.table_index < kThrustTableCount;
  if (table) {
    table_status = TablePart(section, tables.tables[static_cast<size_t>(section.table_index)],
                             state, &table_part);
    // In the combination the SIMPO part runs after the table has written its
    // thrust into Z(27) (PRPSN 3618, 3630-3633): options 8-9 then scale that.
    previous_thrust_lb = table_part.thrust_lb;
  }

  Part simpo_part;
  const PropulsionStatus simpo_status =
      SimpoPart(section, state, previous_thrust_lb, &simpo_part, &result.throttled, &result.solids);
  if (simpo_status != PropulsionStatus::kOk) {
    // PRPSN 993: everything zero, the table part is not added.
    PropulsionResult failed;
    failed.status = simpo_status;
    return failed;
  }
  result.status = table_status;
  if (!table) {
    result.thrust_lb = simpo_part.thrust_lb;
    result.weight_flow_lb_per_s = simpo_part.weight_flow_lb_per_s;
    result.specific_impulse_s = simpo_part.isp_s;
    return result;
  }
  if (section.simpo == SimpoOption::kWeightFlowOnly) {
    // A = 10 (PRPSN 991): TWD13 added to the flow, the table's Isp kept.
    result.thrust_lb = table_part.thrust_lb;
    result.weight_flow_lb_per_s = table_part.weight_flow_lb_per_s + section.twd13;
    result.specific_impulse_s = table_part.isp_s;
    return result;
  }
  // A = 1..9 (PRPSN 995).
  result.thrust_lb = simpo_part.thrust_lb + table_part.thrust_lb;
  result.weight_flow_lb_per_s = simpo_part.weight_flow_lb_per_s + table_part.weight_flow_lb_per_s;
  result.specific_impulse_s = QuotientOrZero(result.thrust_lb, result.weight_flow_lb_per_s);
  return result;
}

double GimacFlow_lb_per_s(const GimacCoefficients& k, double normal_force_coefficient,
                          double dynamic_pressure_psf, double mach_number,
                          double relative_velocity_ft_per_s) {
  if (relative_velocity_ft_per_s == 0.0) return 0.0;
  const double m = mach_number;
  const double polynomial =
      m * (k.k1_ft3_per_s2 * m * m + k.k2_ft3_per_s2 * m + k.k3_ft3_per_s2) + k.k4_ft3_per_s2;
  return 2.0 * normal_force_coefficient * dynamic_pressure_psf * polynomial /
         relative_velocity_ft_per_s;
}

}  // namespace sssp::trajectory
