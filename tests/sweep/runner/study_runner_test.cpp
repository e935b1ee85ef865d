// The runner and the results store in one process: failures stored with their
// codes, exceptions contained, determinism across thread counts, readers
// beside a writer, resume and the refusal of a changed study.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <atomic>
#include <map>
#include <thread>

#include "sweep/runner/study_runner.h"
#include "sweep/store/results_store.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"
#include "tests/support/stored_rows.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

Study TrajectoryStudy(int count, const std::string& name = "gtsm") {
  const std::string text = R"j({"name": ")j" + name + R"j(", "base": "decks/gtsm-single-stage.deck",
      "mode": "trajectory",
      "variables": [{"name": "rate", "parameter": "trajectory.PSIDT(2)",
                    "range": {"from": 0.3, "to": 0.7, "count": )j" +
                           std::to_string(count) + R"j(}}],
      "design": {"type": "grid"}})j";
  return ReadStudy(text, testing::SourceDir() / "studies" / (name + ".json"));
}

RegisterOptions Registering(bool extend = false) {
  RegisterOptions options;
  options.extend = extend;
  options.engine_version = "test";
  return options;
}

// Runs every pending case of a study into a database; returns the summary.
RunSummary RunInto(const std::filesystem::path& db, const Study& study, RunOptions options) {
  ResultsStore store(db);
  const StudyRunOutcome run = RunStudyInStore(study, store, Registering(), options);
  EXPECT_NE(run.registered.outcome, Registration::kRefused) << run.registered.message;
  return run.summary;
}

// Query helper on a separate connection.
class Reader {
 public:
  explicit Reader(const std::filesystem::path& db) {
    EXPECT_EQ(sqlite3_open_v2(db.c_str(), &db_, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
    sqlite3_busy_timeout(db_, 10000);
  }
  ~Reader() { sqlite3_close(db_); }
  std::vector<std::vector<std::string>> Rows(const std::string& sql) {
    std::string error;
    auto rows = testing::RowsOf(db_, sql, &error);
    EXPECT_EQ(error, "") << sql;
    return rows;
  }
  std::string One(const std::string& sql) {
    auto rows = Rows(sql);
    return rows.empty() || rows[0].empty() ? "" : rows[0][0];
  }

 private:
  sqlite3* db_ = nullptr;
};

TEST(ResultsStore, SchemaIsEmbedded) {
  EXPECT_NE(ResultsSchemaSql().find("CREATE TABLE IF NOT EXISTS studies"), std::string::npos);
}

TEST(StudyRunner, OneAndTwoThreadsStoreBitIdenticalMetrics) {
  const auto dir = testing::ScratchDir();
  const Study study = TrajectoryStudy(24);
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  two.commit_every = 3;
  EXPECT_EQ(RunInto(dir / "one.sqlite", study, one).converged, 24);
  EXPECT_EQ(RunInto(dir / "two.sqlite", study, two).converged, 24);
  EXPECT_EQ(testing::ComparedColumns(dir / "one.sqlite", "study_gtsm"),
            testing::ComparedColumns(dir / "two.sqlite", "study_gtsm"));
  const auto a = testing::StoredRows(dir / "one.sqlite", "study_gtsm");
  const auto b = testing::StoredRows(dir / "two.sqlite", "study_gtsm");
  ASSERT_EQ(a.size(), 24u);
  EXPECT_GT(a[0].size(), 5u + 10u);
  EXPECT_EQ(a, b);
  // The view answers trade questions directly.
  Reader r(dir / "two.sqlite");
  EXPECT_EQ(r.One("SELECT COUNT(*) FROM study_gtsm WHERE final_altitude_ft > 0"), "24");
  EXPECT_EQ(r.One("SELECT rate FROM study_gtsm WHERE case_index = 0"),
            Reader(dir / "one.sqlite").One("SELECT rate FROM study_gtsm WHERE case_index = 0"));
}

TEST(StudyRunner, FailuresAndExceptionsAreStoredWithTheirCodes) {
  const auto dir = testing::ScratchDir();
  const Study study = TrajectoryStudy(9);
  RunOptions options;
  options.threads = 2;
  options.evaluator = [](const model::CaseInput& input, const synthesis::CaseBudget& budget,
                         synthesis::EvaluationMode mode) {
    const double rate = input.trajectory.Get("PSIDT", {2});
    if (rate < 0.35) throw std::runtime_error("bad luck at rate " + std::to_string(rate));
    if (rate > 0.65) {
      synthesis::CaseResult r;
      r.failure_code = "synthesis_iterations_exhausted";
      r.message = "no";
      r.notes = {"a note", "and a second"};
      r.metrics.push_back({"partial_lb", 1.0});
      return r;
    }
    return synthesis::EvaluateCase(input, budget, mode);
  };
  const RunSummary summary = RunInto(dir / "f.sqlite", study, options);
  EXPECT_EQ(summary.evaluated, 9);
  EXPECT_EQ(summary.failures.at("internal_error"), 1);
  EXPECT_EQ(summary.failures.at("synthesis_iterations_exhausted"), 1);
  Reader r(dir / "f.sqlite");
  EXPECT_EQ(r.One("SELECT failure_message FROM study_gtsm WHERE failure_code = 'internal_error'"),
            "bad luck at rate 0.300000");
  EXPECT_EQ(r.One("SELECT COUNT(*) FROM study_gtsm WHERE status = 'converged'"), "7");
  EXPECT_EQ(r.One("SELECT status FROM study_gtsm WHERE case_index = 8"), "failed");
  EXPECT_NE(r.One("SELECT partial_lb FROM study_gtsm WHERE case_index = 8"), "NULL");
  // A result's notes (where the engine parts from the original) are stored, one per line.
  EXPECT_EQ(r.One("SELECT notes FROM study_gtsm WHERE case_index = 8"), "a note\nand a second");
  EXPECT_EQ(r.One("SELECT COUNT(*) FROM study_gtsm WHERE notes IS NOT NULL"), "1");
}

TEST(StudyRunner, AStudyWhoseEveryCaseFailsFinishes) {
  const auto dir = testing::ScratchDir();
  Study study = TrajectoryStudy(6);
  study.mode = synthesis::EvaluationMode::kSynthesis;  // not available yet, or failing by budget
  study.budget.max_integration_steps = 1;
  RunOptions options;
  options.threads = 2;
  options.budget = study.budget;
  const RunSummary summary = RunInto(dir / "all.sqlite", study, options);
  EXPECT_EQ(summary.evaluated, 6);
  EXPECT_EQ(summary.failed, 6);
  EXPECT_FALSE(summary.interrupted);
  ResultsStore store(dir / "all.sqlite");
  const auto report = store.Report("gtsm");
  ASSERT_TRUE(report);
  EXPECT_EQ(report->failed, 6);
  EXPECT_EQ(report->pending, 0);
  EXPECT_EQ(report->failures.size(), 1u);
}

TEST(StudyRunner, BudgetFailuresInTrajectoryMode) {
  const auto dir = testing::ScratchDir();
  const Study study = TrajectoryStudy(3);
  RunOptions options;
  options.budget.max_integration_steps = 5;
  const RunSummary summary = RunInto(dir / "b.sqlite", study, options);
  EXPECT_EQ(summary.failures.at("budget_exceeded"), 3);
}

TEST(StudyRunner, AStopRequestStartsNoCaseAndKeepsTheFinished) {
  const auto dir = testing::ScratchDir();
  const Study study = TrajectoryStudy(40);
  std::atomic<bool> stop{false};
  std::atomic<int> evaluated{0};
  RunOptions options;
  options.threads = 1;
  options.stop = &stop;
  options.evaluator = [&](const model::CaseInput& input, const synthesis::CaseBudget& budget,
                          synthesis::EvaluationMode mode) {
    if (++evaluated == 10) stop = true;
    return synthesis::EvaluateCase(input, budget, mode);
  };
  const RunSummary first = RunInto(dir / "s.sqlite", study, options);
  EXPECT_TRUE(first.interrupted);
  EXPECT_EQ(first.evaluated, 10);
  // Resume: only the rest is evaluated.
  stop = false;
  evaluated = -1000;
  const RunSummary second = RunInto(dir / "s.sqlite", study, options);
  EXPECT_EQ(second.to_run, 30);
  EXPECT_EQ(second.evaluated, 30);
  EXPECT_FALSE(second.interrupted);
  Reader r(dir / "s.sqlite");
  EXPECT_EQ(r.One("SELECT COUNT(*) FROM study_gtsm WHERE status = 'converged'"), "40");
}

TEST(StudyRunner, ReadersSeeConsistentDataWhileTheWriterCommits) {
  const auto dir = testing::ScratchDir();
  const auto db = dir / "r.sqlite";
  const Study study = TrajectoryStudy(300);
  {
    // The study's table exists (from registration) before the reader opens.
    ResultsStore create(db);
    create.RegisterStudy(study, Expansion(study), Registering());
  }
  std::atomic<bool> done{false};
  int checks = 0, inconsistent = 0;
  std::thread reader([&] {
    Reader r(db);
    while (!done) {
      // Every stored case has its metrics: a case and its metrics commit together.
      const auto rows = r.Rows(
          "SELECT COUNT(*) FROM study_gtsm WHERE (status = 'pending') != (iterations IS NULL)");
      if (!rows.empty() && rows[0][0] != "0") ++inconsistent;
      ++checks;
    }
  });
  RunOptions options;
  options.threads = 2;
  options.commit_every = 4;
  const RunSummary summary = RunInto(db, study, options);
  done = true;
  reader.join();
  EXPECT_EQ(summary.converged, 300);
  EXPECT_GT(checks, 0);
  EXPECT_EQ(inconsistent, 0);
}

TEST(ResultsStore, AChangedStudyIsRefusedUnlessExtended) {
  const auto dir = testing::ScratchDir();
  const auto db = dir / "x.sqlite";
  RunInto(db, TrajectoryStudy(3), RunOptions{});
  const Study bigger = TrajectoryStudy(5);  // 0.3..0.7 in 5: shares 0.3, 0.5, 0.7
  const Expansion cases(bigger);
  ResultsStore store(db);
  const RegisterResult refused = store.RegisterStudy(bigger, cases, Registering());
  EXPECT_EQ(refused.outcome, Registration::kRefused);
  EXPECT_NE(refused.message.find("--extend"), std::string::npos);
  const RegisterResult extended = store.RegisterStudy(bigger, cases, Registering(true));
  EXPECT_EQ(extended.outcome, Registration::kExtended);
  EXPECT_EQ(extended.added_cases, 2);
  EXPECT_EQ(store.PendingCount(extended.study_id), 2);
  const RegisterResult same = store.RegisterStudy(bigger, cases, Registering());
  EXPECT_EQ(same.outcome, Registration::kSame);
}

}  // namespace
}  // namespace sssp::sweep

namespace sssp::sweep {
namespace {

// studies/tw-isp-grid.json, warm-started (`"warm_start": "base"`) or as shipped.
Study TwIspGrid(bool warm) {
  Study study = ReadStudyFile(testing::SourceDir() / "studies" / "tw-isp-grid.json");
  if (warm) SetWarmStart(&study, WarmStartMode::kBase);
  return study;
}

TEST(WarmStart, AWarmStartedStudyStoresTheSameRowsOnOneAndTwoThreads) {
  const auto dir = testing::ScratchDir();
  RunOptions one, two;
  one.threads = 1;
  two.threads = 2;
  two.commit_every = 3;
  EXPECT_EQ(RunInto(dir / "one.sqlite", TwIspGrid(true), one).converged, 16);
  EXPECT_EQ(RunInto(dir / "two.sqlite", TwIspGrid(true), two).converged, 16);
  const auto a = testing::StoredRows(dir / "one.sqlite", "study_tw_isp_grid");
  ASSERT_EQ(a.size(), 16u);
  EXPECT_EQ(a, testing::StoredRows(dir / "two.sqlite", "study_tw_isp_grid"));
  // The study row says it ran warm.
  EXPECT_EQ(Reader(dir / "one.sqlite").One("SELECT warm_start FROM studies"), "base");
}

TEST(WarmStart, OffIsTheShippedStudyBitForBit) {
  const auto dir = testing::ScratchDir();
  Study off = TwIspGrid(false);
  SetWarmStart(&off, WarmStartMode::kOff);
  RunOptions options;
  options.threads = 1;
  RunInto(dir / "shipped.sqlite", TwIspGrid(false), options);
  RunInto(dir / "off.sqlite", off, options);
  EXPECT_EQ(testing::StoredRows(dir / "shipped.sqlite", "study_tw_isp_grid"),
            testing::StoredRows(dir / "off.sqlite", "study_tw_isp_grid"));
  EXPECT_EQ(StudyDigest(off, Expansion(off)),
            StudyDigest(TwIspGrid(false), Expansion(TwIspGrid(false))));
  EXPECT_NE(StudyDigest(TwIspGrid(true), Expansion(TwIspGrid(true))),
            StudyDigest(off, Expansion(off)));
  EXPECT_EQ(Reader(dir / "off.sqlite").One("SELECT warm_start FROM studies"), "NULL");
}

TEST(WarmStart, WarmAndColdResultsNeverShareAStudy) {
  const auto dir = testing::ScratchDir();
  const auto db = dir / "mixed.sqlite";
  RunOptions options;
  options.threads = 1;
  RunInto(db, TwIspGrid(false), options);
  ResultsStore store(db);
  for (bool extend : {false, true}) {
    const StudyRunOutcome warm =
        RunStudyInStore(TwIspGrid(true), store, Registering(extend), options);
    EXPECT_EQ(warm.registered.outcome, Registration::kRefused);
    EXPECT_NE(warm.registered.message.find("--warm-start off"), std::string::npos)
        << warm.registered.message;
  }
}

}  // namespace
}  // namespace sssp::sweep
