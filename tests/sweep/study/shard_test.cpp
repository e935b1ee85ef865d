// Shards and their merge end to end: `sssp study run --shard I/N` evaluates
// a stable 1/N of the cases into its own database; three shards run as
// separate processes, one killed mid-way and resumed, merge into a database
// that stores what a one-process run stores (the comparison of the
// 1-vs-2-thread test); a merge can be repeated, names the cases no shard
// has, and refuses shards of another study or engine version, naming the odd
// one out; scripts/slurm-array.sh runs under a stand-in sbatch.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>

#include <fstream>
#include <string>
#include <vector>

#include "sweep/study/shard.h"
#include "tests/support/child_process.h"
#include "tests/support/stored_rows.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

using testing::CliPath;
using testing::QueryValue;
using testing::RunCommand;
using testing::SourceDir;

constexpr const char* kTable = "study_gtsm_shards";

TEST(Shard, ParsesIOfNAndPartitionsByCaseIndex) {
  std::string error;
  const auto shard = ParseShard("2/3", &error);
  ASSERT_TRUE(shard) << error;
  EXPECT_EQ(shard->index, 2);
  EXPECT_EQ(shard->count, 3);
  EXPECT_EQ(shard->Name(), "2/3");
  for (const char* bad : {"", "3", "0/3", "4/3", "1/0", "a/3", "1/3x", "-1/3", "1/2000000"}) {
    EXPECT_FALSE(ParseShard(bad, &error)) << bad;
    EXPECT_FALSE(error.empty()) << bad;
  }
  // Every case index is in exactly one of N shards.
  for (std::int64_t i = 0; i < 100; ++i) {
    int holders = 0;
    for (int k = 1; k <= 7; ++k) holders += Shard{k, 7}.Holds(i) ? 1 : 0;
    EXPECT_EQ(holders, 1) << i;
  }
  EXPECT_TRUE((Shard{1, 3}.Holds(0)));
  EXPECT_TRUE((Shard{2, 3}.Holds(4)));
  EXPECT_TRUE((Shard{1, 1}.Holds(12345)));
}

std::filesystem::path WriteStudy(const std::filesystem::path& dir, const std::string& file,
                                 int count) {
  return testing::WriteSlowStudy(dir, file, count, "gtsm-shards");
}

std::string Sssp(const std::string& args) { return CliPath().string() + " " + args + " 2>&1"; }

std::string Count(const std::filesystem::path& db, const std::string& where) {
  return QueryValue(db, std::string("SELECT COUNT(*) FROM ") + kTable + " WHERE " + where);
}

void Execute(const std::filesystem::path& db, const std::string& sql) {
  sqlite3* handle = nullptr;
  ASSERT_EQ(sqlite3_open(db.c_str(), &handle), SQLITE_OK);
  char* error = nullptr;
  EXPECT_EQ(sqlite3_exec(handle, sql.c_str(), nullptr, nullptr, &error), SQLITE_OK)
      << (error ? error : "");
  sqlite3_free(error);
  sqlite3_close(handle);
}

pid_t SpawnShard(const std::filesystem::path& study, int index, const std::filesystem::path& db,
                 const std::filesystem::path& log) {
  return testing::Spawn({CliPath().string(), "study", "run", study.string(), "--shard",
                         std::to_string(index) + "/3", "--db", db.string(), "--threads", "1",
                         "--commit-every", "4", "--commit-seconds", "0.02", "--progress-seconds",
                         "0"},
                        log);
}

TEST(Shards, ThreeShardsOneKilledAndResumedMergeIntoTheOneProcessRun) {
  constexpr int kCases = 150, kPerShard = kCases / 3;
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudy(dir, "s.json", kCases);
  const auto single = dir / "single.sqlite";
  const auto one = RunCommand(Sssp("study run " + study.string() + " --db " + single.string() +
                                   " --threads 1 --progress-seconds 0"));
  ASSERT_EQ(one.exit_code, 0) << one.output;

  std::vector<std::filesystem::path> db;
  std::vector<pid_t> pid;
  for (int i = 1; i <= 3; ++i) {
    db.push_back(dir / ("shard-" + std::to_string(i) + ".sqlite"));
    pid.push_back(SpawnShard(study, i, db.back(), dir / ("shard-" + std::to_string(i) + ".log")));
    ASSERT_GT(pid.back(), 0);
  }
  int status = 0;
  ASSERT_TRUE(testing::WaitUntilStored(pid[1], db[1], 8, &status))
      << "shard 2 ended before it could be killed";
  kill(pid[1], SIGKILL);
  for (pid_t p : pid) waitpid(p, &status, 0);
  const int stored_2 = std::stoi(Count(db[1], "status != 'pending'"));
  ASSERT_LT(stored_2, kPerShard);
  // Each shard database holds its own cases only: case index mod 3 = I - 1.
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(Count(db[i], "1"), std::to_string(kPerShard));
    EXPECT_EQ(Count(db[i], "case_index % 3 != " + std::to_string(i)), "0");
  }
  const auto shown = RunCommand(Sssp("study status --db " + db[0].string()));
  EXPECT_NE(shown.output.find("shard 1/3"), std::string::npos) << shown.output;

  // A merge while shard 2 is dead: everything else copied, its cases listed.
  const auto out = dir / "merged.sqlite";
  const std::string shards = db[0].string() + " " + db[1].string() + " " + db[2].string();
  const std::string missing = std::to_string(kPerShard - stored_2);
  const auto partial = RunCommand(Sssp("db merge " + out.string() + " " + shards));
  EXPECT_EQ(partial.exit_code, 4) << partial.output;
  EXPECT_NE(partial.output.find(missing + " cases are in no shard"), std::string::npos)
      << partial.output;
  EXPECT_NE(partial.output.find("shard 2/3: " + missing + " cases"), std::string::npos)
      << partial.output;
  EXPECT_EQ(QueryValue(out, "SELECT status FROM studies"), "interrupted");

  // Rerunning the dead shard resumes it.
  const auto resumed = RunCommand(Sssp("study run " + study.string() + " --shard 2/3 --db " +
                                       db[1].string() + " --threads 1 --progress-seconds 0"));
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find(std::to_string(kPerShard) + " cases (shard 2/3), " +
                                std::to_string(stored_2) + " already stored, " + missing +
                                " to run"),
            std::string::npos)
      << resumed.output;

  const auto merged = RunCommand(Sssp("db merge " + out.string() + " " + shards));
  EXPECT_EQ(merged.exit_code, 0) << merged.output;
  EXPECT_NE(merged.output.find(missing + " copied"), std::string::npos) << merged.output;
  const auto expected = testing::StoredRows(single, kTable);
  ASSERT_EQ(expected.size(), static_cast<size_t>(kCases));
  EXPECT_EQ(testing::ComparedColumns(out, kTable), testing::ComparedColumns(single, kTable));
  EXPECT_EQ(testing::StoredRows(out, kTable), expected);
  EXPECT_EQ(QueryValue(out, "SELECT status FROM studies"), "complete");
  EXPECT_EQ(QueryValue(out, "SELECT COUNT(*) FROM merged_shards WHERE shard_count = 3"), "3");
  EXPECT_EQ(QueryValue(out, "SELECT SUM(cases) FROM merged_shards"), std::to_string(kCases));
  EXPECT_EQ(QueryValue(out, "SELECT engine_version = sssp_version FROM studies"), "1");
  // Merging again changes nothing.
  const auto again = RunCommand(Sssp("db merge " + out.string() + " " + shards));
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find(" 0 copied"), std::string::npos) << again.output;
  EXPECT_EQ(testing::StoredRows(out, kTable), expected);
}

TEST(Shards, AMergeRefusesAShardOfAnotherStudyOrEngineNamingIt) {
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudy(dir, "a.json", 6), other = WriteStudy(dir, "b.json", 7);
  std::vector<std::string> db;
  for (int i = 1; i <= 3; ++i) {
    db.push_back((dir / ("s" + std::to_string(i) + ".sqlite")).string());
    const auto& s = i == 2 ? other : study;
    const auto run = RunCommand(Sssp("study run " + s.string() + " --shard " + std::to_string(i) +
                                     "/3 --db " + db.back() + " --progress-seconds 0"));
    ASSERT_EQ(run.exit_code, 0) << run.output;
  }
  const auto out = dir / "m.sqlite";
  const auto refused =
      RunCommand(Sssp("db merge " + out.string() + " " + db[0] + " " + db[1] + " " + db[2]));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find(db[1] + " holds study gtsm-shards (digest"), std::string::npos)
      << refused.output;
  EXPECT_EQ(refused.output.find(db[0] + " holds"), std::string::npos) << refused.output;
  EXPECT_FALSE(std::filesystem::exists(out));

  // A shard evaluated by another engine version is named too.
  const std::string again = (dir / "s2-again.sqlite").string();
  ASSERT_EQ(RunCommand(Sssp("study run " + study.string() + " --shard 2/3 --db " + again +
                            " --progress-seconds 0"))
                .exit_code,
            0);
  Execute(again, "UPDATE studies SET engine_version = '0.0.1'");
  const auto engine =
      RunCommand(Sssp("db merge " + out.string() + " " + db[0] + " " + again + " " + db[2]));
  EXPECT_EQ(engine.exit_code, 2) << engine.output;
  EXPECT_NE(engine.output.find(again + " holds study gtsm-shards"), std::string::npos)
      << engine.output;
  EXPECT_NE(engine.output.find("engine sssp 0.0.1"), std::string::npos) << engine.output;

  // A shard database run as another shard, or as the whole study, is refused;
  // so is --extend with --shard.
  const auto wrong = RunCommand(Sssp("study run " + study.string() + " --shard 2/3 --db " + db[0]));
  EXPECT_EQ(wrong.exit_code, 2) << wrong.output;
  EXPECT_NE(wrong.output.find("as shard 1/3"), std::string::npos) << wrong.output;
  const auto whole = RunCommand(Sssp("study run " + study.string() + " --db " + db[0]));
  EXPECT_EQ(whole.exit_code, 2) << whole.output;
  EXPECT_NE(whole.output.find("run it with --shard 1/3"), std::string::npos) << whole.output;
  const auto extend = RunCommand(Sssp("study run " + study.string() + " --extend --shard 1/3 --db " +
                                      (dir / "e.sqlite").string()));
  EXPECT_EQ(extend.exit_code, 2) << extend.output;
  EXPECT_NE(extend.output.find("--extend cannot be combined with --shard"), std::string::npos)
      << extend.output;
  const auto bad = RunCommand(Sssp("study run " + study.string() + " --shard 4/3 --db " +
                                   (dir / "x.sqlite").string()));
  EXPECT_EQ(bad.exit_code, 1) << bad.output;
  EXPECT_NE(bad.output.find("1 <= I <= N"), std::string::npos) << bad.output;
}

// scripts/slurm-array.sh under a stand-in sbatch that runs each job at once
// (array tasks one after another, with SLURM_ARRAY_TASK_ID set): the shards
// and the dependent merge give the study whole.
TEST(Shards, TheSlurmArrayExampleRunsShardsThenTheMerge) {
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudy(dir, "s.json", 12);
  const auto bin = dir / "bin";
  std::filesystem::create_directories(bin);
  std::ofstream(bin / "sbatch") << R"sh(#!/usr/bin/env bash
set -euo pipefail
array="" wrap="" output=/dev/null cpus=1
for arg in "$@"; do
  case "$arg" in
    --array=*) array="${arg#--array=}" ;;
    --wrap=*) wrap="${arg#--wrap=}" ;;
    --output=*) output="${arg#--output=}" ;;
    --cpus-per-task=*) cpus="${arg#--cpus-per-task=}" ;;
  esac
done
echo "$*" >> "$(dirname "$0")/calls"
if [ -n "$array" ]; then
  for i in $(seq "${array%-*}" "${array#*-}"); do
    SLURM_ARRAY_TASK_ID=$i SLURM_CPUS_PER_TASK=$cpus bash -c "$wrap" > "${output//%a/$i}" 2>&1 || true
  done
  echo 100
else
  SLURM_CPUS_PER_TASK=$cpus bash -c "$wrap" > "$output" 2>&1 || true
  echo 101
fi
)sh";
  std::filesystem::permissions(bin / "sbatch", std::filesystem::perms::owner_all);
  const auto results = dir / "results";
  const auto run = RunCommand("PATH=" + bin.string() + ":$PATH SSSP=" + CliPath().string() +
                              " SSSP_CPUS_PER_TASK=1 bash " +
                              (SourceDir() / "scripts" / "slurm-array.sh").string() + " " +
                              study.string() + " 3 " + results.string() + " 2>&1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("shards: job 100 (tasks 1-3), merge: job 101"), std::string::npos)
      << run.output;
  std::ifstream calls(bin / "calls");
  std::string first, second;
  std::getline(calls, first);
  std::getline(calls, second);
  EXPECT_NE(second.find("--dependency=afterany:100"), std::string::npos) << second;
  std::ifstream log(results / "merge.log");
  const std::string merge_log((std::istreambuf_iterator<char>(log)), {});
  EXPECT_NE(merge_log.find("12 copied from 3 databases"), std::string::npos) << merge_log;
  EXPECT_EQ(QueryValue(results / "results.sqlite",
                       std::string("SELECT COUNT(*) FROM ") + kTable + " WHERE status = 'converged'"),
            "12");
}

}  // namespace
}  // namespace sssp::sweep

namespace sssp::sweep {
namespace {

// A warm-started study in two shards merges into the rows of one warm run:
// every shard seeds from the same base state. A cold database of the same
// study is never merged into it.
TEST(Shards, WarmShardsMergeIntoTheOneProcessWarmRunAndNeverWithACold) {
  const auto dir = testing::ScratchDir();
  const std::string study = (SourceDir() / "studies" / "tw-isp-grid.json").string();
  const std::string warm = " --threads 1 --progress-seconds 0 --warm-start base";
  const auto one = dir / "one.sqlite";
  ASSERT_EQ(RunCommand(Sssp("study run " + study + " --db " + one.string() + warm)).exit_code, 0);
  std::string shards;
  for (int i = 1; i <= 2; ++i) {
    const auto db = dir / ("shard-" + std::to_string(i) + ".sqlite");
    const auto run = RunCommand(Sssp("study run " + study + " --shard " + std::to_string(i) +
                                     "/2 --db " + db.string() + warm));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    shards += " " + db.string();
  }
  const auto merged = dir / "merged.sqlite";
  const auto merge = RunCommand(Sssp("db merge " + merged.string() + shards));
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  EXPECT_EQ(QueryValue(merged, "SELECT warm_start FROM studies"), "base");
  const auto expected = testing::StoredRows(one, "study_tw_isp_grid");
  ASSERT_EQ(expected.size(), 16u);
  EXPECT_EQ(testing::StoredRows(merged, "study_tw_isp_grid"), expected);

  const auto cold = dir / "cold.sqlite";
  ASSERT_EQ(RunCommand(Sssp("study run " + study + " --shard 2/2 --db " + cold.string() +
                            " --threads 1 --progress-seconds 0"))
                .exit_code,
            0);
  const auto mixed = RunCommand(Sssp("db merge " + (dir / "mixed.sqlite").string() + " " +
                                     (dir / "shard-1.sqlite").string() + " " + cold.string()));
  EXPECT_NE(mixed.exit_code, 0) << mixed.output;
  EXPECT_NE(mixed.output.find("nothing was merged"), std::string::npos) << mixed.output;
}

}  // namespace
}  // namespace sssp::sweep
