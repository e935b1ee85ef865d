// What identifying a study's case and writing its inputs allocate, counted by
// the test support's counting operator new. A program of its own: the
// ThreadSanitizer build runs sweep_test, and its runtime defines operator new
// itself, so sweep_test must not link the counting one.
#include <gtest/gtest.h>

#include <string>

#include "engine/input/json_case.h"
#include "sweep/identity/case_identity.h"
#include "sweep/study/expansion.h"
#include "tests/support/allocation_counter.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

// A study's case changes a few elements of the base; identifying it makes
// only its identity's text (a payload variant of the trial deck changes one
// element of the orbiter's C array, whose other changed elements the
// identity's canonical text holds as well).
TEST(CaseIdentifier, AStudyCaseAllocatesOnlyItsIdentity) {
  const model::CaseInput base =
      input::ReadCasesFile(testing::TrialDeck(), nullptr, nullptr).front();
  const CaseIdentifier identify(base);
  model::CaseInput c = base;
  c.orbiter.Set("C", {103}, 20100.0);
  c.orbiter.Set("C", {104}, -0.0);
  const std::string expected = CaseIdentity(c);
  const long before = testing::AllocationCount();
  const std::string identity = identify(c);
  const long allocations = testing::AllocationCount() - before;
  EXPECT_EQ(identity, expected);
  EXPECT_LE(allocations, 1);
}

// Once its text has grown, writing a row's inputs allocates nothing.
TEST(WriteInputDelta, ReusesItsStorage) {
  const model::CaseInput base =
      input::ReadCasesFile(testing::TrialDeck(), nullptr, nullptr).front();
  std::string text;
  model::CaseInput c = base;
  c.orbiter.Set("C", {103}, 20100.0);
  WriteInputDelta(c, base, &text);
  c.orbiter.Set("C", {103}, 20200.0);
  const long before = testing::AllocationCount();
  WriteInputDelta(c, base, &text);
  EXPECT_EQ(testing::AllocationCount() - before, 0);
  EXPECT_EQ(text, "{\"orbiter.C(103)\":20200.0}");
}

}  // namespace
}  // namespace sssp::sweep
