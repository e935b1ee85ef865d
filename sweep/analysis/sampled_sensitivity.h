// Global sensitivity of sampled designs (docs/sensitivity.md, "Sampled
// designs"): for a Latin hypercube or Sobol-sequence study, the correlation
// and regression measures of every metric against every variable; for a
// saltelli study also the Sobol first-order and total indices with bootstrap
// confidence intervals.
//
//   Pearson r        r = cov(x, y) / (sd(x) sd(y))
//   Spearman rho     Pearson r of the ranks (ties: mean rank)
//   SRC, R^2         least squares of standardized y on standardized x
//                    (Helton & Davis 2003); R^2 = 1 - SS_res / SS_tot
//   PRCC             Pearson r of the residuals of rank x_i and rank y, each
//                    regressed on the ranks of the other variables (Marino et
//                    al. 2008)
//   S_i              (1/N) sum_j f(B)_j (f(A_B^i)_j - f(A)_j) / V
//                    (Saltelli et al. 2010, Table 2 (b))
//   ST_i             (1/2N) sum_j (f(A)_j - f(A_B^i)_j)^2 / V
//                    (Jansen 1999; Saltelli et al. 2010, Table 2 (f))
//   V                the variance of the 2N values f(A), f(B)
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "sweep/analysis/results_reader.h"

namespace sssp::sweep {

/// The correlation measures of one output against the columns of a sample.
struct CorrelationMeasures {
  std::vector<double> pearson, spearman;  ///< one per column
  std::vector<double> src;                ///< standardized regression coefficients
  std::vector<double> prcc;               ///< partial rank correlation coefficients
  double r2 = 0.0;                        ///< of the linear regression behind SRC
};

/// x: one row per sample, one column per variable; y: the output. Needs more
/// rows than columns + 1; a constant column or output gives NaN for the
/// measures that divide by its spread.
CorrelationMeasures ComputeCorrelations(const Eigen::MatrixXd& x, const Eigen::VectorXd& y);

struct SobolOptions {
  int bootstrap = 1000;          ///< resamples of the N rows, with replacement
  double confidence = 0.95;      ///< percentile interval of the bootstrap
  std::uint64_t seed = 1;        ///< SplitMix64 stream of the resampling
  bool IsValid(std::string* error) const;
};

/// A value with its bootstrap percentile interval.
struct Estimate {
  double value = 0.0, low = 0.0, high = 0.0;
};

struct SobolIndices {
  std::vector<Estimate> first_order, total;  ///< one per variable
  double variance = 0.0;                     ///< V
};

/// f_a, f_b: N values of f on A and B; f_ab: N rows, column i f on A_B^i.
SobolIndices ComputeSobolIndices(const Eigen::VectorXd& f_a, const Eigen::VectorXd& f_b,
                                 const Eigen::MatrixXd& f_ab, const SobolOptions& options);

/// One metric against one variable.
struct SampledSensitivity {
  std::string metric, variable;
  std::optional<double> pearson, spearman, src, prcc, r2;  ///< nullopt: not finite
  std::optional<Estimate> first_order, total;              ///< saltelli only
};

struct SampledSensitivityTable {
  std::string study, design;
  std::int64_t study_id = 0;
  std::vector<std::string> variables, metrics;
  /// Per metric: the converged samples behind the correlations, and (saltelli)
  /// the complete A/B/A_B^i groups behind the indices.
  std::vector<int> samples, groups;
  SobolOptions sobol;
  std::vector<SampledSensitivity> rows;  ///< metric-major, variables in study order
  const SampledSensitivity* Find(const std::string& metric, const std::string& variable) const;
};

/// True for the designs this table is for: latin_hypercube, sobol, saltelli.
bool IsSampledDesign(const std::string& design_type);

/// Computes the table of a sampled study. Only converged cases with finite
/// values count; a metric with too few of them is left out of the measures
/// (their fields nullopt). nullopt with *error set when the design is not a
/// sampled one or a saltelli study lacks its A/B/A_B^i structure.
std::optional<SampledSensitivityTable> ComputeSampledSensitivities(const StoredStudy& study,
                                                                   const SobolOptions& options,
                                                                   std::string* error);

/// Creates the tables sample_sensitivities and sobol_indices when missing and
/// replaces the study's rows in one transaction (docs/sensitivity.md).
/// Throws StoreError.
void StoreSampledSensitivities(ResultsStore& store, const SampledSensitivityTable& table);

/// `metrics` empty: all.
std::string FormatSampledTable(const SampledSensitivityTable& table,
                               const std::vector<std::string>& metrics);
std::string FormatSampledCsv(const SampledSensitivityTable& table,
                             const std::vector<std::string>& metrics);
std::string FormatSampledJson(const SampledSensitivityTable& table,
                              const std::vector<std::string>& metrics);

}  // namespace sssp::sweep
