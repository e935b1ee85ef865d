// The Pareto front of two metrics over a study's feasible designs
// (docs/decisions.md): a design is dominated when another is no worse in both
// metrics and better in one. Sorting by the first metric and sweeping with a
// running best of the second finds the front in O(n log n).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

namespace sssp::sweep {

enum class Sense { kMinimize, kMaximize };

/// The indices of the non-dominated points (first[i], second[i]), ordered by
/// the first metric from best to worst (ties by the second, then by index).
/// A point with a non-finite coordinate takes no part. Two points equal in
/// both metrics are both on the front (neither is better in one).
std::vector<size_t> ParetoFront(std::span<const double> first, Sense first_sense,
                                std::span<const double> second, Sense second_sense);

}  // namespace sssp::sweep
