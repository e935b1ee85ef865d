#include "engine/model/case_input.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <vector>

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

// The per-pass readers name their parameters as template arguments; a read so
// named is the read by a run-time name: the same element, the same recorded
// read (which decides what a GIS trial rebuilds) and the same errors, in
// whichever block the set is.
TEST(ParameterSet, ANameGivenWhenCompilingReadsAsTheSameNameAtRunTime) {
  ParameterSet set(Block::kData1);
  set.Set("STEP", {3}, 1.25);
  set.Set("LAT", {}, 28.5);
  EXPECT_EQ(set.Get<"STEP">({3}), set.Get("STEP", {3}));
  EXPECT_EQ(set.Get<"STEP">({3}), 1.25);
  EXPECT_EQ(set.Get<"LAT">(), 28.5);

  std::vector<std::uint32_t> by_name(set.storage().size(), 0);
  std::vector<std::uint32_t> by_template(set.storage().size(), 0);
  set.RecordReads(&by_name, 1);
  set.Get("STEP", {3});
  set.RecordReads(&by_template, 1);
  set.Get<"STEP">({3});
  set.RecordReads(nullptr, 0);
  EXPECT_EQ(by_template, by_name);
  EXPECT_EQ(std::count(by_template.begin(), by_template.end(), 1u), 1);

  EXPECT_EQ(set.Get<"STEP">({1}), set.Get("STEP", {1}));
  EXPECT_EQ(set.Get<"STEP">({15}), set.Get("STEP", {15}));
  EXPECT_THROW(set.Get<"STEP">({0}), std::out_of_range);
  EXPECT_THROW(set.Get<"STEP">({16}), std::out_of_range);
  EXPECT_THROW(set.Get<"LAT">({1}), std::out_of_range);
  EXPECT_THROW(set.Get<"STEP">({1, 1}), std::out_of_range);
  EXPECT_THROW(set.Get<"NOPE">(), std::out_of_range);
  const ParameterSet data3(Block::kData3);
  EXPECT_THROW(data3.Get<"STEP">({1}), std::out_of_range);  // a $DATA1 name only
  EXPECT_EQ(data3.Get<"C">({103}), data3.Get("C", {103}));
  EXPECT_THROW(set.Get<"C">({103}), std::out_of_range);  // C is $DATA3's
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
