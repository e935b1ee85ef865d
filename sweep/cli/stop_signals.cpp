#include "sweep/cli/stop_signals.h"

#include <signal.h>
#include <unistd.h>

#include <array>
#include <csignal>
#include <cstring>

#include "sweep/cli/exit_codes.h"

namespace sssp::cli {
namespace {

// The process state the handler shares with the commands: lock-free atomics
// and buffers written before they are published, which a signal handler may
// read.
std::atomic<bool> graceful{false};
std::atomic<bool> stop_requested{false};
std::atomic<pid_t> child_group{0};
static_assert(std::atomic<bool>::is_always_lock_free);
static_assert(std::atomic<pid_t>::is_always_lock_free);

// The scratch directory's files as full paths, each NUL-terminated.
constexpr std::size_t kScratchPathBytes = 4096;
constexpr std::size_t kScratchFiles = 6;
std::array<std::array<char, kScratchPathBytes>, kScratchFiles + 1> scratch_paths{};
std::atomic<int> scratch_count{0};  ///< files, then the directory last; 0: none

// Only async-signal-safe calls: kill, unlink, rmdir, _exit.
void ExitNow() {
  if (const pid_t group = child_group.load(); group > 0) ::kill(-group, SIGKILL);
  const int count = scratch_count.load();
  for (int i = 0; i < count; ++i) {
    if (i + 1 < count)
      ::unlink(scratch_paths[i].data());
    else
      ::rmdir(scratch_paths[i].data());
  }
  _exit(kExitInterrupted);
}

extern "C" void OnStopSignal(int) {
  if (!graceful.load() || stop_requested.exchange(true)) {
    // Not a command that winds down, or a second signal: stop now; what was
    // committed stays committed.
    ExitNow();
  }
  // The child is stopped on the first signal too: the command waits for it
  // and then winds down.
  if (const pid_t group = child_group.load(); group > 0) ::kill(-group, SIGKILL);
}

extern "C" void OnBrokenPipe(int) {
  if (!graceful.load()) ExitNow();
  stop_requested.store(true);
  if (const pid_t group = child_group.load(); group > 0) ::kill(-group, SIGKILL);
}

void Install(int signal_number, void (*handler)(int)) {
  struct sigaction action = {};
  action.sa_handler = handler;
  sigemptyset(&action.sa_mask);
  sigaction(signal_number, &action, nullptr);
}

}  // namespace

void InstallStopSignals() {
  Install(SIGINT, OnStopSignal);
  Install(SIGTERM, OnStopSignal);
  Install(SIGHUP, OnStopSignal);
  Install(SIGPIPE, OnBrokenPipe);
}

void EnableGracefulStop() { graceful = true; }

const std::atomic<bool>& StopRequested() { return stop_requested; }

void SetChildProcessGroup(pid_t group) { child_group = group; }

void SetScratchDirectory(const std::string& directory, std::initializer_list<const char*> files) {
  scratch_count = 0;
  if (directory.empty()) return;
  int count = 0;
  auto add = [&](const std::string& path) {
    if (path.size() >= kScratchPathBytes) return false;
    std::memcpy(scratch_paths[count].data(), path.c_str(), path.size() + 1);
    ++count;
    return true;
  };
  for (const char* file : files) {
    if (count == static_cast<int>(kScratchFiles) || !add(directory + "/" + file)) return;
  }
  if (!add(directory)) return;
  scratch_count = count;
}

}  // namespace sssp::cli
