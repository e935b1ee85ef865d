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
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <fstream>
#include <iterator>
#include <list>
#include <optional>
#include <ostream>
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

// The streams the program handed the study, or one that writes nowhere.
std::ostream& NullStream() {
  static std::ostream nowhere(nullptr);
  return nowhere;
}
std::ostream& Messages(const MpiStudyOptions& options) {
  return options.messages ? *options.messages : NullStream();
}
std::ostream& Summary(const MpiStudyOptions& options) {
  return options.summary ? *options.summary : NullStream();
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
  run.budget = MpiCaseBudget(study, options);
  return run;
}

// Cases handed out at a time: --chunk, else twice the worker's threads (so
// that a chunk's stragglers overlap the next chunk's first cases), and at
// least 8 (fewer messages and transactions for cases of milliseconds).
size_t ChunkSize(const MpiStudyOptions& options, int worker_threads) {
  if (options.chunk_cases > 0) return static_cast<size_t>(options.chunk_cases);
  return static_cast<size_t>(std::max(8, 2 * worker_threads));
}

// What a worker is sent of a claimed case: its stored variable values, which
// are the placement's bit for bit (also for the cases an --extend numbered
// after the first registration, whose case_index is no longer their
// placement's).
CasePlacement PlacementOf(const PendingCase& c, size_t variables) {
  if (c.values.size() != variables) {
    throw StoreError("case " + std::to_string(c.case_index) + " has " +
                     std::to_string(c.values.size()) + " stored variables, the study " +
                     std::to_string(variables));
  }
  CasePlacement placement;
  placement.index = c.case_index;
  placement.role = c.role;
  placement.role_variable = c.role_variable;
  placement.values.resize(variables);
  for (size_t k = 0; k < variables; ++k) {
    if (!c.values[k])
      throw StoreError("case " + std::to_string(c.case_index) +
                       " has no stored value of variable " + std::to_string(k + 1));
    placement.values[k] = *c.values[k];
  }
  return placement;
}

// Rank 0: registers, hands out chunks of the pending cases as the store
// gives them (a piece at a time: rank 0 never holds the study), stores
// results the moment they arrive.
class Coordinator {
 public:
  Coordinator(const Study& study, const MpiStudyOptions& options, int ranks)
      : study_(study),
        options_(options),
        ranks_(ranks),
        workers_(static_cast<size_t>(ranks)),
        working_(ranks - 1) {}

  /// Registers the study and starts this run on it: kAllConverged when the
  /// run goes on, else why not (said on standard error).
  MpiStudyOutcome Start(const Expansion& expansion);
  /// Serves the workers until each has sent its last report, then ends the
  /// run. Returns how the study ended.
  MpiStudyOutcome Run();

 private:
  // What a worker holds: the cases handed to it and not yet returned,
  // case_index -> identity (what the store checks a result against).
  struct Worker {
    std::unordered_map<std::int64_t, std::string> outstanding;
    int threads = 1;
  };

  CaseSink& sink() { return *writer_; }
  void Serve(ProgressLine& progress);
  void FailStore(const StoreError& e);
  void MarkInterruptedOnce();
  void BeatWhenDue();
  void Answer(int from, const std::string& text);
  void Store(Worker& worker, std::vector<CaseOutcome>& outcomes);
  std::vector<CasePlacement> NextChunk(Worker& worker);
  MpiStudyOutcome Finish(double wall_s, double cpu_s);

  const Study& study_;
  const MpiStudyOptions& options_;
  const int ranks_;
  std::unique_ptr<ResultsStore> store_;
  std::unique_ptr<StoredCaseFeed> feed_;
  std::unique_ptr<CaseWriter> writer_;  // rank 0 writes through the CaseSink of the database
  std::int64_t study_id_ = 0, finished_before_ = 0, writer_id_ = 0, total_cases_ = 0, to_run_ = 0;
  std::vector<Worker> workers_;
  std::deque<PendingCase> claimed_;  // from the feed, not yet handed out
  bool feed_exhausted_ = false;
  int working_ = 0;  // workers that have not sent their last report
  bool stopping_ = false, marked_interrupted_ = false, store_failed_ = false;
  std::int64_t received_ = 0, received_failed_ = 0, unexpected_ = 0;
  Outbox outbox_;
  Clock::time_point last_heartbeat_;
};

MpiStudyOutcome Coordinator::Start(const Expansion& expansion) {
  try {
    store_ = std::make_unique<ResultsStore>(options_.db);
    RegisterOptions registration;
    registration.extend = options_.extend;
    registration.rerun = options_.rerun;
    registration.engine_version = std::string(GetBuildInfo().version);
    const RegisterResult registered = store_->RegisterStudy(study_, expansion, registration);
    if (registered.outcome == Registration::kRefused) {
      WholeLine(Messages(options_),
                options_.study_file.string() + ": error: " + registered.message);
      return MpiStudyOutcome::kBadInput;
    }
    // As `sssp study run` says it (a --rerun with nothing to redo).
    if (!registered.note.empty())
      WholeLine(Messages(options_), options_.study_file.string() + ": note: " + registered.note);
    study_id_ = registered.study_id;
    total_cases_ = registered.total_cases;
    finished_before_ = Finished(store_->Report(study_.name));
    writer_id_ = store_->StartRun(study_id_, CurrentProvenance(options_.threads, ranks_));
    feed_ = std::make_unique<StoredCaseFeed>(options_.db, study_id_, writer_id_);
    to_run_ = feed_->Total();
    writer_ = std::make_unique<CaseWriter>(store_->connection(), study_id_, writer_id_);
  } catch (const StoreError& e) {
    Messages(options_) << options_.db.string() << ": error: " << e.what() << '\n';
    return MpiStudyOutcome::kDatabaseError;
  }
  return MpiStudyOutcome::kAllConverged;
}

MpiStudyOutcome Coordinator::Run() {
  Summary(options_) << "study " << study_.name << " on " << ranks_ - 1
            << " evaluating ranks: " << total_cases_ << " cases, " << to_run_ << " to run\n"
            << std::flush;
  RunOptions progress_options;
  progress_options.progress = options_.messages;
  progress_options.progress_is_terminal = isatty(STDERR_FILENO) != 0;
  progress_options.progress_seconds = options_.progress_seconds;
  ProgressLine progress(progress_options, to_run_);
  // What coordinating costs rank 0 (it should wait, not spin): reported at the end.
  const Clock::time_point start = Clock::now();
  const double cpu_start = ProcessCpuSeconds();
  Serve(progress);
  outbox_.Drain();
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  const double cpu_s = ProcessCpuSeconds() - cpu_start;
  progress.Update(received_, received_failed_, true);
  if (store_failed_) return MpiStudyOutcome::kDatabaseError;
  if (unexpected_ > 0) {
    Messages(options_) << "warning: " << unexpected_
              << " results were for cases not handed to the rank that sent them; not stored\n";
  }
  return Finish(wall_s, cpu_s);
}

// Answers every report until each worker has sent its last.
void Coordinator::Serve(ProgressLine& progress) {
  // The lease lives by its heartbeat: renewed at every commit and, while no
  // result arrives (long cases, a stalled worker), by BeatWhenDue.
  last_heartbeat_ = Clock::now();
  Backoff backoff;
  std::string text;
  while (working_ > 0) {
    outbox_.Poll();
    if (!stopping_ && StopRequested(options_)) stopping_ = true;
    MarkInterruptedOnce();
    BeatWhenDue();
    int from = 0;
    if (!TryReceive(MPI_ANY_SOURCE, kTagReport, MPI_CHAR, &text, &from)) {
      progress.Update(received_, received_failed_, false);
      backoff.Wait();
      continue;
    }
    backoff.Reset();
    Answer(from, text);
  }
}

void Coordinator::FailStore(const StoreError& e) {
  sink().Rollback();
  Messages(options_) << options_.db.string() << ": error: " << e.what() << '\n';
  store_failed_ = true;
  stopping_ = true;
}

// At once, not at the end: `mpirun` kills every rank soon after it is
// signalled, and the study must not be left "running".
void Coordinator::MarkInterruptedOnce() {
  if (!stopping_ || marked_interrupted_ || store_failed_) return;
  marked_interrupted_ = true;
  try {
    store_->FinishRun(study_id_, writer_id_, false);
  } catch (const StoreError& e) {
    FailStore(e);
  }
}

// While no result arrives the lease is renewed at least every
// kHeartbeatSeconds (a Commit with nothing written only beats), as the
// threaded runner renews it.
void Coordinator::BeatWhenDue() {
  const std::chrono::duration<double> heartbeat_every(kHeartbeatSeconds);
  if (marked_interrupted_ || store_failed_ || Clock::now() - last_heartbeat_ <= heartbeat_every)
    return;
  try {
    sink().Commit();
    last_heartbeat_ = Clock::now();
  } catch (const StoreError& e) {
    FailStore(e);
  }
}

// One report of rank `from`: its results stored, its next chunk sent.
void Coordinator::Answer(int from, const std::string& text) {
  WorkerReport report;
  try {
    report = DecodeReport(text);
  } catch (const WireError& e) {
    throw MpiStudyAborted(
        MpiStudyOutcome::kDatabaseError,
        "rank " + std::to_string(from) + " sent a report rank 0 cannot read: " + e.what());
  }
  Worker& worker = workers_[static_cast<size_t>(from)];
  worker.threads = std::max(1, report.threads);
  if (report.stopping) stopping_ = true;
  if (!report.outcomes.empty() && !store_failed_) Store(worker, report.outcomes);
  if (report.wants_chunk) outbox_.SendText(EncodeChunk(NextChunk(worker)), from, kTagChunk);
  if (report.done) --working_;
}

// Only a case this worker was handed is stored; one commit for the report.
void Coordinator::Store(Worker& worker, std::vector<CaseOutcome>& outcomes) {
  try {
    for (CaseOutcome& o : outcomes) {
      const auto handed = worker.outstanding.find(o.case_index);
      if (handed == worker.outstanding.end()) {
        ++unexpected_;
        continue;
      }
      o.identity = std::move(handed->second);
      worker.outstanding.erase(handed);
      sink().Write(o);
      ++received_;
      if (!o.result.succeeded()) ++received_failed_;
    }
    sink().Commit();
    last_heartbeat_ = Clock::now();
  } catch (const StoreError& e) {
    FailStore(e);
  }
}

// The worker's next chunk, claimed from the feed a piece at a time; empty
// when there is no more (or the run stops).
std::vector<CasePlacement> Coordinator::NextChunk(Worker& worker) {
  std::vector<CasePlacement> chunk;
  const size_t size = ChunkSize(options_, worker.threads);
  try {
    while (!stopping_ && chunk.size() < size) {
      if (claimed_.empty() && !feed_exhausted_) {
        for (PendingCase& c : feed_->Next(kFeedPiece)) claimed_.push_back(std::move(c));
        feed_exhausted_ = claimed_.empty();
      }
      if (claimed_.empty()) break;
      chunk.push_back(PlacementOf(claimed_.front(), study_.variables.size()));
      worker.outstanding.emplace(claimed_.front().case_index, std::move(claimed_.front().identity));
      claimed_.pop_front();
    }
  } catch (const StoreError& e) {
    FailStore(e);
  }
  return chunk;
}

// Ends the run (complete, or interrupted with cases pending) and says what
// the database took.
MpiStudyOutcome Coordinator::Finish(double wall_s, double cpu_s) {
  try {
    const auto report = store_->Report(study_.name);
    const bool interrupted = report && report->pending > 0 && stopping_;
    store_->FinishRun(study_id_, writer_id_, !interrupted);
    char usage[128];
    std::snprintf(usage, sizeof usage,
                  "rank 0 used %.2f s of CPU in the %.1f s it coordinated (%.1f %%)", cpu_s, wall_s,
                  wall_s > 0 ? 100.0 * cpu_s / wall_s : 0.0);
    // What the database took, not what arrived: a case stored meanwhile by
    // another writer is not counted twice.
    Summary(options_) << "stored " << Finished(report) - finished_before_ << " cases ("
              << (report ? report->failed : 0) << " failed in all, "
              << (report ? report->pending : 0) << " pending); view "
              << ResultsStore::TableName(study_.name) << "; " << usage << '\n';
    if (interrupted) {
      Messages(options_) << "interrupted: " << Finished(report) - finished_before_
                << " cases committed; run again to resume\n";
      return MpiStudyOutcome::kInterrupted;
    }
    return report && report->failed > 0 ? MpiStudyOutcome::kSomeCaseFailed
                                        : MpiStudyOutcome::kAllConverged;
  } catch (const StoreError& e) {
    Messages(options_) << options_.db.string() << ": error: " << e.what() << '\n';
    return MpiStudyOutcome::kDatabaseError;
  }
}

MpiStudyOutcome Coordinate(const Study& study, const Expansion& expansion,
                           const MpiStudyOptions& options, int ranks) {
  Coordinator coordinator(study, options, ranks);
  MpiStudyOutcome outcome = coordinator.Start(expansion);
  BroadcastOutcome(&outcome);
  if (outcome != MpiStudyOutcome::kAllConverged) return outcome;
  return coordinator.Run();
}

// Ranks 1..N-1: evaluate on every core, the next chunk always asked for
// before the threads run out of cases. A worker holds the study and the
// chunks in hand, never the study's cases.
// A worker's case: its input placed from the values rank 0 sent, evaluated
// and contained as the threaded runner does.
CaseOutcome EvaluatePlacement(const Study& study, const CasePlacement& placement,
                              const RunOptions& run, synthesis::SynthesisWorkspace* workspace) {
  CaseOutcome outcome;
  EvaluateContained(
      placement.index,
      [&](std::optional<model::CaseInput>& storage) -> const model::CaseInput& {
        return storage.emplace(PlacedInput(study, placement));
      },
      run, workspace, &outcome);
  return outcome;
}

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
      Messages(options) << options.study_file.string() << ": warning: " << cold_because << '\n';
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
              queue.Push(EvaluatePlacement(study, placement, run, &workspaces.local()));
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

constexpr int kTagShareOutcome = 3;   // worker -> rank 0: its share's MpiStudyOutcome (4 bytes)
constexpr int kTagShareDatabase = 4;  // worker -> rank 0: its copy of the database (bytes)

// A scratch file of this rank (its process id tells ranks on one machine
// apart), removed with its -wal and -shm files when it goes.
class ScratchDatabase {
 public:
  explicit ScratchDatabase(const std::string& what)
      : path_(std::filesystem::temp_directory_path() /
              ("sssp-mpi-" + std::to_string(getpid()) + "-" + what + ".sqlite")) {
    Remove();
  }
  ~ScratchDatabase() { Remove(); }
  ScratchDatabase(const ScratchDatabase&) = delete;
  ScratchDatabase& operator=(const ScratchDatabase&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  void Remove() {
    std::error_code ignored;
    for (const char* suffix : {"", "-wal", "-shm", "-journal"})
      std::filesystem::remove(path_.string() + suffix, ignored);
  }
  std::filesystem::path path_;
};

// The whole database at `path` as one file's bytes (VACUUM INTO: what a WAL
// holds included, and nothing of a transaction in flight).
std::string DatabaseBytes(const std::filesystem::path& path) {
  ScratchDatabase snapshot("snapshot");
  {
    Connection db(path, OpenMode::kReadOnly);
    Statement vacuum(db, "VACUUM INTO ?1");
    vacuum.Bind(1, snapshot.path().string()).Run();
  }
  // One MPI message carries it, and a message counts its bytes in an int.
  const std::uintmax_t size = std::filesystem::file_size(snapshot.path());
  if (size > static_cast<std::uintmax_t>(INT_MAX)) {
    throw StoreError(path.string() + ": a copy of this database is " + std::to_string(size) +
                     " bytes, more than the " + std::to_string(INT_MAX) +
                     " one MPI message carries: run the optimize study in a database of its own");
  }
  std::ifstream in(snapshot.path(), std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void WriteBytes(const std::filesystem::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out.flush()) throw StoreError(path.string() + ": cannot write a copy of the database");
}

// A worker: its share run into a copy of rank 0's database, and the copy
// (with the share's outcome) sent back. Empty bytes: the share never ran.
void RunShare(const Study& study, const MpiStudyOptions& options, const std::string& image,
              int rank, int ranks) {
  MpiStudyOutcome outcome = MpiStudyOutcome::kDatabaseError;
  std::string bytes;
  {
    ScratchDatabase copy("share");
    try {
      WriteBytes(copy.path(), image);
      outcome = options.optimize->run_share(study, copy.path(), rank, ranks - 1);
      bytes = DatabaseBytes(copy.path());
    } catch (const StoreError& e) {
      Messages(options) << "rank " << rank << " on " << HostName() << ": error: " << e.what()
                        << '\n';
      outcome = MpiStudyOutcome::kDatabaseError;
    }
  }
  int code = static_cast<int>(outcome);
  Outbox outbox;
  outbox.SendText(std::string(reinterpret_cast<const char*>(&code), sizeof code), 0,
                  kTagShareOutcome);
  outbox.SendText(std::move(bytes), 0, kTagShareDatabase);
  outbox.Drain();
}

// Rank 0: each worker's outcome and copy, written to scratch files; then the
// study finished from them.
MpiStudyOutcome FinishShares(const Study& study, const MpiStudyOptions& options, int ranks) {
  std::vector<std::unique_ptr<ScratchDatabase>> copies;
  std::vector<std::filesystem::path> paths;
  std::vector<MpiStudyOutcome> outcomes;
  Backoff backoff;
  for (int worker = 1; worker < ranks; ++worker) {
    std::string code, bytes;
    while (!TryReceive(worker, kTagShareOutcome, MPI_CHAR, &code, nullptr)) backoff.Wait();
    while (!TryReceive(worker, kTagShareDatabase, MPI_CHAR, &bytes, nullptr)) backoff.Wait();
    int value = static_cast<int>(MpiStudyOutcome::kDatabaseError);
    if (code.size() == sizeof value) std::memcpy(&value, code.data(), sizeof value);
    if (bytes.empty()) continue;  // the worker said why
    copies.push_back(std::make_unique<ScratchDatabase>("from-rank-" + std::to_string(worker)));
    WriteBytes(copies.back()->path(), bytes);
    paths.push_back(copies.back()->path());
    outcomes.push_back(static_cast<MpiStudyOutcome>(value));
  }
  if (static_cast<int>(paths.size()) < ranks - 1)
    outcomes.push_back(MpiStudyOutcome::kDatabaseError);
  return options.optimize->finish(study, paths, outcomes);
}

// A study of MpiDatabaseSteps (an optimize study): rank 0 prepares its
// database, every worker runs its share into a copy of it, rank 0 finishes
// the study from their copies. Returns the outcome on rank 0 (the caller
// broadcasts it).
MpiStudyOutcome RunDatabaseSteps(const Study& study, const MpiStudyOptions& options, int rank,
                                 int ranks) {
  MpiStudyOutcome outcome = MpiStudyOutcome::kAllConverged;
  std::string image;
  if (rank == 0) {
    outcome = options.optimize->prepare(study);
    if (outcome == MpiStudyOutcome::kAllConverged) {
      try {
        image = DatabaseBytes(options.db);
      } catch (const StoreError& e) {
        Messages(options) << options.db.string() << ": error: " << e.what() << '\n';
        outcome = MpiStudyOutcome::kDatabaseError;
      }
    }
  }
  BroadcastOutcome(&outcome);
  if (outcome != MpiStudyOutcome::kAllConverged) return outcome;
  image = BroadcastText(image);
  if (rank != 0) {
    RunShare(study, options, image, rank, ranks);
    return outcome;
  }
  image.clear();
  image.shrink_to_fit();
  try {
    return FinishShares(study, options, ranks);
  } catch (const StoreError& e) {
    Messages(options) << options.db.string() << ": error: " << e.what() << '\n';
    return MpiStudyOutcome::kDatabaseError;
  }
}

// The study as each rank reads it: an optimize study refused, a
// --warm-start override applied. Throws input::InputError.
Study ReadStudyForRanks(const MpiStudyOptions& options) {
  Study study = ReadStudyFile(options.study_file);
  if (study.design.type == DesignType::kOptimize && options.optimize == nullptr) {
    // Its evaluations follow one another within a start (sweep/optimize):
    // there is no list of cases to hand out, only its starts, which the
    // program that knows the optimizer hands to the ranks (MpiDatabaseSteps).
    throw input::InputError({{input::Severity::kError,
                              {options.study_file.string(), 0, 0},
                              "design.type",
                              "an optimize study runs on ranks only where the program gives its "
                              "steps (sssp-mpi does); here run it with `sssp study run`"}});
  }
  if (!options.warm_start.empty()) {
    const std::optional<WarmStartMode> mode = ParseWarmStartMode(options.warm_start);
    if (!mode) {
      throw input::InputError({{input::Severity::kError,
                                {},
                                "--warm-start",
                                "is off or base, not '" + options.warm_start + "'"}});
    }
    SetWarmStart(&study, *mode);
  }
  return study;
}

// Whether every rank read the study (`errors`: this rank's); else the lowest
// rank that could not says why.
bool EveryRankRead(const std::vector<std::string>& errors, int rank,
                   const MpiStudyOptions& options) {
  int first_failed = errors.empty() ? INT_MAX : rank;
  AllReduceInt(&first_failed, MPI_MIN);
  if (first_failed == INT_MAX) return true;
  if (rank == first_failed) {
    for (const std::string& error : errors) {
      if (rank != 0) Messages(options) << "rank " << rank << " on " << HostName() << ": ";
      Messages(options) << error << '\n';
    }
  }
  return false;
}

// Rank 0's study and engine are the study's: a rank that read another file
// (another version of the study or of its base deck) would evaluate other
// cases, and one of another sssp version other numbers. Two studies with
// the same key expand to the same cases. Every rank that differs says so.
bool EveryRankReadTheSame(const std::string& key, int rank, const MpiStudyOptions& options) {
  const std::string version(GetBuildInfo().version);
  const std::string root_key = BroadcastText(key);
  const std::string root_version = BroadcastText(version);
  int differs = key == root_key && version == root_version ? 0 : 1;
  if (differs) {
    Messages(options) << "error: rank " << rank << " on " << HostName() << " read "
              << options.study_file.string() << " as study key " << key << " with sssp " << version
              << ", rank 0 as " << root_key << " with sssp " << root_version
              << ": every rank must read the same study and base deck with the same sssp; "
                 "nothing was run\n";
  }
  AllReduceInt(&differs, MPI_MAX);
  return differs == 0;
}

}  // namespace

MpiStudyOutcome RunStudyOnRanks(const MpiStudyOptions& options) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  if (ranks < 2) {
    Messages(options) << "error: an MPI study needs at least two ranks (rank 0 stores, the others "
                 "evaluate); on one machine use `sssp study run`\n";
    return MpiStudyOutcome::kBadInput;
  }
  // Every rank reads the study; only rank 0 expands it, lazily, as it
  // registers it (workers are sent each case's variable values).
  Study study;
  std::optional<Expansion> expansion;
  std::string key;
  std::vector<std::string> errors;
  try {
    study = ReadStudyForRanks(options);
    // What places and resolves the cases, without expanding them.
    key = StudyKey(study);
    if (rank == 0) expansion.emplace(study);  // checks a saltelli design's rows are distinct
  } catch (const input::InputError& e) {
    for (const input::Diagnostic& d : e.errors()) errors.push_back(d.Format());
    if (errors.empty()) errors.push_back(e.what());
  }
  if (!EveryRankRead(errors, rank, options) || !EveryRankReadTheSame(key, rank, options))
    return MpiStudyOutcome::kBadInput;

  MpiStudyOutcome outcome = MpiStudyOutcome::kAllConverged;
  if (study.design.type == DesignType::kOptimize) {
    outcome = RunDatabaseSteps(study, options, rank, ranks);
  } else if (rank == 0) {
    outcome = Coordinate(study, *expansion, options, ranks);
  } else {
    BroadcastOutcome(&outcome);
    if (outcome == MpiStudyOutcome::kAllConverged) Evaluate(study, options);
  }
  BroadcastOutcome(&outcome);
  return outcome;
}

synthesis::CaseBudget MpiCaseBudget(const Study& study, const MpiStudyOptions& options) {
  synthesis::CaseBudget budget = study.budget;
  if (options.max_steps > 0) budget.max_integration_steps = options.max_steps;
  if (options.max_rhs > 0) budget.max_rhs_evaluations = options.max_rhs;
  if (options.max_wall_s >= 0) budget.max_wall_s = options.max_wall_s;
  return budget;
}

}  // namespace sssp::sweep
