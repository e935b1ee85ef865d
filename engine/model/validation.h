// Checks a CaseInput against the manual's rules on values: option flags that
// take only listed values, options the manual marks "not available to user",
// table sizes within their dimension, table arguments in increasing order,
// inputs without a compiled value. The deck and JSON readers turn each
// finding into an error with the position the value came from.
#pragma once

#include <string>
#include <vector>

#include "engine/model/case_input.h"

namespace sssp::model {

struct ValueProblem {
  Scope scope = Scope::kTrajectory;
  const ParameterSpec* spec = nullptr;
  int flat_index = 0;
  std::string message;  ///< what is wrong and what is allowed
};

/// Advice for an input of `spec` element `flat_index` given in `scope`: an
/// orbiter-only input in the booster block and the reverse, a $DATA3 or
/// $DATA2 input the synthesis overwrites, an unused input. ($DATA1 inputs the
/// compiled ascent profile sets are ordinary inputs of a trajectory flown
/// alone; the synthesis reports those it overwrites when it runs.) Empty when the input is ordinary.
std::string InputAdvice(const ParameterSpec& spec, int flat_index, Scope scope);

/// Every rule the case breaks (empty when valid), in registry order.
std::vector<ValueProblem> ValidateCase(const CaseInput& input);

/// Ceres-style convenience: true when valid, else the first problem in `error`.
bool IsValid(const CaseInput& input, std::string* error);

}  // namespace sssp::model
