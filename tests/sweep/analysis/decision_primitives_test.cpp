// The small shared pieces behind `sssp best`, the report's shading and the
// optimizer: stored status/role words, metric constraints and the Pareto
// front (against a brute-force non-dominated filter).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "sweep/analysis/constraint.h"
#include "sweep/analysis/pareto.h"
#include "sweep/store/case_status.h"

namespace sssp::sweep {
namespace {

TEST(CaseStatusWords, RoundTripEveryEnumAndRefuseUnknownWords) {
  for (CaseStatus s : {CaseStatus::kPending, CaseStatus::kConverged, CaseStatus::kFailed}) {
    EXPECT_EQ(ParseStatus(StatusText(s)), s);
  }
  for (CaseRole r : {CaseRole::kNone, CaseRole::kBase, CaseRole::kMinus, CaseRole::kPlus,
                     CaseRole::kOptimizer}) {
    EXPECT_EQ(ParseRole(RoleText(r)), r);
  }
  EXPECT_EQ(StatusText(CaseStatus::kConverged), "converged");
  EXPECT_EQ(RoleText(CaseRole::kNone), "");
  EXPECT_FALSE(ParseStatus("Converged").has_value());
  EXPECT_FALSE(ParseRole("centre").has_value());
}

TEST(MetricConstraint, ParsesBothOperatorsWithSpaces) {
  std::string error;
  auto c = ParseConstraint("max_q_psf<=650", &error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->metric, "max_q_psf");
  EXPECT_EQ(c->kind, BoundKind::kAtMost);
  EXPECT_EQ(c->limit, 650.0);
  EXPECT_EQ(c->text, "max_q_psf<=650");
  c = ParseConstraint("  payload_lb >= 4e4 ", &error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->kind, BoundKind::kAtLeast);
  EXPECT_EQ(c->limit, 40000.0);
  EXPECT_EQ(c->text, "payload_lb>=4e4");
}

TEST(MetricConstraint, RefusesMalformedTextSayingWhy) {
  std::string error;
  EXPECT_FALSE(ParseConstraint("max_q_psf<650", &error));
  EXPECT_NE(error.find("METRIC<=VALUE"), std::string::npos) << error;
  EXPECT_FALSE(ParseConstraint("<=650", &error));
  EXPECT_NE(error.find("no metric"), std::string::npos) << error;
  EXPECT_FALSE(ParseConstraint("glow_lb<=", &error));
  EXPECT_NE(error.find("no value"), std::string::npos) << error;
  EXPECT_FALSE(ParseConstraint("glow_lb<=3e6x", &error));
  EXPECT_NE(error.find("not a finite number"), std::string::npos) << error;
  EXPECT_FALSE(ParseConstraint("glow_lb<=inf", &error));
  EXPECT_FALSE(ParseConstraint("a<=1>=2", &error));
}

TEST(MetricConstraint, MarginIsPositiveInsideAndNaNNeverMeets) {
  std::string error;
  const auto at_most = *ParseConstraint("max_q_psf<=650", &error);
  const auto at_least = *ParseConstraint("payload_lb>=40000", &error);
  EXPECT_EQ(ConstraintMargin(at_most, 600.0), 50.0);
  EXPECT_EQ(ConstraintMargin(at_most, 700.0), -50.0);
  EXPECT_TRUE(MeetsConstraint(at_most, 650.0));
  EXPECT_FALSE(MeetsConstraint(at_most, 650.5));
  EXPECT_EQ(ConstraintMargin(at_least, 45000.0), 5000.0);
  EXPECT_FALSE(MeetsConstraint(at_least, 39999.0));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(ConstraintMargin(at_most, nan)));
  EXPECT_FALSE(MeetsConstraint(at_most, nan));
  EXPECT_FALSE(MeetsConstraint(at_least, std::numeric_limits<double>::infinity()));
  EXPECT_EQ(UnknownConstraintMetrics({at_most, at_least}, {"glow_lb", "payload_lb"}),
            std::vector<std::string>{"max_q_psf"});
}

// A point is on the front when no other point is no worse in both and better in one.
std::vector<size_t> BruteForceFront(const std::vector<double>& a, Sense sa,
                                    const std::vector<double>& b, Sense sb) {
  const auto cost = [](double v, Sense s) { return s == Sense::kMinimize ? v : -v; };
  std::vector<size_t> front;
  for (size_t i = 0; i < a.size(); ++i) {
    if (!std::isfinite(a[i]) || !std::isfinite(b[i])) continue;
    bool dominated = false;
    for (size_t j = 0; j < a.size() && !dominated; ++j) {
      if (j == i || !std::isfinite(a[j]) || !std::isfinite(b[j])) continue;
      const double ai = cost(a[i], sa), aj = cost(a[j], sa);
      const double bi = cost(b[i], sb), bj = cost(b[j], sb);
      dominated = aj <= ai && bj <= bi && (aj < ai || bj < bi);
    }
    if (!dominated) front.push_back(i);
  }
  return front;
}

TEST(ParetoFront, EqualsBruteForceOnRandomPointsWithTiesAndFailures) {
  std::mt19937 random(20261225);
  std::uniform_int_distribution<int> coarse(0, 12);  // coarse values give many ties
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<double> a(40), b(40);
    for (size_t i = 0; i < a.size(); ++i) {
      a[i] = coarse(random);
      b[i] = coarse(random);
      if (i % 11 == 3) b[i] = std::numeric_limits<double>::quiet_NaN();  // a failed case
    }
    for (Sense sa : {Sense::kMinimize, Sense::kMaximize}) {
      for (Sense sb : {Sense::kMinimize, Sense::kMaximize}) {
        std::vector<size_t> fast = ParetoFront(a, sa, b, sb);
        std::sort(fast.begin(), fast.end());
        EXPECT_EQ(fast, BruteForceFront(a, sa, b, sb)) << "trial " << trial;
      }
    }
  }
}

TEST(ParetoFront, OrdersTheFrontByTheFirstMetric) {
  const std::vector<double> glow{3.0, 1.0, 2.0, 2.5};
  const std::vector<double> landing{1.0, 3.0, 2.0, 2.5};
  EXPECT_EQ(ParetoFront(glow, Sense::kMinimize, landing, Sense::kMinimize),
            (std::vector<size_t>{1, 2, 0}));
  EXPECT_THROW(ParetoFront(glow, Sense::kMinimize, std::vector<double>{1.0}, Sense::kMinimize),
               std::invalid_argument);
}

}  // namespace
}  // namespace sssp::sweep
