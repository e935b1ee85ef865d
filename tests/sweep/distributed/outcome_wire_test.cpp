// What MPI ranks send each other: chunks of cases as their placements and
// finished cases, every field read back bit for bit, non-finite numbers
// included (JSON has no number for them).
#include "sweep/distributed/outcome_wire.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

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
  failed.case_index = 1234567890123;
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
  converged.case_index = 1;
  report.outcomes = {failed, converged};

  const WorkerReport back = DecodeReport(EncodeReport(report));
  EXPECT_TRUE(back.wants_chunk);
  EXPECT_FALSE(back.stopping);
  EXPECT_TRUE(back.done);
  EXPECT_EQ(back.threads, 16);
  ASSERT_EQ(back.outcomes.size(), 2u);
  const CaseOutcome& o = back.outcomes[0];
  EXPECT_EQ(o.case_index, failed.case_index);
  EXPECT_TRUE(o.identity.empty()) << "a worker does not compute identities";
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
  EXPECT_EQ(back.outcomes[1].case_index, 1);
  EXPECT_TRUE(back.outcomes[1].result.succeeded());
  EXPECT_TRUE(back.outcomes[1].result.metrics.empty());
}

TEST(OutcomeWire, AnythingElseIsAWireError) {
  EXPECT_THROW(DecodeReport("not json"), WireError);
  EXPECT_THROW(DecodeReport("[]"), WireError);
  EXPECT_THROW(DecodeReport(R"({"wants_chunk":true,"stopping":false,"done":false,"threads":1,)"
                            R"("outcomes":[{"case_index":3,"failure_code":"","message":"",)"
                            R"("iterations":0,"rhs_evaluations":0,"integration_steps":0,)"
                            R"("wall_s":0,"notes":[],"metrics":[["x",null]]}]})"),
               WireError);
  EXPECT_THROW(DecodeReport(R"({"wants_chunk":true,"stopping":false,"done":false,"threads":1,)"
                            R"("outcomes":{}})"),
               WireError);
}

// A chunk is each case's index, role and variable values: what a worker
// resolves the case from, so every value must read back bit for bit.
TEST(OutcomeWire, AChunkOfPlacementsReadsBackBitForBit) {
  CasePlacement grid;
  grid.index = 9'876'543'210;
  grid.values = {0.1 + 0.2, -0.0, std::numeric_limits<double>::denorm_min(),
                 std::numeric_limits<double>::max()};
  CasePlacement minus;
  minus.index = 3;
  minus.role = CaseRole::kMinus;
  minus.role_variable = 2;
  minus.values = {1.0, 2.0, 3.0 - 1e-15, 4.0};
  CasePlacement sample;
  sample.index = 0;
  sample.role = CaseRole::kSampleAB;
  sample.role_variable = 0;
  sample.values = {std::numeric_limits<double>::quiet_NaN(), 5e-324, 1e308, -1e-308};
  const std::vector<CasePlacement> chunk = {grid, minus, sample};
  const std::string bytes = EncodeChunk(chunk);
  EXPECT_EQ(bytes.size(), 3 * (8 + 4 + 4 + 4 * 8)) << "no more than the numbers themselves";
  const std::vector<CasePlacement> back = DecodeChunk(bytes, 4);
  ASSERT_EQ(back.size(), chunk.size());
  for (size_t i = 0; i < chunk.size(); ++i) {
    EXPECT_EQ(back[i].index, chunk[i].index);
    EXPECT_EQ(back[i].role, chunk[i].role);
    EXPECT_EQ(back[i].role_variable, chunk[i].role_variable);
    ASSERT_EQ(back[i].values.size(), 4u);
    for (size_t k = 0; k < 4; ++k) EXPECT_EQ(Bits(back[i].values[k]), Bits(chunk[i].values[k]));
  }
  EXPECT_TRUE(DecodeChunk(EncodeChunk({}), 4).empty()) << "the empty chunk: no more cases";
}

TEST(OutcomeWire, AChunkOfAnotherShapeIsAWireError) {
  CasePlacement c;
  c.values = {1.0, 2.0};
  const std::string bytes = EncodeChunk({c});
  EXPECT_THROW(DecodeChunk(bytes, 3), WireError) << "a study of other variables";
  EXPECT_THROW(DecodeChunk(bytes.substr(0, bytes.size() - 1), 2), WireError);
  std::string bad_role = bytes;
  bad_role[8] = 99;  // the role, after the 8-byte index
  EXPECT_THROW(DecodeChunk(bad_role, 2), WireError);
}

}  // namespace
}  // namespace sssp::sweep
