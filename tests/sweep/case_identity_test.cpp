#include "sweep/identity/case_identity.h"

#include <gtest/gtest.h>

namespace sssp::sweep {
namespace {

TEST(CaseIdentity, DependsOnInputsOnly) {
  model::CaseInput a;
  a.synthesis.Set("IDVEL", {}, 30500.0);
  model::CaseInput b = a;
  b.title = "ANOTHER TITLE";
  b.print.MPRNTO = 1;
  EXPECT_EQ(CaseIdentity(a), CaseIdentity(b));  // titles and print flags do not change results
  b.trajectory.Set("LAT", {}, 28.5);
  EXPECT_NE(CaseIdentity(a), CaseIdentity(b));
  b.trajectory.Set("LAT", {}, 34.5815);  // back to the compiled value
  EXPECT_EQ(CaseIdentity(a), CaseIdentity(b));
  EXPECT_EQ(CaseIdentity(a).size(), 16u);
}

TEST(CaseIdentity, StagesAreDistinguished) {
  model::CaseInput a, b;
  a.orbiter.Set("C", {103}, 25000.0);
  b.booster.Set("C", {103}, 25000.0);
  EXPECT_NE(CaseIdentity(a), CaseIdentity(b));
}

TEST(Fnv1a64, KnownVectors) {
  EXPECT_EQ(Fnv1a64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(Fnv1a64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_EQ(Fnv1a64("foobar"), 0x85944171f73967e8ull);
}

}  // namespace
}  // namespace sssp::sweep
