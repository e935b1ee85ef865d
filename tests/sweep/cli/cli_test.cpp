// The sssp command line end to end: conversions, exit codes, error positions.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "engine/version/build_info.h"
#include "tests/support/test_paths.h"

namespace sssp {
namespace {

using testing::CliPath;
using testing::CommandResult;
using testing::RunCommand;
using testing::SourceDir;

CommandResult Sssp(const std::string& args) { return RunCommand(CliPath().string() + " " + args); }

std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Cli, UsageErrorsExitOne) {
  EXPECT_EQ(Sssp("").exit_code, 1);
  EXPECT_EQ(Sssp("frobnicate").exit_code, 1);
  EXPECT_EQ(Sssp("deck").exit_code, 1);
  EXPECT_EQ(Sssp("deck to-json").exit_code, 1);
  EXPECT_EQ(Sssp("--version").exit_code, 0);
  EXPECT_EQ(Sssp("--help").exit_code, 0);
}

// Every command's --help shows an example and the exit codes it can give.
TEST(Cli, EveryHelpHasAnExampleAndTheExitCodes) {
  for (const char* command : {"", "deck", "deck to-json", "deck punch", "deck check", "trajectory",
                              "params", "schema", "run", "study", "study run", "study status",
                              "study expand", "study case", "sensitivity", "trade", "check",
                              "export", "report", "db", "db merge"}) {
    SCOPED_TRACE(command);
    const auto help = Sssp(std::string(command) + " --help");
    EXPECT_EQ(help.exit_code, 0) << help.output;
    const std::string example = std::string("Example:\n  sssp ") + command;
    EXPECT_NE(help.output.find(example), std::string::npos) << help.output;
    EXPECT_NE(help.output.find("Exit codes:\n  0  ok\n  1  usage error"), std::string::npos)
        << help.output;
  }
  EXPECT_NE(Sssp("run --help").output.find("  3  ran, but some case did not converge"),
            std::string::npos);
  EXPECT_NE(Sssp("study run --help").output.find("  5  results database problem"),
            std::string::npos);
}

TEST(Cli, VersionNamesTheVersionAndTheCommit) {
  const sssp::BuildInfo& build = sssp::GetBuildInfo();
  const auto result = Sssp("--version");
  EXPECT_EQ(result.exit_code, 0);
  EXPECT_NE(result.output.find("sssp " + std::string(build.version) + " (commit " +
                               std::string(build.commit)),
            std::string::npos)
      << result.output;
}

TEST(Cli, DeckToJsonAndPunchRoundTrip) {
  std::vector<std::filesystem::path> decks = {SourceDir() / "studies/decks/baseline-25klb.deck",
                                              SourceDir() / "studies/decks/two-case-example.deck",
                                              testing::TrialDeck()};
  const auto dir = testing::ScratchDir();
  for (const auto& deck : decks) {
    SCOPED_TRACE(deck.string());
    const auto json1 = dir / "1.json", punched = dir / "p.deck", json2 = dir / "2.json";
    ASSERT_EQ(Sssp("deck to-json " + deck.string() + " -o " + json1.string()).exit_code, 0);
    ASSERT_EQ(Sssp("deck punch " + json1.string() + " -o " + punched.string()).exit_code, 0);
    ASSERT_EQ(Sssp("deck to-json " + punched.string() + " -o " + json2.string()).exit_code, 0);
    EXPECT_EQ(Slurp(json1), Slurp(json2));
    EXPECT_NE(Slurp(json1).find("\"IDVEL\""), std::string::npos);
  }
}

TEST(Cli, BadInputExitsTwoWithFileLineColumnAndParameter) {
  const auto dir = testing::ScratchDir();
  const auto deck = dir / "bad.deck";
  std::ofstream(deck) << " 1 1 0 0 0 0\n T\n $DATA3\n C(301)=1.,\n $\n T\n $DATA3\n $\n"
                         " $DATA2\n IDVEL=30500.,\n $\n $DATA1\n LAT=28.5.,\n $\n";
  CommandResult r = Sssp("deck check " + deck.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(
      r.output.find(deck.string() + ":4:4: error: C: subscript 301 outside the dimension C(300)"),
      std::string::npos)
      << r.output;
  r = Sssp("deck to-json " + (dir / "missing.deck").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find("cannot open"), std::string::npos);
  const auto json = dir / "bad.json";
  std::ofstream(json)
      << "{\n \"synthesis\": {\"IDVEL\": 1},\n \"trajectory\": {\"STEP(16)\": 1}\n}\n";
  r = Sssp("deck punch " + json.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.output.find(json.string() + ":3:17: error: STEP:"), std::string::npos) << r.output;
}

TEST(Cli, WarningsGoToStandardErrorAndDoNotFail) {
  const auto dir = testing::ScratchDir();
  const auto deck = dir / "warn.deck";
  std::ofstream(deck) << " 1 1 0 0 0 0\n T\n $DATA3\n $\n T\n $DATA3\n C(129)=1.,\n $\n"
                         " $DATA2\n IDVEL=30500.,\n $\n $DATA1\n $\n";
  CommandResult r = Sssp("deck check " + deck.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(":7:9: warning: C(129): an orbiter input in the booster"),
            std::string::npos)
      << r.output;
}

TEST(Cli, ParamsDescribesTheManualsInputs) {
  CommandResult r = Sssp("params C2");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("C2(25,12,5)"), std::string::npos) << r.output;
  r = Sssp("params LONG --block DATA1");
  EXPECT_NE(r.output.find("LNG  code 6"), std::string::npos) << r.output;
  r = Sssp("params C --block orbiter");
  EXPECT_NE(r.output.find("C(103)"), std::string::npos);
  EXPECT_EQ(Sssp("params XKPTT").exit_code, 2);
  EXPECT_EQ(Sssp("params LAT --block DATA9").exit_code, 1);
}

TEST(Cli, SchemaIsPrinted) {
  CommandResult r = Sssp("schema case");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.output, Slurp(SourceDir() / "schemas" / "case.schema.json"));
}

}  // namespace
}  // namespace sssp

namespace sssp {
namespace {

TEST(Cli, TrajectoryFliesADeckAloneAndWritesItsTimeHistory) {
  const auto dir = testing::ScratchDir();
  const auto csv = dir / "flight.csv";
  CommandResult r =
      Sssp("trajectory " + (SourceDir() / "studies/decks/gtsm-single-stage.deck").string() +
           " --csv " + csv.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("flew 4 sections"), std::string::npos) << r.output;
  const std::string text = Slurp(csv);
  const std::string header = text.substr(0, text.find('\n'));
  EXPECT_EQ(header.rfind("case,section,point,-1 absolute_time [s],0 section_time [s],", 0), 0u)
      << header;
  EXPECT_EQ(Count(text, "case,section,point"), 1u) << "one header";
  EXPECT_NE(header.find(",8 altitude [ft],"), std::string::npos);
  EXPECT_NE(header.find(",103 "), std::string::npos);
  // Every section's start and end is a row.
  size_t starts = 0, ends = 0;
  for (size_t pos = 0; (pos = text.find(",start,", pos)) != std::string::npos; ++pos) ++starts;
  for (size_t pos = 0; (pos = text.find(",end,", pos)) != std::string::npos; ++pos) ++ends;
  EXPECT_EQ(starts, 4u);
  EXPECT_EQ(ends, 4u);
}

TEST(Cli, TrajectoryThatCannotFlyExitsTwo) {
  // The synthesis deck leaves WGH and thrust to the synthesis: alone it cannot fly.
  CommandResult r =
      Sssp("trajectory " + (SourceDir() / "studies/decks/baseline-25klb.deck").string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("WGH"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace sssp

namespace sssp {
namespace {

// The trial deck with one piece of text replaced, written to `path`.
void WriteTrialDeckWith(const std::string& old_text, const std::string& new_text,
                        const std::filesystem::path& path) {
  std::string deck = Slurp(testing::TrialDeck());
  const size_t at = deck.find(old_text);
  ASSERT_NE(at, std::string::npos) << old_text;
  deck.replace(at, old_text.size(), new_text);
  std::ofstream(path) << deck;
}

TEST(CliRun, PrintsTheListingAsTheOriginalAndWritesJsonAndCsv) {
  const auto dir = testing::ScratchDir();
  const std::string deck = testing::TrialDeck().string();
  const auto json = dir / "r.json", csv = dir / "t.csv";
  const auto run =
      testing::RunCommand(testing::CliPath().string() + " run --listing " + deck + " --json " +
                          json.string() + " --trajectory " + csv.string() + " 2>&1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  // PRNTX(1) = 1 (compiled) with YOUT = 3: the $DATA1 tables, no atmosphere table.
  EXPECT_EQ(Count(run.output, "$DATA1 INPUT"), 1u);
  EXPECT_EQ(Count(run.output, "ATMOSPHERE TABLE"), 0u);
  // The weight statements of both stages on the last pass, then COPIES = 6 sheets.
  EXPECT_EQ(Count(run.output, "WEIGHT SUMMARY"), 2u);
  EXPECT_EQ(Count(run.output, "     MASS RATIO "), 6u);
  EXPECT_NE(run.output.find("converged in 3 passes"), std::string::npos) << run.output;
  std::ifstream j(json);
  std::stringstream text;
  text << j.rdbuf();
  EXPECT_NE(text.str().find("\"glow_lb\""), std::string::npos);
  EXPECT_NE(text.str().find("\"status\": \"converged\""), std::string::npos);
  std::ifstream c(csv);
  std::string header;
  std::getline(c, header);
  EXPECT_EQ(header.rfind("case,section,point,", 0), 0u) << header;
}

// Every case's time history under one header, told apart by the case column.
TEST(CliRun, TrajectoryCsvHasOneHeaderAndACaseColumn) {
  const auto dir = testing::ScratchDir();
  const auto csv = dir / "two.csv";
  const auto run = Sssp("run " + (SourceDir() / "studies/decks/two-case-example.deck").string() +
                        " -q --trajectory " + csv.string());
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream rows(csv);
  std::string row;
  std::getline(rows, row);
  ASSERT_EQ(row.rfind("case,section,point,", 0), 0u) << row;
  const size_t columns = Count(row, ",") + 1;
  std::map<std::string, int> rows_of_case;
  while (std::getline(rows, row)) {
    ASSERT_EQ(Count(row, ",") + 1, columns) << row;
    ASSERT_EQ(row.find("section"), std::string::npos) << "a second header: " << row;
    ++rows_of_case[row.substr(0, row.find(','))];
  }
  ASSERT_EQ(rows_of_case.size(), 2u);
  EXPECT_GT(rows_of_case["1"], 10);
  EXPECT_GT(rows_of_case["2"], 10);
}

TEST(CliRun, IosCardPrintsAndPunchesTheStageInputs) {
  // Trial deck: IOS "1 1 1 1 0 0" prints both stages' $DATA3 (MPRNTO, MPRNTB)
  // and $DATA2 (MPRNT = MPRNTB, both blocks read); the second case of the
  // two-case example (IOS "2 2 0 0 0 0") prints neither.
  const std::string trial = testing::TrialDeck().string();
  const auto run =
      testing::RunCommand(testing::CliPath().string() + " run --listing " + trial + " 2>&1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_EQ(Count(run.output, "&PRNTX\n"), 2u);
  EXPECT_EQ(Count(run.output, "&DATA2\n"), 1u);
  EXPECT_NE(run.output.find(" WGROSS=  700000.00000000000     ,\n"), std::string::npos);
  EXPECT_NE(run.output.find(" WGROSS=  4000000.0000000000     ,\n"), std::string::npos);
  EXPECT_NE(run.output.find(" TOLMU=  5.0000000000000001E-004,\n"), std::string::npos);
  EXPECT_NE(run.output.find(" ITPS=7                   ,\n"), std::string::npos);
  const std::string two = (SourceDir() / "studies/decks/two-case-example.deck").string();
  const auto both =
      testing::RunCommand(testing::CliPath().string() + " run --listing " + two + " 2>&1");
  ASSERT_EQ(both.exit_code, 0) << both.output;
  EXPECT_EQ(Count(both.output, "&PRNTX\n"), 2u);  // the first case only
  // MPNCHO/MPNCHB = 1: the cleaned blocks, which read back as the same stages.
  const auto dir = testing::ScratchDir();
  const auto flagged = dir / "punch.deck", cards = dir / "cards.txt";
  ASSERT_NO_FATAL_FAILURE(WriteTrialDeckWith(" 1 1 1 1 0 0", " 1 1 0 0 1 1", flagged));
  const auto punched =
      testing::RunCommand(testing::CliPath().string() + " run " + flagged.string() +
                          " -q --punch " + cards.string() + " 2>&1");
  ASSERT_EQ(punched.exit_code, 0) << punched.output;
  const std::string out = Slurp(cards);
  EXPECT_EQ(Count(out, " $DATA3\n"), 2u) << out;
  EXPECT_NE(out.find("WGROSS=700000."), std::string::npos) << out;
  EXPECT_NE(out.find("WGROSS=4000000."), std::string::npos) << out;
}

TEST(CliRun, SummarySheetByDefaultListingOnRequestOrQuiet) {
  const std::string deck = testing::TrialDeck().string();
  const auto summary =
      testing::RunCommand(testing::CliPath().string() + " run " + deck + " 2>/dev/null");
  EXPECT_EQ(summary.exit_code, 0);
  // One sheet and nothing else: no input dumps, no weight statements, no COPIES copies.
  EXPECT_EQ(summary.output.find("1                         SPACE SHUTTLE SYNTHESIS SUMMARY"), 0u)
      << summary.output.substr(0, 400);
  EXPECT_EQ(Count(summary.output, "WEIGHT SUMMARY"), 0u);
  EXPECT_EQ(Count(summary.output, "&PRNTX"), 0u);
  EXPECT_EQ(Count(summary.output, "$DATA1 INPUT"), 0u);
  EXPECT_EQ(Count(summary.output, "     MASS RATIO "), 1u);
  const auto listing =
      testing::RunCommand(testing::CliPath().string() + " run --listing " + deck + " 2>/dev/null");
  EXPECT_EQ(Count(listing.output, "WEIGHT SUMMARY"), 2u);
  EXPECT_EQ(Count(listing.output, "     MASS RATIO "), 6u);  // COPIES = 6
  const auto both =
      testing::RunCommand(testing::CliPath().string() + " run --listing -q " + deck + " 2>&1");
  EXPECT_EQ(both.exit_code, 1) << both.output;
  const auto quiet = testing::RunCommand(testing::CliPath().string() + " run " + deck + " -q 2>&1");
  EXPECT_EQ(quiet.exit_code, 0);
  EXPECT_EQ(Count(quiet.output, "\n"), 1u) << quiet.output;
}

TEST(CliRun, AnchorsPrintTheCaseBesideThePublishedFigures) {
  const std::string deck = (SourceDir() / "studies/decks/convair-1970-40klb.deck").string();
  const std::string csv = (SourceDir() / "studies/decks/baseline-anchors.csv").string();
  const auto run = Sssp("run " + deck + " -q --anchors " + csv + " 2>/dev/null");
  EXPECT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(
      run.output.find("| design | quantity | published | ours | difference | role | source |"),
      std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("| gross liftoff weight | 3,500,000 lb | "), std::string::npos)
      << run.output;
  EXPECT_NE(run.output.find("anchor (within 5 %: held)"), std::string::npos) << run.output;

  // A row without its quote is refused, naming the line and the column.
  const auto dir = testing::ScratchDir();
  const auto bad = dir / "anchors.csv";
  std::ofstream(bad) << "design,quantity,metric,value,unit,role,tolerance,source,url,quote\n"
                        "X,gross liftoff weight,glow_lb,3500000,lb,anchor,0.05,S,https://a.b/c,\n";
  const auto refused = Sssp("run " + deck + " -q --anchors " + bad.string() + " 2>&1");
  EXPECT_EQ(refused.exit_code, 2) << refused.output;
  EXPECT_NE(refused.output.find(bad.string() +
                                ":2:10: error: quote: every figure quotes its source"),
            std::string::npos)
      << refused.output;

  // A row of the wrong width, a missing column: the same diagnostics, exit 2.
  std::ofstream(bad) << "design,quantity,metric,value,unit,role,tolerance,source,url,quote\n"
                        "X,gross liftoff weight\n";
  const auto narrow = Sssp("run " + deck + " -q --anchors " + bad.string() + " 2>&1");
  EXPECT_EQ(narrow.exit_code, 2) << narrow.output;
  EXPECT_NE(narrow.output.find(bad.string() + ":2: error: 2 cells, header has 10"),
            std::string::npos)
      << narrow.output;
  std::ofstream(bad) << "design,quantity,metric,value,unit,role,tolerance,source,url\n";
  const auto headless = Sssp("run " + deck + " -q --anchors " + bad.string() + " 2>&1");
  EXPECT_EQ(headless.exit_code, 2) << headless.output;
  EXPECT_NE(headless.output.find(bad.string() + ":1: error: quote: the header has no such column"),
            std::string::npos)
      << headless.output;
}

TEST(CliRun, ACaseThatDoesNotConvergeExitsThreeWithItsReason) {
  const auto dir = testing::ScratchDir();
  const auto path = dir / "tight.deck";
  ASSERT_NO_FATAL_FAILURE(
      WriteTrialDeckWith("IDVEL=30500.,", "IDVEL=30500., SYNIT=1., TOLMU=1.E-9,", path));
  const auto run =
      testing::RunCommand(testing::CliPath().string() + " run " + path.string() + " -q 2>&1");
  EXPECT_EQ(run.exit_code, 3) << run.output;
  EXPECT_NE(run.output.find("synthesis_not_converged"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace sssp

namespace sssp {
namespace {

TEST(CliRun, Prntx2WritesTheAscentOfEveryPass) {
  const auto dir = testing::ScratchDir();
  const auto path = dir / "p2.deck", csv = dir / "p2.csv";
  ASSERT_NO_FATAL_FAILURE(WriteTrialDeckWith("IDVEL=30500.,", "IDVEL=30500., PRNTX(2)=1.,", path));
  const auto run = testing::RunCommand(testing::CliPath().string() + " run " + path.string() +
                                       " -q --trajectory " + csv.string() + " 2>&1");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  std::ifstream rows(csv);
  std::string row;
  int ascents = 0;
  while (std::getline(rows, row)) ascents += row.rfind("1,1,start,", 0) == 0 ? 1 : 0;
  EXPECT_EQ(ascents, 3);  // the trial converges in three passes
}

}  // namespace
}  // namespace sssp
