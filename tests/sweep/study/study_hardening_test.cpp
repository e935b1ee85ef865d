// `sssp study` on studies it must refuse or bound: every refusal exits 2 with
// a positioned message before anything is registered, every large legal
// shape stays within 1 GiB of address space (`ulimit -v`), the wall-clock
// budget fails cases with its own code, and numeric flags state their range.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "tests/support/child_process.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

using testing::CliPath;
using testing::RunCommand;
using testing::SourceDir;

std::string Deck() {
  return (SourceDir() / "studies" / "decks" / "gtsm-single-stage.deck").string();
}

// `sssp ARGS`, stdout and stderr together, in a shell whose address space is
// capped at 1 GiB.
std::string SsspWithin1GiB(const std::string& args) {
  return testing::AddressSpaceLimit(1024) + CliPath().string() + " " + args + " 2>&1";
}

// Writes a trajectory-mode study on the single-stage deck.
std::filesystem::path WriteStudy(const std::filesystem::path& dir, const std::string& name,
                                 const std::string& variables, const std::string& design,
                                 const std::string& extra = "") {
  const auto path = dir / (name + ".json");
  std::ofstream(path) << "{\"name\": \"" << name << "\", \"base\": \"" << Deck()
                      << "\", \"mode\": \"trajectory\", " << extra << "\"variables\": ["
                      << variables << "], \"design\": " << design << "}";
  return path;
}

// `count` variables on distinct booster weight elements, each a range of 2
// levels (a trajectory-mode case reads none of them, but each is an input).
std::string RangeVariables(int count, int levels = 2) {
  std::string text;
  for (int i = 0; i < count; ++i) {
    text += std::string(i ? ", " : "") + "{\"name\": \"v" + std::to_string(i) +
            "\", \"parameter\": \"booster.C(" + std::to_string(101 + i) +
            ")\", \"range\": {\"from\": 1, \"to\": 2, \"count\": " + std::to_string(levels) + "}}";
  }
  return text;
}

bool Mentions(const std::string& output, const std::string& text) {
  return output.find(text) != std::string::npos;
}

TEST(StudyHardening, SobolPastSixteenVariablesIsRefusedBeforeRegistration) {
  const auto dir = testing::ScratchDir();
  const auto study =
      WriteStudy(dir, "sobol17", RangeVariables(17), R"j({"type": "sobol", "samples": 4})j");
  const auto expand = RunCommand(SsspWithin1GiB("study expand " + study.string()));
  EXPECT_EQ(expand.exit_code, 2) << expand.output;
  EXPECT_TRUE(Mentions(expand.output, "sobol17.json:1:")) << expand.output;
  EXPECT_TRUE(Mentions(expand.output, "a sobol design takes at most 16 variables"))
      << expand.output;
  const auto db = dir / "r.sqlite";
  const auto run =
      RunCommand(SsspWithin1GiB("study run " + study.string() + " --db " + db.string()));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_TRUE(Mentions(run.output, "at most 16 variables")) << run.output;
  EXPECT_FALSE(std::filesystem::exists(db)) << "nothing is registered";
}

TEST(StudyHardening, TwoVariablesOnOneParameterAreRefused) {
  const auto dir = testing::ScratchDir();
  const auto study =
      WriteStudy(dir, "wgh",
                 R"j({"name": "w1", "parameter": "trajectory.WGH", "values": [100000, 110000]},
      {"name": "w2", "parameter": "trajectory.WGH", "values": [120000, 130000]})j",
                 R"j({"type": "grid"})j");
  const auto expand = RunCommand(SsspWithin1GiB("study expand " + study.string()));
  EXPECT_EQ(expand.exit_code, 2) << expand.output;
  EXPECT_TRUE(Mentions(expand.output, "variables 'w1' and 'w2' both set trajectory.WGH"))
      << expand.output;
  EXPECT_TRUE(Mentions(expand.output, "(at /variables/1)")) << expand.output;
}

TEST(StudyHardening, NonFiniteLevelsAreRefused) {
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudy(
      dir, "huge",
      R"j({"name": "rate", "parameter": "trajectory.PSIDT(2)", "range": {"from": -1.7e308, "to": 1.7e308, "count": 3}})j",
      R"j({"type": "grid"})j");
  const auto expand = RunCommand(SsspWithin1GiB("study expand " + study.string()));
  EXPECT_EQ(expand.exit_code, 2) << expand.output;
  EXPECT_TRUE(Mentions(expand.output, "variable 'rate': to - from overflows")) << expand.output;
  const auto db = dir / "r.sqlite";
  const auto run =
      RunCommand(SsspWithin1GiB("study run " + study.string() + " --db " + db.string()));
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_FALSE(std::filesystem::exists(db)) << "nothing is registered";
}

// 100 variables x 3,000,000 samples: the strata permutations alone would be
// 1.2 GB. Refused, cleanly, under the cap.
TEST(StudyHardening, ALargeLatinHypercubeIsRefusedWithinAGigabyte) {
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudy(dir, "lhs", RangeVariables(100),
                                R"j({"type": "latin_hypercube", "samples": 3000000})j");
  const auto expand = RunCommand(SsspWithin1GiB("study expand " + study.string()));
  EXPECT_EQ(expand.exit_code, 2) << expand.output.substr(0, 2000);
  EXPECT_TRUE(Mentions(expand.output,
                       "3,000,000 samples x 100 variables is more than the "
                       "25,000,000"))
      << expand.output.substr(0, 2000);
}

// A grid of one variable with an explicit list of 8,000,000 values: a legal
// file size, once over a gigabyte of parsed document and positions.
TEST(StudyHardening, AnEightMillionValueListIsRefusedWithinAGigabyte) {
  const auto dir = testing::ScratchDir();
  const auto path = dir / "values.json";
  {
    std::ofstream out(path);
    out << "{\"name\": \"values\", \"base\": \"" << Deck()
        << "\", \"mode\": \"trajectory\",\n \"variables\": [{\"name\": \"rate\", \"parameter\": "
           "\"trajectory.PSIDT(2)\", \"values\": [";
    for (int i = 0; i < 8'000'000; ++i) out << (i ? "," : "") << "0.5";
    out << "]}], \"design\": {\"type\": \"grid\"}}";
  }
  const auto expand = RunCommand(SsspWithin1GiB("study expand " + path.string()));
  EXPECT_EQ(expand.exit_code, 2) << expand.output.substr(0, 2000);
  EXPECT_TRUE(Mentions(expand.output, "values.json:2:")) << expand.output.substr(0, 2000);
  EXPECT_TRUE(Mentions(expand.output, "more than 1,000,000 JSON values"))
      << expand.output.substr(0, 2000);
}

TEST(StudyHardening, WallClockBudgetFailsEveryCaseItStops) {
  const auto dir = testing::ScratchDir();
  const std::string variables =
      R"j({"name": "rate", "parameter": "trajectory.PSIDT(2)", "range": {"from": 0.3, "to": 0.7, "count": 3}})j";
  // A limit of 1e-300 s is a deadline at each case's start.
  const auto flag_study = WriteStudy(dir, "wall_flag", variables, R"j({"type": "grid"})j");
  const auto flag_db = dir / "flag.sqlite";
  const auto flag =
      RunCommand(SsspWithin1GiB("study run " + flag_study.string() + " --db " + flag_db.string() +
                                " --threads 1 --max-wall-s 1e-300"));
  EXPECT_EQ(flag.exit_code, 3) << flag.output;
  EXPECT_TRUE(Mentions(flag.output, "failed wall_time_exceeded: 3")) << flag.output;

  const auto file_study = WriteStudy(dir, "wall_file", variables, R"j({"type": "grid"})j",
                                     R"j("budget": {"max_wall_s": 1e-300}, )j");
  const auto file_db = dir / "file.sqlite";
  const auto file = RunCommand(SsspWithin1GiB("study run " + file_study.string() + " --db " +
                                              file_db.string() + " --threads 1"));
  EXPECT_EQ(file.exit_code, 3) << file.output;
  EXPECT_TRUE(Mentions(file.output, "failed wall_time_exceeded: 3")) << file.output;
  EXPECT_EQ(testing::QueryValue(file_db,
                                "SELECT COUNT(*) FROM study_wall_file WHERE "
                                "failure_code = 'wall_time_exceeded'"),
            "3");

  // An ample limit changes nothing.
  const auto ample_db = dir / "ample.sqlite";
  const auto ample =
      RunCommand(SsspWithin1GiB("study run " + flag_study.string() + " --db " + ample_db.string() +
                                " --threads 1 --max-wall-s 100000"));
  EXPECT_EQ(ample.exit_code, 0) << ample.output;

  // Negative: a usage error for the flag, bad input for the study file.
  const auto negative =
      RunCommand(SsspWithin1GiB("study run " + flag_study.string() + " --db " +
                                (dir / "n.sqlite").string() + " --max-wall-s -1"));
  EXPECT_EQ(negative.exit_code, 1) << negative.output;
  EXPECT_TRUE(
      Mentions(negative.output, "--max-wall-s: expected seconds >= 0 (0: no limit), not '-1'"))
      << negative.output;
  const auto negative_study = WriteStudy(dir, "wall_negative", variables, R"j({"type": "grid"})j",
                                         R"j("budget": {"max_wall_s": -1}, )j");
  const auto negative_file = RunCommand(SsspWithin1GiB("study run " + negative_study.string() +
                                                       " --db " + (dir / "m.sqlite").string()));
  EXPECT_EQ(negative_file.exit_code, 2) << negative_file.output;
  EXPECT_TRUE(Mentions(negative_file.output, "(at /budget/max_wall_s)")) << negative_file.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "m.sqlite"));
}

TEST(StudyHardening, NumericFlagsStateTheirRange) {
  const auto dir = testing::ScratchDir();
  const auto study = WriteStudy(
      dir, "flags", R"j({"name": "rate", "parameter": "trajectory.PSIDT(2)", "values": [0.5]})j",
      R"j({"type": "grid"})j");
  const std::string run = "study run " + study.string() + " --db " + (dir / "f.sqlite").string();
  for (const auto& [flag, expected] : std::vector<std::pair<std::string, std::string>>{
           {"--commit-every 0",
            "--commit-every: expected an integer from 1 to 2,147,483,647, not '0'"},
           {"--commit-every 2147483648",
            "--commit-every: expected an integer from 1 to 2,147,483,647, not '2147483648'"},
           {"--max-steps 0",
            "--max-steps: expected an integer from 1 to 9,223,372,036,854,775,807, not '0'"},
           {"--commit-seconds -3", "--commit-seconds: expected seconds >= 0, not '-3'"},
           {"--max-cases 0",
            "--max-cases: expected an integer from 1 to 9,223,372,036,854,775,807, not '0'"}}) {
    const auto result = RunCommand(SsspWithin1GiB(run + " " + flag));
    EXPECT_EQ(result.exit_code, 1) << flag << "\n" << result.output;
    EXPECT_TRUE(Mentions(result.output, expected)) << flag << "\n" << result.output;
    EXPECT_FALSE(Mentions(result.output, "1797693134862315")) << flag << "\n" << result.output;
  }
}

}  // namespace
}  // namespace sssp::sweep
