// `sssp study run|status|case` on optimize studies: the shipped example, and a
// run killed with SIGKILL that resumes from the store to the same optimum, bit
// for bit, evaluating no stored case again.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <regex>
#include <string>

#include "sweep/store/sqlite.h"
#include "tests/support/child_process.h"
#include "tests/support/test_paths.h"
#include "tests/sweep/optimize/optimize_test_support.h"

namespace sssp::testing {
namespace {

std::string Quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

TEST(OptimizeCli, ShippedMinimumGlowStudyRunsShowsItsStatusAndPrintsItsOptimum) {
  const auto dir = ScratchDir();
  const auto db = dir / "min-glow.sqlite";
  const CommandResult run =
      Sssp("study run " + Quoted(SourceDir() / "studies/convair-1970-min-glow.json") + " --db " +
           Quoted(db) + " --threads 2");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("constraint max_q_psf<=800"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("(active)"), std::string::npos) << run.output;
  std::smatch match;
  ASSERT_TRUE(
      std::regex_search(run.output, match, std::regex("optimum \\(start [0-9]+, case ([0-9]+)\\)")))
      << run.output;
  EXPECT_NE(run.output.find("the optimum as a JSON case: sssp study case --db " + db.string() +
                            " --study convair_1970_min_glow --optimum\n"),
            std::string::npos)
      << run.output;
  const std::string optimum = match[1];
  double glow = 0.0;
  {
    sweep::Connection c(db, sweep::OpenMode::kReadOnly);
    sweep::Statement s(
        c, "SELECT glow_lb FROM study_convair_1970_min_glow WHERE case_index = " + optimum);
    ASSERT_TRUE(s.Step());
    glow = s.Double(0);
  }

  const CommandResult status = Sssp("study status --db " + Quoted(db));
  ASSERT_EQ(status.exit_code, 0) << status.output;
  EXPECT_NE(status.output.find("optimizer result (cobyla)"), std::string::npos) << status.output;
  EXPECT_NE(status.output.find("case " + optimum), std::string::npos) << status.output;

  // The optimum as a JSON case (--optimum: the same as --case of its index),
  // which `sssp run` evaluates to the stored GLOW and prints on its sheet.
  const CommandResult json_case =
      Sssp("study case --db " + Quoted(db) + " --study convair_1970_min_glow --optimum");
  ASSERT_EQ(json_case.exit_code, 0) << json_case.output;
  EXPECT_EQ(json_case.output, Sssp("study case --db " + Quoted(db) +
                                   " --study convair_1970_min_glow --case " + optimum)
                                  .output);
  std::ofstream(dir / "optimum.json") << json_case.output;
  const CommandResult sheet =
      Sssp("run " + Quoted(dir / "optimum.json") + " --json " + Quoted(dir / "optimum-out.json"));
  ASSERT_EQ(sheet.exit_code, 0) << sheet.output;
  const nlohmann::json out = nlohmann::json::parse(FileText(dir / "optimum-out.json"));
  const nlohmann::json& metrics = out.is_array() ? out[0]["metrics"] : out["metrics"];
  EXPECT_EQ(metrics["glow_lb"].get<double>(), glow) << "bit for bit";
  // The sheet's vehicle total weight, in whole pounds, is that GLOW.
  ASSERT_NE(sheet.output.find("SPACE SHUTTLE SYNTHESIS SUMMARY"), std::string::npos)
      << sheet.output;
  std::smatch total;
  ASSERT_TRUE(std::regex_search(sheet.output, total,
                                std::regex("\n +TOTAL +[0-9]+\\. +[0-9]+\\. +([0-9]+)\\.\n")))
      << sheet.output;
  char pounds[32];
  std::snprintf(pounds, sizeof pounds, "%.0f", glow);
  EXPECT_EQ(total[1].str(), pounds) << sheet.output;

  // The report's optimizer section: the optimum, its constraint and both figures.
  const CommandResult report =
      Sssp("report --db " + Quoted(db) + " -o " + Quoted(dir / "report.html"));
  ASSERT_EQ(report.exit_code, 0) << report.output;
  const std::string html = FileText(dir / "report.html");
  EXPECT_NE(html.find("Optimizer (cobyla)"), std::string::npos);
  EXPECT_NE(html.find("max_q_psf&lt;=800"), std::string::npos);
  EXPECT_NE(html.find("shadow price"), std::string::npos);
  EXPECT_NE(html.find("-optimizer-convergence"), std::string::npos);
  EXPECT_NE(html.find("-optimizer-designs"), std::string::npos);
}

// Four starts of a constrained problem: long enough (a few hundred cases)
// to be killed mid-way.
std::filesystem::path ResumeStudy(const std::filesystem::path& dir) {
  return WriteOptimizeStudy(dir, "resume", "baseline-25klb.deck", kLiftoffTwAndBoosterMrVariables,
                            R"({"type": "optimize", "minimize": "glow_lb", "starts": 4, "seed": 11,
          "constraints": [{"metric": "max_q_psf", "max": 820}]})");
}

std::string Optimum(const std::filesystem::path& db) {
  return QueryValue(db,
                    "SELECT json_extract(result, '$.case_index') || ' ' ||"
                    " printf('%.17g', json_extract(result, '$.objective_value'))"
                    " FROM optimizer_results");
}

// Every stored evaluation: case_index, start/iteration and identity, in order.
std::string Rows(const std::filesystem::path& db) {
  return QueryValue(db,
                    "SELECT group_concat(row, ';') FROM (SELECT case_index || ' ' ||"
                    " optimizer_start || '/' || optimizer_iteration || ' ' || identity AS row"
                    " FROM study_resume ORDER BY case_index)");
}

TEST(OptimizeCli, KilledRunResumesFromTheStoreToTheSameOptimumEvaluatingNoCaseTwice) {
  const auto dir = ScratchDir();
  const auto study = ResumeStudy(dir);
  const CommandResult whole =
      Sssp("study run " + Quoted(study) + " --db " + Quoted(dir / "whole.sqlite") + " --threads 1");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const std::string rows_whole =
      QueryValue(dir / "whole.sqlite", "SELECT COUNT(*) FROM study_resume");
  ASSERT_GT(std::stoi(rows_whole), 100);

  const auto db = dir / "killed.sqlite";
  const pid_t child = Spawn(
      {CliPath().string(), "study", "run", study.string(), "--db", db.string(), "--threads", "2"});
  int status = 0;
  ASSERT_TRUE(WaitUntilStored(child, db, 60, &status)) << "the run ended before it was killed";
  kill(child, SIGKILL);
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const int stored_before = std::stoi(QueryValue(db, "SELECT COUNT(*) FROM study_resume"));
  EXPECT_EQ(QueryValue(db, "SELECT COUNT(*) FROM optimizer_results"), "0");

  const CommandResult resumed =
      Sssp("study run " + Quoted(study) + " --db " + Quoted(db) + " --threads 2");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  const int stored_after = std::stoi(QueryValue(db, "SELECT COUNT(*) FROM study_resume"));
  std::smatch match;
  ASSERT_TRUE(std::regex_search(
      resumed.output, match, std::regex("([0-9]+) evaluated by this run, ([0-9]+) from the store")))
      << resumed.output;
  // Every case this run evaluated is a new row: none stored before was evaluated again.
  EXPECT_EQ(std::stoi(match[1]), stored_after - stored_before);
  EXPECT_GT(std::stoi(match[2]), 0);
  EXPECT_EQ(std::to_string(stored_after), rows_whole);
  EXPECT_EQ(QueryValue(db, "SELECT COUNT(*) FROM study_resume WHERE status = 'pending'"), "0");
  EXPECT_EQ(Optimum(db), Optimum(dir / "whole.sqlite"));
  EXPECT_FALSE(Optimum(db).empty());
  // Every row where the uninterrupted one-thread run has it, with its start and iteration.
  EXPECT_EQ(Rows(db), Rows(dir / "whole.sqlite"));

  // A run of a finished study evaluates nothing and gives the same optimum.
  const CommandResult again =
      Sssp("study run " + Quoted(study) + " --db " + Quoted(db) + " --threads 2");
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find(" 0 evaluated by this run"), std::string::npos) << again.output;
  EXPECT_EQ(Optimum(db), Optimum(dir / "whole.sqlite"));
}

TEST(OptimizeCli, AChangedDesignIsRefusedWithoutExtend) {
  const auto dir = ScratchDir();
  const auto study = WriteOptimizeStudy(
      dir, "changed", "baseline-25klb.deck",
      R"([{"name": "liftoff_tw", "parameter": "booster.CTHRST", "range": {"from": 1.25, "to": 1.4}}])",
      R"({"type": "optimize", "minimize": "glow_lb"})");
  ASSERT_EQ(Sssp("study run " + Quoted(study) + " --db " + Quoted(dir / "o.sqlite")).exit_code, 0);
  WriteOptimizeStudy(
      dir, "changed", "baseline-25klb.deck",
      R"([{"name": "liftoff_tw", "parameter": "booster.CTHRST", "range": {"from": 1.25, "to": 1.4}}])",
      R"({"type": "optimize", "minimize": "glow_lb", "algorithm": "sbplx"})");
  const CommandResult refused =
      Sssp("study run " + Quoted(study) + " --db " + Quoted(dir / "o.sqlite"));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("another optimize design"), std::string::npos) << refused.output;
  const CommandResult extended =
      Sssp("study run " + Quoted(study) + " --db " + Quoted(dir / "o.sqlite") + " --extend");
  EXPECT_EQ(extended.exit_code, 0) << extended.output;
  EXPECT_NE(extended.output.find("from the store"), std::string::npos) << extended.output;
}

// Another seed puts other points at the stored case indices: extended over
// the store, every evaluation of the new design is stored, and the optimum
// named is the row that holds it.
TEST(OptimizeCli, AnExtendedDesignStoresEveryEvaluationAndNamesItsOptimumsRow) {
  const auto dir = ScratchDir();
  auto write = [&](int seed) {
    return WriteOptimizeStudy(
        dir, "reseeded", "baseline-25klb.deck", kLiftoffTwAndBoosterMrVariables,
        R"({"type": "optimize", "minimize": "glow_lb", "starts": 3, "seed": )" +
            std::to_string(seed) + "}");
  };
  const auto db = dir / "o.sqlite";
  ASSERT_EQ(Sssp("study run " + Quoted(write(5)) + " --db " + Quoted(db)).exit_code, 0);
  const int before = std::stoi(QueryValue(db, "SELECT COUNT(*) FROM study_reseeded"));
  const CommandResult extended =
      Sssp("study run " + Quoted(write(6)) + " --db " + Quoted(db) + " --extend");
  ASSERT_EQ(extended.exit_code, 0) << extended.output;
  std::smatch match;
  ASSERT_TRUE(
      std::regex_search(extended.output, match, std::regex("([0-9]+) evaluated by this run")))
      << extended.output;
  EXPECT_EQ(std::stoi(QueryValue(db, "SELECT COUNT(*) FROM study_reseeded")),
            before + std::stoi(match[1]));
  EXPECT_EQ(QueryValue(db,
                       "SELECT COUNT(*) FROM study_reseeded, optimizer_results WHERE case_index ="
                       " json_extract(result, '$.case_index') AND glow_lb ="
                       " json_extract(result, '$.objective_value')"),
            "1");
}

TEST(OptimizeCli, StudyCaseOptimumNeedsAStoredOptimum) {
  const auto dir = ScratchDir();
  const auto grid = dir / "grid.json";
  std::ofstream(grid) << "{\"name\": \"grid\", \"base\": \""
                      << (SourceDir() / "studies/decks/baseline-25klb.deck").string()
                      << "\", \"variables\": [{\"name\": \"liftoff_tw\", \"parameter\":"
                         " \"booster.CTHRST\", \"range\": {\"from\": 1.3, \"to\": 1.31,"
                         " \"count\": 2}}], \"design\": {\"type\": \"grid\"}}";
  ASSERT_EQ(Sssp("study run " + Quoted(grid) + " --db " + Quoted(dir / "g.sqlite")).exit_code, 0);
  const CommandResult none =
      Sssp("study case --db " + Quoted(dir / "g.sqlite") + " --study grid --optimum");
  EXPECT_EQ(none.exit_code, 2) << none.output;
  EXPECT_NE(none.output.find("no stored optimum"), std::string::npos) << none.output;
  const CommandResult neither =
      Sssp("study case --db " + Quoted(dir / "g.sqlite") + " --study grid");
  EXPECT_EQ(neither.exit_code, 1) << neither.output;
  EXPECT_NE(neither.output.find("--case N or --optimum"), std::string::npos) << neither.output;
  const CommandResult both =
      Sssp("study case --db " + Quoted(dir / "g.sqlite") + " --study grid --case 0 --optimum");
  EXPECT_EQ(both.exit_code, 1) << both.output;
}

TEST(OptimizeCli, AnUnknownObjectiveMetricIsBadInput) {
  const auto dir = ScratchDir();
  const auto study = WriteOptimizeStudy(
      dir, "unknown", "baseline-25klb.deck",
      R"([{"name": "liftoff_tw", "parameter": "booster.CTHRST", "range": {"from": 1.25, "to": 1.4}}])",
      R"({"type": "optimize", "minimize": "glow_kg"})");
  const CommandResult run =
      Sssp("study run " + Quoted(study) + " --db " + Quoted(dir / "o.sqlite"));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("'glow_kg'"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("glow_lb"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace sssp::testing
