// The worker's reader of a stored delta (StoredDeltaApplier) against
// ApplyInputDelta over nlohmann's parse of the same text: the same input for
// every text, the same errors, and nothing of one case left in the next.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

#include "engine/input/diagnostics.h"
#include "engine/input/json_case.h"
#include "sweep/study/expansion.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

model::CaseInput TrialBase() {
  return input::ReadCasesFile(testing::TrialDeck(), nullptr, nullptr).front();
}

model::CaseInput Reference(const model::CaseInput& base, const std::string& text) {
  return ApplyInputDelta(base, nlohmann::ordered_json::parse(text), "case 0");
}

// Bit for bit: operator== would call -0.0 and 0.0 equal.
void ExpectSameBits(const model::CaseInput& a, const model::CaseInput& b) {
  EXPECT_EQ(a.title, b.title);
  for (const model::Scope scope : model::kAllScopes) {
    const auto x = model::ScopeSet(a, scope).storage();
    const auto y = model::ScopeSet(b, scope).storage();
    ASSERT_EQ(x.size(), y.size());
    for (size_t i = 0; i < x.size(); ++i) {
      EXPECT_EQ(std::signbit(x[i]), std::signbit(y[i])) << model::ScopeName(scope) << " " << i;
      if (std::isnan(x[i])) {
        EXPECT_TRUE(std::isnan(y[i]));
      } else {
        EXPECT_EQ(x[i], y[i]) << model::ScopeName(scope) << " " << i;
      }
    }
  }
}

TEST(StoredDeltaApplier, GivesApplyInputDeltasInputForEveryShapeOfNumber) {
  const model::CaseInput base = TrialBase();
  StoredDeltaApplier applier(base);
  for (const std::string text : {
           R"j({"orbiter.C(103)":20100.0})j",
           R"j({"orbiter.C(103)":20100})j",
           R"j({"orbiter.C(103)":-0})j",
           R"j({"orbiter.C(103)":-0.0})j",
           R"j({"orbiter.C(103)":2.01e4,"booster.CTHRST":1.3})j",
           R"j({"orbiter.C(103)":0.1,"orbiter.C(104)":1E-3,"booster.CTHRST":1.25e+0})j",
           R"j({"orbiter.C(103)":18446744073709551616})j",  // past 64 bits: a double
           R"j({"orbiter.C(103)":-9223372036854775808})j",
           R"j({"orbiter.C(103)":123456789012345678901234567890})j",
           R"j({"orbiter.C(103)":3.0000000000000004,"orbiter.C(103)":7.5})j",  // the last wins
           R"j({"orbiter.C(103)": 20100.0 })j",                                // spaces: nlohmann
           R"j({"title":"another title","orbiter.C(103)":20100.0})j",
           R"j({})j",
       }) {
    SCOPED_TRACE(text);
    ExpectSameBits(applier.Apply(text, "case 0"), Reference(base, text));
  }
}

TEST(StoredDeltaApplier, LeavesNothingOfOneCaseInTheNext) {
  const model::CaseInput base = TrialBase();
  StoredDeltaApplier applier(base);
  applier.Apply(R"j({"orbiter.C(103)":30000.0,"booster.CTHRST":1.4})j", "case 0");
  applier.Apply(R"j({"title":"a title","orbiter.C(104)":5.0})j", "case 1");
  const model::CaseInput& third = applier.Apply(R"j({"orbiter.C(104)":6.0})j", "case 2");
  ExpectSameBits(third, Reference(base, R"j({"orbiter.C(104)":6.0})j"));
  EXPECT_EQ(&applier.Apply("", "case 3"), &base);
}

// The errors are ApplyInputDelta's (and nlohmann's for text that is not JSON).
TEST(StoredDeltaApplier, RefusesWhatApplyInputDeltaRefuses) {
  const model::CaseInput base = TrialBase();
  StoredDeltaApplier applier(base);
  for (const std::string text :
       {R"j({"orbiter.NOSUCH":1.0})j", R"j({"orbiter.C":1.0})j", R"j({"orbiter.C(103)":"1.0"})j",
        R"j({"orbiter.C(103)":[1]})j", R"j({"title":3})j", R"j([1])j"}) {
    SCOPED_TRACE(text);
    std::string expected, got;
    try {
      Reference(base, text);
    } catch (const input::InputError& e) {
      expected = e.what();
    }
    try {
      applier.Apply(text, "case 0");
    } catch (const input::InputError& e) {
      got = e.what();
    }
    EXPECT_FALSE(expected.empty());
    EXPECT_EQ(got, expected);
  }
  for (const std::string text : {R"j({"orbiter.C(103)":01})j", R"j({"orbiter.C(103)":1.})j",
                                 R"j({"orbiter.C(103)":1.0)j", R"j({"orbiter.C(103)":1.0}x)j"}) {
    SCOPED_TRACE(text);
    EXPECT_THROW(applier.Apply(text, "case 0"), nlohmann::json::parse_error);
  }
}

}  // namespace
}  // namespace sssp::sweep
