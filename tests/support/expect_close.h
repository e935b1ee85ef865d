// Tolerance helper: one comparison with absolute and relative modes and NaN
// handling that prints the difference (used instead of bare EXPECT_NEAR).
#pragma once

#include <gtest/gtest.h>

namespace sssp::testing {

/// Passes when |actual - expected| <= abs_tol + rel_tol * |expected|.
/// NaN never passes, unless both are NaN.
::testing::AssertionResult IsClose(double actual, double expected, double abs_tol,
                                   double rel_tol = 0.0);

}  // namespace sssp::testing

#define SSSP_EXPECT_CLOSE(actual, expected, abs_tol, rel_tol) \
  EXPECT_TRUE(::sssp::testing::IsClose((actual), (expected), (abs_tol), (rel_tol)))
