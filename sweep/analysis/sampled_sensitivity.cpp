#include "sweep/analysis/sampled_sensitivity.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "sweep/analysis/printed_table.h"
#include "sweep/analysis/sensitivity.h"
#include "sweep/store/sqlite.h"
#include "sweep/study/sampling.h"

namespace sssp::sweep {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Pearson(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  const Eigen::VectorXd da = (a.array() - a.mean()).matrix();
  const Eigen::VectorXd db = (b.array() - b.mean()).matrix();
  const double denominator = std::sqrt(da.squaredNorm() * db.squaredNorm());
  return denominator > 0.0 ? da.dot(db) / denominator : kNaN;
}

// Ranks 1..n, ties given their mean rank.
Eigen::VectorXd Ranks(const Eigen::VectorXd& v) {
  const Eigen::Index n = v.size();
  std::vector<Eigen::Index> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](Eigen::Index a, Eigen::Index b) { return v[a] < v[b]; });
  Eigen::VectorXd rank(n);
  for (Eigen::Index i = 0; i < n;) {
    Eigen::Index j = i;
    while (j + 1 < n && v[order[j + 1]] == v[order[i]]) ++j;
    const double mean_rank = 0.5 * static_cast<double>(i + j) + 1.0;
    for (Eigen::Index k = i; k <= j; ++k) rank[order[k]] = mean_rank;
    i = j + 1;
  }
  return rank;
}

// The residual of y after least squares on [1, x].
Eigen::VectorXd Residual(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  Eigen::MatrixXd design(x.rows(), x.cols() + 1);
  design.col(0).setOnes();
  design.rightCols(x.cols()) = x;
  const Eigen::VectorXd beta = design.colPivHouseholderQr().solve(y);
  return y - design * beta;
}

Eigen::MatrixXd WithoutColumn(const Eigen::MatrixXd& x, Eigen::Index column) {
  Eigen::MatrixXd out(x.rows(), x.cols() - 1);
  for (Eigen::Index c = 0, k = 0; c < x.cols(); ++c) {
    if (c != column) out.col(k++) = x.col(c);
  }
  return out;
}

// The q-quantile of sorted values, linear between order statistics.
double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return kNaN;
  const double position = q * static_cast<double>(sorted.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, sorted.size() - 1);
  const double t = position - static_cast<double>(below);
  return sorted[below] + t * (sorted[above] - sorted[below]);
}

struct Moments {
  // Sums over a set of rows of: f(A) and f(B) (for V), f(B)(f(A_B^i) - f(A)),
  // (f(A) - f(A_B^i))^2.
  double sum = 0.0, sum_squares = 0.0;
  std::vector<double> first, total;
};

SobolIndices IndicesFrom(const Moments& m, Eigen::Index rows) {
  const double n = static_cast<double>(rows);
  const double mean = m.sum / (2.0 * n);
  const double variance = m.sum_squares / (2.0 * n) - mean * mean;
  SobolIndices out;
  out.variance = variance;
  for (size_t i = 0; i < m.first.size(); ++i) {
    out.first_order.push_back({m.first[i] / n / variance, 0.0, 0.0});
    out.total.push_back({m.total[i] / (2.0 * n) / variance, 0.0, 0.0});
  }
  return out;
}

std::optional<double> Value(const StoredCase& c, const std::string& metric) {
  if (!c.converged()) return std::nullopt;
  auto it = c.metrics.find(metric);
  if (it == c.metrics.end() || !it->second || !std::isfinite(*it->second)) return std::nullopt;
  return it->second;
}

// A complete row j of a saltelli study: A_j, B_j, A_B^1_j .. A_B^d_j.
struct SaltelliGroup {
  const StoredCase* a = nullptr;
  const StoredCase* b = nullptr;
  std::vector<const StoredCase*> ab;
};

std::optional<std::vector<SaltelliGroup>> Groups(const StoredStudy& study, std::string* error) {
  std::vector<SaltelliGroup> groups;
  const size_t d = study.variables.size();
  const std::vector<StoredCase>& cases = study.cases;
  auto fail = [&](size_t at, const std::string& why) {
    *error = "study '" + study.name + "': case " + std::to_string(cases[at].case_index) +
             " breaks the saltelli A, B, A_B^1..A_B^d order (" + why + ")";
    return std::nullopt;
  };
  for (size_t k = 0; k < cases.size();) {
    if (k + d + 2 > cases.size()) return fail(k, "an incomplete group at the end");
    SaltelliGroup g;
    if (cases[k].role != CaseRole::kSampleA)
      return fail(k, "expected sample_a, found '" + std::string(RoleText(cases[k].role)) + "'");
    if (cases[k + 1].role != CaseRole::kSampleB)
      return fail(k + 1,
                  "expected sample_b, found '" + std::string(RoleText(cases[k + 1].role)) + "'");
    g.a = &cases[k];
    g.b = &cases[k + 1];
    for (size_t i = 0; i < d; ++i) {
      const StoredCase& c = cases[k + 2 + i];
      if (c.role != CaseRole::kSampleAB || c.role_variable != study.variables[i])
        return fail(k + 2 + i, "expected sample_ab of " + study.variables[i]);
      g.ab.push_back(&c);
    }
    groups.push_back(std::move(g));
    k += d + 2;
  }
  return groups;
}

}  // namespace

CorrelationMeasures ComputeCorrelations(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  const Eigen::Index d = x.cols();
  CorrelationMeasures out;
  out.pearson.assign(d, kNaN);
  out.spearman.assign(d, kNaN);
  out.src.assign(d, kNaN);
  out.prcc.assign(d, kNaN);
  out.r2 = kNaN;
  if (x.rows() < d + 2) return out;

  Eigen::MatrixXd rank_x(x.rows(), d);
  for (Eigen::Index i = 0; i < d; ++i) rank_x.col(i) = Ranks(x.col(i));
  const Eigen::VectorXd rank_y = Ranks(y);
  for (Eigen::Index i = 0; i < d; ++i) {
    out.pearson[i] = Pearson(x.col(i), y);
    out.spearman[i] = Pearson(rank_x.col(i), rank_y);
  }

  // Standardized regression: z-scores of x and y, no intercept needed.
  const double n1 = static_cast<double>(x.rows() - 1);
  const Eigen::RowVectorXd mean_x = x.colwise().mean();
  const Eigen::MatrixXd centred_x = x.rowwise() - mean_x;
  const Eigen::RowVectorXd sd_x = (centred_x.colwise().squaredNorm() / n1).array().sqrt();
  const Eigen::VectorXd centred_y = (y.array() - y.mean()).matrix();
  const double sd_y = std::sqrt(centred_y.squaredNorm() / n1);
  if (sd_y > 0.0 && (sd_x.array() > 0.0).all()) {
    const Eigen::MatrixXd zx = (centred_x.array().rowwise() / sd_x.array()).matrix();
    const Eigen::VectorXd zy = centred_y / sd_y;
    const Eigen::VectorXd beta = zx.colPivHouseholderQr().solve(zy);
    for (Eigen::Index i = 0; i < d; ++i) out.src[i] = beta[i];
    out.r2 = 1.0 - (zy - zx * beta).squaredNorm() / zy.squaredNorm();
  }

  for (Eigen::Index i = 0; i < d; ++i) {
    const Eigen::MatrixXd others = WithoutColumn(rank_x, i);
    out.prcc[i] = Pearson(Residual(others, rank_x.col(i)), Residual(others, rank_y));
  }
  return out;
}

bool SobolOptions::IsValid(std::string* error) const {
  if (bootstrap < 0) {
    *error = "the bootstrap resamples must be >= 0";
    return false;
  }
  if (!(confidence > 0.0 && confidence < 1.0)) {
    *error = "the confidence level must lie strictly between 0 and 1";
    return false;
  }
  return true;
}

SobolIndices ComputeSobolIndices(const Eigen::VectorXd& f_a, const Eigen::VectorXd& f_b,
                                 const Eigen::MatrixXd& f_ab, const SobolOptions& options) {
  const Eigen::Index n = f_a.size();
  const Eigen::Index d = f_ab.cols();
  // Row j's contributions, so that a resample sums rows.
  Eigen::MatrixXd first(n, d), total(n, d);
  for (Eigen::Index i = 0; i < d; ++i) {
    first.col(i) = (f_b.array() * (f_ab.col(i) - f_a).array()).matrix();
    total.col(i) = (f_a - f_ab.col(i)).array().square().matrix();
  }
  const Eigen::VectorXd sum = f_a + f_b;
  const Eigen::VectorXd sum_squares = (f_a.array().square() + f_b.array().square()).matrix();
  auto moments = [&](const std::vector<Eigen::Index>* rows) {
    Moments m;
    m.first.assign(d, 0.0);
    m.total.assign(d, 0.0);
    const Eigen::Index count = rows ? static_cast<Eigen::Index>(rows->size()) : n;
    for (Eigen::Index k = 0; k < count; ++k) {
      const Eigen::Index j = rows ? (*rows)[k] : k;
      m.sum += sum[j];
      m.sum_squares += sum_squares[j];
      for (Eigen::Index i = 0; i < d; ++i) {
        m.first[i] += first(j, i);
        m.total[i] += total(j, i);
      }
    }
    return m;
  };
  SobolIndices out = IndicesFrom(moments(nullptr), n);
  if (options.bootstrap == 0 || n == 0) {
    for (Estimate& e : out.first_order) e.low = e.high = e.value;
    for (Estimate& e : out.total) e.low = e.high = e.value;
    return out;
  }
  SplitMix64 rng(options.seed);
  std::vector<std::vector<double>> s1(d), st(d);
  std::vector<Eigen::Index> rows(n);
  for (int b = 0; b < options.bootstrap; ++b) {
    for (Eigen::Index& j : rows)
      j = static_cast<Eigen::Index>(rng.NextBelow(static_cast<std::uint64_t>(n)));
    const SobolIndices resample = IndicesFrom(moments(&rows), n);
    for (Eigen::Index i = 0; i < d; ++i) {
      s1[i].push_back(resample.first_order[i].value);
      st[i].push_back(resample.total[i].value);
    }
  }
  const double tail = 0.5 * (1.0 - options.confidence);
  for (Eigen::Index i = 0; i < d; ++i) {
    for (auto* samples : {&s1[i], &st[i]}) std::sort(samples->begin(), samples->end());
    out.first_order[i].low = Quantile(s1[i], tail);
    out.first_order[i].high = Quantile(s1[i], 1.0 - tail);
    out.total[i].low = Quantile(st[i], tail);
    out.total[i].high = Quantile(st[i], 1.0 - tail);
  }
  return out;
}

const SampledSensitivity* SampledSensitivityTable::Find(const std::string& metric,
                                                        const std::string& variable) const {
  for (const SampledSensitivity& s : rows) {
    if (s.metric == metric && s.variable == variable) return &s;
  }
  return nullptr;
}

bool IsSampledDesign(const std::string& design_type) {
  return design_type == "latin_hypercube" || design_type == "sobol" || design_type == "saltelli";
}

namespace {

// The correlations of `metric` over the samples of the design: every case of
// an LHS or Sobol-sequence study, the A and B rows of a saltelli one; and how
// many samples had the metric.
CorrelationMeasures CorrelateSamples(const StoredStudy& study, bool saltelli,
                                     const std::string& metric, int* samples) {
  const Eigen::Index d = static_cast<Eigen::Index>(study.variables.size());
  std::vector<const StoredCase*> used;
  for (const StoredCase& c : study.cases) {
    const bool sample = !saltelli || c.role == CaseRole::kSampleA || c.role == CaseRole::kSampleB;
    if (sample && Value(c, metric)) used.push_back(&c);
  }
  Eigen::MatrixXd x(static_cast<Eigen::Index>(used.size()), d);
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index r = 0; r < x.rows(); ++r) {
    for (Eigen::Index i = 0; i < d; ++i) {
      auto it = used[r]->variables.find(study.variables[i]);
      x(r, i) = it == used[r]->variables.end() ? kNaN : it->second;
    }
    y[r] = *Value(*used[r], metric);
  }
  *samples = static_cast<int>(used.size());
  return ComputeCorrelations(x, y);
}

// The Sobol indices of `metric` from the saltelli groups whose every case has
// it (their count in `complete`); none from fewer than two groups or a metric
// of no variance.
std::optional<SobolIndices> SaltelliIndices(const std::vector<SaltelliGroup>& groups,
                                            const std::string& metric, Eigen::Index d,
                                            const SobolOptions& options, int* complete) {
  std::vector<const SaltelliGroup*> whole;
  for (const SaltelliGroup& g : groups) {
    bool ok = Value(*g.a, metric) && Value(*g.b, metric);
    for (const StoredCase* ab : g.ab) ok = ok && Value(*ab, metric);
    if (ok) whole.push_back(&g);
  }
  *complete = static_cast<int>(whole.size());
  if (*complete < 2) return std::nullopt;
  const Eigen::Index n = *complete;
  Eigen::VectorXd f_a(n), f_b(n);
  Eigen::MatrixXd f_ab(n, d);
  for (Eigen::Index j = 0; j < n; ++j) {
    f_a[j] = *Value(*whole[j]->a, metric);
    f_b[j] = *Value(*whole[j]->b, metric);
    for (Eigen::Index i = 0; i < d; ++i) f_ab(j, i) = *Value(*whole[j]->ab[i], metric);
  }
  std::optional<SobolIndices> indices = ComputeSobolIndices(f_a, f_b, f_ab, options);
  if (!(indices->variance > 0.0)) indices.reset();
  return indices;
}

}  // namespace

std::optional<SampledSensitivityTable> ComputeSampledSensitivities(const StoredStudy& study,
                                                                   const SobolOptions& options,
                                                                   std::string* error) {
  if (!options.IsValid(error)) return std::nullopt;
  if (!IsSampledDesign(study.design_type)) {
    *error = "study '" + study.name + "' is a " +
             (study.design_type.empty() ? std::string("?") : study.design_type) +
             " design: sampled sensitivities need latin_hypercube, sobol or saltelli";
    return std::nullopt;
  }
  const bool saltelli = study.design_type == "saltelli";
  std::vector<SaltelliGroup> groups;
  if (saltelli) {
    auto found = Groups(study, error);
    if (!found) return std::nullopt;
    groups = std::move(*found);
  }
  SampledSensitivityTable table;
  table.study = study.name;
  table.design = study.design_type;
  table.study_id = study.study_id;
  table.variables = study.variables;
  table.metrics = study.metrics;
  table.sobol = options;
  const Eigen::Index d = static_cast<Eigen::Index>(study.variables.size());
  for (const std::string& metric : study.metrics) {
    int samples = 0;
    const CorrelationMeasures c = CorrelateSamples(study, saltelli, metric, &samples);
    table.samples.push_back(samples);
    int complete = 0;
    const std::optional<SobolIndices> indices =
        saltelli ? SaltelliIndices(groups, metric, d, options, &complete) : std::nullopt;
    table.groups.push_back(complete);
    for (Eigen::Index i = 0; i < d; ++i) {
      SampledSensitivity s;
      s.metric = metric;
      s.variable = study.variables[i];
      s.pearson = FiniteMeasure(c.pearson[i]);
      s.spearman = FiniteMeasure(c.spearman[i]);
      s.src = FiniteMeasure(c.src[i]);
      s.prcc = FiniteMeasure(c.prcc[i]);
      s.r2 = FiniteMeasure(c.r2);
      if (indices) {
        s.first_order = indices->first_order[i];
        s.total = indices->total[i];
      }
      table.rows.push_back(std::move(s));
    }
  }
  return table;
}

void StoreSampledSensitivities(ResultsStore& store, const SampledSensitivityTable& table) {
  // The tables are schemas/results.sql's (schema 3), made when the store opened.
  Connection& db = store.connection();
  Transaction transaction(db);
  {
    Statement clear_c(db, "DELETE FROM sample_sensitivities WHERE study_id = ?1");
    clear_c.Bind(1, table.study_id).Run();
    Statement clear_s(db, "DELETE FROM sobol_indices WHERE study_id = ?1");
    clear_s.Bind(1, table.study_id).Run();
    Statement insert_c(db,
                       "INSERT INTO sample_sensitivities (study_id, study, design, metric,"
                       " variable, samples, pearson, spearman, src, prcc, r2) VALUES"
                       " (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)");
    Statement insert_s(db,
                       "INSERT INTO sobol_indices (study_id, study, metric, variable, groups,"
                       " first_order, first_order_low, first_order_high, total, total_low,"
                       " total_high, confidence, bootstrap, bootstrap_seed) VALUES"
                       " (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14)");
    const size_t d = table.variables.size();
    for (size_t k = 0; k < table.rows.size(); ++k) {
      const SampledSensitivity& s = table.rows[k];
      const size_t m = d == 0 ? 0 : k / d;
      insert_c.Bind(1, table.study_id)
          .Bind(2, table.study)
          .Bind(3, table.design)
          .Bind(4, s.metric)
          .Bind(5, s.variable)
          .Bind(6, static_cast<std::int64_t>(table.samples[m]))
          .Bind(7, s.pearson)
          .Bind(8, s.spearman)
          .Bind(9, s.src)
          .Bind(10, s.prcc)
          .Bind(11, s.r2)
          .Run();
      if (table.design != "saltelli") continue;
      auto part = [](const std::optional<Estimate>& e, double Estimate::*field) {
        return e ? std::optional<double>(*e.*field) : std::nullopt;
      };
      insert_s.Bind(1, table.study_id)
          .Bind(2, table.study)
          .Bind(3, s.metric)
          .Bind(4, s.variable)
          .Bind(5, static_cast<std::int64_t>(table.groups[m]))
          .Bind(6, part(s.first_order, &Estimate::value))
          .Bind(7, part(s.first_order, &Estimate::low))
          .Bind(8, part(s.first_order, &Estimate::high))
          .Bind(9, part(s.total, &Estimate::value))
          .Bind(10, part(s.total, &Estimate::low))
          .Bind(11, part(s.total, &Estimate::high))
          .Bind(12, table.sobol.confidence)
          .Bind(13, static_cast<std::int64_t>(table.sobol.bootstrap))
          .Bind(14, static_cast<std::int64_t>(table.sobol.seed))
          .Run();
    }
  }
  transaction.Commit();
}

std::string FormatSampledTable(const SampledSensitivityTable& table,
                               const std::vector<std::string>& metrics) {
  std::ostringstream out;
  const bool saltelli = table.design == "saltelli";
  out << "study " << table.study << " (" << table.design << "): correlations over the converged "
      << (saltelli ? "A and B rows" : "cases");
  if (saltelli) {
    out << "; Sobol indices over the complete A/B/A_B^i groups, "
        << FormatValue(100.0 * table.sobol.confidence) << "% bootstrap intervals ("
        << table.sobol.bootstrap << " resamples, seed " << table.sobol.seed << ")";
  }
  out << "\n\n";
  std::vector<std::string> header = {"metric",   "variable", "n",    "pearson",
                                     "spearman", "src",      "prcc", "r2"};
  if (saltelli) {
    for (const char* h : {"groups", "S1", "S1 low", "S1 high", "ST", "ST low", "ST high"})
      header.push_back(h);
  }
  PrintedTable text(header);
  const size_t d = table.variables.size();
  for (size_t k = 0; k < table.rows.size(); ++k) {
    const SampledSensitivity& s = table.rows[k];
    if (!Shown(metrics, s.metric)) continue;
    const size_t m = k / d;
    std::vector<std::string> row = {s.metric,
                                    s.variable,
                                    std::to_string(table.samples[m]),
                                    FormatValue(s.pearson),
                                    FormatValue(s.spearman),
                                    FormatValue(s.src),
                                    FormatValue(s.prcc),
                                    FormatValue(s.r2)};
    if (saltelli) {
      row.push_back(std::to_string(table.groups[m]));
      for (const auto* e : {&s.first_order, &s.total}) {
        row.push_back(FormatValue(*e ? std::optional<double>((*e)->value) : std::nullopt));
        row.push_back(FormatValue(*e ? std::optional<double>((*e)->low) : std::nullopt));
        row.push_back(FormatValue(*e ? std::optional<double>((*e)->high) : std::nullopt));
      }
    }
    text.Add(std::move(row));
  }
  out << text.Format();
  return out.str();
}

std::string FormatSampledCsv(const SampledSensitivityTable& table,
                             const std::vector<std::string>& metrics) {
  std::ostringstream out;
  out << "study,design,metric,variable,samples,pearson,spearman,src,prcc,r2,groups,first_order,"
         "first_order_low,first_order_high,total,total_low,total_high\n";
  const size_t d = table.variables.size();
  for (size_t k = 0; k < table.rows.size(); ++k) {
    const SampledSensitivity& s = table.rows[k];
    if (!Shown(metrics, s.metric)) continue;
    const size_t m = k / d;
    out << table.study << ',' << table.design << ',' << s.metric << ',' << s.variable << ','
        << table.samples[m] << ',' << FormatValue(s.pearson) << ',' << FormatValue(s.spearman)
        << ',' << FormatValue(s.src) << ',' << FormatValue(s.prcc) << ',' << FormatValue(s.r2)
        << ',' << (table.design == "saltelli" ? std::to_string(table.groups[m]) : "");
    for (const auto* e : {&s.first_order, &s.total}) {
      for (double Estimate::*f : {&Estimate::value, &Estimate::low, &Estimate::high})
        out << ',' << FormatValue(*e ? std::optional<double>(**e.*f) : std::nullopt);
    }
    out << '\n';
  }
  return out.str();
}

std::string FormatSampledJson(const SampledSensitivityTable& table,
                              const std::vector<std::string>& metrics) {
  using json = nlohmann::ordered_json;
  json doc = {{"study", table.study},
              {"design", table.design},
              {"variables", table.variables},
              {"measures", json::array()}};
  if (table.design == "saltelli") {
    doc["bootstrap"] = {{"resamples", table.sobol.bootstrap},
                        {"confidence", table.sobol.confidence},
                        {"seed", table.sobol.seed}};
  }
  const size_t d = table.variables.size();
  auto estimate = [](const std::optional<Estimate>& e) {
    return e ? json{{"value", e->value}, {"low", e->low}, {"high", e->high}} : json(nullptr);
  };
  for (size_t k = 0; k < table.rows.size(); ++k) {
    const SampledSensitivity& s = table.rows[k];
    if (!Shown(metrics, s.metric)) continue;
    const size_t m = k / d;
    json row = {{"metric", s.metric},
                {"variable", s.variable},
                {"samples", table.samples[m]},
                {"pearson", JsonMeasure(s.pearson)},
                {"spearman", JsonMeasure(s.spearman)},
                {"src", JsonMeasure(s.src)},
                {"prcc", JsonMeasure(s.prcc)},
                {"r2", JsonMeasure(s.r2)}};
    if (table.design == "saltelli") {
      row["groups"] = table.groups[m];
      row["first_order"] = estimate(s.first_order);
      row["total"] = estimate(s.total);
    }
    doc["measures"].push_back(std::move(row));
  }
  return doc.dump(2) + "\n";
}

}  // namespace sssp::sweep
