// SIGINT, SIGTERM, SIGHUP and SIGPIPE, handled from the first instruction of
// main to the last: every command that is interrupted exits 4 (docs/sweep.md),
// whatever it was doing. A command that can stop cleanly (a study run: commit
// what finished, mark the study interrupted) asks for a graceful stop; the
// first signal then only sets StopRequested() and the command winds down, a
// second one exits 4 at once. In any other command, or before a command asks,
// a signal exits 4 at once (nothing it wrote is left half-done that a rerun
// does not mend: outputs are renamed into place only when whole).
//
// SIGPIPE (the reader of standard output or standard error went away, as in
// `sssp study run ... 2>&1 | head -1`) asks for the same graceful stop but
// never escalates: every later write to the closed pipe raises it again, and
// those writes only fail (EPIPE). A hang-up (SIGHUP, the terminal closed) is
// an interrupt like Ctrl-C.
//
// Before exiting at once the handler kills the process group of a child the
// command registered (the browser `report --figures` runs) and removes the
// scratch files it registered (`check`'s database), so neither outlives it.
#pragma once

#include <sys/types.h>

#include <atomic>
#include <string>

namespace sssp::cli {

/// Installs the handlers; the first statement of main.
void InstallStopSignals();

/// From now on the first signal only sets StopRequested().
void EnableGracefulStop();

/// Set by the first signal once EnableGracefulStop() was called.
const std::atomic<bool>& StopRequested();

/// The process group of a child the command waits for; a stop signal kills
/// it (SIGKILL to the group). 0 clears it.
void SetChildProcessGroup(pid_t group);

/// A scratch directory holding only plain files, removed by the handler
/// before an immediate exit (the files named `files`, then the directory).
/// The command removes it itself on every other path. "" clears it.
void SetScratchDirectory(const std::string& directory, std::initializer_list<const char*> files);

}  // namespace sssp::cli
