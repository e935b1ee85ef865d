#include "tests/support/expect_close.h"

#include <cmath>
#include <iomanip>
#include <sstream>

namespace sssp::testing {

::testing::AssertionResult IsClose(double actual, double expected, double abs_tol, double rel_tol) {
  if (std::isnan(actual) && std::isnan(expected)) return ::testing::AssertionSuccess();
  const double diff = std::fabs(actual - expected);
  const double allowed = abs_tol + rel_tol * std::fabs(expected);
  if (!std::isnan(diff) && diff <= allowed) return ::testing::AssertionSuccess();
  std::ostringstream out;
  out << std::setprecision(17) << "actual " << actual << " vs expected " << expected
      << ": difference " << diff << " exceeds " << allowed << " (abs " << abs_tol << ", rel "
      << rel_tol << ")";
  return ::testing::AssertionFailure() << out.str();
}

}  // namespace sssp::testing
