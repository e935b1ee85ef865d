// The table look-up every model shares: which interval of a strictly
// increasing argument list holds a value. The original kept the last
// interval found in a static per routine; here the caller keeps it as a hint,
// which only shortens the search and never changes its answer.
#pragma once

#include <algorithm>
#include <span>

namespace sssp::math {

/// Intervals a hinted search walks before it falls back to bisection: a
/// trajectory step moves an interval or two, and the walk stays bounded
/// whatever the hint.
inline constexpr int kMaxHintWalk = 4;

/// The zero-based interval k, 0 <= k <= n-2, with x[k] <= v < x[k+1], or the
/// last interval for v == x[n-1] (n = x.size() >= 2, x strictly increasing,
/// x[0] <= v <= x[n-1]). The answer is unique, so `start` changes only the
/// cost of the search. No allocation.
inline int FindInterval(std::span<const double> x, double v, int start) {
  const int last = static_cast<int>(x.size()) - 2;
  int k = std::clamp(start, 0, last);
  for (int step = 0; step <= kMaxHintWalk; ++step) {
    if (v < x[static_cast<size_t>(k)]) {
      --k;  // k > 0 here since v >= x[0]
    } else if (k < last && v >= x[static_cast<size_t>(k) + 1]) {
      ++k;
    } else {
      return k;
    }
  }
  const int above = static_cast<int>(std::upper_bound(x.begin(), x.end(), v) - x.begin());
  return std::clamp(above - 1, 0, last);
}

}  // namespace sssp::math
