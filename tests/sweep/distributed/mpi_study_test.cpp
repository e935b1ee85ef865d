// sssp-mpi end to end: a study on two and three MPI ranks stores the same
// numbers, bit for bit, as `sssp study run` on one thread, and resumes (an
// optimize study too: its rows and optimum); ranks
// that read different studies are refused; a worker killed mid-way loses
// nothing a rerun does not finish; SIGTERM to the ranks and SIGINT to mpirun
// commit what finished and leave the study "interrupted"; rank 0 keeps its
// lease while no result arrives; no rank expands the study.
#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/capped_optimize_study.h"
#include "tests/support/child_process.h"
#include "tests/support/stored_rows.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

using testing::RunCommand;
using testing::SourceDir;

// Rows of a query as text lines.
std::string Lines(sqlite3* handle, const std::string& sql) {
  std::string out;
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(handle, sql.c_str(), -1, &stmt, nullptr) == SQLITE_OK) {
    while (sqlite3_step(stmt) == SQLITE_ROW) {
      const unsigned char* text = sqlite3_column_text(stmt, 0);
      out += text ? reinterpret_cast<const char*>(text) : "NULL";
      out += '\n';
    }
  }
  sqlite3_finalize(stmt);
  return out;
}

// Every stored metric of the database's one study as text, %.17g, in a fixed order.
std::string AllMetrics(const std::filesystem::path& db) {
  sqlite3* handle = nullptr;
  std::string out;
  if (sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    std::string table = Lines(handle, "SELECT table_name FROM studies");
    if (!table.empty()) table.pop_back();
    std::string row = "identity";
    for (std::string columns = Lines(handle,
                                     "SELECT column_name FROM metric_columns ORDER BY"
                                     " position");
         !columns.empty();) {
      const size_t end = columns.find('\n');
      row += " || ' ' || printf('%.17g', \"" + columns.substr(0, end) + "\")";
      columns.erase(0, end + 1);
    }
    out = Lines(handle, "SELECT " + row + " FROM \"" + table + "\" ORDER BY identity");
  }
  sqlite3_close(handle);
  return out;
}

// Containers often run as root; Open MPI refuses that unless told.
constexpr const char* kAsRoot = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ";

std::string MpiRun(int ranks, const std::string& args) {
  return std::string(kAsRoot) + SSSP_MPIRUN + " --oversubscribe -n " + std::to_string(ranks) + " " +
         SSSP_MPI_CLI + " " + args + " 2>&1";
}

// The table of the database's one study.
std::string StudyTable(const std::filesystem::path& db) {
  return "\"" + testing::QueryValue(db, "SELECT table_name FROM studies") + "\"";
}

std::string Count(const std::filesystem::path& db, const std::string& where) {
  return testing::QueryValue(db, "SELECT COUNT(*) FROM " + StudyTable(db) + " WHERE " + where);
}

// Stored cases without their first metric (every converged case has it).
std::string StoredWithoutMetrics(const std::filesystem::path& db) {
  const std::string column =
      testing::QueryValue(db, "SELECT column_name FROM metric_columns ORDER BY position LIMIT 1");
  return Count(db, "status = 'converged' AND \"" + column + "\" IS NULL");
}

std::filesystem::path WriteSlowStudy(const std::filesystem::path& dir, const std::string& file,
                                     int count) {
  return testing::WriteSlowStudy(dir, file, count, "gtsm-mpi");
}

// Starts mpirun with `ranks` ranks of sssp-mpi on `study` and `db`.
pid_t SpawnMpi(int ranks, const std::filesystem::path& study, const std::filesystem::path& db,
               const std::filesystem::path& log) {
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  return testing::Spawn(
      {SSSP_MPIRUN, "--oversubscribe", "-n", std::to_string(ranks), SSSP_MPI_CLI, study.string(),
       "--db", db.string(), "--threads", "1", "--chunk", "2", "--progress-seconds", "0"},
      log);
}

// The process of MPI rank `rank` started by mpirun `mpirun`; -1 when none.
pid_t RankProcess(pid_t mpirun, int rank) {
  for (pid_t child : testing::ChildrenOf(mpirun)) {
    if (testing::EnvironmentOf(child, "OMPI_COMM_WORLD_RANK") == std::to_string(rank)) return child;
  }
  return -1;
}

std::string Log(const std::filesystem::path& log) {
  std::ifstream in(log);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

TEST(MpiStudy, RanksStoreTheNumbersOfOneThreadAndResume) {
  const auto dir = testing::ScratchDir();
  const std::string study = (SourceDir() / "studies" / "gtsm-pitch-sweep.json").string();
  const auto local = dir / "local.sqlite", two = dir / "two.sqlite", three = dir / "three.sqlite";
  const auto run_local = RunCommand(testing::CliPath().string() + " study run " + study + " --db " +
                                    local.string() + " --threads 1 2>&1");
  ASSERT_EQ(run_local.exit_code, 0) << run_local.output;
  const auto run_two = RunCommand(MpiRun(2, study + " --db " + two.string() + " --threads 2"));
  ASSERT_EQ(run_two.exit_code, 0) << run_two.output;
  EXPECT_NE(run_two.output.find("15 cases, 15 to run"), std::string::npos) << run_two.output;
  const auto run_three =
      RunCommand(MpiRun(3, study + " --db " + three.string() + " --threads 1 --chunk 2"));
  ASSERT_EQ(run_three.exit_code, 0) << run_three.output;
  const std::string expected = AllMetrics(local);
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(AllMetrics(two), expected);
  EXPECT_EQ(AllMetrics(three), expected);
  // Rerun: everything is stored, nothing is evaluated again.
  const auto again = RunCommand(MpiRun(2, study + " --db " + two.string()));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("15 cases, 0 to run"), std::string::npos) << again.output;
  EXPECT_EQ(AllMetrics(two), expected);
}

// --warm-start base on the ranks: each evaluating rank seeds from the base
// itself, so two ranks store the numbers of one warm thread.
TEST(MpiStudy, WarmStartedRanksStoreTheNumbersOfOneWarmThread) {
  const auto dir = testing::ScratchDir();
  const std::string study = (SourceDir() / "studies" / "tw-isp-grid.json").string();
  const auto local = dir / "local.sqlite", three = dir / "three.sqlite";
  const auto run_local = RunCommand(testing::CliPath().string() + " study run " + study + " --db " +
                                    local.string() + " --threads 1 --warm-start base 2>&1");
  ASSERT_EQ(run_local.exit_code, 0) << run_local.output;
  const auto run_three = RunCommand(
      MpiRun(3, study + " --db " + three.string() + " --threads 1 --chunk 2 --warm-start base"));
  ASSERT_EQ(run_three.exit_code, 0) << run_three.output;
  const std::string expected = AllMetrics(local);
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(AllMetrics(three), expected);
  EXPECT_EQ(testing::QueryValue(three, "SELECT warm_start FROM studies"), "base");
  // A cold rerun into the warm database is refused.
  const auto cold = RunCommand(MpiRun(2, study + " --db " + three.string()));
  EXPECT_EQ(cold.exit_code, 2) << cold.output;
}

TEST(MpiStudy, OneRankIsAUsageErrorAndABadStudyIsBadInput) {
  const auto dir = testing::ScratchDir();
  const std::string study = (SourceDir() / "studies" / "gtsm-pitch-sweep.json").string();
  const auto one = RunCommand(MpiRun(1, study + " --db " + (dir / "x.sqlite").string()));
  EXPECT_EQ(one.exit_code, 2) << one.output;
  EXPECT_NE(one.output.find("at least two ranks"), std::string::npos) << one.output;
  const auto bad = RunCommand(
      MpiRun(2, (dir / "missing.json").string() + " --db " + (dir / "y.sqlite").string()));
  EXPECT_EQ(bad.exit_code, 2) << bad.output;
}

// Every row of `table` but wall_s, in case_index order, REAL values as their
// bits, with the columns of `reference`'s table in its order (a merged table
// may have added its metric columns in another order).
std::vector<std::vector<std::string>> RowsAsIn(const std::filesystem::path& db,
                                               const std::filesystem::path& reference,
                                               const std::string& table) {
  const std::vector<std::string> columns = testing::ComparedColumns(reference, table);
  EXPECT_EQ(testing::ComparedColumns(db, table).size(), columns.size());
  std::string sql = "SELECT ";
  for (size_t i = 0; i < columns.size(); ++i) sql += (i ? ", \"" : "\"") + columns[i] + "\"";
  sql += " FROM \"" + table + "\" ORDER BY case_index";
  sqlite3* handle = nullptr;
  std::vector<std::vector<std::string>> rows;
  if (sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    std::string error;
    rows = testing::RowsOf(handle, sql, &error);
    EXPECT_TRUE(error.empty()) << error;
  }
  sqlite3_close(handle);
  return rows;
}

// An optimize study's starts are the work: on 2 and 3 ranks (1 and 2
// workers, start s on rank 1 + s mod workers) it stores every row and the
// optimum of one `sssp study run`, bit for bit; run again it evaluates
// nothing; over a database that holds some starts' evaluations (a merged
// shard), the worker of those starts replays them and evaluates nothing.
TEST(MpiStudy, AnOptimizeStudyOnTwoAndThreeRanksStoresTheRowsAndOptimumOfOneStudyRun) {
  const auto dir = testing::ScratchDir();
  const auto study = testing::WriteCappedOptimizeStudy(dir);
  const auto whole = dir / "whole.sqlite";
  const testing::CommandResult one =
      testing::Sssp("study run " + study.string() + " --db " + whole.string());
  ASSERT_EQ(one.exit_code, 0) << one.output;
  const auto rows = RowsAsIn(whole, whole, "study_capped");
  ASSERT_GT(rows.size(), 100u);
  for (int ranks : {2, 3}) {
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    const auto db = dir / ("ranks" + std::to_string(ranks) + ".sqlite");
    const auto run = RunCommand(MpiRun(
        ranks, study.string() + " --db " + db.string() + " --threads 1 --progress-seconds 0"));
    ASSERT_EQ(run.exit_code, 0) << run.output;
    EXPECT_NE(run.output.find("rank " + std::to_string(ranks - 1) + ": start"), std::string::npos)
        << run.output;
    EXPECT_NE(run.output.find("optimum (start "), std::string::npos) << run.output;
    EXPECT_EQ(RowsAsIn(db, whole, "study_capped"), rows);
    EXPECT_EQ(testing::ResultWithoutCounts(db), testing::ResultWithoutCounts(whole));
    EXPECT_FALSE(testing::ResultWithoutCounts(db).empty());
    const auto again = RunCommand(MpiRun(
        ranks, study.string() + " --db " + db.string() + " --threads 1 --progress-seconds 0"));
    ASSERT_EQ(again.exit_code, 0) << again.output;
    EXPECT_NE(again.output.find(" 0 evaluated by this run"), std::string::npos) << again.output;
    const std::string starts = ranks == 2 ? "0, 1, 2, 3" : "0, 2";
    EXPECT_NE(again.output.find("rank 1: starts " + starts + ": 0 evaluated"), std::string::npos)
        << again.output;
  }
  // Shard 1 of 2 (starts 0 and 2) merged into a database: on 3 ranks, rank 1
  // runs those starts from the store and evaluates nothing.
  const auto shard = dir / "shard.sqlite", part = dir / "part.sqlite";
  ASSERT_EQ(
      testing::Sssp("study run " + study.string() + " --db " + shard.string() + " --shard 1/2")
          .exit_code,
      0);
  ASSERT_EQ(testing::Sssp("db merge " + part.string() + " " + shard.string()).exit_code, 4)
      << "shard 2 is absent";
  const auto resumed = RunCommand(
      MpiRun(3, study.string() + " --db " + part.string() + " --threads 1 --progress-seconds 0"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_NE(resumed.output.find("rank 1: starts 0, 2: 0 evaluated"), std::string::npos)
      << resumed.output;
  EXPECT_EQ(RowsAsIn(part, whole, "study_capped"), rows);
  EXPECT_EQ(testing::ResultWithoutCounts(part), testing::ResultWithoutCounts(whole));
}

TEST(MpiStudy, RanksThatReadDifferentStudiesAreRefusedBeforeAnythingIsStored) {
  const auto dir = testing::ScratchDir();
  const auto a = WriteSlowStudy(dir, "a.json", 6), b = WriteSlowStudy(dir, "b.json", 7);
  const auto db = dir / "d.sqlite";
  const std::string cli = SSSP_MPI_CLI;
  const auto run = RunCommand(std::string(kAsRoot) + SSSP_MPIRUN + " --oversubscribe -n 2 " + cli +
                              " " + a.string() + " --db " + db.string() + " : -n 1 " + cli + " " +
                              b.string() + " --db " + db.string() + " 2>&1");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("rank 2 on "), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("every rank must read the same study"), std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("rank 1 on "), std::string::npos) << run.output;
  EXPECT_FALSE(std::filesystem::exists(db)) << "the database was touched";
}

// A 3-rank run of a slow study, left running once 12 cases are committed,
// to be cut by a test.
struct CutRun {
  static constexpr int kCases = 300;
  std::filesystem::path dir = testing::ScratchDir();
  std::filesystem::path study = WriteSlowStudy(dir, "s.json", kCases);
  std::filesystem::path db = dir / "s.sqlite", log = dir / "s.log";
  pid_t mpirun = SpawnMpi(3, study, db, log);
  int status = 0;
  bool running = mpirun > 0 && testing::WaitUntilStored(mpirun, db, 12, &status);

  void Wait() { waitpid(mpirun, &status, 0); }
  std::string Output() const { return Log(log); }
  testing::CommandResult Rerun(int ranks) const {
    return RunCommand(MpiRun(
        ranks, study.string() + " --db " + db.string() + " --threads 1 --progress-seconds 0"));
  }
};

TEST(MpiStudy, AKilledWorkerLosesNothingAndARerunFinishesEveryCaseOnce) {
  CutRun run;
  ASSERT_TRUE(run.running) << "the run ended before a worker could be killed:\n" << run.Output();
  const pid_t worker = RankProcess(run.mpirun, 1);
  ASSERT_GT(worker, 0) << "no process of rank 1 under mpirun " << run.mpirun;
  kill(worker, SIGKILL);
  run.Wait();
  EXPECT_FALSE(WIFEXITED(run.status) && WEXITSTATUS(run.status) == 0) << run.Output();

  // The database is intact and holds what was committed, each case once.
  const auto& db = run.db;
  EXPECT_EQ(testing::QueryValue(db, "PRAGMA integrity_check"), "ok");
  EXPECT_EQ(Count(db, "1"), std::to_string(CutRun::kCases));
  const int before = std::stoi(Count(db, "status != 'pending'"));
  EXPECT_GE(before, 12);
  EXPECT_LT(before, CutRun::kCases);
  const std::string stamp_before = testing::QueryValue(
      db, "SELECT group_concat(identity || wall_s, ',') FROM (SELECT identity, wall_s FROM " +
              StudyTable(db) + " WHERE status != 'pending' ORDER BY identity)");

  const auto rerun = run.Rerun(3);
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  const std::string rest = std::to_string(CutRun::kCases - before);
  EXPECT_NE(rerun.output.find(std::to_string(CutRun::kCases) + " cases, " + rest + " to run"),
            std::string::npos)
      << rerun.output;
  EXPECT_NE(rerun.output.find("stored " + rest + " cases"), std::string::npos) << rerun.output;
  EXPECT_EQ(Count(db, "status = 'converged'"), std::to_string(CutRun::kCases));
  // One row per case (the table's keys), and none lacks its metrics.
  EXPECT_EQ(testing::QueryValue(db, "SELECT COUNT(DISTINCT identity) FROM " + StudyTable(db)),
            std::to_string(CutRun::kCases));
  EXPECT_EQ(StoredWithoutMetrics(db), "0");
  EXPECT_EQ(testing::QueryValue(db, "SELECT status FROM studies"), "complete");
  // What was committed before the kill is kept as it was, not evaluated again.
  EXPECT_EQ(Count(db, "instr('" + stamp_before + "', identity || wall_s) > 0"),
            std::to_string(before));
}

TEST(MpiStudy, SigtermToTheRanksCommitsWhatIsInFlightAndExitsFour) {
  CutRun run;
  ASSERT_TRUE(run.running) << run.Output();
  // As a batch system stops a job: every rank is signalled.
  for (pid_t rank : testing::ChildrenOf(run.mpirun)) kill(rank, SIGTERM);
  run.Wait();
  ASSERT_TRUE(WIFEXITED(run.status)) << run.Output();
  EXPECT_EQ(WEXITSTATUS(run.status), 4) << run.Output();
  EXPECT_NE(run.Output().find("run again to resume"), std::string::npos) << run.Output();
  EXPECT_EQ(testing::QueryValue(run.db, "SELECT status FROM studies"), "interrupted");
  const int stored = std::stoi(Count(run.db, "status != 'pending'"));
  EXPECT_LT(stored, CutRun::kCases);
  // Nothing handed out was dropped: every case rank 0 stored has its metrics.
  EXPECT_EQ(StoredWithoutMetrics(run.db), "0");
  EXPECT_EQ(Count(run.db, "status = 'converged'"), std::to_string(stored));
  const auto rerun = run.Rerun(2);
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_EQ(Count(run.db, "status = 'converged'"), std::to_string(CutRun::kCases));
  EXPECT_EQ(testing::QueryValue(run.db, "SELECT status FROM studies"), "complete");
}

TEST(MpiStudy, SigintToMpirunLeavesTheStudyInterruptedNotRunning) {
  CutRun run;
  ASSERT_TRUE(run.running) << run.Output();
  // mpirun answers SIGINT itself: SIGTERM to every rank, SIGKILL a second
  // later, and exit 1 whatever the ranks return (docs/sweep.md §MPI).
  kill(run.mpirun, SIGINT);
  run.Wait();
  EXPECT_EQ(testing::QueryValue(run.db, "PRAGMA integrity_check"), "ok");
  // Interrupted, or complete where every case was in before the signal landed.
  EXPECT_EQ(testing::QueryValue(run.db, "SELECT status FROM studies"),
            Count(run.db, "status = 'pending'") == "0" ? "complete" : "interrupted")
      << run.Output();
  const auto rerun = run.Rerun(2);
  ASSERT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_EQ(Count(run.db, "status = 'converged'"), std::to_string(CutRun::kCases));
}

// --rerun with nothing to redo says so, as `sssp study run` does.
TEST(MpiStudy, ARerunWithNothingToRedoSaysSoAsStudyRunDoes) {
  const auto dir = testing::ScratchDir();
  const std::string study = (SourceDir() / "studies" / "gtsm-pitch-sweep.json").string();
  const auto db = dir / "d.sqlite";
  const auto first = RunCommand(MpiRun(2, study + " --db " + db.string() + " --threads 1"));
  ASSERT_EQ(first.exit_code, 0) << first.output;
  const auto again = RunCommand(MpiRun(2, study + " --db " + db.string() + " --threads 1 --rerun"));
  ASSERT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find(study + ": note: --rerun: every stored case of study "
                                      "'gtsm_pitch_sweep' was evaluated by this engine already"),
            std::string::npos)
      << again.output;
  EXPECT_NE(again.output.find("15 cases, 0 to run"), std::string::npos) << again.output;
}

// The workers are sent each case's variable values; no rank expands the
// study. Ten million cases (the most a study may have) expanded on a rank, as
// sssp-mpi once did before anything else, take tens of GB, and the job under a
// 4 GiB address space would end in an allocation failure: here the ranks read
// the study and the job ends at once with the database's own error.
TEST(MpiStudy, NoRankExpandsTheStudy) {
  const auto dir = testing::ScratchDir();
  const auto study = testing::WriteSlowStudy(dir, "huge.json", 10'000'000, "huge");
  const auto db = dir / "no-such-folder" / "d.sqlite";
  const auto run = RunCommand(testing::AddressSpaceLimit(4096) +
                              MpiRun(3, study.string() + " --db " + db.string() + " --threads 1"));
  EXPECT_EQ(run.exit_code, 5) << run.output;
  EXPECT_NE(run.output.find(db.string() + ": error: "), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("bad_alloc"), std::string::npos) << run.output;
}

// Rank 0 renews its lease on a timer, not only when it commits: with every
// worker stopped (long cases, a stalled node) nothing is committed, yet the
// heartbeat moves, so no other run takes the cases over after 120 s.
TEST(MpiStudy, RankZeroKeepsItsLeaseWhileNoResultArrives) {
  CutRun run;
  ASSERT_TRUE(run.running) << run.Output();
  const pid_t workers[] = {RankProcess(run.mpirun, 1), RankProcess(run.mpirun, 2)};
  for (pid_t worker : workers) ASSERT_GT(worker, 0) << run.Output();
  for (pid_t worker : workers) kill(worker, SIGSTOP);
  // What was sent before the stop lands and is committed; then nothing does.
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const std::string stored = Count(run.db, "status != 'pending'");
  const std::string heartbeat_sql = "SELECT printf('%.6f', heartbeat_s) FROM writers";
  const double beat_before = std::stod(testing::QueryValue(run.db, heartbeat_sql));
  // The lease is 120 s and renewed every 10 s: it must move well before 120 s.
  double beat_now = beat_before;
  for (int i = 0; i < 200 && beat_now <= beat_before; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    beat_now = std::stod(testing::QueryValue(run.db, heartbeat_sql));
  }
  const std::string stored_now = Count(run.db, "status != 'pending'");
  for (pid_t worker : workers) kill(worker, SIGCONT);
  run.Wait();
  EXPECT_GT(beat_now, beat_before) << "no heartbeat while no result arrived";
  EXPECT_EQ(stored_now, stored) << "a result arrived from a stopped worker";
  ASSERT_TRUE(WIFEXITED(run.status)) << run.Output();
  EXPECT_EQ(WEXITSTATUS(run.status), 0) << run.Output();
  EXPECT_EQ(Count(run.db, "status = 'converged'"), std::to_string(CutRun::kCases));
}

}  // namespace
}  // namespace sssp::sweep
