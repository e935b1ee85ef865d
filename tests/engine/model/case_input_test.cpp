#include "engine/model/case_input.h"

#include <gtest/gtest.h>

namespace sssp::model {
namespace {

TEST(ParameterSet, StartsAtCompiledValuesAndResets) {
  ParameterSet set(Block::kData1);
  set.Set("LAT", {}, 28.5);
  set.Set("STEP", {3}, 1.0);
  EXPECT_EQ(set.Get("LAT"), 28.5);
  EXPECT_EQ(set.Get("STEP", {3}), 1.0);
  EXPECT_NE(set, ParameterSet(Block::kData1));
  set.ResetToDefaults();
  EXPECT_EQ(set, ParameterSet(Block::kData1));
}

TEST(ParameterSet, RejectsUnknownNamesAndSubscripts) {
  ParameterSet set(Block::kData3);
  EXPECT_THROW(set.Get("NOPE"), std::out_of_range);
  EXPECT_THROW(set.Get("C", {301}), std::out_of_range);
  EXPECT_THROW(set.Get("C", {1, 1}), std::out_of_range);
}

// Manual §4.1.2.2: the $DATA2 print flag MPRNT from JO and JB.
TEST(PrintFlags, MprntTableOfTheManual) {
  for (int jo : {1, 2}) {
    for (int jb : {1, 2}) EXPECT_EQ(EffectiveMprnt(jo, jb, 0, 1), 1);  // MPRNTB
  }
  EXPECT_EQ(EffectiveMprnt(0, 1, 1, 0), 0);  // MPRNTB
  EXPECT_EQ(EffectiveMprnt(0, 2, 0, 1), 1);  // MPRNTB
  EXPECT_EQ(EffectiveMprnt(1, 0, 1, 0), 1);  // MPRNTO
  EXPECT_EQ(EffectiveMprnt(2, 0, 0, 1), 0);  // MPRNTO
  EXPECT_EQ(EffectiveMprnt(0, 0, 1, 1), 0);
}

TEST(ChangedRuns, GroupsTablesButNotCoefficients) {
  ParameterSet base(Block::kData1);
  ParameterSet set = base;
  set.Set("ATMC", {1}, 1.0);
  set.Set("ATMC", {2}, 1.0);
  set.Set("ATMC", {4}, 1.0);
  const ParameterSpec& atmc = *ParameterRegistry::Get().Find(Block::kData1, "ATMC");
  auto runs = ChangedRuns(set, base, atmc);
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].first, 0);
  EXPECT_EQ(runs[0].end, 2);
  EXPECT_EQ(runs[1].first, 3);

  ParameterSet stage(Block::kData3);
  ParameterSet coefficients = stage;
  coefficients.Set("C", {67}, 1.0);
  coefficients.Set("C", {68}, 2.0);
  const ParameterSpec& c = *ParameterRegistry::Get().Find(Block::kData3, "C");
  EXPECT_EQ(ChangedRuns(coefficients, stage, c).size(), 2u);
}

TEST(Scopes, NameBlocksAndSets) {
  CaseInput input;
  EXPECT_EQ(ScopeName(Scope::kBooster), "booster");
  EXPECT_EQ(ScopeBlock(Scope::kBooster), Block::kData3);
  EXPECT_EQ(ScopeBlock(Scope::kTrajectory), Block::kData1);
  EXPECT_EQ(&ScopeSet(input, Scope::kSynthesis), &input.synthesis);
}

}  // namespace
}  // namespace sssp::model
