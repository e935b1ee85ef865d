#include "sweep/optimize/optimizer.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <future>
#include <limits>
#include <mutex>
#include <nlopt.hpp>
#include <unordered_map>

#include "engine/model/format.h"
#include "engine/synthesis/synthesis.h"
#include "sweep/analysis/printed_table.h"
#include "sweep/identity/case_identity.h"
#include "sweep/optimize/optimizer_store.h"
#include "sweep/store/schema_migration.h"
#include "sweep/study/expansion.h"
#include "sweep/study/sampling.h"

namespace sssp::sweep {
namespace {

using Clock = std::chrono::steady_clock;
using json = nlohmann::ordered_json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Seconds(Clock::duration d) { return std::chrono::duration<double>(d).count(); }

// What the optimizer needs of one evaluated point: the same whether the
// engine just evaluated it or the store gave it back, bit for bit (a stored
// REAL is the double written; a non-finite metric is NULL, read as NaN, and
// every non-finite value is treated alike).
struct Point {
  std::int64_t case_index = -1;
  bool converged = false;
  std::string failure_code;
  double objective = kNaN;                ///< the metric, in its unit
  std::vector<double> constraint_values;  ///< per design constraint, in its unit
  bool from_store = false;                ///< stored before this run
};

bool Usable(const Point& p) { return p.converged && std::isfinite(p.objective); }

bool Feasible(const Point& p, const OptimizeDesign& design) {
  if (!Usable(p)) return false;
  for (size_t i = 0; i < design.constraints.size(); ++i) {
    if (!MeetsConstraint(design.constraints[i], p.constraint_values[i])) return false;
  }
  return true;
}

std::string ResultWord(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopval_reached";
    case nlopt::FTOL_REACHED:
      return "ftol_reached";
    case nlopt::XTOL_REACHED:
      return "xtol_reached";
    case nlopt::MAXEVAL_REACHED:
      return "maxeval_reached";
    case nlopt::MAXTIME_REACHED:
      return "maxtime_reached";
    case nlopt::ROUNDOFF_LIMITED:
      return "roundoff_limited";
    case nlopt::FORCED_STOP:
      return "interrupted";
    default:
      return "failure";
  }
}

// The memo of every point asked for (identity -> its point, stored or in
// flight), the store the new ones go to and the run's counters; shared by
// the starts. A point two starts ask for at once is evaluated by the first,
// and the other waits for it: no case is evaluated twice.
class Evaluations {
 public:
  Evaluations(const Study& study, const OptimizeDesign& design, ResultsStore& store,
              const StudyInfo& info, std::int64_t study_id, std::int64_t writer_id,
              const OptimizeOptions& options)
      : study_(study),
        design_(design),
        store_(store),
        info_(info),
        study_id_(study_id),
        writer_id_(writer_id),
        options_(options),
        started_(Clock::now()),
        last_progress_(started_) {}

  void Preload(const std::vector<StoredEvaluation>& stored) {
    for (const StoredEvaluation& e : stored) {
      if (e.status == CaseStatus::kPending) continue;  // never evaluated: it will be
      Point p;
      p.case_index = e.case_index;
      p.converged = e.status == CaseStatus::kConverged;
      p.failure_code = e.failure_code;
      p.objective = e.metrics[0];
      p.constraint_values.assign(e.metrics.begin() + 1, e.metrics.end());
      p.from_store = true;
      std::promise<Point> ready;
      ready.set_value(std::move(p));
      memo_.emplace(e.identity, ready.get_future().share());
    }
  }

  // True when the starts must stop: a signal, a store failure or bad input.
  bool Stopping() const {
    return abort_.load(std::memory_order_relaxed) ||
           (options_.stop && options_.stop->load(std::memory_order_relaxed));
  }

  Point Get(int start, int iteration, const std::vector<double>& values,
            const CaseIdentifier& identify) {
    CasePlacement placement;
    placement.values = values;
    placement.role = CaseRole::kOptimizer;
    const model::CaseInput input = PlacedInput(study_, placement);
    const std::string identity = identify(input);
    std::promise<Point> promise;
    std::shared_future<Point> future;
    bool owner = false;
    const std::int64_t asker = static_cast<std::int64_t>(start) * kOptimizerCaseStride + iteration;
    {
      std::lock_guard<std::mutex> lock(memo_mutex_);
      const auto [lowest, added] = lowest_asker_.try_emplace(identity, asker);
      if (!added) lowest->second = std::min(lowest->second, asker);
      auto it = memo_.find(identity);
      if (it == memo_.end()) {
        future = promise.get_future().share();
        memo_.emplace(identity, future);
        owner = true;
      } else {
        future = it->second;
      }
    }
    if (!owner) {
      const Point& p = future.get();
      if (p.from_store) replayed_.fetch_add(1, std::memory_order_relaxed);
      return p;
    }
    CaseOutcome outcome;
    outcome.case_index = asker;
    outcome.identity = identity;
    const Clock::time_point begin = Clock::now();
    try {
      outcome.result =
          options_.evaluator
              ? options_.evaluator(input, options_.budget, study_.mode)
              : synthesis::EvaluateCase(input, options_.budget, study_.mode, &workspaces_.local());
    } catch (const std::exception& e) {
      outcome.result = synthesis::CaseResult{};
      outcome.result.failure_code = "internal_error";
      outcome.result.message = e.what();
    }
    outcome.wall_s = Seconds(Clock::now() - begin);
    Point p = FromResult(outcome.result);
    p.case_index = outcome.case_index;
    Store(outcome, InputDelta(input, study_.base), values, start, iteration, p);
    promise.set_value(p);
    return p;
  }

  // Gives every row this run asked for the lowest (start, iteration) that
  // asked for it, as its case_index and columns: the owner is whichever start
  // asked first in time, which the thread timing (or an earlier, stopped run)
  // decides; the lowest asker is the same on any number of threads. A row
  // only moves down: one stored under a lower index (by an earlier design,
  // with --extend) keeps it. Called when no start runs. Returns the moved
  // rows' case indices, old -> new.
  std::unordered_map<std::int64_t, std::int64_t> Reattribute() {
    std::vector<std::pair<std::int64_t, std::string>> moves;  // (new index, identity)
    for (const auto& [identity, lowest] : lowest_asker_) {
      if (lowest < memo_.at(identity).get().case_index) moves.emplace_back(lowest, identity);
    }
    std::sort(moves.begin(), moves.end());
    std::unordered_map<std::int64_t, std::int64_t> moved;
    std::lock_guard<std::mutex> lock(store_mutex_);
    if (moves.empty() || !store_error_.empty()) return moved;
    try {
      if (!sink_) sink_ = std::make_unique<CaseWriter>(store_.connection(), study_id_, writer_id_);
      sink_->Begin();
      for (const auto& [lowest, identity] : moves) {
        const std::int64_t from = memo_.at(identity).get().case_index;
        if (ReattributeOptimizerCase(store_.connection(), info_.table, from, identity, lowest,
                                     static_cast<int>(lowest / kOptimizerCaseStride),
                                     static_cast<int>(lowest % kOptimizerCaseStride)))
          moved.emplace(from, lowest);
      }
      sink_->Commit();
    } catch (const std::exception& e) {
      if (sink_) sink_->Rollback();
      store_error_ = e.what();
      moved.clear();
    }
    return moved;
  }

  void StartDone() {
    starts_done_.fetch_add(1, std::memory_order_relaxed);
    std::lock_guard<std::mutex> lock(store_mutex_);
    Progress(false);
  }

  void Offer(const Point& p, int start) {
    if (!Feasible(p, design_)) return;
    std::lock_guard<std::mutex> lock(best_mutex_);
    const double f = Minimized(p.objective);
    if (!has_best_ || f < best_f_) {
      has_best_ = true;
      best_f_ = f;
      best_objective_ = p.objective;
      best_start_ = start;
    }
  }

  double Minimized(double objective) const {
    return design_.sense == Sense::kMinimize ? objective : -objective;
  }

  void FinalProgress() {
    std::lock_guard<std::mutex> lock(store_mutex_);
    Progress(true);
  }

  std::int64_t evaluated() const { return evaluated_; }
  std::int64_t failed() const { return failed_; }
  std::int64_t replayed() const { return replayed_.load(); }
  const std::string& store_error() const { return store_error_; }
  const std::string& input_error() const { return input_error_; }

 private:
  Point FromResult(const synthesis::CaseResult& r) {
    Point p;
    p.converged = r.succeeded();
    p.failure_code = r.failure_code;
    auto value = [&](const std::string& name, bool* found) {
      for (const synthesis::Metric& m : r.metrics) {
        if (m.name == name) {
          *found = true;
          return std::isfinite(m.value) ? m.value : kNaN;
        }
      }
      *found = false;
      return kNaN;
    };
    bool found = false;
    std::vector<std::string> missing;
    p.objective = value(design_.objective, &found);
    if (!found) missing.push_back(design_.objective);
    for (const MetricConstraint& c : design_.constraints) {
      p.constraint_values.push_back(value(c.metric, &found));
      if (!found) missing.push_back(c.metric);
    }
    if (p.converged && !missing.empty()) {
      // A converged case reports every metric its mode has: the name is wrong.
      std::string known;
      for (const synthesis::Metric& m : r.metrics) known += (known.empty() ? "" : ", ") + m.name;
      std::lock_guard<std::mutex> lock(store_mutex_);
      if (input_error_.empty()) {
        input_error_ = "no case reports the metric '" + missing.front() +
                       "' that the optimize design names; the metrics are " + known;
      }
      abort_ = true;
    }
    return p;
  }

  void Store(const CaseOutcome& outcome, const json& delta, const std::vector<double>& values,
             int start, int iteration, const Point& p) {
    std::lock_guard<std::mutex> lock(store_mutex_);
    if (!store_error_.empty()) return;
    try {
      if (!sink_) sink_ = std::make_unique<CaseWriter>(store_.connection(), study_id_, writer_id_);
      sink_->Begin();
      InsertOptimizerCase(store_.connection(), info_.table, info_.variables, outcome.case_index,
                          outcome.identity, delta.empty() ? std::string() : delta.dump(), values,
                          start, iteration);
      sink_->Write(outcome);
      sink_->Commit();
      ++evaluated_;
      if (!p.converged) ++failed_;
    } catch (const std::exception& e) {
      if (sink_) sink_->Rollback();
      store_error_ = e.what();
      abort_ = true;
      return;
    }
    Offer(p, start);
    Progress(false);
  }

  // The starts this run runs: the design's, or those of its shard.
  int StartsHeld() const {
    int held = 0;
    for (int s = 0; s < design_.starts; ++s) held += options_.shard.Holds(s) ? 1 : 0;
    return held;
  }

  // Called with store_mutex_ held.
  void Progress(bool last) {
    if (!options_.progress || options_.progress_seconds <= 0) return;
    const Clock::time_point now = Clock::now();
    if (!last && Seconds(now - last_progress_) < options_.progress_seconds) return;
    last_progress_ = now;
    std::string best = "none feasible yet";
    {
      std::lock_guard<std::mutex> lock(best_mutex_);
      if (has_best_)
        best = design_.objective + " " + model::FormatNumber(best_objective_) + " (start " +
               std::to_string(best_start_) + ")";
    }
    *options_.progress << "optimize " << study_.name << ": " << evaluated_ << " evaluated, "
                       << replayed_.load() << " from the store, best feasible " << best << ", "
                       << starts_done_.load() << "/" << StartsHeld() << " starts done, "
                       << model::FormatNumber(std::round(Seconds(now - started_) * 10) / 10)
                       << " s\n"
                       << std::flush;
  }

  const Study& study_;
  const OptimizeDesign& design_;
  ResultsStore& store_;
  const StudyInfo& info_;
  std::int64_t study_id_, writer_id_;
  std::unique_ptr<CaseWriter> sink_;  ///< made at the first Store, on store_'s connection
  const OptimizeOptions& options_;
  tbb::enumerable_thread_specific<synthesis::SynthesisWorkspace> workspaces_;

  std::mutex memo_mutex_;
  std::unordered_map<std::string, std::shared_future<Point>> memo_;
  /// identity -> the lowest start * kOptimizerCaseStride + iteration that asked for it
  std::unordered_map<std::string, std::int64_t> lowest_asker_;

  std::mutex store_mutex_;  ///< the store, the counters below and the progress line
  std::int64_t evaluated_ = 0, failed_ = 0;
  std::string store_error_, input_error_;
  Clock::time_point started_, last_progress_;

  std::mutex best_mutex_;
  bool has_best_ = false;
  double best_f_ = 0.0, best_objective_ = 0.0;
  int best_start_ = -1;

  std::atomic<std::int64_t> replayed_{0};
  std::atomic<int> starts_done_{0};
  std::atomic<bool> abort_{false};
};

// One start: NLopt on the unit cube of the bounds, a deterministic sequence
// of points given its seed and the points' values.
class StartRun {
 public:
  StartRun(const Study& study, const OptimizeDesign& design, Evaluations& evaluations, int start,
           double penalty_reference, bool has_reference)
      : study_(study),
        design_(design),
        evaluations_(evaluations),
        start_(start),
        identify_(study.base),
        max_seen_(penalty_reference),
        has_seen_(has_reference) {}

  std::vector<double> Values(const double* u) const {
    std::vector<double> values(study_.variables.size());
    for (size_t k = 0; k < values.size(); ++k)
      values[k] = study_.variables[k].AtUnit(std::clamp(u[k], 0.0, 1.0));
    return values;
  }

  // NLopt's objective: the metric in minimized form, or, for a point that
  // did not converge (or whose objective is not a number), a penalty above
  // every value this start has seen. Never NaN.
  double Objective(const double* u) {
    if (evaluations_.Stopping()) throw nlopt::forced_stop();
    // Iteration 0 of a start is its point of the hypercube (evaluated
    // before the starts run); NLopt's calls are 1, 2, ...
    const int iteration = ++calls_;
    last_u_.assign(u, u + study_.variables.size());
    last_ = evaluations_.Get(start_, iteration, Values(u), identify_);
    if (Usable(last_)) {
      const double f = evaluations_.Minimized(last_.objective);
      max_seen_ = has_seen_ ? std::max(max_seen_, f) : f;
      has_seen_ = true;
      if (Feasible(last_, design_) && (best_case_ < 0 || f < best_f_)) {
        best_case_ = last_.case_index;
        best_f_ = f;
        best_u_ = last_u_;
        best_objective_ = last_.objective;
      }
      evaluations_.Offer(last_, start_);
      return f;
    }
    return Penalty();
  }

  // NLopt's constraints (<= 0 met), each relative to its limit; a point
  // that did not converge violates all of them.
  void Constraints(unsigned m, double* result, const double* u) {
    if (last_u_.size() != study_.variables.size() ||
        std::memcmp(last_u_.data(), u, sizeof(double) * last_u_.size()) != 0) {
      Objective(u);  // NLopt asks for the objective first; this is a safeguard
    }
    for (unsigned i = 0; i < m; ++i) {
      const MetricConstraint& c = design_.constraints[i];
      const double value = last_.constraint_values[i];
      const double scale = std::max(std::abs(c.limit), 1e-12);
      if (!Usable(last_) || !std::isfinite(value)) {
        result[i] = 1.0;
      } else {
        result[i] = (c.kind == BoundKind::kAtMost ? value - c.limit : c.limit - value) / scale;
      }
    }
  }

  OptimizeStart Run(const std::vector<double>& u0, std::uint64_t seed) {
    OptimizeStart out;
    out.start = start_;
    out.initial = Values(u0.data());
    std::vector<double> u = u0;
    std::string reason;
    const int n = static_cast<int>(u.size());
    auto phase = [&](nlopt::algorithm algorithm, int max_evaluations) {
      nlopt::opt opt(algorithm, static_cast<unsigned>(n));
      opt.set_lower_bounds(std::vector<double>(n, 0.0));
      opt.set_upper_bounds(std::vector<double>(n, 1.0));
      opt.set_xtol_abs(design_.x_tolerance);
      opt.set_ftol_rel(design_.f_tolerance);
      opt.set_maxeval(std::max(1, max_evaluations));
      if (algorithm == nlopt::LN_COBYLA || algorithm == nlopt::LN_BOBYQA ||
          algorithm == nlopt::LN_SBPLX)
        opt.set_initial_step(std::vector<double>(n, initial_step_));
      opt.set_min_objective([](unsigned, const double* x, double*,
                               void* data) { return static_cast<StartRun*>(data)->Objective(x); },
                            this);
      if (!design_.constraints.empty()) {
        opt.add_inequality_mconstraint(
            [](unsigned m, double* result, unsigned, const double* x, double*, void* data) {
              static_cast<StartRun*>(data)->Constraints(m, result, x);
            },
            this, std::vector<double>(design_.constraints.size(), 0.0));
      }
      double f = 0.0;
      try {
        reason = ResultWord(opt.optimize(u, f));
      } catch (const nlopt::roundoff_limited&) {
        reason = "roundoff_limited";
      } catch (const nlopt::forced_stop&) {
        reason = "interrupted";
      } catch (const std::exception&) {
        reason = "failure";
      }
    };
    nlopt::srand(seed);
    const int budget = design_.max_evaluations;
    switch (design_.algorithm) {
      case OptimizeAlgorithm::kCobyla:
        phase(nlopt::LN_COBYLA, budget);
        break;
      case OptimizeAlgorithm::kBobyqa:
        phase(nlopt::LN_BOBYQA, budget);
        break;
      case OptimizeAlgorithm::kSbplx:
        phase(nlopt::LN_SBPLX, budget);
        break;
      case OptimizeAlgorithm::kDirectL:
      case OptimizeAlgorithm::kIsres: {
        // The global search takes three quarters of the budget; a local
        // method polishes its best point with the rest.
        const bool isres = design_.algorithm == OptimizeAlgorithm::kIsres;
        phase(isres ? nlopt::GN_ISRES : nlopt::GN_DIRECT_L, budget * 3 / 4);
        if (reason != "interrupted" && best_case_ >= 0 && budget - calls_ > 1) {
          u = best_u_;
          phase(isres ? nlopt::LN_COBYLA : nlopt::LN_BOBYQA, budget - calls_);
        }
        break;
      }
    }
    out.reason = reason;
    if (reason != "interrupted" && best_case_ < 0) out.reason = "no_feasible_point";
    out.calls = calls_;
    out.best_case = best_case_;
    if (best_case_ >= 0) {
      out.best_objective = best_objective_;
      out.best_values = Values(best_u_.data());
    }
    return out;
  }

  double best_f() const { return best_f_; }
  const std::vector<double>& best_unit() const { return best_u_; }
  /// A local method's first step, as a share of each range (post-optimal runs start small).
  void set_initial_step(double step) { initial_step_ = step; }

 private:
  double Penalty() const {
    if (!has_seen_) return 0.0;  // nothing converged anywhere yet: any constant will do
    return max_seen_ + 0.1 * std::abs(max_seen_) + 1.0;
  }

  static constexpr double kInitialStep = 0.1;  ///< of each variable's range

  const Study& study_;
  const OptimizeDesign& design_;
  Evaluations& evaluations_;
  int start_;
  CaseIdentifier identify_;
  int calls_ = 0;
  std::vector<double> last_u_;
  Point last_;
  double max_seen_ = 0.0;
  bool has_seen_ = false;
  std::int64_t best_case_ = -1;
  double best_f_ = 0.0, best_objective_ = 0.0;
  std::vector<double> best_u_;
  double initial_step_ = kInitialStep;
};

// Each start's NLopt seed: a SplitMix64 stream of the study's seed, one draw a start.
std::uint64_t StartSeed(std::uint64_t seed, int start) {
  SplitMix64 generator(seed + static_cast<std::uint64_t>(start) * SplitMix64::kGamma);
  return generator.Next();
}

// Post-optimal sensitivities, stored as evaluations of pseudo-starts past
// the design's (so a resume replays them too): at start `starts`, central
// differences of the objective in each variable about the optimum (half a
// percent of its range, one-sided at a bound); at starts `starts` + 1 + 2i
// and + 2i + 1, COBYLA runs from the optimum with active constraint i's limit
// moved by -/+ 0.5 %, whose optima give the shadow price d objective* / d limit.
void PostOptimal(const Study& study, const OptimizeDesign& design, Evaluations& evaluations,
                 const std::vector<double>& optimum_unit, double reference, bool has_reference,
                 OptimizeResult* out) {
  const int post = design.starts;
  const CaseIdentifier identify(study.base);
  const OptimizeBounds bounds = BoundsOf(study);
  const Point at = evaluations.Get(post, 0, out->values, identify);  // the optimum, stored
  int iteration = 0;
  for (size_t k = 0; k < study.variables.size(); ++k) {
    const double h = 0.005 * (bounds.upper[k] - bounds.lower[k]);
    std::vector<double> low = out->values, high = out->values;
    low[k] = std::max(bounds.lower[k], out->values[k] - h);
    high[k] = std::min(bounds.upper[k], out->values[k] + h);
    const Point a = evaluations.Get(post, ++iteration, low, identify);
    const Point b = evaluations.Get(post, ++iteration, high, identify);
    out->derivatives.push_back(Usable(a) && Usable(b) && high[k] > low[k]
                                   ? (b.objective - a.objective) / (high[k] - low[k])
                                   : kNaN);
  }
  for (size_t i = 0; i < design.constraints.size(); ++i) {
    const MetricConstraint& c = design.constraints[i];
    const double margin = ConstraintMargin(c, at.constraint_values[i]);
    out->shadow_prices.push_back(kNaN);
    if (!(std::abs(margin) <= design.active_tolerance * std::max(std::abs(c.limit), 1.0))) continue;
    // Central: the limit moved by half a percent either way, each a local run.
    const double delta = 0.005 * std::max(std::abs(c.limit), 1.0);
    double optimum[2] = {kNaN, kNaN};
    for (int side = 0; side < 2; ++side) {
      if (evaluations.Stopping()) return;
      OptimizeDesign moved = design;
      moved.constraints[i].limit += side == 0 ? -delta : delta;
      moved.algorithm = OptimizeAlgorithm::kCobyla;
      const int start = post + 1 + 2 * static_cast<int>(i) + side;
      StartRun run(study, moved, evaluations, start, reference, has_reference);
      run.set_initial_step(0.02);
      const OptimizeStart r = run.Run(optimum_unit, StartSeed(design.seed, start));
      if (r.best_case >= 0) optimum[side] = r.best_objective;
    }
    out->shadow_prices.back() = (optimum[1] - optimum[0]) / (2 * delta);
  }
}

// Each start's point of a Latin hypercube of the unit cube.
std::vector<std::vector<double>> InitialPoints(const OptimizeDesign& design, int n) {
  const LatinHypercubeDesign hypercube(design.starts, n, design.seed);
  std::vector<std::vector<double>> initial(static_cast<size_t>(design.starts));
  for (int s = 0; s < design.starts; ++s) {
    for (int k = 0; k < n; ++k) initial[static_cast<size_t>(s)].push_back(hypercube.Unit(s, k));
  }
  return initial;
}

// The penalty's reference: the worst (minimized) objective of the starts'
// converged first points. A local method's first point is its start:
// evaluate them all first, so that a start whose first point fails has a
// penalty above converged values. False when none is usable (or global).
bool FirstPointReference(const Study& study, const OptimizeDesign& design, Evaluations& evaluations,
                         const std::vector<std::vector<double>>& initial, tbb::task_arena& arena,
                         double* reference) {
  if (IsGlobal(design.algorithm)) return false;
  const int n = static_cast<int>(study.variables.size());
  std::vector<Point> first(static_cast<size_t>(design.starts));
  arena.execute([&] {
    tbb::parallel_for(0, design.starts, 1, [&](int s) {
      if (evaluations.Stopping()) return;
      const CaseIdentifier identify(study.base);
      std::vector<double> values;
      for (int k = 0; k < n; ++k)
        values.push_back(study.variables[static_cast<size_t>(k)].AtUnit(
            initial[static_cast<size_t>(s)][static_cast<size_t>(k)]));
      first[static_cast<size_t>(s)] = evaluations.Get(s, 0, values, identify);
    });
  });
  bool has_reference = false;
  for (const Point& p : first) {
    if (!Usable(p)) continue;
    const double f = evaluations.Minimized(p.objective);
    *reference = has_reference ? std::max(*reference, f) : f;
    has_reference = true;
  }
  return has_reference;
}

// Every start of `shard` (all of them for the whole study), concurrently; each
// start's end into out->starts (in start order) and its best (minimized
// objective, unit point) into best_f and best_unit, indexed by start.
void RunStarts(const Study& study, const OptimizeDesign& design, Evaluations& evaluations,
               const std::vector<std::vector<double>>& initial, double reference,
               bool has_reference, const Shard& shard, tbb::task_arena& arena, OptimizeResult* out,
               std::vector<double>* best_f, std::vector<std::vector<double>>* best_unit) {
  std::vector<int> starts;
  for (int s = 0; s < design.starts; ++s) {
    if (shard.Holds(s)) starts.push_back(s);
  }
  out->starts.resize(starts.size());
  best_f->assign(static_cast<size_t>(design.starts), 0.0);
  best_unit->assign(static_cast<size_t>(design.starts), {});
  arena.execute([&] {
    tbb::parallel_for(0, static_cast<int>(starts.size()), 1, [&](int j) {
      const int s = starts[static_cast<size_t>(j)];
      StartRun run(study, design, evaluations, s, reference, has_reference);
      out->starts[static_cast<size_t>(j)] =
          run.Run(initial[static_cast<size_t>(s)], StartSeed(design.seed, s));
      (*best_f)[static_cast<size_t>(s)] = run.best_f();
      (*best_unit)[static_cast<size_t>(s)] = run.best_unit();
      evaluations.StartDone();
    });
  });
  evaluations.FinalProgress();
}

// The optimum: the best of the starts' best feasible points (the lowest
// start on a tie), and the points asked for and whether any start stopped.
void PickOptimum(const std::vector<double>& best_f, const Evaluations& evaluations,
                 OptimizeResult* out) {
  for (const OptimizeStart& s : out->starts) {
    out->calls += s.calls;
    if (s.reason == "interrupted") out->interrupted = true;
    if (s.best_case < 0) continue;
    const double f = best_f[static_cast<size_t>(s.start)];
    if (!out->found || f < evaluations.Minimized(out->objective)) {
      out->found = true;
      out->best_start = s.start;
      out->case_index = s.best_case;
      out->objective = s.best_objective;
      out->values = s.best_values;
    }
  }
}

// Moves the rows to their lowest askers (Evaluations::Reattribute) and the
// result's case indices with them; then the run's counters and errors.
void SettleEvaluations(Evaluations& evaluations, OptimizeResult* out) {
  const std::unordered_map<std::int64_t, std::int64_t> moved = evaluations.Reattribute();
  auto reattributed = [&](std::int64_t case_index) {
    const auto it = moved.find(case_index);
    return it == moved.end() ? case_index : it->second;
  };
  for (OptimizeStart& s : out->starts) {
    if (s.best_case >= 0) s.best_case = reattributed(s.best_case);
  }
  if (out->found) out->case_index = reattributed(out->case_index);
  out->evaluated = evaluations.evaluated();
  out->failed = evaluations.failed();
  out->replayed = evaluations.replayed();
  out->store_error = evaluations.store_error();
  out->input_error = evaluations.input_error();
  if (!out->store_error.empty() || !out->input_error.empty()) out->interrupted = false;
}

// The stored evaluations' count and, from the optimum's row, its identity and
// each constraint's value, margin and whether it is active (read anew: the
// run added the metric columns).
void ReadOptimumRow(ResultsStore& store, const Study& study, const OptimizeDesign& design,
                    const std::vector<std::string>& metrics, OptimizeResult* out) {
  std::string error;
  const std::optional<std::vector<StoredEvaluation>> stored =
      ReadOptimizerEvaluations(store, study.name, metrics, &error);
  if (!stored) {
    out->store_error = error;  // the study went from the store during the run
    return;
  }
  out->stored_cases = static_cast<std::int64_t>(stored->size());
  for (const StoredEvaluation& e : *stored) {
    if (!out->found || e.case_index != out->case_index) continue;
    out->identity = e.identity;
    for (size_t i = 0; i < design.constraints.size(); ++i) {
      ConstraintAtOptimum c;
      c.constraint = design.constraints[i];
      c.value = e.metrics[i + 1];
      c.margin = ConstraintMargin(c.constraint, c.value);
      c.active = std::abs(c.margin) <=
                 design.active_tolerance * std::max(std::abs(c.constraint.limit), 1.0);
      out->constraints.push_back(c);
    }
  }
}

}  // namespace

std::optional<OptimizeResult> RunOptimization(const Study& study, const OptimizeDesign& design,
                                              ResultsStore& store, std::int64_t study_id,
                                              std::int64_t writer_id,
                                              const OptimizeOptions& options, std::string* error) {
  const Clock::time_point begin = Clock::now();
  OptimizeResult out;
  const std::optional<StudyInfo> info = store.Info(study.name);
  if (!info) {
    *error = store.connection().path().string() + ": no study " + study.name;
    return std::nullopt;
  }
  EnsureOptimizerColumns(store.connection(), info->table);
  DeletePendingOptimizerCases(store.connection(), info->table);
  std::vector<std::string> metrics = {design.objective};
  for (const MetricConstraint& c : design.constraints) metrics.push_back(c.metric);
  const std::optional<std::vector<StoredEvaluation>> stored =
      ReadOptimizerEvaluations(store, study.name, metrics, error);
  if (!stored) return std::nullopt;

  Evaluations evaluations(study, design, store, *info, study_id, writer_id, options);
  evaluations.Preload(*stored);

  const std::vector<std::vector<double>> initial =
      InitialPoints(design, static_cast<int>(study.variables.size()));
  const int threads =
      options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(threads);
  double reference = 0.0;
  const bool has_reference =
      FirstPointReference(study, design, evaluations, initial, arena, &reference);

  std::vector<double> best_f;
  std::vector<std::vector<double>> best_unit;
  const bool sharded = options.shard.count > 1;
  RunStarts(study, design, evaluations, initial, reference, has_reference, options.shard, arena,
            &out, &best_f, &best_unit);
  PickOptimum(best_f, evaluations, &out);
  if (out.found && !sharded && !evaluations.Stopping()) {
    PostOptimal(study, design, evaluations, best_unit[static_cast<size_t>(out.best_start)],
                reference, has_reference, &out);
  }
  SettleEvaluations(evaluations, &out);
  ReadOptimumRow(store, study, design, metrics, &out);
  out.wall_s = Seconds(Clock::now() - begin);
  if (!sharded && !out.interrupted && out.store_error.empty() && out.input_error.empty()) {
    try {
      StoreOptimizeResult(store.connection(), study_id, OptimizeResultJson(study, design, out));
    } catch (const StoreError& e) {
      out.store_error = e.what();
    }
  }
  return out;
}

json OptimizeResultJson(const Study& study, const OptimizeDesign& design,
                        const OptimizeResult& result) {
  auto variables = [&](const std::vector<double>& values) {
    json v = json::object();
    for (size_t k = 0; k < values.size() && k < study.variables.size(); ++k)
      v[study.variables[k].name] = values[k];
    return v;
  };
  json out;
  out["objective"] = design.objective;
  out["sense"] = design.sense == Sense::kMinimize ? "minimize" : "maximize";
  out["algorithm"] = OptimizeAlgorithmName(design.algorithm);
  out["found"] = result.found;
  if (result.found) {
    out["case_index"] = result.case_index;
    out["identity"] = result.identity;
    out["values"] = variables(result.values);
    out["objective_value"] = result.objective;
    out["best_start"] = result.best_start;
  }
  json constraints = json::array();
  for (size_t i = 0; i < result.constraints.size(); ++i) {
    const ConstraintAtOptimum& c = result.constraints[i];
    constraints.push_back(
        {{"constraint", c.constraint.text},
         {"metric", c.constraint.metric},
         {"value", c.value},
         {"margin", c.margin},
         {"active", c.active},
         {"shadow_price", i < result.shadow_prices.size()
                              ? JsonMeasure(FiniteMeasure(result.shadow_prices[i]))
                              : json(nullptr)}});
  }
  if (!result.derivatives.empty()) {
    json d = json::object();
    for (size_t k = 0; k < result.derivatives.size() && k < study.variables.size(); ++k)
      d[study.variables[k].name] = JsonMeasure(FiniteMeasure(result.derivatives[k]));
    out["derivatives"] = d;
  }
  out["constraints"] = constraints;
  json starts = json::array();
  for (const OptimizeStart& s : result.starts) {
    json j = {{"start", s.start},
              {"initial", variables(s.initial)},
              {"reason", s.reason},
              {"calls", s.calls}};
    if (s.best_case >= 0) {
      j["best_case"] = s.best_case;
      j["best_objective"] = s.best_objective;
      j["best_values"] = variables(s.best_values);
    }
    starts.push_back(std::move(j));
  }
  out["starts"] = starts;
  out["calls"] = result.calls;
  out["evaluated"] = result.evaluated;
  out["replayed"] = result.replayed;
  out["stored_cases"] = result.stored_cases;
  return out;
}

}  // namespace sssp::sweep
