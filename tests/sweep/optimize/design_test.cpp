// The optimize design as a study gives it (schemas/study.schema.json,
// docs/optimize.md): defaults, and every fault named with its JSON path.
#include "sweep/optimize/optimize_design.h"

#include <gtest/gtest.h>

#include <string>

#include "engine/input/diagnostics.h"
#include "sweep/study/study.h"
#include "tests/support/schema_agreement.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

std::string StudyText(const std::string& variables, const std::string& design) {
  return "{\"name\": \"o\", \"base\": \"" +
         (testing::SourceDir() / "studies/decks/baseline-25klb.deck").string() +
         "\", \"variables\": " + variables + ", \"design\": " + design + "}";
}

const char* kTw =
    R"([{"name": "tw", "parameter": "booster.CTHRST", "range": {"from": 1.2, "to": 1.45}}])";

OptimizeDesign Read(const std::string& variables, const std::string& design) {
  const std::string text = StudyText(variables, design);
  const Study study = ReadStudy(text, "o.json");
  return ReadOptimizeDesign(study, text);
}

std::string ErrorOf(const std::string& variables, const std::string& design) {
  try {
    Read(variables, design);
  } catch (const input::InputError& e) {
    std::string out;
    for (const input::Diagnostic& d : e.errors()) out += d.Format() + "\n";
    return out;
  }
  return "";
}

TEST(OptimizeDesign, DefaultsAreBobyqaWithoutConstraintsAndCobylaWithThem) {
  const OptimizeDesign bounds_only = Read(kTw, R"({"type": "optimize", "minimize": "glow_lb"})");
  EXPECT_EQ(bounds_only.objective, "glow_lb");
  EXPECT_EQ(bounds_only.sense, Sense::kMinimize);
  EXPECT_EQ(bounds_only.algorithm, OptimizeAlgorithm::kBobyqa);
  EXPECT_EQ(bounds_only.starts, 1);
  const OptimizeDesign constrained =
      Read(kTw, R"({"type": "optimize", "maximize": "payload_lb", "starts": 3, "seed": 7,
               "constraints": [{"metric": "max_q_psf", "max": 650}, {"metric": "glow_lb", "min": 1e6}]})");
  EXPECT_EQ(constrained.sense, Sense::kMaximize);
  EXPECT_EQ(constrained.algorithm, OptimizeAlgorithm::kCobyla);
  EXPECT_EQ(constrained.starts, 3);
  EXPECT_EQ(constrained.seed, 7u);
  ASSERT_EQ(constrained.constraints.size(), 2u);
  EXPECT_EQ(constrained.constraints[0].text, "max_q_psf<=650");
  EXPECT_EQ(constrained.constraints[1].kind, BoundKind::kAtLeast);
}

TEST(OptimizeDesign, TheBoundsAreTheRangesEnds) {
  const std::string text = StudyText(
      R"([{"name": "tw", "parameter": "booster.CTHRST", "range": {"from": 1.45, "to": 1.2}}])",
      R"({"type": "optimize", "minimize": "glow_lb"})");
  const OptimizeBounds bounds = BoundsOf(ReadStudy(text, "o.json"));
  EXPECT_EQ(bounds.lower, std::vector<double>{1.2});
  EXPECT_EQ(bounds.upper, std::vector<double>{1.45});
}

TEST(OptimizeDesign, FaultsNameTheirPath) {
  EXPECT_NE(ErrorOf(kTw, R"({"type": "optimize", "minimize": "glow_lb", "speed": 1})")
                .find("unknown key 'speed'"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kTw, R"({"type": "optimize"})").find("one objective"), std::string::npos);
  EXPECT_NE(ErrorOf(kTw, R"({"type": "optimize", "minimize": "glow_lb", "maximize": "x"})")
                .find("one objective"),
            std::string::npos);
  const std::string bound_only =
      ErrorOf(kTw, R"({"type": "optimize", "minimize": "glow_lb", "algorithm": "bobyqa",
               "constraints": [{"metric": "max_q_psf", "max": 650}]})");
  EXPECT_NE(bound_only.find("takes bounds only"), std::string::npos) << bound_only;
  EXPECT_NE(bound_only.find("(at /design/algorithm)"), std::string::npos) << bound_only;
  EXPECT_NE(ErrorOf(kTw, R"({"type": "optimize", "minimize": "glow_lb", "algorithm": "newton"})")
                .find("algorithm is cobyla"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kTw, R"({"type": "optimize", "minimize": "glow_lb",
                             "constraints": [{"metric": "max_q_psf", "below": 650}]})")
                .find("(at /design/constraints/0)"),
            std::string::npos);
  EXPECT_NE(ErrorOf(kTw, R"({"type": "optimize", "minimize": "glow_lb", "starts": 0})")
                .find("(at /design/starts)"),
            std::string::npos);
  const std::string listed =
      ErrorOf(R"([{"name": "tw", "parameter": "booster.CTHRST", "values": [1.2, 1.3]}])",
              R"({"type": "optimize", "minimize": "glow_lb"})");
  EXPECT_NE(listed.find("moves each variable between bounds"), std::string::npos) << listed;
  EXPECT_NE(listed.find("o.json:1:"), std::string::npos) << listed;
}

TEST(OptimizeDesign, SchemaAndReaderAgree) {
  ASSERT_TRUE(testing::HaveJsonSchema()) << "python3-jsonschema is not installed";
  using testing::Expect;
  const std::string cap = R"j("constraints": [{"metric": "max_q_psf", "max": 650}])j";
  std::vector<testing::Document> documents = {
      {"shipped", "", Expect::kBothAccept,
       testing::SourceDir() / "studies/convair-1970-min-glow.json"},
      {"minimal", StudyText(kTw, R"j({"type": "optimize", "minimize": "glow_lb"})j"),
       Expect::kBothAccept},
      {"every-key",
       StudyText(
           kTw,
           R"j({"type": "optimize", "maximize": "payload_lb", "algorithm": "isres", "starts": 2,
                         "max_evaluations": 50, "x_tolerance": 0.001, "f_tolerance": 1e-6,
                         "active_tolerance": 0.01, "seed": 4, )j" +
               cap + "}"),
       Expect::kBothAccept},
      {"no-objective", StudyText(kTw, R"j({"type": "optimize"})j"), Expect::kBothReject},
      {"two-objectives",
       StudyText(kTw, R"j({"type": "optimize", "minimize": "a", "maximize": "b"})j"),
       Expect::kBothReject},
      {"unknown-key", StudyText(kTw, R"j({"type": "optimize", "minimize": "glow_lb", "x": 1})j"),
       Expect::kBothReject},
      {"bad-algorithm",
       StudyText(kTw, R"j({"type": "optimize", "minimize": "glow_lb", "algorithm": "lbfgs"})j"),
       Expect::kBothReject},
      {"bad-constraint",
       StudyText(
           kTw,
           R"j({"type": "optimize", "minimize": "glow_lb", "constraints": [{"metric": "q"}]})j"),
       Expect::kBothReject},
      {"listed-values",
       StudyText(R"j([{"parameter": "booster.CTHRST", "values": [1.2, 1.3]}])j",
                 R"j({"type": "optimize", "minimize": "glow_lb"})j"),
       Expect::kBothReject},
      {"grid-needs-count", StudyText(kTw, R"j({"type": "grid"})j"), Expect::kBothReject},
      {"bounds-only-method-with-constraints",
       StudyText(kTw, R"j({"type": "optimize", "minimize": "glow_lb", "algorithm": "bobyqa", )j" +
                          cap + "}"),
       Expect::kReaderRejects},
  };
  testing::ExpectSchemaAndReaderAgree(testing::SourceDir() / "schemas" / "study.schema.json",
                                      documents, [](const std::filesystem::path& path) {
                                        const Study study = ReadStudyFile(path);
                                        if (study.design.type == DesignType::kOptimize)
                                          ReadOptimizeDesign(study);
                                      });
}

}  // namespace
}  // namespace sssp::sweep
