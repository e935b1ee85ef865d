#include "engine/trajectory/flight.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <numbers>
#include <utility>

#include "engine/math/angles.h"
#include "engine/math/flags.h"
#include "engine/math/guarded_trig.h"

namespace sssp::trajectory {

using math::kDegPerRad;
using math::kRadPerDeg;
namespace {

bool IsLinearCotangent(int alpc) { return alpc >= 18 && alpc <= 21; }

/// Output 35, the total load in g: the yaw, axial (thrust + axial aerodynamic)
/// and normal forces over the weight, root-summed (EQTNL 2431, 2446-2448).
double TotalLoad_g(const AppliedForces& f, double weight_lb) {
  const double yaw = f.yaw_aero_lb / weight_lb;
  const double axial = (f.thrust_lb + f.axial_aero_lb) / weight_lb;
  const double normal = f.normal_aero_lb / weight_lb;
  return std::sqrt(yaw * yaw + axial * axial + normal * normal);
}

}  // namespace

namespace {

// The pieces of TrajectoryInputs, in the order a full build checks them (so
// that the first error is the same whichever pieces are built again): one
// bit each in TrajectoryInputsCache::readers_.
enum Piece : int {
  kMotionPiece,
  kAtmospherePiece,
  kAeroPiece,
  kThrustPiece,
  kPitchPiece,
  kInitialPiece,  // initial conditions and the targeting geometry set up from them
  kSectionCountPiece,
  kFirstSectionPiece,  // sections 1..15 follow
};
constexpr int kPieceCount = kFirstSectionPiece + kMaxSections;
constexpr std::uint32_t kAllPieces = (std::uint32_t{1} << kPieceCount) - 1;
constexpr std::uint32_t kSectionPieces = kAllPieces & ~((std::uint32_t{1} << kFirstSectionPiece) - 1);
// A section's settings also read the thrust tables, the initial radius and
// SEC (which sections must be usable): when those change, every section does.
constexpr std::uint32_t kPiecesSectionsUse =
    (1u << kThrustPiece) | (1u << kInitialPiece) | (1u << kSectionCountPiece);

// Builds one piece of `in` from `d`; false with the reason in *error.
bool BuildPiece(int piece, const model::ParameterSet& d, int fsec, const SolidMotors& solids,
                TrajectoryInputs* in, std::string* error) {
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    return false;
  };
  std::string why;
  switch (piece) {
    case kMotionPiece:
      in->motion = MotionConstantsFrom(d);
      if (!in->motion.earth.IsValid(&why)) return fail("Earth constants: " + why);
      return true;
    case kAtmospherePiece:
      in->atmosphere = atmosphere::AtmosphereTable::FromTrajectoryInput(d, &why);
      if (!in->atmosphere) return fail("atmosphere table: " + why);
      return true;
    case kAeroPiece:
      if (!AeroTables::BuildFromTrajectoryInput(d, &in->aero, &why))
        return fail("aerodynamic tables: " + why);
      return true;
    case kThrustPiece:
      in->thrust = ThrustTablesFromData1(d);
      return true;
    case kPitchPiece:
      in->pitch = PitchTablesFromInput(d);
      return true;
    case kInitialPiece: {
      auto initial = ComputeInitialConditions(d, &why);
      if (!initial) return fail("initial conditions: " + why);
      in->initial = *initial;
      in->geometry = BuildGeometrySetUp(d, in->initial.state, &why, in->initial.input_azimuth_deg);
      if (!in->geometry) return fail("targeting and radar geometry: " + why);
      return true;
    }
    case kSectionCountPiece:
      in->section_count = math::FlagValue(d.Get<"SEC">());
      if (in->section_count < 1 || in->section_count > kMaxSections) {
        return fail("SEC must be 1 to 15 sections");
      }
      return true;
    default:
      break;
  }
  const int k = piece - kFirstSectionPiece + 1;
  const size_t i = static_cast<size_t>(k - 1);
  in->sections[i] = SectionSettingsFrom(d, k, fsec);
  in->section_attitude[i] = SectionAttitudeFromInput(d, k);
  in->section_geometry[i] = GeometrySectionSettingsFrom(d, k);
  in->section_orbit[i] = OrbitOutputSettingsFrom(d, k, in->initial.state[state::kRadius]);
  auto aero_k = SectionAero::FromTrajectoryInput(d, k, &why);
  SectionPropulsionBuild propulsion = MakeSectionPropulsion(d, k, in->thrust, solids);
  // Only the sections flown must be usable; the others have no aerodynamics
  // or propulsion.
  if (k > in->section_count) {
    in->section_aero[i] = SectionAero{};
    in->section_propulsion[i] = SectionPropulsion{};
    return true;
  }
  const std::string where = "section " + std::to_string(k) + ": ";
  if (!aero_k) return fail(where + why);
  in->section_aero[i] = *aero_k;
  if (!propulsion.ok()) return fail(where + propulsion.message);
  in->section_propulsion[i] = propulsion.section;
  if (!in->section_attitude[i].IsValid(&why)) return fail(where + why);
  if (!in->sections[i].control.IsValid(&why)) return fail(where + why);
  if (!in->section_orbit[i].IsValid(&why)) return fail(where + why);
  return true;
}

}  // namespace

std::optional<TrajectoryInputs> BuildTrajectoryInputs(const model::ParameterSet& d, int fsec,
                                                      const SolidMotors& solids,
                                                      std::string* error) {
  TrajectoryInputs in;
  for (int piece = 0; piece < kPieceCount; ++piece) {
    if (!BuildPiece(piece, d, fsec, solids, &in, error)) return std::nullopt;
  }
  return in;
}

TrajectoryInputsCache::TrajectoryInputsCache(int fsec, const SolidMotors& solids,
                                             bool return_flight)
    : fsec_(fsec), solids_(solids), return_flight_(return_flight) {}

void TrajectoryInputsCache::Retarget(int fsec, const SolidMotors& solids, bool return_flight) {
  if (fsec == fsec_ && solids == solids_ && return_flight == return_flight_) return;
  fsec_ = fsec;
  solids_ = solids;
  return_flight_ = return_flight;
  data1_.reset();
}

bool TrajectoryInputsCache::BuildPieces(std::uint32_t pieces, std::string* error) {
  if (pieces & kPiecesSectionsUse) pieces |= kSectionPieces;
  model::ParameterSet& d = *data1_;
  bool ok = true;
  for (int piece = 0; piece < kPieceCount && ok; ++piece) {
    if (!(pieces & (std::uint32_t{1} << piece))) continue;
    // Reads accumulate: a piece built again may read elements it did not before.
    d.RecordReads(&readers_, std::uint32_t{1} << piece);
    ok = BuildPiece(piece, std::as_const(d), fsec_, solids_, inputs_.get(), error);
    ++pieces_built_;
  }
  d.RecordReads(nullptr, 0);
  return ok;
}

const TrajectoryInputs* TrajectoryInputsCache::For(const model::ParameterSet& data1,
                                                   std::string* error) {
  std::uint32_t stale = 0;
  if (!data1_ || data1_->block() != data1.block()) {
    data1_ = data1;
    readers_.assign(data1.storage().size(), 0);
    // Made where it lives, not as a temporary copied in: the inputs are tens
    // of kilobytes, and a cache that is never asked (the return flight of a
    // case without one) never makes them.
    inputs_ = std::make_unique<TrajectoryInputs>();
    inputs_->return_flight = return_flight_;
    stale = kAllPieces;
  } else {
    // Compared as bits: a NaN that stays a NaN is no change, -0 and 0 are.
    // What differs is copied into the set the inputs stand for, element by
    // element; a trial changes a few elements of thousands, so the whole
    // block is compared a run of kCompareRun elements at a time (one memcmp
    // each, not one a parameter) and only a run that differs element by
    // element. readers_ is indexed like the storage, so no parameter is named.
    constexpr size_t kCompareRun = 64;
    const std::span<const double> theirs = data1.storage();
    const std::span<double> mine = data1_->mutable_storage();
    for (size_t begin = 0; begin < theirs.size(); begin += kCompareRun) {
      const size_t end = std::min(theirs.size(), begin + kCompareRun);
      if (std::memcmp(&mine[begin], &theirs[begin], (end - begin) * sizeof(double)) == 0) continue;
      for (size_t i = begin; i < end; ++i) {
        if (std::bit_cast<std::uint64_t>(mine[i]) != std::bit_cast<std::uint64_t>(theirs[i])) {
          stale |= readers_[i];
          mine[i] = theirs[i];
        }
      }
    }
    if (stale == 0) return inputs_.get();
  }
  if (!BuildPieces(stale, error)) {
    data1_.reset();  // a piece is half-built: the next call starts afresh
    return nullptr;
  }
  return inputs_.get();
}

const LcsBlockContext* LcsBlockContext::Of(std::span<const LcsBlockContext> blocks, int section) {
  for (const LcsBlockContext& b : blocks) {
    if (section >= b.first_section && section <= b.last_section) return &b;
  }
  return nullptr;
}

GtsmModel::Memory GtsmModel::LaunchMemory(const TrajectoryInputs& inputs) {
  Memory m;
  m.entry.roll_deg = inputs.initial.roll_deg;
  m.entry.alpha_deg = inputs.initial.alpha_deg;
  m.entry.yaw_deg = inputs.initial.yaw_deg;
  m.entry.psi_deg = inputs.initial.pitch_attitude_deg;
  m.latest = m.entry;
  return m;
}

GtsmModel::GtsmModel(const TrajectoryInputs& inputs) : in_(inputs), m_(LaunchMemory(inputs)) {}

GtsmModel::GtsmModel(const TrajectoryInputs& inputs, const Memory& memory)
    : in_(inputs), m_(memory) {}

void GtsmModel::BeginSection(int section, double t_s, const State& y) {
  m_.section = section;
  const size_t i = static_cast<size_t>(section - 1);
  m_.section_start_time_s[i] = t_s;
  m_.section_start_psi_deg[i] = m_.latest.psi_deg;  // PS(K) = output 43 at the section start
  m_.section_start_gamma_deg = y[state::kFlightPathAngle];
  m_.section_start_azimuth_deg = y[state::kAzimuth];
  m_.entry = m_.latest;
  // A linear-cotangent segment is set up at its first section (TRAJB 2090-2104,
  // ANGLE 4199-4224); later LCS sections continue the same law. Inside an
  // iterated block the end time follows the block's L (docs/attitude.md).
  const SectionAttitude& a = in_.section_attitude[i];
  const bool continues =
      section > 1 && IsLinearCotangent(in_.section_attitude[i - 1].ALPC) && m_.lcs.ready();
  if (IsLinearCotangent(a.ALPC) && !continues) {
    LcsEndTimeInput end;
    end.start_time_s = t_s;
    end.ALPDT = a.ALPDT;
    std::array<double, kMaxSections> block_stgv{};
    if (const LcsBlockContext* block = LcsBlockContext::Of(lcs_blocks_, section)) {
      end.control_variables = block->control_variables;
      end.first_trajectory_of_block = block->first_trajectory;
      end.previous_end_time_s = block->previous_end_time_s;
      // L = 3: the section-end values STGV(K0..KB) and STGC(KB) of the block.
      const int last = std::max(section, block->last_section);
      for (int k = section; k <= last; ++k) {
        block_stgv[static_cast<size_t>(k - section)] =
            in_.sections[static_cast<size_t>(k - 1)].termination_value;
      }
      end.block_STGV =
          std::span<const double>(block_stgv.data(), static_cast<size_t>(last - section + 1));
      end.last_STGC = in_.sections[static_cast<size_t>(last - 1)].termination_code;
    }
    m_.lcs = SetUpLinearCotangent(a, section, t_s, LinearCotangentEndTime(end),
                                  y[state::kFlightPathAngle], m_.latest.psi_deg);
  }
}

AppliedForces GtsmModel::ForcesAt(double t_s, const State& y, const AttitudeAngles& angles) {
  const size_t i = static_cast<size_t>(m_.section - 1);
  const SectionPropulsion& p = in_.section_propulsion[i];
  AppliedForces f;
  f.roll_deg = angles.roll_deg;
  f.alpha_deg = angles.alpha_deg;
  f.yaw_deg = angles.yaw_deg;
  const double altitude = m_.outputs[8];
  if (now_.air.in_table()) {
    now_.aero = SectionForces(in_.aero, in_.section_aero[i], m_.section, in_.return_flight,
                              now_.q_psf, now_.mach, angles.alpha_deg, altitude, &m_.aero_hints);
  } else {
    now_.aero = AeroForces{};
  }
  f.axial_aero_lb = now_.aero.axial_force_lb;
  f.normal_aero_lb = now_.aero.normal_force_lb;
  f.yaw_aero_lb = now_.aero.yaw_force_lb;
  f.propulsion_on = p.propulsive();
  if (f.propulsion_on) {
    PropulsionState ps;
    ps.time_s = t_s;
    ps.time_since_reference_start_s =
        t_s - m_.section_start_time_s[static_cast<size_t>(p.reference_section - 1)];
    ps.ambient_pressure_psia = now_.air.pressure_psia;
    ps.weight_lb = y[state::kWeight];
    ps.axial_aero_force_lb = now_.aero.axial_force_lb;
    ps.previous_thrust_lb = m_.previous_thrust_lb;
    ps.table_interval_hint = &m_.thrust_hint;
    now_.propulsion = trajectory::Evaluate(p, in_.thrust, ps);
    f.thrust_lb = now_.propulsion.thrust_lb;
    f.weight_flow_lb_per_s = now_.propulsion.weight_flow_lb_per_s;
  } else {
    // No propulsion: a constant weight flow TWD13(K) and no thrust (EQTNL 2438).
    now_.propulsion = PropulsionResult{};
    f.weight_flow_lb_per_s = p.twd13;
  }
  if (p.gimac_flow && now_.aero.aerodynamics) {
    f.weight_flow_lb_per_s += GimacFlow_lb_per_s(p.gimac, now_.aero.normal_table_coefficient,
                                                 now_.q_psf, now_.mach, y[state::kVelocity]);
  }
  return f;
}

bool GtsmModel::Evaluate(double t_s, const State& y, bool end_of_step, State* dydt) {
  const size_t i = static_cast<size_t>(m_.section - 1);
  const SectionAttitude& a = in_.section_attitude[i];
  now_.out_of_range = false;

  // Attitude (ANGLE runs first and reads the Mach number of the last evaluation).
  AttitudeInputs ai;
  ai.time_s = t_s;
  ai.section_time_s = t_s - m_.section_start_time_s[i];
  ai.section_start_time_s = m_.section_start_time_s;
  ai.section_start_psi_deg = m_.section_start_psi_deg;
  ai.gamma_deg = y[state::kFlightPathAngle];
  ai.azimuth_deg = y[state::kAzimuth];
  ai.mach = m_.last_mach;
  ai.gamma_start_deg = m_.section_start_gamma_deg;
  ai.azimuth_start_deg = m_.section_start_azimuth_deg;
  ai.entry = m_.entry;
  ai.latest = m_.latest;
  now_.attitude = EvaluateAttitude(a, in_.pitch, m_.lcs, ai, &m_.pitch_hints);
  AttitudeAngles angles = now_.attitude.angles;

  // Geometry and atmosphere. The state's sines and cosines serve every use below.
  const StateTrig trig = TrigOf(y, &trig_memo_);
  const double latitude_rad = y[state::kLatitude] * kRadPerDeg;
  const double surface =
      earth::SurfaceRadius_ft(in_.motion.earth, latitude_rad, trig.sin_phi, trig.cos_phi);
  const double altitude = y[state::kRadius] - surface;
  m_.outputs[8] = altitude;
  now_.air = atmosphere::AtmosphereSample{};
  now_.mach = now_.q_psf = 0.0;
  if (in_.section_aero[i].atmc >= 1) {
    now_.air = in_.atmosphere->Sample(altitude, &m_.atmosphere_hint);
    if (now_.air.out_of_range()) {
      now_.out_of_range = true;
      if (end_of_step) problem_ = in_.atmosphere->OutOfRangeMessage(altitude);
    } else if (now_.air.in_table()) {
      now_.mach = atmosphere::MachNumber(y[state::kVelocity], now_.air.speed_of_sound_ft_per_s);
      now_.q_psf = atmosphere::DynamicPressure_psf(now_.air.pressure_psia, now_.mach);
    }
  }
  // The design dynamic pressure: the largest q of the mated flight, sections 1-3 (EQTNL 2356).
  if (m_.section <= 3 && now_.q_psf > m_.max_q_psf) {
    m_.max_q_psf = now_.q_psf;
    m_.max_q_time_s = t_s;
  }

  // Transition flight: the roll or the angle of attack that holds gamma-dot = GDOT.
  State trial;
  auto gamma_dot = [&](double sigma_deg, double alpha_deg) {
    AttitudeAngles trial_angles = angles;
    trial_angles.roll_deg = sigma_deg;
    trial_angles.alpha_deg = alpha_deg;
    const AppliedForces f = ForcesAt(t_s, y, trial_angles);
    StateDerivative(in_.motion, t_s, y, trig, f, now_.q_psf, &trial, nullptr, &trig_memo_);
    return trial[state::kFlightPathAngle];
  };
  if (UsesAlphaForGammaDot(a)) {
    const bool first_stage = !end_of_step && m_.have_finalized && t_s == m_.finalized_t_s;
    const double tolerance = GammaDotToleranceFromForce(
        a.TOL7_lb, y[state::kWeight], y[state::kVelocity], in_.motion.G0_ft_per_s2);
    const AlphaForGammaDotResult found =
        SolveAlphaForGammaDot(a, AlphaSearchStart(a, first_stage, m_.latest.alpha_deg),
                              angles.roll_deg, tolerance, gamma_dot);
    angles.alpha_deg = found.alpha_deg;
    angles.psi_deg = PitchAttitudeFromAngles(y[state::kFlightPathAngle], angles.roll_deg,
                                             angles.alpha_deg, angles.yaw_deg);
  } else if (UsesRollForGammaDot(a)) {
    const bool aero_on = now_.air.in_table() && altitude < in_.section_aero[i].altq_ft;
    angles.roll_deg = SolveRollForGammaDot(a, angles.alpha_deg, aero_on, gamma_dot).roll_deg;
    angles.psi_deg = PitchAttitudeFromAngles(y[state::kFlightPathAngle], angles.roll_deg,
                                             angles.alpha_deg, angles.yaw_deg);
  }

  const AppliedForces forces = ForcesAt(t_s, y, angles);
  // The output values only where the output parameters are computed: the end of a step.
  MotionValues mv;
  StateDerivative(in_.motion, t_s, y, trig, forces, now_.q_psf, dydt, end_of_step ? &mv : nullptr,
                  &trig_memo_);
  m_.previous_thrust_lb = forces.thrust_lb;
  m_.latest = angles;
  m_.last_mach = now_.mach;
  // The largest total load of the booster return (EQTNL 2448-2451, SV(42)): at
  // every evaluation, the integrator's intermediate stages and rejected steps too.
  const double load_g = TotalLoad_g(forces, y[state::kWeight]);
  if (in_.return_flight && load_g > m_.max_load_g) m_.max_load_g = load_g;
  if (!end_of_step) return true;

  // Table arguments out of range end the case only here, at the end of a step.
  if (now_.aero.out_of_range && problem_.empty()) {
    problem_ = "aerodynamic table argument out of range in section " + std::to_string(m_.section);
  }
  if (EndsCaseAtCompletedStep(now_.attitude.status) && problem_.empty()) {
    problem_ = std::string("attitude: ") + AttitudeStatusName(now_.attitude.status);
  }
  if (!now_.propulsion.ok() && problem_.empty()) {
    problem_ = std::string("propulsion: ") + PropulsionStatusName(now_.propulsion.status);
  }
  const bool ok = problem_.empty();

  // The output parameters (EQTNL), in the manual's units.
  OutputVector& z = m_.outputs;
  const double w = y[state::kWeight];
  z[-1] = t_s;
  z[0] = t_s - m_.section_start_time_s[i];
  for (int s = 0; s < 7; ++s) z[s + 1] = y[s];
  z[8] = altitude;
  z[9] = now_.q_psf;
  z[10] = mv.gravity.magnitude_ft_per_s2;
  z[11] = angles.roll_deg;
  z[12] = angles.alpha_deg;
  z[13] = angles.yaw_deg;
  z[14] = surface;
  z[15] = mv.gravity.radial_ft_per_s2;
  z[16] = mv.gravity.meridional_ft_per_s2;
  for (int s = 0; s < 4; ++s) z[17 + s] = y[state::kIdealVelocity + s];
  z[21] = now_.aero.yaw_coefficient;
  z[22] = now_.aero.axial_table_coefficient;
  z[23] = now_.aero.normal_table_coefficient;
  z[24] = forces.yaw_aero_lb;
  z[25] = forces.axial_aero_lb;
  z[26] = forces.normal_aero_lb;
  z[27] = forces.thrust_lb;
  z[28] = forces.thrust_lb + forces.axial_aero_lb;
  z[29] = forces.yaw_aero_lb / w;
  z[30] = forces.axial_aero_lb / w;
  z[31] = forces.normal_aero_lb / w;
  z[32] = forces.thrust_lb / w;
  z[33] = z[28] / w;
  z[34] = std::sqrt(z[29] * z[29] + z[30] * z[30] + z[31] * z[31]);
  z[35] = load_g;
  z[36] = now_.air.pressure_psia;
  z[37] = now_.air.speed_of_sound_ft_per_s;
  z[38] = y[state::kVelocity] * now_.q_psf;
  z[39] = y[state::kHeating];
  z[40] = now_.mach;
  z[41] = mv.inertial_velocity_ft_per_s;
  z[42] = mv.inertial_flight_path_angle_deg;
  z[43] = angles.psi_deg;
  z[44] = mv.force_azimuth_lb;
  z[45] = mv.force_velocity_lb;
  z[46] = mv.force_flight_path_lb;
  z[47] = forces.weight_flow_lb_per_s;
  z[48] = now_.propulsion.specific_impulse_s;
  {
    // Inertial azimuth (EQTNL 2619-2625), from the inertial velocity's components.
    const InertialComponents inertial = InertialVelocityComponents(in_.motion.earth, y, trig);
    const double east = inertial.east_ft_per_s, north = inertial.north_ft_per_s;
    const double horizontal = z[41] * std::cos(z[42] * kRadPerDeg);
    if (std::fabs(horizontal) < 1e-7) {
      z[65] = 0.0;
    } else {
      z[65] = math::AcosSnapped_deg(north / horizontal);
      if (east < 0.0) z[65] = 360.0 - z[65];
    }
  }
  z[92] = atmosphere::LogDynamicPressure(now_.q_psf, altitude, y[state::kVelocity]);
  // The optional groups: orbital elements, impact point, orbit targeting (ORB,
  // HANM); downrange, cross range, radar, vectors, target site (CRGF, WOUT, ZOUT).
  ComputeOrbitOutputs(in_.motion, in_.section_orbit[i], t_s, y, &z);
  GeometryInputs geometry_inputs;
  geometry_inputs.azimuth_rate_deg_per_s = (*dydt)[state::kAzimuth];
  geometry_inputs.state_trig = &trig;
  ComputeGeometryOutputs(*in_.geometry, in_.section_geometry[i], t_s, y, geometry_inputs, &z);
  return ok;
}

bool GtsmModel::Derivative(double t_s, const State& y, State* dydt) {
  return Evaluate(t_s, y, false, dydt);
}

bool GtsmModel::Finalize(double t_s, const State& y) {
  problem_.clear();
  State dydt;
  const bool ok = Evaluate(t_s, y, true, &dydt);
  // Output 78, the effective pitch rate: the law's rate, or psi's change since
  // the last kept point (EQTNL 2588-2603).
  if (now_.attitude.pitch_rate_source == PitchRateSource::kFiniteDifference) {
    m_.outputs[78] = m_.have_finalized
                         ? FiniteDifferencePitchRate(m_.latest.psi_deg, t_s, m_.finalized_psi_deg,
                                                     m_.finalized_t_s)
                         : 0.0;
  } else {
    m_.outputs[78] = now_.attitude.pitch_rate_deg_per_s;
  }
  m_.finalized_t_s = t_s;
  m_.finalized_psi_deg = m_.latest.psi_deg;
  m_.have_finalized = true;
  return ok && AllFinite(dydt);
}

TrajectoryResult FlySections(const TrajectoryInputs& inputs, const FlightPlan& plan,
                             const FlightBudget& budget, FlightRecorder* recorder,
                             FlightCheckpoint* end_state) {
  TrajectoryResult result;
  FlySections(inputs, plan, budget, recorder, end_state, &result);
  return result;
}

void ClearKeepingStorage(TrajectoryResult* result) {
  // Everything afresh but the storage of the vectors and strings.
  std::vector<SectionResult> sections = std::move(result->sections);
  std::vector<AttitudeAngles> attitudes = std::move(result->section_end_attitudes);
  std::string input_error = std::move(result->input_error), message = std::move(result->message);
  sections.clear();
  attitudes.clear();
  input_error.clear();
  message.clear();
  *result = TrajectoryResult{};
  result->sections = std::move(sections);
  result->section_end_attitudes = std::move(attitudes);
  result->input_error = std::move(input_error);
  result->message = std::move(message);
}

void FlySections(const TrajectoryInputs& inputs, const FlightPlan& plan, const FlightBudget& budget,
                 FlightRecorder* recorder, FlightCheckpoint* end_state,
                 TrajectoryResult* result_out) {
  TrajectoryResult& result = *result_out;
  ClearKeepingStorage(&result);
  result.sections.reserve(kMaxSections);
  result.section_end_attitudes.reserve(kMaxSections);
  const int first = plan.first_section, last = plan.last_section;
  if (first < 1 || last > inputs.section_count || last < first ||
      (plan.start == nullptr && first != 1) ||
      (plan.start != nullptr && plan.start->next_section != first)) {
    result.input_error = "sections " + std::to_string(first) + " to " + std::to_string(last) +
                         " cannot be flown from the given start";
    return;
  }
  GtsmModel model = plan.start ? GtsmModel(inputs, plan.start->model) : GtsmModel(inputs);
  model.set_lcs_blocks(plan.lcs_blocks);
  GtsmIntegrator integrator(ModelDerivative<GtsmModel>{&model},
                            inputs.sections[static_cast<size_t>(first - 1)].control);
  double t = plan.start ? plan.start->t_s : inputs.initial.t0_s;
  State y = plan.start ? plan.start->y : inputs.initial.state;
  if (plan.start) integrator.set_below_minimum_events(plan.start->below_minimum_events);
  for (int k = first; k <= last; ++k) {
    const SectionSettings& settings = inputs.sections[static_cast<size_t>(k - 1)];
    result.sections.push_back(FlySection(settings, model, integrator, budget, &t, &y, recorder));
    result.section_end_attitudes.push_back(model.memory().latest);
    const SectionResult& section = result.sections.back();
    if (section.end == SectionEnd::kAborted) {
      result.failure = section.failure;
      result.message = section.message;
      break;
    }
    ApplySectionEnd(settings, &y);
  }
  result.t_end_s = t;
  result.y_end = y;
  result.end_outputs = model.outputs();
  result.derivative_evaluations = integrator.statistics().derivative_evaluations;
  result.steps = integrator.statistics().steps_taken;
  result.max_q_psf = model.max_q_psf();
  result.max_load_g = model.memory().max_load_g;
  if (model.lcs().ready()) result.lcs_end_time_s = model.lcs().end_time_s;
  if (end_state && result.succeeded()) {
    end_state->next_section = last + 1;
    end_state->t_s = t;
    end_state->y = y;
    end_state->model = model.memory();
    end_state->below_minimum_events = integrator.below_minimum_events();
  }
}

TrajectoryResult FlyTrajectory(const model::ParameterSet& data1, int fsec,
                               const FlightBudget& budget, FlightRecorder* recorder) {
  std::string error;
  std::optional<TrajectoryInputs> inputs =
      BuildTrajectoryInputs(data1, fsec, SolidMotors{}, &error);
  if (!inputs) {
    TrajectoryResult result;
    result.input_error = error;
    return result;
  }
  FlightPlan plan;
  plan.last_section = std::min(inputs->section_count, kAscentSectionCount);
  return FlySections(*inputs, plan, budget, recorder, nullptr);
}

}  // namespace sssp::trajectory
