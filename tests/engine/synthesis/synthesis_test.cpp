#include "engine/synthesis/synthesis.h"

#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <cstdio>

#include "engine/input/deck.h"
#include "engine/input/json_case.h"
#include "engine/synthesis/summary_metrics.h"
#include "tests/support/test_paths.h"

namespace sssp::synthesis {
namespace {

model::CaseInput TrialCase() {
  const auto cases = input::ReadCasesFile(testing::TrialDeck(), nullptr);
  EXPECT_EQ(cases.size(), 1u);
  return cases.front();
}

TEST(SynthesisTest, TrialDeckConverges) {
  const SynthesisResult r = Synthesize(TrialCase(), SynthesisBudget{});
  for (const auto& p : r.passes) {
    std::printf("pass %d: mu sized %.6f flown %.6f tol %.6f glow %.0f sizings %d traj %d\n", p.pass,
                p.mu_sized, p.mu_flown, p.tolerance, p.glow_lb, p.sizings, p.trajectories);
  }
  for (const auto& n : r.notes) std::printf("note: %s\n", n.c_str());
  std::printf(
      "glow %.0f orbiter %.0f booster %.0f mu_o %.6f staging h %.0f V %.0f gamma %.3f q %.2f\n",
      r.glow_lb, r.orbiter.gross_weight_lb, r.booster.gross_weight_lb, r.orbiter_mass_ratio,
      r.staging.altitude_ft, r.staging.velocity_relative_fps,
      r.staging.flight_path_angle_relative_deg, r.staging.q_psf);
  std::printf(
      "injection h %.0f V %.0f gamma %.4f; max q %.1f; ideal %.0f booster %.0f; range %.1f\n",
      r.injection.altitude_ft, r.injection.velocity_inertial_fps,
      r.injection.flight_path_angle_inertial_deg, r.max_q_psf, r.total_ideal_velocity_fps,
      r.booster_ideal_velocity_fps, r.flyback_range_nmi);
  ASSERT_TRUE(r.succeeded()) << SynthesisFailureName(r.failure) << ": " << r.message;
}

// A worker carries one workspace from case to case (the trajectory inputs of
// the last case's passes, brought up to date): no result depends on what the
// workspace ran before. Three vehicles, twice round, each against a fresh run,
// bit for bit.
TEST(Synthesis, AWorkspaceCarriedFromCaseToCaseChangesNoResult) {
  std::vector<model::CaseInput> cases;
  for (const auto& deck : {testing::TrialDeck(), testing::SourceDir() / "studies" / "decks" /
                                                     "option-flyback5-blocks34.deck"}) {
    const auto read = input::ReadDeckFile(deck).cases;
    ASSERT_FALSE(read.empty()) << deck;
    cases.push_back(read[0]);
  }
  cases.push_back(cases[0]);
  cases.back().orbiter.Set("C", {103}, 20000.0);  // a payload variant of the trial vehicle
  auto bits = [](std::span<const double> values) {
    std::vector<std::uint64_t> out;
    for (double v : values) out.push_back(std::bit_cast<std::uint64_t>(v));
    return out;
  };
  auto metric_bits = [&](const SynthesisResult& r) {
    std::vector<double> values;
    for (const Metric& m : SummaryMetrics(r)) values.push_back(m.value);
    return bits(values);
  };
  SynthesisWorkspace workspace;
  for (int round = 0; round < 2; ++round) {
    for (size_t i = 0; i < cases.size(); ++i) {
      const SynthesisResult fresh = Synthesize(cases[i], {});
      const SynthesisResult carried = Synthesize(cases[i], {}, nullptr, &workspace);
      ASSERT_TRUE(fresh.succeeded()) << i << ": " << fresh.message;
      ASSERT_TRUE(carried.succeeded()) << i << ": " << carried.message;
      EXPECT_EQ(carried.rhs_evaluations, fresh.rhs_evaluations) << "case " << i;
      EXPECT_EQ(carried.integration_steps, fresh.integration_steps) << "case " << i;
      EXPECT_EQ(carried.passes.size(), fresh.passes.size()) << "case " << i;
      EXPECT_EQ(bits(carried.data1.storage()), bits(fresh.data1.storage())) << "case " << i;
      EXPECT_EQ(metric_bits(carried), metric_bits(fresh)) << "case " << i;
    }
  }
}

}  // namespace
}  // namespace sssp::synthesis
