// `sssp study` end to end: run, status, resume, a changed study, a run killed
// with SIGKILL and one stopped with SIGINT, each finished by a rerun with
// every case stored exactly once.
#include <fcntl.h>
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <map>
#include <thread>

#include "tests/support/child_process.h"
#include "tests/support/test_paths.h"

extern char** environ;

namespace sssp::sweep {
namespace {

using testing::CliPath;
using testing::RunCommand;
using testing::SourceDir;

std::string Deck() {
  return (SourceDir() / "studies" / "decks" / "gtsm-single-stage.deck").string();
}

std::filesystem::path WriteStudy(const std::filesystem::path& dir, int count,
                                 const std::string& extra = "") {
  const auto path = dir / "study.json";
  std::ofstream(path) << R"j({"name": "gtsm-cli", "base": ")j" << Deck()
                      << R"j(", "mode": "trajectory",)j" << extra
                      << R"j( "variables": [{"name": "rate", "parameter": "trajectory.PSIDT(2)",
      "range": {"from": 0.3, "to": 0.7, "count": )j"
                      << count << R"j(}}], "design": {"type": "grid"}})j";
  return path;
}

// A single value from a query on its own read-only connection; "" on any error.
constexpr auto Query = &testing::QueryValue;

std::string Sssp(const std::string& args) { return CliPath().string() + " " + args + " 2>&1"; }

TEST(StudyCli, RunStatusResume) {
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudy(dir, 12);
  const auto db = dir / "r.sqlite";
  auto run =
      RunCommand(Sssp("study run " + study.string() + " --db " + db.string() + " --threads 2"));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("12 cases, 0 already stored, 12 to run"), std::string::npos)
      << run.output;
  EXPECT_EQ(Query(db, "SELECT COUNT(*) FROM study_gtsm_cli WHERE status = 'converged'"), "12");

  auto status = RunCommand(Sssp("study status --db " + db.string()));
  EXPECT_EQ(status.exit_code, 0) << status.output;
  EXPECT_NE(status.output.find("cases 12: 12 converged, 0 failed, 0 pending"), std::string::npos)
      << status.output;
  EXPECT_NE(status.output.find("\"trajectory.PSIDT(2)\""), std::string::npos) << status.output;

  auto again = RunCommand(Sssp("study run " + study.string() + " --db " + db.string()));
  EXPECT_EQ(again.exit_code, 0) << again.output;
  EXPECT_NE(again.output.find("12 already stored, 0 to run"), std::string::npos) << again.output;

  // A changed study under the same name: refused, then extended.
  const auto changed = WriteStudy(dir, 23);  // 0.3..0.7 in 23 points holds the 12 of before
  auto refused = RunCommand(Sssp("study run " + changed.string() + " --db " + db.string()));
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find("--extend"), std::string::npos) << refused.output;
  auto extended =
      RunCommand(Sssp("study run " + changed.string() + " --db " + db.string() + " --extend"));
  EXPECT_EQ(extended.exit_code, 0) << extended.output;
  EXPECT_NE(extended.output.find("12 already stored, 11 to run (extended: 11 new)"),
            std::string::npos)
      << extended.output;
  EXPECT_EQ(Query(db, "SELECT COUNT(*) FROM study_gtsm_cli WHERE status = 'pending'"), "0");
}

TEST(StudyCli, ExitCodesForFailuresAndBadInput) {
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudy(dir, 4, R"j( "budget": {"max_integration_steps": 5},)j");
  const auto db = dir / "f.sqlite";
  auto run = RunCommand(Sssp("study run " + study.string() + " --db " + db.string()));
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_NE(run.output.find("failed budget_exceeded: 4"), std::string::npos) << run.output;
  auto status = RunCommand(Sssp("study status --db " + db.string() + " --study gtsm-cli"));
  EXPECT_NE(status.output.find("failed budget_exceeded: 4"), std::string::npos) << status.output;

  const auto bad = dir / "bad.json";
  std::ofstream(bad) << R"j({"name": "b", "base": ")j" << Deck()
                     << R"j(", "variables": [{"parameter": "trajectory.PSIDTT(2)",
        "values": [1]}],
                     "design": {"type": "grid"}})j";
  auto bad_run = RunCommand(Sssp("study run " + bad.string() + " --db " + db.string()));
  EXPECT_EQ(bad_run.exit_code, 2) << bad_run.output;
  EXPECT_NE(bad_run.output.find("bad.json:1:"), std::string::npos) << bad_run.output;
  EXPECT_NE(bad_run.output.find("/variables/0/parameter"), std::string::npos) << bad_run.output;
  EXPECT_NE(bad_run.output.find("PSIDT"), std::string::npos) << bad_run.output;
  EXPECT_EQ(RunCommand(Sssp("study run")).exit_code, 1);
}

// --warm-start base on a trajectory study: the base flies first, every case
// starts from its converged controls; the study says so, and a cold run of
// the same study into the same database is refused.
TEST(StudyCli, AWarmStartedStudySaysSoAndRefusesAColdResume) {
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudy(dir, 6);
  const auto db = dir / "w.sqlite";
  auto run = RunCommand(
      Sssp("study run " + study.string() + " --db " + db.string() + " --warm-start base"));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("(warm start: the base case first"), std::string::npos) << run.output;
  EXPECT_EQ(Query(db, "SELECT warm_start FROM studies"), "base");
  auto status = RunCommand(Sssp("study status --db " + db.string()));
  EXPECT_NE(status.output.find("warm start: every case started from the base case"),
            std::string::npos)
      << status.output;
  auto cold = RunCommand(Sssp("study run " + study.string() + " --db " + db.string()));
  EXPECT_EQ(cold.exit_code, 2) << cold.output;
  EXPECT_NE(cold.output.find("--warm-start base"), std::string::npos) << cold.output;
  auto warm_again = RunCommand(
      Sssp("study run " + study.string() + " --db " + db.string() + " --warm-start base"));
  EXPECT_EQ(warm_again.exit_code, 0) << warm_again.output;
  EXPECT_NE(warm_again.output.find("6 already stored, 0 to run"), std::string::npos)
      << warm_again.output;
  EXPECT_EQ(RunCommand(Sssp("study run " + study.string() + " --db " + db.string() +
                            " --warm-start neighbour"))
                .exit_code,
            1);
}

TEST(StudyCli, SynthesisStudiesConvergeAndAreStored) {
  const auto dir = testing::ScratchDir();
  const auto db = dir / "s.sqlite";
  auto run =
      RunCommand(Sssp("study run " + (SourceDir() / "studies" / "payload-sweep.json").string() +
                      " --db " + db.string()));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(Query(db, "SELECT COUNT(*) FROM study_payload_sweep WHERE status = 'converged'"), "7");
  // More payload, more liftoff weight: the view answers the trade directly.
  EXPECT_EQ(Query(db,
                  "SELECT COUNT(*) FROM study_payload_sweep a JOIN study_payload_sweep b "
                  "ON b.payload_lb > a.payload_lb WHERE b.glow_lb <= a.glow_lb"),
            "0");
}

// Starts `sssp ARGS...` as a child, its output to /dev/null. Returns its pid
// (0 when it could not start).
pid_t SpawnCli(std::vector<std::string> args) {
  const std::string cli = CliPath().string();
  args.insert(args.begin(), cli);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int spawned = posix_spawn(&pid, cli.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  EXPECT_EQ(spawned, 0);
  return spawned == 0 ? pid : 0;
}

// Starts `sssp study run` as a child; kills it with `signal_number` once the
// database shows at least `committed` stored cases. Returns the wait status.
int RunAndSignal(const std::filesystem::path& study, const std::filesystem::path& db, int committed,
                 int signal_number) {
  const pid_t pid =
      SpawnCli({"study", "run", study.string(), "--db", db.string(), "--threads", "2",
                "--commit-every", "10", "--commit-seconds", "0.02", "--progress-seconds", "0"});
  // A child that could not be started (SpawnCli has failed the test) is a
  // run that exited 127, never a wait on a database no one writes.
  constexpr int kNotStarted = 127 << 8;
  if (pid <= 0) return kNotStarted;
  int status = 0;
  while (true) {
    const pid_t waited = waitpid(pid, &status, WNOHANG);
    if (waited == pid) return status;  // finished before the signal
    if (waited < 0) {
      ADD_FAILURE() << "waitpid on the child failed: " << std::strerror(errno);
      return kNotStarted;
    }
    const std::string n = Query(db, "SELECT COUNT(*) FROM study_gtsm_cli WHERE status != 'pending'");
    if (!n.empty() && std::stoi(n) >= committed) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  kill(pid, signal_number);
  waitpid(pid, &status, 0);
  return status;
}

// Heavier cases (tight tolerances), so that the run lasts long enough to be cut.
std::string SlowCases() {
  return R"j( "fixed": {"trajectory.HMIN(1..4)": 0.0001, "trajectory.TOL3(1..4)": 0.00001,
             "trajectory.HTL3(1..4)": 0.000001, "trajectory.XOUT(1..4)": 1000},)j";
}

TEST(StudyCli, AKilledRunResumesWithEveryCaseExactlyOnce) {
  constexpr int kCases = 1500;
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudy(dir, kCases, SlowCases());
  const auto db = dir / "k.sqlite";
  const int status = RunAndSignal(study, db, 50, SIGKILL);
  ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL)
      << "the run finished before it could be killed";
  const int before = std::stoi(Query(db, "SELECT COUNT(*) FROM study_gtsm_cli WHERE status != 'pending'"));
  EXPECT_GE(before, 50);
  EXPECT_LT(before, kCases);
  const std::string stamp_before =
      Query(db,
            "SELECT group_concat(identity || wall_s, ',') FROM (SELECT identity, wall_s "
            "FROM study_gtsm_cli WHERE status != 'pending' ORDER BY identity)");

  auto rerun = RunCommand(Sssp("study run " + study.string() + " --db " + db.string()));
  EXPECT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_NE(rerun.output.find(std::to_string(before) + " already stored"), std::string::npos)
      << rerun.output;
  EXPECT_EQ(Query(db, "SELECT COUNT(*) FROM study_gtsm_cli"), std::to_string(kCases));
  EXPECT_EQ(Query(db, "SELECT COUNT(DISTINCT identity) FROM study_gtsm_cli WHERE status ="
                      " 'converged' AND final_time_s IS NOT NULL"),
            std::to_string(kCases));
  // What was committed before the kill is kept as it was (its measured wall
  // time too), not evaluated again.
  EXPECT_EQ(Query(db, "SELECT COUNT(*) FROM study_gtsm_cli WHERE instr(" + std::string("'") +
                          stamp_before + "', identity || wall_s) > 0"),
            std::to_string(before));
}

TEST(StudyCli, AnInterruptedRunCommitsAndSaysSo) {
  constexpr int kCases = 1500;
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudy(dir, kCases, SlowCases());
  const auto db = dir / "i.sqlite";
  const int status = RunAndSignal(study, db, 30, SIGINT);
  ASSERT_TRUE(WIFEXITED(status)) << "the run did not exit by itself after SIGINT";
  EXPECT_EQ(WEXITSTATUS(status), 4);
  EXPECT_EQ(Query(db, "SELECT status FROM studies"), "interrupted");
  const int stored = std::stoi(Query(db, "SELECT COUNT(*) FROM study_gtsm_cli WHERE status != 'pending'"));
  EXPECT_LT(stored, kCases);
  auto rerun = RunCommand(Sssp("study run " + study.string() + " --db " + db.string()));
  EXPECT_EQ(rerun.exit_code, 0) << rerun.output;
  EXPECT_EQ(Query(db, "SELECT COUNT(*) FROM study_gtsm_cli WHERE status = 'converged'"),
            std::to_string(kCases));
  EXPECT_EQ(Query(db, "SELECT status FROM studies"), "complete");
}

// Whether `pid` catches `signal_number` (its handler is installed), from
// /proc/PID/status.
bool Catches(pid_t pid, int signal_number) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("SigCgt:", 0) == 0) {
      return (std::stoull(line.substr(7), nullptr, 16) >> (signal_number - 1)) & 1u;
    }
  }
  return false;
}

// D10: a signal while the study was read, expanded or registered took the
// default action (exit 130 or 143). Handled from the first instruction of
// main, it gives 4 whenever it lands, and the study is never left running.
TEST(StudyCli, ASignalAtAnyMomentExitsFourAndNeverLeavesTheStudyRunning) {
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudy(dir, 4800);
  for (int signal_number : {SIGINT, SIGTERM}) {
    for (int delay_ms : {0, 20, 300}) {
      SCOPED_TRACE("signal " + std::to_string(signal_number) + " " + std::to_string(delay_ms) +
                   " ms after the handler is in");
      const auto db =
          dir / ("s" + std::to_string(signal_number) + "-" + std::to_string(delay_ms) + ".sqlite");
      const pid_t pid = SpawnCli({"study", "run", study.string(), "--db", db.string()});
      ASSERT_NE(pid, 0);
      int status = 0;
      bool finished = false;
      while (!Catches(pid, signal_number)) {
        if (waitpid(pid, &status, WNOHANG) == pid) {
          finished = true;
          break;
        }
        std::this_thread::sleep_for(std::chrono::microseconds(200));
      }
      ASSERT_FALSE(finished) << "exited before it handled the signal, wait status " << status;
      std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
      kill(pid, signal_number);
      waitpid(pid, &status, 0);
      ASSERT_TRUE(WIFEXITED(status)) << "killed by signal " << WTERMSIG(status);
      EXPECT_EQ(WEXITSTATUS(status), 4);
      EXPECT_NE(Query(db, "SELECT status FROM studies"), "running");
    }
  }
}

// The number after `word` in a run's output ("evaluated 123 in ...").
long NumberAfter(const std::string& output, const std::string& word) {
  const size_t at = output.find(word);
  return at == std::string::npos ? -1 : std::stol(output.substr(at + word.size()));
}

TEST(StudyCli, TwoRunsOnOneStudySplitTheWork) {
  constexpr int kCases = 600;
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudy(dir, kCases, SlowCases());
  const auto db = dir / "two.sqlite";
  const std::string one = Sssp("study run " + study.string() + " --db " + db.string() +
                               " --threads 1 --commit-every 5 --progress-seconds 0");
  testing::CommandResult a, b;
  std::thread first([&] { a = RunCommand(one); });
  std::thread second([&] { b = RunCommand(one); });
  first.join();
  second.join();
  ASSERT_EQ(a.exit_code, 0) << a.output;
  ASSERT_EQ(b.exit_code, 0) << b.output;
  const long done_a = NumberAfter(a.output, "evaluated "), done_b = NumberAfter(b.output, "evaluated ");
  EXPECT_EQ(done_a + done_b, kCases) << a.output << b.output;
  EXPECT_GT(done_a, 0) << a.output;
  EXPECT_GT(done_b, 0) << b.output;
  // No case was evaluated by both: none found its outcome stored already.
  EXPECT_EQ(a.output.find("stored first by another run"), std::string::npos) << a.output;
  EXPECT_EQ(b.output.find("stored first by another run"), std::string::npos) << b.output;
  EXPECT_EQ(Query(db, "SELECT COUNT(*) FROM study_gtsm_cli WHERE status = 'converged'"),
            std::to_string(kCases));
  EXPECT_EQ(Query(db, "SELECT status FROM studies"), "complete");
}

TEST(StudyCli, AWalDatabaseInAReadOnlyPlaceCanBeRead) {
  const auto dir = testing::ScratchDir() / "ro";
  std::filesystem::create_directories(dir);
  const auto study = WriteStudy(dir, 3);
  const auto db = dir / "ro.sqlite";
  ASSERT_EQ(RunCommand(Sssp("study run " + study.string() + " --db " + db.string())).exit_code, 0);
  ASSERT_FALSE(std::filesystem::exists(db.string() + "-shm"));  // a clean close leaves none
  // A private mount namespace where the directory is a read-only bind mount:
  // no -shm can be made beside the WAL database.
  const std::string d = dir.string();
  const std::string script = "mount --bind " + d + " " + d + " && mount -o remount,ro,bind " + d +
                             " " + d + " && ! touch " + d + "/probe 2>/dev/null && " +
                             CliPath().string() + " study status --db " + db.string() + " && " +
                             CliPath().string() + " export --db " + db.string() + " --format jsonl";
  const auto result = RunCommand("unshare -rm sh -c '" + script + "' 2>&1");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("read-only place"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("cases 3: 3 converged"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("\"case_index\":2"), std::string::npos) << result.output;
}

// The store says what opening a database did and the command prints it: a
// schema 1 database read by `sssp study status` is converted, noted once.
TEST(StudyCli, TheConversionOfASchema1DatabaseIsNotedByTheCommandOnce) {
  const auto dir = testing::ScratchDir();
  const auto db = dir / "old.sqlite";
  std::filesystem::copy_file(testing::DataFile("store/schema1.sqlite"), db);
  const auto first = RunCommand(Sssp("study status --db " + db.string()));
  EXPECT_EQ(first.exit_code, 0) << first.output;
  EXPECT_NE(first.output.find("note: " + db.string() + ": converted from results schema 1 to 3"
                              "; the original is kept as " + db.string() + ".schema1.bak"),
            std::string::npos)
      << first.output;
  const auto second = RunCommand(Sssp("study status --db " + db.string()));
  EXPECT_EQ(second.exit_code, 0) << second.output;
  EXPECT_EQ(second.output.find("converted"), std::string::npos) << second.output;
}

}  // namespace
}  // namespace sssp::sweep
