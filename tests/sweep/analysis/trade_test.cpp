// `sssp trade`: a metric pivoted over a small two-variable grid, one of whose
// cells failed and shows its failure code.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sweep/analysis/results_reader.h"
#include "tests/support/synthetic_study.h"
#include "sweep/analysis/trade.h"
#include "sweep/store/results_store.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

// x in {1, 2, 3} (slowest in storage order: the pivot must sort), y in {20, 10};
// z = 0 throughout; m = 100 x + y; the case at x = 2, y = 20 failed.
std::filesystem::path GridDatabase() {
  const auto path = testing::ScratchDir() / "grid.sqlite";
  std::vector<SyntheticRow> rows;
  int index = 0;
  for (double x : {3.0, 1.0, 2.0}) {
    for (double y : {20.0, 10.0}) {
      const bool failed = x == 2.0 && y == 20.0;
      rows.push_back({"c" + std::to_string(index++), "", "", {x, y, 0},
                      failed ? "gis_iteration_limit" : "", {{"m_lb", 100 * x + y}}});
    }
  }
  WriteSyntheticStudy(path, "grid", "grid", {"x", "y", "z"}, rows);
  return path;
}

TEST(AnalysisTrade, PivotSortsAxesAndMarksTheFailedCell) {
  const auto db = ResultsStore::OpenReadOnly(GridDatabase());
  std::string error;
  const auto study = LoadStudy(*db, "grid", &error);
  ASSERT_TRUE(study) << error;
  const auto table = PivotTrade(*study, "x", "y", "m_lb", &error);
  ASSERT_TRUE(table) << error;
  EXPECT_EQ(table->x_values, (std::vector<double>{1, 2, 3}));
  EXPECT_EQ(table->y_values, (std::vector<double>{10, 20}));
  EXPECT_EQ(table->failed, 1);
  EXPECT_EQ(table->cells[0][0].state, TradeCell::State::kValue);
  EXPECT_DOUBLE_EQ(table->cells[0][0].value, 110.0);
  EXPECT_DOUBLE_EQ(table->cells[1][2].value, 320.0);
  EXPECT_EQ(table->cells[1][1].state, TradeCell::State::kFailed);
  EXPECT_EQ(table->cells[1][1].Text(), "gis_iteration_limit");
}

TEST(AnalysisTrade, CommandPrintsCsvTableAndJson) {
  const auto path = GridDatabase();
  const std::string cli = testing::CliPath().string() + " trade --db " + path.string();
  const auto csv = testing::RunCommand(cli + " --x x --y y --metric m_lb --format csv 2>&1");
  ASSERT_EQ(csv.exit_code, 0) << csv.output;
  // Tidy: a record per case; the failed case's metric empty, its code beside it.
  EXPECT_EQ(csv.output,
            "y,x,m_lb,status,failure_code\n"
            "10,1,110,converged,\n10,2,210,converged,\n10,3,310,converged,\n"
            "20,1,120,converged,\n20,2,,failed,gis_iteration_limit\n20,3,320,converged,\n");

  const auto text = testing::RunCommand(cli + " --x x --y y --metric m_lb 2>&1");
  ASSERT_EQ(text.exit_code, 0) << text.output;
  EXPECT_NE(text.output.find("20     120  gis_iteration_limit  320"), std::string::npos)
      << text.output;

  const auto json = testing::RunCommand(cli + " --x y --y x --metric m_lb --format json 2>&1");
  ASSERT_EQ(json.exit_code, 0) << json.output;
  const auto doc = nlohmann::json::parse(json.output);
  EXPECT_EQ(doc["x"]["variable"], "y");
  EXPECT_EQ(doc["cells"][1][1]["failure_code"], "gis_iteration_limit") << json.output;
  EXPECT_EQ(doc["cells"][2][0], 310.0) << json.output;
}

TEST(AnalysisTrade, BadNamesAndNonGridsAreBadInput) {
  const std::string cli = testing::CliPath().string() + " trade --db ";
  const auto grid = GridDatabase();
  const auto unknown = testing::RunCommand(cli + grid.string() + " --x q --y y --metric m_lb 2>&1");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.output;
  EXPECT_NE(unknown.output.find("no variable 'q'"), std::string::npos) << unknown.output;
  const auto metric = testing::RunCommand(cli + grid.string() + " --x x --y y --metric n 2>&1");
  EXPECT_EQ(metric.exit_code, 2) << metric.output;

  const auto db = ResultsStore::OpenReadOnly(GridDatabase());
  std::string error;
  const auto study = LoadStudy(*db, "grid", &error);
  ASSERT_TRUE(study) << error;
  // Over (x, z) the two y values of each x land in one cell.
  EXPECT_FALSE(PivotTrade(*study, "x", "z", "m_lb", &error));
  EXPECT_NE(error.find("two-variable grid"), std::string::npos) << error;
}

}  // namespace
}  // namespace sssp::sweep
