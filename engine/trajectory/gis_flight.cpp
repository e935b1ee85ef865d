#include "engine/trajectory/gis_flight.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "engine/math/flags.h"

namespace sssp::trajectory {
namespace {

// Records the end-condition values of a block at the ends of their sections
// (ENDCN: the last value of the parameter in section ECN).
class EndConditionRecorder final : public FlightRecorder {
 public:
  /// Keeps its values in *values and *seen (the caller's storage, reused).
  EndConditionRecorder(const std::vector<EndCondition>& conditions, std::vector<double>* values,
                       std::vector<char>* seen)
      : conditions_(conditions), values_(*values), seen_(*seen) {
    Reset();
  }

  /// As constructed, for the next trajectory (the storage stays).
  void Reset() {
    values_.assign(conditions_.size(), 0.0);
    seen_.assign(conditions_.size(), 0);
    section_start_s_ = 0.0;
  }

  void Record(Point point, int section, double t_s, const State&,
              const FlightModel& model) override {
    if (point == Point::kSectionStart) section_start_s_ = t_s;
    if (point != Point::kSectionEnd) return;
    for (size_t i = 0; i < conditions_.size(); ++i) {
      if (conditions_[i].section != section) continue;
      const int code = conditions_[i].code;
      values_[i] = code < 0 ? t_s : code == 0 ? t_s - section_start_s_ : model.Output(code);
      seen_[i] = 1;
    }
  }
  bool complete() const {
    return std::all_of(seen_.begin(), seen_.end(), [](char s) { return s != 0; });
  }
  const std::vector<double>& values() const { return values_; }

 private:
  const std::vector<EndCondition>& conditions_;
  std::vector<double>& values_;
  std::vector<char>& seen_;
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

// One of GTSM's two passes: its sections, its blocks and where it starts.
struct Pass {
  int first_section = 1;
  int last_section = 7;
  int first_block = 1;                    // blocks first_block, first_block + 1
  std::optional<FlightCheckpoint> start;  // nullopt: the launch
  bool return_flight = false;
  SolidMotors solids;  // the strap-ons the pass flies with
};

std::string FlightProblem(const TrajectoryResult& flown) {
  return flown.input_error.empty() ? flown.message : flown.input_error;
}

// Flies one block to convergence or failure, writing its controls into *d.
// `phase` is where the pass stands (nullopt: at the launch), `phase_section`
// its next section. On convergence *block_end holds the state after the
// block's last section and *context the block's linear-cotangent bookkeeping
// for the final flight.
GisBlockOutcome IterateBlock(const GisBlockDefinition& def, model::ParameterSet* d,
                             TrajectoryInputsCache* inputs,
                             const std::optional<FlightCheckpoint>& phase, int phase_section,
                             const FlightBudget& budget, const IterationOptions& options,
                             GisScratch& scratch, std::optional<FlightCheckpoint>* block_end,
                             LcsBlockContext* context) {
  GisBlockOutcome outcome = scratch.TakeOutcome();
  outcome.block = def.block;
  auto fail = [&](const std::string& message) {
    outcome.result = GisStepType::kInvalidInput;
    outcome.message = "GIS block " + std::to_string(def.block) + ": " + message;
    return outcome;
  };
  // GTSM 998: a trajectory below -10,000 ft stops the case with the
  // original's subterranean-flight message, after the re-flight GTSM makes.
  auto subterranean = [&](const std::string& where, const TrajectoryResult& flown) {
    outcome.result = GisStepType::kSubterranean;
    outcome.message = where + ": " + flown.message;
    ++outcome.trajectories;
    return outcome;
  };
  // The sections before the first primary control section are flown once
  // and the state there saved (GTSM 1847-1860); each trajectory restarts there.
  std::optional<FlightCheckpoint> restart = phase;
  int restart_section = phase_section;
  if (options.restart_at_block && def.first_section > phase_section) {
    std::string error;
    const TrajectoryInputs* in = inputs->For(*d, &error);
    if (!in) return fail(error);
    FlightPlan prefix;
    prefix.first_section = phase_section;
    prefix.last_section = def.first_section - 1;
    prefix.start = phase ? &*phase : nullptr;
    FlightCheckpoint saved;
    TrajectoryResult& flown = scratch.prefix;
    FlySections(*in, prefix, budget, nullptr, &saved, &flown);
    outcome.derivative_evaluations += flown.derivative_evaluations;
    if (flown.failure == FlightFailure::kSubterranean) {
      return subterranean("the sections before the block", flown);
    }
    if (!flown.succeeded()) {
      return fail("the sections before the block failed: " + FlightProblem(flown));
    }
    restart = saved;
    restart_section = def.first_section;
  }
  outcome.restart_section = restart_section;

  GisSolver solver(SolverOptions(def, options.initial_slope));
  std::vector<double>& initial = scratch.initial;
  initial.clear();
  for (const ControlGroup& g : def.controls) initial.push_back(ReadControl(*d, g.variable));
  GisStep step = solver.Start(initial);
  model::ParameterSet& trial = scratch.trial;
  trial = *d;
  std::vector<double>& residuals = scratch.residuals;
  residuals.assign(def.controls.size(), 0.0);
  // TRAJB 2090-2104: a linear-cotangent law set up in the block's sections
  // takes its end time with L = the block's control variables, t_f kept from
  // the block's first trajectory when L = 2.
  LcsBlockContext lcs;
  lcs.first_section = restart_section;
  lcs.last_section = def.last_section;
  lcs.control_variables = static_cast<int>(def.controls.size());
  FlightCheckpoint end;
  // One plan, recorder and result for every trajectory of the block, on the
  // scratch's storage: a trial allocates nothing of its own.
  FlightPlan& plan = scratch.plan;
  plan.first_section = restart_section;
  plan.last_section = def.last_section;  // each trajectory flies to the block's last section
  plan.start = restart ? &*restart : nullptr;
  EndConditionRecorder recorder(def.end_conditions, &scratch.end_values, &scratch.end_seen);
  TrajectoryResult& flown = scratch.flown;
  outcome.residual_history.reserve(static_cast<size_t>(std::max(0, def.iteration_limit)) + 2);
  while (step.fly_again()) {
    outcome.controls.assign(step.controls.begin(), step.controls.begin() + residuals.size());
    for (size_t i = 0; i < def.controls.size(); ++i) {
      WriteControl(&trial, def.controls[i].variable, step.controls[i]);
    }
    std::string error;
    const TrajectoryInputs* in = inputs->For(trial, &error);
    ++outcome.trajectories;
    if (!in) {
      return fail("trajectory " + std::to_string(outcome.trajectories) + ": " + error);
    }
    plan.lcs_blocks.assign(1, lcs);
    recorder.Reset();
    FlySections(*in, plan, budget, &recorder, &end, &flown);
    outcome.derivative_evaluations += flown.derivative_evaluations;
    if (flown.failure == FlightFailure::kSubterranean) {
      return subterranean("trajectory " + std::to_string(outcome.trajectories), flown);
    }
    if (!flown.succeeded() || !recorder.complete()) {
      return fail("trajectory " + std::to_string(outcome.trajectories) +
                  " failed: " + FlightProblem(flown));
    }
    lcs.first_trajectory = false;
    if (!std::isnan(flown.lcs_end_time_s)) lcs.previous_end_time_s = flown.lcs_end_time_s;
    outcome.end_conditions = recorder.values();
    for (size_t i = 0; i < residuals.size(); ++i) {
      residuals[i] = recorder.values()[i] - def.end_conditions[i].required;
    }
    std::vector<double> row;
    if (!scratch.spare_rows.empty()) {
      row = std::move(scratch.spare_rows.back());
      scratch.spare_rows.pop_back();
    }
    row.assign(residuals.begin(), residuals.end());
    outcome.residual_history.push_back(std::move(row));
    step = solver.Next(residuals);
  }
  outcome.result = step.type;
  outcome.message = step.message;
  outcome.converged_slope = solver.converged_slope();
  if (!step.succeeded()) {
    ++outcome.trajectories;  // GTSM 50: the re-flight before the case stops (see GisBlockOutcome)
    return outcome;
  }
  // The converged controls are those of the last trajectory: its end state is
  // where the pass goes on (the original re-flies the block once to save it).
  const bool last_flown =
      std::equal(outcome.controls.begin(), outcome.controls.end(), step.controls.begin());
  for (size_t i = 0; i < def.controls.size(); ++i) {
    WriteControl(d, def.controls[i].variable, step.controls[i]);
  }
  outcome.controls.assign(step.controls.begin(), step.controls.begin() + residuals.size());
  *context = lcs;
  if (!options.restart_at_block) return outcome;
  if (!last_flown) {
    std::string error;
    const TrajectoryInputs* in = inputs->For(*d, &error);
    if (!in) return fail(error);
    plan.lcs_blocks.assign(1, lcs);
    FlySections(*in, plan, budget, nullptr, &end, &flown);
    outcome.derivative_evaluations += flown.derivative_evaluations;
    if (!flown.succeeded()) return fail("the converged trajectory failed: " + FlightProblem(flown));
  }
  *block_end = end;
  return outcome;
}

// CRGF(M) = 1 or 2: EC1(M) or EC2(M) is the range angle from the launch point
// to the target TLAT(M), TLNG(M), by Table 4-1 (TRAJA 1510-1553).
bool SetTargetEndConditions(model::ParameterSet* d, std::string* error) {
  const std::optional<InitialConditions> initial = ComputeInitialConditions(*d, error);
  std::optional<GeometrySetUp> geometry;
  if (initial) {
    geometry = BuildGeometrySetUp(*d, initial->state, error, initial->input_azimuth_deg);
  }
  if (!geometry) return false;
  for (int m = 1; m <= kGisBlockCount; ++m) {
    const TargetGeometry& target = geometry->target(m);
    if (!target.defined || (target.end_condition != 1 && target.end_condition != 2)) continue;
    d->Set(target.end_condition == 1 ? "EC1" : "EC2", {m}, target.range_angle_deg);
  }
  return true;
}

// `result` as a fresh IteratedFlightResult with `data1` in it, on the storage
// it already has (its blocks' vectors go back to `scratch`).
void StartResult(const model::ParameterSet& data1, double initial_slope, GisScratch& scratch,
                 IteratedFlightResult* result) {
  result->input_error.clear();
  scratch.Recycle(&result->blocks);
  ClearKeepingStorage(&result->flight);
  result->data1 = data1;
  result->xnew1_slope = initial_slope;
}

void FlyPass(const model::ParameterSet& data1, int fsec, const Pass& pass,
             const FlightBudget& budget, const IterationOptions& options, FlightRecorder* recorder,
             IteratedFlightResult* result_out) {
  std::optional<GisScratch> own_scratch;
  GisScratch& scratch = options.scratch ? *options.scratch : own_scratch.emplace();
  IteratedFlightResult& result = *result_out;
  StartResult(data1, options.initial_slope, scratch, &result);
  std::string error;
  if (!SetTargetEndConditions(&result.data1, &error)) {
    result.input_error = error;
    return;
  }
  const model::ParameterSet& d = result.data1;
  // Every block's definition, made in the scratch's storage.
  std::vector<GisBlockDefinition>& all = scratch.definitions;
  all.resize(kGisBlockCount);
  for (int m = 1; m <= kGisBlockCount; ++m) {
    if (!GisBlockFrom(d, m, &all[static_cast<size_t>(m - 1)], &error)) {
      result.input_error = error;
      return;
    }
  }
  if (!ValidateBlocks(all, &error)) {
    result.input_error = error;
    return;
  }
  // The pass's own two blocks (GTSM: KI = 1, 2 on the ascent, 3, 4 on the return).
  std::array<const GisBlockDefinition*, kGisBlockCount> blocks{};
  size_t block_count = 0;
  for (const GisBlockDefinition& b : all) {
    if (b.active() && b.block >= pass.first_block && b.block <= pass.first_block + 1)
      blocks[block_count++] = &b;
  }
  // In the order they fly; an insertion sort of at most kGisBlockCount entries
  // (std::sort's 16-entry insertion step trips GCC 12's -Warray-bounds here).
  for (size_t i = 1; i < block_count; ++i) {
    for (size_t j = i; j > 0 && blocks[j]->first_section < blocks[j - 1]->first_section; --j) {
      std::swap(blocks[j], blocks[j - 1]);
    }
  }
  std::optional<FlightCheckpoint> phase = pass.start;
  int phase_section = pass.first_section;
  // Built once for the pass (or carried from the caller's previous pass);
  // each trial rebuilds only what its controls change.
  std::optional<TrajectoryInputsCache> own_inputs;
  TrajectoryInputsCache* carried = options.inputs;
  if (carried) {
    carried->Retarget(fsec, pass.solids, pass.return_flight);
  } else {
    carried = &own_inputs.emplace(fsec, pass.solids, pass.return_flight);
  }
  TrajectoryInputsCache& inputs = *carried;
  std::vector<LcsBlockContext>& contexts = scratch.contexts;
  contexts.clear();
  contexts.reserve(block_count);
  result.blocks.reserve(block_count);
  // One 1x1 slope for the whole pass (SV(24)): each 1x1 block starts from what
  // the previous one converged with.
  IterationOptions block_options = options;
  result.xnew1_slope = options.initial_slope;
  for (size_t k = 0; k < block_count; ++k) {
    const GisBlockDefinition& def = *blocks[k];
    if (def.last_section > pass.last_section) continue;  // the original skips a block beyond LSEC
    if (def.last_section < phase_section) {
      result.input_error = "GIS block " + std::to_string(def.block) + " ends in section " +
                           std::to_string(def.last_section) + ", before section " +
                           std::to_string(phase_section) + " of its pass";
      return;
    }
    std::optional<FlightCheckpoint> block_end;
    LcsBlockContext context;
    block_options.initial_slope = result.xnew1_slope;
    result.blocks.push_back(IterateBlock(def, &result.data1, &inputs, phase, phase_section, budget,
                                         block_options, scratch, &block_end, &context));
    // A failed block ends the case, as a failed GIS abandons the synthesis case.
    if (result.blocks.back().result != GisStepType::kConverged) return;
    if (const auto& slope = result.blocks.back().converged_slope; slope && std::isfinite(*slope)) {
      result.xnew1_slope = *slope;
    }
    contexts.push_back(context);
    if (block_end) {
      phase = block_end;
      phase_section = def.last_section + 1;
    }
  }
  // The whole pass once more with every converged control, each block's
  // sections with its linear-cotangent bookkeeping (the original's re-flight).
  const TrajectoryInputs* in = inputs.For(result.data1, &error);
  if (!in) {
    result.flight.input_error = error;
    return;
  }
  FlightPlan& plan = scratch.pass_plan;
  plan.first_section = pass.first_section;
  plan.last_section = pass.last_section;
  plan.start = pass.start ? &*pass.start : nullptr;
  plan.lcs_blocks.assign(contexts.begin(), contexts.end());
  FlySections(*in, plan, budget, recorder, nullptr, &result.flight);
}

int SectionCount(const model::ParameterSet& d) { return math::FlagValue(d.Get<"SEC">()); }

}  // namespace

void GisScratch::Recycle(std::vector<GisBlockOutcome>* blocks) {
  for (GisBlockOutcome& b : *blocks) spare_outcomes.push_back(std::move(b));
  blocks->clear();
}

GisBlockOutcome GisScratch::TakeOutcome() {
  if (spare_outcomes.empty()) return GisBlockOutcome{};
  GisBlockOutcome spare = std::move(spare_outcomes.back());
  spare_outcomes.pop_back();
  for (std::vector<double>& row : spare.residual_history) spare_rows.push_back(std::move(row));
  GisBlockOutcome out;
  out.controls = std::move(spare.controls);
  out.end_conditions = std::move(spare.end_conditions);
  out.residual_history = std::move(spare.residual_history);
  out.message = std::move(spare.message);
  out.controls.clear();
  out.end_conditions.clear();
  out.residual_history.clear();
  out.message.clear();
  return out;
}

bool IteratedFlightResult::succeeded() const {
  if (!input_error.empty() || !flight.succeeded()) return false;
  return std::all_of(blocks.begin(), blocks.end(),
                     [](const GisBlockOutcome& b) { return b.result == GisStepType::kConverged; });
}

void FlyWithIteration(const model::ParameterSet& data1, int fsec, const FlightBudget& budget,
                      const IterationOptions& options, FlightRecorder* recorder,
                      IteratedFlightResult* result) {
  // GTSM's ascent call: sections 1..SV(36) = 7, fewer when SEC < 7.
  Pass pass;
  pass.first_section = 1;
  pass.last_section = std::clamp(SectionCount(data1), 1, kAscentSectionCount);
  pass.first_block = 1;
  pass.solids = options.solids;
  FlyPass(data1, fsec, pass, budget, options, recorder, result);
}

IteratedFlightResult FlyWithIteration(const model::ParameterSet& data1, int fsec,
                                      const FlightBudget& budget, const IterationOptions& options,
                                      FlightRecorder* recorder) {
  IteratedFlightResult result;
  FlyWithIteration(data1, fsec, budget, options, recorder, &result);
  return result;
}

IteratedFlightResult FlyWithIteration(const model::ParameterSet& data1, int fsec,
                                      const FlightBudget& budget, double initial_slope,
                                      FlightRecorder* recorder) {
  IterationOptions options;
  options.initial_slope = initial_slope;
  return FlyWithIteration(data1, fsec, budget, options, recorder);
}

std::optional<ReturnStart> StagingStateOf(const TrajectoryResult& ascent,
                                          double booster_entry_weight_lb) {
  constexpr int kStagingSection = 3;
  for (size_t i = 0; i < ascent.sections.size(); ++i) {
    const SectionResult& s = ascent.sections[i];
    if (s.number != kStagingSection || s.end == SectionEnd::kAborted) continue;
    ReturnStart start;
    start.t_s = s.t_end_s;
    start.y = s.y_end;
    start.booster_entry_weight_lb = booster_entry_weight_lb;
    if (i < ascent.section_end_attitudes.size()) start.attitude = ascent.section_end_attitudes[i];
    return start;
  }
  return std::nullopt;
}

void FlyReturnWithIteration(const model::ParameterSet& data1, int fsec, const ReturnStart& start,
                            const FlightBudget& budget, const IterationOptions& options,
                            FlightRecorder* recorder, IteratedFlightResult* result) {
  const int sections = SectionCount(data1);
  if (sections <= kAscentSectionCount || !(start.booster_entry_weight_lb > 0.0) ||
      !start.y.allFinite() || !std::isfinite(start.t_s)) {
    GisScratch own_scratch;
    StartResult(data1, IteratedFlightResult{}.xnew1_slope,
                options.scratch ? *options.scratch : own_scratch, result);
    result->input_error =
        sections <= kAscentSectionCount
            ? "no booster return: SEC must exceed 7"
            : "the return needs a finite staging state and a positive entry weight";
    return;
  }
  // TRAJB 2025-2047: the staging state with the entry weight, the ideal
  // velocity, the losses and the heating 0; the staging attitude.
  Pass pass;
  pass.first_section = kAscentSectionCount + 1;
  pass.last_section = std::min(sections, kMaxSections);
  pass.first_block = 3;
  pass.return_flight = true;
  FlightCheckpoint c;
  c.next_section = pass.first_section;
  c.t_s = start.t_s;
  c.y = start.y;
  c.y[state::kWeight] = start.booster_entry_weight_lb;
  for (int k = state::kIdealVelocity; k <= state::kHeating; ++k) c.y[k] = 0.0;
  c.model.section = pass.first_section;
  c.model.entry = start.attitude;
  c.model.latest = start.attitude;
  pass.start = c;
  FlyPass(data1, fsec, pass, budget, options, recorder, result);
}

IteratedFlightResult FlyReturnWithIteration(const model::ParameterSet& data1, int fsec,
                                            const ReturnStart& start, const FlightBudget& budget,
                                            const IterationOptions& options,
                                            FlightRecorder* recorder) {
  IteratedFlightResult result;
  FlyReturnWithIteration(data1, fsec, start, budget, options, recorder, &result);
  return result;
}

IteratedFlightResult FlyReturnWithIteration(const model::ParameterSet& data1, int fsec,
                                            const ReturnStart& start, const FlightBudget& budget,
                                            double initial_slope, FlightRecorder* recorder) {
  IterationOptions options;
  options.initial_slope = initial_slope;
  return FlyReturnWithIteration(data1, fsec, start, budget, options, recorder);
}

}  // namespace sssp::trajectory
