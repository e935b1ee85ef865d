// Heap allocations of a case: none inside a flight's steps, and few per case
// in a worker whose workspace is warm (the model is Drake's no-malloc test: a
// counting operator new around the code under test).
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>
#include <memory>

#include "engine/input/json_case.h"
#include "engine/synthesis/case_evaluation.h"
#include "engine/synthesis/synthesis.h"
#include "tests/support/allocation_counter.h"
#include "tests/support/test_paths.h"

namespace sssp::synthesis {
namespace {

namespace tr = sssp::trajectory;

// A warm worker's case (AWarmWorkerAllocatesLittlePerCase): at most 20, the
// bound issue 31 set (18 today: the synthesis's run and its result's $DATA1,
// the stage sizings' solve histories, the GIS solvers' convergence messages;
// docs/performance.md).
constexpr double kWarmCaseAllocationBound = 20.0;

model::CaseInput TrialCase() {
  const auto cases = input::ReadCasesFile(testing::TrialDeck(), nullptr);
  EXPECT_EQ(cases.size(), 1u);
  return cases.front();
}

// Counts the allocations made between one printed point of a section and the
// next: the steps of the section. Allocates nothing itself.
class StepAllocations final : public tr::FlightRecorder {
 public:
  void Record(Point point, int, double, const tr::State&, const tr::FlightModel&) override {
    const long now = ::sssp::testing::AllocationCount();
    if (point != Point::kSectionStart) {
      allocations_ += now - last_;
      ++points_;
    }
    last_ = now;
  }
  long allocations_ = 0;
  long points_ = 0;

 private:
  long last_ = 0;
};

TEST(CaseAllocations, TheCounterSeesAllocations) {
  const long before = ::sssp::testing::AllocationCount();
  auto probe = std::make_unique<int>(1);
  EXPECT_GT(::sssp::testing::AllocationCount(), before);
}

// Every step of the printed flights (the final ascent, and with PRNTX(2) every
// pass's) between a section's start and its end allocates nothing.
TEST(CaseAllocations, AFlightsStepsAllocateNothing) {
  model::CaseInput input = TrialCase();
  input.synthesis.Set("PRNTX", {2}, 1.0);  // every pass's ascent is recorded
  StepAllocations steps;
  SynthesisWorkspace workspace;
  const SynthesisResult r = Synthesize(input, SynthesisBudget{}, &steps, &workspace);
  ASSERT_TRUE(r.succeeded()) << r.message;
  EXPECT_GT(steps.points_, 20);
  EXPECT_EQ(steps.allocations_, 0) << "over " << steps.points_ << " printed points";
}

// A worker's case, once its workspace and its result are warm: the
// allocations of EvaluateCase into the result the worker keeps.
// docs/performance.md gives the figure and what is left of it.
TEST(CaseAllocations, AWarmWorkerAllocatesLittlePerCase) {
  const model::CaseInput base = TrialCase();
  SynthesisWorkspace workspace;
  CaseResult r;
  model::CaseInput input = base;
  long allocations = 0;
  constexpr int kCases = 6, kWarmUp = 2;
  for (int i = 0; i < kCases; ++i) {
    input = base;  // storage kept: a copy-assignment of equal sizes
    input.orbiter.Set("C", {103}, 20000.0 + 500.0 * i);  // payload variants, as a study's
    const long before = ::sssp::testing::AllocationCount();
    EvaluateCase(input, CaseBudget{}, EvaluationMode::kSynthesis, &workspace, nullptr, nullptr, &r);
    const long made = ::sssp::testing::AllocationCount() - before;
    ASSERT_TRUE(r.succeeded()) << r.message;
    std::printf("case %d: %ld allocations\n", i, made);
    if (i >= kWarmUp) allocations += made;
  }
  const double per_case = static_cast<double>(allocations) / (kCases - kWarmUp);
  std::printf("a warm worker's case: %.1f allocations\n", per_case);
  EXPECT_LE(per_case, kWarmCaseAllocationBound);
}

// The result filled in place is the result returned, metric for metric and
// bit for bit, whatever the kept result held before (a failed case, here).
TEST(CaseAllocations, AResultFilledInPlaceIsTheResultReturned) {
  const model::CaseInput base = TrialCase();
  SynthesisWorkspace workspace;
  CaseResult kept;
  CaseBudget too_little;
  too_little.max_rhs_evaluations = 3000;  // spent in the first passes' ascents
  EvaluateCase(base, too_little, EvaluationMode::kSynthesis, &workspace, nullptr, nullptr, &kept);
  EXPECT_EQ(kept.failure_code, "budget_exceeded");
  for (double payload_lb : {20000.0, 27000.0}) {
    model::CaseInput input = base;
    input.orbiter.Set("C", {103}, payload_lb);
    EvaluateCase(input, CaseBudget{}, EvaluationMode::kSynthesis, &workspace, nullptr, nullptr,
                 &kept);
    const CaseResult fresh = EvaluateCase(input, CaseBudget{}, EvaluationMode::kSynthesis);
    EXPECT_EQ(kept.failure_code, fresh.failure_code);
    EXPECT_EQ(kept.message, fresh.message);
    EXPECT_EQ(kept.iterations, fresh.iterations);
    EXPECT_EQ(kept.rhs_evaluations, fresh.rhs_evaluations);
    EXPECT_EQ(kept.integration_steps, fresh.integration_steps);
    EXPECT_EQ(kept.notes, fresh.notes);
    ASSERT_EQ(kept.metrics.size(), fresh.metrics.size());
    for (size_t i = 0; i < fresh.metrics.size(); ++i) {
      EXPECT_EQ(kept.metrics[i].name, fresh.metrics[i].name);
      EXPECT_EQ(std::bit_cast<std::uint64_t>(kept.metrics[i].value),
                std::bit_cast<std::uint64_t>(fresh.metrics[i].value))
          << fresh.metrics[i].name;
    }
  }
}

}  // namespace
}  // namespace sssp::synthesis
