// Addressing a GIS block (general iteration scheme, manual §4.2.3.2): which
// $DATA1 elements its control variables are, how they are written, which end
// conditions it targets, and which sections it flies. The iteration itself
// (XNEW1/XNEW4) lives elsewhere; this module is what it stands on.
//
// Sources: manual §4.2.3.2 (CVC, CVN, ECC, ECN, EC, ECT, GIS, ITT1, CRGF);
// the original's CNTVR (lines 3181-3232), ENDCN (4000-4017), GTSM (1786-1925)
// and TRAJA (1250-1405, packing of VQ). Rules and tables: docs/control-variables.md.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/model/case_input.h"
#include "engine/model/parameter_registry.h"
#include "engine/trajectory/output_parameters.h"

namespace sssp::trajectory {

/// Simulation sections are numbered 1..15 (Q(73,15)); section 0 stands for the
/// initial conditions (manual §4.2.3.2 footnote).
inline constexpr int kMaxSection = 15;
/// B1..B4 of the CVN packing.
inline constexpr int kMaxSecondarySections = 4;
/// GIS blocks M = 1..4: 1-2 for the ascent, 3-4 for the return flight.
inline constexpr int kGisBlockCount = 4;

/// One control variable group: a $DATA1 parameter chosen by its input code
/// (CVC) and the sections named by CVN,
///   CVN = 100000000 B4 + 1000000 B3 + 10000 B2 + 100 B1 + A.
/// A is the section of the primary control variable, B1..B4 those of the
/// secondaries (0 = none). CVN = 0 (A = 0, no B) addresses the non-section
/// parameter V(CVC); A > 0 addresses the section parameter Q(CVC, A), as CNTVR does.
struct ControlVariable {
  const model::ParameterSpec* spec = nullptr;  ///< the parameter (registry-owned)
  int code = 0;                                ///< CVC: V index or Q row
  int primary_section = 0;                     ///< A; 0 for a non-section parameter
  std::array<int, kMaxSecondarySections> secondary_sections{};  ///< B1..B4; 0 = none

  bool is_section_parameter() const { return primary_section > 0; }
  /// Flat index of the primary element in its parameter (K-1, or 0 for a scalar).
  int primary_flat_index() const { return is_section_parameter() ? primary_section - 1 : 0; }
  /// The nonzero secondaries, in B1..B4 order.
  std::vector<int> secondaries() const;
  /// "PITX(1)" or "LAT".
  std::string PrimaryName() const;
};

/// Decodes CVC and CVN. Rejects (nullopt, reason in *error when given): a value
/// that is not a whole number, a negative CVN, a code no parameter has, a
/// non-section parameter with secondaries (it must be a solo member), a section
/// parameter without a primary section (A = 0), sections outside 1..15, a
/// GIS block parameter (its V slots hold the active block's own data), and a
/// parameter "not available to user".
std::optional<ControlVariable> DecodeControlVariable(double cvc, double cvn, std::string* error);

/// Value of the primary control variable.
double ReadControl(const model::ParameterSet& data1, const ControlVariable& control);

/// Sets the primary control variable to `new_primary_value` and moves every
/// secondary by the same increment, so each keeps its offset from the primary:
///   Q(CVC, B) <- new_primary_value + (Q(CVC, B) - Q(CVC, A)).
/// Restoring a saved value (CNTVR operation 3) is the same call.
void WriteControl(model::ParameterSet* data1, const ControlVariable& control,
                  double new_primary_value);

/// One end condition of a GIS block.
struct EndCondition {
  int code = 0;            ///< ECC: output code (<0 absolute time, 0 section time, else Z(code))
  int section = 0;         ///< ECN: section at whose end it is evaluated, 1..15
  double required = 0.0;   ///< EC, in the output parameter's unit
  double tolerance = 0.0;  ///< ECT: converged when |value - required| <= tolerance
};

/// One control variable group with its iteration data.
struct ControlGroup {
  ControlVariable variable;
  double increment = 0.0;  ///< DCV: forward-difference step (2×2 iteration), c.v. units
  double minimum = 0.0;    ///< CVL: the iteration fails below it, c.v. units
  double maximum = 0.0;    ///< CVM: the iteration fails above it, c.v. units
};

/// GIS block M as $DATA1 defines it.
struct GisBlockDefinition {
  int block = 0;             ///< M, 1..4
  int gis = 0;               ///< GIS(M): 0 inactive, 1-3 one variable (XNEW1), 4-8 two (XNEW4)
  int iteration_limit = 10;  ///< ITT1(M)
  int crossrange_flag = 0;   ///< CRGF(M)
  std::vector<ControlGroup> controls;        ///< one (GIS 1) or two (GIS 4); empty when inactive
  std::vector<EndCondition> end_conditions;  ///< as many as controls
  /// First section flown in each iteration: the lowest primary control section
  /// (sections before it are flown once and their end state saved). 0 when a
  /// control is a non-section parameter: the iteration restarts from the
  /// initial conditions ("section 0").
  int first_section = 0;
  /// Last section flown in each iteration: the largest ECN.
  int last_section = 0;

  bool active() const { return gis != 0; }
};

/// GIS block `block` (1..4) of a $DATA1 set. GIS(M) = 0 gives an inactive
/// definition (no controls). nullopt, with the reason in *error, for a block
/// that cannot be flown: GIS(M) other than 0, 1, 4 (the original's 2, 3, 5-8
/// silently fall back to 1×1 or 2×2), a control that DecodeControlVariable
/// rejects, an end-condition code without an output parameter, ECN outside
/// 1..15, an end condition before the block's first section, a primary control
/// section after the block's last section, CVL > CVM, a zero DCV for the 2×2
/// iteration, a negative ECT, ITT1 < 1, CRGF not 0, 1, 2 or 4 (or 2 for a
/// one-variable block).
std::optional<GisBlockDefinition> GisBlockFrom(const model::ParameterSet& data1, int block,
                                               std::string* error);
/// The same into *def, reusing the storage of its vectors; false (and *error)
/// where the overload above gives nullopt.
bool GisBlockFrom(const model::ParameterSet& data1, int block, GisBlockDefinition* def,
                  std::string* error);

/// True when the active blocks can be flown in order without overlapping:
/// each block must start after the last section of every earlier active block,
/// as GTSM flies them one after the other. A block that restarts from the
/// initial conditions (first_section 0) must be the first active block of its
/// flight (ascent 1-2, return 3-4). Otherwise false with the reason in *error.
bool ValidateBlocks(std::span<const GisBlockDefinition> blocks, std::string* error);

/// The value an end condition reads (ENDCN): absolute time t_s for a negative
/// code, the time since the section began for code 0, else z[code].
/// std::out_of_range for a code above the output table (validate first).
double EndConditionValue(int code, double t_s, double section_time_s, const OutputVector& z);

}  // namespace sssp::trajectory
