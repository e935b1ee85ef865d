// Aerodynamic models of GTSM: the axial-force (C_xi) and normal-force (C_zeta)
// coefficient tables in Mach number and pitch angle of attack, and the body
// forces they give in each simulation section (manual Vol. I Part 2 §4.2.3.6
// "Aerodynamic models", Figure 4-6; original MSC-13914 file.1 routines AERO1
// lines 3360-3365, AERO2 3366-3436, AERO3 6175-6245, and their use in EQTNL
// lines 2350-2436). Formulas, table-set rules and sources are restated in
// docs/aerodynamics.md.
//
// Units: forces lb, dynamic pressure psf (lb/ft^2), reference areas ft^2,
// angle of attack deg (the manual's unit for A2/A3 and output parameter 12),
// altitude ft; Mach numbers and coefficients are dimensionless.
//
// Body axes (manual §5.1.2.1, "standard xi-eta-zeta" system): xi is the roll
// axis, positive forward (the thrust direction); zeta is the "yaw" axis of the
// manual, positive downward from the vehicle; eta completes the right-handed
// set. The axial force F_xi adds to the thrust (F_x = T + F_xi, EQTNL 2446),
// so a drag-like axial force is negative and C2 tables are usually negative;
// C3 is positive downward, so lift (upward) needs a negative C3.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "engine/model/case_input.h"

namespace sssp::trajectory {

/// Tables per axis, numbered L = 1..5 as in the manual (C2(I,J,L)).
inline constexpr int kAeroTableSets = 5;
/// Dimension limits of one table (manual: 2 <= XKA2(1,L) <= 25,
/// 2 <= XKA2(2,L) <= 12 "if the table is to be used").
inline constexpr int kAeroMaxMachPoints = 25;
inline constexpr int kAeroMaxAlphaPoints = 12;
inline constexpr int kAeroMinPoints = 2;
/// Simulation sections of a trajectory (K = 1..15).
inline constexpr int kAeroSections = 15;
/// Sections 1..3 fly booster and orbiter mated (EQTNL 2380: NSEC < 4).
inline constexpr int kLastMatedSection = 3;
/// In a mated section K the orbiter's reference areas are those of section
/// K + 3 (EQTNL 2401: Q(I+3, NSEC+3)).
inline constexpr int kMatedOrbiterAreaSectionOffset = 3;
/// Table sets hard-wired by EQTNL for the ascent: booster-with-orbiter (1) and
/// orbiter-on-booster (2) in sections 1-3 (lines 2383, 2393), orbiter alone
/// (3) in ascent sections 4-7 (line 2415).
inline constexpr int kMatedBoosterTableSet = 1;
inline constexpr int kMatedOrbiterTableSet = 2;
inline constexpr int kOrbiterAscentTableSet = 3;
/// ALTQ's compiled value, ft: no aerodynamics at or above it.
inline constexpr double kCompiledAltq_ft = 300000.0;

/// Which coefficient table: axial force C_xi (C2, AERO2, output parameter 22)
/// or normal force C_zeta (C3, AERO3, output parameter 23).
enum class AeroAxis { kAxial, kNormal };

/// Caller-owned memory of the last bracket used in one table, the state the
/// original kept in static locals (ITRP/KTRP of AERO2/AERO3). Zero-based
/// interval indices; any value (even garbage) is allowed. It only shortens
/// the search: the result never depends on it.
struct AeroLookupHint {
  int mach_interval = 0;
  int alpha_interval = 0;
};

/// One hint per table of each axis, for a trajectory's SectionForces calls.
struct AeroLookupHints {
  std::array<AeroLookupHint, kAeroTableSets> axial{};   ///< [L - 1]
  std::array<AeroLookupHint, kAeroTableSets> normal{};  ///< [L - 1]
};

/// One table look-up. value is 0 whenever out_of_range is true.
struct AeroCoefficient {
  double value = 0.0;         ///< dimensionless force coefficient
  bool out_of_range = false;  ///< Mach or alpha outside the table, NaN, or the table not input
};

/// One coefficient table of one axis, as read from $DATA1. Zero-based:
/// mach[i] = XM(i+1, L), alpha_deg[j] = A(j+1, L), coefficient(i, j) =
/// C(i+1, j+1, L). Only the first mach_count x alpha_count entries are used.
struct AeroTable {
  int mach_count = 0;                             ///< 0 when the table was not input, else 2..25
  int alpha_count = 0;                            ///< 0 when the table was not input, else 2..12
  std::array<double, kAeroMaxMachPoints> mach{};  ///< strictly increasing over mach_count
  std::array<double, kAeroMaxAlphaPoints> alpha_deg{};  ///< deg, strictly increasing
  std::array<double, kAeroMaxMachPoints * kAeroMaxAlphaPoints> coefficients{};  ///< [i*12 + j]

  bool present() const { return mach_count > 0; }
  double coefficient(int i, int j) const { return coefficients[i * kAeroMaxAlphaPoints + j]; }
  bool operator==(const AeroTable& other) const = default;
};

/// The axial and normal coefficient tables of a case: an immutable value built
/// once from $DATA1, with no allocation afterwards (fixed-size arrays, about
/// 27 kB); safe to share between threads.
///
/// Look-up (AERO2/AERO3). With i the Mach interval, XM(i) <= M <= XM(i+1), and
/// j the alpha interval, A(j) <= alpha <= A(j+1):
///
///   u = (M - XM(i)) / (XM(i+1) - XM(i)),   v = (alpha - A(j)) / (A(j+1) - A(j)),
///   D_j     = C(i, j)   + u (C(i+1, j)   - C(i, j)),
///   D_(j+1) = C(i, j+1) + u (C(i+1, j+1) - C(i, j+1)),
///   C       = D_j + v (D_(j+1) - D_j),
///
/// Mach first, then alpha, as the original. No extrapolation: M outside
/// [XM(1), XM(n_M)] or alpha outside [A(1), A(n_alpha)] gives C = 0 and
/// out_of_range (AERO2 998: Z(22) = 0 and the section flag W(32)); the caller
/// ends the case only when this happens at the successful end of an
/// integration step (manual §4.2.3.6; INTGRT 3789-3790).
///
/// Both axes take their sizes from XKA2(1, L) (Mach points) and XKA2(2, L)
/// (alpha points): the original's AERO3 reads XNA2, not XNA3 (lines
/// 6194-6195), so XKA3 has no effect and a normal table must have the shape of
/// the axial table of the same number (Warnings() reports a differing XKA3).
class AeroTables {
 public:
  /// No table input: every look-up is out of range.
  AeroTables() = default;

  /// The tables of a $DATA1 block: XM2/A2/C2 and XM3/A3/C3 with the counts
  /// XKA2. Table L of an axis counts as input when any of its counts (XKA2 for
  /// axial, XKA3 for normal) or any of its XM, A, C elements is nonzero; a
  /// table not input is left empty (out of range when looked up). Returns
  /// nullopt with a message in *error (when not null) naming the first broken
  /// rule for an input table: counts whole numbers, XKA2(1,L) in 2..25 and
  /// XKA2(2,L) in 2..12 (a normal table L needs them too); every used element
  /// finite; XM and A strictly increasing over the counts in use.
  static std::optional<AeroTables> FromTrajectoryInput(const model::ParameterSet& data1,
                                                       std::string* error);
  /// The same, built into `*tables` where it lies (the tables are tens of
  /// kilobytes); false with the message in *error, `*tables` then half-built.
  static bool BuildFromTrajectoryInput(const model::ParameterSet& data1, AeroTables* tables,
                                       std::string* error);

  /// Notes about inputs the original silently ignores: an XKA3(N, L) that is
  /// given and differs from XKA2(N, L) (normal table L is read with XKA2's
  /// sizes). Empty for the compiled values and the reference decks.
  static std::vector<std::string> Warnings(const model::ParameterSet& data1);

  /// C_xi of axial table `set` (the manual's L, 1..5) at Mach `mach` and pitch
  /// angle of attack `alpha_deg` (output parameters 40 and 12). `hint` may be
  /// null; it is updated for an in-range look-up. Throws std::out_of_range for
  /// a set outside 1..5 (programmer error). No allocation.
  AeroCoefficient LookupAxial(int set, double mach, double alpha_deg, AeroLookupHint* hint) const;
  /// C_zeta of normal table `set`, otherwise as LookupAxial.
  AeroCoefficient LookupNormal(int set, double mach, double alpha_deg, AeroLookupHint* hint) const;
  AeroCoefficient Lookup(AeroAxis axis, int set, double mach, double alpha_deg,
                         AeroLookupHint* hint) const;

  /// Table `set` (1..5) of an axis; throws std::out_of_range otherwise.
  const AeroTable& Table(AeroAxis axis, int set) const;

  /// Message for an out-of-range look-up (allocates: failure path only), e.g.
  /// "aerodynamic table look-up failed in section 2: Mach 41.5 is outside the
  /// axial-force table 1 (XM2(1,1) = 0 .. XM2(7,1) = 40)".
  std::string OutOfRangeMessage(AeroAxis axis, int set, double mach, double alpha_deg,
                                int section_number) const;

  bool operator==(const AeroTables& other) const = default;

 private:
  std::array<AeroTable, kAeroTableSets> axial_{};
  std::array<AeroTable, kAeroTableSets> normal_{};
};

/// The aerodynamic inputs of one simulation section K. Member initializers are
/// the compiled values.
struct SectionAero {
  double aref2_ft2 = 0.0;  ///< AREF2(K), Q(5,K): axial reference area
  double aref3_ft2 = 0.0;  ///< AREF3(K), Q(6,K): normal reference area
  /// AREF2(K+3) and AREF3(K+3): the orbiter's areas while mated (sections
  /// 1-3 only; TAMPER sets sections 4-7 to the orbiter wing area).
  double orbiter_aref2_ft2 = 0.0;
  double orbiter_aref3_ft2 = 0.0;
  int ac1 = 0;   ///< AC1(K), yaw table selector (internal; any value gives no yaw force)
  int ac2 = 0;   ///< AC2(K): axial table 1..5 in return sections, 0 = none
  int ac3 = 0;   ///< AC3(K): normal table 1..5 in return sections, 0 = none
  int atmc = 0;  ///< ATMC(K): 0 no atmosphere and no aerodynamics, 1, 2 (GIMAC)
  double altq_ft = kCompiledAltq_ft;  ///< ALTQ: no aerodynamics at altitude >= ALTQ

  /// False, with the reason in *error when not null, unless: areas finite and
  /// >= 0; ac1, ac2, ac3 in 0..5; atmc in 0..2; altq_ft not NaN.
  bool IsValid(std::string* error) const;

  /// Section `section_number` (1..15) of a $DATA1 block: AREF2/AREF3(K),
  /// AREF2/AREF3(K+3) for K <= 3, AC1..AC3(K) and ATMC(K) (whole numbers),
  /// ALTQ. The areas are the ones in the set: the synthesis (TAMPER) writes
  /// the wing areas there before the trajectory is flown.
  static std::optional<SectionAero> FromTrajectoryInput(const model::ParameterSet& data1,
                                                        int section_number, std::string* error);

  bool operator==(const SectionAero& other) const = default;
};

/// One table times its reference area in a force sum.
struct AeroTerm {
  int set = 0;            ///< table L (1..5); 0 = term not used
  double area_ft2 = 0.0;  ///< reference area multiplying its coefficient
  bool operator==(const AeroTerm& other) const = default;
};

/// Which tables a section uses (EQTNL 2380-2436):
///
/// * sections 1-3 (mated stack, whatever return_flight says):
///     axial  = set 1 x AREF2(K) + set 2 x AREF2(K+3),
///     normal = set 1 x AREF3(K) + set 2 x AREF3(K+3)        (lines 2382-2410);
/// * ascent sections >= 4 (orbiter alone): set 3 x AREF2(K), set 3 x AREF3(K),
///   AC1..AC3 ignored                                           (lines 2414-2416);
/// * return sections >= 4 (return_flight, the original's SV(35) > 1.5):
///   set AC2(K) x AREF2(K), set AC3(K) x AREF3(K), an axis with AC = 0 has no
///   force                                                      (lines 2417-2422).
///
/// aerodynamics mirrors the original's IEQ: false when ATMC(K) = 0, or in a
/// return section with AC1 = AC2 = AC3 = 0 (then the equations of motion skip
/// the aero force resolution and the drag loss, EQTNL 2454-2577).
struct AeroSectionPlan {
  bool aerodynamics = false;
  bool mated = false;
  std::array<AeroTerm, 2> axial{};
  std::array<AeroTerm, 2> normal{};
  /// AREF2(K), AREF3(K): the areas the printed coefficients are referred to.
  double axial_reference_area_ft2 = 0.0;
  double normal_reference_area_ft2 = 0.0;
  bool operator==(const AeroSectionPlan& other) const = default;
};

/// The plan of section `section_number` (1..15; throws std::out_of_range
/// otherwise). Altitude is not considered here (see SectionForces).
AeroSectionPlan PlanSectionAero(const SectionAero& section, int section_number, bool return_flight);

/// Aerodynamic body forces and coefficients at one point. All zero when
/// aerodynamics is false.
struct AeroForces {
  /// F_xi (output parameter 25), lb, along the roll axis, positive forward:
  /// F_xi = q * sum over terms of C_xi(set) * area. Adds to the thrust.
  double axial_force_lb = 0.0;
  /// F_zeta (output parameter 26), lb, along zeta, positive downward:
  /// F_zeta = q * sum over terms of C_zeta(set) * area.
  double normal_force_lb = 0.0;
  /// F_eta (output parameter 24), lb: always 0. The yaw model AERO1 is an
  /// empty routine that EQTNL never calls; it sets Z(21) = 0 (lines 2385,
  /// 2395, 2424).
  double yaw_force_lb = 0.0;

  /// Printed C_xi (output parameter 22 of the listing, ZP22), referred to
  /// AREF2(K): mated sections F_xi / (q AREF2(K)), or 0 when q AREF2(K) = 0
  /// (lines 2404-2406); single-vehicle sections the table value itself, also
  /// when q = 0 (line 2435); 0 with no axial table.
  double axial_coefficient = 0.0;
  /// Printed C_zeta (output parameter 23, ZP23), referred to AREF3(K) likewise.
  double normal_coefficient = 0.0;
  /// Printed yaw coefficient (output parameter 21): always 0.
  double yaw_coefficient = 0.0;

  /// The raw Z(22), Z(23) the original leaves behind: the value of the last
  /// table looked up (in mated sections the orbiter set 2, not the sum). This
  /// is what output-parameter codes 22/23 give to STGC/ECC and what the GIMAC
  /// flow uses (EQTNL 2570); it equals the printed value in single-vehicle
  /// sections.
  double axial_table_coefficient = 0.0;
  double normal_table_coefficient = 0.0;

  /// The original's IEQ (see AeroSectionPlan), also false at altitude >= ALTQ.
  bool aerodynamics = false;
  /// Some look-up was out of range; its coefficient counted as 0.
  bool out_of_range = false;
  /// The first table (1..5) of each axis whose look-up was out of range; 0 = none.
  int axial_out_of_range_set = 0;
  int normal_out_of_range_set = 0;
};

/// Aerodynamic forces in section `section_number` (1..15) at dynamic pressure
/// `q_psf` (output parameter 9), Mach `mach` (40), pitch angle of attack
/// `alpha_deg` (12) and altitude `altitude_ft` (8). `return_flight` is the
/// original's SV(35) > 1.5 (booster return, sections 8..15). `hints` may be
/// null. No allocation.
///
/// No aerodynamics (AeroForces{}) when ATMC(K) = 0 or altitude_ft >= ALTQ
/// (EQTNL 2350); the caller also uses AeroForces{} when the atmosphere
/// look-up itself failed (EQTNL 2352). Otherwise, with the plan's terms,
///   F_xi   = q [C_xi(L1) AREF2_1 + C_xi(L2) AREF2_2],
///   F_zeta = q [C_zeta(L1) AREF3_1 + C_zeta(L2) AREF3_2]   (EQTNL 2390, 2401, 2430).
/// The load factors Z(29..31) = F/W and Z(34) are the caller's (weight).
/// Throws std::out_of_range for a section outside 1..15 or a plan naming a
/// table outside 1..5 (an invalid SectionAero).
AeroForces SectionForces(const AeroTables& tables, const SectionAero& section, int section_number,
                         bool return_flight, double q_psf, double mach, double alpha_deg,
                         double altitude_ft, AeroLookupHints* hints);

}  // namespace sssp::trajectory
