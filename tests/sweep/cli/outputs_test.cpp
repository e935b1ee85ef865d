// The files commands write: never over an input, whole or not at all, and
// every failed write is an exit code. Each test is the reproduction of a
// defect: `report -o DB` left HTML where the database was, `export -o DB`
// truncated it, `run X --json X` overwrote the deck, and write errors (a full
// disk, /dev/full) exited 0.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "sweep/store/sqlite.h"
#include "tests/support/test_paths.h"

namespace sssp {
namespace {

using testing::CliPath;
using testing::CommandResult;
using testing::RunCommand;
using testing::ScratchDir;
using testing::SourceDir;

using testing::Sssp;

std::string Deck(const std::string& name) {
  return (SourceDir() / "studies" / "decks" / name).string();
}

// A results database of the payload study (7 synthesis cases).
std::filesystem::path PayloadDatabase(const std::filesystem::path& dir) {
  const auto db = dir / "results.sqlite";
  const CommandResult r =
      Sssp("study run " + (SourceDir() / "studies" / "payload-sweep.json").string() + " --db " +
           db.string() + " --threads 2");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return db;
}

void ExpectRefusedOverInput(const std::string& args, const std::filesystem::path& input) {
  SCOPED_TRACE(args);
  const std::string before = testing::FileText(input);
  ASSERT_FALSE(before.empty());
  const CommandResult r = Sssp(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("the output is the input"), std::string::npos) << r.output;
  EXPECT_EQ(testing::FileText(input), before) << input << " was changed";
}

TEST(Outputs, AnOutputThatIsAnInputIsRefusedAndTheInputKept) {
  const auto dir = ScratchDir();
  const auto db = PayloadDatabase(dir);
  const auto deck = dir / "trial.deck";
  std::filesystem::copy_file(Deck("baseline-25klb.deck"), deck);
  const auto gtsm = dir / "gtsm.deck";
  std::filesystem::copy_file(Deck("gtsm-single-stage.deck"), gtsm);
  std::filesystem::create_hard_link(db, dir / "hard-link.sqlite");
  std::filesystem::create_symlink(db, dir / "symbolic-link.sqlite");
  const std::string d = " --db " + db.string();
  for (const std::string& output :
       {db.string(), (dir / "." / "results.sqlite").string(), (dir / "hard-link.sqlite").string(),
        (dir / "symbolic-link.sqlite").string()}) {
    ExpectRefusedOverInput("report" + d + " -o " + output, db);
    ExpectRefusedOverInput("export" + d + " -o " + output, db);
  }
  ExpectRefusedOverInput("run " + deck.string() + " -q --json " + deck.string(), deck);
  ExpectRefusedOverInput("run " + deck.string() + " -q --trajectory " + deck.string(), deck);
  ExpectRefusedOverInput("run " + deck.string() + " -q --punch " + deck.string(), deck);
  ExpectRefusedOverInput("deck to-json " + deck.string() + " -o " + deck.string(), deck);
  ExpectRefusedOverInput("deck punch " + deck.string() + " -o " + deck.string(), deck);
  ExpectRefusedOverInput("trajectory " + gtsm.string() + " --csv " + gtsm.string(), gtsm);
}

// Each of these exited 0 with nothing written.
TEST(Outputs, AFailedWriteIsAnError) {
  const auto dir = ScratchDir();
  const auto db = PayloadDatabase(dir);
  const std::string trial = Deck("baseline-25klb.deck");
  const std::vector<std::string> commands = {
      "trajectory " + Deck("gtsm-single-stage.deck") + " --csv /dev/full",
      "run " + trial + " -q --json /dev/full",
      "run " + trial + " -q --trajectory /dev/full",
      "deck to-json " + trial + " -o /dev/full",
      "deck to-json " + trial + " > /dev/full",
      "deck punch " + trial + " > /dev/full",
      "params C > /dev/full",
      "schema case > /dev/full",
      "export --db " + db.string() + " -o /dev/full",
      "export --db " + db.string() + " > /dev/full",
      "report --db " + db.string() + " -o /dev/full",
      "study status --db " + db.string() + " > /dev/full",
  };
  for (const std::string& command : commands) {
    SCOPED_TRACE(command);
    const CommandResult r = Sssp(command);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    // (Where standard output is /dev/full, so is the message: RunCommand adds 2>&1.)
    if (command.find("> /dev/full") == std::string::npos) {
      EXPECT_NE(r.output.find("writing failed"), std::string::npos) << r.output;
    }
  }
}

// A command that fails keeps the old output, and leaves no temporary file
// beside it (output_file_test.cpp holds the same of OutputFile itself).
TEST(Outputs, AFailedCommandKeepsTheOldOutputAndLeavesNoPartialFile) {
  const auto dir = ScratchDir();
  const auto db = PayloadDatabase(dir);
  const auto out = dir / "out";
  std::filesystem::create_directory(out);
  const auto report = out / "report.html";
  std::ofstream(report) << "the report of yesterday\n";
  const CommandResult r =
      Sssp("report --db " + db.string() + " --study no_such_study -o " + report.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(testing::FileText(report), "the report of yesterday\n");
  const CommandResult ok = Sssp("report --db " + db.string() + " -o " + report.string());
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_NE(testing::FileText(report).find("<html"), std::string::npos);
  const CommandResult csv = Sssp("export --db " + db.string() + " -o " + (out / "a.csv").string());
  EXPECT_EQ(csv.exit_code, 0) << csv.output;
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(out))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"a.csv", "report.html"}));
}

// `--db ""` threw from the file system (exit 134) or opened SQLite's private
// temporary database.
TEST(Outputs, AnEmptyDatabasePathIsAUsageError) {
  const std::string study = (SourceDir() / "studies" / "payload-sweep.json").string();
  const std::vector<std::string> commands = {"study run " + study + " --db ''",
                                             "study status --db ''",
                                             "report --db '' -o x.html",
                                             "export --db ''",
                                             "sensitivity --db ''",
                                             "trade --db '' --x a --y b --metric glow_lb",
                                             "db merge '' x.sqlite"};
  for (const std::string& command : commands) {
    SCOPED_TRACE(command);
    const CommandResult r = Sssp(command);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("an empty path names no file"), std::string::npos) << r.output;
  }
}

// report gave 2 for a missing database where export and sensitivity gave 5,
// and 5 for an unwritable output where export gave 2.
TEST(Outputs, EveryCommandGivesOneCodeForOneFault) {
  const auto dir = ScratchDir();
  const auto missing = (dir / "missing.sqlite").string();
  const std::vector<std::string> commands = {
      "report --db " + missing + " -o " + (dir / "r.html").string(), "export --db " + missing,
      "sensitivity --db " + missing, "trade --db " + missing + " --x a --y b --metric glow_lb"};
  for (const std::string& command : commands) {
    SCOPED_TRACE(command);
    EXPECT_EQ(Sssp(command).exit_code, 5);
  }
  const auto db = PayloadDatabase(dir);
  const std::string unwritable = (dir / "no-such-folder" / "out").string();
  for (const std::string& command :
       std::vector<std::string>{"report --db " + db.string() + " -o " + unwritable,
                                "export --db " + db.string() + " -o " + unwritable}) {
    SCOPED_TRACE(command);
    const CommandResult r = Sssp(command);
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(unwritable), std::string::npos) << r.output;
  }
}

// A stored variable that is NULL (a row edited by hand, or another tool's)
// ended the report in std::map::at (exit 134).
TEST(Outputs, AReportOfACaseWithoutAVariableValueLeavesItOutOfThePlots) {
  const auto dir = ScratchDir();
  const auto db = PayloadDatabase(dir);
  {
    sweep::Connection connection(db, sweep::OpenMode::kReadWrite);
    connection.Exec("UPDATE study_payload_sweep SET payload_lb = NULL WHERE case_index = 2");
  }
  const CommandResult r = Sssp("report --db " + db.string() + " -o " + (dir / "r.html").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(testing::FileText(dir / "r.html").find("1 case has no stored value of a variable"),
            std::string::npos);
}

}  // namespace
}  // namespace sssp
