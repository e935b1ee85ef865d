// Runs a command as a child process the test can watch and signal (kill a
// run mid-way, stop it with SIGINT), and reads single values from a results
// database while the child writes it.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <string>
#include <vector>

namespace sssp::testing {

/// A single value from a query on its own read-only connection; "" on any error.
std::string QueryValue(const std::filesystem::path& db, const std::string& sql);

/// Starts `argv` (argv[0] a path) with stdout and stderr to `log`.
pid_t Spawn(const std::vector<std::string>& argv, const std::filesystem::path& log = "/dev/null");

/// Waits until `db` holds at least `stored` cases that are not pending, or
/// the child exits. Returns true when the count was reached with the child
/// still running; false (its wait status in *status) when it ended first.
bool WaitUntilStored(pid_t pid, const std::filesystem::path& db, int stored, int* status);

/// The children of `parent` (from /proc).
std::vector<pid_t> ChildrenOf(pid_t parent);

/// Writes `dir`/`file`: a trajectory-mode grid study named `name` of `count`
/// cases on the single-stage deck, with tolerances tight enough that a run
/// of it lasts long enough to be killed or signalled mid-way.
std::filesystem::path WriteSlowStudy(const std::filesystem::path& dir, const std::string& file,
                                     int count, const std::string& name);

/// The value of `name` in the environment of process `pid` ("" when absent).
std::string EnvironmentOf(pid_t pid, const std::string& name);

}  // namespace sssp::testing
