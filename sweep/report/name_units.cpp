#include "sweep/report/name_units.h"

#include "sweep/report/charts.h"

namespace sssp::sweep {

// The label's unit, "GLOW (lb)" -> "lb": AxisLabel holds the suffix table.
std::string UnitOfName(const std::string& name) {
  const std::string label = AxisLabel(name);
  const std::size_t open = label.rfind(" (");
  if (open == std::string::npos || label.back() != ')') return "";
  return label.substr(open + 2, label.size() - open - 3);
}

}  // namespace sssp::sweep
