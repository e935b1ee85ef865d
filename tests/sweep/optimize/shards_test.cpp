// An optimize study on shards (docs/optimize.md "Shards and MPI ranks"): each
// shard runs the starts s with s mod N = I - 1 (and every start's first
// point), `sssp db merge` keeps each evaluation once under the lowest start
// and iteration, and a run of the merged study replays them, runs the
// post-optimal steps and stores what one unsharded run stores: every row (but
// its measured wall_s) and the result (but its counts of evaluated and
// replayed points), bit for bit.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <algorithm>
#include <atomic>
#include <regex>
#include <string>
#include <vector>

#include "sweep/store/merge.h"
#include "sweep/store/sqlite.h"
#include "tests/support/capped_optimize_study.h"
#include "tests/support/child_process.h"
#include "tests/support/stored_rows.h"
#include "tests/support/test_paths.h"
#include "tests/sweep/optimize/optimize_test_support.h"

namespace sssp::testing {
namespace {

using Rows = std::vector<std::vector<std::string>>;

std::string Quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

// Every row of `table` in `db` but wall_s, in case_index order, REAL values as
// their bits, with the columns of `reference`'s table in its order (a merged
// table may have added its metric columns in another order); the two tables
// must have the same columns.
Rows RowsAsIn(const std::filesystem::path& db, const std::filesystem::path& reference,
              const std::string& table) {
  std::vector<std::string> columns = ComparedColumns(reference, table);
  std::vector<std::string> theirs = ComparedColumns(db, table);
  std::vector<std::string> sorted = columns;
  std::sort(sorted.begin(), sorted.end());
  std::sort(theirs.begin(), theirs.end());
  EXPECT_EQ(theirs, sorted) << db << " has other columns than " << reference;
  std::string sql = "SELECT ";
  for (size_t i = 0; i < columns.size(); ++i) sql += (i ? ", \"" : "\"") + columns[i] + "\"";
  sql += " FROM \"" + table + "\" ORDER BY case_index";
  sqlite3* handle = nullptr;
  Rows rows;
  if (sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    std::string error;
    rows = RowsOf(handle, sql, &error);
    EXPECT_TRUE(error.empty()) << error;
  }
  sqlite3_close(handle);
  return rows;
}

int RowCount(const std::filesystem::path& db, const std::string& table) {
  return std::stoi(QueryValue(db, "SELECT COUNT(*) FROM " + table));
}

std::filesystem::path ParabolaStudy(const std::filesystem::path& dir) {
  return WriteOptimizeStudy(dir, "sharded", "baseline-25klb.deck", kLiftoffTwAndBoosterMrVariables,
                            R"({"type": "optimize", "minimize": "glow_lb", "starts": 5, "seed": 7,
          "constraints": [{"metric": "max_q_psf", "max": 861}]})");
}

TEST(OptimizeShards, MergedShardsFinishToTheRowsAndOptimumOfOneRunEvaluatingNoCaseTwice) {
  const auto dir = ScratchDir();
  const auto study = ParabolaStudy(dir);
  std::atomic<int> whole_calls{0};
  sweep::OptimizeOptions whole;
  whole.threads = 2;
  whole.evaluator = Parabola(1.32, &whole_calls);
  const sweep::OptimizeResult reference = RunOptimizeFile(study, dir / "whole.sqlite", whole);
  ASSERT_TRUE(reference.found);
  ASSERT_GT(reference.failed, 0) << "the test needs failed points";
  const Rows rows = RowsAsIn(dir / "whole.sqlite", dir / "whole.sqlite", "study_sharded");
  for (int count : {2, 3}) {
    SCOPED_TRACE(std::to_string(count) + " shards");
    std::vector<std::filesystem::path> shards;
    for (int index = 1; index <= count; ++index) {
      std::atomic<int> calls{0};
      sweep::OptimizeOptions options = whole;
      options.evaluator = Parabola(1.32, &calls);
      options.shard = {index, count};
      shards.push_back(
          dir / ("shard" + std::to_string(index) + "of" + std::to_string(count) + ".sqlite"));
      const sweep::OptimizeResult shard = RunOptimizeFile(study, shards.back(), options);
      EXPECT_EQ(shard.evaluated, calls.load());
      for (const sweep::OptimizeStart& s : shard.starts) EXPECT_EQ(s.start % count, index - 1);
      EXPECT_EQ(QueryValue(shards.back(), "SELECT COUNT(*) FROM optimizer_results"), "0");
    }
    const auto merged = dir / ("merged" + std::to_string(count) + ".sqlite");
    const sweep::MergeResult merge = sweep::MergeShards(merged, shards);
    EXPECT_TRUE(merge.optimize);
    EXPECT_TRUE(merge.absent_shards.empty());
    const int merged_rows = RowCount(merged, "study_sharded");
    EXPECT_EQ(merge.total, merged_rows);

    std::atomic<int> finish_calls{0};
    sweep::OptimizeOptions finish = whole;
    finish.evaluator = Parabola(1.32, &finish_calls);
    const sweep::OptimizeResult finished = RunOptimizeFile(study, merged, finish);
    ASSERT_TRUE(finished.found);
    // Only the post-optimal steps are new: every merged evaluation is replayed.
    EXPECT_EQ(finished.evaluated, finish_calls.load());
    EXPECT_EQ(finished.evaluated, reference.stored_cases - merged_rows);
    EXPECT_GT(finished.replayed, 0);
    EXPECT_EQ(finished.stored_cases, reference.stored_cases);
    EXPECT_EQ(RowsAsIn(merged, dir / "whole.sqlite", "study_sharded"), rows);
    EXPECT_EQ(ResultWithoutCounts(merged), ResultWithoutCounts(dir / "whole.sqlite"));
    EXPECT_FALSE(ResultWithoutCounts(merged).empty());
  }
}

// A merge stopped between placing the shards' rows and copying their
// results leaves a pending row, possibly under a lower case_index than the
// start that asks for it (that of another shard's start): a run deletes it
// and evaluates the point anew into the row one run stores.
TEST(OptimizeShards, AnEvaluationAStoppedMergeLeftPendingIsEvaluatedAnewIntoItsRow) {
  const auto dir = ScratchDir();
  const auto study = ParabolaStudy(dir);
  std::atomic<int> calls{0};
  sweep::OptimizeOptions options;
  options.evaluator = Parabola(1.32, &calls);
  ASSERT_TRUE(RunOptimizeFile(study, dir / "whole.sqlite", options).found);
  const Rows rows = RowsAsIn(dir / "whole.sqlite", dir / "whole.sqlite", "study_sharded");
  const auto stopped = dir / "stopped.sqlite";
  RunOptimizeFile(study, stopped, options);
  {
    sweep::Connection db(stopped, sweep::OpenMode::kReadWrite);
    db.Exec(
        "UPDATE study_sharded SET status = 'pending', glow_lb = NULL, max_q_psf = NULL,"
        " case_index = case_index + 500000 WHERE case_index = 1000005");
    ASSERT_EQ(db.Changes(), 1);
  }
  calls = 0;
  const sweep::OptimizeResult resumed = RunOptimizeFile(study, stopped, options);
  ASSERT_TRUE(resumed.found);
  EXPECT_EQ(calls.load(), 1);
  EXPECT_EQ(QueryValue(stopped, "SELECT COUNT(*) FROM study_sharded WHERE status = 'pending'"),
            "0");
  EXPECT_EQ(RowsAsIn(stopped, dir / "whole.sqlite", "study_sharded"), rows);
  EXPECT_EQ(ResultWithoutCounts(stopped), ResultWithoutCounts(dir / "whole.sqlite"));
}

// GLOW falling with T/W: both starts climb to the upper bound, each at its
// own iteration, start 0 in shard 1 and start 1 in shard 2.
sweep::CaseEvaluator Downhill() {
  return
      [](const model::CaseInput& input, const synthesis::CaseBudget&, synthesis::EvaluationMode) {
        synthesis::CaseResult r;
        r.metrics = {{"glow_lb", 3e6 - 1e6 * input.booster.Get("CTHRST")}};
        return r;
      };
}

TEST(OptimizeShards, APointTwoShardsAskForIsKeptUnderTheLowestStartInEitherMergeOrder) {
  const auto dir = ScratchDir();
  const auto study = WriteOptimizeStudy(
      dir, "shared", "baseline-25klb.deck",
      R"([{"name": "liftoff_tw", "parameter": "booster.CTHRST", "range": {"from": 1.15, "to": 1.45}}])",
      R"({"type": "optimize", "minimize": "glow_lb", "algorithm": "bobyqa", "starts": 2,
          "seed": 1})");
  sweep::OptimizeOptions options;
  options.threads = 1;
  options.evaluator = Downhill();
  ASSERT_TRUE(RunOptimizeFile(study, dir / "whole.sqlite", options).found);
  const Rows rows = RowsAsIn(dir / "whole.sqlite", dir / "whole.sqlite", "study_shared");
  const std::string at_bound =
      "SELECT group_concat(optimizer_start) FROM study_shared WHERE liftoff_tw ="
      " (SELECT MAX(liftoff_tw) FROM study_shared)";
  ASSERT_EQ(QueryValue(dir / "whole.sqlite", at_bound), "0");
  const std::filesystem::path shard1 = dir / "shard1.sqlite", shard2 = dir / "shard2.sqlite";
  options.shard = {1, 2};
  RunOptimizeFile(study, shard1, options);
  options.shard = {2, 2};
  RunOptimizeFile(study, shard2, options);
  ASSERT_EQ(QueryValue(shard2, at_bound), "1") << "the test needs the point in both shards";

  // Shard 2 first, alone (it says shard 1 is absent), then shard 1: the row
  // at the bound moves down to start 0's iteration, as one run stores it.
  const auto one_by_one = dir / "one-by-one.sqlite";
  const sweep::MergeResult first = sweep::MergeShards(one_by_one, {shard2});
  EXPECT_EQ(first.absent_shards, std::vector<int>{1});
  EXPECT_EQ(QueryValue(one_by_one, at_bound), "1");
  EXPECT_TRUE(sweep::MergeShards(one_by_one, {shard1}).absent_shards.empty());
  EXPECT_EQ(QueryValue(one_by_one, at_bound), "0");
  const auto together = dir / "together.sqlite";
  sweep::MergeShards(together, {shard2, shard1});
  const Rows merged = RowsAsIn(together, together, "study_shared");
  // Merging a shard again changes nothing.
  const sweep::MergeResult again = sweep::MergeShards(together, {shard1, shard2});
  EXPECT_EQ(again.copied, 0);
  EXPECT_EQ(RowsAsIn(together, together, "study_shared"), merged);

  options.shard = {};
  for (const auto& db : {one_by_one, together}) {
    SCOPED_TRACE(db.string());
    ASSERT_TRUE(RunOptimizeFile(study, db, options).found);
    EXPECT_EQ(RowsAsIn(db, dir / "whole.sqlite", "study_shared"), rows);
    EXPECT_EQ(ResultWithoutCounts(db), ResultWithoutCounts(dir / "whole.sqlite"));
  }
}

// The "N evaluated by this run, M from the store" of a run's output.
std::pair<int, int> EvaluatedAndReplayed(const std::string& output) {
  std::smatch match;
  if (!std::regex_search(
          output, match,
          std::regex("([0-9]+) evaluated by this run[^,]*, ([0-9]+) from the store")))
    return {-1, -1};
  return {std::stoi(match[1]), std::stoi(match[2])};
}

// The shards of `study` run and merged into `merged`; returns what the merge printed.
std::string RunAndMergeShards(const std::filesystem::path& study,
                              const std::filesystem::path& merged, int count) {
  std::string shards;
  for (int index = 1; index <= count; ++index) {
    const auto db = merged.parent_path() /
                    ("shard" + std::to_string(index) + "of" + std::to_string(count) + ".sqlite");
    const CommandResult run =
        Sssp("study run " + Quoted(study) + " --db " + Quoted(db) + " --shard " +
             std::to_string(index) + "/" + std::to_string(count) + " --threads 2");
    EXPECT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("shard " + std::to_string(index) + "/" + std::to_string(count) +
                              ": ran start"),
              std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("not finished"), std::string::npos) << run.output;
    EXPECT_NE(run.output.find("sssp db merge"), std::string::npos) << run.output;
    const CommandResult status = Sssp("study status --db " + Quoted(db));
    EXPECT_NE(status.output.find("optimize study shard " + std::to_string(index) + "/" +
                                 std::to_string(count) +
                                 ": the evaluations of its starts, not "
                                 "finished"),
              std::string::npos)
        << status.output;
    shards += " " + Quoted(db);
  }
  const CommandResult merge = Sssp("db merge " + Quoted(merged) + shards);
  EXPECT_EQ(merge.exit_code, 0) << merge.output;
  return merge.output;
}

TEST(OptimizeShardsCli, TwoAndThreeShardsMergedAndFinishedStoreTheUnshardedRowsAndOptimum) {
  const auto dir = ScratchDir();
  const auto study = WriteCappedOptimizeStudy(dir);
  const auto whole = dir / "whole.sqlite";
  const CommandResult one = Sssp("study run " + Quoted(study) + " --db " + Quoted(whole));
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const Rows rows = RowsAsIn(whole, whole, "study_capped");
  ASSERT_GT(rows.size(), 100u);
  for (int count : {2, 3}) {
    SCOPED_TRACE(std::to_string(count) + " shards");
    const auto merged = dir / ("merged" + std::to_string(count) + ".sqlite");
    const std::string merge = RunAndMergeShards(study, merged, count);
    EXPECT_NE(merge.find("optimize study capped in"), std::string::npos) << merge;
    EXPECT_NE(merge.find("not finished: run `sssp study run STUDY --db"), std::string::npos)
        << merge;
    const CommandResult unfinished = Sssp("study status --db " + Quoted(merged));
    EXPECT_NE(unfinished.output.find("optimize study not finished"), std::string::npos)
        << unfinished.output;
    const int merged_rows = RowCount(merged, "study_capped");

    const CommandResult finish = Sssp("study run " + Quoted(study) + " --db " + Quoted(merged));
    ASSERT_EQ(finish.exit_code, 0) << finish.output;
    const auto [evaluated, replayed] = EvaluatedAndReplayed(finish.output);
    EXPECT_EQ(evaluated, static_cast<int>(rows.size()) - merged_rows) << finish.output;
    EXPECT_GT(replayed, 0) << finish.output;
    EXPECT_EQ(RowsAsIn(merged, whole, "study_capped"), rows);
    EXPECT_EQ(ResultWithoutCounts(merged), ResultWithoutCounts(whole));
    // The optimum's lines are the unsharded run's.
    const auto optimum_lines = [](const std::string& out) {
      return out.substr(out.find("optimum ("), out.find("evaluations: ") - out.find("optimum ("));
    };
    EXPECT_EQ(optimum_lines(finish.output), optimum_lines(one.output));
    const CommandResult again = Sssp("study run " + Quoted(study) + " --db " + Quoted(merged));
    EXPECT_EQ(EvaluatedAndReplayed(again.output).first, 0) << again.output;
  }
}

}  // namespace
}  // namespace sssp::testing
