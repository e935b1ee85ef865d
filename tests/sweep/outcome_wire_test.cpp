// Finished cases as MPI ranks send them: every field reads back bit for bit,
// non-finite metrics included (JSON has no number for them).
#include "sweep/distributed/outcome_wire.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace sssp::sweep {
namespace {

std::uint64_t Bits(double v) { return std::bit_cast<std::uint64_t>(v); }

TEST(OutcomeWire, EveryFieldAndEveryNumberReadsBackExactly) {
  WorkerReport report;
  report.wants_chunk = true;
  report.stopping = false;
  report.done = true;
  report.threads = 16;
  CaseOutcome failed;
  failed.identity = "00ff00ff00ff00ff";
  failed.result.failure_code = "non_finite_state";
  failed.result.message = "state 3 is \"nan\" at t = 12 s";
  failed.result.iterations = 7;
  failed.result.rhs_evaluations = 123456789012;
  failed.result.integration_steps = 98765;
  failed.result.metrics = {{"glow_lb", 4.9e6 / 3.0},
                           {"nan", std::numeric_limits<double>::quiet_NaN()},
                           {"up_ft", std::numeric_limits<double>::infinity()},
                           {"down_ft", -std::numeric_limits<double>::infinity()},
                           {"tiny", std::numeric_limits<double>::denorm_min()},
                           {"negative_zero", -0.0}};
  failed.wall_s = 0.1 + 0.2;
  failed.result.notes = {"first booster sizing: no flyback fuel term", "a \"quoted\", second note"};
  CaseOutcome converged;
  converged.identity = "1";
  report.outcomes = {failed, converged};

  const WorkerReport back = DecodeReport(EncodeReport(report));
  EXPECT_TRUE(back.wants_chunk);
  EXPECT_FALSE(back.stopping);
  EXPECT_TRUE(back.done);
  EXPECT_EQ(back.threads, 16);
  ASSERT_EQ(back.outcomes.size(), 2u);
  const CaseOutcome& o = back.outcomes[0];
  EXPECT_EQ(o.identity, failed.identity);
  EXPECT_EQ(o.result.failure_code, failed.result.failure_code);
  EXPECT_EQ(o.result.message, failed.result.message);
  EXPECT_EQ(o.result.iterations, 7);
  EXPECT_EQ(o.result.rhs_evaluations, 123456789012);
  EXPECT_EQ(o.result.integration_steps, 98765);
  EXPECT_EQ(Bits(o.wall_s), Bits(failed.wall_s));
  EXPECT_EQ(o.result.notes, failed.result.notes);
  ASSERT_EQ(o.result.metrics.size(), failed.result.metrics.size());
  for (size_t i = 0; i < o.result.metrics.size(); ++i) {
    EXPECT_EQ(o.result.metrics[i].name, failed.result.metrics[i].name);
    if (std::isnan(failed.result.metrics[i].value)) {
      EXPECT_TRUE(std::isnan(o.result.metrics[i].value));
    } else {
      EXPECT_EQ(Bits(o.result.metrics[i].value), Bits(failed.result.metrics[i].value))
          << o.result.metrics[i].name;
    }
  }
  EXPECT_TRUE(back.outcomes[1].result.succeeded());
  EXPECT_TRUE(back.outcomes[1].result.metrics.empty());
}

TEST(OutcomeWire, AnythingElseIsAWireError) {
  EXPECT_THROW(DecodeReport("not json"), WireError);
  EXPECT_THROW(DecodeReport("[]"), WireError);
  EXPECT_THROW(DecodeReport(R"({"wants_chunk":true,"stopping":false,"done":false,"threads":1,)"
                            R"("outcomes":[{"identity":"a","failure_code":"","message":"",)"
                            R"("iterations":0,"rhs_evaluations":0,"integration_steps":0,)"
                            R"("wall_s":0,"notes":[],"metrics":[["x",null]]}]})"),
               WireError);
  EXPECT_THROW(DecodeReport(R"({"wants_chunk":true,"stopping":false,"done":false,"threads":1,)"
                            R"("outcomes":{}})"),
               WireError);
}

}  // namespace
}  // namespace sssp::sweep
