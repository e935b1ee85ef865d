// The standard reading of a factorial grid (docs/decisions.md): the main
// effect of each variable on each metric (mean, min and max over the other
// variables at each of its levels) and the two-factor interactions (the
// cell means of each pair, and the interaction's share of their variance),
// computed in one streaming pass over a StudyReader: memory follows the
// levels, never the number of cases.
//
//   main effect     for each level a of A: mean, min, max of y over the
//                   converged cases with A = a, and how many there are
//   cell mean       m_ab = mean of y over the converged cases with A = a, B = b
//   additive fit    f_ab = mu + alpha_a + beta_b, least squares over the
//                   cells that have a mean (each cell weighs one)
//   share           1 - SS(additive) / SS(total) = SS_res / SS_tot, where
//                   SS_tot = sum (m_ab - mean m)^2 and SS_res = sum (m_ab - f_ab)^2
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sweep/store/study_reader.h"

namespace sssp::sweep {

/// One metric at one level of one variable, over every other variable.
struct LevelEffect {
  double level = 0.0;                    ///< the stored level, in the variable's unit
  std::int64_t converged = 0;            ///< converged cases with a finite value of the metric
  std::int64_t failed = 0;               ///< failed cases at this level
  std::int64_t pending = 0;              ///< pending cases at this level
  std::optional<double> mean, min, max;  ///< over the `converged` values; nullopt when none
};

struct MainEffect {
  std::string variable, metric;
  std::vector<LevelEffect> levels;  ///< one per level, ascending
};

/// One metric in one cell (a, b) of a pair of variables.
struct InteractionCell {
  std::int64_t converged = 0;  ///< converged cases with a finite value
  std::int64_t failed = 0;
  std::optional<double> mean;  ///< nullopt when no converged value
};

struct Interaction {
  std::string first, second, metric;  ///< first before second in study order
  std::vector<double> first_levels, second_levels;
  std::vector<std::vector<InteractionCell>> cells;  ///< [first level][second level]
  /// 1 - SS(additive fit) / SS(total) of the cell means, in [0, 1]; nullopt
  /// when it is undefined (fewer cells than the additive fit has terms + 1,
  /// or every cell mean equal).
  std::optional<double> share;
};

struct GridEffects {
  std::string study;
  std::vector<std::string> variables;  ///< the grid variables (those with levels), study order
  std::vector<std::string> metrics;
  std::int64_t cases = 0, converged = 0, failed = 0, pending = 0;
  /// Cases whose value of a grid variable is none of its levels (not counted
  /// in any effect; 0 for a study the grid wrote).
  std::int64_t off_level = 0;
  std::vector<MainEffect> main_effects;   ///< variable-major, metrics in order
  std::vector<Interaction> interactions;  ///< pairs (i < j) in study order, metrics in order

  const MainEffect* FindMain(const std::string& variable, const std::string& metric) const;
  const Interaction* FindInteraction(const std::string& first, const std::string& second,
                                     const std::string& metric) const;
};

/// Adds cases one at a time; Finish() gives the effects. The variables are
/// those of header.read_variables with levels in header.levels; the metrics
/// are `metrics` (each must be in header.read_metrics), or all read_metrics
/// when empty.
class GridEffectsAccumulator {
 public:
  GridEffectsAccumulator(const StudyHeader& header, const std::vector<std::string>& metrics = {});
  void Add(const StoredCase& c);
  GridEffects Finish() const;
  /// False when the header has fewer than one grid variable or a metric is not read.
  bool valid() const { return valid_; }

 private:
  struct Sum {
    std::int64_t count = 0, failed = 0, pending = 0;
    double sum = 0.0, min = 0.0, max = 0.0;
    void Add(double value);
  };
  bool valid_ = true;
  std::string study_;
  std::vector<std::string> variables_, metrics_;
  std::vector<size_t> variable_columns_, metric_columns_;  ///< into the case's value vectors
  std::vector<std::vector<double>> levels_;                ///< per grid variable
  std::vector<size_t> pair_offsets_;  ///< first cell of pair (i, j) in cells_, per metric
  std::vector<Sum> level_sums_;       ///< [variable][level][metric]
  std::vector<Sum> cell_sums_;        ///< [pair][a][b][metric]
  std::vector<size_t> level_offsets_;
  std::int64_t cases_ = 0, converged_ = 0, failed_ = 0, pending_ = 0, off_level_ = 0;
  std::vector<int> index_scratch_;
};

/// Reads every remaining case of `reader` through an accumulator. nullopt
/// with *error set when the study has no grid variable or a metric is not read.
std::optional<GridEffects> ComputeGridEffects(StudyReader& reader,
                                              const std::vector<std::string>& metrics,
                                              std::string* error);

/// The interaction share of a table of cell means ([a][b], nullopt for an
/// empty cell), as GridEffects computes it (exposed for its tests).
std::optional<double> InteractionShare(
    const std::vector<std::vector<std::optional<double>>>& means);

}  // namespace sssp::sweep
