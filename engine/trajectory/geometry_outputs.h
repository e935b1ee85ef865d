// The geometry output parameters of GTSM: downrange, cross-range and target
// miss angles (49-51), the azimuth from the launch point (52), the optional
// vector components (53-64, ZOUT), the radar coordinates from the launch and
// the target sites (79-83, WOUT) and the landing-site block (93-95), as the
// original EQTNL computes them after the fact (MSC-13914 lines 2896-3047)
// from the launch-point and target set-up of TRAJA (1514-1572, 1595-1608),
// the frame angle of TRAJB (2134-2137) and the GIS-block bookkeeping of GTSM
// (1800-1916). Manual: SSSP Vol. I Part 2 §4.2.3.3 (targeting, Table 4-1),
// §4.2.3.1 (AZMI, GTIP), §4.2.3.5 (WOUT). Every formula, its lines and the
// original's quirks are in docs/geometry-outputs.md.
//
// Frames. Earth-fixed (E): X through the equator at longitude 0, Z toward the
// north pole. Local (ENU): east, north, up (along the geocentric radius). The
// J1-J2-J3 frame is inertial: J3 is tipped GTIP from the initial radius
// toward the north along the launch meridian, J1 is horizontal in that tipped
// frame at the azimuth AZMI, and the frame coincides with the Earth at
// absolute time t = 0.
//
// Units: ft, ft/s, ft/s^2, lb, s; angles in degrees at the interface (the
// manual's), radians inside. Everything is a value; ComputeGeometryOutputs is
// pure and does not allocate.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>

#include "engine/earth/earth_model.h"
#include "engine/model/case_input.h"
#include "engine/trajectory/equations_of_motion.h"
#include "engine/trajectory/output_parameters.h"

namespace sssp::trajectory {

/// GIS (targeting) blocks M = 1..4 of $DATA1.
inline constexpr int kTargetBlockCount = 4;
/// Simulation sections K = 1..15 of $DATA1.
inline constexpr int kGeometrySectionCount = 15;
/// Sections of the ascent GTSM call: sections 1..7 use GIS blocks 1-2, the
/// return sections 8..SEC blocks 3-4 (LSEC = IFIX(SV(36)), SV(36) = 7.1, VEHDF 144).
inline constexpr int kAscentSectionCount = 7;

/// AZMI > 900 and GTIP >= 900 mean "computed" (TRAJB 2134, TRAJA 1597).
inline constexpr double kComputedFrameAngle_deg = 900.0;

/// The targeting inputs of GIS block M (manual §4.2.3.3).
struct TargetDefinition {
  double CRGF = 0.0;      ///< CRGF(M), VQ(32,M) = CRGF + .1: >= 0.5 defines the target vector
  double TLAT_deg = 0.0;  ///< TLAT(M), VQ(33,M): geocentric latitude of the target vector
  double TLNG_deg = 0.0;  ///< TLNG(M), VQ(34,M): longitude of the target vector, + east
  double RDALT_ft = 0.0;  ///< RDALT(M), VQ(35,M): site altitude above the ellipsoid on it
  bool operator==(const TargetDefinition&) const = default;
};

/// Everything the geometry outputs read from $DATA1 and the initial state, as
/// plain values. Member initialisers are the compiled values where the manual
/// has one; the launch radius has none and must be set.
struct GeometryDefinition {
  earth::EarthConstants earth;             ///< A, B (ellipsoid), WE (frame rotation)
  double G0_ft_per_s2 = 32.174049;         ///< G0, V(35): force per weight to acceleration
  double launch_latitude_deg = 34.5815;    ///< V(5): initial geocentric latitude LAT
  double launch_longitude_deg = 239.3767;  ///< V(6): initial longitude LNG, cycle-checked
  double launch_radius_ft = 0.0;           ///< V(1): initial radius (RAD, or ALT0 + R_s)
  /// V(4) as flown: the initial relative azimuth after the VGAI conversion and the
  /// AZMF prediction. Sets the downrange direction (49), the fallback of 52 and
  /// AZMI > 900.
  double launch_azimuth_deg = 270.0;
  /// V(4) when TRAJA sets up the targets: after the VGAI conversion and the cycle
  /// check, before AZMF (manual: "the input value of AZM, even if AZMP is used").
  /// Chooses the short or long range angle of Table 4-1.
  double input_azimuth_deg = 270.0;
  std::array<TargetDefinition, kTargetBlockCount> targets{};
  double ZOUT = 0.0;         ///< V(56): 0 none, 1-2 Earth-fixed r, V; >= 3 J frame r, V_i
  double AZMI_deg = 1000.0;  ///< V(75): azimuth of J1; > 900 means launch_azimuth_deg
  double GTIP_deg = 1000.0;  ///< V(76): tip of J3 from the initial radius; >= 900 computed
  double CNV3_ft_per_nmi = 6076.1033;  ///< V(46): feet per nautical mile (output 95)

  /// True when a set-up can be built: every value finite, launch_radius_ft > 0,
  /// CNV3_ft_per_nmi > 0, earth.IsValid. Otherwise false with the reason in *error.
  bool IsValid(std::string* error) const;
  bool operator==(const GeometryDefinition&) const = default;
};

/// The definition from a $DATA1 set and the initial state of the trajectory
/// (initial_conditions.h): latitude, longitude, radius and azimuth (as flown,
/// after AZMF) from the state, the rest from $DATA1 (A, B, WE, G0, CRGF, TLAT,
/// TLNG, RDALT, ZOUT, AZMI, GTIP, CNV3).
/// `input_azimuth_deg` is the azimuth before the AZMF predictor (Table 4-1's
/// choice); without it the initial state's azimuth serves for both.
GeometryDefinition GeometryDefinitionFrom(const model::ParameterSet& data1,
                                          const State& initial_state,
                                          std::optional<double> input_azimuth_deg = std::nullopt);

/// One target vector set up by TRAJA (1522-1572) for a block with CRGF(M) >= 0.5.
struct TargetGeometry {
  bool defined = false;  ///< CRGF(M) >= 0.5 (otherwise every other member is 0)
  double CRGF = 0.0;
  /// T, the unit target vector in Earth-fixed axes (WQ(1..4,M)):
  ///   (cos TLAT cos TLNG, cos TLAT sin TLNG, sin TLAT).
  Eigen::Vector3d unit = Eigen::Vector3d::Zero();
  double sin_longitude = 0.0;  ///< WQ(3,M): sin TLNG
  double cos_longitude = 1.0;  ///< WQ(4,M): cos TLNG
  /// R_s(TLAT) = [cos^2(TLAT)/A^2 + sin^2(TLAT)/B^2]^(-1/2), ft (TRAJA 1528; no sphere or
  /// equator special case).
  double surface_radius_ft = 0.0;
  double site_radius_ft = 0.0;  ///< WQ(10,M): R_s(TLAT) + RDALT(M), ft, the radar/landing site
  /// WQ(7,M): the range angle from the launch point to the target by Table 4-1, deg in
  /// [0, 360) (see TargetRangeAngle_deg).
  double range_angle_deg = 0.0;
  /// Which end condition TRAJA sets to range_angle_deg: 1 EC1(M) for CRGF = 1, 2 EC2(M)
  /// for CRGF = 2, 3 EC3(M) for CRGF = 3 (internal), 0 none (CRGF 4) (TRAJA 1551-1553).
  int end_condition = 0;
  /// WQ(8,M) = W(24): azimuth of the launch-target great circle at the launch point,
  /// deg in [0, 180] (the side is dropped: the reference of cross range 50).
  double azimuth_from_launch_deg = 0.0;
  /// WQ(9,M) = W(34): the same azimuth in [0, 360), as TRAJB prints it.
  double azimuth_from_launch_360_deg = 0.0;
  bool operator==(const TargetGeometry&) const = default;
};

/// The J1-J2-J3 frame angles (TRAJA 1595-1608, TRAJB 2134-2137). The frame is
/// J = Rz(180 - AZMI) Ry(90 - LAT - GTIP) Rz(LNG - WE t) E (rotations of axes).
struct JFrameAngles {
  double AZMI_deg = 0.0;   ///< as used (launch azimuth when the input is > 900)
  double GTIP_deg = 0.0;   ///< as used (the geodetic tip when the input is >= 900)
  double sin_tip = 0.0;    ///< W(25): sin(90 - LAT - GTIP)
  double cos_tip = 1.0;    ///< W(26): cos(90 - LAT - GTIP)
  double sin_twist = 0.0;  ///< W(27): sin(180 - AZMI)
  double cos_twist = 1.0;  ///< W(28): cos(180 - AZMI)
  bool operator==(const JFrameAngles&) const = default;
};

/// Built once per trajectory (the TRAJA/TRAJB set-up); read-only afterwards.
struct GeometrySetUp {
  GeometryDefinition definition;
  /// L, the launch point's unit radius vector in Earth-fixed axes (from W(20..23)).
  Eigen::Vector3d launch_unit = Eigen::Vector3d::Zero();
  double sin_launch_longitude = 0.0;                        ///< W(22)
  double cos_launch_longitude = 1.0;                        ///< W(23)
  std::array<TargetGeometry, kTargetBlockCount> targets{};  ///< index M - 1
  JFrameAngles j_frame;  ///< set when ZOUT >= 0.5 (identity-like defaults otherwise)

  const TargetGeometry& target(int block) const {
    return targets[static_cast<std::size_t>(block - 1)];
  }
  bool operator==(const GeometrySetUp&) const = default;
};

/// The set-up, or nullopt with the reason in *error when the definition is not valid.
std::optional<GeometrySetUp> BuildGeometrySetUp(const GeometryDefinition& definition,
                                                std::string* error);
/// The same from $DATA1 and the initial state (GeometryDefinitionFrom).
std::optional<GeometrySetUp> BuildGeometrySetUp(
    const model::ParameterSet& data1, const State& initial_state, std::string* error,
    std::optional<double> input_azimuth_deg = std::nullopt);

/// The per-section settings the geometry outputs read.
struct GeometrySectionSettings {
  /// WOUT(K) as input; Q(69,K) = WOUT + .1 >= 0.5 launch radar, >= 1.5 target, >= 2.5 landing.
  double WOUT = 0.0;
  bool keep_angle_cycles = false;  ///< PRIF(K) = 1 (PRIF + .1 >= 0.5): output 93's cycle rule
  int target_block = 0;            ///< M in force for the section, 1..4; 0 none
  bool operator==(const GeometrySectionSettings&) const = default;
};

/// The GIS-block inputs that decide which block's target is in force.
struct GisBlockLayout {
  double GIS = 0.0;             ///< GIS(M), VQ(28,M)
  double CRGF = 0.0;            ///< CRGF(M), VQ(32,M)
  std::array<double, 3> CVN{};  ///< CVN1-3(M): section of each control variable (last 2 digits)
  std::array<double, 3> ECN{};  ///< ECN1-3(M): section of each end condition
  bool operator==(const GisBlockLayout&) const = default;
};

/// The block M whose target is in force in each section (index K - 1; 0 none),
/// as GTSM walks the blocks (1800-1916): the ascent sections 1..7 with
/// blocks 1-2, the return sections 8..SEC with blocks 3-4, each call starting
/// with none. A block with GIS(M) > 0.5 or CRGF(M) > 0.5 takes over when it is
/// reached; one with IFIX(GIS) >= 1 then flies every section up to its last end
/// section: KB = ECN1 (GIS 1), max(ECN1, ECN2) (GIS 2, 4), max(ECN1..3) (else),
/// after flying the sections before its first control section
/// min(CVN mod 100) with the same block. The last block taken keeps the
/// sections after it. A block whose first control section or last end section
/// is beyond the phase's last section ends the walk (GTSM 997).
std::array<int, kGeometrySectionCount> TargetBlocksBySection(
    const std::array<GisBlockLayout, kTargetBlockCount>& blocks, int section_count);

/// The same from $DATA1 (GIS, CRGF, CVN1-3, ECN1-3, SEC).
std::array<int, kGeometrySectionCount> TargetBlocksBySection(const model::ParameterSet& data1);

/// WOUT(K), PRIF(K) and the block of TargetBlocksBySection for section K (1..15).
GeometrySectionSettings GeometrySectionSettingsFrom(const model::ParameterSet& data1, int section);

/// What the geometry outputs need beyond the state and the output vector.
struct GeometryInputs {
  /// d(beta)/dt at this point, deg/s (the original's F(4)): its sign picks the
  /// 360-degree shift of output 94.
  double azimuth_rate_deg_per_s = 0.0;
  /// TrigOf(y), when the caller has it (null: computed here); the same
  /// values either way, bit for bit.
  const StateTrig* state_trig = nullptr;
};

/// Unit radius vector of (geocentric latitude, longitude) in Earth-fixed axes:
/// (cos phi cos lam, cos phi sin lam, sin phi).
Eigen::Vector3d EarthFixedUnitVector(double latitude_deg, double longitude_deg);

/// The range angle of Table 4-1 (TRAJA 1537-1550), deg in [0, 360):
///   theta = acos(L . T);  theta -> 360 - theta when (AZM - 180) (L x T)_z > 0,
/// i.e. the long way when the target lies east of the launch meridian
/// ((L x T)_z > 0) and AZM > 180, or west of it and AZM < 180. |L . T| > 0.9999999
/// gives exactly 0 (L . T > 0) or 180 (otherwise) with no long-way choice.
/// At AZM = 180 exactly the short angle is taken on both sides.
double TargetRangeAngle_deg(const Eigen::Vector3d& launch_unit, const Eigen::Vector3d& target_unit,
                            double azimuth_deg);
double TargetRangeAngle_deg(double launch_latitude_deg, double launch_longitude_deg,
                            double target_latitude_deg, double target_longitude_deg,
                            double azimuth_deg);

/// The geodetic tip angle at geocentric latitude phi (TRAJA 1599-1601), deg:
///   GTIP = atan((A/B)^2 tan phi) - phi   (geodetic minus geocentric latitude).
double GeodeticTipAngle_deg(const earth::EarthConstants& earth, double latitude_deg);

/// The rotation from Earth-fixed axes to the J frame at absolute time t_s (TRAN3
/// with A = LNG - WE t, B = 90 - LAT - GTIP, C = 180 - AZMI): its rows are J1, J2,
/// J3 in Earth-fixed components. Orthonormal, determinant +1.
Eigen::Matrix3d EarthFixedToJFrame(const GeometrySetUp& setup, double t_s);

/// Fills the geometry output parameters at (t_s, y) into *z, as EQTNL 2896-3047
/// at an accepted point. Reads from *z the codes already computed at the same
/// point: 15, 16 (gravity), 41, 42, 65 (inertial speed, flight-path angle and
/// azimuth), 44-46 (applied forces). Writes only what the options turn on, so a
/// code whose option is off keeps its last value (as the original's Z). The
/// flags are tested as TRAJA stores them, input + 0.1:
///   49 always;  52 when WOUT >= 0.5 or CRGF(M) >= 0.5;  79, 80 when WOUT >= 0.5;
///   50, 51 when CRGF(M) >= 0.5;  81-83 also WOUT >= 1.5;  93-95 also WOUT >= 2.5;
///   53-61 when ZOUT >= 0.5;  62-64 when ZOUT > 2.5.
/// M is settings.target_block (0: none, CRGF taken as 0). Pure; no allocation.
void ComputeGeometryOutputs(const GeometrySetUp& setup, const GeometrySectionSettings& settings,
                            double t_s, const State& y, const GeometryInputs& extra,
                            OutputVector* z);

}  // namespace sssp::trajectory
