#include "engine/synthesis/case_evaluation.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "engine/math/flags.h"
#include "engine/synthesis/summary_metrics.h"
#include "engine/synthesis/synthesis.h"
#include "engine/trajectory/gis_flight.h"

namespace sssp::synthesis {
namespace {

namespace tr = sssp::trajectory;

// "iteration limit" -> "iteration_limit": failure codes are snake_case.
std::string SnakeCase(std::string_view words) {
  std::string code(words);
  for (char& c : code) {
    if (c == ' ' || c == '-') c = '_';
  }
  return code;
}

// Keeps the output parameters at the last section end the flight printed.
class EndRecorder final : public tr::FlightRecorder {
 public:
  void Record(Point point, int section, double t_s, const tr::State& y,
              const tr::FlightModel& model) override {
    if (point != Point::kSectionEnd) return;
    section_ = section;
    t_s_ = t_s;
    weight_lb_ = y[tr::state::kWeight];
    altitude_ft_ = model.Output(8);
    velocity_fps_ = y[tr::state::kVelocity];
    q_psf_ = model.Output(9);
    inertial_velocity_fps_ = model.Output(41);
    inertial_fpa_deg_ = model.Output(42);
    ideal_velocity_fps_ = y[tr::state::kIdealVelocity];
  }
  int section_ = 0;
  double t_s_ = 0, weight_lb_ = 0, altitude_ft_ = 0, velocity_fps_ = 0, q_psf_ = 0;
  double inertial_velocity_fps_ = 0, inertial_fpa_deg_ = 0, ideal_velocity_fps_ = 0;
};

using Clock = std::chrono::steady_clock;

// The case's wall-clock deadline, read from the clock once per case; none
// (max()) for max_wall_s <= 0, and for a limit past what the clock's
// nanoseconds hold (about 292 years), which no case comes near.
Clock::time_point Deadline(const CaseBudget& budget) {
  constexpr double kLongestWallS = 1e9;
  if (!(budget.max_wall_s > 0.0) || budget.max_wall_s >= kLongestWallS)
    return Clock::time_point::max();
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(budget.max_wall_s));
}

// $DATA1 flown as given with its GIS blocks; the 1x1 solver starts from the
// original's fallback slope (100), as `sssp trajectory` does.
// A warm start seeds the GIS-iterated elements and the 1x1 slope from the base.
CaseResult EvaluateTrajectory(const model::CaseInput& input, const CaseBudget& budget,
                              const WarmStart* warm_start, WarmStart* converged_state) {
  CaseResult out;
  tr::FlightBudget flight_budget;
  flight_budget.max_steps = budget.max_integration_steps;
  flight_budget.max_derivative_evaluations = budget.max_rhs_evaluations;
  flight_budget.deadline = Deadline(budget);
  const int fsec = math::FlagValue(input.synthesis.Get<"FSEC">());
  EndRecorder end;
  const tr::IteratedFlightResult run = [&] {
    if (warm_start == nullptr)
      return tr::FlyWithIteration(input.trajectory, fsec, flight_budget, 100.0, &end);
    model::ParameterSet data1 = input.trajectory;
    SeedElements(warm_start->steering, input.trajectory, &data1);
    return tr::FlyWithIteration(data1, fsec, flight_budget, warm_start->xnew1_slope, &end);
  }();
  const tr::TrajectoryResult& flight = run.flight;
  out.rhs_evaluations = flight.derivative_evaluations;
  out.integration_steps = flight.steps;
  for (const tr::GisBlockOutcome& block : run.blocks) out.iterations += block.trajectories;
  if (out.iterations == 0) out.iterations = 1;

  if (!run.input_error.empty() || !flight.input_error.empty()) {
    out.failure_code = "invalid_input";
    out.message = !run.input_error.empty() ? run.input_error : flight.input_error;
    return out;
  }
  for (const tr::GisBlockOutcome& block : run.blocks) {
    out.metrics.push_back({"gis" + std::to_string(block.block) + "_trajectories",
                           static_cast<double>(block.trajectories)});
    if (block.result == tr::GisStepType::kSubterranean && out.failure_code.empty()) {
      // The same code as a section flown below ground outside a block.
      out.failure_code = std::string("flight_") + tr::FlightFailureName(tr::FlightFailure::kSubterranean);
      out.message = "GIS block " + std::to_string(block.block) + ": " +
                    std::string(tr::ToString(block.result)) + " (" + block.message + ")";
    } else if (block.result != tr::GisStepType::kConverged && out.failure_code.empty()) {
      out.failure_code = "gis_" + SnakeCase(tr::ToString(block.result));
      out.message = "GIS block " + std::to_string(block.block) + ": " + block.message;
    }
  }
  if (!flight.succeeded() && out.failure_code.empty()) {
    out.failure_code = flight.failure == tr::FlightFailure::kBudget
                           ? "budget_exceeded"
                           : std::string("flight_") + tr::FlightFailureName(flight.failure);
    out.message = flight.message;
  }
  // A GIS block whose trajectory the deadline stopped ends as a block
  // failure: whatever failed once the deadline passed, failed for want of time.
  if (!out.failure_code.empty() &&
      (flight.failure == tr::FlightFailure::kWallTime ||
       (flight_budget.has_deadline() && Clock::now() >= flight_budget.deadline))) {
    out.failure_code = tr::FlightFailureName(tr::FlightFailure::kWallTime);
    out.message = "the case's wall-clock budget (max_wall_s) was spent; " + out.message;
  }
  out.metrics.push_back({"sections_flown", static_cast<double>(flight.sections.size())});
  out.metrics.push_back({"final_section", static_cast<double>(end.section_)});
  out.metrics.push_back({"final_time_s", end.t_s_});
  out.metrics.push_back({"final_altitude_ft", end.altitude_ft_});
  out.metrics.push_back({"final_velocity_relative_fps", end.velocity_fps_});
  out.metrics.push_back({"final_velocity_inertial_fps", end.inertial_velocity_fps_});
  out.metrics.push_back({"final_flight_path_angle_inertial_deg", end.inertial_fpa_deg_});
  out.metrics.push_back({"final_weight_lb", end.weight_lb_});
  out.metrics.push_back({"final_ideal_velocity_fps", end.ideal_velocity_fps_});
  out.metrics.push_back({"final_q_psf", end.q_psf_});
  out.metrics.push_back({"max_q_psf", flight.max_q_psf});
  if (converged_state != nullptr && out.failure_code.empty()) {
    *converged_state = WarmStart{};
    converged_state->steering = GisSteering(input.trajectory, run.data1);
    converged_state->xnew1_slope = run.xnew1_slope;
  }
  return out;
}

}  // namespace

const char* EvaluationModeName(EvaluationMode mode) {
  return mode == EvaluationMode::kSynthesis ? "synthesis" : "trajectory";
}

double CaseResult::MetricValue(std::string_view name, double missing) const {
  const auto it =
      std::find_if(metrics.begin(), metrics.end(), [&](const Metric& m) { return m.name == name; });
  return it == metrics.end() ? missing : it->value;
}

CaseResult EvaluateCase(const model::CaseInput& input, const CaseBudget& budget,
                        EvaluationMode mode, SynthesisWorkspace* workspace,
                        const WarmStart* warm_start, WarmStart* converged_state) {
  CaseResult out;
  EvaluateCase(input, budget, mode, workspace, warm_start, converged_state, &out);
  return out;
}

void EvaluateCase(const model::CaseInput& input, const CaseBudget& budget, EvaluationMode mode,
                  SynthesisWorkspace* workspace, const WarmStart* warm_start,
                  WarmStart* converged_state, CaseResult* result) {
  if (mode == EvaluationMode::kTrajectory) {
    *result = EvaluateTrajectory(input, budget, warm_start, converged_state);
    return;
  }
  SynthesisBudget synthesis_budget;
  synthesis_budget.max_integration_steps = budget.max_integration_steps;
  synthesis_budget.max_rhs_evaluations = budget.max_rhs_evaluations;
  synthesis_budget.deadline = Deadline(budget);
  SynthesisResult r =
      Synthesize(input, synthesis_budget, nullptr, workspace, warm_start, converged_state);
  CaseResult& out = *result;
  out.failure_code.clear();
  out.message.clear();
  if (!r.succeeded()) {
    out.failure_code = SynthesisFailureName(r.failure);
    out.message = r.message;
  }
  out.notes.clear();  // the notes moved over, the vector's storage kept
  for (std::string& note : r.notes) out.notes.push_back(std::move(note));
  out.iterations = static_cast<int>(r.passes.size());
  out.rhs_evaluations = r.rhs_evaluations;
  out.integration_steps = r.integration_steps;
  // A case that failed before a vehicle was sized has no sheet to report.
  if (r.orbiter.gross_weight_lb > 0.0 && r.booster.gross_weight_lb > 0.0) {
    SummaryMetrics(r, &out.metrics);
  } else {
    out.metrics.clear();
  }
  if (workspace != nullptr) {
    // The final pass's GIS outcomes: their storage serves the next case's blocks.
    workspace->gis.Recycle(&r.ascent_blocks);
    workspace->gis.Recycle(&r.return_blocks);
  }
}

}  // namespace sssp::synthesis
