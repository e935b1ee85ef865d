// Failed cases are infeasible points (stored with their code; NLopt sees a
// penalty, never a NaN), a start with no feasible point says so, and a
// stopped run resumes from its stored evaluations, and a point two starts ask
// for is stored under the lower start on any run: checked with an evaluator
// that stands in for the engine, so each test is quick.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "sweep/store/sqlite.h"
#include "tests/support/child_process.h"
#include "tests/support/test_paths.h"
#include "tests/sweep/optimize/optimize_test_support.h"

namespace sssp::sweep {
namespace {

using testing::Parabola;
using testing::QueryValue;
using testing::RunOptimizeFile;
using testing::ScratchDir;
using testing::WriteOptimizeStudy;

const char* const kVariables = testing::kLiftoffTwAndBoosterMrVariables;

TEST(OptimizeFailures, FailedCasesAreStoredInfeasiblePointsAndTheOptimumAvoidsThem) {
  const auto dir = ScratchDir();
  // Half the T/W range fails, the optimum (1.31) near its edge.
  for (const char* algorithm : {"bobyqa", "sbplx", "cobyla", "direct_l"}) {
    SCOPED_TRACE(algorithm);
    const auto file = WriteOptimizeStudy(
        dir, std::string("fail_") + algorithm, "baseline-25klb.deck", kVariables,
        std::string(
            R"({"type": "optimize", "minimize": "glow_lb", "starts": 3, "seed": 2, "algorithm": ")") +
            algorithm + "\"}");
    OptimizeOptions options;
    options.evaluator = Parabola(1.32);
    const OptimizeResult result =
        RunOptimizeFile(file, dir / (std::string(algorithm) + ".sqlite"), options);
    ASSERT_TRUE(result.found);
    EXPECT_NEAR(result.values[0], 1.31, 0.002);
    EXPECT_NEAR(result.values[1], 2.7, 0.02);
    EXPECT_GT(result.failed, 0) << "the test needs failed points";
    Connection c(dir / (std::string(algorithm) + ".sqlite"), OpenMode::kReadOnly);
    Statement failed(c, "SELECT COUNT(*) FROM study_fail_" + std::string(algorithm) +
                            " WHERE status = 'failed' AND failure_code = 'subterranean_flight'"
                            " AND role = 'optimizer' AND optimizer_start IS NOT NULL");
    failed.Step();
    EXPECT_EQ(failed.Int(0), result.failed);
  }
}

TEST(OptimizeFailures, AStartThatFindsNoFeasiblePointEndsWithThatReason) {
  const auto dir = ScratchDir();
  const auto file = WriteOptimizeStudy(dir, "nothing", "baseline-25klb.deck", kVariables,
                                       R"({"type": "optimize", "minimize": "glow_lb", "starts": 2,
                                           "constraints": [{"metric": "max_q_psf", "max": 100}]})");
  OptimizeOptions options;
  options.evaluator = Parabola(1.32);
  const OptimizeResult result = RunOptimizeFile(file, dir / "o.sqlite", options);
  EXPECT_FALSE(result.found);
  ASSERT_EQ(result.starts.size(), 2u);
  for (const OptimizeStart& s : result.starts) {
    EXPECT_EQ(s.reason, "no_feasible_point");
    EXPECT_EQ(s.best_case, -1);
  }
}

TEST(OptimizeFailures, AStoppedRunResumesFromTheStoreAndReachesTheSameOptimum) {
  const auto dir = ScratchDir();
  const auto file =
      WriteOptimizeStudy(dir, "resume", "baseline-25klb.deck", kVariables,
                         R"({"type": "optimize", "minimize": "glow_lb", "starts": 3, "seed": 4,
          "constraints": [{"metric": "max_q_psf", "max": 860}]})");
  std::atomic<int> whole_calls{0};
  OptimizeOptions whole;
  whole.evaluator = Parabola(1.40, &whole_calls);
  const OptimizeResult reference = RunOptimizeFile(file, dir / "whole.sqlite", whole);
  ASSERT_TRUE(reference.found);
  EXPECT_EQ(reference.evaluated, whole_calls.load());

  // Stopped (as SIGINT stops it) after 25 evaluations, then run again.
  std::atomic<int> calls{0};
  std::atomic<bool> stop{false};
  OptimizeOptions first;
  first.stop = &stop;
  const CaseEvaluator parabola = Parabola(1.40);
  first.evaluator = [&](const model::CaseInput& input, const synthesis::CaseBudget& budget,
                        synthesis::EvaluationMode mode) {
    if (calls.fetch_add(1) + 1 >= 25) stop = true;
    return parabola(input, budget, mode);
  };
  const OptimizeResult stopped = RunOptimizeFile(file, dir / "resumed.sqlite", first);
  EXPECT_TRUE(stopped.interrupted);
  std::atomic<int> more{0};
  OptimizeOptions second;
  second.evaluator = Parabola(1.40, &more);
  const OptimizeResult resumed = RunOptimizeFile(file, dir / "resumed.sqlite", second);
  ASSERT_TRUE(resumed.found);
  EXPECT_EQ(resumed.case_index, reference.case_index);
  std::uint64_t a = 0, b = 0;
  std::memcpy(&a, &reference.objective, sizeof a);
  std::memcpy(&b, &resumed.objective, sizeof b);
  EXPECT_EQ(a, b);
  EXPECT_GT(resumed.replayed, 0);
  // No case evaluated twice: the two runs together evaluated what one did.
  EXPECT_EQ(calls.load() + more.load(), whole_calls.load());
  EXPECT_EQ(resumed.stored_cases, reference.stored_cases);
}

// GLOW falling with T/W: every start climbs to the upper bound, so the starts
// all ask for that one point, each at its own iteration.
CaseEvaluator Downhill() {
  return
      [](const model::CaseInput& input, const synthesis::CaseBudget&, synthesis::EvaluationMode) {
        synthesis::CaseResult r;
        r.metrics = {{"glow_lb", 3e6 - 1e6 * input.booster.Get("CTHRST")}};
        return r;
      };
}

// Two starts of BOBYQA on one variable; start 1 begins nearer the upper bound.
std::filesystem::path WriteDownhillStudy(const std::filesystem::path& dir, int max_evaluations) {
  return WriteOptimizeStudy(
      dir, "shared", "baseline-25klb.deck",
      R"([{"name": "liftoff_tw", "parameter": "booster.CTHRST", "range": {"from": 1.15, "to": 1.45}}])",
      R"({"type": "optimize", "minimize": "glow_lb", "algorithm": "bobyqa", "starts": 2, "seed": 1,
          "max_evaluations": )" +
          std::to_string(max_evaluations) + "}");
}

// Every stored row: case_index, start, iteration and identity.
std::vector<std::string> Attribution(const std::filesystem::path& db) {
  Connection c(db, OpenMode::kReadOnly);
  Statement s(c,
              "SELECT case_index, optimizer_start, optimizer_iteration, identity FROM study_shared"
              " ORDER BY case_index");
  std::vector<std::string> out;
  while (s.Step()) {
    out.push_back(std::to_string(s.Int(0)) + " " + std::to_string(s.Int(1)) + "/" +
                  std::to_string(s.Int(2)) + " " + s.Text(3));
  }
  return out;
}

// The start that the row at the upper bound is stored under.
std::string StartAtTheBound(const std::filesystem::path& db) {
  return QueryValue(db,
                    "SELECT group_concat(optimizer_start) FROM study_shared WHERE liftoff_tw ="
                    " (SELECT MAX(liftoff_tw) FROM study_shared)");
}

TEST(OptimizeAttribution, APointTwoStartsAskForCarriesTheLowestStartAndIterationOnAnyRun) {
  const auto dir = ScratchDir();
  OptimizeOptions one, two;
  one.threads = 1;
  two.threads = 2;
  one.evaluator = two.evaluator = Downhill();
  const auto study = WriteDownhillStudy(dir, 100);
  ASSERT_TRUE(RunOptimizeFile(study, dir / "one.sqlite", one).found);
  ASSERT_TRUE(RunOptimizeFile(study, dir / "two.sqlite", two).found);
  const std::vector<std::string> reference = Attribution(dir / "one.sqlite");
  EXPECT_EQ(StartAtTheBound(dir / "one.sqlite"), "0") << "start 0 asks for it too";
  EXPECT_EQ(Attribution(dir / "two.sqlite"), reference);

  // An earlier run, ended before start 0 got to the bound, stored that point
  // under start 1; the full run over its store gives it start 0's iteration.
  const auto resumed = dir / "resumed.sqlite";
  RunOptimizeFile(WriteDownhillStudy(dir, 5), resumed, two);
  ASSERT_EQ(StartAtTheBound(resumed), "1") << "the test needs start 1 there first";
  const OptimizeResult result = RunOptimizeFile(WriteDownhillStudy(dir, 100), resumed, two);
  EXPECT_EQ(Attribution(resumed), reference);
  EXPECT_EQ(StartAtTheBound(resumed), "0");
  // The result names the row where it now is.
  ASSERT_TRUE(result.found);
  EXPECT_EQ(QueryValue(resumed, "SELECT COUNT(*) FROM study_shared WHERE case_index = " +
                                    std::to_string(result.case_index) +
                                    " AND liftoff_tw = (SELECT MAX(liftoff_tw) FROM study_shared)"),
            "1");
  // A run stopped mid-way (as SIGINT stops it) on 2 threads, then run again.
  const auto stopped = dir / "stopped.sqlite";
  std::atomic<int> calls{0};
  std::atomic<bool> stop{false};
  OptimizeOptions first = two;
  first.stop = &stop;
  const CaseEvaluator downhill = Downhill();
  first.evaluator = [&](const model::CaseInput& input, const synthesis::CaseBudget& budget,
                        synthesis::EvaluationMode mode) {
    if (calls.fetch_add(1) + 1 >= 6) stop = true;
    return downhill(input, budget, mode);
  };
  EXPECT_TRUE(RunOptimizeFile(study, stopped, first).interrupted);
  ASSERT_TRUE(RunOptimizeFile(study, stopped, two).found);
  EXPECT_EQ(Attribution(stopped), reference);
}

// A study the store does not hold is a refusal the caller reports (sssp
// study run prints it and exits 5), not an exception.
TEST(OptimizeFailures, AStudyTheStoreDoesNotHoldIsRefusedWithTheDatabasesName) {
  const auto dir = ScratchDir();
  const auto file = WriteOptimizeStudy(dir, "unregistered", "baseline-25klb.deck", kVariables,
                                       R"({"type": "optimize", "minimize": "glow_lb"})");
  const Study study = ReadStudyFile(file);
  const OptimizeDesign design = ReadOptimizeDesign(study);
  ResultsStore store(dir / "empty.sqlite");
  OptimizeOptions options;
  std::atomic<int> calls{0};
  options.evaluator = Parabola(2.0, &calls);
  std::string error;
  std::optional<OptimizeResult> result;
  EXPECT_NO_THROW(result = RunOptimization(study, design, store, 1, 1, options, &error));
  EXPECT_FALSE(result);
  EXPECT_EQ(error, (dir / "empty.sqlite").string() + ": no study unregistered");
  EXPECT_EQ(calls.load(), 0);
}

}  // namespace
}  // namespace sssp::sweep
