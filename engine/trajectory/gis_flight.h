// A trajectory flown with its general iteration blocks (manual §4.2.3.2; the
// original GTSM driver, MSC-13914 lines 1786-1925): each active GIS block
// adjusts its control variables, trajectory after trajectory, until its end
// conditions are met (XNEW1 or XNEW4, engine/trajectory/gis_solvers.h); then
// the flight goes on with the converged values. Two passes, as GTSM's two
// calls: the ascent (sections 1..7, blocks 1-2) and the booster return
// (sections 8..SEC from the staging state, blocks 3-4). docs/gis-flight.md.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/model/case_input.h"
#include "engine/trajectory/control_variables.h"
#include "engine/trajectory/flight.h"
#include "engine/trajectory/gis_solvers.h"

namespace sssp::trajectory {

/// How one block's iteration ended.
struct GisBlockOutcome {
  int block = 0;
  GisStepType result = GisStepType::kInvalidInput;
  /// Trajectories of the block as the original counts them (TRAJB's W(9)):
  /// every trajectory of the iteration and, when the iteration failed, the
  /// block's re-flight that GTSM makes before it stops the case (GTSM 50:
  /// the trajectory the original's controls are left at, flown again for its
  /// print). That re-flight repeats a trajectory already flown, so it is
  /// counted, not flown again.
  int trajectories = 0;
  std::vector<double> controls;        ///< the last control values flown
  std::vector<double> end_conditions;  ///< their end-condition values
  /// End condition minus required value, per trajectory flown (e.c. units).
  std::vector<std::vector<double>> residual_history;
  std::string message;
  int restart_section = 1;  ///< the section each trajectory of the block starts at
  /// Derivative evaluations of the block: the sections before it (flown
  /// once) and all its trajectories.
  std::int64_t derivative_evaluations = 0;
  /// 1x1 blocks that converged: the last secant slope d(EC)/d(control), which
  /// the original keeps for the next iteration of a 1x1 block (XNEW1 -> SV(24)).
  std::optional<double> converged_slope;
};

struct IteratedFlightResult {
  bool succeeded() const;
  std::string input_error;              ///< a block or the inputs cannot be flown
  std::vector<GisBlockOutcome> blocks;  ///< the active blocks, in section order
  TrajectoryResult flight;              ///< the final flight with the converged controls
  model::ParameterSet data1{model::Block::kData1};  ///< $DATA1 with the converged controls
  /// The 1x1 slope after the pass: XNEW1 keeps one slope, SV(24), for
  /// whichever 1x1 block iterates next (block 1, then a 1x1 return block 3,
  /// then 4, then the next synthesis pass): IterationOptions::initial_slope,
  /// moved on by every 1x1 block that converged.
  double xnew1_slope = 100.0;
};

/// Storage the GIS iteration reuses from one trajectory, block, pass and case
/// to the next, so that a warm worker's trials allocate nothing: the trial
/// $DATA1, the end-condition values, each trial's flight, and the vectors of
/// the outcomes a caller is done with (Recycle). It carries no value from one
/// use to the next: every use overwrites what it then reads, so a result
/// never depends on it (tests/engine/synthesis/allocation_test.cpp).
struct GisScratch {
  model::ParameterSet trial{model::Block::kData1};
  std::vector<double> initial, residuals, end_values;
  std::vector<char> end_seen;
  FlightPlan plan, pass_plan;
  std::vector<GisBlockDefinition> definitions;
  std::vector<LcsBlockContext> contexts;
  TrajectoryResult prefix, flown;
  /// Outcomes whose storage a block takes (GisBlockOutcome's vectors and
  /// message), and residual rows whose storage a trajectory takes.
  std::vector<GisBlockOutcome> spare_outcomes;
  std::vector<std::vector<double>> spare_rows;
  /// Hands the outcomes' storage back for the next blocks; `blocks` is left empty.
  void Recycle(std::vector<GisBlockOutcome>* blocks);
  /// An outcome as default-constructed, on storage of a recycled one when there is one.
  GisBlockOutcome TakeOutcome();
};

struct IterationOptions {
  /// The 1x1 solver's first slope d(end condition)/d(control) (the
  /// synthesis supplies it, the original's SV(24); 100 alone).
  double initial_slope = 100.0;
  /// true (the original): the sections before a block's first primary control
  /// section are flown once and each trajectory restarts from the state saved
  /// there. false: each trajectory re-flies from the start of the pass (the
  /// launch or the staging state), which feels a secondary control lying
  /// before the block; kept for comparison.
  bool restart_at_block = true;
  /// The $DATA2 solid strap-ons the ascent flies with (the synthesis; none alone).
  SolidMotors solids;
  /// The trajectory inputs the pass builds and brings up to date, kept by the
  /// caller so that the next pass (the next synthesis iteration) rebuilds only
  /// the pieces whose $DATA1 elements changed since (the synthesis keeps one
  /// for the ascent and one for the return). Null: the pass builds its own.
  TrajectoryInputsCache* inputs = nullptr;
  /// The storage the blocks' trials reuse (GisScratch), kept by the caller;
  /// null: each block makes its own.
  GisScratch* scratch = nullptr;
};

/// Flies the ascent of $DATA1, sections 1..min(SEC, 7), with its active GIS
/// blocks 1-2 (ordered by their first section), then the whole ascent with
/// the converged controls; `recorder` sees only that final flight. Blocks 3-4
/// belong to the return pass. result.flight.sections[2] holds the staging
/// state (StagingStateOf).
IteratedFlightResult FlyWithIteration(const model::ParameterSet& data1, int fsec,
                                      const FlightBudget& budget, const IterationOptions& options,
                                      FlightRecorder* recorder);
/// The same into a caller's result, whose storage (and that of
/// options.scratch) it reuses: the result equals the one returned above.
void FlyWithIteration(const model::ParameterSet& data1, int fsec, const FlightBudget& budget,
                      const IterationOptions& options, FlightRecorder* recorder,
                      IteratedFlightResult* result);
/// The same with the default options and the given first slope.
IteratedFlightResult FlyWithIteration(const model::ParameterSet& data1, int fsec,
                                      const FlightBudget& budget, double initial_slope,
                                      FlightRecorder* recorder);

/// Where the booster return starts (TRAJB's KA = 8 initialisation, lines
/// 2025-2047): the staging point, the end of ascent section 3.
struct ReturnStart {
  double t_s = 0.0;         ///< staging time, absolute s (SW(20))
  State y = State::Zero();  ///< r, V, gamma, beta, phi, lambda at staging (SV(37), 8, 10, 31-33)
  /// The weight the return starts with, lb (SV(34) = WWAIT(6), TAMPER).
  double booster_entry_weight_lb = 0.0;
  /// sigma, alpha, lambda, psi at staging (SV(38-41)): the attitude the
  /// return's first section starts from.
  AttitudeAngles attitude;
};

/// The staging point of a flown ascent (the end of its section 3) with the
/// given entry weight; nullopt when the ascent did not complete section 3.
std::optional<ReturnStart> StagingStateOf(const TrajectoryResult& ascent,
                                          double booster_entry_weight_lb);

/// The booster return as its own pass (GTSM with SV(35) > 1.5): sections
/// 8..SEC of $DATA1 from `start` (weight = the entry weight, the ideal
/// velocity, losses and heating 0), the aerodynamics chosen by AC1-AC3
/// (return_flight), GIS blocks 3-4; then the whole return once more with the
/// converged controls, which `recorder` sees. The flyback range FLYBCK = 5
/// reads is result.flight.end_outputs[95] (n.mi., with a target on and
/// WOUT >= 3 in the last section); the largest load, result.flight.max_load_g.
/// An input error when SEC <= 7 or the entry weight is not positive.
IteratedFlightResult FlyReturnWithIteration(const model::ParameterSet& data1, int fsec,
                                            const ReturnStart& start, const FlightBudget& budget,
                                            const IterationOptions& options,
                                            FlightRecorder* recorder);
/// The same into a caller's result, whose storage it reuses (FlyWithIteration).
void FlyReturnWithIteration(const model::ParameterSet& data1, int fsec, const ReturnStart& start,
                            const FlightBudget& budget, const IterationOptions& options,
                            FlightRecorder* recorder, IteratedFlightResult* result);
IteratedFlightResult FlyReturnWithIteration(const model::ParameterSet& data1, int fsec,
                                            const ReturnStart& start, const FlightBudget& budget,
                                            double initial_slope, FlightRecorder* recorder);

}  // namespace sssp::trajectory
