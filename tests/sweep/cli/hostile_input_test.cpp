// Hostile input through every command that reads a file: each ends in exit 2
// and a message naming the file (and the line and column where there is
// one), never a crash, a hang or unbounded memory. Each test is the
// reproduction of a defect that once crashed or exhausted a reader.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "tests/support/test_paths.h"

namespace sssp {
namespace {

using testing::CliPath;
using testing::CommandResult;
using testing::RunCommand;
using testing::ScratchDir;
using testing::SourceDir;

using testing::Sssp;

std::string Deck() {
  return (SourceDir() / "studies" / "decks" / "gtsm-single-stage.deck").string();
}

// A trajectory study of `base` (a JSON value) with `variables` (a JSON array).
std::filesystem::path WriteStudy(const std::filesystem::path& path, const std::string& base,
                                 const std::string& variables,
                                 const std::string& design = R"j({"type": "grid"})j") {
  std::ofstream(path) << R"j({"name": "hostile", "mode": "trajectory", "base": )j" << base
                      << R"j(, "variables": )j" << variables << R"j(, "design": )j" << design
                      << "}";
  return path;
}

std::string Quoted(const std::filesystem::path& path) { return "\"" + path.string() + "\""; }

const char* kOneVariable = R"j([{"parameter": "trajectory.PSIDT(2)", "values": [0.5]}])j";

// Expects exit 2 and every one of `needles` in the output.
void ExpectBadInput(const std::string& args, const std::vector<std::string>& needles) {
  SCOPED_TRACE(args);
  const CommandResult r = Sssp(args);
  EXPECT_EQ(r.exit_code, 2) << r.output;
  for (const std::string& needle : needles) {
    EXPECT_NE(r.output.find(needle), std::string::npos) << "no '" << needle << "' in\n" << r.output;
  }
}

// D1: a number beyond the range of a double was an uncaught out_of_range (exit 134).
TEST(HostileInput, ANumberOutsideTheRangeOfADoubleIsPositioned) {
  const auto dir = ScratchDir();
  const auto big = dir / "big.json";
  std::ofstream(big) << "{\"orbiter\": {\"C(103)\": 1e400}}\n";
  const std::string at = big.string() + ":1:24: error:";
  const std::vector<std::string> expected = {at, "1e400", "outside the range of a double"};
  ExpectBadInput("deck check " + big.string(), expected);
  ExpectBadInput("deck to-json " + big.string(), expected);
  ExpectBadInput("deck punch " + big.string(), expected);
  ExpectBadInput("trajectory " + big.string(), expected);
  ExpectBadInput("run " + big.string(), expected);

  const auto db = (dir / "r.sqlite").string();
  const auto inline_base =
      WriteStudy(dir / "inline.json", R"j({"orbiter": {"C(103)": -1e400}})j", kOneVariable);
  ExpectBadInput("study run " + inline_base.string() + " --db " + db,
                 {inline_base.string() + ":1:", "-1e400", "outside the range"});
  const auto in_values =
      WriteStudy(dir / "values.json", Quoted(Deck()),
                 R"j([{"parameter": "trajectory.PSIDT(2)", "values": [0.5, 123456789e999]}])j");
  ExpectBadInput("study run " + in_values.string() + " --db " + db,
                 {in_values.string() + ":1:", "123456789e999", "outside the range"});
  const auto base_file = WriteStudy(dir / "base-file.json", Quoted(big), kOneVariable);
  ExpectBadInput("study run " + base_file.string() + " --db " + db, {at, "does not read"});

  const auto expect = dir / "big.expect.json";
  std::ofstream(expect) << R"j({"expectations": [{"metric": "glow_lb", "min": 1e309}]})j";
  ExpectBadInput("check " + (SourceDir() / "studies" / "ci-sensitivity.json").string() +
                     " --expect " + expect.string() + " --db " + db,
                 {expect.string() + ":1:", "1e309", "outside the range"});
}

// D2: nesting 50,000 deep overflowed the stack (exit 139).
TEST(HostileInput, DeepNestingIsRefusedAtTheLevelPastTheLimit) {
  const auto dir = ScratchDir();
  const int n = 50000;
  const std::string deep = "[" + std::string(n - 1, '[') + std::string(n, ']');
  const auto deck = dir / "deep.json";
  std::ofstream(deck) << "{\"orbiter\":" << deep << "}";
  // The opening brace is level 1; the 64th '[' is level 65, at column 11 + 63.
  const std::vector<std::string> expected = {deck.string() + ":1:75: error:", "deeper than 64"};
  ExpectBadInput("deck check " + deck.string(), expected);
  ExpectBadInput("run " + deck.string(), expected);

  const auto db = (dir / "r.sqlite").string();
  const auto study = WriteStudy(dir / "deep-study.json", Quoted(Deck()), deep);
  ExpectBadInput("study run " + study.string() + " --db " + db,
                 {study.string() + ":1:", "deeper than 64"});
  const auto expect = dir / "deep.expect.json";
  std::ofstream(expect) << R"j({"expectations": )j" << deep << "}";
  ExpectBadInput("check " + (SourceDir() / "studies" / "ci-sensitivity.json").string() +
                     " --expect " + expect.string() + " --db " + db,
                 {expect.string() + ":1:", "deeper than 64"});

  // 64 levels still read (and fail only for what they hold).
  const auto ok = dir / "ok.json";
  std::ofstream(ok) << "{\"orbiter\": {\"C(103)\":" << std::string(62, '[') << "1"
                    << std::string(62, ']') << "}}";
  const CommandResult r = Sssp("deck check " + ok.string());
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_EQ(r.output.find("deeper than"), std::string::npos) << r.output;
}

// D3: a base path that is a symbolic link loop threw filesystem_error (abort).
TEST(HostileInput, ASymbolicLinkLoopIsBadInput) {
  const auto dir = ScratchDir();
  std::filesystem::create_symlink(dir / "la", dir / "lb");
  std::filesystem::create_symlink(dir / "lb", dir / "la");
  const auto study = WriteStudy(dir / "loop.json", Quoted(dir / "la"), kOneVariable);
  ExpectBadInput(
      "study run " + study.string() + " --db " + (dir / "r.sqlite").string(),
      {(dir / "la").string() + ": error: cannot open the file", "symbolic links", "does not read"});
  ExpectBadInput("deck check " + (dir / "la").string(), {"symbolic links"});
}

// D5: /dev/zero was read without bound, a directory was "the deck is empty".
TEST(HostileInput, OnlyRegularFilesAreRead) {
  const auto dir = ScratchDir();
  const auto db = (dir / "r.sqlite").string();
  const auto zero = WriteStudy(dir / "zero.json", "\"/dev/zero\"", kOneVariable);
  ExpectBadInput("study run " + zero.string() + " --db " + db,
                 {"/dev/zero: error:", "not a regular file"});
  ExpectBadInput("deck check /dev/urandom", {"/dev/urandom: error:", "not a regular file"});
  const auto directory = WriteStudy(dir / "dir.json", Quoted(dir), kOneVariable);
  ExpectBadInput("study run " + directory.string() + " --db " + db, {"is a directory"});
  ExpectBadInput("deck check " + dir.string(), {"is a directory"});
  ExpectBadInput("study run " + dir.string() + " --db " + db, {"is a directory"});
}

// A file over the size limit is refused before it is read; the flag raises it.
TEST(HostileInput, FilesOverTheSizeLimitAreRefusedUnlessTheLimitIsRaised) {
  const auto dir = ScratchDir();
  const auto deck = dir / "padded.deck";
  {
    std::ifstream in(Deck());
    std::ofstream out(deck);
    out << in.rdbuf() << std::string(1536 * 1024, '\n');  // blank cards: 1.5 MiB more
  }
  ExpectBadInput("deck check --max-file-mib 1 " + deck.string(),
                 {deck.string() + ": error:", "larger than the limit of 1 MiB", "--max-file-mib"});
  EXPECT_EQ(Sssp("deck check --max-file-mib 2 " + deck.string()).exit_code, 0);
  EXPECT_EQ(Sssp("deck check " + deck.string()).exit_code, 0);  // the default is 64 MiB
  const auto study = WriteStudy(dir / "s.json", Quoted(deck), kOneVariable);
  ExpectBadInput("study expand --max-file-mib 1 " + study.string(), {"larger than the limit"});
  EXPECT_EQ(Sssp("study expand --max-file-mib 2 " + study.string()).exit_code, 0);
  EXPECT_EQ(Sssp("deck check --max-file-mib 0 " + deck.string()).exit_code, 1);
}

// D4: a 100000 x 100000 grid ran out of memory expanding; the bound comes first.
TEST(HostileInput, AStudyWithMoreThanMaxCasesIsRefusedBeforeExpansion) {
  const auto dir = ScratchDir();
  const auto grid = WriteStudy(dir / "grid.json", Quoted(Deck()), R"j([
      {"parameter": "trajectory.PSIDT(2)", "range": {"from": 0.3, "to": 0.7, "count": 100000}},
      {"parameter": "trajectory.WGH", "range": {"from": 9e4, "to": 1e5, "count": 100000}}])j");
  ExpectBadInput("study run " + grid.string() + " --db " + (dir / "r.sqlite").string(),
                 {"/variables", "10,000,000,000 cases, more than --max-cases 10,000,000"});
  EXPECT_FALSE(std::filesystem::exists(dir / "r.sqlite"));
  const auto lhs = WriteStudy(
      dir / "lhs.json", Quoted(Deck()),
      R"j([{"parameter": "trajectory.PSIDT(2)", "range": {"from": 0.3, "to": 0.7, "count": 2}}])j",
      R"j({"type": "latin_hypercube", "samples": 500})j");
  ExpectBadInput("study expand --max-cases 499 " + lhs.string(),
                 {"/design/samples", "500 cases, more than --max-cases 499"});
  EXPECT_EQ(Sssp("study expand --max-cases 500 " + lhs.string()).exit_code, 0);
  ExpectBadInput("check " + (SourceDir() / "studies" / "ci-sensitivity.json").string() +
                     " --expect " +
                     (SourceDir() / "studies" / "ci-sensitivity.expect.json").string() +
                     " --max-cases 2 --db " + (dir / "c.sqlite").string(),
                 {"more than --max-cases 2"});
}

// W5: a deck of millions of repeated assignments printed a warning for each.
TEST(HostileInput, WarningsAreCappedPerFile) {
  const auto dir = ScratchDir();
  const auto deck = dir / "repeated.deck";
  {
    std::ifstream in(Deck());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::string repeated;
    for (int i = 0; i < 20000; ++i) repeated += " PSIDT(2)=0.5,\n";
    text.insert(text.find(" LAT=28.5"), repeated);
    std::ofstream(deck) << text;
  }
  const CommandResult r = Sssp("deck check " + deck.string());
  EXPECT_EQ(r.exit_code, 0) << r.output.substr(0, 2000);
  std::istringstream lines(r.output);
  int warning_lines = 0;
  for (std::string line; std::getline(lines, line);)
    warning_lines += line.find(": warning: ") != line.npos;
  EXPECT_EQ(warning_lines, 101) << r.output.substr(0, 2000);
  // 20,001 assignments of PSIDT(2) (the deck's own one after them): 20,000
  // set it again, of which the first 100 are printed.
  EXPECT_NE(r.output.find("... and 19,900 more warnings"), std::string::npos)
      << r.output.substr(r.output.size() - std::min<size_t>(r.output.size(), 2000));
}

// W9: --threads above the core count was capped with only a TBB warning.
TEST(HostileInput, MoreThreadsThanCoresIsSaid) {
  const auto dir = ScratchDir();
  const auto study = WriteStudy(dir / "t.json", Quoted(Deck()), kOneVariable);
  const CommandResult r =
      Sssp("study run --threads 4096 " + study.string() + " --db " + (dir / "r.sqlite").string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("warning: --threads 4096 is more than the "), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace sssp
