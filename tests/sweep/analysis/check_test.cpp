// `sssp sensitivity` on the baseline against an independent finite
// difference of EvaluateCase, and `sssp check`: passes on the committed
// expectations, fails (4) when one is tightened past the measured value, and
// rejects bad expectation files (2) with their JSON path.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "engine/input/json_case.h"
#include "engine/synthesis/case_evaluation.h"
#include "tests/support/expect_close.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

using testing::CliPath;
using testing::RunCommand;
using testing::SourceDir;

std::string Sssp(const std::string& args) { return CliPath().string() + " " + args + " 2>&1"; }

double Glow(double payload_lb, double orbiter_isp_s) {
  std::vector<input::Diagnostic> warnings;
  auto cases =
      input::ReadCasesFile(SourceDir() / "studies" / "decks" / "baseline-25klb.deck", &warnings);
  EXPECT_EQ(cases.size(), 1u);
  model::CaseInput& c = cases.front();
  c.orbiter.Set("C", {103}, payload_lb);
  for (int k = 5; k <= 7; ++k) c.synthesis.Set("IVACO", {k}, orbiter_isp_s);
  const auto result =
      synthesis::EvaluateCase(c, synthesis::CaseBudget{}, synthesis::EvaluationMode::kSynthesis);
  EXPECT_TRUE(result.succeeded()) << result.failure_code << ": " << result.message;
  return result.MetricValue("glow_lb");
}

TEST(AnalysisBaseline, ExchangeRatioAgreesWithAnIndependentDifference) {
  const auto dir = testing::ScratchDir();
  const std::string db = (dir / "baseline.sqlite").string();
  const auto run = RunCommand(
      Sssp("study run " + (SourceDir() / "studies" / "baseline-derivatives.json").string() +
           " --db " + db + " --threads 2"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto out = RunCommand(CliPath().string() + " sensitivity --db " + db +
                              " --format json --metric glow_lb");
  ASSERT_EQ(out.exit_code, 0) << out.output;
  const auto doc = nlohmann::json::parse(out.output);
  double ratio = 0.0, d_payload = 0.0;
  for (const auto& r : doc["exchange_ratios"]) {
    if (r["of"] == "payload_lb" && r["per"] == "orbiter_isp_vac_s") ratio = r["ratio"];
  }
  for (const auto& s : doc["sensitivities"]) {
    if (s["variable"] == "payload_lb") d_payload = s["derivative"];
  }

  // Twice the study's steps (1000 lb, 1 s), straight through the engine.
  const double base_payload = 25000.0, base_isp = 450.0, dp = 2000.0, di = 2.0;
  const double dglow_dpayload =
      (Glow(base_payload + dp, base_isp) - Glow(base_payload - dp, base_isp)) / (2 * dp);
  const double dglow_disp =
      (Glow(base_payload, base_isp + di) - Glow(base_payload, base_isp - di)) / (2 * di);
  const double independent = -dglow_disp / dglow_dpayload;
  // More orbiter Isp buys payload at fixed GLOW: some hundreds of lb per s.
  EXPECT_GT(independent, 100.0);
  EXPECT_LT(independent, 1000.0);
  // The two steps see the same smooth dependence; 3% covers the truncation
  // error and the GIS staging-q tolerance between them.
  SSSP_EXPECT_CLOSE(ratio, independent, 0.0, 0.03);
  SSSP_EXPECT_CLOSE(d_payload, dglow_dpayload, 0.0, 0.03);
}

class AnalysisCheck : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { dir_ = new std::filesystem::path(testing::ScratchDir()); }
  static void TearDownTestSuite() { delete dir_; }
  static std::string Db() { return (*dir_ / "check.sqlite").string(); }
  static std::string Study() { return (SourceDir() / "studies" / "ci-sensitivity.json").string(); }
  static std::string Committed() {
    return (SourceDir() / "studies" / "ci-sensitivity.expect.json").string();
  }
  static std::string Write(const std::string& name, const std::string& text) {
    const auto path = *dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }
  static std::filesystem::path* dir_;
};
std::filesystem::path* AnalysisCheck::dir_ = nullptr;

TEST_F(AnalysisCheck, CommittedExpectationsHold) {
  const auto run = RunCommand(
      Sssp("check " + Study() + " --expect " + Committed() + " --threads 2 --db " + Db()));
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("12 of 12 expectations hold"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("FAIL"), std::string::npos) << run.output;
}

TEST_F(AnalysisCheck, TightenedExpectationFails) {
  std::ifstream in(Committed());
  nlohmann::ordered_json doc = nlohmann::ordered_json::parse(in);
  for (auto& e : doc["expectations"]) {
    // 5% above the measured 30.6 lb/lb with a 1% band: must fail.
    if (e["kind"] == "derivative" && e["variable"] == "payload_lb" && e["metric"] == "glow_lb") {
      e["expected"] = e["expected"].get<double>() * 1.05;
      e["rel"] = 0.01;
    }
  }
  const std::string tight = Write("tight.expect.json", doc.dump(2));
  const auto run =
      RunCommand(Sssp("check " + Study() + " --expect " + tight + " --threads 2 --db " + Db()));
  EXPECT_EQ(run.exit_code, 4) << run.output;
  EXPECT_NE(run.output.find("FAIL  d glow_lb / d payload_lb"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("below the band"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("11 of 12 expectations hold; 1 fail"), std::string::npos) << run.output;
}

TEST_F(AnalysisCheck, BadExpectationsAreBadInputWithTheirPath) {
  const std::string bad = Write("bad.expect.json", R"({
  "expectations": [
    {"kind": "derivative", "metric": "glow_lb", "variable": "payload_lb",
     "expected": 30, "rel": -0.1}
  ]
})");
  const auto run =
      RunCommand(Sssp("check " + Study() + " --expect " + bad + " --threads 2 --db " + Db()));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("bad.expect.json:4:"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("(at /expectations/0/rel)"), std::string::npos) << run.output;

  const std::string unknown = Write("unknown.expect.json", R"({"expectations": [
    {"kind": "metric", "metric": "glow_lb", "expected": 2.5e6, "rel": 0.1},
    {"kind": "elasticity", "metric": "glow_kg", "variable": "payload_lb", "band": [0, 1]}]})");
  const auto names =
      RunCommand(Sssp("check " + Study() + " --expect " + unknown + " --threads 2 --db " + Db()));
  EXPECT_EQ(names.exit_code, 2) << names.output;
  EXPECT_NE(names.output.find("no metric 'glow_kg' (at /expectations/1/metric)"), std::string::npos)
      << names.output;
}

}  // namespace
}  // namespace sssp::sweep
