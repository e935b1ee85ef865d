// Signals, child processes and scratch files: a broken pipe and a hang-up
// stop a study as Ctrl-C does, `report --figures` leaves no browser running
// and no profile behind, and `check` keeps its scratch database where no one
// else can plant one. Each test is the reproduction of a defect.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <thread>

#include "tests/support/child_process.h"
#include "tests/support/test_paths.h"

namespace sssp {
namespace {

using testing::CliPath;
using testing::CommandResult;
using testing::QueryValue;
using testing::RunCommand;
using testing::ScratchDir;
using testing::SourceDir;

std::string Study(const std::string& name) { return (SourceDir() / "studies" / name).string(); }

// Waits for `pid` to exit (a generous bound, so that a defect that leaves it
// running fails the test rather than hanging it); its wait status, or -1.
int WaitForExit(pid_t pid, std::chrono::seconds bound = std::chrono::seconds(300)) {
  const auto give_up = std::chrono::steady_clock::now() + bound;
  int status = 0;
  while (std::chrono::steady_clock::now() < give_up) {
    if (waitpid(pid, &status, WNOHANG) == pid) return status;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  return -1;
}

// True while `pid` exists and is not a zombie.
bool Running(pid_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const size_t close = text.rfind(')');
  return close != std::string::npos && close + 2 < text.size() && text[close + 2] != 'Z';
}

// `sssp study run ... 2>&1 | head -1` died of SIGPIPE at the next progress
// line (exit 141), the study left `running`.
TEST(Signals, ABrokenPipeStopsAStudyAsAnInterruptDoes) {
  const auto dir = ScratchDir();
  // Long enough (tens of seconds) that the progress line after one second
  // finds the pipe closed.
  const auto study = testing::WriteSlowStudy(dir, "slow.json", 50000, "piped");
  const auto db = dir / "r.sqlite";
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, fds[1], 2);
  posix_spawn_file_actions_addclose(&actions, fds[0]);
  std::vector<std::string> args = {
      CliPath().string(), "study",     "run", study.string(),       "--db",
      db.string(),        "--threads", "2",   "--progress-seconds", "1"};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  ASSERT_EQ(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ), 0);
  posix_spawn_file_actions_destroy(&actions);
  close(fds[1]);
  // `head -1`: read the first line, then go away.
  char c = 0;
  while (read(fds[0], &c, 1) == 1 && c != '\n') {
  }
  close(fds[0]);
  const int status = WaitForExit(pid);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal "
                                 << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 4);
  EXPECT_EQ(QueryValue(db, "SELECT status FROM studies WHERE name = 'piped'"), "interrupted");
  EXPECT_EQ(QueryValue(db, "SELECT COUNT(*) FROM study_piped WHERE claim IS NOT NULL"), "0");
}

// SIGHUP (the terminal closed) killed the study at once (exit 129), uncommitted
// cases lost and the study left `running`.
TEST(Signals, AHangUpStopsAStudyAsAnInterruptDoes) {
  const auto dir = ScratchDir();
  const auto study = testing::WriteSlowStudy(dir, "slow.json", 400, "hung_up");
  const auto db = dir / "r.sqlite";
  const pid_t pid = testing::Spawn(
      {CliPath().string(), "study", "run", study.string(), "--db", db.string(), "--threads", "2"},
      dir / "log.txt");
  ASSERT_GT(pid, 0);
  int status = 0;
  ASSERT_TRUE(testing::WaitUntilStored(pid, db, 1, &status)) << "the study ended first";
  kill(pid, SIGHUP);
  status = WaitForExit(pid);
  ASSERT_TRUE(WIFEXITED(status)) << "ended by signal "
                                 << (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
  EXPECT_EQ(WEXITSTATUS(status), 4);
  EXPECT_EQ(QueryValue(db, "SELECT status FROM studies WHERE name = 'hung_up'"), "interrupted");
}

// `report --figures` stopped by SIGINT left the browser's processes running
// (seen 34 s later) and its profile, at a predictable name, behind.
TEST(Signals, AnInterruptedReportLeavesNoBrowserAndNoProfile) {
  const auto dir = ScratchDir();
  const auto db = dir / "r.sqlite";
  const CommandResult ran = RunCommand(CliPath().string() + " study run " +
                                       Study("payload-sweep.json") + " --db " + db.string());
  ASSERT_EQ(ran.exit_code, 0) << ran.output;
  // A stand-in for the browser: it notes its profile folder, starts a helper
  // process as Chromium does, and waits for it.
  const auto browser = dir / "browser.sh";
  std::ofstream(browser) << "#!/bin/sh\n"
                            "for a in \"$@\"; do case \"$a\" in --user-data-dir=*) echo "
                            "\"${a#--user-data-dir=}\" > '"
                         << (dir / "profile").string()
                         << ".tmp';; esac; done\n"
                            "sleep 300 &\n"
                            "echo $! > '"
                         << (dir / "helper").string()
                         << ".tmp'\n"
                            "mv '"
                         << (dir / "profile").string() << ".tmp' '" << (dir / "profile").string()
                         << "'\nmv '" << (dir / "helper").string() << ".tmp' '"
                         << (dir / "helper").string() << "'\nwait\n";
  std::filesystem::permissions(browser, std::filesystem::perms::owner_all);
  const auto tmp = dir / "tmp";
  std::filesystem::create_directory(tmp);
  setenv("SSSP_CHROMIUM", browser.c_str(), 1);
  setenv("TMPDIR", tmp.c_str(), 1);
  const pid_t pid =
      testing::Spawn({CliPath().string(), "report", "--db", db.string(), "-o",
                      (dir / "r.html").string(), "--figures", (dir / "figures").string()},
                     dir / "log.txt");
  unsetenv("SSSP_CHROMIUM");
  unsetenv("TMPDIR");
  ASSERT_GT(pid, 0);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (!std::filesystem::exists(dir / "helper") && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(std::filesystem::exists(dir / "helper")) << "the browser never started";
  pid_t helper = 0;
  std::ifstream(dir / "helper") >> helper;
  std::string profile;
  std::ifstream(dir / "profile") >> profile;
  ASSERT_GT(helper, 0);
  // The profile is a fresh folder of mkdtemp's, private to its owner.
  struct stat info {};
  ASSERT_EQ(stat(profile.c_str(), &info), 0) << profile;
  EXPECT_TRUE(S_ISDIR(info.st_mode));
  EXPECT_EQ(info.st_mode & 0777, 0700u);
  EXPECT_EQ(std::filesystem::path(profile).parent_path(), tmp);
  kill(pid, SIGINT);
  const int status = WaitForExit(pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 4);
  const auto helper_gone = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (Running(helper) && std::chrono::steady_clock::now() < helper_gone)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_FALSE(Running(helper)) << "the browser's helper " << helper << " outlived the report";
  if (Running(helper)) kill(helper, SIGKILL);
  EXPECT_FALSE(std::filesystem::exists(profile)) << profile << " was left behind";
}

// Without --db, check used /tmp/sssp-check-<pid>.sqlite and ignored a failure
// to remove what was there: a file or link planted for the next pids was used.
TEST(Signals, CheckKeepsItsScratchDatabaseWhereNoOneCanPlantOne) {
  const auto dir = ScratchDir();
  const auto tmp = dir / "tmp";
  std::filesystem::create_directory(tmp);
  // Plant, for the next few hundred pids, what the old name would have used:
  // a folder that cannot be removed (it is not empty).
  pid_t last = 0;
  std::ifstream("/proc/sys/kernel/ns_last_pid") >> last;
  ASSERT_GT(last, 0);
  for (pid_t p = last + 1; p <= last + 400; ++p) {
    const auto planted = tmp / ("sssp-check-" + std::to_string(p) + ".sqlite");
    std::filesystem::create_directory(planted);
    std::ofstream(planted / "planted") << "forged\n";
  }
  const CommandResult r = RunCommand("TMPDIR=" + tmp.string() + " " + CliPath().string() +
                                     " check " + Study("ci-sensitivity.json") + " --expect " +
                                     Study("ci-sensitivity.expect.json") + " --threads 2");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  // Nothing of the check's is left, and everything planted is as it was.
  int entries = 0;
  for (const auto& entry : std::filesystem::directory_iterator(tmp)) {
    ++entries;
    EXPECT_TRUE(std::filesystem::exists(entry.path() / "planted")) << entry.path();
  }
  EXPECT_EQ(entries, 400);
}

// check ran the whole study before noticing that the expectations are for
// another study.
TEST(Signals, CheckRefusesExpectationsOfAnotherStudyBeforeRunning) {
  const auto dir = ScratchDir();
  const auto expect = dir / "other.expect.json";
  std::ofstream(expect) << R"j({"study": "another_study", "expectations": [
      {"kind": "metric", "metric": "glow_lb", "expected": 1, "rel": 0.1}]})j";
  const auto db = dir / "r.sqlite";
  const CommandResult r = RunCommand(CliPath().string() + " check " + Study("ci-sensitivity.json") +
                                     " --expect " + expect.string() + " --db " + db.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("the expectations are for study 'another_study'"), std::string::npos)
      << r.output;
  EXPECT_FALSE(std::filesystem::exists(db)) << "the study ran (or was registered) first";
}

}  // namespace
}  // namespace sssp
