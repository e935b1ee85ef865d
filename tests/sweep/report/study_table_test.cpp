// How the report reads a study's table: the columns the optimizer adds
// (optimizer_start, optimizer_iteration) are as fixed as case_index, so a
// variable may not take their names and a metric named like one gets a
// column of its own; and a large sampled study's report holds the plotted
// values of its cases, not every case.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "sweep/optimize/optimizer_store.h"
#include "sweep/report/study_table.h"
#include "sweep/store/schema_migration.h"
#include "sweep/store/study_registry.h"
#include "tests/support/child_process.h"
#include "tests/support/test_paths.h"
#include "tests/support/synthetic_study.h"

namespace sssp::sweep {
namespace {

using testing::ScratchDir;

SyntheticRow RowWithMetric(const std::string& identity, double x, const std::string& metric,
                           double value) {
  SyntheticRow row;
  row.identity = identity;
  row.values = {x};
  row.metrics = {{metric, value}, {"glow_lb", 1000.0 * x}};
  return row;
}

std::string ColumnOf(const StudyInfo& info, const std::string& metric) {
  for (const auto& [name, column] : info.metric_columns) {
    if (name == metric) return column;
  }
  return "";
}

TEST(StudyTableColumns, OptimizerColumnsAreFixed) {
  std::string why;
  for (const char* name : {"optimizer_start", "optimizer_iteration", "Optimizer_Start"}) {
    EXPECT_FALSE(IsValidVariableName(name, &why)) << name;
    EXPECT_NE(why.find("fixed columns"), std::string::npos) << why;
  }
}

// A metric named optimizer_start took the column optimizer_start; the
// optimizer then found "its" column present and would have written its start
// index over the metric.
TEST(StudyTableColumns, AMetricNamedLikeAnOptimizerColumnGetsItsOwnColumn) {
  const auto db = ScratchDir() / "metric-first.sqlite";
  WriteSyntheticStudy(db, "named", "optimize", {"x"},
                      {RowWithMetric("a", 1.0, "optimizer_start", 7.0),
                       RowWithMetric("b", 2.0, "optimizer_iteration", 9.0)});
  ResultsStore store(db);
  const std::optional<StudyInfo> info = store.Info("named");
  ASSERT_TRUE(info);
  EXPECT_EQ(ColumnOf(*info, "optimizer_start"), "metric_optimizer_start");
  EXPECT_EQ(ColumnOf(*info, "optimizer_iteration"), "metric_optimizer_iteration");
  EnsureOptimizerColumns(store.connection(), info->table);
  Statement set(store.connection(),
                "UPDATE " + QuotedIdentifier(info->table) + " SET optimizer_start = 3");
  set.Run();
  // The report reads the metrics' own values, not the optimizer's.
  std::string error;
  const std::optional<StudyTable> table =
      ReadStudyTable(store, "named", {"optimizer_start", "optimizer_iteration"}, &error);
  ASSERT_TRUE(table) << error;
  ASSERT_EQ(table->size(), 2u);
  EXPECT_EQ(table->Column(0, table->ColumnOf("optimizer_start")), 7.0);
  EXPECT_TRUE(std::isnan(table->Column(1, table->ColumnOf("optimizer_start"))));
  EXPECT_EQ(table->Column(1, table->ColumnOf("optimizer_iteration")), 9.0);
}

// The optimizer's columns added first: the metric's column was refused by
// SQLite ("duplicate column name") and the case could not be stored.
TEST(StudyTableColumns, AMetricAfterTheOptimizerColumnsIsStored) {
  const auto db = ScratchDir() / "optimizer-first.sqlite";
  WriteSyntheticStudy(db, "later", "optimize", {"x"}, {});
  ResultsStore store(db);
  const std::optional<StudyInfo> info = store.Info("later");
  ASSERT_TRUE(info);
  EnsureOptimizerColumns(store.connection(), info->table);
  Statement insert(store.connection(), "INSERT INTO " + QuotedIdentifier(info->table) +
                                           " (case_index, identity, x) VALUES (0, 'a', 1.5)");
  insert.Run();
  CaseWriter writer(store.connection(), info->study_id);
  writer.Begin();
  CaseOutcome outcome;
  outcome.case_index = 0;
  outcome.identity = "a";
  outcome.result.metrics = {{"optimizer_start", 4.0}};
  ASSERT_NO_THROW(writer.Write(outcome));
  writer.Commit();
  const std::optional<StudyInfo> after = store.Info("later");
  ASSERT_TRUE(after);
  EXPECT_EQ(ColumnOf(*after, "optimizer_start"), "metric_optimizer_start");
  std::string error;
  const std::optional<StudyTable> table =
      ReadStudyTable(store, "later", {"optimizer_start"}, &error);
  ASSERT_TRUE(table) << error;
  ASSERT_EQ(table->size(), 1u);
  EXPECT_EQ(table->Column(0, 0), 4.0);
}

// The shipped Latin hypercube (40 cases) copied to `copies` times its size
// in SQL, each copy's variables and plotted metrics scaled by its own factor
// within 1 % so that no two samples coincide.
void ReplicateStudy(const std::filesystem::path& db, const std::string& table, int copies) {
  ResultsStore store(db);
  Connection& c = store.connection();
  const std::set<std::string> scaled = {"payload_lb",
                                        "liftoff_tw",
                                        "orbiter_isp_vac_s",
                                        "staging_q_psf",
                                        "glow_lb",
                                        "booster_gross_lb",
                                        "orbiter_gross_lb",
                                        "staging_velocity_fps",
                                        "staging_altitude_ft"};
  std::string names, values;
  Statement columns(c, "SELECT name FROM pragma_table_info(?1)");
  columns.Bind(1, table);
  while (columns.Step()) {
    const std::string name = columns.Text(0);
    const std::string column = "t." + QuotedIdentifier(name);
    names += (names.empty() ? "" : ", ") + QuotedIdentifier(name);
    values += values.empty() ? "" : ", ";
    if (name == "case_index")
      values += "t.case_index + 40 * k.k";
    else if (name == "identity")
      values += "t.identity || '-' || k.k";
    else if (scaled.count(name))
      values += column + " * (1 + ((k.k * 7919 + t.case_index * 104729) % 1000) / 1e5)";
    else
      values += column;
  }
  c.Exec("WITH RECURSIVE k(k) AS (SELECT 1 UNION ALL SELECT k + 1 FROM k WHERE k < " +
         std::to_string(copies - 1) + ") INSERT INTO " + QuotedIdentifier(table) + " (" + names +
         ") SELECT " + values + " FROM " + QuotedIdentifier(table) + " t, k");
}

// The sensitivity tables of a sampled study loaded every case again (each
// with its maps of variables and metrics) beside the report's table: about
// 215 MB of peak RSS at 100,000 cases, and "out of memory" (exit 6) under a
// 150 MiB address-space cap. They are computed from the table now.
TEST(StudyTableMemory, A100000CaseLatinHypercubeReportsWithin150MiB) {
  const auto dir = ScratchDir();
  const auto db = dir / "lhs.sqlite";
  const testing::CommandResult study =
      testing::Sssp("study run " + (testing::SourceDir() / "studies/baseline-lhs.json").string() +
                    " --db " + db.string() + " --threads 2 2>&1");
  ASSERT_TRUE(study.exit_code == 0 || study.exit_code == 3) << study.output;
  ReplicateStudy(db, "study_baseline_lhs", 2500);
  const std::string converged =
      testing::QueryValue(db, "SELECT COUNT(*) FROM study_baseline_lhs WHERE status = 'converged'");
  ASSERT_EQ(testing::QueryValue(db, "SELECT COUNT(*) FROM study_baseline_lhs"), "100000");
  const testing::CommandResult run = testing::RunCommand(
      testing::AddressSpaceLimit(150) + testing::CliPath().string() + " report --db " +
      db.string() + " -o " + (dir / "r.html").string() + " 2>&1");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  const std::string page = testing::FileText(dir / "r.html");
  EXPECT_NE(page.find("Sensitivity measures"), std::string::npos);
  // n of the measures: every converged case.
  EXPECT_NE(page.find("<td>" + converged + "</td>"), std::string::npos) << converged;
}

}  // namespace
}  // namespace sssp::sweep
