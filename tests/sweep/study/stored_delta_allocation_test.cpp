// What a worker's reading of a case's stored delta allocates, counted by the
// test support's counting operator new (a program of its own with the
// identity's allocation tests: see tests/sweep/identity/allocation_test.cpp).
#include <gtest/gtest.h>

#include <string>

#include "engine/input/json_case.h"
#include "sweep/study/expansion.h"
#include "tests/support/allocation_counter.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

// Once a study's keys have been seen, a case's input costs no allocation:
// the runner's share of a case's allocations (docs/performance.md).
TEST(StoredDeltaApplier, AllocatesNothingOnceItsKeysAreKnown) {
  const model::CaseInput base =
      input::ReadCasesFile(testing::TrialDeck(), nullptr, nullptr).front();
  StoredDeltaApplier applier(base);
  const std::string where = "case 1";
  applier.Apply(R"j({"orbiter.C(103)":20100.0,"booster.CTHRST":1.3})j", where);
  const long before = testing::AllocationCount();
  const model::CaseInput& input =
      applier.Apply(R"j({"orbiter.C(103)":20200.0,"booster.CTHRST":1.35})j", where);
  EXPECT_EQ(testing::AllocationCount() - before, 0);
  EXPECT_EQ(input.orbiter.Get("C", {103}), 20200.0);
  EXPECT_EQ(input.booster.Get("CTHRST"), 1.35);
}

}  // namespace
}  // namespace sssp::sweep
