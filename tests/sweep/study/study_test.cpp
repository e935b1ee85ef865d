// Study reading and expansion: counts, order, identities, transforms, every
// design, and errors that name the JSON path.
#include "sweep/study/study.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "sweep/identity/case_identity.h"
#include "sweep/study/expansion.h"
#include "sweep/study/sampling.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

// A tiny inline base case so that the tests do not depend on a deck.
const std::string kBase =
    R"j("base": {"synthesis": {"IDVEL": 30500}, "orbiter": {"C(103)": 25000}})j";

Study Read(const std::string& body) {
  return ReadStudy("{\"name\": \"t\", " + kBase + ", " + body + "}", "t.json");
}

std::string ErrorOf(const std::string& text) {
  try {
    ReadStudy(text, "bad.json");
  } catch (const input::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(StudyExpansion, GridCountOrderAndValues) {
  const Study study = Read(R"j("variables": [
      {"parameter": "orbiter.C(103)", "values": [20000, 30000]},
      {"parameter": "synthesis.TWLO", "range": {"from": 1.2, "to": 1.4, "count": 3}}],
    "design": {"type": "grid"})j");
  const auto cases = ExpandStudy(study);
  ASSERT_EQ(cases.size(), 6u);
  // The first variable varies slowest.
  const double expected[6][2] = {{20000, 1.2}, {20000, 1.3}, {20000, 1.4},
                                 {30000, 1.2}, {30000, 1.3}, {30000, 1.4}};
  for (size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(cases[i].index, static_cast<int>(i));
    EXPECT_DOUBLE_EQ(cases[i].values[0], expected[i][0]);
    EXPECT_DOUBLE_EQ(cases[i].values[1], expected[i][1]);
    EXPECT_EQ(cases[i].input.orbiter.Get("C", {103}), expected[i][0]);
    EXPECT_DOUBLE_EQ(cases[i].input.synthesis.Get("TWLO"), expected[i][1]);
    EXPECT_EQ(cases[i].identity, CaseIdentity(cases[i].input));
  }
  // Range ends are exact.
  EXPECT_EQ(cases[2].values[1], 1.4);
}

TEST(StudyExpansion, IdentityIsStable) {
  // A committed identity: a change in hashing or canonical text shows here
  // (and would orphan every stored result).
  const Study study = Read(R"j("variables": [{"parameter": "orbiter.C(103)", "values": [30000]}],
                              "design": {"type": "grid"})j");
  const auto cases = ExpandStudy(study);
  ASSERT_EQ(cases.size(), 1u);
  EXPECT_EQ(cases[0].identity, "2f9dffe58d16bfbe");
  EXPECT_EQ(StudyDigest(study, Expansion(study)), StudyDigest(study, Expansion(study)));
}

TEST(StudyExpansion, IdenticalCasesCollapse) {
  const Study study = Read(R"j("variables": [
      {"parameter": "orbiter.C(103)", "values": [20000, 25000, 20000]}], "design": {"type": "grid"})j");
  const auto cases = ExpandStudy(study);
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[1].index, 1);
  EXPECT_EQ(cases[1].values[0], 25000);
}

TEST(StudyExpansion, ZipPairsLevels) {
  const Study study = Read(R"j("variables": [
      {"parameter": "orbiter.C(103)", "values": [20000, 30000]},
      {"parameter": "synthesis.TWLO", "values": [1.2, 1.3]}], "design": {"type": "zip"})j");
  const auto cases = ExpandStudy(study);
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(cases[1].values[0], 30000);
  EXPECT_EQ(cases[1].values[1], 1.3);
  EXPECT_NE(ErrorOf("{\"name\": \"t\", " + kBase + R"j(, "variables": [
      {"parameter": "orbiter.C(103)", "values": [20000, 30000]},
      {"parameter": "synthesis.TWLO", "values": [1.2]}], "design": {"type": "zip"}})j")
                .find("/variables/1"),
            std::string::npos);
}

TEST(StudyExpansion, RangeTargetsAndAliasTransform) {
  const Study study = Read(R"j("variables": [
      {"alias": "staging_q_psf", "values": [100, 1000]},
      {"name": "isp", "parameter": "synthesis.IVACO(5..7)", "values": [460]}],
    "design": {"type": "grid"})j");
  ASSERT_EQ(study.variables[1].targets.size(), 3u);
  EXPECT_EQ(study.variables[1].targets[2].Name(), "synthesis.IVACO(7)");
  const auto cases = ExpandStudy(study);
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_DOUBLE_EQ(cases[0].input.trajectory.Get("EC1", {1}), 2.0);  // log10(100)
  EXPECT_DOUBLE_EQ(cases[1].input.trajectory.Get("EC1", {1}), 3.0);
  EXPECT_EQ(cases[0].values[0], 100);
  for (int k = 5; k <= 7; ++k) EXPECT_EQ(cases[0].input.synthesis.Get("IVACO", {k}), 460);
  EXPECT_EQ(cases[0].input.synthesis.Get("IVACO", {4}), 450);  // outside the range: untouched
  // The base value of an alias is in the alias's unit: 10^EC1(1) = 10^0 = 1.
  EXPECT_DOUBLE_EQ(study.variables[0].base_value, 1.0);
}

TEST(StudyExpansion, LiftoffThrustToWeightFollowsThePropulsionOption) {
  // BOOTW = 1 (non-common engines): the booster CTHRST is the sea-level liftoff T/W.
  const Study fixed_tw = ReadStudy(R"j({"name": "t",
    "base": {"synthesis": {"IDVEL": 30500, "BOOTW": 1}, "booster": {"CTHRST": 1.3}},
    "variables": [{"alias": "liftoff_tw", "values": [1.25, 1.35]}], "design": {"type": "grid"}})j",
                                   "t.json");
  ASSERT_EQ(fixed_tw.variables[0].targets.size(), 1u);
  EXPECT_EQ(fixed_tw.variables[0].targets[0].Name(), "booster.CTHRST");
  EXPECT_DOUBLE_EQ(ExpandStudy(fixed_tw)[1].input.booster.Get("CTHRST"), 1.35);
  // BOOTW = 0 with the TWLO iteration on: TWLO.
  const Study common = ReadStudy(R"j({"name": "t",
    "base": {"synthesis": {"IDVEL": 30500, "BOOTW": 0, "TWLOI": 8}},
    "variables": [{"alias": "liftoff_tw", "values": [1.25]}], "design": {"type": "grid"}})j",
                                 "t.json");
  EXPECT_EQ(common.variables[0].targets[0].Name(), "synthesis.TWLO");
  // BOOTW = 0 without it, TWLO would change nothing: refused, at the alias.
  const std::string error = ErrorOf(R"j({"name": "t",
    "base": {"synthesis": {"IDVEL": 30500, "BOOTW": 0}},
    "variables": [{"alias": "liftoff_tw", "values": [1.25]}], "design": {"type": "grid"}})j");
  EXPECT_NE(error.find("TWLOI"), std::string::npos) << error;
  EXPECT_NE(error.find("/variables/0/alias"), std::string::npos) << error;
}

TEST(StudyExpansion, LogRangeAndRelativeSpan) {
  const Study study = Read(R"j("variables": [
      {"parameter": "synthesis.TWLO", "range": {"from": 1, "to": 100, "count": 3, "scale": "log"}},
      {"parameter": "orbiter.C(103)", "span": {"relative": 0.2, "count": 3}}],
    "design": {"type": "grid"})j");
  const auto levels0 = study.variables[0].Levels();
  ASSERT_EQ(levels0.size(), 3u);
  EXPECT_DOUBLE_EQ(levels0[1], 10.0);
  const auto levels1 = study.variables[1].Levels();
  EXPECT_DOUBLE_EQ(levels1[0], 20000.0);
  EXPECT_DOUBLE_EQ(levels1[1], 25000.0);
  EXPECT_DOUBLE_EQ(levels1[2], 30000.0);
  EXPECT_EQ(ExpandStudy(study).size(), 9u);
}

TEST(StudyExpansion, OneAtATimeRecordsRoles) {
  const Study study = Read(R"j("variables": [
      {"parameter": "orbiter.C(103)", "step": {"absolute": 500}},
      {"parameter": "synthesis.TWLO"}],
    "design": {"type": "one_at_a_time"})j");
  const auto cases = ExpandStudy(study);
  ASSERT_EQ(cases.size(), 5u);
  EXPECT_EQ(cases[0].role, CaseRole::kBase);
  EXPECT_EQ(cases[0].identity, CaseIdentity(study.base));  // the base itself, bit for bit
  EXPECT_EQ(cases[1].role, CaseRole::kMinus);
  EXPECT_EQ(cases[1].role_variable, 0);
  EXPECT_EQ(cases[1].values[0], 24500);
  EXPECT_EQ(cases[2].role, CaseRole::kPlus);
  EXPECT_EQ(cases[2].input.orbiter.Get("C", {103}), 25500);
  EXPECT_EQ(cases[2].input.synthesis.Get("TWLO"), 1.371);  // the other variable at its base
  EXPECT_EQ(cases[3].role_variable, 1);
  EXPECT_DOUBLE_EQ(cases[4].values[1], 1.371 * 1.01);  // default step: 1 % of the base
}

TEST(StudyExpansion, LatinHypercubeStratifiesEveryVariable) {
  const Study study = Read(R"j("variables": [
      {"parameter": "orbiter.C(103)", "range": {"from": 0, "to": 10, "count": 2}},
      {"parameter": "synthesis.TWLO", "range": {"from": 1, "to": 2, "count": 2}}],
    "design": {"type": "latin_hypercube", "samples": 10, "seed": 7})j");
  const auto cases = ExpandStudy(study);
  ASSERT_EQ(cases.size(), 10u);
  std::set<int> strata0, strata1;
  for (const StudyCase& c : cases) {
    strata0.insert(static_cast<int>(std::floor(c.values[0])));
    strata1.insert(static_cast<int>(std::floor((c.values[1] - 1) * 10)));
  }
  EXPECT_EQ(strata0.size(), 10u);
  EXPECT_EQ(strata1.size(), 10u);
  // The seed fixes the sample; another seed moves it.
  EXPECT_EQ(ExpandStudy(study)[3].identity, cases[3].identity);
  Study other = study;
  other.design.seed = 8;
  EXPECT_NE(ExpandStudy(other)[3].identity, cases[3].identity);
}

TEST(StudyExpansion, SobolDesign) {
  const Study study = Read(R"j("variables": [
      {"parameter": "orbiter.C(103)", "range": {"from": 0, "to": 8, "count": 2}},
      {"parameter": "synthesis.TWLO", "values": [1, 2, 3, 4]}],
    "design": {"type": "sobol", "samples": 8, "seed": 0})j");
  const auto cases = ExpandStudy(study);
  ASSERT_EQ(cases.size(), 8u);
  // Unshifted Sobol: point 1 is (1/2, 1/2), point 2 (3/4, 1/4).
  EXPECT_EQ(cases[1].values[0], 4.0);
  EXPECT_EQ(cases[1].values[1], 3.0);
  EXPECT_EQ(cases[2].values[0], 6.0);
  EXPECT_EQ(cases[2].values[1], 2.0);
}

TEST(Sampling, SobolKnownPointsAndNetProperty) {
  const SobolSequence sobol(SobolSequence::kMaxDimensions);
  const double expected[5][2] = {{0, 0}, {0.5, 0.5}, {0.75, 0.25}, {0.25, 0.75}, {0.375, 0.375}};
  for (int i = 0; i < 5; ++i) {
    const auto p = sobol.Point(i);
    EXPECT_EQ(p[0], expected[i][0]) << i;
    EXPECT_EQ(p[1], expected[i][1]) << i;
  }
  // Every dimension: the first 2^m points fill the 2^m strata once each.
  constexpr int kPoints = 256;
  for (const auto& shift : {std::vector<std::uint32_t>{}, SobolShift(16, 42)}) {
    std::vector<std::set<int>> strata(SobolSequence::kMaxDimensions);
    std::set<std::pair<int, int>> boxes;  // dims 1-2: a (0, 8, 2)-net, 16 x 16 boxes
    for (int i = 0; i < kPoints; ++i) {
      const auto p = sobol.Point(i, shift);
      for (int d = 0; d < SobolSequence::kMaxDimensions; ++d) {
        ASSERT_GE(p[d], 0.0);
        ASSERT_LT(p[d], 1.0);
        strata[d].insert(static_cast<int>(p[d] * kPoints));
      }
      boxes.insert({static_cast<int>(p[0] * 16), static_cast<int>(p[1] * 16)});
    }
    for (int d = 0; d < SobolSequence::kMaxDimensions; ++d)
      EXPECT_EQ(strata[d].size(), static_cast<size_t>(kPoints)) << "dimension " << d + 1;
    EXPECT_EQ(boxes.size(), 256u);
  }
}

TEST(Sampling, LatinHypercubeIsReproducible) {
  EXPECT_EQ(LatinHypercube(5, 3, 11), LatinHypercube(5, 3, 11));
  EXPECT_NE(LatinHypercube(5, 3, 11), LatinHypercube(5, 3, 12));
  SplitMix64 rng(0);
  EXPECT_EQ(rng.Next(), 0xe220a8397b1dcdafull);  // the published first output for seed 0
}

TEST(StudyReader, ErrorsNameTheJsonPathAndPosition) {
  const std::string text = "{\"name\": \"t\", " + kBase + R"j(,
  "variables": [
    {"parameter": "orbiter.C(103)", "values": [1]},
    {"parameter": "trajectory.PITZ(1)", "values": [1]}
 ],
  "design": {"type": "grid"}})j";
  const std::string error = ErrorOf(text);
  EXPECT_NE(error.find("bad.json:4:6"), std::string::npos) << error;
  EXPECT_NE(error.find("/variables/1/parameter"), std::string::npos) << error;
  EXPECT_NE(error.find("nearest manual name: PITX"), std::string::npos) << error;
}

TEST(StudyReader, RejectsWhatItShould) {
  struct Bad {
    std::string body, path;
  };
  const std::vector<Bad> bad = {
      {R"j("variables": [{"parameter": "orbiter.C(301)", "values": [1]}], "design": {"type": "grid"})j",
       "/variables/0/parameter"},
      {R"j("variables": [{"parameter": "orbiter.LAT", "values": [1]}], "design": {"type": "grid"})j",
       "/variables/0/parameter"},
      {R"j("variables": [{"parameter": "synthesis.TWLO"}], "design": {"type": "grid"})j",
       "/variables/0"},
      {R"j("variables": [{"alias": "staging_q_psf", "values": [0]}], "design": {"type": "grid"})j",
       "/variables/0"},
      {R"j("variables": [{"alias": "nope", "values": [1]}], "design": {"type": "grid"})j",
       "/variables/0/alias"},
      {R"j("variables": [{"parameter": "synthesis.TWLO", "values": [1]}], "design": {"type": "cube"})j",
       "/design/type"},
      {R"j("variables": [{"parameter": "synthesis.TWLO", "values": [1]}], "design": {"type": "sobol"})j",
       "/design"},
      {R"j("variables": [{"parameter": "synthesis.TWLO", "values": [1], "extra": 1}], "design": {"type": "grid"})j",
       "/variables/0/extra"},
      {R"j("variables": [{"parameter": "synthesis.IVACO(7..5)", "values": [1]}], "design": {"type": "grid"})j",
       "/variables/0/parameter"},
      {R"j("variables": [{"parameter": "synthesis.TWLO", "values": [1]}], "design": {"type": "grid"}, "mode": "fast")j",
       "/mode"},
      {R"j("fixed": {"synthesis.TWLOO": 1}, "variables": [{"parameter": "synthesis.TWLO", "values": [1]}], "design": {"type": "grid"})j",
       "/fixed/synthesis.TWLOO"},
  };
  for (const Bad& b : bad) {
    const std::string error = ErrorOf("{\"name\": \"t\", " + kBase + ", " + b.body + "}");
    EXPECT_NE(error.find("(at " + b.path + ")"), std::string::npos) << b.body << "\n" << error;
  }
  EXPECT_NE(ErrorOf("{\"name\": 1}").find("/name"), std::string::npos);
  EXPECT_NE(ErrorOf("{\"name\": \"t\",\n \"base\": 1,}").find("bad.json:2:"), std::string::npos)
      << ErrorOf("{\"name\": \"t\",\n \"base\": 1,}");
}

TEST(StudyReader, BasePathIsRelativeToTheStudyAndFixedApplies) {
  const auto dir = testing::SourceDir() / "studies";
  const Study study = ReadStudy(R"j({"name": "t", "base": "decks/gtsm-single-stage.deck",
      "mode": "trajectory", "fixed": {"trajectory.PSIDT(2)": 0.4}, "variables": [{"parameter": "trajectory.STGV(2)", "values": [15]}], "design": {"type": "grid"}})j",
                                dir / "t.json");
  EXPECT_EQ(study.mode, synthesis::EvaluationMode::kTrajectory);
  EXPECT_EQ(study.base.trajectory.Get("PSIDT", {2}), 0.4);
  EXPECT_EQ(study.base.trajectory.Get("WGH"), 100000.0);
}

TEST(StudyReader, ExampleStudiesRead) {
  for (const char* name :
       {"payload-sweep.json", "tw-isp-grid.json", "staging-q-sweep.json", "baseline-lhs.json",
        "baseline-derivatives.json", "convair-1970-derivatives.json", "gtsm-pitch-sweep.json"}) {
    const auto path = testing::SourceDir() / "studies" / name;
    Study study;
    ASSERT_NO_THROW(study = ReadStudyFile(path)) << name;
    EXPECT_FALSE(ExpandStudy(study).empty()) << name;
  }
}

}  // namespace
}  // namespace sssp::sweep

namespace sssp::sweep {
namespace {

TEST(StudyReader, WarmStartIsBaseOrOffAndAnythingElseIsNamed) {
  const std::string design =
      R"j("variables": [{"parameter": "orbiter.C(103)", "values": [30000]}], "design": {"type": "grid"})j";
  EXPECT_EQ(Read(design).warm_start, WarmStartMode::kOff);
  EXPECT_EQ(Read(R"j("warm_start": "base", )j" + design).warm_start, WarmStartMode::kBase);
  EXPECT_EQ(Read(R"j("warm_start": "off", )j" + design).warm_start, WarmStartMode::kOff);
  for (const std::string bad : {R"j("neighbour")j", "true", "1"}) {
    const std::string error =
        ErrorOf("{\"name\": \"t\", " + kBase + ",\n \"warm_start\": " + bad + ", " + design + "}");
    EXPECT_NE(error.find("bad.json:2:"), std::string::npos) << error;
    EXPECT_NE(error.find("warm_start"), std::string::npos) << error;
    EXPECT_NE(error.find("\"base\""), std::string::npos) << error;
  }
}

}  // namespace
}  // namespace sssp::sweep
