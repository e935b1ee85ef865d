#include "engine/trajectory/kutta_merson.h"

namespace sssp::trajectory {

std::array<double, kKuttaMersonTrajectoryStates> ExpandSectionTolerances(
    const std::array<double, 8>& tolerance_by_input) {
  return internal::DefaultTolerance<kKuttaMersonTrajectoryStates>(tolerance_by_input);
}

const char* StepStatusName(StepStatus status) {
  switch (status) {
    case StepStatus::kAccepted:
      return "accepted";
    case StepStatus::kBelowMinimumContinued:
      return "below_minimum_continued";
    case StepStatus::kBelowMinimumAbort:
      return "below_minimum_abort";
    case StepStatus::kDerivativeFailed:
      return "derivative_failed";
    case StepStatus::kNonFinite:
      return "non_finite";
  }
  return "unknown";
}

// The trajectory instantiation is compiled once, here.
template struct StepControl<kKuttaMersonTrajectoryStates>;
template class KuttaMersonIntegrator<kKuttaMersonTrajectoryStates>;

}  // namespace sssp::trajectory
