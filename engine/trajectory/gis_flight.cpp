#include "engine/trajectory/gis_flight.h"

#include <algorithm>

namespace sssp::trajectory {
namespace {

// Records the end-condition values of a block at the ends of their sections
// (ENDCN: the last value of the parameter in section ECN).
class EndConditionRecorder final : public FlightRecorder {
 public:
  explicit EndConditionRecorder(const std::vector<EndCondition>& conditions)
      : conditions_(conditions), values_(conditions.size(), 0.0), seen_(conditions.size(), false) {}

  void Record(Point point, int section, double t_s, const State&,
              const FlightModel& model) override {
    if (point == Point::kSectionStart) section_start_s_ = t_s;
    if (point != Point::kSectionEnd) return;
    for (size_t i = 0; i < conditions_.size(); ++i) {
      if (conditions_[i].section != section) continue;
      const int code = conditions_[i].code;
      values_[i] = code < 0 ? t_s : code == 0 ? t_s - section_start_s_ : model.Output(code);
      seen_[i] = true;
    }
  }
  bool complete() const {
    return std::all_of(seen_.begin(), seen_.end(), [](bool s) { return s; });
  }
  const std::vector<double>& values() const { return values_; }

 private:
  const std::vector<EndCondition>& conditions_;
  std::vector<double> values_;
  std::vector<bool> seen_;
  double section_start_s_ = 0.0;
};

GisSolverOptions SolverOptions(const GisBlockDefinition& def, double initial_slope) {
  GisSolverOptions o;
  o.control_count = static_cast<int>(def.controls.size());
  for (size_t i = 0; i < def.controls.size(); ++i) {
    o.control_increment[i] = def.controls[i].increment;
    o.control_minimum[i] = def.controls[i].minimum;
    o.control_maximum[i] = def.controls[i].maximum;
    o.end_condition_tolerance[i] = def.end_conditions[i].tolerance;
  }
  o.max_iterations = def.iteration_limit;
  o.initial_slope = initial_slope;
  return o;
}

// Flies one block to convergence or failure, writing its controls into *d.
GisBlockOutcome IterateBlock(const GisBlockDefinition& def, model::ParameterSet* d, int fsec,
                             const FlightBudget& budget, double initial_slope) {
  GisBlockOutcome outcome;
  outcome.block = def.block;
  GisSolver solver(SolverOptions(def, initial_slope));
  std::vector<double> initial;
  for (const ControlGroup& g : def.controls) initial.push_back(ReadControl(*d, g.variable));
  GisStep step = solver.Start(initial);
  // Each trajectory of the block flies to the block's last section only.
  model::ParameterSet trial = *d;
  trial.Set("SEC", {}, static_cast<double>(def.last_section));
  std::vector<double> residuals(def.controls.size(), 0.0);
  while (step.fly_again()) {
    outcome.controls.assign(step.controls.begin(), step.controls.begin() + residuals.size());
    for (size_t i = 0; i < def.controls.size(); ++i) {
      WriteControl(&trial, def.controls[i].variable, step.controls[i]);
    }
    EndConditionRecorder recorder(def.end_conditions);
    const TrajectoryResult flown = FlyTrajectory(trial, fsec, budget, &recorder);
    ++outcome.trajectories;
    if (!flown.succeeded() || !recorder.complete()) {
      outcome.result = GisStepType::kInvalidInput;
      outcome.message = "GIS block " + std::to_string(def.block) + ": trajectory " +
                        std::to_string(outcome.trajectories) + " failed: " +
                        (flown.input_error.empty() ? flown.message : flown.input_error);
      return outcome;
    }
    outcome.end_conditions = recorder.values();
    for (size_t i = 0; i < residuals.size(); ++i) {
      residuals[i] = recorder.values()[i] - def.end_conditions[i].required;
    }
    outcome.residual_history.push_back(residuals);
    step = solver.Next(residuals);
  }
  outcome.result = step.type;
  outcome.message = step.message;
  if (step.succeeded()) {
    for (size_t i = 0; i < def.controls.size(); ++i) {
      WriteControl(d, def.controls[i].variable, step.controls[i]);
    }
    outcome.controls.assign(step.controls.begin(), step.controls.begin() + residuals.size());
  }
  return outcome;
}

}  // namespace

bool IteratedFlightResult::succeeded() const {
  if (!input_error.empty() || !flight.succeeded()) return false;
  return std::all_of(blocks.begin(), blocks.end(),
                     [](const GisBlockOutcome& b) { return b.result == GisStepType::kConverged; });
}

IteratedFlightResult FlyWithIteration(const model::ParameterSet& data1, int fsec,
                                      const FlightBudget& budget, double initial_slope,
                                      FlightRecorder* recorder) {
  IteratedFlightResult result;
  result.data1 = data1;
  // CRGF(M) = 1 or 2: EC1(M) or EC2(M) is the range angle from the launch point
  // to the target TLAT(M), TLNG(M), by Table 4-1 (TRAJA 1510-1553).
  {
    std::string error;
    const std::optional<InitialConditions> initial = ComputeInitialConditions(data1, &error);
    std::optional<GeometrySetUp> geometry;
    if (initial) {
      geometry = BuildGeometrySetUp(data1, initial->state, &error, initial->input_azimuth_deg);
    }
    if (!geometry) {
      result.input_error = error;
      return result;
    }
    for (int m = 1; m <= kGisBlockCount; ++m) {
      const TargetGeometry& target = geometry->target(m);
      if (!target.defined || (target.end_condition != 1 && target.end_condition != 2)) continue;
      result.data1.Set(target.end_condition == 1 ? "EC1" : "EC2", {m}, target.range_angle_deg);
    }
  }
  const model::ParameterSet& d = result.data1;
  std::vector<GisBlockDefinition> blocks;
  for (int m = 1; m <= kGisBlockCount; ++m) {
    std::string error;
    std::optional<GisBlockDefinition> def = GisBlockFrom(d, m, &error);
    if (!def) {
      result.input_error = error;
      return result;
    }
    blocks.push_back(std::move(*def));
  }
  std::string error;
  if (!ValidateBlocks(blocks, &error)) {
    result.input_error = error;
    return result;
  }
  std::erase_if(blocks, [](const GisBlockDefinition& b) { return !b.active(); });
  std::sort(blocks.begin(), blocks.end(),
            [](const auto& a, const auto& b) { return a.first_section < b.first_section; });
  const int sections = static_cast<int>(d.Get("SEC") + 0.1);
  for (const GisBlockDefinition& def : blocks) {
    if (def.last_section > sections) continue;  // the original skips a block beyond SEC
    result.blocks.push_back(IterateBlock(def, &result.data1, fsec, budget, initial_slope));
    // A failed block ends the case, as a failed GIS abandons the synthesis case.
    if (result.blocks.back().result != GisStepType::kConverged) return result;
  }
  result.flight = FlyTrajectory(result.data1, fsec, budget, recorder);
  return result;
}

}  // namespace sssp::trajectory
