// Small, legal-looking inputs that once corrupted the heap, aborted a command
// or took memory in proportion to their cases, run through every command
// that reads them: each ends in a clean result or exit 2 with a positioned
// message. The memory tests run sssp under `ulimit -v` (1 GiB): a file of
// tens of thousands of cases is read one case at a time.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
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

// sssp with its address space limited to `mib` MiB.
CommandResult SsspWithin(int mib, const std::string& args) {
  return RunCommand(testing::AddressSpaceLimit(mib) + CliPath().string() + " " + args);
}

std::filesystem::path SingleStageDeck() {
  return SourceDir() / "studies" / "decks" / "gtsm-single-stage.deck";
}

// A trajectory study of one variable on the base file `base`.
std::filesystem::path WriteStudy(const std::filesystem::path& path,
                                 const std::filesystem::path& base) {
  std::ofstream(path)
      << R"j({"name": "hardening", "mode": "trajectory", "base": ")j" << base.string()
      << R"j(", "variables": [{"parameter": "trajectory.PSIDT(2)", "values": [0.5]}],
  "design": {"type": "grid"}})j";
  return path;
}

// Expects exit 2 and every one of `needles` in the output.
void ExpectBadInput(const std::string& args, const std::vector<std::string>& needles) {
  SCOPED_TRACE(args);
  const CommandResult r = Sssp(args);
  EXPECT_EQ(r.exit_code, 2) << r.output.substr(0, 4000);
  for (const std::string& needle : needles) {
    EXPECT_NE(r.output.find(needle), std::string::npos) << "no '" << needle << "' in\n"
                                                        << r.output.substr(0, 4000);
  }
}

// I1: 2,200 items of 1000000*1. (25 kB) overflowed the int that summed the
// counts, and the fill wrote past the array: "double free or corruption",
// SIGABRT, in every command that reads a deck.
TEST(InputHardening, RepeatCountsThatOverflowedAnIntAreBadInputInEveryCommand) {
  const auto dir = ScratchDir();
  const auto deck = dir / "repeat.deck";
  {
    std::ofstream out(deck);
    out << " 1 1 0 0 0 0\n T\n $DATA3\n $\n T\n $DATA3\n $\n $DATA2\n $\n $DATA1\n C2(1,1,1)=";
    for (int i = 0; i < 2200; ++i) out << (i % 6 == 5 ? "\n " : "") << "1000000*1.,";
    out << "\n $\n";
  }
  const std::vector<std::string> expected = {
      deck.string() + ":11:", "C2(1,1,1): 2200000000 values from C2(1,1,1) run past the end"};
  ExpectBadInput("deck check " + deck.string(), expected);
  ExpectBadInput("deck to-json " + deck.string(), expected);
  ExpectBadInput("deck punch " + deck.string(), expected);
  ExpectBadInput("run " + deck.string(), expected);
  ExpectBadInput("trajectory " + deck.string(), expected);
  const auto study = WriteStudy(dir / "s.json", deck);
  ExpectBadInput("study run " + study.string() + " --db " + (dir / "r.sqlite").string(),
                 {expected[1], "does not read"});
}

// I2: a Latin-1 byte in a TITLES card read in `deck check`, and aborted the
// commands that write JSON (exit 134, "invalid UTF-8"). Every command now
// refuses it where it stands.
TEST(InputHardening, ALatinOneTitleIsRefusedAlikeByEveryCommand) {
  const auto dir = ScratchDir();
  const auto deck = dir / "latin1.deck";
  {
    std::string text = testing::FileText(SingleStageDeck());
    // Both TITLES cards: the booster's is the title a case keeps.
    for (std::size_t at; (at = text.find("GTSM ALONE")) != std::string::npos;)
      text.replace(at, 4, "CAF\xE9");
    std::ofstream(deck, std::ios::binary) << text;
  }
  const std::vector<std::string> expected = {
      deck.string() + ":2:5: error: TITLES: card column 5 holds the byte 0xE9"};
  ExpectBadInput("deck check " + deck.string(), expected);
  ExpectBadInput("deck to-json " + deck.string(), expected);
  ExpectBadInput("run " + deck.string() + " --json " + (dir / "r.json").string(), expected);
  ExpectBadInput("trajectory " + deck.string(), expected);
  const auto study = WriteStudy(dir / "s.json", deck);
  ExpectBadInput("study run " + study.string() + " --db " + (dir / "r.sqlite").string(),
                 {expected[0], "does not read"});
}

// I4: duplicate keys of a JSON case are said, with both positions.
TEST(InputHardening, AJsonKeyGivenTwiceIsAWarning) {
  const auto dir = ScratchDir();
  const auto json = dir / "twice.json";
  std::ofstream(json) << "{\"title\": \"A\",\n \"title\": \"B\", \"synthesis\": {\"IDVEL\": 1}}\n";
  const CommandResult r = Sssp("deck check " + json.string());
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find(json.string() +
                          ":2:2: warning: title: the key is given twice in this object (first at "
                          "line 1, column 2); the later value is kept (at /title)"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("\"B\""), std::string::npos) << r.output;
}

// The 10,000-case shape of the issue (a full first case, then cases that
// change only MULT), at `cases` cases.
std::filesystem::path WriteManyCaseDeck(const std::filesystem::path& path, int cases) {
  std::string first = testing::FileText(SingleStageDeck());
  first.insert(first.find(" LAT=28.5"), " MULT=1.,\n");
  std::ofstream out(path);
  out << first;
  for (int c = 2; c <= cases; ++c) {
    out << " 0 0 0 0 0 0\n $DATA2\n $\n $DATA1\n" << (c < cases ? " MULT=1.,\n" : "") << " $\n";
  }
  return path;
}

// Expects `args` to end with `exit_code` within 1 GiB of address space, its
// output holding `needle`.
void ExpectWithinOneGiB(const std::string& args, const std::string& needle, int exit_code = 0) {
  SCOPED_TRACE(args);
  const CommandResult r = SsspWithin(1024, args);
  EXPECT_EQ(r.exit_code, exit_code) << r.output.substr(0, 4000);
  EXPECT_NE(r.output.find(needle), std::string::npos) << r.output.substr(0, 4000);
}

// I3: about 52 kB a case were held for every case of a file: 100,000 empty
// JSON cases (300 kB) passed 4 GB; a 10,000-case deck took 520 MB. The deck
// commands now hold one case (a deck two: the next starts from the last).
TEST(InputHardening, ManyCaseFilesAreReadOneCaseAtATimeInBoundedMemory) {
  const auto dir = ScratchDir();
  // The sizes are those that took more than 1 GiB before. Under a sanitizer
  // the address space cannot be capped (testing::AddressSpaceCanBeLimited),
  // so there the same commands run on a tenth of the cases: what they print
  // is checked in the time a sanitizer build has, and the normal build holds
  // the bound on the sizes that broke it.
  const int scale = testing::AddressSpaceCanBeLimited() ? 1 : 10;
  const int deck_cases = 30000 / scale, json_cases = 100000 / scale;
  const std::string deck_count = std::to_string(deck_cases) + " cases";
  const std::string json_count = std::to_string(json_cases) + " cases";
  const auto deck = WriteManyCaseDeck(dir / "many.deck", deck_cases);
  ExpectWithinOneGiB("deck check " + deck.string(), "many.deck: " + deck_count + ", 0 warnings");
  ExpectWithinOneGiB("deck punch " + deck.string() + " -o " + (dir / "p.deck").string(), "");
  ExpectWithinOneGiB("deck check " + (dir / "p.deck").string(), "p.deck: " + deck_count);
  ExpectWithinOneGiB("deck to-json " + deck.string() + " -o " + (dir / "many.json").string(), "");
  // (The JSON of 30,000 full cases is past the default size limit.)
  ExpectWithinOneGiB("deck check --max-file-mib 512 " + (dir / "many.json").string(),
                     "many.json: " + deck_count);

  const auto empty = dir / "empty.json";
  {
    std::ofstream out(empty);
    out << "{\"cases\": [{}";
    for (int c = 1; c < json_cases; ++c) out << ",{}";
    out << "]}\n";
  }
  // An empty case lacks IDVEL: an error each, of which the first 100 are kept and said.
  const std::string refused =
      "... and " + (json_cases == 100000 ? std::string("99,900") : std::string("9,900")) +
      " more errors";
  ExpectWithinOneGiB("deck check " + empty.string(), refused, 2);
  ExpectWithinOneGiB("deck to-json " + empty.string() + " -o " + (dir / "e.json").string(), refused,
                     2);
  ExpectWithinOneGiB("deck punch " + empty.string(), refused, 2);
  ExpectWithinOneGiB("run " + empty.string(), refused, 2);
  {
    // Cases that read: each sets IDVEL.
    std::ofstream out(empty);
    out << "{\"cases\": [{\"synthesis\": {\"IDVEL\": 1}}";
    for (int c = 1; c < json_cases; ++c) out << ",{\"synthesis\": {\"IDVEL\": 1}}";
    out << "]}\n";
  }
  ExpectWithinOneGiB("deck check " + empty.string(), "empty.json: " + json_count + ", 0 warnings");
  ExpectWithinOneGiB("deck punch " + empty.string() + " -o " + (dir / "e.deck").string(), "");
  ExpectWithinOneGiB("deck check " + (dir / "e.deck").string(), "e.deck: " + json_count);

  // A study whose base is the first case of the deck reads that case only.
  const auto study = WriteStudy(dir / "s.json", deck);
  ExpectWithinOneGiB("study expand " + study.string(), "");
}

// I3: `run` runs the cases of a file one at a time and writes --json as each
// ends; the file is byte for byte the one dump of every case it was.
TEST(InputHardening, RunWritesItsJsonAsEachCaseEnds) {
  const auto dir = ScratchDir();
  const auto deck = WriteManyCaseDeck(dir / "three.deck", 3);
  const auto json = dir / "r.json";
  const CommandResult r = SsspWithin(1024, "run -q " + deck.string() + " --json " + json.string());
  // (The single-stage deck is a trajectory deck: its synthesis is invalid input.)
  EXPECT_EQ(r.exit_code, 2) << r.output;
  const std::string text = testing::FileText(json);
  const nlohmann::json parsed = nlohmann::json::parse(text);
  ASSERT_EQ(parsed.size(), 3u);
  EXPECT_EQ(parsed[2]["case"], 3);
  EXPECT_EQ(parsed.dump(2) + "\n", text);
}

}  // namespace
}  // namespace sssp
