// A trajectory flown with its general iteration blocks (manual §4.2.3.2; the
// original GTSM driver, MSC-13914 lines 1786-1925): each active GIS block
// adjusts its control variables, trajectory after trajectory, until its end
// conditions are met (XNEW1 or XNEW4, engine/trajectory/gis_solvers.h); then
// the flight goes on with the converged values. docs/gis-flight.md.
#pragma once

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
  int trajectories = 0;
  std::vector<double> controls;        ///< the last control values flown
  std::vector<double> end_conditions;  ///< their end-condition values
  /// End condition minus required value, per trajectory flown (e.c. units).
  std::vector<std::vector<double>> residual_history;
  std::string message;
};

struct IteratedFlightResult {
  bool succeeded() const;
  std::string input_error;              ///< a block or the inputs cannot be flown
  std::vector<GisBlockOutcome> blocks;  ///< the active blocks, in section order
  TrajectoryResult flight;              ///< the final flight with the converged controls
  model::ParameterSet data1{model::Block::kData1};  ///< $DATA1 with the converged controls
};

/// Flies $DATA1 with its active GIS blocks (ordered by their first section),
/// then the whole trajectory with the converged controls; `recorder` sees only
/// that final flight. `initial_slope` is the 1x1 solver's first slope
/// d(end condition)/d(control) (the synthesis supplies it; 100 alone).
/// Each trajectory re-flies from the launch: the sections before a block do
/// not depend on its controls unless a secondary control lies there, where the
/// original would keep the state saved at the block's first section.
IteratedFlightResult FlyWithIteration(const model::ParameterSet& data1, int fsec,
                                      const FlightBudget& budget, double initial_slope,
                                      FlightRecorder* recorder);

}  // namespace sssp::trajectory
