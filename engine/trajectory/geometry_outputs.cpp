#include "engine/trajectory/geometry_outputs.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/math/angles.h"
#include "engine/math/flags.h"
#include "engine/math/guarded_trig.h"
#include "engine/trajectory/initial_conditions.h"

namespace sssp::trajectory {

using math::kDegPerRad;
using math::kRadPerDeg;
namespace {

// EQTNL/TRAJA TEST1: a cross product of unit vectors or a distance in ft below
// it counts as zero.
constexpr double kZeroTest = 1.0e-7;
// QARG's TEST2: arcsine/arccosine arguments at or beyond it in magnitude give
// exactly +-90 deg, or 0 / 180 deg.
// Above this |cos| the target miss angle comes from the arcsine of the cross
// product (EQTNL 2990).
constexpr double kMissAngleCosineSwitch = 0.95;
// Within this many degrees of a pole the computed GTIP is not used (TRAJA 1598).
constexpr double kPolarLaunchLatitude_deg = 89.995;

// TRAJA stores every option flag as the input + 0.1 (V(56) = ZOUT + .1, Q(69,K)
// = WOUT(K) + .1, VQ(32,M) = CRGF(M) + .1, ...; TRAJA 1278, 1362-1384) and the
// tests compare that with .5, 1.5, 2.5.
double StoredFlag(double input) { return input + 0.1; }

// TRAN1: components along (beta, V, gamma) of the velocity frame -> local east,
// north, up. beta the azimuth clockwise from north, gamma the elevation.
Eigen::Vector3d VelocityFrameToLocal(double along_beta, double along_v, double along_gamma,
                                     double sin_gamma, double cos_gamma, double sin_beta,
                                     double cos_beta) {
  return {
      along_beta * cos_beta + along_v * sin_beta * cos_gamma - along_gamma * sin_beta * sin_gamma,
      -along_beta * sin_beta + along_v * cos_beta * cos_gamma - along_gamma * cos_beta * sin_gamma,
      along_v * sin_gamma + along_gamma * cos_gamma};
}

// TRAN2: local east, north, up at (phi, lam) -> Earth-fixed components.
Eigen::Vector3d LocalToEarthFixed(const Eigen::Vector3d& enu, double sin_phi, double cos_phi,
                                  double sin_lam, double cos_lam) {
  const double e = enu.x(), n = enu.y(), u = enu.z();
  return {-e * sin_lam - n * cos_lam * sin_phi + u * cos_lam * cos_phi,
          e * cos_lam - n * sin_lam * sin_phi + u * sin_lam * cos_phi, n * cos_phi + u * sin_phi};
}

// A rotation of axes about axis 3 (z) by an angle with this sine and cosine.
Eigen::Matrix3d AxesAboutZ(double s, double c) {
  Eigen::Matrix3d m;
  m << c, s, 0.0, -s, c, 0.0, 0.0, 0.0, 1.0;
  return m;
}

// A rotation of axes about axis 2 (y), TRAN3's middle rotation.
Eigen::Matrix3d AxesAboutY(double s, double c) {
  Eigen::Matrix3d m;
  m << c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c;
  return m;
}

// The polar radius TRAJA uses: B, or A when B > A - 1 ft or B < 1 ft (TRAJA 1276).
double EffectivePolarRadius_ft(const earth::EarthConstants& e) {
  return (e.B_ft > e.A_ft - 1.0 || e.B_ft < 1.0) ? e.A_ft : e.B_ft;
}

// Table 4-1 from the dot product L.T and (L x T)_z (TRAJA 1537-1550). Sets
// *degenerate when |L.T| > TEST2: then TRAJA takes (L x T)_z as 0 afterwards.
double RangeAngleFrom(double cos_range, double cross_z, double azimuth_deg, bool* degenerate) {
  if (std::abs(cos_range) > math::kArgumentSnap) {
    *degenerate = true;
    return cos_range > 0.0 ? 0.0 : 180.0;
  }
  *degenerate = false;
  double range = math::AcosClamped_deg(cos_range);
  if ((azimuth_deg - 180.0) * cross_z > 0.0) range = 360.0 - range;
  return range;
}

bool AllFinite(std::initializer_list<double> values) {
  return std::all_of(values.begin(), values.end(), [](double v) { return std::isfinite(v); });
}

}  // namespace

bool GeometryDefinition::IsValid(std::string* error) const {
  auto fail = [&](const char* why) {
    if (error) *error = why;
    return false;
  };
  std::string why;
  if (!earth.IsValid(&why)) {
    if (error) *error = "Earth constants: " + why;
    return false;
  }
  if (!AllFinite({G0_ft_per_s2, launch_latitude_deg, launch_longitude_deg, launch_radius_ft,
                  launch_azimuth_deg, input_azimuth_deg, ZOUT, AZMI_deg, GTIP_deg,
                  CNV3_ft_per_nmi})) {
    return fail("a geometry input (launch point, azimuth, ZOUT, AZMI, GTIP, CNV3) is not finite");
  }
  for (const TargetDefinition& t : targets) {
    if (!AllFinite({t.CRGF, t.TLAT_deg, t.TLNG_deg, t.RDALT_ft})) {
      return fail("a targeting input (CRGF, TLAT, TLNG, RDALT) is not finite");
    }
  }
  if (!(launch_radius_ft > 0.0)) return fail("the launch radius is not positive");
  if (!(CNV3_ft_per_nmi > 0.0)) return fail("CNV3 (ft per n.mi.) is not positive");
  return true;
}

GeometryDefinition GeometryDefinitionFrom(const model::ParameterSet& d, const State& y0,
                                          std::optional<double> input_azimuth_deg) {
  GeometryDefinition g;
  const MotionConstants motion = MotionConstantsFrom(d);
  g.earth = motion.earth;
  g.G0_ft_per_s2 = motion.G0_ft_per_s2;
  g.launch_latitude_deg = y0[state::kLatitude];
  g.launch_longitude_deg = y0[state::kLongitude];
  g.launch_radius_ft = y0[state::kRadius];
  g.launch_azimuth_deg = y0[state::kAzimuth];
  g.input_azimuth_deg = input_azimuth_deg.value_or(y0[state::kAzimuth]);
  for (int m = 1; m <= kTargetBlockCount; ++m) {
    TargetDefinition& t = g.targets[static_cast<std::size_t>(m - 1)];
    t.CRGF = d.Get<"CRGF">({m});
    t.TLAT_deg = d.Get<"TLAT">({m});
    t.TLNG_deg = d.Get<"TLNG">({m});
    t.RDALT_ft = d.Get<"RDALT">({m});
  }
  g.ZOUT = d.Get<"ZOUT">();
  g.AZMI_deg = d.Get<"AZMI">();
  g.GTIP_deg = d.Get<"GTIP">();
  g.CNV3_ft_per_nmi = d.Get<"CNV3">();
  return g;
}

Eigen::Vector3d EarthFixedUnitVector(double latitude_deg, double longitude_deg) {
  const double phi = latitude_deg * kRadPerDeg, lam = longitude_deg * kRadPerDeg;
  return {std::cos(phi) * std::cos(lam), std::cos(phi) * std::sin(lam), std::sin(phi)};
}

double TargetRangeAngle_deg(const Eigen::Vector3d& launch_unit, const Eigen::Vector3d& target_unit,
                            double azimuth_deg) {
  bool degenerate = false;
  return RangeAngleFrom(launch_unit.dot(target_unit), launch_unit.cross(target_unit).z(),
                        azimuth_deg, &degenerate);
}

double TargetRangeAngle_deg(double launch_latitude_deg, double launch_longitude_deg,
                            double target_latitude_deg, double target_longitude_deg,
                            double azimuth_deg) {
  return TargetRangeAngle_deg(EarthFixedUnitVector(launch_latitude_deg, launch_longitude_deg),
                              EarthFixedUnitVector(target_latitude_deg, target_longitude_deg),
                              azimuth_deg);
}

double GeodeticTipAngle_deg(const earth::EarthConstants& earth, double latitude_deg) {
  const double ratio = earth.A_ft / EffectivePolarRadius_ft(earth);
  return std::atan(ratio * ratio * std::tan(latitude_deg * kRadPerDeg)) * kDegPerRad - latitude_deg;
}

std::optional<GeometrySetUp> BuildGeometrySetUp(const GeometryDefinition& def, std::string* error) {
  if (!def.IsValid(error)) return std::nullopt;
  GeometrySetUp s;
  s.definition = def;
  const double lam0 = def.launch_longitude_deg * kRadPerDeg;
  s.launch_unit = EarthFixedUnitVector(def.launch_latitude_deg, def.launch_longitude_deg);
  s.sin_launch_longitude = std::sin(lam0);
  s.cos_launch_longitude = std::cos(lam0);
  const Eigen::Vector3d& l = s.launch_unit;
  const double a = def.earth.A_ft, b = EffectivePolarRadius_ft(def.earth);

  // The target vectors (TRAJA 1522-1572).
  for (std::size_t i = 0; i < s.targets.size(); ++i) {
    const TargetDefinition& in = def.targets[i];
    TargetGeometry& t = s.targets[i];
    const double crgf = StoredFlag(in.CRGF);
    if (crgf < 0.5) continue;
    t.defined = true;
    t.CRGF = in.CRGF;
    const double phi = in.TLAT_deg * kRadPerDeg, lam = in.TLNG_deg * kRadPerDeg;
    const double sp = std::sin(phi), cp = std::cos(phi);
    t.sin_longitude = std::sin(lam);
    t.cos_longitude = std::cos(lam);
    t.unit = {cp * t.cos_longitude, cp * t.sin_longitude, sp};
    t.surface_radius_ft = 1.0 / std::sqrt((cp / a) * (cp / a) + (sp / b) * (sp / b));
    t.site_radius_ft = in.RDALT_ft + t.surface_radius_ft;

    Eigen::Vector3d n = l.cross(t.unit);  // normal of the launch-target plane
    bool degenerate = false;
    t.range_angle_deg = RangeAngleFrom(l.dot(t.unit), n.z(), def.input_azimuth_deg, &degenerate);
    if (degenerate) n.z() = 0.0;  // TRAJA zeroes LTZ with the range angle
    // IFIX(VQ(32,M)) picks VQ(24 + IFIX, M): EC1, EC2, EC3 for CRGF 1-3; none above 3.5.
    const int ivar = static_cast<int>(crgf);
    t.end_condition = (crgf <= 3.5 && ivar >= 1) ? ivar : 0;

    // Azimuth of the great circle toward the target at the launch point: the
    // cosine is the normal's component along -east at L (TRAJA 1554-1572).
    const double toward_south_west =
        n.x() * s.sin_launch_longitude - n.y() * s.cos_launch_longitude;
    const double norm = n.norm();
    if (norm < kZeroTest) {
      t.azimuth_from_launch_deg = def.input_azimuth_deg;
      t.azimuth_from_launch_360_deg = def.input_azimuth_deg;
      continue;
    }
    const double c = toward_south_west / norm;
    if (c > math::kArgumentSnap) {
      t.azimuth_from_launch_deg = toward_south_west < 0.0 ? 180.0 : 0.0;
      t.azimuth_from_launch_360_deg = t.azimuth_from_launch_deg;
      continue;
    }
    t.azimuth_from_launch_deg = math::AcosClamped_deg(c);
    t.azimuth_from_launch_360_deg =
        n.z() < 0.0 ? 360.0 - t.azimuth_from_launch_deg : t.azimuth_from_launch_deg;
  }

  // The J1-J2-J3 frame (TRAJA 1595-1608; TRAJB 2134-2137), only with ZOUT >= 1.
  if (StoredFlag(def.ZOUT) >= 0.5) {
    JFrameAngles& j = s.j_frame;
    const double lat0 = def.launch_latitude_deg;
    if (def.GTIP_deg < kComputedFrameAngle_deg) {
      j.GTIP_deg = def.GTIP_deg;
    } else if (std::abs(lat0) > kPolarLaunchLatitude_deg) {
      // J3 along the polar axis: tip 0 (north) or 180 deg (south).
      j.GTIP_deg = lat0 >= 0.0 ? 90.0 - lat0 : -90.0 - lat0;
    } else {
      j.GTIP_deg = GeodeticTipAngle_deg(def.earth, lat0);
    }
    if (def.GTIP_deg >= kComputedFrameAngle_deg && std::abs(lat0) > kPolarLaunchLatitude_deg) {
      j.sin_tip = 0.0;
      j.cos_tip = lat0 >= 0.0 ? 1.0 : -1.0;
    } else {
      const double tip = (90.0 - lat0 - j.GTIP_deg) * kRadPerDeg;
      j.sin_tip = std::sin(tip);
      j.cos_tip = std::cos(tip);
    }
    j.AZMI_deg = def.AZMI_deg > kComputedFrameAngle_deg ? def.launch_azimuth_deg : def.AZMI_deg;
    const double twist = (180.0 - j.AZMI_deg) * kRadPerDeg;
    j.sin_twist = std::sin(twist);
    j.cos_twist = std::cos(twist);
  }
  return s;
}

std::optional<GeometrySetUp> BuildGeometrySetUp(const model::ParameterSet& data1,
                                                const State& initial_state, std::string* error,
                                                std::optional<double> input_azimuth_deg) {
  return BuildGeometrySetUp(GeometryDefinitionFrom(data1, initial_state, input_azimuth_deg), error);
}

std::array<int, kGeometrySectionCount> TargetBlocksBySection(
    const std::array<GisBlockLayout, kTargetBlockCount>& blocks, int section_count) {
  std::array<int, kGeometrySectionCount> of_section{};
  auto assign = [&](int first, int last, int block) {
    for (int k = std::max(first, 1); k <= std::min(last, kGeometrySectionCount); ++k) {
      of_section[static_cast<std::size_t>(k - 1)] = block;
    }
  };
  const int sections = std::clamp(section_count, 0, kGeometrySectionCount);
  // Two GTSM calls: ascent (blocks 1-2, sections 1..7) and return (3-4, 8..SEC).
  struct Phase {
    int first_block, first_section, last_section;
  };
  const Phase phases[] = {{1, 1, kAscentSectionCount}, {3, kAscentSectionCount + 1, sections}};
  for (const Phase& phase : phases) {
    int current = 0;  // GTSM sets V(68) = 0: no target until a block takes over
    int ka = phase.first_section;
    const int lsec = phase.last_section;
    for (int m = phase.first_block; m < phase.first_block + 2 && ka <= lsec; ++m) {
      const GisBlockLayout& b = blocks[static_cast<std::size_t>(m - 1)];
      const double gis = StoredFlag(b.GIS), crgf = StoredFlag(b.CRGF);
      if (gis <= 0.5 && crgf <= 0.5) continue;
      current = m;
      const int islct = static_cast<int>(gis);
      if (islct < 1) continue;
      int icv[3];
      for (int k = 0; k < 3; ++k) {
        const int code = static_cast<int>(StoredFlag(b.CVN[static_cast<std::size_t>(k)]));
        icv[k] = code - (code / 100) * 100;  // the primary section: last two digits
      }
      int ecn[3];
      for (int k = 0; k < 3; ++k) {
        ecn[k] = static_cast<int>(StoredFlag(b.ECN[static_cast<std::size_t>(k)]));
      }
      // Computed GO TOs on ISLCT (GTSM 1841, 1864); past 8 they fall through to option 1.
      const bool three_controls = islct == 3 || islct == 5;
      const bool two_controls = islct == 2 || islct == 4 || (islct >= 6 && islct <= 8);
      const int karg = three_controls ? std::min({icv[0], icv[1], icv[2]})
                       : two_controls ? std::min(icv[0], icv[1])
                                      : icv[0];
      if (karg > lsec) break;         // GTSM 997: the rest of the phase keeps this block
      assign(ka, karg - 1, current);  // the sections before the first control section
      ka = std::max(ka, karg);
      const bool three_ends = islct == 3 || (islct >= 5 && islct <= 8);
      const bool two_ends = islct == 2 || islct == 4;
      const int kb = three_ends ? std::max({ecn[0], ecn[1], ecn[2]})
                     : two_ends ? std::max(ecn[0], ecn[1])
                                : ecn[0];
      if (kb > lsec) break;
      assign(ka, kb, current);
      ka = kb + 1;
    }
    assign(ka, lsec, current);
  }
  return of_section;
}

std::array<int, kGeometrySectionCount> TargetBlocksBySection(const model::ParameterSet& d) {
  std::array<GisBlockLayout, kTargetBlockCount> blocks;
  for (int m = 1; m <= kTargetBlockCount; ++m) {
    GisBlockLayout& b = blocks[static_cast<std::size_t>(m - 1)];
    b.GIS = d.Get<"GIS">({m});
    b.CRGF = d.Get<"CRGF">({m});
    b.CVN = {d.Get<"CVN1">({m}), d.Get<"CVN2">({m}), d.Get<"CVN3">({m})};
    b.ECN = {d.Get<"ECN1">({m}), d.Get<"ECN2">({m}), d.Get<"ECN3">({m})};
  }
  return TargetBlocksBySection(blocks, math::FlagValue(d.Get<"SEC">()));
}

GeometrySectionSettings GeometrySectionSettingsFrom(const model::ParameterSet& d, int section) {
  GeometrySectionSettings s;
  s.WOUT = d.Get<"WOUT">({section});
  s.keep_angle_cycles = StoredFlag(d.Get<"PRIF">({section})) >= 0.5;
  if (section >= 1 && section <= kGeometrySectionCount) {
    s.target_block = TargetBlocksBySection(d)[static_cast<std::size_t>(section - 1)];
  }
  return s;
}

Eigen::Matrix3d EarthFixedToJFrame(const GeometrySetUp& setup, double t_s) {
  const GeometryDefinition& def = setup.definition;
  const JFrameAngles& j = setup.j_frame;
  // The J frame is fixed in inertial space; the Earth has turned WE t since t = 0.
  const double spin = (def.launch_longitude_deg - def.earth.WE_deg_per_s * t_s) * kRadPerDeg;
  return AxesAboutZ(j.sin_twist, j.cos_twist) * AxesAboutY(j.sin_tip, j.cos_tip) *
         AxesAboutZ(std::sin(spin), std::cos(spin));
}

void ComputeGeometryOutputs(const GeometrySetUp& setup, const GeometrySectionSettings& settings,
                            double t_s, const State& y, const GeometryInputs& extra,
                            OutputVector* z) {
  OutputVector& out = *z;
  const GeometryDefinition& def = setup.definition;
  const double r = y[state::kRadius], v = y[state::kVelocity];
  const double lam = y[state::kLongitude] * kRadPerDeg;
  const StateTrig trig = extra.state_trig != nullptr ? *extra.state_trig : TrigOf(y);
  const double sg = trig.sin_gamma, cg = trig.cos_gamma;
  const double sb = trig.sin_beta, cb = trig.cos_beta;
  const double sp = trig.sin_phi, cp = trig.cos_phi;
  const double sl = std::sin(lam), cl = std::cos(lam);
  const Eigen::Vector3d p(cp * cl, cp * sl, sp);  // the vehicle's unit radius vector
  const Eigen::Vector3d& l = setup.launch_unit;

  // Optional vector components (EQTNL 2896-2945).
  const double zout = StoredFlag(def.ZOUT);
  if (zout >= 0.5) {
    const double per_weight = def.G0_ft_per_s2 / y[state::kWeight];
    const Eigen::Vector3d applied_local = VelocityFrameToLocal(
        per_weight * out[44], per_weight * out[45], per_weight * out[46], sg, cg, sb, cb);
    const Eigen::Vector3d gravity_local(0.0, out[16], -out[15]);
    const Eigen::Vector3d position = r * p;
    const Eigen::Matrix3d to_j = EarthFixedToJFrame(setup, t_s);
    auto put = [&](int first_code, const Eigen::Vector3d& value) {
      for (int i = 0; i < 3; ++i) out[first_code + i] = value[i];
    };
    auto earth_fixed = [&](const Eigen::Vector3d& local) {
      return LocalToEarthFixed(local, sp, cp, sl, cl);
    };
    if (zout <= 2.5) {
      // Earth-fixed position and relative velocity; applied + gravity acceleration in J.
      put(53, position);
      put(56, earth_fixed(VelocityFrameToLocal(0.0, v, 0.0, sg, cg, sb, cb)));
      put(59, to_j * earth_fixed(applied_local + gravity_local));
    } else {
      // Everything in J, the velocity inertial (speed 41, elevation 42, heading 65).
      const double gi = out[42] * kRadPerDeg, bi = out[65] * kRadPerDeg;
      const Eigen::Vector3d inertial_local = VelocityFrameToLocal(
          0.0, out[41], 0.0, std::sin(gi), std::cos(gi), std::sin(bi), std::cos(bi));
      put(53, to_j * position);
      put(56, to_j * earth_fixed(inertial_local));
      put(59, to_j * earth_fixed(applied_local));
      put(62, to_j * earth_fixed(gravity_local));
    }
  }

  // Downrange angle (EQTNL 2946-2955): counted eastward when AZM < 180 deg.
  const Eigen::Vector3d launch_normal = l.cross(p);  // normal of the launch-vehicle plane
  double downrange = math::AcosSnapped_deg(l.dot(p));
  if ((def.launch_azimuth_deg - 180.0) * launch_normal.z() > 0.0) downrange = 360.0 - downrange;
  out[49] = downrange;

  const TargetGeometry* target = nullptr;
  if (settings.target_block >= 1 && settings.target_block <= kTargetBlockCount &&
      setup.target(settings.target_block).defined) {
    target = &setup.target(settings.target_block);
  }
  const double wout = StoredFlag(settings.WOUT);

  // Azimuth of the vehicle from the launch point (EQTNL 2956-2969). The folded
  // value (0-180) is the one cross range reads.
  double folded_azimuth_deg = 0.0;
  if (target != nullptr || wout >= 0.5) {
    const double norm = launch_normal.norm();
    if (norm < kZeroTest) {
      folded_azimuth_deg = def.launch_azimuth_deg;
      out[52] = def.launch_azimuth_deg;
    } else {
      const double toward_south_west = launch_normal.x() * setup.sin_launch_longitude -
                                       launch_normal.y() * setup.cos_launch_longitude;
      folded_azimuth_deg = math::AcosClamped_deg(toward_south_west / norm);
      out[52] = launch_normal.z() < 0.0 ? 360.0 - folded_azimuth_deg : folded_azimuth_deg;
    }
  }

  // Slant range and elevation from the launch site (EQTNL 2970-2982).
  if (wout >= 0.5) {
    const Eigen::Vector3d line = r * p - def.launch_radius_ft * l;
    const double range = line.norm();
    out[79] = range;
    out[80] = range < kZeroTest ? 0.0 : 90.0 - math::AcosSnapped_deg(l.dot(line) / range);
  }
  if (target == nullptr) return;

  // Cross range and target miss angle (EQTNL 2983-2998).
  out[50] = folded_azimuth_deg - target->azimuth_from_launch_deg;
  const Eigen::Vector3d& tu = target->unit;
  const double cos_miss = p.dot(tu);
  if (std::abs(cos_miss) <= kMissAngleCosineSwitch) {
    out[51] = math::AcosClamped_deg(cos_miss);
  } else {
    const double miss = math::AsinSnapped_deg(p.cross(tu).norm());
    out[51] = cos_miss < 0.0 ? 180.0 - miss : miss;
  }
  if (wout < 1.5) return;

  // Azimuth, slant range and elevation from the target site (EQTNL 2999-3021).
  const Eigen::Vector3d target_normal = tu.cross(p);
  const double normal_norm = target_normal.norm();
  double from_target = 0.0;
  if (normal_norm >= kZeroTest) {
    from_target = math::AcosClamped_deg(
        (target_normal.x() * target->sin_longitude - target_normal.y() * target->cos_longitude) /
        normal_norm);
  }
  if (target_normal.z() < 0.0) from_target = 360.0 - from_target;
  out[81] = from_target;
  const Eigen::Vector3d line = r * p - target->site_radius_ft * tu;
  const double range = line.norm();
  out[82] = range;
  out[83] = range < kZeroTest ? 0.0 : 90.0 - math::AcosSnapped_deg(tu.dot(line) / range);
  if (wout < 2.5) return;

  // The landing site (EQTNL 3022-3046): surface range, the target's azimuth from
  // the vehicle and its difference from the heading.
  out[95] = out[51] * kRadPerDeg * target->surface_radius_ft / def.CNV3_ft_per_nmi;
  double toward = 0.0;
  if (normal_norm >= kZeroTest) {
    toward = math::AcosClamped_deg((target_normal.y() * cl - target_normal.x() * sl) / normal_norm);
  }
  if (target_normal.z() > 0.0) toward = 360.0 - toward;
  if (settings.keep_angle_cycles) {
    // Within 360 deg of Z(3), the flight-path angle, as the original reads it.
    const double low = y[state::kFlightPathAngle] - 360.0;
    const double high = y[state::kFlightPathAngle] + 360.0;
    for (int turns = 1;; ++turns) {
      if (toward < low) {
        toward += 360.0;
      } else if (toward < high) {
        break;
      } else {
        toward -= 360.0;
      }
      if (turns > 10) break;  // the original prints FORMAT 1005 and goes on
    }
  }
  out[93] = toward;
  double difference = toward - y[state::kAzimuth];
  if (extra.azimuth_rate_deg_per_s < 0.0 && difference > 60.0) difference -= 360.0;
  if (extra.azimuth_rate_deg_per_s > 0.0 && difference < -60.0) difference += 360.0;
  out[94] = difference;
}

}  // namespace sssp::trajectory
