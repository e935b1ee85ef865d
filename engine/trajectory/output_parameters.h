// The trajectory's output parameters: one table of code -> name, print label,
// unit, definition, and the input that turns the parameter on. Any code can
// end a simulation section (STGC(K)) or be a GIS end condition (ECC1/ECC2(M)).
//
// Sources: the original MSC-13914 (routine EQTNL, lines 2253–3048, computes
// every Z(code); ANGLE 4099–4386, ATMOS, AERO2/AERO3 and PRPSN set the
// attitude, atmosphere, aerodynamic and propulsion entries; PAROUT 4018–4098
// prints them under the labels of the TRAJB 1001–1022 FORMATs; ENDCN
// 4000–4017 and INTGRT 3709–3725 read them as end and termination values) and
// the manual, Vol. I Part 2 §4.2.3. Every definition, with its EQTNL lines and
// the places where the manual and the original differ:
// docs/output-parameters.md (a test keeps that table and this one in step).
#pragma once

#include <array>
#include <cassert>
#include <cstddef>
#include <span>
#include <stdexcept>
#include <string_view>

namespace sssp::trajectory {

/// Which input makes the original compute a parameter. The original never
/// clears its Z vector: a parameter of an option that is off keeps the value
/// it had when the option was last on, 0 before that.
enum class OutputGroup {
  kTime,              ///< -1, 0: the clock
  kState,             ///< an integrated state (1–7, 17–20, 39), copied from the state vector
  kAlways,            ///< computed at every evaluation (may be 0 when no atmosphere/thrust)
  kNotModelled,       ///< computed but identically 0: the yaw aerodynamics is a dummy (AERO1)
  kCrossRange,        ///< CRGF(M) >= 1: range angles to the target vector (50, 51)
  kRadarLaunch,       ///< WOUT(K) >= 1: radar coordinates from the launch site (52, 79, 80)
  kRadarTarget,       ///< WOUT(K) >= 2 and CRGF(M) >= 1: from the site on the target vector
  kLandingSite,       ///< WOUT(K) = 3 and CRGF(M) >= 1: target seen from the vehicle
  kVectorComponents,  ///< ZOUT >= 1: position, velocity, acceleration components (53–61)
  kVectorGravity,     ///< ZOUT >= 3: gravity-acceleration components (62–64)
  kOrbitalElements,   ///< ORB(K) >= 1: conic elements (66–77, 91, 96–100)
  kImpact,            ///< ORB(K) >= 2: instantaneous impact point (84–90)
  kOrbitTargeting,    ///< ORB(K) >= 1 and HANM > 0: misses against the target orbit (101–103)
};

/// Stable lower-case name of a group ("always", "orbital_elements", ...).
std::string_view OutputGroupName(OutputGroup group);

/// When the original evaluates a parameter. The Kutta–Merson stages call the
/// equations of motion for derivatives only (EQTNL with IFLAG = 0 returns at
/// line 2587); the "after the fact" block (2588–3048) runs only at the start of
/// a section and at the end of each step (IFLAG 2 and 1), which is also where
/// termination and end conditions read them.
enum class OutputTiming {
  kEveryEvaluation,  ///< needed by (or a by-product of) the derivatives
  kAcceptedPoints,   ///< section start and accepted step ends only
};

/// One output parameter. The unit is the unit the value is held in, in the
/// OutputVector and in STGV(K)/EC1(M) that are compared with it: the manual's
/// units, degrees for every angle.
struct OutputParameterInfo {
  int code;                      ///< Z index of the original; -1 and 0 are the times
  std::string_view name;         ///< short snake_case name, unique (CSV columns, JSON keys)
  std::string_view label;        ///< the original's print label, "" when it is not printed
  std::string_view unit;         ///< one of OutputUnits()
  std::string_view description;  ///< one line: the definition, its formula in words
  OutputGroup group;             ///< which input makes it computed
  std::string_view needs;        ///< the input condition, "" when always computed
  OutputTiming timing;           ///< every evaluation, or accepted points only
};

namespace internal::output_table {

using G = OutputGroup;
inline constexpr OutputTiming kEvery = OutputTiming::kEveryEvaluation;
inline constexpr OutputTiming kAccepted = OutputTiming::kAcceptedPoints;

inline constexpr std::string_view kAero = "ATMC(K) >= 1 and altitude < ALTQ (0 otherwise)";
inline constexpr std::string_view kThrust = "TWC(K) >= 1 (0 otherwise)";
inline constexpr std::string_view kOrb = "ORB(K) >= 1";
inline constexpr std::string_view kImp =
    "ORB(K) >= 2, 0.0001 <= e <= 0.9999, r_a >= B, r_p <= 0.999 B";

/// The table, one row a code, sorted, -1..103 without a gap. Definitions in
/// words; the formulas and their EQTNL lines are in docs/output-parameters.md.
// clang-format off
inline constexpr std::array<OutputParameterInfo, 105> kOutputParameterTable = {{
    {-1, "absolute_time", "ABS TIME", "s",
     "absolute time t, the integration variable (the trajectory starts at TO)",
     G::kTime, "", kEvery},
    {0, "section_time", "REL TIME", "s",
     "time since the start of the current simulation section",
     G::kTime, "", kEvery},
    {1, "geocentric_radius", "RADIUS", "ft",
     "distance from the centre of the Earth",
     G::kState, "", kEvery},
    {2, "relative_velocity", "REL VELOCITY", "ft/s",
     "speed relative to the rotating Earth",
     G::kState, "", kEvery},
    {3, "relative_flight_path_angle", "REL GAMMA", "deg",
     "angle of the relative velocity above the local horizontal",
     G::kState, "", kEvery},
    {4, "relative_azimuth", "REL AZIMUTH", "deg",
     "heading of the relative velocity, clockwise from north; 0-360 unless PRIF(K) = 1",
     G::kState, "", kEvery},
    {5, "geocentric_latitude", "LATITUDE", "deg",
     "geocentric latitude",
     G::kState, "", kEvery},
    {6, "longitude", "LONGITUDE", "deg",
     "Earth-fixed longitude, east positive; 0-360 unless PRIF(K) = 1",
     G::kState, "", kEvery},
    {7, "weight", "WEIGHT", "lb",
     "vehicle weight (STGC = 7 compares it with STGV + PLD)",
     G::kState, "", kEvery},
    {8, "altitude", "ALTITUDE", "ft",
     "geocentric radius minus the ellipsoid surface radius at the current latitude: r - R_s",
     G::kAlways, "", kEvery},
    {9, "dynamic_pressure", "DYN PRESS", "psf",
     "q = 0.7 * 144 * p * M^2 = 100.8 p[psia] M^2",
     G::kAlways, kAero, kEvery},
    {10, "total_gravity", "TOTAL GRVTY", "ft/s^2",
     "magnitude of the gravity acceleration: sqrt(g_r^2 + g_phi^2)",
     G::kAlways, "", kEvery},
    {11, "roll_angle", "ROLL ANGLE", "deg",
     "roll (bank) angle sigma about the roll axis, roll right positive, from the attitude law "
     "SIGC(K)",
     G::kAlways, "", kEvery},
    {12, "pitch_angle_of_attack", "ALPHA", "deg",
     "pitch angle of attack alpha about the pitch axis, pitch up positive, from ALPC(K)",
     G::kAlways, "", kEvery},
    {13, "yaw_angle_of_attack", "YAW ANGLE", "deg",
     "yaw angle of attack lambda about the yaw axis, yaw right positive, from LAMC(K)",
     G::kAlways, "", kEvery},
    {14, "surface_radius", "SURF RADIUS", "ft",
     "ellipsoid radius at the geocentric latitude: R_s = (cos^2(phi)/A^2 + sin^2(phi)/B^2)^(-1/2)",
     G::kAlways, "", kEvery},
    {15, "radial_gravity", "RADIAL GRVTY", "ft/s^2",
     "gravity toward the centre: (CK/r^2)(1 + sum_n J_n (A/r)^n P*_n(sin phi)), n = 2..4",
     G::kAlways, "", kEvery},
    {16, "meridional_gravity", "MERIDIAN GRVTY", "ft/s^2",
     "gravity along the meridian: (CK/r^2) cos(phi) sum_n J_n (A/r)^n P'_n(sin phi)",
     G::kAlways, "", kEvery},
    {17, "ideal_velocity", "IDEAL VEL", "ft/s",
     "integral of g0 T/W dt; reset by VSET(K)/VINC(K)",
     G::kState, "", kEvery},
    {18, "gravity_loss", "GRAVITY LOSS", "ft/s",
     "integral of (g_r sin(gamma) - g_phi cos(gamma) cos(beta)) dt",
     G::kState, "", kEvery},
    {19, "drag_loss", "DRAG LOSS", "ft/s",
     "integral of g0 D/W dt, D the aerodynamic force against the velocity",
     G::kState, "", kEvery},
    {20, "misalignment_loss", "MISALIGN LOSS", "ft/s",
     "integral of g0 (T/W)(1 - cos(lambda) cos(alpha)) dt while thrusting",
     G::kState, "", kEvery},
    {21, "yaw_force_coefficient", "C (YAW)", "none",
     "aerodynamic yaw-force coefficient C_eta; always 0 (no yaw table)",
     G::kNotModelled, "", kEvery},
    {22, "axial_force_coefficient", "C (AXIAL)", "none",
     "axial-force coefficient C_xi(M, alpha) of the last table looked up (mated sections 1-3: "
     "the orbiter set; the listing prints axial aero force / (q AREF2(K)))",
     G::kAlways, kAero, kEvery},
    {23, "normal_force_coefficient", "C (NORMAL)", "none",
     "normal-force coefficient C_zeta(M, alpha) of the last table looked up (mated sections 1-3: "
     "the orbiter set; the listing prints normal aero force / (q AREF3(K)))",
     G::kAlways, kAero, kEvery},
    {24, "yaw_aero_force", "YAW F(AERO)", "lb",
     "aerodynamic force along the yaw-force (eta) axis: C_eta q AREF1(K); always 0",
     G::kNotModelled, "", kEvery},
    {25, "axial_aero_force", "AXIAL F(AERO)", "lb",
     "aerodynamic force along the roll (xi) axis: sum over table sets of C_xi q AREF",
     G::kAlways, kAero, kEvery},
    {26, "normal_aero_force", "NORM F(AERO)", "lb",
     "aerodynamic force along the normal (zeta) axis: sum over table sets of C_zeta q AREF",
     G::kAlways, kAero, kEvery},
    {27, "thrust", "THRUST", "lb",
     "propulsive thrust T along the roll axis from the TWC(K) option",
     G::kAlways, kThrust, kEvery},
    {28, "axial_force", "", "lb",
     "total force along the roll axis: thrust + axial aero force",
     G::kAlways, "", kEvery},
    {29, "yaw_aero_load", "YAW AERO LD", "g",
     "yaw aero force / weight; always 0",
     G::kNotModelled, "", kEvery},
    {30, "axial_aero_load", "AXIAL AERO LD", "g",
     "axial aero force / weight",
     G::kAlways, kAero, kEvery},
    {31, "normal_aero_load", "NORM AERO LD", "g",
     "normal aero force / weight",
     G::kAlways, kAero, kEvery},
    {32, "thrust_load", "THRUST LOAD", "g",
     "thrust / weight",
     G::kAlways, kThrust, kEvery},
    {33, "axial_load", "AXIAL LOAD", "g",
     "(thrust + axial aero force) / weight",
     G::kAlways, "", kEvery},
    {34, "total_aero_load", "TOTAL AERO LD", "g",
     "sqrt(yaw aero load^2 + axial aero load^2 + normal aero load^2)",
     G::kAlways, kAero, kEvery},
    {35, "total_load", "TOTAL LD", "g",
     "sqrt(yaw aero load^2 + axial load^2 + normal aero load^2)",
     G::kAlways, "", kEvery},
    {36, "ambient_pressure", "ATM PRESS", "psia",
     "atmospheric pressure, linear in altitude in the ALT/PRS table",
     G::kAlways, kAero, kEvery},
    {37, "speed_of_sound", "VEL SOUND", "ft/s",
     "speed of sound, linear in altitude in the ALT/VLS table",
     G::kAlways, kAero, kEvery},
    {38, "heat_flux", "HEAT FLUX", "lb/(ft*s)",
     "relative velocity times dynamic pressure: V q",
     G::kAlways, "", kAccepted},
    {39, "heating_parameter", "HEATING PAR", "lb/ft",
     "integral of V q dt",
     G::kState, "", kEvery},
    {40, "mach_number", "MACH NUMBER", "none",
     "relative velocity / speed of sound",
     G::kAlways, kAero, kEvery},
    {41, "inertial_velocity", "INRTL VELOCITY", "ft/s",
     "magnitude of the relative velocity plus the Earth-rotation velocity r WE cos(phi) east",
     G::kAlways, "", kAccepted},
    {42, "inertial_flight_path_angle", "INRTL GAMMA", "deg",
     "asin(V sin(gamma) / V_i): inertial velocity above the local horizontal",
     G::kAlways, "", kAccepted},
    {43, "pitch_angle", "PITCH ANGLE", "deg",
     "relative pitch attitude psi from the local vertical (up) to the roll axis; psi = 90 - gamma "
     "- alpha when sigma = lambda = 0",
     G::kAlways, "", kEvery},
    {44, "applied_force_azimuth", "FORCE (AZMTH)", "lb",
     "thrust + aero force component normal to the velocity, horizontal (beta direction)",
     G::kAlways, "", kEvery},
    {45, "applied_force_velocity", "FORCE (VEL)", "lb",
     "thrust + aero force component along the relative velocity",
     G::kAlways, "", kEvery},
    {46, "applied_force_flight_path", "FORCE (GAMMA)", "lb",
     "thrust + aero force component normal to the velocity in the vertical plane (gamma direction)",
     G::kAlways, "", kEvery},
    {47, "weight_flow_rate", "WEIGHT DOT", "lb/s",
     "weight flow consumed, from TWC(K) (TWD13 when TWC(K) = 0), plus the GIMAC flow when "
     "ATMC(K) = 2",
     G::kAlways, "", kEvery},
    {48, "specific_impulse", "ISP", "s",
     "thrust / weight flow rate",
     G::kAlways, kThrust, kEvery},
    {49, "downrange_angle", "DOWN RANGE", "deg",
     "central angle from the launch point (LAT, LNG) to the vehicle, 0-360, counted eastward "
     "when AZM < 180 and westward otherwise",
     G::kAlways, "", kAccepted},
    {50, "crossrange_angle", "CROSS RANGE", "deg",
     "dihedral angle at the launch point between the launch-vehicle and launch-target planes: "
     "azimuth of the vehicle - azimuth of the target, both 0-180",
     G::kCrossRange, "CRGF(M) >= 1", kAccepted},
    {51, "target_miss_angle", "TARGET DIST", "deg",
     "central angle between the vehicle and the target vector (TLAT(M), TLNG(M))",
     G::kCrossRange, "CRGF(M) >= 1", kAccepted},
    {52, "azimuth_from_launch_site", "AZIMUTH", "deg",
     "azimuth of the vehicle seen from the launch point, clockwise from north, 0-360",
     G::kRadarLaunch, "WOUT(K) >= 1 or CRGF(M) >= 1", kAccepted},
    {53, "position_1", "RADIUS(1)", "ft",
     "position component 1 (ZOUT 1-2: Earth-fixed axes; ZOUT >= 3: J1 of the AZMI/GTIP inertial "
     "frame)",
     G::kVectorComponents, "ZOUT >= 1", kAccepted},
    {54, "position_2", "RADIUS(2)", "ft",
     "position component 2 (frames as for 53)",
     G::kVectorComponents, "ZOUT >= 1", kAccepted},
    {55, "position_3", "RADIUS(3)", "ft",
     "position component 3 (frames as for 53)",
     G::kVectorComponents, "ZOUT >= 1", kAccepted},
    {56, "velocity_1", "VELOCITY(1)", "ft/s",
     "velocity component 1 (ZOUT 1-2: relative velocity, Earth-fixed axes; ZOUT >= 3: inertial "
     "velocity, J frame)",
     G::kVectorComponents, "ZOUT >= 1", kAccepted},
    {57, "velocity_2", "VELOCITY(2)", "ft/s",
     "velocity component 2 (frames as for 56)",
     G::kVectorComponents, "ZOUT >= 1", kAccepted},
    {58, "velocity_3", "VELOCITY(3)", "ft/s",
     "velocity component 3 (frames as for 56)",
     G::kVectorComponents, "ZOUT >= 1", kAccepted},
    {59, "acceleration_1", "ACCEL(1)", "ft/s^2",
     "acceleration component 1 in the J frame (ZOUT 1-2: applied + gravity; ZOUT >= 3: applied "
     "only, label ACCEL(A1))",
     G::kVectorComponents, "ZOUT >= 1", kAccepted},
    {60, "acceleration_2", "ACCEL(2)", "ft/s^2",
     "acceleration component 2 (as for 59)",
     G::kVectorComponents, "ZOUT >= 1", kAccepted},
    {61, "acceleration_3", "ACCEL(3)", "ft/s^2",
     "acceleration component 3 (as for 59)",
     G::kVectorComponents, "ZOUT >= 1", kAccepted},
    {62, "gravity_acceleration_1", "ACCEL(G1)", "ft/s^2",
     "gravity acceleration component 1 in the J frame",
     G::kVectorGravity, "ZOUT >= 3", kAccepted},
    {63, "gravity_acceleration_2", "ACCEL(G2)", "ft/s^2",
     "gravity acceleration component 2 in the J frame",
     G::kVectorGravity, "ZOUT >= 3", kAccepted},
    {64, "gravity_acceleration_3", "ACCEL(G3)", "ft/s^2",
     "gravity acceleration component 3 in the J frame",
     G::kVectorGravity, "ZOUT >= 3", kAccepted},
    {65, "inertial_azimuth", "INRTL AZIMUTH", "deg",
     "heading of the inertial velocity, clockwise from north, 0-360 (0 when it is vertical)",
     G::kAlways, "", kAccepted},
    {66, "inclination", "INCLINATION", "deg",
     "orbit inclination: acos(cos(phi) sin(inertial azimuth))",
     G::kOrbitalElements, kOrb, kAccepted},
    {67, "nodal_longitude", "NODAL LONG", "deg",
     "Earth-fixed longitude of the ascending node, 0-360",
     G::kOrbitalElements, kOrb, kAccepted},
    {68, "orbital_energy", "ENERGY (FPS)2", "ft^2/s^2",
     "twice the specific energy: V_i^2 - 2 CK / r",
     G::kOrbitalElements, kOrb, kAccepted},
    {69, "circular_velocity", "CIRCULAR VEL", "ft/s",
     "sqrt(CK / r) (V_i when the eccentricity is undefined)",
     G::kOrbitalElements, kOrb, kAccepted},
    {70, "apogee_radius", "APOGEE RAD", "ft",
     "a (1 + e) with a = -CK / energy; 0 unless the orbit is an ellipse",
     G::kOrbitalElements, kOrb, kAccepted},
    {71, "apogee_velocity", "APOGEE VEL", "ft/s",
     "sqrt(CK (1 - e) / r_a); 0 unless the orbit is an ellipse",
     G::kOrbitalElements, kOrb, kAccepted},
    {72, "orbital_energy_kps", "ENERGY (KPS)2", "km^2/s^2",
     "the energy of code 68 times CNV4^2",
     G::kOrbitalElements, kOrb, kAccepted},
    {73, "eccentricity", "ECCENTRICITY", "none",
     "e = sqrt(1 + p energy / CK), 0 when the radicand is not positive",
     G::kOrbitalElements, kOrb, kAccepted},
    {74, "semi_latus_rectum", "ORBITAL PAR", "ft",
     "orbital parameter p = h^2 / CK",
     G::kOrbitalElements, kOrb, kAccepted},
    {75, "angular_momentum", "", "ft^2/s",
     "h = r times the horizontal inertial speed",
     G::kOrbitalElements, kOrb, kAccepted},
    {76, "true_anomaly", "TRUE ANOMALY", "deg",
     "acos((p / r - 1) / e), 360 minus that while the inertial flight-path angle is negative",
     G::kOrbitalElements, kOrb, kAccepted},
    {77, "orbital_period", "PERIOD", "s",
     "2 pi a sqrt(a / CK); 0 unless the orbit is an ellipse",
     G::kOrbitalElements, kOrb, kAccepted},
    {78, "effective_pitch_rate", "PITCH RATE", "deg/s",
     "PITX(K) times the commanded pitch rate under a pitch-rate law, else the change of the pitch "
     "angle / time between accepted points",
     G::kAlways, "", kAccepted},
    {79, "slant_range_from_launch_site", "SLANT RANGE", "ft",
     "distance from the launch point (LAT, LNG, initial radius) to the vehicle",
     G::kRadarLaunch, "WOUT(K) >= 1", kAccepted},
    {80, "elevation_from_launch_site", "ELEV ANGLE", "deg",
     "elevation of the vehicle above the launch point's local (geocentric) horizontal",
     G::kRadarLaunch, "WOUT(K) >= 1", kAccepted},
    {81, "azimuth_from_target_site", "AZIMUTH(T)", "deg",
     "azimuth of the vehicle seen from the site on the target vector, clockwise from north, 0-360",
     G::kRadarTarget, "WOUT(K) >= 2 and CRGF(M) >= 1", kAccepted},
    {82, "slant_range_from_target_site", "SLANT RANGE(T)", "ft",
     "distance from the site at RDALT(M) above the surface on the target vector to the vehicle",
     G::kRadarTarget, "WOUT(K) >= 2 and CRGF(M) >= 1", kAccepted},
    {83, "elevation_from_target_site", "ELEV ANGLE(T)", "deg",
     "elevation of the vehicle above the target site's local (geocentric) horizontal",
     G::kRadarTarget, "WOUT(K) >= 2 and CRGF(M) >= 1", kAccepted},
    {84, "impact_latitude", "IMPACT LAT", "deg",
     "geocentric latitude where the current conic meets the surface (ORB 2: ellipsoid, iterated; "
     "ORB 3: sphere)",
     G::kImpact, kImp, kAccepted},
    {85, "impact_longitude", "IMPACT LONG", "deg",
     "impact longitude on the rotating Earth: non-rotating impact longitude - WE * time to impact",
     G::kImpact, kImp, kAccepted},
    {86, "impact_radius", "IMPACT RADIUS", "ft",
     "surface radius at the impact point (ORB 3: the initial geocentric radius)",
     G::kImpact, kImp, kAccepted},
    {87, "time_to_impact", "TIME TO IMPACT", "s",
     "Kepler time of flight from the current true anomaly to the impact true anomaly",
     G::kImpact, kImp, kAccepted},
    {88, "impact_longitude_nonrotating", "INST IMPCT LNG", "deg",
     "longitude of the impact point, Earth frozen at the current time",
     G::kImpact, kImp, kAccepted},
    {89, "impact_central_angle", "ANGLE TO IMPCT", "deg",
     "central angle from the vehicle to the impact point: impact true anomaly - true anomaly",
     G::kImpact, kImp, kAccepted},
    {90, "impact_true_anomaly", "", "deg",
     "true anomaly at impact, on the descending branch: 360 - acos((p / R_impact - 1) / e)",
     G::kImpact, kImp, kAccepted},
    {91, "argument_of_perigee", "PERIGEE ARG", "deg",
     "argument of latitude minus true anomaly; 0-360 unless PRIF(K) = 1",
     G::kOrbitalElements, kOrb, kAccepted},
    {92, "log10_dynamic_pressure", "", "log10(psf)",
     "log10 q; for q <= 0.001 psf a fictitious q = 9.6 * 10^(-|h - 260000| / 51000) * ((V + 1) / "
     "25800)^2",
     G::kAlways, "", kAccepted},
    {93, "target_azimuth_from_vehicle", "AZIMUTH(V)", "deg",
     "azimuth of the target site seen from the vehicle, clockwise from north",
     G::kLandingSite, "WOUT(K) = 3 and CRGF(M) >= 1", kAccepted},
    {94, "target_azimuth_difference", "AZIMUTH DIFF", "deg",
     "azimuth of the target from the vehicle - relative azimuth, shifted by 360 when more than 60 "
     "against the sign of d(beta)/dt",
     G::kLandingSite, "WOUT(K) = 3 and CRGF(M) >= 1", kAccepted},
    {95, "target_surface_range", "SURF RANGE(V)", "n.mi.",
     "target miss angle (rad) times the target's surface radius / CNV3",
     G::kLandingSite, "WOUT(K) = 3 and CRGF(M) >= 1", kAccepted},
    {96, "perigee_radius", "PERIGEE,RAD", "ft",
     "p / (1 + e)",
     G::kOrbitalElements, kOrb, kAccepted},
    {97, "perigee_latitude", "PERIGEE LAT", "deg",
     "asin(sin(inclination) sin(argument of perigee)), geocentric",
     G::kOrbitalElements, kOrb, kAccepted},
    {98, "apogee_latitude", "APOGEE LAT", "deg",
     "minus the perigee latitude",
     G::kOrbitalElements, kOrb, kAccepted},
    {99, "perigee_altitude", "PERIGEE ALT", "ft",
     "perigee radius - ellipsoid radius at the perigee latitude",
     G::kOrbitalElements, kOrb, kAccepted},
    {100, "apogee_altitude", "APOGEE ALT", "ft",
     "apogee radius - ellipsoid radius at the perigee latitude; 0 unless the orbit is an ellipse",
     G::kOrbitalElements, kOrb, kAccepted},
    {101, "target_altitude_error", "", "ft",
     "altitude - target altitude at TRANOM on the HANM x HPNM orbit: h - (r_T - R_s)",
     G::kOrbitTargeting, "ORB(K) >= 1 and HANM > 0", kAccepted},
    {102, "target_flight_path_angle_error", "", "deg",
     "inertial flight-path angle - the target orbit's flight-path angle at TRANOM",
     G::kOrbitTargeting, "ORB(K) >= 1 and HANM > 0", kAccepted},
    {103, "target_velocity_error", "", "ft/s",
     "inertial velocity - the target orbit's speed at TRANOM",
     G::kOrbitTargeting, "ORB(K) >= 1 and HANM > 0", kAccepted},
}};
// clang-format on

}  // namespace internal::output_table

/// Codes run from kFirstOutputCode to kLastOutputCode without a gap: the
/// original computes every one of them (a few are identically 0, group
/// kNotModelled). Its Z array has 120 slots, but 104–120 are never written.
inline constexpr int kFirstOutputCode = -1;
inline constexpr int kLastOutputCode = 103;
inline constexpr std::size_t kOutputParameterCount =
    static_cast<std::size_t>(kLastOutputCode - kFirstOutputCode + 1);
static_assert(internal::output_table::kOutputParameterTable.size() == kOutputParameterCount);

/// Every parameter, sorted by code.
constexpr std::span<const OutputParameterInfo> AllOutputParameters() {
  return internal::output_table::kOutputParameterTable;
}

namespace internal::output_table {
// Index-based look-ups: GCC's UBSan instrumentation makes pointer comparisons
// non-constant, so compile-time paths never compare pointers.
constexpr int IndexOfCode(int code) {
  if (code < kFirstOutputCode || code > kLastOutputCode) return -1;
  const int index = code - kFirstOutputCode;
  return kOutputParameterTable[static_cast<std::size_t>(index)].code == code ? index : -1;
}
constexpr int IndexOfName(std::string_view name) {
  for (std::size_t i = 0; i < kOutputParameterTable.size(); ++i) {
    if (kOutputParameterTable[i].name == name) return static_cast<int>(i);
  }
  return -1;
}
}  // namespace internal::output_table

/// The row of a code, or nullptr for a code the table does not hold (< -1 or
/// > 103). Termination reads any negative STGC as absolute time (see
/// TerminationKindOf) but only -1 has a row.
constexpr const OutputParameterInfo* FindOutputParameter(int code) {
  const int index = internal::output_table::IndexOfCode(code);
  if (index < 0) return nullptr;
  return &internal::output_table::kOutputParameterTable[static_cast<std::size_t>(index)];
}

/// The row with this snake_case name, or nullptr.
constexpr const OutputParameterInfo* FindOutputParameter(std::string_view name) {
  const int index = internal::output_table::IndexOfName(name);
  if (index < 0) return nullptr;
  return &internal::output_table::kOutputParameterTable[static_cast<std::size_t>(index)];
}

/// The code of a name, resolved at compile time: `z[OutputCode("altitude")]`.
/// A misspelt name does not compile.
consteval int OutputCode(std::string_view name) {
  const int index = internal::output_table::IndexOfName(name);
  if (index < 0) throw std::invalid_argument("unknown output parameter name");
  return internal::output_table::kOutputParameterTable[static_cast<std::size_t>(index)].code;
}

/// The row of a code as a value, for compile-time use (a code without a row
/// does not compile there; at run time it throws std::invalid_argument).
constexpr const OutputParameterInfo& OutputParameter(int code) {
  const int index = internal::output_table::IndexOfCode(code);
  if (index < 0) throw std::invalid_argument("no output parameter has this code");
  return internal::output_table::kOutputParameterTable[static_cast<std::size_t>(index)];
}

/// True for 1..7: the codes whose termination INTGRT handles as integrated
/// states (Newton on the state derivative; STGC = 7 adds PLD to STGV). The
/// other integrated states (17–20, 39) terminate like any output parameter.
constexpr bool IsStateCode(int code) { return code >= 1 && code <= 7; }

/// How INTGRT (3709–3725) and ENDCN (4000–4017) read a STGC/ECC code.
enum class TerminationKind {
  kAbsoluteTime,     ///< code < 0: absolute time (the value compared is t)
  kSectionTime,      ///< code = 0: time since the section started
  kState,            ///< 1..7: the integrated state
  kOutputParameter,  ///< >= 8: Z(code)
};

constexpr TerminationKind TerminationKindOf(int code) {
  if (code < 0) return TerminationKind::kAbsoluteTime;
  if (code == 0) return TerminationKind::kSectionTime;
  if (IsStateCode(code)) return TerminationKind::kState;
  return TerminationKind::kOutputParameter;
}

/// True when a STGC/ECC code names something the engine can evaluate: any
/// negative code (absolute time, as in the original), 0, or a code with a row.
constexpr bool IsValidEndCode(int code) {
  return code < 0 || internal::output_table::IndexOfCode(code) >= 0;
}

/// The twelve integrated states in the order of the state vector (manual
/// §4.2.3.3 a–l; TRAJB/EQTNL Y(1..12)). Angles in degrees, as in the
/// original and in kutta_merson.h.
enum class StateIndex : int {
  kRadius = 0,        ///< geocentric radius, ft (output code 1)
  kRelativeVelocity,  ///< ft/s (2)
  kFlightPathAngle,   ///< relative flight-path angle, deg (3)
  kAzimuth,           ///< relative azimuth, deg clockwise from north (4)
  kLatitude,          ///< geocentric latitude, deg (5)
  kLongitude,         ///< deg east (6)
  kWeight,            ///< lb (7)
  kIdealVelocity,     ///< ft/s (17)
  kGravityLoss,       ///< ft/s (18)
  kDragLoss,          ///< ft/s (19)
  kMisalignmentLoss,  ///< ft/s (20)
  kHeating,           ///< heating parameter, lb/ft = ft*lb/ft^2 (39)
};

/// Number of StateIndex values (equations_of_motion.h's kStateCount, kutta_merson.h's
/// kKuttaMersonTrajectoryStates: the same twelve).
inline constexpr int kIntegratedStateCount = 12;

namespace internal::output_table {
inline constexpr std::array<int, kIntegratedStateCount> kStateOutputCodes = {1, 2,  3,  4,  5,  6,
                                                                             7, 17, 18, 19, 20, 39};
}  // namespace internal::output_table

/// The output code that mirrors a state (EQTNL 2285–2289).
constexpr int StateOutputCode(StateIndex state) {
  return internal::output_table::kStateOutputCodes[static_cast<std::size_t>(state)];
}

/// The table row of a state: its name, label and unit.
constexpr const OutputParameterInfo& StateParameter(StateIndex state) {
  return OutputParameter(StateOutputCode(state));
}

/// The unit of a state (its table row's unit).
constexpr std::string_view StateUnit(StateIndex state) { return StateParameter(state).unit; }

/// The units the table uses (every row's unit is one of these).
std::span<const std::string_view> OutputUnits();

/// Every output parameter at one point of the trajectory, indexed by code
/// from -1 to 103: slot i of `slots` holds code i - 1 (so -1, absolute time,
/// is slot 0 and code c is slot c + 1). Each value is in its table row's unit.
/// Default: every value 0, which is what the original holds for a parameter
/// whose option is off. Fixed size, no allocation.
struct OutputVector {
  std::array<double, kOutputParameterCount> slots{};

  static constexpr bool Holds(int code) {
    return code >= kFirstOutputCode && code <= kLastOutputCode;
  }

  /// Unchecked in release builds (asserted in debug).
  constexpr double& operator[](int code) {
    assert(Holds(code));
    return slots[static_cast<std::size_t>(code - kFirstOutputCode)];
  }
  constexpr double operator[](int code) const {
    assert(Holds(code));
    return slots[static_cast<std::size_t>(code - kFirstOutputCode)];
  }

  /// Checked: std::out_of_range for a code outside -1..103 (a programmer
  /// error; validate user codes with IsValidEndCode first).
  double& at(int code);
  double at(int code) const;

  /// The value a STGC/ECC code reads: t for any negative code (so -5 reads
  /// like -1), else the slot of the code. std::out_of_range past 103.
  double EndValue(int code) const;

  constexpr double& operator[](StateIndex state) { return (*this)[StateOutputCode(state)]; }
  constexpr double operator[](StateIndex state) const { return (*this)[StateOutputCode(state)]; }
};

}  // namespace sssp::trajectory
