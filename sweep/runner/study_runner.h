// Runs the pending cases of a study across cores (oneTBB) and stores each
// result through one writer thread that owns the database connection
// (docs/sweep.md). A case that fails or throws is a stored result, never a
// lost one; a stop request (SIGINT/SIGTERM in the CLI) starts no new case and
// commits every finished one.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "engine/synthesis/case_evaluation.h"
#include "sweep/store/case_sink.h"
#include "sweep/store/results_store.h"
#include "sweep/study/expansion.h"

namespace sssp::sweep {

/// The engine entry point, replaceable in tests.
using CaseEvaluator = std::function<synthesis::CaseResult(
    const model::CaseInput&, const synthesis::CaseBudget&, synthesis::EvaluationMode)>;

struct RunOptions {
  int threads = 0;  ///< worker threads; <= 0: every core
  synthesis::CaseBudget budget;
  synthesis::EvaluationMode mode = synthesis::EvaluationMode::kSynthesis;
  /// A transaction is committed when it holds commit_every cases or is
  /// commit_seconds old, whichever comes first.
  int commit_every = 64;
  double commit_seconds = 2.0;
  /// Progress: a line rewritten in place on a terminal, else one line every
  /// progress_seconds (<= 0: none). nullptr: no progress at all.
  std::ostream* progress = nullptr;
  bool progress_is_terminal = false;
  double progress_seconds = 10.0;
  /// Set from outside (a signal handler) to stop: no case starts after it.
  const std::atomic<bool>* stop = nullptr;
  CaseEvaluator evaluator;  ///< empty: synthesis::EvaluateCase
  /// Every case starts from this converged state of the study's base case
  /// (BaseWarmStart); null: every case starts cold. Only synthesis::EvaluateCase
  /// takes it: a replaced `evaluator` is given the case alone.
  std::shared_ptr<const synthesis::WarmStart> warm_start;
};

/// The study's base case evaluated cold, as the seed of a warm-started study
/// (WarmStartMode::kBase). Null, with the reason in *why_not, when the base
/// case did not converge: every case then starts cold. The same on every
/// thread, rank and shard: the base alone decides it.
std::shared_ptr<const synthesis::WarmStart> BaseWarmStart(const Study& study,
                                                          const synthesis::CaseBudget& budget,
                                                          std::string* why_not);

struct RunSummary {
  std::int64_t to_run = 0;     ///< pending cases when the run started
  std::int64_t evaluated = 0;  ///< committed by this run (what a resume will not repeat)
  std::int64_t converged = 0;
  std::int64_t failed = 0;
  std::map<std::string, std::int64_t> failures;  ///< code -> cases, this run
  std::int64_t already_stored = 0;  ///< evaluated, but stored meanwhile by another run
  bool interrupted = false;  ///< stopped before the feed was exhausted
  std::string store_error;  ///< non-empty: the writer failed and the run stopped
  double wall_s = 0.0;
};

/// Where the runner's cases come from, a piece at a time: small references
/// (index, identity, stored inputs) whose input is built by the worker that
/// evaluates it, so memory holds one resolved case per worker.
class CaseFeed {
 public:
  virtual ~CaseFeed() = default;
  /// Up to `max_cases` further cases; empty when there are no more.
  virtual std::vector<PendingCase> Next(int max_cases) = 0;
  /// Cases this feed will hand out in all (for progress; -1 when unknown).
  /// Asked from another thread than Next's while a run goes: safe to call
  /// beside Next.
  virtual std::int64_t Total() const { return -1; }
};

/// The pending cases of a stored study, read in case_index order through a
/// connection of the feed's own (the writer keeps the store's). With a
/// `writer_id` (ResultsStore::StartRun) each piece is claimed for that run,
/// so that another run on the same study takes other cases; at the end the
/// feed looks once more from the start for cases a dead run left. Such a
/// feed also claims the cases an --extend in another process registers while
/// it goes, and its Total() grows by them before they are handed out.
class StoredCaseFeed : public CaseFeed {
 public:
  StoredCaseFeed(const std::filesystem::path& db, std::int64_t study_id,
                 std::int64_t writer_id = 0);
  std::vector<PendingCase> Next(int max_cases) override;
  std::int64_t Total() const override { return total_.load(std::memory_order_relaxed); }

 private:
  std::unique_ptr<ResultsStore> store_;
  std::int64_t study_id_ = 0;
  std::int64_t writer_id_ = 0;
  std::int64_t after_ = -1;
  std::int64_t first_total_ = 0;  ///< pending when the feed began
  std::int64_t last_index_ = -1;  ///< the study's largest case_index then
  std::atomic<std::int64_t> total_{0};
};

/// Fixed cases (tests, small studies): each with its inputs as a delta from `base`.
class ListCaseFeed : public CaseFeed {
 public:
  ListCaseFeed(const std::vector<StudyCase>& cases, const model::CaseInput& base);
  std::vector<PendingCase> Next(int max_cases) override;
  std::int64_t Total() const override { return static_cast<std::int64_t>(cases_.size()); }

 private:
  std::vector<PendingCase> cases_;
  size_t next_ = 0;
};

/// Evaluates the cases of `feed` (built on `base`) and writes them through
/// `sink`, from one writer thread of its own, in batches as `options` says
/// (commit_every, commit_seconds); with no outcome to write for
/// kHeartbeatSeconds it commits an empty batch, which beats the run's
/// heartbeat. Nothing else may use the sink (or the connection under it)
/// until this returns. A sink that throws stops the run (store_error).
RunSummary RunCases(CaseFeed& feed, const model::CaseInput& base, CaseSink& sink,
                    const RunOptions& options);

/// Builds one case's input and evaluates it, containing anything either
/// throws: an exception becomes the failure "internal_error" with its what().
/// `workspace` (may be null) is the calling worker's, carried from its
/// previous case (synthesis::SynthesisWorkspace; the default evaluator uses
/// it, and no result depends on it).
CaseOutcome EvaluateContained(const PendingCase& c, const model::CaseInput& base,
                              const RunOptions& options,
                              synthesis::SynthesisWorkspace* workspace = nullptr);
/// The same into *outcome, reusing its storage (a written outcome handed
/// back: OutcomeQueue::Recycle); every field but the identity is overwritten.
void EvaluateContained(const PendingCase& c, const model::CaseInput& base,
                       const RunOptions& options, synthesis::SynthesisWorkspace* workspace,
                       CaseOutcome* outcome);
/// The same with the calling worker's `inputs` (a StoredDeltaApplier over
/// the base), which builds the case's input from its stored delta in place.
void EvaluateContained(const PendingCase& c, StoredDeltaApplier& inputs, const RunOptions& options,
                       synthesis::SynthesisWorkspace* workspace, CaseOutcome* outcome);
/// Builds a case's input: returns an input that outlives the call (the base,
/// for a case that changes nothing) or one it places in `storage`.
using CaseInputResolver =
    std::function<const model::CaseInput&(std::optional<model::CaseInput>& storage)>;
/// The same for a case whose input `resolve_input` builds (sssp-mpi's
/// workers resolve theirs from a placement, PlacedInput): what either
/// throws is contained alike, and the outcome's identity is left as it is.
void EvaluateContained(std::int64_t case_index, const CaseInputResolver& resolve_input,
                       const RunOptions& options, synthesis::SynthesisWorkspace* workspace,
                       CaseOutcome* outcome);

/// What `sssp study run` and `sssp check` do with a study and a database:
/// register, then (unless refused) run every pending case as one recorded run.
struct StudyRunOutcome {
  RegisterResult registered;
  std::int64_t to_run = 0;  ///< pending when the run started
  RunSummary summary;
  bool complete = false;  ///< every case of the study is stored
  /// A warm-started study whose base case did not converge: why every case started cold.
  std::string warm_start_note;
};
/// `on_start` is called after registration (not when refused) with the
/// outcome and the pending count, before any case runs.
StudyRunOutcome RunStudyInStore(
    const Study& study, ResultsStore& store, const RegisterOptions& registration,
    const RunOptions& options,
    const std::function<void(const RegisterResult&, std::int64_t)>& on_start = {});

}  // namespace sssp::sweep
