#include "sweep/runner/study_runner.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <chrono>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "engine/synthesis/synthesis.h"
#include "sweep/runner/outcome_queue.h"
#include "sweep/runner/progress_line.h"
#include "sweep/store/case_writer.h"

namespace sssp::sweep {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

}  // namespace

StoredCaseFeed::StoredCaseFeed(const std::filesystem::path& db, std::int64_t study_id,
                               std::int64_t writer_id)
    : store_(writer_id > 0 ? std::make_unique<ResultsStore>(db) : ResultsStore::OpenReadOnly(db)),
      study_id_(study_id),
      writer_id_(writer_id) {
  RunLease& lease = store_->lease();
  first_total_ = lease.PendingCount(study_id);
  total_ = first_total_;
  if (writer_id_ > 0) last_index_ = lease.LastCaseIndex(study_id);
}

std::vector<PendingCase> StoredCaseFeed::Next(int max_cases) {
  RunLease& lease = store_->lease();
  if (writer_id_ == 0) {
    std::vector<PendingCase> out = lease.PendingCases(study_id_, after_, max_cases);
    if (!out.empty()) after_ = out.back().case_index;
    return out;
  }
  // Cases an --extend registered since the feed began are claimed too: the
  // total counts them before they are handed out.
  total_ = first_total_ + lease.CasesAfter(study_id_, last_index_);
  std::vector<PendingCase> out = lease.ClaimPending(study_id_, writer_id_, after_, max_cases);
  if (out.empty() && after_ >= 0) {
    after_ = -1;  // once more from the start: cases a run that died had claimed
    out = lease.ClaimPending(study_id_, writer_id_, after_, max_cases);
  }
  if (!out.empty()) after_ = out.back().case_index;
  return out;
}

ListCaseFeed::ListCaseFeed(const std::vector<StudyCase>& cases, const model::CaseInput& base) {
  for (const StudyCase& c : cases) {
    PendingCase p;
    p.case_index = c.index;
    p.identity = c.identity;
    p.role = c.role;
    p.role_variable = c.role_variable;
    const nlohmann::ordered_json delta = InputDelta(c.input, base);
    if (!delta.empty()) p.inputs = delta.dump();
    cases_.push_back(std::move(p));
  }
}

std::vector<PendingCase> ListCaseFeed::Next(int max_cases) {
  const size_t end = std::min(cases_.size(), next_ + static_cast<size_t>(std::max(1, max_cases)));
  std::vector<PendingCase> out(cases_.begin() + static_cast<std::ptrdiff_t>(next_),
                               cases_.begin() + static_cast<std::ptrdiff_t>(end));
  next_ = end;
  return out;
}

void EvaluateContained(std::int64_t case_index, const CaseInputResolver& resolve_input,
                       const RunOptions& options, synthesis::SynthesisWorkspace* workspace,
                       CaseOutcome* outcome) {
  CaseOutcome& out = *outcome;
  out.case_index = case_index;
  out.wall_s = 0.0;
  const Clock::time_point start = Clock::now();
  try {
    std::optional<model::CaseInput> storage;
    const model::CaseInput& input = resolve_input(storage);
    if (options.evaluator) {
      out.result = options.evaluator(input, options.budget, options.mode);
    } else {
      synthesis::EvaluateCase(input, options.budget, options.mode, workspace,
                              options.warm_start.get(), nullptr, &out.result);
    }
  } catch (const std::exception& e) {
    out.result = synthesis::CaseResult{};
    out.result.failure_code = "internal_error";
    out.result.message = e.what();
  } catch (...) {
    out.result = synthesis::CaseResult{};
    out.result.failure_code = "internal_error";
    out.result.message = "an exception that is not a std::exception";
  }
  out.wall_s = Seconds(Clock::now() - start);
}

void EvaluateContained(const PendingCase& c, StoredDeltaApplier& inputs, const RunOptions& options,
                       synthesis::SynthesisWorkspace* workspace, CaseOutcome* outcome) {
  outcome->identity = c.identity;
  EvaluateContained(
      c.case_index,
      [&](std::optional<model::CaseInput>&) -> const model::CaseInput& {
        // The base itself when the case changes nothing; else the worker's copy with its delta.
        return inputs.Apply(c.inputs, "case " + std::to_string(c.case_index));
      },
      options, workspace, outcome);
}

void EvaluateContained(const PendingCase& c, const model::CaseInput& base,
                       const RunOptions& options, synthesis::SynthesisWorkspace* workspace,
                       CaseOutcome* outcome) {
  StoredDeltaApplier inputs(base);
  EvaluateContained(c, inputs, options, workspace, outcome);
}

CaseOutcome EvaluateContained(const PendingCase& c, const model::CaseInput& base,
                              const RunOptions& options, synthesis::SynthesisWorkspace* workspace) {
  CaseOutcome out;
  EvaluateContained(c, base, options, workspace, &out);
  return out;
}

namespace {

// The writer: the only thread that touches the sink during a run. Outcomes
// wait here, not in an open transaction, so that the write lock is held only
// while a batch is written: another run on the same study (and this run's
// own claims) never wait for a batch to fill. Its counts are of committed
// cases: what a resume will not evaluate again.
class BatchWriter {
 public:
  BatchWriter(CaseSink& sink, const RunOptions& options, RunSummary& summary)
      : sink_(sink),
        options_(options),
        summary_(summary),
        committed_before_(sink.committed_cases()),
        commit_age_(std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(std::max(0.0, options.commit_seconds)))),
        last_heartbeat_(Clock::now()) {}

  /// Takes outcomes from `queue` until it is closed and drained, committing
  /// as RunOptions says, and hands each committed outcome back to it
  /// (OutcomeQueue::Recycle); `progress` is updated after every take.
  void Drain(OutcomeQueue& queue, ProgressLine& progress);

 private:
  void Take(CaseOutcome outcome);
  void Commit();

  CaseSink& sink_;
  const RunOptions& options_;
  RunSummary& summary_;
  const std::int64_t committed_before_;
  const Clock::duration commit_age_;
  OutcomeQueue* recycle_ = nullptr;  ///< where written outcomes go back (Drain's queue)
  std::vector<CaseOutcome> unwritten_;
  std::int64_t unwritten_converged_ = 0;
  std::map<std::string, std::int64_t> unwritten_failures_;
  Clock::time_point first_unwritten_{}, last_heartbeat_;
};

void BatchWriter::Drain(OutcomeQueue& queue, ProgressLine& progress) {
  const std::chrono::duration<double> heartbeat_every(kHeartbeatSeconds);
  recycle_ = &queue;
  std::deque<CaseOutcome> batch;
  for (bool open = true; open;) {
    open = queue.PopAll(batch, std::chrono::milliseconds(100));
    for (CaseOutcome& outcome : batch) Take(std::move(outcome));
    batch.clear();
    if (!unwritten_.empty() && (!open || Clock::now() - first_unwritten_ >= commit_age_)) {
      Commit();
    } else if (unwritten_.empty() && Clock::now() - last_heartbeat_ > heartbeat_every) {
      // Long cases: the lease on this run's study stays fresh without a result.
      Commit();
    }
    progress.Update(summary_.evaluated, summary_.failed, false);
  }
  progress.Update(summary_.evaluated, summary_.failed, true);
}

void BatchWriter::Take(CaseOutcome outcome) {
  if (unwritten_.empty()) first_unwritten_ = Clock::now();
  if (outcome.result.succeeded())
    ++unwritten_converged_;
  else
    ++unwritten_failures_[outcome.result.failure_code];
  unwritten_.push_back(std::move(outcome));
  if (static_cast<int>(unwritten_.size()) >= std::max(1, options_.commit_every)) Commit();
}

void BatchWriter::Commit() {
  for (const CaseOutcome& outcome : unwritten_) sink_.Write(outcome);
  sink_.Commit();
  if (recycle_ != nullptr) {
    recycle_->Recycle(&unwritten_);
  } else {
    unwritten_.clear();
  }
  last_heartbeat_ = Clock::now();
  summary_.evaluated = sink_.committed_cases() - committed_before_;
  summary_.converged += unwritten_converged_;
  for (const auto& [code, n] : unwritten_failures_) {
    summary_.failed += n;
    summary_.failures[code] += n;
  }
  unwritten_converged_ = 0;
  unwritten_failures_.clear();
}

// Evaluates the feed's cases on `threads` workers into `queue` until the
// feed is exhausted (returns true) or `stopping` says so (false). Pieces of
// references; each worker builds the input of the case it takes.
template <typename Stopping>
bool EvaluateFeed(CaseFeed& feed, const model::CaseInput& base, const RunOptions& options,
                  int threads, OutcomeQueue& queue, const Stopping& stopping) {
  const int piece = std::max(256, 64 * threads);
  tbb::task_arena arena(threads);
  // One engine workspace and one copy of the base per worker thread,
  // carried from case to case.
  struct Worker {
    explicit Worker(const model::CaseInput& base) : inputs(base) {}
    synthesis::SynthesisWorkspace workspace;
    StoredDeltaApplier inputs;
  };
  tbb::enumerable_thread_specific<Worker> workers([&base] { return Worker(base); });
  bool exhausted = false;
  arena.execute([&] {
    while (!stopping()) {
      const std::vector<PendingCase> cases = feed.Next(piece);
      if (cases.empty()) {
        exhausted = true;
        break;
      }
      tbb::parallel_for(tbb::blocked_range<size_t>(0, cases.size(), 1),
                        [&](const tbb::blocked_range<size_t>& range) {
                          for (size_t i = range.begin(); i != range.end(); ++i) {
                            if (stopping()) return;
                            // On the storage of an outcome already written, when there is one.
                            CaseOutcome outcome = queue.TakeSpare();
                            Worker& worker = workers.local();
                            EvaluateContained(cases[i], worker.inputs, options, &worker.workspace,
                                              &outcome);
                            queue.Push(std::move(outcome));
                          }
                        });
    }
  });
  return exhausted;
}

}  // namespace

RunSummary RunCases(CaseFeed& feed, const model::CaseInput& base, CaseSink& sink,
                    const RunOptions& options) {
  RunSummary summary;
  summary.to_run = feed.Total();
  const Clock::time_point start = Clock::now();
  OutcomeQueue queue;
  std::atomic<bool> writer_failed{false};
  auto stopping = [&] {
    return writer_failed.load(std::memory_order_relaxed) ||
           (options.stop && options.stop->load(std::memory_order_relaxed));
  };
  const int threads =
      options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  const std::int64_t already_before = sink.already_stored();
  std::thread writer([&] {
    // The feed's total grows when an --extend in another process registers
    // cases this run claims too.
    ProgressLine progress(options, summary.to_run, [&] { return feed.Total(); });
    try {
      BatchWriter(sink, options, summary).Drain(queue, progress);
    } catch (const std::exception& e) {
      summary.store_error = e.what();
      sink.Rollback();
      writer_failed = true;
      // Drain so that the workers never block; what is lost was never committed.
      std::deque<CaseOutcome> batch;
      while (queue.PopAll(batch, std::chrono::milliseconds(100))) batch.clear();
    }
  });
  bool exhausted = false;
  try {
    exhausted = EvaluateFeed(feed, base, options, threads, queue, stopping);
  } catch (const std::exception& e) {
    // The feed could not read the database: stop, keep what is committed.
    summary.store_error = e.what();
  }
  queue.Close();
  writer.join();
  if (summary.to_run < 0) summary.to_run = summary.evaluated;
  summary.already_stored = sink.already_stored() - already_before;
  summary.interrupted = !exhausted && summary.store_error.empty();
  summary.wall_s = Seconds(Clock::now() - start);
  return summary;
}

std::shared_ptr<const synthesis::WarmStart> BaseWarmStart(const Study& study,
                                                          const synthesis::CaseBudget& budget,
                                                          std::string* why_not) {
  auto state = std::make_shared<synthesis::WarmStart>();
  const synthesis::CaseResult base =
      synthesis::EvaluateCase(study.base, budget, study.mode, nullptr, nullptr, state.get());
  if (base.succeeded()) return state;
  *why_not = "the base case did not converge (" + base.failure_code + ": " + base.message +
             "): every case starts cold";
  return nullptr;
}

StudyRunOutcome RunStudyInStore(
    const Study& study, ResultsStore& store, const RegisterOptions& registration,
    const RunOptions& options,
    const std::function<void(const RegisterResult&, std::int64_t)>& on_start) {
  StudyRunOutcome out;
  const Expansion expansion(study);
  out.registered = store.RegisterStudy(study, expansion, registration);
  if (out.registered.outcome == Registration::kRefused) return out;
  const std::int64_t study_id = out.registered.study_id;
  const int threads =
      options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  const std::int64_t writer_id = store.StartRun(study_id, CurrentProvenance(threads, 1));
  StoredCaseFeed feed(store.connection().path(), study_id, writer_id);
  out.to_run = feed.Total();
  if (on_start) on_start(out.registered, out.to_run);
  RunOptions run = options;
  run.mode = study.mode;
  if (study.warm_start == WarmStartMode::kBase && out.to_run > 0 && !run.warm_start) {
    run.warm_start = BaseWarmStart(study, run.budget, &out.warm_start_note);
  }
  {
    CaseWriter writer(store.connection(), study_id, writer_id);
    out.summary = RunCases(feed, study.base, writer, run);
  }
  try {
    out.complete = store.FinishRun(study_id, writer_id,
                                   !out.summary.interrupted && out.summary.store_error.empty());
  } catch (const StoreError& e) {
    if (out.summary.store_error.empty()) out.summary.store_error = e.what();
  }
  return out;
}

}  // namespace sssp::sweep
