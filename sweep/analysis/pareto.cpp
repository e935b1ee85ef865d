#include "sweep/analysis/pareto.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sssp::sweep {

std::vector<size_t> ParetoFront(std::span<const double> first, Sense first_sense,
                                std::span<const double> second, Sense second_sense) {
  if (first.size() != second.size()) {
    throw std::invalid_argument("ParetoFront: the two metrics have different lengths");
  }
  // Both metrics as "smaller is better".
  const auto cost = [](double v, Sense s) { return s == Sense::kMinimize ? v : -v; };
  std::vector<size_t> order;
  order.reserve(first.size());
  for (size_t i = 0; i < first.size(); ++i) {
    if (std::isfinite(first[i]) && std::isfinite(second[i])) order.push_back(i);
  }
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const double fa = cost(first[a], first_sense), fb = cost(first[b], first_sense);
    if (fa != fb) return fa < fb;
    const double sa = cost(second[a], second_sense), sb = cost(second[b], second_sense);
    if (sa != sb) return sa < sb;
    return a < b;
  });
  std::vector<size_t> front;
  for (size_t k = 0; k < order.size(); ++k) {
    const size_t i = order[k];
    const double s = cost(second[i], second_sense);
    if (front.empty()) {
      front.push_back(i);
      continue;
    }
    const size_t last = front.back();
    const double best_s = cost(second[last], second_sense);
    const bool same_point = cost(first[last], first_sense) == cost(first[i], first_sense) &&
                            best_s == s;
    // Sorted by the first metric, a later point is non-dominated only when it
    // is strictly better in the second, or equal to the last front point in both.
    if (s < best_s || same_point) front.push_back(i);
  }
  return front;
}

}  // namespace sssp::sweep
