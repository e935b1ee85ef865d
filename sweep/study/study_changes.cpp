#include "sweep/study/study_changes.h"

#include <cstdio>
#include <vector>

namespace sssp::sweep {
namespace {

std::string BudgetText(const synthesis::CaseBudget& b) {
  char wall[32];
  std::snprintf(wall, sizeof wall, "%.17g", b.max_wall_s);
  return "max_integration_steps " + std::to_string(b.max_integration_steps) +
         ", max_rhs_evaluations " + std::to_string(b.max_rhs_evaluations) + ", max_wall_s " + wall;
}

std::string TargetsText(const Variable& v) {
  std::string out;
  for (const ParameterTarget& t : v.targets) out += (out.empty() ? "" : " ") + t.Name();
  if (v.transform != Transform::kIdentity)
    out += std::string(" (") + TransformName(v.transform) + ")";
  return out;
}

// "a", "a and b", "a, b and c".
std::string Listed(const std::vector<std::string>& items) {
  std::string out;
  for (size_t i = 0; i < items.size(); ++i)
    out += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  return out;
}

}  // namespace

std::string ChangedBeyondLevels(const Study& stored, const Study& study) {
  std::vector<std::string> changes;
  if (stored.mode != study.mode) {
    changes.push_back(std::string("the mode (stored ") +
                      synthesis::EvaluationModeName(stored.mode) + ", this one " +
                      synthesis::EvaluationModeName(study.mode) + ")");
  }
  const synthesis::CaseBudget &a = stored.budget, &b = study.budget;
  if (a.max_integration_steps != b.max_integration_steps ||
      a.max_rhs_evaluations != b.max_rhs_evaluations || a.max_wall_s != b.max_wall_s) {
    changes.push_back("the budget (stored " + BudgetText(a) + "; this one " + BudgetText(b) + ")");
  }
  if (stored.design.type != study.design.type) {
    changes.push_back(std::string("the design (stored ") + DesignTypeName(stored.design.type) +
                      ", this one " + DesignTypeName(study.design.type) + ")");
  }
  for (size_t k = 0; k < stored.variables.size() && k < study.variables.size(); ++k) {
    const std::string was = TargetsText(stored.variables[k]), now = TargetsText(study.variables[k]);
    if (was != now) {
      changes.push_back("what variable '" + study.variables[k].name + "' sets (stored " + was +
                        ", this one " + now + ")");
    }
  }
  return Listed(changes);
}

}  // namespace sssp::sweep
