// What the ThreadSanitizer build of sweep_test checks (scripts/sanitize tsan).
// Debian's oneTBB is not built with ThreadSanitizer: the hand-off of a task
// from one TBB thread to another goes through atomics inside libtbb that TSan
// does not see, so every access a task makes to data its spawner wrote is
// reported, hundreds per run, and no suppression can tell those from a real
// race. Under TSan, oneTBB is therefore allowed one thread: each parallel
// algorithm runs on the thread that calls it, and what TSan checks are the
// program's own threads: the runner's one writer thread against the thread
// that evaluates and feeds it, the outcome queue between them, the stop flag,
// the store's connections and the signal handling. The evaluation's thread
// safety across TBB threads is held by the 1-vs-2-thread and MPI tests (bit
// for bit) and the ASan build.
#if defined(__has_feature)
#if __has_feature(thread_sanitizer)
#include <tbb/global_control.h>

namespace {
const tbb::global_control kOneTbbThread(tbb::global_control::max_allowed_parallelism, 1);
}  // namespace
#endif
#endif
