// Sensitivities of sampled designs through the path a study takes: the study
// is read and expanded (sweep/study), every case's "metric" is a known
// function of its variable values, the outcomes go through the results store
// (sweep/store) and are read back and analysed (sweep/analysis). Only the
// engine is replaced by the function.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "sweep/analysis/results_reader.h"
#include "sweep/analysis/sampled_sensitivity.h"
#include "sweep/store/results_store.h"
#include "sweep/store/sqlite.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"
#include "tests/support/expect_close.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

using Function = std::function<double(const std::vector<double>&)>;

// The study's variables are three manual parameters (never evaluated here).
Study ReadSampled(const std::string& design, double from, double to) {
  const std::string text = R"j({"name": "sampled",
    "base": {"synthesis": {"IDVEL": 30500}, "orbiter": {"C(103)": 25000}},
    "variables": [
      {"name": "x1", "parameter": "orbiter.C(1)", "range": {"from": )j" +
                           std::to_string(from) + R"j(, "to": )j" + std::to_string(to) +
                           R"j(, "count": 2}},
      {"name": "x2", "parameter": "orbiter.C(2)", "range": {"from": )j" +
                           std::to_string(from) + R"j(, "to": )j" + std::to_string(to) +
                           R"j(, "count": 2}},
      {"name": "x3", "parameter": "orbiter.C(3)", "range": {"from": )j" +
                           std::to_string(from) + R"j(, "to": )j" + std::to_string(to) +
                           R"j(, "count": 2}}],
    "design": )j" + design + "}";
  return ReadStudy(text, "sampled.json");
}

// Runs the study with `f` in place of the engine; cases for which `fails`
// holds are stored as failed (with a value that must never be used).
SampledSensitivityTable RunAndAnalyse(const Study& study, const Function& f,
                                      const SobolOptions& options,
                                      const std::function<bool(int)>& fails = {},
                                      std::filesystem::path* database = nullptr) {
  const auto path = testing::ScratchDir() / "sampled.sqlite";
  if (database) *database = path;
  const Expansion expansion(study);
  {
    ResultsStore store(path);
    const RegisterResult registered = store.RegisterStudy(study, expansion, RegisterOptions{});
    CaseWriter writer(store.connection(), registered.study_id);
    for (std::int64_t i = 0; i < expansion.size(); ++i) {
      const StudyCase c = expansion.At(i);
      CaseOutcome outcome;
      outcome.case_index = c.index;
      outcome.identity = c.identity;
      const bool failed = fails && fails(static_cast<int>(c.index));
      if (failed) outcome.result.failure_code = "synthesis_iterations_exhausted";
      outcome.result.metrics.push_back({"y", failed ? 1e30 : f(c.values)});
      writer.Write(outcome);
    }
    writer.Commit();
  }
  ResultsStore store(path);
  std::string error;
  const auto stored = LoadStudy(store, "sampled", &error);
  EXPECT_TRUE(stored) << error;
  auto table = ComputeSampledSensitivities(*stored, options, &error);
  EXPECT_TRUE(table) << error;
  StoreSampledSensitivities(store, *table);
  return *table;
}

// Ishigami & Homma (1990), x_i uniform on [-pi, pi]:
//   f = sin x1 + a sin^2 x2 + b x3^4 sin x1.
constexpr double kA = 7.0, kB = 0.1;
double Ishigami(const std::vector<double>& x) {
  return std::sin(x[0]) + kA * std::pow(std::sin(x[1]), 2) +
         kB * std::pow(x[2], 4) * std::sin(x[0]);
}

// N = 4096 rows of A (N (d + 2) = 20480 function values). With plain Monte
// Carlo rows the Saltelli 2010 and Jansen estimators have a standard error
// sigma/sqrt(N), sigma the standard deviation of a row's summand over V: at
// most 2 on the Ishigami function (the widest, ST of x1, measures 1.6 by its
// bootstrap), so at most 2/sqrt(N) = 0.031. Rows from a Sobol sequence
// converge faster than that (measured errors: 0.002). The tolerance 3/sqrt(N)
// = 0.047 is 1.5 of those plain Monte Carlo standard errors; a real error in
// an estimator (a wrong sign, a missing 1/2, A and B swapped) moves an index
// by more than 0.1. The bootstrap interval measures the plain Monte Carlo
// error: it is narrower than 2 x 1.96 x 2/sqrt(N).
constexpr int kIshigamiRows = 4096;
const double kIshigamiTol = 3.0 / std::sqrt(static_cast<double>(kIshigamiRows));
const double kIntervalWidth = 2 * 1.96 * 2.0 / std::sqrt(static_cast<double>(kIshigamiRows));

TEST(SampledSensitivity, SobolIndicesOfTheIshigamiFunction) {
  const double pi = std::numbers::pi;
  const Study study = ReadSampled(
      R"j({"type": "saltelli", "samples": )j" + std::to_string(kIshigamiRows) + R"j(, "seed": 5})j",
      -pi, pi);
  ASSERT_EQ(ExpandStudy(study).size(), static_cast<size_t>(kIshigamiRows) * 5);
  SobolOptions options;
  options.bootstrap = 200;
  const SampledSensitivityTable table = RunAndAnalyse(study, Ishigami, options);
  // Analytic values (Sobol' & Levitan 1999; Saltelli et al. 2010 section 5).
  const double s1[] = {0.3139, 0.4424, 0.0};
  const double st[] = {0.5576, 0.4424, 0.2437};
  const char* names[] = {"x1", "x2", "x3"};
  for (int i = 0; i < 3; ++i) {
    const SampledSensitivity* s = table.Find("y", names[i]);
    ASSERT_NE(s, nullptr);
    ASSERT_TRUE(s->first_order && s->total);
    SCOPED_TRACE(names[i]);
    std::printf("%s: S1 %.4f [%.4f, %.4f] (exact %.4f), ST %.4f [%.4f, %.4f] (exact %.4f)\n",
                names[i], s->first_order->value, s->first_order->low, s->first_order->high, s1[i],
                s->total->value, s->total->low, s->total->high, st[i]);
    SSSP_EXPECT_CLOSE(s->first_order->value, s1[i], kIshigamiTol, 0.0);
    SSSP_EXPECT_CLOSE(s->total->value, st[i], kIshigamiTol, 0.0);
    // The bootstrap interval holds its estimate and has the plain Monte Carlo width.
    EXPECT_LE(s->first_order->low, s->first_order->value);
    EXPECT_GE(s->first_order->high, s->first_order->value);
    EXPECT_LE(s->total->low, s->total->value);
    EXPECT_GE(s->total->high, s->total->value);
    EXPECT_LT(s->total->high - s->total->low, kIntervalWidth);
    EXPECT_LT(s->first_order->high - s->first_order->low, kIntervalWidth);
    EXPECT_GT(s->total->high - s->total->low, 0.0);
  }
  EXPECT_EQ(table.groups[0], kIshigamiRows);
  EXPECT_EQ(table.samples[0], 2 * kIshigamiRows);
}

TEST(SampledSensitivity, BootstrapIsSeededAndFailedGroupsAreDropped) {
  const Study study = ReadSampled(R"j({"type": "saltelli", "samples": 64, "seed": 1})j", -1, 1);
  SobolOptions options;
  options.bootstrap = 50;
  auto linear = [](const std::vector<double>& x) { return 2 * x[0] + x[1]; };
  // Case 7 is A_B^1 of row 1 (rows of five): group 1 is dropped.
  const auto fails = [](int index) { return index == 7; };
  const SampledSensitivityTable a = RunAndAnalyse(study, linear, options, fails);
  const SampledSensitivityTable b = RunAndAnalyse(study, linear, options, fails);
  EXPECT_EQ(a.groups[0], 63);
  EXPECT_EQ(a.samples[0], 128);
  EXPECT_EQ(a.Find("y", "x1")->total->low, b.Find("y", "x1")->total->low);
  options.seed = 2;
  const SampledSensitivityTable c = RunAndAnalyse(study, linear, options, fails);
  EXPECT_NE(a.Find("y", "x1")->total->low, c.Find("y", "x1")->total->low);
  EXPECT_EQ(a.Find("y", "x1")->total->value, c.Find("y", "x1")->total->value);
  // x3 does not act: both its indices are zero (S1 to the estimator's noise).
  EXPECT_EQ(a.Find("y", "x3")->total->value, 0.0);
  SSSP_EXPECT_CLOSE(a.Find("y", "x3")->first_order->value, 0.0, 1e-12, 0.0);
}

TEST(SampledSensitivity, RegressionOfALinearMetricOnALatinHypercube) {
  const Study study =
      ReadSampled(R"j({"type": "latin_hypercube", "samples": 50, "seed": 3})j", 0, 1);
  auto linear = [](const std::vector<double>& x) { return 3 * x[0] - 2 * x[1] + 5; };
  const auto fails = [](int index) { return index == 4; };
  const SampledSensitivityTable table = RunAndAnalyse(study, linear, {}, fails);
  EXPECT_EQ(table.samples[0], 49);
  // An exact linear model: R^2 = 1, SRC_i = b_i sd(x_i) / sd(y), which for
  // near-uncorrelated LHS columns of equal spread gives SRC1/SRC2 = -3/2.
  const SampledSensitivity* x1 = table.Find("y", "x1");
  const SampledSensitivity* x2 = table.Find("y", "x2");
  const SampledSensitivity* x3 = table.Find("y", "x3");
  SSSP_EXPECT_CLOSE(*x1->r2, 1.0, 1e-12, 0.0);
  SSSP_EXPECT_CLOSE(*x3->src, 0.0, 1e-12, 0.0);
  EXPECT_GT(*x1->src, 0.0);
  EXPECT_LT(*x2->src, 0.0);
  SSSP_EXPECT_CLOSE(*x1->src / *x2->src, -1.5, 0.0, 0.05);
  // Exact linear dependence on x1 and x2: the partial rank correlations of
  // the two are large, of x3 small.
  EXPECT_GT(*x1->prcc, 0.9);
  EXPECT_LT(*x2->prcc, -0.9);
  EXPECT_LT(std::abs(*x3->prcc), 0.5);
  EXPECT_FALSE(x1->first_order);  // not a saltelli study
}

TEST(SampledSensitivity, RankMeasuresOfAMonotoneMetric) {
  const Study study =
      ReadSampled(R"j({"type": "latin_hypercube", "samples": 40, "seed": 9})j", 0, 4);
  const SampledSensitivityTable table = RunAndAnalyse(
      study, [](const std::vector<double>& x) { return std::exp(3 * x[0]); }, {});
  const SampledSensitivity* x1 = table.Find("y", "x1");
  // A monotone function of x1 alone: its ranks are x1's.
  SSSP_EXPECT_CLOSE(*x1->spearman, 1.0, 1e-12, 0.0);
  SSSP_EXPECT_CLOSE(*x1->prcc, 1.0, 1e-12, 0.0);
  EXPECT_LT(*x1->pearson, 0.9);  // the linear correlation of an exponential is weaker
}

TEST(SampledSensitivity, StoredTablesHoldEveryRow) {
  const Study study = ReadSampled(R"j({"type": "saltelli", "samples": 16})j", 0, 1);
  SobolOptions options;
  options.bootstrap = 10;
  std::filesystem::path path;
  const SampledSensitivityTable table = RunAndAnalyse(
      study, [](const std::vector<double>& x) { return x[0] + x[1] * x[2]; }, options, {}, &path);
  ResultsStore store(path);
  StoreSampledSensitivities(store, table);  // replaces, not adds
  for (const char* sql :
       {"SELECT COUNT(*) FROM sample_sensitivities WHERE study = 'sampled' AND samples = 32",
        "SELECT COUNT(*) FROM sobol_indices WHERE study = 'sampled' AND groups = 16"
        " AND total_low <= total AND total <= total_high AND bootstrap = 10"}) {
    Statement count(store.connection(), sql);
    ASSERT_TRUE(count.Step()) << sql;
    EXPECT_EQ(count.Int(0), 3) << sql;
  }
}

TEST(SampledSensitivity, OtherDesignsAreRefused) {
  StoredStudy study;
  study.name = "oat";
  study.design_type = "one_at_a_time";
  std::string error;
  EXPECT_FALSE(ComputeSampledSensitivities(study, {}, &error));
  EXPECT_NE(error.find("latin_hypercube, sobol or saltelli"), std::string::npos) << error;
  study.design_type = "saltelli";
  study.variables = {"x"};
  study.cases.resize(3);
  study.cases[0].role = CaseRole::kSampleA;
  study.cases[1].role = CaseRole::kSampleAB;
  study.cases[1].role_variable = "x";
  study.cases[2].role = CaseRole::kSampleB;
  EXPECT_FALSE(ComputeSampledSensitivities(study, {}, &error));
  EXPECT_NE(error.find("expected sample_b"), std::string::npos) << error;
}

TEST(SampledSensitivity, SaltelliRefusesExplicitValuesAndTooManyVariables) {
  auto error_of = [](const std::string& text) {
    try {
      ReadStudy(text, "s.json");
    } catch (const input::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string base = R"j({"name": "s", "base": {"orbiter": {"C(103)": 25000}},)j";
  EXPECT_NE(error_of(base + R"j("variables": [{"parameter": "orbiter.C(1)", "values": [1, 2]}],
      "design": {"type": "saltelli", "samples": 4}})j")
                .find("continuous"),
            std::string::npos);
  std::string many = base + R"j("variables": [)j";
  for (int i = 1; i <= 9; ++i) {
    many += std::string(i > 1 ? "," : "") + R"j({"parameter": "orbiter.C()j" + std::to_string(i) +
            R"j()", "range": {"from": 0, "to": 1, "count": 2}})j";
  }
  many += R"j(], "design": {"type": "saltelli", "samples": 4}})j";
  EXPECT_NE(error_of(many).find("at most 8"), std::string::npos) << error_of(many);
}

}  // namespace
}  // namespace sssp::sweep
