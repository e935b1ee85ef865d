// Heap allocations of a case: none inside a flight's steps, and few per case
// in a worker whose workspace is warm (the model is Drake's no-malloc test: a
// counting operator new around the code under test).
#include <gtest/gtest.h>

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

// A worker's case, once its workspace is warm: the allocations of
// EvaluateCase, the result it returns included. The bound is today's figure
// (226 a case: the summary metrics' names are about 50 of them, the GIS
// blocks' outcomes and definitions most of the rest) with a little room, so
// that a change that allocates more per case shows; docs/performance.md.
TEST(CaseAllocations, AWarmWorkerAllocatesLittlePerCase) {
  const model::CaseInput base = TrialCase();
  SynthesisWorkspace workspace;
  long allocations = 0;
  constexpr int kCases = 6, kWarmUp = 2;
  for (int i = 0; i < kCases; ++i) {
    model::CaseInput input = base;
    input.orbiter.Set("C", {103}, 20000.0 + 500.0 * i);  // payload variants, as a study's
    const long before = ::sssp::testing::AllocationCount();
    const CaseResult r = EvaluateCase(input, CaseBudget{}, EvaluationMode::kSynthesis, &workspace);
    const long made = ::sssp::testing::AllocationCount() - before;
    ASSERT_TRUE(r.succeeded()) << r.message;
    std::printf("case %d: %ld allocations\n", i, made);
    if (i >= kWarmUp) allocations += made;
  }
  const double per_case = static_cast<double>(allocations) / (kCases - kWarmUp);
  std::printf("a warm worker's case: %.1f allocations\n", per_case);
  EXPECT_LE(per_case, 240.0);
}

}  // namespace
}  // namespace sssp::synthesis
