#include "sweep/analysis/grid_effects.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace sssp::sweep {
namespace {

// The index of `value` among the ascending `levels`, compared exactly: the
// levels are the values the grid stored, so a case at a level holds it bit
// for bit. -1 for a value that is no level.
int LevelIndex(const std::vector<double>& levels, double value) {
  const auto at = std::lower_bound(levels.begin(), levels.end(), value);
  if (at == levels.end() || *at != value) return -1;
  return static_cast<int>(at - levels.begin());
}

}  // namespace

void GridEffectsAccumulator::Sum::Add(double value) {
  if (count == 0) {
    min = max = value;
  } else {
    min = std::min(min, value);
    max = std::max(max, value);
  }
  ++count;
  sum += value;
}

const MainEffect* GridEffects::FindMain(const std::string& variable,
                                        const std::string& metric) const {
  for (const MainEffect& e : main_effects) {
    if (e.variable == variable && e.metric == metric) return &e;
  }
  return nullptr;
}

const Interaction* GridEffects::FindInteraction(const std::string& first, const std::string& second,
                                                const std::string& metric) const {
  for (const Interaction& i : interactions) {
    if (i.metric == metric &&
        ((i.first == first && i.second == second) || (i.first == second && i.second == first)))
      return &i;
  }
  return nullptr;
}

GridEffectsAccumulator::GridEffectsAccumulator(const StudyHeader& header,
                                               const std::vector<std::string>& metrics)
    : study_(header.name) {
  for (size_t k = 0; k < header.read_variables.size(); ++k) {
    const auto levels = header.levels.find(header.read_variables[k]);
    if (levels == header.levels.end() || levels->second.empty()) continue;
    variables_.push_back(header.read_variables[k]);
    variable_columns_.push_back(k);
    levels_.push_back(levels->second);
  }
  const std::vector<std::string>& wanted = metrics.empty() ? header.read_metrics : metrics;
  for (const std::string& m : wanted) {
    const auto at = std::find(header.read_metrics.begin(), header.read_metrics.end(), m);
    if (at == header.read_metrics.end()) {
      valid_ = false;
      continue;
    }
    metrics_.push_back(m);
    metric_columns_.push_back(static_cast<size_t>(at - header.read_metrics.begin()));
  }
  if (variables_.empty()) valid_ = false;
  const size_t nm = metrics_.size();
  size_t size = 0;
  for (const std::vector<double>& levels : levels_) {
    level_offsets_.push_back(size);
    size += levels.size() * nm;
  }
  level_sums_.resize(size);
  size = 0;
  for (size_t i = 0; i < levels_.size(); ++i) {
    for (size_t j = i + 1; j < levels_.size(); ++j) {
      pair_offsets_.push_back(size);
      size += levels_[i].size() * levels_[j].size() * nm;
    }
  }
  cell_sums_.resize(size);
  index_scratch_.resize(levels_.size());
}

void GridEffectsAccumulator::Add(const StoredCase& c) {
  ++cases_;
  converged_ += c.converged() ? 1 : 0;
  failed_ += c.failed() ? 1 : 0;
  pending_ += c.status == CaseStatus::kPending ? 1 : 0;
  for (size_t k = 0; k < variables_.size(); ++k) {
    const size_t column = variable_columns_[k];
    const std::optional<double> value =
        column < c.variable_values.size() ? c.variable_values[column] : std::nullopt;
    index_scratch_[k] = value ? LevelIndex(levels_[k], *value) : -1;
    if (index_scratch_[k] < 0) {
      ++off_level_;
      return;
    }
  }
  const size_t nm = metrics_.size();
  auto add = [&](Sum& sum, size_t m) {
    if (c.failed()) {
      ++sum.failed;
    } else if (!c.converged()) {
      ++sum.pending;
    } else {
      const size_t column = metric_columns_[m];
      const std::optional<double> value =
          column < c.metric_values.size() ? c.metric_values[column] : std::nullopt;
      if (value && std::isfinite(*value)) sum.Add(*value);
    }
  };
  for (size_t k = 0; k < variables_.size(); ++k) {
    Sum* sums = &level_sums_[level_offsets_[k] + static_cast<size_t>(index_scratch_[k]) * nm];
    for (size_t m = 0; m < nm; ++m) add(sums[m], m);
  }
  size_t pair = 0;
  for (size_t i = 0; i < variables_.size(); ++i) {
    for (size_t j = i + 1; j < variables_.size(); ++j, ++pair) {
      const size_t cell = static_cast<size_t>(index_scratch_[i]) * levels_[j].size() +
                          static_cast<size_t>(index_scratch_[j]);
      Sum* sums = &cell_sums_[pair_offsets_[pair] + cell * nm];
      for (size_t m = 0; m < nm; ++m) add(sums[m], m);
    }
  }
}

GridEffects GridEffectsAccumulator::Finish() const {
  GridEffects effects;
  effects.study = study_;
  effects.variables = variables_;
  effects.metrics = metrics_;
  effects.cases = cases_;
  effects.converged = converged_;
  effects.failed = failed_;
  effects.pending = pending_;
  effects.off_level = off_level_;
  const size_t nm = metrics_.size();
  for (size_t k = 0; k < variables_.size(); ++k) {
    for (size_t m = 0; m < nm; ++m) {
      MainEffect e;
      e.variable = variables_[k];
      e.metric = metrics_[m];
      for (size_t a = 0; a < levels_[k].size(); ++a) {
        const Sum& s = level_sums_[level_offsets_[k] + a * nm + m];
        LevelEffect level;
        level.level = levels_[k][a];
        level.converged = s.count;
        level.failed = s.failed;
        level.pending = s.pending;
        if (s.count > 0) {
          level.mean = s.sum / static_cast<double>(s.count);
          level.min = s.min;
          level.max = s.max;
        }
        e.levels.push_back(level);
      }
      effects.main_effects.push_back(std::move(e));
    }
  }
  size_t pair = 0;
  for (size_t i = 0; i < variables_.size(); ++i) {
    for (size_t j = i + 1; j < variables_.size(); ++j, ++pair) {
      for (size_t m = 0; m < nm; ++m) {
        Interaction in;
        in.first = variables_[i];
        in.second = variables_[j];
        in.metric = metrics_[m];
        in.first_levels = levels_[i];
        in.second_levels = levels_[j];
        std::vector<std::vector<std::optional<double>>> means(levels_[i].size());
        in.cells.resize(levels_[i].size());
        for (size_t a = 0; a < levels_[i].size(); ++a) {
          for (size_t b = 0; b < levels_[j].size(); ++b) {
            const Sum& s = cell_sums_[pair_offsets_[pair] + (a * levels_[j].size() + b) * nm + m];
            InteractionCell cell;
            cell.converged = s.count;
            cell.failed = s.failed;
            if (s.count > 0) cell.mean = s.sum / static_cast<double>(s.count);
            means[a].push_back(cell.mean);
            in.cells[a].push_back(cell);
          }
        }
        in.share = InteractionShare(means);
        effects.interactions.push_back(std::move(in));
      }
    }
  }
  return effects;
}

std::optional<double> InteractionShare(
    const std::vector<std::vector<std::optional<double>>>& means) {
  const size_t na = means.size();
  const size_t nb = na == 0 ? 0 : means.front().size();
  std::vector<std::pair<size_t, size_t>> present;
  double total = 0.0;
  for (size_t a = 0; a < na; ++a) {
    for (size_t b = 0; b < nb && b < means[a].size(); ++b) {
      if (means[a][b] && std::isfinite(*means[a][b])) {
        present.emplace_back(a, b);
        total += *means[a][b];
      }
    }
  }
  if (na < 2 || nb < 2) return std::nullopt;
  // Reference coding: the intercept, then a - 1 row and b - 1 column effects.
  const Eigen::Index terms = static_cast<Eigen::Index>(1 + (na - 1) + (nb - 1));
  const Eigen::Index n = static_cast<Eigen::Index>(present.size());
  if (n <= terms) return std::nullopt;
  const double grand = total / static_cast<double>(n);
  Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, terms);
  Eigen::VectorXd y(n);
  double ss_total = 0.0;
  for (Eigen::Index r = 0; r < n; ++r) {
    const auto [a, b] = present[static_cast<size_t>(r)];
    x(r, 0) = 1.0;
    if (a > 0) x(r, static_cast<Eigen::Index>(a)) = 1.0;
    if (b > 0) x(r, static_cast<Eigen::Index>(na - 1 + b)) = 1.0;
    y(r) = *means[a][b];
    ss_total += (y(r) - grand) * (y(r) - grand);
  }
  if (!(ss_total > 0.0)) return std::nullopt;
  // Column-pivoting QR: a level whose every cell is empty leaves a zero column.
  const Eigen::VectorXd fit = x * x.colPivHouseholderQr().solve(y);
  const double ss_residual = (y - fit).squaredNorm();
  return std::clamp(ss_residual / ss_total, 0.0, 1.0);
}

std::optional<GridEffects> ComputeGridEffects(StudyReader& reader,
                                              const std::vector<std::string>& metrics,
                                              std::string* error) {
  GridEffectsAccumulator accumulator(reader.header(), metrics);
  if (!accumulator.valid()) {
    *error = "study '" + reader.header().name +
             "': main effects need a grid variable with levels and metrics the reader reads";
    return std::nullopt;
  }
  StoredCase c;
  while (reader.Next(c)) accumulator.Add(c);
  return accumulator.Finish();
}

}  // namespace sssp::sweep
