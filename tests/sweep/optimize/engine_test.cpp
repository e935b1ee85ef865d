// The optimizer on the exact synthesis (docs/optimize.md, "Verification"):
// the interior optimum of GLOW in liftoff T/W against a fine grid, the
// engine's own fixed-GLOW payload solve, an active max-q constraint with its
// KKT condition, and the same evaluations on one thread and two.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "engine/synthesis/case_evaluation.h"
#include "sweep/store/sqlite.h"
#include "tests/support/test_paths.h"
#include "tests/sweep/optimize/optimize_test_support.h"

namespace sssp::sweep {
namespace {

using testing::RunOptimizeFile;
using testing::ScratchDir;
using testing::WriteOptimizeStudy;

// The metrics of the study's base with its variables at `values`.
synthesis::CaseResult EvaluateAt(const Study& study, const std::vector<double>& values) {
  CasePlacement placement;
  placement.values = values;
  placement.role = CaseRole::kOptimizer;
  return synthesis::EvaluateCase(PlacedInput(study, placement), study.budget, study.mode);
}

std::uint64_t Bits(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

TEST(OptimizeEngine, InteriorOptimumOfGlowInLiftoffThrustToWeightBeatsAFineGrid) {
  const auto dir = ScratchDir();
  const auto file = WriteOptimizeStudy(
      dir, "tw_min_glow", "baseline-25klb.deck",
      R"([{"name": "liftoff_tw", "parameter": "booster.CTHRST", "range": {"from": 1.25, "to": 1.40}}])",
      R"({"type": "optimize", "minimize": "glow_lb", "starts": 2, "seed": 1})");
  const OptimizeResult result = RunOptimizeFile(file, dir / "o.sqlite");
  ASSERT_TRUE(result.found);

  // The grid: every 0.001 in T/W over the same bounds.
  const Study study = ReadStudyFile(file);
  const int points = 151;
  std::vector<double> glow(points, std::numeric_limits<double>::infinity());
  tbb::parallel_for(0, points, [&](int i) {
    const synthesis::CaseResult r = EvaluateAt(study, {1.25 + 0.001 * i});
    if (r.succeeded()) glow[static_cast<size_t>(i)] = r.MetricValue("glow_lb");
  });
  int best = 0;
  for (int i = 1; i < points; ++i)
    if (glow[static_cast<size_t>(i)] < glow[static_cast<size_t>(best)]) best = i;
  const double grid_tw = 1.25 + 0.001 * best;
  EXPECT_NEAR(grid_tw, 1.31, 0.01)
      << "the baseline's GLOW optimum (studies/ci-sensitivity.expect.json)";
  EXPECT_NEAR(result.values[0], grid_tw, 0.003);
  EXPECT_LE(result.objective, glow[static_cast<size_t>(best)] * (1 + 1e-4));
  EXPECT_LT(result.calls, 60) << "a grid of this resolution costs " << points;
}

TEST(OptimizeEngine, MaximumPayloadAtAGlowCapIsTheEnginesOwnFixedGlowSolve) {
  const double cap = 2.6e6;
  const auto dir = ScratchDir();
  const auto file =
      WriteOptimizeStudy(dir, "payload_at_glow", "baseline-25klb.deck",
                         R"([{"alias": "payload_lb", "range": {"from": 20000, "to": 40000}}])",
                         R"({"type": "optimize", "maximize": "payload_lb", "seed": 3,
          "constraints": [{"metric": "glow_lb", "max": 2.6e6}]})");
  const OptimizeResult result = RunOptimizeFile(file, dir / "o.sqlite");
  ASSERT_TRUE(result.found);
  ASSERT_EQ(result.constraints.size(), 1u);
  EXPECT_TRUE(result.constraints[0].active);

  // $DATA2 GWREQ = cap: the synthesis solves for the payload itself.
  Study study = ReadStudyFile(file);
  model::CaseInput fixed_glow = study.base;
  fixed_glow.synthesis.Set("GWREQ", {}, cap);
  const synthesis::CaseResult engine =
      synthesis::EvaluateCase(fixed_glow, study.budget, study.mode);
  ASSERT_TRUE(engine.succeeded()) << engine.failure_code << ": " << engine.message;
  const double engine_payload = engine.MetricValue("payload_lb");
  EXPECT_NEAR(result.objective, engine_payload, 1e-3 * engine_payload)
      << "optimizer " << result.objective << " lb, GWREQ solve " << engine_payload << " lb";
}

// Liftoff T/W and the orbiter's thrust factor in its first section after
// staging (TFCTRO(5)) both have an interior optimum of GLOW (T/W 1.309,
// factor 1.041); there max q is about 885 psf, so a cap of 870 is active.
const char* kTwOrbiterThrustVariables =
    R"v([{"name": "liftoff_tw", "parameter": "booster.CTHRST", "range": {"from": 1.15, "to": 1.45}},
        {"name": "orbiter_thrust_factor", "parameter": "synthesis.TFCTRO(5)",
         "range": {"from": 0.8, "to": 1.2}}])v";
const double kMaxQCapPsf = 870;
const char* kMaxQDesign =
    R"({"type": "optimize", "minimize": "glow_lb", "starts": 3, "seed": 5,
        "constraints": [{"metric": "max_q_psf", "max": 870}]})";

TEST(OptimizeEngine, ActiveMaxQCapHoldsAtTheOptimumWithItsKktCondition) {
  const auto dir = ScratchDir();
  const auto file = WriteOptimizeStudy(dir, "q_cap", "baseline-25klb.deck",
                                       kTwOrbiterThrustVariables, kMaxQDesign);
  const OptimizeResult result = RunOptimizeFile(file, dir / "o.sqlite");
  ASSERT_TRUE(result.found);
  ASSERT_EQ(result.constraints.size(), 1u);
  const ConstraintAtOptimum& q = result.constraints[0];
  EXPECT_TRUE(q.active) << "max q " << q.value;
  EXPECT_GE(q.margin, 0.0);
  EXPECT_LE(q.margin, 1e-3 * kMaxQCapPsf);

  // Central differences of GLOW and max q at the optimum: on the cap the
  // objective's gradient is anti-parallel to the constraint's (grad F +
  // lambda grad g = 0, lambda >= 0).
  const Study study = ReadStudyFile(file);
  const double steps[2] = {0.004, 0.01};  // T/W and the factor: well above the GIS noise
  double grad_f[2], grad_g[2];
  for (int k = 0; k < 2; ++k) {
    std::vector<double> minus = result.values, plus = result.values;
    minus[k] -= steps[k];
    plus[k] += steps[k];
    const synthesis::CaseResult a = EvaluateAt(study, minus), b = EvaluateAt(study, plus);
    ASSERT_TRUE(a.succeeded() && b.succeeded());
    grad_f[k] = (b.MetricValue("glow_lb") - a.MetricValue("glow_lb")) / (2 * steps[k]);
    grad_g[k] = (b.MetricValue("max_q_psf") - a.MetricValue("max_q_psf")) / (2 * steps[k]);
  }
  const double dot = grad_f[0] * grad_g[0] + grad_f[1] * grad_g[1];
  const double cosine = dot / (std::hypot(grad_f[0], grad_f[1]) * std::hypot(grad_g[0], grad_g[1]));
  EXPECT_LT(cosine, -0.98) << "grad GLOW (" << grad_f[0] << ", " << grad_f[1] << "), grad q ("
                           << grad_g[0] << ", " << grad_g[1] << ")";
  const double lambda = -dot / (grad_g[0] * grad_g[0] + grad_g[1] * grad_g[1]);
  EXPECT_GT(lambda, 0.0) << "lb of GLOW per psf of the cap";
  // The shadow price, by re-optimizing at a cap 1 % higher, is -lambda.
  ASSERT_EQ(result.shadow_prices.size(), 1u);
  EXPECT_NEAR(result.shadow_prices[0], -lambda, 0.3 * lambda);
  ASSERT_EQ(result.derivatives.size(), 2u);
  EXPECT_LT(result.derivatives[0], 0.0) << "on the cap GLOW still falls with T/W";
}

// Every stored evaluation (start, iteration, identity, objective bits).
std::vector<std::string> StoredEvaluations(const std::filesystem::path& db) {
  Connection c(db, OpenMode::kReadOnly);
  Statement s(c,
              "SELECT optimizer_start, optimizer_iteration, identity, status,"
              " COALESCE(failure_code, ''), glow_lb FROM study_q_cap ORDER BY case_index");
  std::vector<std::string> out;
  while (s.Step()) {
    out.push_back(std::to_string(s.Int(0)) + "/" + std::to_string(s.Int(1)) + " " + s.Text(2) +
                  " " + s.Text(3) + " " + s.Text(4) + " " +
                  (s.IsNull(5) ? std::string("null") : std::to_string(Bits(s.Double(5)))));
  }
  return out;
}

TEST(OptimizeEngine, OneThreadAndTwoStoreTheSameEvaluationsAndOptimum) {
  const auto dir = ScratchDir();
  const auto file = WriteOptimizeStudy(dir, "q_cap", "baseline-25klb.deck",
                                       kTwOrbiterThrustVariables, kMaxQDesign);
  OptimizeOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const OptimizeResult a = RunOptimizeFile(file, dir / "one.sqlite", one);
  const OptimizeResult b = RunOptimizeFile(file, dir / "two.sqlite", two);
  ASSERT_TRUE(a.found && b.found);
  EXPECT_EQ(a.case_index, b.case_index);
  EXPECT_EQ(Bits(a.objective), Bits(b.objective));
  ASSERT_EQ(a.starts.size(), b.starts.size());
  for (size_t s = 0; s < a.starts.size(); ++s) {
    EXPECT_EQ(a.starts[s].reason, b.starts[s].reason);
    EXPECT_EQ(a.starts[s].calls, b.starts[s].calls);
    EXPECT_EQ(a.starts[s].best_case, b.starts[s].best_case);
  }
  const std::vector<std::string> rows = StoredEvaluations(dir / "one.sqlite");
  EXPECT_GT(rows.size(), 20u);
  EXPECT_EQ(rows, StoredEvaluations(dir / "two.sqlite"));
}

}  // namespace
}  // namespace sssp::sweep
