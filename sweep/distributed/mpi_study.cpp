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
#include <optional>
#include <stdexcept>
#include <string>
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
#include "sweep/store/case_sink.h"
#include "sweep/store/case_writer.h"
#include "sweep/store/results_store.h"
#include "sweep/store/run_lease.h"
#include "sweep/store/sqlite.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"

namespace sssp::sweep {
namespace {

// One message in one write: mpirun forwards a rank's standard output and
// error on separate channels, so a line written piece by piece can be split
// by the other stream's output (a test reads them together).
void WholeLine(std::ostream& out, const std::string& line) {
  out << (line + '\n') << std::flush;
}

constexpr int kTagReport = 1;  // worker -> rank 0: a WorkerReport (JSON text)
constexpr int kTagChunk = 2;   // rank 0 -> worker: EncodeChunk's placements (empty: no more)
// Pending cases rank 0 claims from the store at a time, as the threaded runner's feed does.
constexpr int kFeedPiece = 4096;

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

// The variable values of stored pending cases, read by case_index from the
// study's table: what a worker is sent of a case. The stored values are the
// placement's, bit for bit, also for the cases an --extend numbered after the
// first registration (whose case_index is no longer their placement's).
class StoredPlacements {
 public:
  StoredPlacements(Connection& db, const Study& study) {
    std::string sql = "SELECT ";
    for (size_t k = 0; k < study.variables.size(); ++k)
      sql += (k ? ", " : "") + QuotedIdentifier(study.variables[k].name);
    if (study.variables.empty()) sql += "NULL";
    sql +=
        " FROM " + QuotedIdentifier(ResultsStore::TableName(study.name)) + " WHERE case_index = ?1";
    select_ = std::make_unique<Statement>(db, sql);
    variables_ = study.variables.size();
  }

  CasePlacement Of(const PendingCase& c) {
    CasePlacement placement;
    placement.index = c.case_index;
    placement.role = c.role;
    placement.role_variable = c.role_variable;
    select_->Reset();
    select_->Bind(1, c.case_index);
    if (!select_->Step())
      throw StoreError("case " + std::to_string(c.case_index) + " is gone from its study");
    placement.values.resize(variables_);
    for (size_t k = 0; k < variables_; ++k) {
      if (select_->IsNull(static_cast<int>(k)))
        throw StoreError("case " + std::to_string(c.case_index) +
                         " has no stored value of variable " + std::to_string(k + 1));
      placement.values[k] = select_->Double(static_cast<int>(k));
    }
    select_->Reset();
    return placement;
  }

 private:
  std::unique_ptr<Statement> select_;
  size_t variables_ = 0;
};

// Rank 0: registers, hands out chunks of the pending cases as the store
// gives them (a piece at a time: rank 0 never holds the study), stores
// results. Returns the outcome.
MpiStudyOutcome Coordinate(const Study& study, const Expansion& expansion,
                           const MpiStudyOptions& options, int ranks) {
  MpiStudyOutcome outcome = MpiStudyOutcome::kAllConverged;
  std::unique_ptr<ResultsStore> store;
  std::unique_ptr<StoredCaseFeed> feed;
  std::unique_ptr<StoredPlacements> placements;
  std::unique_ptr<CaseWriter> writer;  // rank 0 writes through the CaseSink of the database
  std::int64_t study_id = 0, finished_before = 0, writer_id = 0, total_cases = 0, to_run = 0;
  try {
    store = std::make_unique<ResultsStore>(options.db);
    RegisterOptions registration;
    registration.extend = options.extend;
    registration.rerun = options.rerun;
    registration.engine_version = std::string(GetBuildInfo().version);
    const RegisterResult registered = store->RegisterStudy(study, expansion, registration);
    if (registered.outcome == Registration::kRefused) {
      WholeLine(std::cerr, options.study_file.string() + ": error: " + registered.message);
      outcome = MpiStudyOutcome::kBadInput;
    } else {
      // As `sssp study run` says it (a --rerun with nothing to redo).
      if (!registered.note.empty())
        WholeLine(std::cerr, options.study_file.string() + ": note: " + registered.note);
      study_id = registered.study_id;
      total_cases = registered.total_cases;
      finished_before = Finished(store->Report(study.name));
      writer_id = store->StartRun(study_id, CurrentProvenance(options.threads, ranks));
      feed = std::make_unique<StoredCaseFeed>(options.db, study_id, writer_id);
      to_run = feed->Total();
      placements = std::make_unique<StoredPlacements>(store->connection(), study);
      writer = std::make_unique<CaseWriter>(store->connection(), study_id, writer_id);
    }
  } catch (const StoreError& e) {
    std::cerr << options.db.string() << ": error: " << e.what() << '\n';
    outcome = MpiStudyOutcome::kDatabaseError;
  }
  BroadcastOutcome(&outcome);
  if (outcome != MpiStudyOutcome::kAllConverged) return outcome;
  std::cout << "study " << study.name << " on " << ranks - 1 << " evaluating ranks: " << total_cases
            << " cases, " << to_run << " to run\n"
            << std::flush;

  RunOptions progress_options;
  progress_options.progress = &std::cerr;
  progress_options.progress_is_terminal = isatty(STDERR_FILENO) != 0;
  progress_options.progress_seconds = options.progress_seconds;
  ProgressLine progress(progress_options, to_run);
  // What coordinating costs rank 0 (it should wait, not spin): reported at the end.
  const Clock::time_point start = Clock::now();
  const double cpu_start = ProcessCpuSeconds();

  // What each worker holds: the cases handed to it and not yet returned,
  // case_index -> identity (what the store checks a result against).
  struct Worker {
    std::unordered_map<std::int64_t, std::string> outstanding;
    int threads = 1;
  };
  std::vector<Worker> workers(static_cast<size_t>(ranks));
  std::deque<PendingCase> claimed;  // from the feed, not yet handed out
  bool feed_exhausted = false;
  int working = ranks - 1;
  bool stopping = false, marked_interrupted = false, store_failed = false;
  std::int64_t received = 0, received_failed = 0, unexpected = 0;
  Outbox outbox;
  Backoff backoff;
  std::string text;
  CaseSink& sink = *writer;
  // The lease lives by its heartbeat: renewed at every commit and, while no
  // result arrives (long cases, a stalled worker), at least every
  // kHeartbeatSeconds (a Commit with nothing written only beats), as the
  // threaded runner renews it.
  const std::chrono::duration<double> heartbeat_every(kHeartbeatSeconds);
  Clock::time_point last_heartbeat = Clock::now();
  auto fail_store = [&](const StoreError& e) {
    sink.Rollback();
    std::cerr << options.db.string() << ": error: " << e.what() << '\n';
    store_failed = true;
    stopping = true;
  };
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
        fail_store(e);
      }
    }
    if (!marked_interrupted && !store_failed && Clock::now() - last_heartbeat > heartbeat_every) {
      try {
        sink.Commit();
        last_heartbeat = Clock::now();
      } catch (const StoreError& e) {
        fail_store(e);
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
        for (CaseOutcome& o : report.outcomes) {
          // Only a case this rank was handed is stored.
          const auto handed = worker.outstanding.find(o.case_index);
          if (handed == worker.outstanding.end()) {
            ++unexpected;
            continue;
          }
          o.identity = std::move(handed->second);
          worker.outstanding.erase(handed);
          sink.Write(o);
          ++received;
          if (!o.result.succeeded()) ++received_failed;
        }
        sink.Commit();
        last_heartbeat = Clock::now();
      } catch (const StoreError& e) {
        fail_store(e);
      }
    }
    if (report.wants_chunk) {
      std::vector<CasePlacement> chunk;
      const size_t size = ChunkSize(options, worker.threads);
      try {
        while (!stopping && chunk.size() < size) {
          if (claimed.empty() && !feed_exhausted) {
            for (PendingCase& c : feed->Next(kFeedPiece)) claimed.push_back(std::move(c));
            feed_exhausted = claimed.empty();
          }
          if (claimed.empty()) break;
          chunk.push_back(placements->Of(claimed.front()));
          worker.outstanding.emplace(claimed.front().case_index,
                                     std::move(claimed.front().identity));
          claimed.pop_front();
        }
      } catch (const StoreError& e) {
        fail_store(e);
      }
      outbox.SendText(EncodeChunk(chunk), from, kTagChunk);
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
    std::snprintf(usage, sizeof usage,
                  "rank 0 used %.2f s of CPU in the %.1f s it coordinated (%.1f %%)", cpu_s, wall_s,
                  wall_s > 0 ? 100.0 * cpu_s / wall_s : 0.0);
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

// One case resolved from its placement and evaluated, containing anything
// either throws, as the threaded runner's EvaluateContained does for a stored case.
CaseOutcome EvaluatePlaced(const Study& study, const CasePlacement& placement,
                           const RunOptions& run, synthesis::SynthesisWorkspace* workspace) {
  CaseOutcome out;
  out.case_index = placement.index;
  const Clock::time_point start = Clock::now();
  try {
    const model::CaseInput input = PlacedInput(study, placement);
    out.result =
        synthesis::EvaluateCase(input, run.budget, run.mode, workspace, run.warm_start.get());
  } catch (const std::exception& e) {
    out.result = synthesis::CaseResult{};
    out.result.failure_code = "internal_error";
    out.result.message = e.what();
  } catch (...) {
    out.result = synthesis::CaseResult{};
    out.result.failure_code = "internal_error";
    out.result.message = "an exception that is not a std::exception";
  }
  out.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

// Ranks 1..N-1: evaluate on every core, the next chunk always asked for
// before the threads run out of cases. A worker holds the study and the
// chunks in hand, never the study's cases.
void Evaluate(const Study& study, const MpiStudyOptions& options) {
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
  std::string chunk_bytes;
  size_t unfinished = 0;  // handed to the arena, not yet in `finished`
  size_t chunk_size = ChunkSize(options, threads);
  bool asked = false, no_more = false, stopping = false, told_stopping = false;
  Clock::time_point last_report = Clock::now();
  for (;;) {
    queue.PopAll(batch, std::chrono::milliseconds(2));
    unfinished -= batch.size();
    for (CaseOutcome& o : batch) finished.push_back(std::move(o));
    outbox.Poll();
    if (asked && TryReceive(0, kTagChunk, MPI_CHAR, &chunk_bytes, nullptr)) {
      asked = false;
      std::vector<CasePlacement> chunk = DecodeChunk(chunk_bytes, study.variables.size());
      if (chunk.empty()) no_more = true;
      chunk_size = std::max(chunk_size, chunk.size());
      for (CasePlacement& placement : chunk) {
        ++unfinished;
        arena.enqueue(
            group.defer([&queue, &run, &study, &workspaces, placement = std::move(placement)] {
              queue.Push(EvaluatePlaced(study, placement, run, &workspaces.local()));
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
  // Every rank reads the study; only rank 0 expands it, lazily, as it
  // registers it (workers are sent each case's variable values). The lowest
  // rank that cannot read it says why.
  Study study;
  std::optional<Expansion> expansion;
  std::string key;
  std::vector<std::string> errors;
  try {
    study = ReadStudyFile(options.study_file);
    if (study.design.type == DesignType::kOptimize) {
      // Its evaluations follow one another within a start (sweep/optimize):
      // there is no list of cases to hand out.
      throw std::invalid_argument(
          options.study_file.string() +
          ": error: an optimize study runs with `sssp study run` (its starts run on the "
          "threads of one machine); sssp-mpi runs grids, samples and listed cases");
    }
    if (!options.warm_start.empty()) SetWarmStart(&study, *ParseWarmStartMode(options.warm_start));
    // What places and resolves the cases, without expanding them.
    key = StudyKey(study);
    if (rank == 0) expansion.emplace(study);  // checks a saltelli design's rows are distinct
  } catch (const input::InputError& e) {
    for (const input::Diagnostic& d : e.errors()) errors.push_back(d.Format());
    if (errors.empty()) errors.push_back(e.what());
  } catch (const std::invalid_argument& e) {
    errors.push_back(e.what());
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
  // cases, and one of another sssp version other numbers. Two studies with
  // the same key expand to the same cases.
  const std::string version(GetBuildInfo().version);
  const std::string root_key = BroadcastText(key);
  const std::string root_version = BroadcastText(version);
  int differs = key == root_key && version == root_version ? 0 : 1;
  if (differs) {
    std::cerr << "error: rank " << rank << " on " << HostName() << " read "
              << options.study_file.string() << " as study key " << key << " with sssp " << version
              << ", rank 0 as " << root_key << " with sssp " << root_version
              << ": every rank must read the same study and base deck with the same sssp; "
                 "nothing was run\n";
  }
  AllReduceInt(&differs, MPI_MAX);
  if (differs) return MpiStudyOutcome::kBadInput;

  MpiStudyOutcome outcome = MpiStudyOutcome::kAllConverged;
  if (rank == 0) {
    outcome = Coordinate(study, *expansion, options, ranks);
  } else {
    BroadcastOutcome(&outcome);
    if (outcome == MpiStudyOutcome::kAllConverged) Evaluate(study, options);
  }
  BroadcastOutcome(&outcome);
  return outcome;
}

}  // namespace sssp::sweep
