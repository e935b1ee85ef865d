#include "sweep/distributed/mpi_study.h"

#include <mpi.h>
#include <sys/resource.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <climits>
#include <cstdio>
#include <deque>
#include <iostream>
#include <list>
#include <set>
#include <thread>
#include <unordered_map>
#include <vector>

#include "engine/input/diagnostics.h"
#include "engine/synthesis/synthesis.h"
#include "engine/version/build_info.h"
#include "sweep/distributed/outcome_wire.h"
#include "sweep/runner/outcome_queue.h"
#include "sweep/runner/progress_line.h"
#include "sweep/runner/study_runner.h"
#include "sweep/store/results_store.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"

namespace sssp::sweep {
namespace {

constexpr int kTagReport = 1;  // worker -> rank 0: a WorkerReport (JSON text)
constexpr int kTagChunk = 2;   // rank 0 -> worker: case indices to evaluate (empty: no more)

using Clock = std::chrono::steady_clock;

// Open MPI's blocking calls poll the network without pause, which keeps a
// core at 100 % while a rank only waits. Every wait here polls with sleeps
// instead, growing from 0.1 ms to 5 ms while nothing arrives: a message waits
// at most 5 ms longer, which the chunk asked for in advance hides.
class Backoff {
 public:
  void Reset() { sleep_ = kShortest; }
  void Wait() {
    std::this_thread::sleep_for(sleep_);
    sleep_ = std::min(sleep_ * 2, kLongest);
  }

 private:
  static constexpr std::chrono::microseconds kShortest{100}, kLongest{5000};
  std::chrono::microseconds sleep_ = kShortest;
};

void WaitQuietly(MPI_Request* request) {
  Backoff backoff;
  for (int done = 0;;) {
    MPI_Test(request, &done, MPI_STATUS_IGNORE);
    if (done) return;
    backoff.Wait();
  }
}

void BroadcastInt(int* value) {
  MPI_Request request;
  MPI_Ibcast(value, 1, MPI_INT, 0, MPI_COMM_WORLD, &request);
  WaitQuietly(&request);
}

void AllReduceInt(int* value, MPI_Op op) {
  MPI_Request request;
  MPI_Iallreduce(MPI_IN_PLACE, value, 1, MPI_INT, op, MPI_COMM_WORLD, &request);
  WaitQuietly(&request);
}

// Rank 0's outcome on every rank.
void BroadcastOutcome(MpiStudyOutcome* outcome) {
  int value = static_cast<int>(*outcome);
  BroadcastInt(&value);
  *outcome = static_cast<MpiStudyOutcome>(value);
}

// Rank 0's text on every rank.
std::string BroadcastText(const std::string& text) {
  int size = static_cast<int>(text.size());
  BroadcastInt(&size);
  std::string out = text;
  out.resize(static_cast<size_t>(size));
  MPI_Request request;
  MPI_Ibcast(out.data(), size, MPI_CHAR, 0, MPI_COMM_WORLD, &request);
  WaitQuietly(&request);
  return out;
}

// Sends that complete in the background; each buffer lives until MPI is done
// with it, so neither side ever blocks on the other.
class Outbox {
 public:
  void SendText(std::string text, int destination, int tag) {
    Entry& e = entries_.emplace_back();
    e.text = std::move(text);
    MPI_Isend(e.text.data(), static_cast<int>(e.text.size()), MPI_CHAR, destination, tag,
              MPI_COMM_WORLD, &e.request);
  }
  void SendInts(std::vector<int> values, int destination, int tag) {
    Entry& e = entries_.emplace_back();
    e.ints = std::move(values);
    MPI_Isend(e.ints.data(), static_cast<int>(e.ints.size()), MPI_INT, destination, tag,
              MPI_COMM_WORLD, &e.request);
  }
  void Poll() {
    for (auto it = entries_.begin(); it != entries_.end();) {
      int done = 0;
      MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
      it = done ? entries_.erase(it) : std::next(it);
    }
  }
  void Drain() {
    Backoff backoff;
    for (Poll(); !entries_.empty(); Poll()) backoff.Wait();
  }

 private:
  struct Entry {
    std::string text;
    std::vector<int> ints;
    MPI_Request request = MPI_REQUEST_NULL;
  };
  std::list<Entry> entries_;  // a list: buffers never move while in flight
};

// A message of `tag` from `source` if one has arrived: its bytes, its sender.
template <typename T>
bool TryReceive(int source, int tag, MPI_Datatype type, T* out, int* from) {
  int arrived = 0;
  MPI_Status status;
  MPI_Iprobe(source, tag, MPI_COMM_WORLD, &arrived, &status);
  if (!arrived) return false;
  int count = 0;
  MPI_Get_count(&status, type, &count);
  out->resize(static_cast<size_t>(count));
  MPI_Recv(out->data(), count, type, status.MPI_SOURCE, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
  if (from != nullptr) *from = status.MPI_SOURCE;
  return true;
}

bool StopRequested(const MpiStudyOptions& options) {
  return options.stop != nullptr && options.stop->load(std::memory_order_relaxed);
}

double ProcessCpuSeconds() {
  rusage usage = {};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

std::int64_t Finished(const std::optional<StudyReport>& report) {
  return report ? report->converged + report->failed : 0;
}

RunOptions CaseOptions(const Study& study, const MpiStudyOptions& options) {
  RunOptions run;
  run.mode = study.mode;
  run.budget = study.budget;
  if (options.max_steps > 0) run.budget.max_integration_steps = options.max_steps;
  if (options.max_rhs > 0) run.budget.max_rhs_evaluations = options.max_rhs;
  if (options.max_wall_s >= 0) run.budget.max_wall_s = options.max_wall_s;
  return run;
}

// Cases handed out at a time: --chunk, else twice the worker's threads (so
// that a chunk's stragglers overlap the next chunk's first cases), and at
// least 8 (fewer messages and transactions for cases of milliseconds).
size_t ChunkSize(const MpiStudyOptions& options, int worker_threads) {
  if (options.chunk_cases > 0) return static_cast<size_t>(options.chunk_cases);
  return static_cast<size_t>(std::max(8, 2 * worker_threads));
}

// Rank 0: registers, hands out chunks, stores results. Returns the outcome.
MpiStudyOutcome Coordinate(const Study& study, const std::vector<StudyCase>& cases,
                           const std::string& digest, const MpiStudyOptions& options, int ranks) {
  MpiStudyOutcome outcome = MpiStudyOutcome::kAllConverged;
  std::unique_ptr<ResultsStore> store;
  std::int64_t study_id = 0, finished_before = 0, writer_id = 0;
  std::vector<int> pending;
  std::unordered_map<std::string, std::int64_t> stored_index;  // identity -> case_index
  (void)digest;
  try {
    store = std::make_unique<ResultsStore>(options.db);
    RegisterOptions registration;
    registration.extend = options.extend;
    registration.rerun = options.rerun;
    registration.engine_version = std::string(GetBuildInfo().version);
    const RegisterResult registered = store->RegisterStudy(study, Expansion(study), registration);
    if (registered.outcome == Registration::kRefused) {
      std::cerr << options.study_file.string() << ": error: " << registered.message << '\n';
      outcome = MpiStudyOutcome::kBadInput;
    } else {
      study_id = registered.study_id;
      std::unordered_map<std::string, int> index_of;
      for (size_t i = 0; i < cases.size(); ++i)
        index_of.emplace(cases[i].identity, static_cast<int>(i));
      finished_before = Finished(store->Report(study.name));
      writer_id = store->StartRun(study_id, CurrentProvenance(options.threads, ranks));
      StoredCaseFeed feed(options.db, study_id, writer_id);
      for (auto piece = feed.Next(4096); !piece.empty(); piece = feed.Next(4096)) {
        for (const PendingCase& c : piece) {
          stored_index.emplace(c.identity, c.case_index);
          const auto it = index_of.find(c.identity);
          if (it != index_of.end()) pending.push_back(it->second);
        }
      }
    }
  } catch (const StoreError& e) {
    std::cerr << options.db.string() << ": error: " << e.what() << '\n';
    outcome = MpiStudyOutcome::kDatabaseError;
  }
  BroadcastOutcome(&outcome);
  if (outcome != MpiStudyOutcome::kAllConverged) return outcome;
  std::cout << "study " << study.name << " on " << ranks - 1
            << " evaluating ranks: " << cases.size() << " cases, " << pending.size() << " to run\n"
            << std::flush;

  RunOptions progress_options;
  progress_options.progress = &std::cerr;
  progress_options.progress_is_terminal = isatty(STDERR_FILENO) != 0;
  progress_options.progress_seconds = options.progress_seconds;
  ProgressLine progress(progress_options, static_cast<std::int64_t>(pending.size()));
  // What coordinating costs rank 0 (it should wait, not spin): reported at the end.
  const Clock::time_point start = Clock::now();
  const double cpu_start = ProcessCpuSeconds();

  // What each worker holds: the cases handed to it and not yet returned.
  struct Worker {
    std::set<std::string> outstanding;
    int threads = 1;
  };
  std::vector<Worker> workers(static_cast<size_t>(ranks));
  size_t next = 0;
  int working = ranks - 1;
  bool stopping = false, marked_interrupted = false, store_failed = false;
  std::int64_t received = 0, received_failed = 0, unexpected = 0;
  Outbox outbox;
  Backoff backoff;
  std::string text;
  while (working > 0) {
    outbox.Poll();
    if (!stopping && StopRequested(options)) stopping = true;
    if (stopping && !marked_interrupted && !store_failed) {
      // At once, not at the end: `mpirun` kills every rank soon after it is
      // signalled, and the study must not be left "running".
      marked_interrupted = true;
      try {
        store->FinishRun(study_id, writer_id, false);
      } catch (const StoreError& e) {
        std::cerr << options.db.string() << ": error: " << e.what() << '\n';
        store_failed = true;
      }
    }
    int from = 0;
    if (!TryReceive(MPI_ANY_SOURCE, kTagReport, MPI_CHAR, &text, &from)) {
      progress.Update(received, received_failed, false);
      backoff.Wait();
      continue;
    }
    backoff.Reset();
    WorkerReport report;
    try {
      report = DecodeReport(text);
    } catch (const WireError& e) {
      throw MpiStudyAborted(
          MpiStudyOutcome::kDatabaseError,
          "rank " + std::to_string(from) + " sent a report rank 0 cannot read: " + e.what());
    }
    Worker& worker = workers[static_cast<size_t>(from)];
    worker.threads = std::max(1, report.threads);
    if (report.stopping) stopping = true;
    if (!report.outcomes.empty() && !store_failed) {
      try {
        store->Begin();
        for (const CaseOutcome& o : report.outcomes) {
          // Only a case this rank was handed is stored.
          if (worker.outstanding.erase(o.identity) == 0) {
            ++unexpected;
            continue;
          }
          CaseOutcome stored = o;
          stored.case_index = stored_index.at(o.identity);
          store->Write(study_id, stored);
          ++received;
          if (!o.result.succeeded()) ++received_failed;
        }
        store->Commit(writer_id);
      } catch (const StoreError& e) {
        std::cerr << options.db.string() << ": error: " << e.what() << '\n';
        store_failed = true;
        stopping = true;
      }
    }
    if (report.wants_chunk) {
      std::vector<int> chunk;
      const size_t size = ChunkSize(options, worker.threads);
      while (!stopping && next < pending.size() && chunk.size() < size) {
        chunk.push_back(pending[next]);
        worker.outstanding.insert(cases[static_cast<size_t>(pending[next])].identity);
        ++next;
      }
      outbox.SendInts(std::move(chunk), from, kTagChunk);
    }
    if (report.done) --working;
  }
  outbox.Drain();
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  const double cpu_s = ProcessCpuSeconds() - cpu_start;
  progress.Update(received, received_failed, true);
  if (store_failed) return MpiStudyOutcome::kDatabaseError;
  if (unexpected > 0) {
    std::cerr << "warning: " << unexpected
              << " results were for cases not handed to the rank that sent them; not stored\n";
  }
  try {
    const auto report = store->Report(study.name);
    const bool interrupted = report && report->pending > 0 && stopping;
    store->FinishRun(study_id, writer_id, !interrupted);
    char usage[128];
    std::snprintf(usage, sizeof usage, "rank 0 used %.2f s of CPU in the %.1f s it coordinated (%.1f %%)", cpu_s,
                  wall_s, wall_s > 0 ? 100.0 * cpu_s / wall_s : 0.0);
    // What the database took, not what arrived: a case stored meanwhile by
    // another writer is not counted twice.
    std::cout << "stored " << Finished(report) - finished_before << " cases ("
              << (report ? report->failed : 0) << " failed in all, "
              << (report ? report->pending : 0) << " pending); view "
              << ResultsStore::TableName(study.name) << "; " << usage << '\n';
    if (interrupted) {
      std::cerr << "interrupted: " << Finished(report) - finished_before
                << " cases committed; run again to resume\n";
      return MpiStudyOutcome::kInterrupted;
    }
    return report && report->failed > 0 ? MpiStudyOutcome::kSomeCaseFailed
                                        : MpiStudyOutcome::kAllConverged;
  } catch (const StoreError& e) {
    std::cerr << options.db.string() << ": error: " << e.what() << '\n';
    return MpiStudyOutcome::kDatabaseError;
  }
}

// Ranks 1..N-1: evaluate on every core, the next chunk always asked for
// before the threads run out of cases.
void Evaluate(const Study& study, const std::vector<StudyCase>& cases,
              const MpiStudyOptions& options) {
  const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  // The main thread only talks to rank 0 (MPI_THREAD_FUNNELED), so the arena
  // keeps no slot for it, and `threads` workers of the pool evaluate.
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism,
                                  static_cast<size_t>(threads) + 1);
  // One engine workspace per worker thread, carried from case to case;
  // declared first, so that it outlives the tasks that use it.
  tbb::enumerable_thread_specific<synthesis::SynthesisWorkspace> workspaces;
  tbb::task_arena arena(threads, 0);
  tbb::task_group group;
  OutcomeQueue queue;
  RunOptions run = CaseOptions(study, options);
  // Each rank seeds from the base itself: the same base, the same state.
  std::string cold_because;
  if (study.warm_start == WarmStartMode::kBase) {
    run.warm_start = BaseWarmStart(study, run.budget, &cold_because);
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    if (!run.warm_start && rank == 1)
      std::cerr << options.study_file.string() << ": warning: " << cold_because << '\n';
  }

  Outbox outbox;
  std::vector<CaseOutcome> finished;
  std::deque<CaseOutcome> batch;
  std::vector<int> chunk;
  size_t unfinished = 0;  // handed to the arena, not yet in `finished`
  size_t chunk_size = ChunkSize(options, threads);
  bool asked = false, no_more = false, stopping = false, told_stopping = false;
  Clock::time_point last_report = Clock::now();
  for (;;) {
    queue.PopAll(batch, std::chrono::milliseconds(2));
    unfinished -= batch.size();
    for (CaseOutcome& o : batch) finished.push_back(std::move(o));
    outbox.Poll();
    if (asked && TryReceive(0, kTagChunk, MPI_INT, &chunk, nullptr)) {
      asked = false;
      if (chunk.empty()) no_more = true;
      chunk_size = std::max(chunk_size, chunk.size());
      for (int index : chunk) {
        ++unfinished;
        arena.enqueue(group.defer(
            [&queue, &run, &study, &workspaces, &c = cases[static_cast<size_t>(index)]] {
              PendingCase p;
              p.case_index = c.index;
              p.identity = c.identity;
              const nlohmann::ordered_json delta = InputDelta(c.input, study.base);
              if (!delta.empty()) p.inputs = delta.dump();
              queue.Push(EvaluateContained(p, study.base, run, &workspaces.local()));
            }));
      }
    }
    if (!stopping && StopRequested(options)) stopping = true;
    // One chunk in hand and the next asked for: the threads never wait.
    const bool wants = !asked && !no_more && !stopping && unfinished <= chunk_size;
    const bool done = !asked && (no_more || stopping) && unfinished == 0;
    // Finished cases go back a chunk at a time, or after a second at most.
    const bool due = !finished.empty() && (finished.size() >= chunk_size ||
                                           Clock::now() - last_report >= std::chrono::seconds(1));
    if (wants || done || due || (stopping && !told_stopping)) {
      WorkerReport report;
      report.wants_chunk = wants;
      report.stopping = stopping;
      report.done = done;
      report.threads = threads;
      report.outcomes = std::move(finished);
      finished.clear();
      outbox.SendText(EncodeReport(report), 0, kTagReport);
      asked = asked || wants;
      told_stopping = stopping;
      last_report = Clock::now();
      if (done) break;
    }
  }
  arena.execute([&] { group.wait(); });
  outbox.Drain();
}

}  // namespace

MpiStudyOutcome RunStudyOnRanks(const MpiStudyOptions& options) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (ranks < 2) {
    std::cerr << "error: an MPI study needs at least two ranks (rank 0 stores, the others "
                 "evaluate); on one machine use `sssp study run`\n";
    return MpiStudyOutcome::kBadInput;
  }
  // Every rank reads and expands the study (deterministic: the same cases in
  // the same order everywhere). The lowest rank that cannot read it says why.
  Study study;
  std::vector<StudyCase> cases;
  std::string digest;
  std::vector<std::string> errors;
  try {
    study = ReadStudyFile(options.study_file);
    if (!options.warm_start.empty()) SetWarmStart(&study, *ParseWarmStartMode(options.warm_start));
    cases = ExpandStudy(study);
    digest = StudyDigest(study, Expansion(study));
  } catch (const input::InputError& e) {
    for (const input::Diagnostic& d : e.errors()) errors.push_back(d.Format());
    if (errors.empty()) errors.push_back(e.what());
  }
  int first_failed = errors.empty() ? INT_MAX : rank;
  AllReduceInt(&first_failed, MPI_MIN);
  if (first_failed != INT_MAX) {
    if (rank == first_failed) {
      for (const std::string& error : errors) {
        if (rank != 0) std::cerr << "rank " << rank << " on " << HostName() << ": ";
        std::cerr << error << '\n';
      }
    }
    return MpiStudyOutcome::kBadInput;
  }
  // Rank 0's study and engine are the study's: a rank that read another file
  // (another version of the study or of its base deck) would evaluate other
  // cases, and one of another sssp version other numbers.
  const std::string version(GetBuildInfo().version);
  const std::string root_digest = BroadcastText(digest);
  const std::string root_version = BroadcastText(version);
  int differs = digest == root_digest && version == root_version ? 0 : 1;
  if (differs) {
    std::cerr << "error: rank " << rank << " on " << HostName() << " read "
              << options.study_file.string() << " as study digest " << digest << " with sssp "
              << version << ", rank 0 as " << root_digest << " with sssp " << root_version
              << ": every rank must read the same study and base deck with the same sssp; "
                 "nothing was run\n";
  }
  AllReduceInt(&differs, MPI_MAX);
  if (differs) return MpiStudyOutcome::kBadInput;

  MpiStudyOutcome outcome = MpiStudyOutcome::kAllConverged;
  if (rank == 0) {
    outcome = Coordinate(study, cases, digest, options, ranks);
  } else {
    BroadcastOutcome(&outcome);
    if (outcome == MpiStudyOutcome::kAllConverged) Evaluate(study, cases, options);
  }
  BroadcastOutcome(&outcome);
  return outcome;
}

}  // namespace sssp::sweep
