// Main effects and two-factor interactions of a grid (sweep/analysis/
// grid_effects.h) on cases given by formula: an additive metric has no
// interaction share, a pure product of centred variables is all
// interaction, and failed cases are counted at their levels, never averaged.
#include <gtest/gtest.h>

#include <cmath>

#include "sweep/analysis/grid_effects.h"

namespace sssp::sweep {
namespace {

// x in {1, 2, 3}, y in {10, 20}, z in {0} (one level: a third grid variable
// with nothing to say), two cases per cell (w, not a grid variable, 0 and 1).
StudyHeader Header() {
  StudyHeader header;
  header.name = "formula";
  header.design_type = "grid";
  header.variables = header.read_variables = {"x", "y", "z", "w"};
  header.metrics = header.read_metrics = {"additive", "centred_product"};
  header.levels = {{"x", {1, 2, 3}}, {"y", {10, 20}}, {"z", {0}}};
  return header;
}

StoredCase Case(double x, double y, double w, bool failed = false) {
  StoredCase c;
  c.status = failed ? CaseStatus::kFailed : CaseStatus::kConverged;
  c.variable_values = {x, y, 0.0, w};
  if (!failed) c.metric_values = {2 * x + y + w, (x - 2) * (y - 15)};
  return c;
}

TEST(GridEffects, MainEffectsAreMeansMinimaAndMaximaOverTheOtherVariables) {
  GridEffectsAccumulator effects(Header());
  ASSERT_TRUE(effects.valid());
  for (double x : {1.0, 2.0, 3.0})
    for (double y : {10.0, 20.0})
      for (double w : {0.0, 1.0}) effects.Add(Case(x, y, w));
  effects.Add(Case(3, 20, 2, /*failed=*/true));
  const GridEffects g = effects.Finish();
  EXPECT_EQ(g.variables, (std::vector<std::string>{"x", "y", "z"}));
  EXPECT_EQ(g.cases, 13);
  EXPECT_EQ(g.converged, 12);
  EXPECT_EQ(g.failed, 1);
  const MainEffect* x = g.FindMain("x", "additive");
  ASSERT_NE(x, nullptr);
  ASSERT_EQ(x->levels.size(), 3u);
  // At x = 1: 2 + {10, 20} + {0, 1}: mean 17.5, min 12, max 23.
  EXPECT_EQ(x->levels[0].mean, 17.5);
  EXPECT_EQ(x->levels[0].min, 12.0);
  EXPECT_EQ(x->levels[0].max, 23.0);
  EXPECT_EQ(x->levels[0].converged, 4);
  EXPECT_EQ(x->levels[2].failed, 1);
  EXPECT_EQ(x->levels[2].converged, 4);
  const MainEffect* y = g.FindMain("y", "additive");
  ASSERT_NE(y, nullptr);
  EXPECT_EQ(y->levels[1].mean, 2 * 2.0 + 20 + 0.5);
  EXPECT_EQ(y->levels[1].failed, 1);
}

TEST(GridEffects, AnAdditiveMetricHasNoInteractionAndACentredProductIsAllInteraction) {
  GridEffectsAccumulator effects(Header());
  for (double x : {1.0, 2.0, 3.0})
    for (double y : {10.0, 20.0})
      for (double w : {0.0, 1.0}) effects.Add(Case(x, y, w));
  const GridEffects g = effects.Finish();
  const Interaction* additive = g.FindInteraction("x", "y", "additive");
  ASSERT_NE(additive, nullptr);
  ASSERT_TRUE(additive->share);
  EXPECT_NEAR(*additive->share, 0.0, 1e-12);
  EXPECT_EQ(additive->cells[0][1].mean, 2 * 1.0 + 20 + 0.5);
  EXPECT_EQ(additive->cells[0][1].converged, 2);
  const Interaction* product = g.FindInteraction("y", "x", "centred_product");
  ASSERT_NE(product, nullptr);
  ASSERT_TRUE(product->share);
  EXPECT_NEAR(*product->share, 1.0, 1e-12);
  // A variable of one level leaves nothing to share: undefined, not zero.
  const Interaction* with_z = g.FindInteraction("x", "z", "additive");
  ASSERT_NE(with_z, nullptr);
  EXPECT_FALSE(with_z->share);
}

TEST(GridEffects, TheShareIsTheInteractionSumOfSquaresOverTheTotal) {
  // m = x * y on x in {0, 1}, y in {0, 1, 2}: cells 0 0 0 / 0 1 2.
  // Grand mean 0.5; rows 0, 1; columns 0, 0.5, 1. SS_tot = 3.5; the additive
  // fit leaves residuals +-0.5, 0, -+0.5: SS_res = 1.0, share 1/3.5.
  const std::vector<std::vector<std::optional<double>>> means = {{0.0, 0.0, 0.0}, {0.0, 1.0, 2.0}};
  ASSERT_TRUE(InteractionShare(means));
  EXPECT_NEAR(*InteractionShare(means), 1.0 / 3.5, 1e-12);
  // An empty cell: the additive fit over the cells that remain.
  const std::vector<std::vector<std::optional<double>>> additive_gap = {
      {1.0, 2.0, std::nullopt}, {11.0, 12.0, 13.0}, {21.0, 22.0, 23.0}};
  ASSERT_TRUE(InteractionShare(additive_gap));
  EXPECT_NEAR(*InteractionShare(additive_gap), 0.0, 1e-12);
  // As many cells as the fit has terms: no residual to measure.
  EXPECT_FALSE(InteractionShare({{1.0, 2.0}, {3.0, std::nullopt}}));
  // Every cell equal: no variance to share.
  EXPECT_FALSE(InteractionShare({{5.0, 5.0}, {5.0, 5.0}}));
}

TEST(GridEffects, AValueOffTheLevelsIsCountedAndLeftOut) {
  GridEffectsAccumulator effects(Header());
  effects.Add(Case(1, 10, 0));
  effects.Add(Case(1.5, 10, 0));
  const GridEffects g = effects.Finish();
  EXPECT_EQ(g.off_level, 1);
  EXPECT_EQ(g.FindMain("x", "additive")->levels[0].converged, 1);
}

TEST(GridEffects, AStudyWithoutLevelsOrAMetricNotReadIsInvalid) {
  StudyHeader header = Header();
  header.levels.clear();
  EXPECT_FALSE(GridEffectsAccumulator(header).valid());
  EXPECT_FALSE(GridEffectsAccumulator(Header(), {"no_such_lb"}).valid());
}

}  // namespace
}  // namespace sssp::sweep
