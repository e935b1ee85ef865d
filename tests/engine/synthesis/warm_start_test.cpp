// Opt-in warm starts (docs/synthesis.md, "Warm starts"): a case seeded with
// the trial baseline's converged state still meets the original's
// convergence tolerances and lands within the documented bound of its cold
// result; what a case sets itself is never overwritten by the seed.
#include "engine/synthesis/warm_start.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/input/json_case.h"
#include "engine/model/parameter_registry.h"
#include "engine/synthesis/case_evaluation.h"
#include "engine/synthesis/synthesis.h"
#include "tests/support/expect_close.h"
#include "tests/support/test_paths.h"

namespace sssp::synthesis {
namespace {

// The bounds docs/synthesis.md states for a warm result against its cold one.
// Both meet the same tolerances from different starts, so they differ by at
// most twice each tolerance: the vehicle's weights and sizes by 2 TOLMU
// (relative; the passes close the orbiter mass ratio to TOLMU), the GIS end
// conditions by 2 ECT. Every other quantity of the flown trajectory (the
// staging flight-path angle the most) within the measured 0.3 %, asserted at 0.5 %.
constexpr double kOtherRelativeBound = 5e-3;

model::CaseInput Baseline() {
  auto cases = input::ReadCasesFile(
      testing::SourceDir() / "studies" / "decks" / "baseline-25klb.deck", nullptr);
  EXPECT_EQ(cases.size(), 1u);
  return cases.front();
}

WarmStart BaseState(const model::CaseInput& base) {
  WarmStart state;
  const SynthesisResult r = Synthesize(base, SynthesisBudget{}, nullptr, nullptr, nullptr, &state);
  EXPECT_TRUE(r.succeeded()) << r.message;
  return state;
}

// The converging pass (the one before the printing pass) met TOLMU, and every
// GIS block of the final ascent converged (met its ECT).
void ExpectMeetsTolerances(const SynthesisResult& r) {
  ASSERT_TRUE(r.succeeded()) << SynthesisFailureName(r.failure) << ": " << r.message;
  ASSERT_GE(r.passes.size(), 2u);
  EXPECT_LT(r.passes[r.passes.size() - 2].tolerance, r.options.TOLMU);
  for (const auto& b : r.ascent_blocks)
    EXPECT_EQ(b.result, trajectory::GisStepType::kConverged) << "block " << b.block;
}

TEST(WarmStart, TheBaseStateHoldsItsSteeringStagesAndSlopes) {
  const model::CaseInput base = Baseline();
  const WarmStart state = BaseState(base);
  ASSERT_TRUE(state.has_synthesis_state);
  const model::ParameterSpec* pitx =
      model::ParameterRegistry::Get().Find(model::Block::kData1, "PITX");
  bool has_pitx = false;
  for (const CarriedElement& e : state.steering) has_pitx |= e.spec == pitx && e.flat_index == 0;
  EXPECT_TRUE(has_pitx) << "block 1 iterates PITX(1)";
  ASSERT_FALSE(state.orbiter_elements.empty());
  EXPECT_EQ(state.orbiter_elements.front().spec->name, "WGROSS");
  EXPECT_NE(state.orbiter_elements.front().converged_value,
            state.orbiter_elements.front().input_value);
  EXPECT_GT(state.orbiter_mass_ratio, 1.0);
  EXPECT_GT(state.design_q_psf, 0.0);
  EXPECT_GT(state.predictor.f_previous, 0.0);
}

TEST(WarmStart, ASeededCaseKeepsWhatItSetsItself) {
  const model::CaseInput base = Baseline();
  const WarmStart state = BaseState(base);
  ASSERT_FALSE(state.steering.empty());
  const CarriedElement& e = state.steering.front();
  model::ParameterSet own = base.trajectory;
  own.Set(*e.spec, e.flat_index, e.input_value + 0.25);  // the case sets it itself
  model::ParameterSet seeded = own;
  SeedElements(state.steering, own, &seeded);
  EXPECT_EQ(seeded.Get(*e.spec, e.flat_index), e.input_value + 0.25);
  model::ParameterSet plain = base.trajectory;
  EXPECT_EQ(SeedElements(state.steering, base.trajectory, &plain),
            static_cast<int>(state.steering.size()));
  EXPECT_EQ(plain.Get(*e.spec, e.flat_index), e.converged_value);
}

// The corners of studies/tw-isp-grid.json: liftoff T/W 1.2 and 1.5 by
// orbiter vacuum Isp 440 s and 470 s, each warm from the baseline.
TEST(WarmStart, WarmCasesMeetTheTolerancesAndStayCloseToCold) {
  const model::CaseInput base = Baseline();
  const WarmStart state = BaseState(base);
  for (double tw : {1.2, 1.5}) {
    for (double isp : {440.0, 470.0}) {
      model::CaseInput input = base;
      input.booster.Set("CTHRST", {}, tw);
      for (int k = 5; k <= 7; ++k) input.synthesis.Set("IVACO", {k}, isp);
      SCOPED_TRACE("T/W " + std::to_string(tw) + ", Isp " + std::to_string(isp));
      const SynthesisResult cold = Synthesize(input, SynthesisBudget{});
      const SynthesisResult warm = Synthesize(input, SynthesisBudget{}, nullptr, nullptr, &state);
      ExpectMeetsTolerances(cold);
      ExpectMeetsTolerances(warm);
      const double tolmu = cold.options.TOLMU;
      SSSP_EXPECT_CLOSE(warm.glow_lb, cold.glow_lb, 0.0, 2.0 * tolmu);
      SSSP_EXPECT_CLOSE(warm.orbiter.gross_weight_lb, cold.orbiter.gross_weight_lb, 0.0,
                        2.0 * tolmu);
      SSSP_EXPECT_CLOSE(warm.booster.gross_weight_lb, cold.booster.gross_weight_lb, 0.0,
                        2.0 * tolmu);
      SSSP_EXPECT_CLOSE(warm.orbiter_mass_ratio, cold.orbiter_mass_ratio, 0.0, 2.0 * tolmu);
      // Through the case-evaluation door too: every metric within its bound.
      const CaseResult c = EvaluateCase(input, CaseBudget{}, EvaluationMode::kSynthesis);
      const CaseResult w =
          EvaluateCase(input, CaseBudget{}, EvaluationMode::kSynthesis, nullptr, &state);
      ASSERT_EQ(c.metrics.size(), w.metrics.size());
      const model::ParameterSet& d1 = input.trajectory;
      for (size_t i = 0; i < c.metrics.size(); ++i) {
        const std::string& name = c.metrics[i].name;
        ASSERT_EQ(name, w.metrics[i].name);
        const double cv = c.metrics[i].value, wv = w.metrics[i].value;
        if (name == "trajectories_flown" || name == "synthesis_passes" || name == "stage_sizings")
          continue;  // the counters are what a warm start changes
        if (name == "staging_q_psf") {
          // Block 1 ends on log10 q within ECT1(1).
          SSSP_EXPECT_CLOSE(wv, cv, 0.0, 2.0 * (std::pow(10.0, d1.Get("ECT1", {1})) - 1.0));
        } else if (name == "injection_altitude_ft") {
          SSSP_EXPECT_CLOSE(wv, cv, 2.0 * d1.Get("ECT1", {2}), 0.0);
        } else if (name == "injection_flight_path_angle_deg") {
          SSSP_EXPECT_CLOSE(wv, cv, 2.0 * d1.Get("ECT2", {2}), 0.0);
        } else if (name.ends_with("_lb") || name.ends_with("_ft3") || name.ends_with("_ft2") ||
                   name.ends_with("_ratio")) {
          EXPECT_TRUE(testing::IsClose(wv, cv, 0.0, 2.0 * tolmu)) << name;
        } else {
          EXPECT_TRUE(testing::IsClose(wv, cv, kOtherRelativeBound, kOtherRelativeBound)) << name;
        }
      }
    }
  }
}

TEST(WarmStart, ColdIsTheDefaultAndUnchanged) {
  const model::CaseInput base = Baseline();
  const CaseResult a = EvaluateCase(base, CaseBudget{}, EvaluationMode::kSynthesis);
  WarmStart ignored;
  const CaseResult b =
      EvaluateCase(base, CaseBudget{}, EvaluationMode::kSynthesis, nullptr, nullptr, &ignored);
  ASSERT_EQ(a.metrics.size(), b.metrics.size());
  for (size_t i = 0; i < a.metrics.size(); ++i)
    EXPECT_EQ(a.metrics[i].value, b.metrics[i].value) << a.metrics[i].name;
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.rhs_evaluations, b.rhs_evaluations);
}

}  // namespace
}  // namespace sssp::synthesis
