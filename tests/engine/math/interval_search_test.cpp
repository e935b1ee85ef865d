#include "engine/math/interval_search.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace sssp::math {
namespace {

TEST(FindInterval, HalfOpenIntervalsWithTheTopPointInTheLast) {
  const std::vector<double> x = {0.0, 1.0, 2.5, 4.0};
  EXPECT_EQ(FindInterval(x, 0.0, 0), 0);
  EXPECT_EQ(FindInterval(x, 0.99, 2), 0);
  EXPECT_EQ(FindInterval(x, 1.0, 0), 1);  // a breakpoint starts its interval
  EXPECT_EQ(FindInterval(x, 3.0, 0), 2);
  EXPECT_EQ(FindInterval(x, 4.0, 0), 2);  // the top point belongs to the last interval
  EXPECT_EQ(FindInterval(std::vector<double>{5.0, 6.0}, 5.5, 7), 0);
}

TEST(FindInterval, TheHintNeverChangesTheAnswer) {
  std::vector<double> x(200);
  for (size_t i = 0; i < x.size(); ++i) x[i] = static_cast<double>(i * i) * 0.5;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> v(x.front(), x.back());
  std::uniform_int_distribution<int> hint(-10, 250);
  for (int trial = 0; trial < 5000; ++trial) {
    const double value = v(rng);
    const int k = FindInterval(x, value, hint(rng));
    ASSERT_LE(x[static_cast<size_t>(k)], value);
    ASSERT_TRUE(value < x[static_cast<size_t>(k) + 1] || k == static_cast<int>(x.size()) - 2);
    ASSERT_EQ(k, FindInterval(x, value, 0));
  }
}

}  // namespace
}  // namespace sssp::math
