// The report's figures of issue 28: histogram bars on zero with integer
// bins, and on a real three-variable grid the whole-grid figures, the
// constraint count and the Pareto front against SQL over the stored rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>

#include "sweep/report/charts.h"
#include "sweep/store/sqlite.h"
#include "tests/support/test_paths.h"

namespace sssp {
namespace {

using testing::CommandResult;
using testing::ScratchDir;
using testing::SourceDir;
using testing::Sssp;

// Integer counts (RHS evaluations over a range wider than the bin count)
// were cut into fractional bins: a bin of 2,600.3 to 2,733.6 evaluations.
TEST(ReportHistogram, IntegerQuantitiesGetBinsOfWholeIntegers) {
  std::vector<double> values;
  for (int k = 0; k < 100; ++k) values.push_back(2000 + 47 * k);  // 2000 .. 6653
  const std::vector<sweep::Bin> bins = sweep::MakeBins(values, 30);
  ASSERT_FALSE(bins.empty());
  long long total = 0;
  for (const sweep::Bin& b : bins) {
    const double width = b.high - b.low;
    EXPECT_EQ(width, std::round(width)) << b.low << " .. " << b.high;
    EXPECT_EQ(b.low + 0.5, std::round(b.low + 0.5)) << "bin edges sit on half integers";
    total += b.count;
  }
  EXPECT_EQ(total, 100);
  EXPECT_LE(bins.size(), 30u);
}

TEST(ReportHistogram, OneValueIsOneBarOnItsInteger) {
  const std::vector<sweep::Bin> bins = sweep::MakeBins({3, 3, 3, 3, 3, 3, 3}, 30);
  ASSERT_EQ(bins.size(), 1u);
  EXPECT_EQ(bins[0].low, 2.5);
  EXPECT_EQ(bins[0].high, 3.5);
  EXPECT_EQ(bins[0].count, 7);
}

// The bars rendered as floating dashes: with x and x2 given and no y2,
// Vega-Lite draws a ranged bar along x at the height of the count.
TEST(ReportHistogram, BarsStandOnZero) {
  const sweep::Json spec = sweep::HistogramSpec("t", "x (-)", sweep::MakeBins({1, 2, 2, 3}, 30));
  ASSERT_TRUE(spec["encoding"].contains("y2"));
  EXPECT_EQ(spec["encoding"]["y2"]["datum"], 0);
  EXPECT_EQ(spec["encoding"]["y"]["scale"]["zero"], true);
}

// The legend of a Pareto plot listed "converged" and "failed" beside
// "feasible" and "infeasible" although no such point was drawn.
TEST(ReportPareto, TheLegendListsOnlyTheGroupsDrawn) {
  auto legend = [](const std::vector<std::string>& groups) {
    std::vector<sweep::ParetoPoint> points;
    for (size_t k = 0; k < groups.size(); ++k)
      points.push_back({1.0 + k, 2.0 - k, static_cast<std::int64_t>(k), groups[k]});
    const sweep::Json spec = sweep::ParetoSpec("t", "x (lb)", "y (lb)", points, {points[0]});
    const sweep::Json& scale = spec["layer"][0]["encoding"]["color"]["scale"];
    EXPECT_EQ(scale["domain"].size(), scale["range"].size());
    return scale;
  };
  const sweep::Json shaded = legend({"infeasible", "feasible", "infeasible"});
  EXPECT_EQ(shaded["domain"], sweep::Json::array({"feasible", "infeasible"}));
  EXPECT_EQ(shaded["range"], sweep::Json::array({"#2ca02c", "#9fb3c8"}));
  const sweep::Json plain = legend({"converged", "converged"});
  EXPECT_EQ(plain["domain"], sweep::Json::array({"converged"}));
  EXPECT_EQ(plain["range"], sweep::Json::array({"#1f4e9c"}));
}

struct GridRow {
  std::int64_t case_index;
  bool converged;
  double glow, landing, max_q;
};

class ReportGrid : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::filesystem::path(ScratchDir());
    const auto study = *dir_ / "grid3.json";
    std::ofstream(study) << R"json({
  "name": "grid3",
  "base": ")json" << (SourceDir() / "studies" / "decks" / "convair-1970-40klb.deck").string()
                         << R"json(",
  "mode": "synthesis",
  "variables": [
    {"name": "payload_lb", "parameter": "orbiter.C(103)", "range": {"from": 20000, "to": 60000, "count": 3}},
    {"name": "liftoff_tw", "parameter": "booster.CTHRST", "range": {"from": 1.2, "to": 1.5, "count": 2}},
    {"alias": "orbiter_isp_vac_s", "values": [440, 470]}
  ],
  "design": {"type": "grid"}
})json";
    const CommandResult r =
        Sssp("study run " + study.string() + " --db " + Db().string() + " --threads 2");
    ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 3) << r.output;
  }
  static std::filesystem::path Db() { return *dir_ / "grid3.sqlite"; }
  static std::vector<GridRow> Rows() {
    sweep::Connection c(Db(), sweep::OpenMode::kReadOnly);
    sweep::Statement select(c,
                            "SELECT case_index, status = 'converged', COALESCE(glow_lb, 0),"
                            " COALESCE(orbiter_landing_lb, 0), COALESCE(max_q_psf, 0)"
                            " FROM study_grid3 ORDER BY case_index");
    std::vector<GridRow> rows;
    while (select.Step()) {
      rows.push_back({select.Int(0), select.Int(1) != 0, select.Double(2), select.Double(3),
                      select.Double(4)});
    }
    return rows;
  }
  static std::filesystem::path* dir_;
};
std::filesystem::path* ReportGrid::dir_ = nullptr;

TEST_F(ReportGrid, AGridOfThreeVariablesHasTheWholeGridFigures) {
  const auto page = *dir_ / "r.html";
  const CommandResult r = Sssp("report --db " + Db().string() + " -o " + page.string());
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string html = testing::FileText(page);
  for (const std::string id :
       {"grid3-main-effects-glow-lb", "grid3-interactions-glow-lb",
        "grid3-carpet-payload-lb-liftoff-tw-glow-lb", "grid3-family-payload-lb-liftoff-tw",
        "grid3-family-liftoff-tw-orbiter-isp-vac-s", "grid3-failure-map-payload-lb-liftoff-tw",
        "grid3-parallel", "grid3-hist-passes"}) {
    EXPECT_NE(html.find("id=\"" + id + "\""), std::string::npos) << id;
  }
  // The zig-zag against the first variable is gone for grids of three or more.
  EXPECT_EQ(html.find("the others vary along the curve"), std::string::npos);
}

TEST_F(ReportGrid, TheFeasibleCountAndTheParetoFrontEqualSqlOverTheStoredRows) {
  const std::vector<GridRow> rows = Rows();
  ASSERT_EQ(rows.size(), 12u);
  // A limit in the middle of the stored max q, so that some designs meet it.
  std::vector<double> q;
  for (const GridRow& row : rows) {
    if (row.converged) q.push_back(row.max_q);
  }
  ASSERT_GE(q.size(), 4u);
  std::sort(q.begin(), q.end());
  const double limit = q[q.size() / 2];
  char constraint[64];
  std::snprintf(constraint, sizeof constraint, "max_q_psf<=%.17g", limit);
  const auto page = *dir_ / "c.html";
  const CommandResult r =
      Sssp("report --db " + Db().string() + " -o " + page.string() + " --constraint '" +
           constraint + "' --pareto glow_lb,orbiter_landing_lb:max");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string html = testing::FileText(page);

  long long feasible = 0;
  std::vector<const GridRow*> candidates;
  for (const GridRow& row : rows) {
    if (row.converged && row.max_q <= limit) {
      ++feasible;
      candidates.push_back(&row);
    }
  }
  std::smatch m;
  ASSERT_TRUE(
      std::regex_search(html, m, std::regex("<span class=\"feasible-count\">(\\d+)</span>")));
  EXPECT_EQ(std::stoll(m[1]), feasible);

  // Brute force: not dominated by any feasible design (GLOW min, landing max).
  std::set<std::int64_t> expected;
  for (const GridRow* a : candidates) {
    bool dominated = false;
    for (const GridRow* b : candidates) {
      if (b->glow <= a->glow && b->landing >= a->landing &&
          (b->glow < a->glow || b->landing > a->landing))
        dominated = true;
    }
    if (!dominated) expected.insert(a->case_index);
  }
  const size_t table = html.find("id=\"grid3-pareto-table\"");
  ASSERT_NE(table, std::string::npos);
  const std::string listed = html.substr(table, html.find("</table>", table) - table);
  std::set<std::int64_t> front;
  const std::regex row("<tr><td>(\\d+)</td>");
  for (auto it = std::sregex_iterator(listed.begin(), listed.end(), row);
       it != std::sregex_iterator(); ++it)
    front.insert(std::stoll((*it)[1]));
  EXPECT_EQ(front, expected);
  EXPECT_FALSE(front.empty());
}

TEST_F(ReportGrid, BadCarpetConstraintAndParetoOptionsAreRefusedWithExit2) {
  const std::string base = "report --db " + Db().string() + " -o " + (*dir_ / "x.html").string();
  CommandResult r = Sssp(base + " --carpet payload_lb,no_such_variable");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("its variables: payload_lb, liftoff_tw, orbiter_isp_vac_s"),
            std::string::npos)
      << r.output;
  r = Sssp(base + " --carpet payload_lb");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = Sssp(base + " --constraint 'max_q_psf<'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = Sssp(base + " --constraint 'no_such_metric<=1'");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("no_such_metric"), std::string::npos) << r.output;
  r = Sssp(base + " --pareto glow_lb");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  r = Sssp(base + " --pareto glow_lb:up,payload_lb");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(std::filesystem::exists(*dir_ / "x.html"));
}

}  // namespace
}  // namespace sssp
