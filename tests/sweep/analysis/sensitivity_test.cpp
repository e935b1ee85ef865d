// Sensitivities recovered from a synthetic results database whose metrics
// have a known dependence on the variables: linear (central, forward and
// backward differences exact), quadratic (central exact, one-sided ones off
// by the step: flagged nonlinear), and a failed neighbour (one-sided, flagged).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sweep/analysis/results_reader.h"
#include "tests/support/synthetic_study.h"
#include "sweep/analysis/sensitivity.h"
#include "sweep/store/results_store.h"
#include "tests/support/expect_close.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

// Rounding of a difference quotient of O(100) values over a step of 0.5..1.
constexpr double kFiniteDifferenceTol = 1e-12;

struct SyntheticCase {
  const char* identity;
  const char* role;
  const char* role_variable;  // "" for the base
  double v, w;
  bool failed;
};

double Linear(double v, double w) { return 3.0 * v - 2.0 * w + 2.0; }
double Quadratic(double v, double w) { return v * v + w; }

// A one-at-a-time study in v (base 10, step 1) and w (base 4, step 0.5) whose
// w+ case failed; the failed case keeps nonsense partial metrics.
std::filesystem::path SyntheticDatabase() {
  const auto path = testing::ScratchDir() / "synthetic.sqlite";
  const SyntheticCase cases[] = {{"b", "base", "", 10, 4, false},
                                 {"v-", "minus", "v", 9, 4, false},
                                 {"v+", "plus", "v", 11, 4, false},
                                 {"w-", "minus", "w", 10, 3.5, false},
                                 {"w+", "plus", "w", 10, 4.5, true}};
  std::vector<SyntheticRow> rows;
  for (const SyntheticCase& c : cases) {
    const double lin = c.failed ? 1e9 : Linear(c.v, c.w);
    const double quad = c.failed ? -1e9 : Quadratic(c.v, c.w);
    rows.push_back({c.identity, c.role, c.role_variable, {c.v, c.w},
                    c.failed ? "ascent_failed" : "",
                    {{"lin_lb", lin}, {"quad_lb", quad}, {"flat_lb", 7}}});
  }
  WriteSyntheticStudy(path, "synthetic", "one_at_a_time", {"v", "w"}, rows);
  return path;
}

SensitivityTable Compute(const std::filesystem::path& path) {
  const auto db = ResultsStore::OpenReadOnly(path);
  std::string error;
  const auto study = LoadStudy(*db, "synthetic", &error);
  EXPECT_TRUE(study) << error;
  const auto table = ComputeSensitivities(*study, SensitivityOptions{}, &error);
  EXPECT_TRUE(table) << error;
  return *table;
}

TEST(AnalysisSensitivity, LinearMetricIsRecoveredWithoutFlag) {
  const SensitivityTable table = Compute(SyntheticDatabase());
  const Sensitivity* s = table.Find("lin_lb", "v");
  ASSERT_NE(s, nullptr);
  SSSP_EXPECT_CLOSE(*s->derivative, 3.0, kFiniteDifferenceTol, 0.0);
  SSSP_EXPECT_CLOSE(*s->forward, 3.0, kFiniteDifferenceTol, 0.0);
  SSSP_EXPECT_CLOSE(*s->backward, 3.0, kFiniteDifferenceTol, 0.0);
  SSSP_EXPECT_CLOSE(*s->second_derivative, 0.0, kFiniteDifferenceTol, 0.0);
  // e = 3 * 10 / (30 - 8 + 2)
  SSSP_EXPECT_CLOSE(*s->elasticity, 1.25, kFiniteDifferenceTol, 0.0);
  EXPECT_DOUBLE_EQ(s->step, 1.0);
  EXPECT_DOUBLE_EQ(s->base_value, 10.0);
  EXPECT_EQ(s->flag, DifferenceFlag::kNone);
  const Sensitivity* flat = table.Find("flat_lb", "v");
  ASSERT_NE(flat, nullptr);
  EXPECT_EQ(*flat->derivative, 0.0);
  EXPECT_EQ(flat->flag, DifferenceFlag::kNone);
}

TEST(AnalysisSensitivity, QuadraticMetricIsFlaggedNonlinear) {
  const SensitivityTable table = Compute(SyntheticDatabase());
  const Sensitivity* s = table.Find("quad_lb", "v");
  ASSERT_NE(s, nullptr);
  // m = v^2 at v0 = 10, h = 1: central 2*v0 exactly, F = 21, B = 19, m'' = 2;
  // |F - B| / max = 2/21 > 0.05.
  SSSP_EXPECT_CLOSE(*s->derivative, 20.0, kFiniteDifferenceTol, 0.0);
  SSSP_EXPECT_CLOSE(*s->forward, 21.0, kFiniteDifferenceTol, 0.0);
  SSSP_EXPECT_CLOSE(*s->backward, 19.0, kFiniteDifferenceTol, 0.0);
  SSSP_EXPECT_CLOSE(*s->second_derivative, 2.0, kFiniteDifferenceTol, 0.0);
  SSSP_EXPECT_CLOSE(*s->elasticity, 20.0 * 10.0 / 104.0, kFiniteDifferenceTol, 0.0);
  EXPECT_EQ(s->flag, DifferenceFlag::kNonlinear);
  EXPECT_FALSE(s->degraded());

  // A looser tolerance than 2/21 accepts the same differences.
  const auto db = ResultsStore::OpenReadOnly(SyntheticDatabase());
  std::string error;
  const auto study = LoadStudy(*db, "synthetic", &error);
  ASSERT_TRUE(study) << error;
  SensitivityOptions loose;
  loose.tolerance = 0.1;
  const auto table_loose = ComputeSensitivities(*study, loose, &error);
  ASSERT_TRUE(table_loose) << error;
  EXPECT_EQ(table_loose->Find("quad_lb", "v")->flag, DifferenceFlag::kNone);
}

TEST(AnalysisSensitivity, FailedNeighbourGivesTheOtherSideFlagged) {
  const SensitivityTable table = Compute(SyntheticDatabase());
  const Sensitivity* s = table.Find("lin_lb", "w");
  ASSERT_NE(s, nullptr);
  // The failed w+ case's metrics (1e9) must not be used.
  SSSP_EXPECT_CLOSE(*s->derivative, -2.0, kFiniteDifferenceTol, 0.0);
  EXPECT_FALSE(s->forward);
  EXPECT_FALSE(s->second_derivative);
  EXPECT_DOUBLE_EQ(s->step, 0.5);
  EXPECT_EQ(s->flag, DifferenceFlag::kPlusFailed);
  EXPECT_STREQ(DifferenceFlagName(s->flag), "plus_failed");
  EXPECT_TRUE(s->degraded());
  SSSP_EXPECT_CLOSE(*table.Find("quad_lb", "w")->derivative, 1.0, kFiniteDifferenceTol, 0.0);
}

TEST(AnalysisSensitivity, ExchangeRatiosCarryTheirSignAndFlags) {
  const SensitivityTable table = Compute(SyntheticDatabase());
  // At fixed lin = 3v - 2w + 2: dv/dw = -(-2)/3.
  const ExchangeRatio* r = table.FindRatio("lin_lb", "v", "w");
  ASSERT_NE(r, nullptr);
  SSSP_EXPECT_CLOSE(*r->ratio, 2.0 / 3.0, kFiniteDifferenceTol, 0.0);
  EXPECT_EQ(r->flag, "w:plus_failed");
  EXPECT_TRUE(r->degraded);
  const ExchangeRatio* inverse = table.FindRatio("lin_lb", "w", "v");
  ASSERT_NE(inverse, nullptr);
  SSSP_EXPECT_CLOSE(*inverse->ratio, 1.5, kFiniteDifferenceTol, 0.0);
  // A metric that moves with neither variable has no ratio.
  const ExchangeRatio* flat = table.FindRatio("flat_lb", "v", "w");
  ASSERT_NE(flat, nullptr);
  EXPECT_FALSE(flat->ratio);
  EXPECT_NE(flat->flag.find("zero_denominator"), std::string::npos) << flat->flag;
}

TEST(AnalysisSensitivity, TablesAreStoredForSql) {
  const auto path = SyntheticDatabase();
  const SensitivityTable table = Compute(path);
  ResultsStore store(path);
  StoreSensitivities(store, table);
  StoreSensitivities(store, table);  // replaces
  auto scalar = [&](const std::string& sql) {
    Statement select(store.connection(), sql);
    EXPECT_TRUE(select.Step()) << sql;
    return select.IsNull(0) ? std::string("NULL") : select.Text(0);
  };
  EXPECT_EQ(scalar("SELECT COUNT(*) FROM sensitivities WHERE study = 'synthetic'"), "6");
  EXPECT_EQ(scalar("SELECT flag FROM sensitivities WHERE metric = 'quad_lb' AND variable = 'v'"),
            "nonlinear");
  EXPECT_EQ(scalar("SELECT derivative FROM sensitivities WHERE metric = 'lin_lb' AND"
                   " variable = 'v'"),
            "3.0");
  EXPECT_EQ(scalar("SELECT COUNT(*) FROM exchange_ratios WHERE study_id = 1"), "6");
  EXPECT_EQ(scalar("SELECT ratio FROM exchange_ratios WHERE metric = 'lin_lb' AND"
                   " of_variable = 'w' AND per_variable = 'v'"),
            "1.5");
}

TEST(AnalysisSensitivity, GridStudyIsRefused) {
  StoredStudy study;
  study.name = "grid";
  study.design_type = "grid";
  study.variables = {"v"};
  study.cases.push_back({});
  std::string error;
  EXPECT_FALSE(ComputeSensitivities(study, SensitivityOptions{}, &error));
  EXPECT_NE(error.find("one_at_a_time"), std::string::npos) << error;
}

TEST(AnalysisSensitivity, CommandWritesJsonAndCsv) {
  const auto path = SyntheticDatabase();
  const std::string cli = testing::CliPath().string();
  const auto json_run = testing::RunCommand(cli + " sensitivity --db " + path.string() +
                                            " --format json --constrain lin_lb 2>&1");
  ASSERT_EQ(json_run.exit_code, 0) << json_run.output;
  const auto doc = nlohmann::json::parse(json_run.output);
  EXPECT_EQ(doc["study"], "synthetic");
  bool found = false;
  for (const auto& s : doc["sensitivities"]) {
    if (s["metric"] == "quad_lb" && s["variable"] == "v") {
      found = true;
      EXPECT_EQ(s["flag"], "nonlinear");
      SSSP_EXPECT_CLOSE(s["derivative"].get<double>(), 20.0, kFiniteDifferenceTol, 0.0);
    }
  }
  EXPECT_TRUE(found) << json_run.output;
  EXPECT_EQ(doc["exchange_ratios"].size(), 2u) << json_run.output;

  const auto csv = testing::RunCommand(cli + " sensitivity --db " + path.string() +
                                       " --format csv --metric lin_lb --no-store 2>&1");
  ASSERT_EQ(csv.exit_code, 0) << csv.output;
  EXPECT_NE(
      csv.output.find(
          "derivative,synthetic,lin_lb,w,,4,0.5,24,-2,-0.3333333333333333,,-2,,plus_failed"),
      std::string::npos)
      << csv.output;
  const auto missing =
      testing::RunCommand(cli + " sensitivity --db " + path.string() + " --study other 2>&1");
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_NE(missing.output.find("no study named 'other'"), std::string::npos) << missing.output;
}

}  // namespace
}  // namespace sssp::sweep
