#include "tests/support/child_process.h"

#include <fcntl.h>
#include <spawn.h>
#include <sqlite3.h>
#include <sys/wait.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <sstream>
#include <thread>

#include "tests/support/test_paths.h"

extern char** environ;

namespace sssp::testing {

std::string QueryValue(const std::filesystem::path& db, const std::string& sql) {
  sqlite3* handle = nullptr;
  std::string out;
  if (sqlite3_open_v2(db.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr) == SQLITE_OK) {
    sqlite3_busy_timeout(handle, 5000);
    sqlite3_stmt* stmt = nullptr;
    if (sqlite3_prepare_v2(handle, sql.c_str(), -1, &stmt, nullptr) == SQLITE_OK &&
        sqlite3_step(stmt) == SQLITE_ROW && sqlite3_column_text(stmt, 0)) {
      out = reinterpret_cast<const char*>(sqlite3_column_text(stmt, 0));
    }
    sqlite3_finalize(stmt);
  }
  sqlite3_close(handle);
  return out;
}

pid_t Spawn(const std::vector<std::string>& argv, const std::filesystem::path& log) {
  std::vector<std::string> args = argv;
  std::vector<char*> pointers;
  for (std::string& a : args) pointers.push_back(a.data());
  pointers.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  if (posix_spawn(&pid, args[0].c_str(), &actions, nullptr, pointers.data(), environ) != 0)
    pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

bool WaitUntilStored(pid_t pid, const std::filesystem::path& db, int stored, int* status) {
  while (true) {
    if (waitpid(pid, status, WNOHANG) == pid) return false;
    // The study's table is named on its row from the moment it is registered.
    const std::string table = QueryValue(db, "SELECT table_name FROM studies LIMIT 1");
    const std::string n =
        table.empty()
            ? ""
            : QueryValue(db, "SELECT COUNT(*) FROM \"" + table + "\" WHERE status != 'pending'");
    if (!n.empty() && std::stoi(n) >= stored) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
}

std::vector<pid_t> ChildrenOf(pid_t parent) {
  std::vector<pid_t> out;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    const std::string name = entry.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(entry.path() / "stat");
    std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
    // pid (comm) state ppid ...: the command may hold spaces, so read after ')'.
    const size_t close = text.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(text.substr(close + 1));
    std::string state;
    pid_t ppid = 0;
    if (rest >> state >> ppid && ppid == parent) out.push_back(std::stoi(name));
  }
  return out;
}

std::string EnvironmentOf(pid_t pid, const std::string& name) {
  std::ifstream file("/proc/" + std::to_string(pid) + "/environ");
  std::string entry;
  while (std::getline(file, entry, '\0')) {
    if (entry.compare(0, name.size() + 1, name + "=") == 0) return entry.substr(name.size() + 1);
  }
  return "";
}

std::filesystem::path WriteSlowStudy(const std::filesystem::path& dir, const std::string& file,
                                     int count, const std::string& name) {
  const auto path = dir / file;
  std::ofstream(path) << R"j({"name": ")j" << name << R"j(", "base": ")j"
                      << (SourceDir() / "studies" / "decks" / "gtsm-single-stage.deck").string()
                      << R"j(", "mode": "trajectory",
      "fixed": {"trajectory.HMIN(1..4)": 0.0001, "trajectory.TOL3(1..4)": 0.00001,
                "trajectory.HTL3(1..4)": 0.000001, "trajectory.XOUT(1..4)": 1000},
      "variables": [{"name": "rate", "parameter": "trajectory.PSIDT(2)",
                     "range": {"from": 0.3, "to": 0.7, "count": )j"
                      << count << R"j(}}], "design": {"type": "grid"}})j";
  return path;
}

}  // namespace sssp::testing
