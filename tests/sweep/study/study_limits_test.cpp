// What a study may ask for, and what its reading and expansion may take: the
// refusals of a study that cannot be run as written (a sobol design past its
// direction numbers, two variables on one parameter, a level that is not
// finite, a negative wall-clock budget, a count past its bound), designs
// generated point by point without changing a point, and the wall-clock
// budget enforced per case.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "engine/input/json_case.h"
#include "engine/synthesis/case_evaluation.h"
#include "sweep/study/expansion.h"
#include "sweep/study/sampling.h"
#include "sweep/study/study.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

// A tiny inline base case so that the reader tests do not depend on a deck.
const std::string kBase =
    R"j("base": {"synthesis": {"IDVEL": 30500}, "orbiter": {"C(103)": 25000}})j";

std::string Document(const std::string& body) {
  return "{\"name\": \"t\", " + kBase + ", " + body + "}";
}

// The reader's message for a study that must not read ("" when it reads).
std::string ErrorOf(const std::string& body) {
  try {
    ReadStudy(Document(body), "bad.json");
  } catch (const input::InputError& e) {
    return e.what();
  }
  return "";
}

std::string Variables(int count, const std::string& design) {
  std::string text = "\"variables\": [";
  for (int i = 0; i < count; ++i) {
    text += std::string(i ? ", " : "") + "{\"name\": \"v" + std::to_string(i) +
            "\", \"parameter\": \"orbiter.C(" + std::to_string(110 + i) +
            ")\", \"range\": {\"from\": 1, \"to\": 2, \"count\": 2}}";
  }
  return text + "], \"design\": " + design;
}

TEST(StudyLimits, SobolTakesAtMostItsDirectionNumbersDimensions) {
  const std::string error = ErrorOf(Variables(17, R"j({"type": "sobol", "samples": 4})j"));
  EXPECT_NE(error.find("bad.json:1:"), std::string::npos) << error;
  EXPECT_NE(error.find("at most 16 variables"), std::string::npos) << error;
  EXPECT_NE(error.find("(at /variables)"), std::string::npos) << error;
  // 16 still reads and expands.
  const Study study =
      ReadStudy(Document(Variables(16, R"j({"type": "sobol", "samples": 4})j")), "t.json");
  EXPECT_EQ(Expansion(study).size(), 4);
}

TEST(StudyLimits, TwoVariablesOnOneParameterElementAreRefused) {
  const std::string same = ErrorOf(R"j("variables": [
      {"name": "w1", "parameter": "orbiter.C(103)", "values": [100000, 110000]},
      {"name": "w2", "parameter": "orbiter.C(103)", "values": [120000, 130000]}],
      "design": {"type": "grid"})j");
  EXPECT_NE(same.find("'w1' and 'w2' both set orbiter.C(103)"), std::string::npos) << same;
  EXPECT_NE(same.find("(at /variables/1)"), std::string::npos) << same;
  // Overlapping element ranges, and an alias on an element another variable names.
  const std::string range = ErrorOf(R"j("variables": [
      {"name": "isp", "parameter": "synthesis.IVACO(5..7)", "values": [440, 450]},
      {"name": "isp6", "parameter": "synthesis.IVACO(6)", "values": [445]}],
      "design": {"type": "grid"})j");
  EXPECT_NE(range.find("'isp' and 'isp6' both set synthesis.IVACO(6)"), std::string::npos) << range;
  const std::string alias = ErrorOf(R"j("variables": [
      {"name": "isp6", "parameter": "synthesis.IVACO(6)", "values": [445]},
      {"alias": "orbiter_isp_vac_s", "values": [440, 450]}],
      "design": {"type": "grid"})j");
  EXPECT_NE(alias.find("'isp6' and 'orbiter_isp_vac_s' both set synthesis.IVACO(6)"),
            std::string::npos)
      << alias;
  // Neighbouring elements are separate parameters.
  EXPECT_EQ(ErrorOf(R"j("variables": [
      {"name": "isp", "parameter": "synthesis.IVACO(5..6)", "values": [440, 450]},
      {"name": "isp7", "parameter": "synthesis.IVACO(7)", "values": [445]}],
      "design": {"type": "grid"})j"),
            "");
}

TEST(StudyLimits, EveryLevelAndParameterValueIsFinite) {
  struct Bad {
    std::string variable, design, expected;
  };
  const std::vector<Bad> bad = {
      {R"j({"name": "w", "parameter": "orbiter.C(103)", "range": {"from": -1.7e308, "to": 1.7e308, "count": 3}})j",
       R"j({"type": "grid"})j", "to - from overflows"},
      {R"j({"name": "w", "parameter": "orbiter.C(103)", "range": {"from": -1.7e308, "to": 1.7e308, "count": 3}})j",
       R"j({"type": "latin_hypercube", "samples": 4})j", "to - from overflows"},
      {R"j({"name": "w", "parameter": "orbiter.C(103)", "range": {"from": 1e-300, "to": 1e300, "count": 3, "scale": "log"}})j",
       R"j({"type": "grid"})j", "to / from"},
      {R"j({"name": "w", "parameter": "orbiter.C(103)", "span": {"relative": 1e305, "count": 3}})j",
       R"j({"type": "grid"})j", "a level is"},
      // A log10 transform of a base whose parameter is 400: the base value is 10^400.
      {R"j({"name": "w", "parameter": "orbiter.C(104)", "transform": "log10", "span": {"relative": 0.1, "count": 3}})j",
       R"j({"type": "grid"})j", "the base value"},
      {R"j({"name": "w", "parameter": "orbiter.C(104)", "transform": "log10"})j",
       R"j({"type": "one_at_a_time"})j", "the base value"},
      // A finite base (1.7e308) stepped past the largest double.
      {R"j({"name": "w", "parameter": "orbiter.C(105)", "step": {"absolute": 1e308}})j",
       R"j({"type": "one_at_a_time"})j", "a level is inf"},
  };
  for (const Bad& b : bad) {
    const std::string body =
        "\"fixed\": {\"orbiter.C(104)\": 400, \"orbiter.C(105)\": 1.7e308}, "
        "\"variables\": [" +
        b.variable + "], \"design\": " + b.design;
    const std::string error = ErrorOf(body);
    EXPECT_NE(error.find("variable 'w': "), std::string::npos) << b.variable << "\n" << error;
    EXPECT_NE(error.find(b.expected), std::string::npos) << b.variable << "\n" << error;
    EXPECT_NE(error.find("must be a finite number (at /variables/0)"), std::string::npos) << error;
  }
  // Wide but finite ranges still read.
  EXPECT_EQ(ErrorOf(R"j("variables": [{"name": "w", "parameter": "orbiter.C(103)",
      "range": {"from": -8e307, "to": 8e307, "count": 3}}], "design": {"type": "sobol", "samples": 4})j"),
            "");
}

TEST(StudyLimits, CountsStateTheirWholeRange) {
  const std::string samples =
      ErrorOf(Variables(2, R"j({"type": "sobol", "samples": 2147483648})j"));
  EXPECT_NE(samples.find("expected an integer from 1 to 10,000,000 (at /design/samples)"),
            std::string::npos)
      << samples;
  const std::string count = ErrorOf(R"j("variables": [{"parameter": "orbiter.C(103)",
      "range": {"from": 1, "to": 2, "count": 0}}], "design": {"type": "grid"})j");
  EXPECT_NE(count.find("expected an integer from 1 to 10,000,000"), std::string::npos) << count;
  const std::string steps = ErrorOf(R"j("budget": {"max_integration_steps": 9223372036854775808},
      "variables": [{"parameter": "orbiter.C(103)", "values": [1]}], "design": {"type": "grid"})j");
  EXPECT_NE(steps.find("expected an integer from 1 to 9,223,372,036,854,775,807"),
            std::string::npos)
      << steps;
}

TEST(StudyLimits, WallClockBudgetIsNotNegative) {
  const std::string error = ErrorOf(R"j("budget": {"max_wall_s": -1},
      "variables": [{"parameter": "orbiter.C(103)", "values": [1]}], "design": {"type": "grid"})j");
  EXPECT_NE(
      error.find("expected wall-clock seconds >= 0 (0: no limit), not -1 (at /budget/max_wall_s)"),
      std::string::npos)
      << error;
  const Study study = ReadStudy(Document(R"j("budget": {"max_wall_s": 0.5},
      "variables": [{"parameter": "orbiter.C(103)", "values": [1]}], "design": {"type": "grid"})j"),
                                "t.json");
  EXPECT_EQ(study.budget.max_wall_s, 0.5);
}

TEST(StudyLimits, ADocumentOfTooManyValuesIsRefusedBeforeItIsParsed) {
  std::string values;
  for (std::size_t i = 0; i <= kMaxStudyJsonValues; ++i) values += "1,";
  values += "1";
  const std::string error = ErrorOf(R"j("variables": [
      {"parameter": "orbiter.C(103)", "values": [)j" +
                                    values + "]}], \"design\": {\"type\": \"grid\"}");
  // The comma that passes the bound, on the document's second line.
  EXPECT_NE(error.find("bad.json:2:"), std::string::npos) << error.substr(0, 300);
  EXPECT_NE(error.find("more than 1,000,000 JSON values"), std::string::npos)
      << error.substr(0, 300);
}

// The Latin hypercube as it was made before its points were drawn on demand:
// every point held. The design must keep every point of it.
std::vector<std::vector<double>> HeldLatinHypercube(int samples, int dimensions,
                                                    std::uint64_t seed) {
  std::vector<std::vector<double>> points(samples, std::vector<double>(dimensions));
  SplitMix64 rng(seed);
  std::vector<int> strata(samples);
  for (int d = 0; d < dimensions; ++d) {
    std::iota(strata.begin(), strata.end(), 0);
    for (int i = samples - 1; i > 0; --i) {
      std::swap(strata[i], strata[rng.NextBelow(static_cast<std::uint64_t>(i) + 1)]);
    }
    for (int i = 0; i < samples; ++i) points[i][d] = (strata[i] + rng.NextUnit()) / samples;
  }
  return points;
}

TEST(StudyLimits, PointByPointDesignsKeepEveryPoint) {
  for (const auto& [samples, dimensions, seed] : std::vector<std::tuple<int, int, std::uint64_t>>{
           {1, 1, 0}, {5, 3, 11}, {97, 7, 0}, {64, 12, 123456789}}) {
    EXPECT_EQ(LatinHypercube(samples, dimensions, seed),
              HeldLatinHypercube(samples, dimensions, seed))
        << samples << " x " << dimensions;
  }
  // Saltelli rows: A_j, B_j, then A_B^i_j, from Sobol point j + 1 after the shift.
  const int samples = 9, dimensions = 3;
  const SaltelliDesign design(samples, dimensions, 4);
  const SobolSequence sobol(2 * dimensions);
  SplitMix64 rng(4);
  std::vector<std::uint32_t> shift(2 * dimensions);
  for (std::uint32_t& s : shift) s = static_cast<std::uint32_t>(rng.Next() >> 32);
  ASSERT_EQ(design.size(), samples * (dimensions + 2));
  for (std::int64_t r = 0; r < design.size(); ++r) {
    const int j = static_cast<int>(r / (dimensions + 2)),
              k = static_cast<int>(r % (dimensions + 2));
    const std::vector<double> u = sobol.Point(static_cast<std::uint32_t>(j) + 1, shift);
    std::vector<double> expected(u.begin() + (k == 1 ? dimensions : 0),
                                 u.begin() + (k == 1 ? 2 * dimensions : dimensions));
    if (k >= 2) expected[k - 2] = u[dimensions + k - 2];
    const SaltelliRow row = design.Row(r);
    EXPECT_EQ(row.unit, expected) << r;
    EXPECT_EQ(row.sample, j);
    EXPECT_EQ(row.variable, k >= 2 ? k - 2 : -1);
    EXPECT_EQ(row.matrix, k == 0   ? SaltelliRow::Matrix::kA
                          : k == 1 ? SaltelliRow::Matrix::kB
                                   : SaltelliRow::Matrix::kAB);
  }
}

TEST(StudyLimits, LatinHypercubeStrataAreBounded) {
  // 100 variables x 3,000,000 samples would keep 300 million strata.
  const std::string error =
      ErrorOf(Variables(100, R"j({"type": "latin_hypercube", "samples": 3000000})j"));
  EXPECT_NE(error.find("3,000,000 samples x 100 variables is more than the 25,000,000"),
            std::string::npos)
      << error;
  EXPECT_NE(error.find("(at /design/samples)"), std::string::npos) << error;
}

// Runs `body` in a child process whose address space is capped at 1 GiB and
// returns its exit status: 0 when `body` finished within it.
template <typename Body>
int ExitCodeWithin1GiB(Body body) {
  const pid_t pid = fork();
  if (pid == 0) {
    // (Not under a sanitizer, whose shadow memory needs terabytes of address
    // space; the normal build holds the bound.)
    if (testing::AddressSpaceCanBeLimited()) {
      const rlimit limit{rlim_t{1} << 30, rlim_t{1} << 30};
      setrlimit(RLIMIT_AS, &limit);
    }
    try {
      body();
    } catch (...) {
      _exit(1);
    }
    _exit(0);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// A saltelli design of 1,000,000 samples of 8 variables has 10 million rows:
// it once held them all (over 1.5 GB); now a row is made when asked for.
TEST(StudyLimits, ALargeSaltelliDesignExpandsWithinAGigabyte) {
  std::string variables = "\"variables\": [";
  for (int i = 0; i < 8; ++i) {
    variables += std::string(i ? ", " : "") + "{\"name\": \"v" + std::to_string(i) +
                 "\", \"parameter\": \"orbiter.C(" + std::to_string(110 + i) +
                 ")\", \"range\": {\"from\": 1, \"to\": 2, \"count\": 2}}";
  }
  const Study study = ReadStudy(
      Document(variables + R"j(], "design": {"type": "saltelli", "samples": 1000000, "seed": 3})j"),
      "t.json");
  EXPECT_EQ(ExitCodeWithin1GiB([&] {
              const Expansion expansion(study);
              if (expansion.size() != 10'000'000) _exit(2);
              const StudyCase last = expansion.At(expansion.size() - 1);
              if (last.role != CaseRole::kSampleAB || last.role_variable != 7) _exit(3);
            }),
            0);
}

// A zip of wide ranges no longer lists its levels: 40 variables of 5,000,000
// levels would be 1.6 GB of them.
TEST(StudyLimits, AZipOfLongRangesExpandsWithinAGigabyte) {
  std::string variables = "\"variables\": [";
  for (int i = 0; i < 40; ++i) {
    variables += std::string(i ? ", " : "") + "{\"name\": \"v" + std::to_string(i) +
                 "\", \"parameter\": \"orbiter.C(" + std::to_string(110 + i) +
                 ")\", \"range\": {\"from\": 1, \"to\": 2, \"count\": 5000000}}";
  }
  const Study study =
      ReadStudy(Document(variables + R"j(], "design": {"type": "zip"})j"), "t.json");
  EXPECT_EQ(ExitCodeWithin1GiB([&] {
              const Expansion expansion(study);
              if (expansion.size() != 5'000'000) _exit(2);
              if (expansion.At(expansion.size() - 1).values.back() != 2.0) _exit(3);
            }),
            0);
}

// The wall-clock budget: a case past it fails with its own code, and a limit
// it does not reach changes nothing. A limit of 1e-300 s is a deadline at the
// case's start, which the first reading of the clock is past.
TEST(StudyLimits, WallClockBudgetStopsACase) {
  const auto trajectory_case = input::ReadCasesFile(
      testing::SourceDir() / "studies" / "decks" / "gtsm-single-stage.deck", nullptr);
  const auto synthesis_case = input::ReadCasesFile(testing::TrialDeck(), nullptr);
  const std::vector<std::pair<model::CaseInput, synthesis::EvaluationMode>> cases = {
      {trajectory_case.front(), synthesis::EvaluationMode::kTrajectory},
      {synthesis_case.front(), synthesis::EvaluationMode::kSynthesis}};
  for (const auto& [input, mode] : cases) {
    synthesis::CaseBudget spent;
    spent.max_wall_s = 1e-300;
    const synthesis::CaseResult stopped = synthesis::EvaluateCase(input, spent, mode);
    EXPECT_EQ(stopped.failure_code, "wall_time_exceeded") << stopped.message;
    EXPECT_NE(stopped.message.find("wall-clock budget"), std::string::npos) << stopped.message;

    synthesis::CaseBudget ample;
    ample.max_wall_s = 1e6;
    const synthesis::CaseResult free = synthesis::EvaluateCase(input, {}, mode);
    const synthesis::CaseResult timed = synthesis::EvaluateCase(input, ample, mode);
    ASSERT_TRUE(free.succeeded()) << free.failure_code << ": " << free.message;
    EXPECT_EQ(timed.failure_code, free.failure_code);
    EXPECT_EQ(timed.rhs_evaluations, free.rhs_evaluations);
    ASSERT_EQ(timed.metrics.size(), free.metrics.size());
    for (size_t i = 0; i < free.metrics.size(); ++i)
      EXPECT_EQ(timed.metrics[i].value, free.metrics[i].value) << free.metrics[i].name;
  }
}

}  // namespace
}  // namespace sssp::sweep
