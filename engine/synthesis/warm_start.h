// Opt-in warm starts (docs/synthesis.md, "Warm starts"): the converged state
// of one case, the base of a study, that seeds the first pass of another.
// The original's MAIN starts case 2 of a deck from what case 1 left in COMMON
// (its stage states ORBSTO/BOOSTO, the $DATA1 steering its GIS blocks
// converged to, the PITX predictor's SV(17) and the 1x1 slope SV(24)); a warm
// start carries the same things, but always from one fixed base case, never
// from the case evaluated before, so that a study's results do not depend on
// the order, thread, rank or shard its cases ran on.
#pragma once

#include <initializer_list>
#include <utility>
#include <vector>

#include "engine/model/case_input.h"
#include "engine/weights/stage_sizing.h"

namespace sssp::synthesis {

/// The memory of the PITX and GIS-1 slope predictor (TAMPER 5728-5783; the
/// original's SV(14..17), SV(23), SV(24), SV(27), SV(28)).
struct PitchPredictor {
  double dlogq_dpitx_factor = 3.5;  ///< SV(17), MAIN's start value: d(log10 q)/d(PITX) over F
  double slope = 100.0;             ///< SV(24): the 1x1 solver's first slope
  double y_previous = 0.0;          ///< SV(15): the T/W term Y of the last pass
  double mu_b_previous = 0.0;       ///< SV(16): the booster mass ratio of the last pass
  double f_previous = 0.0;          ///< SV(27): the predictor's F of the last pass
  double c = 0.0;                   ///< SV(28): the azimuth constant C
};

/// One input element the base case's synthesis moved (a GIS-iterated $DATA1
/// element, a stage's gross-weight estimate, ...): its value as the base case
/// gave it and as the base converged it.
struct CarriedElement {
  const model::ParameterSpec* spec = nullptr;  ///< registry-owned
  int flat_index = 0;
  double input_value = 0.0;      ///< the base case's input
  double converged_value = 0.0;  ///< after the base case's last pass
};

/// The elements that the active GIS blocks 1-4 of `converged` control
/// (primary and secondary control variables), with their values in `input`
/// and in `converged`. Blocks that cannot be decoded contribute nothing.
std::vector<CarriedElement> GisSteering(const model::ParameterSet& input,
                                        const model::ParameterSet& converged);

/// Named elements of a block, {"WGROSS", 0} or {"C", 214} (subscript 0: a
/// scalar), with their values in `input` and `converged`.
std::vector<CarriedElement> NamedElements(const model::ParameterSet& input,
                                          const model::ParameterSet& converged,
                                          std::initializer_list<std::pair<const char*, int>> names);

/// Writes each element's converged value into `target`, except where
/// `case_input` (the case's own input of the block) differs from the base's
/// input: a value the case sets itself is kept. Returns how many were written.
int SeedElements(const std::vector<CarriedElement>& elements, const model::ParameterSet& case_input,
                 model::ParameterSet* target);

/// The converged state of the base case that another case starts from.
struct WarmStart {
  /// The GIS-iterated $DATA1 elements (steering parameters), base's values.
  std::vector<CarriedElement> steering;
  /// The 1x1 slope the base's last GIS block left (XNEW1 -> SV(24)).
  double xnew1_slope = 100.0;

  // Synthesis only (EvaluationMode::kSynthesis):
  bool has_synthesis_state = false;
  /// After the base's last pass; a case takes its d(log10 q)/d(PITX) factor
  /// SV(17) (the rest is the predictor's memory of the base's own passes).
  PitchPredictor predictor;
  /// The stage states ORBSTO/BOOSTO kept after the base's final sizing.
  weights::SizingState orbiter_state, booster_state;
  /// The $DATA3 elements the synthesis moves from pass to pass: the closed
  /// gross weight WGROSS (lb) and body volume VBODY (ft^3) that the next
  /// sizing starts from, the orbiter CTHRST of the TWLO loop, its payload
  /// C(103) of the GWREQ loop and the booster flyback fuel C(214).
  std::vector<CarriedElement> orbiter_elements, booster_elements;
  /// The design dynamic pressure of the base's last pass (SE(9), psf) and the
  /// base's $DATA2 QMAX (psf) it started from.
  double design_q_psf = 0.0, qmax_input_psf = 0.0;
  /// The orbiter mass ratio the base's ascent needed (GTSM mu) and the ΔV
  /// split's first estimate of it (VEHDF) for the base: a case starts from
  /// the first times the ratio of its own estimate to the base's.
  double orbiter_mass_ratio = 0.0, orbiter_mass_ratio_estimate = 0.0;
};

}  // namespace sssp::synthesis
