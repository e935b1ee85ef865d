// The readers against input that once corrupted memory, aborted a command or
// was read wrongly: repeat counts whose sum overflowed, a Latin-1 title,
// control bytes echoed into messages, keys given twice in a JSON object; and
// the case-at-a-time reading (CaseFile, DeckCaseReader, the writers) that
// gives the same cases and the same bytes as reading a file whole.
#include <gtest/gtest.h>

#include <fstream>
#include <optional>
#include <sstream>

#include "engine/input/deck.h"
#include "engine/input/json_case.h"
#include "engine/input/json_document.h"
#include "engine/input/namelist.h"
#include "tests/support/test_paths.h"

namespace sssp::input {
namespace {

using model::Block;
using model::CaseInput;
using model::ParameterSet;
using model::Scope;

// The errors of one $DATA1 block, thrown or collected.
std::vector<Diagnostic> Data1Errors(const std::string& text) {
  CardReader cards(text, "t.deck");
  try {
    NamelistBlock block = ReadNamelist(cards, "DATA1", "test data");
    ParameterSet set(Block::kData1);
    ElementPositions positions;
    WarningList warnings("t.deck");
    std::vector<Diagnostic> errors;
    ApplyNamelist(block, Scope::kTrajectory, set, positions, warnings, errors);
    return errors;
  } catch (const InputError& e) {
    return e.errors();
  }
}

// A minimal case of a deck: no stage blocks (JO = JB = 0), `data1` in $DATA1.
std::string TrajectoryCase(const std::string& data1) {
  return " 0 0 0 0 0 0\n $DATA2\n IDVEL=20000.,\n $\n $DATA1\n" + data1 + " $\n";
}

// I1: 2,148 items of 1000000*1. overflowed the int that summed them; the
// negative total passed the bounds check and the fill wrote past the array
// (double free or corruption).
TEST(InputHardening, RepeatCountsWhoseSumPassesTwoToThe31AreAnErrorNotAWrite) {
  std::string cards = " C2(1,1,1)=";
  for (int i = 0; i < 2200; ++i) cards += (i % 6 == 5 ? "\n " : "") + std::string("1000000*1.,");
  const std::vector<Diagnostic> errors = Data1Errors(" $DATA1\n" + cards + "\n $\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].parameter, "C2(1,1,1)");
  EXPECT_NE(errors[0].message.find("2200000000 values from C2(1,1,1) run past the end"),
            std::string::npos)
      << errors[0].Format();
}

// I4: the count was capped at 1e6 before it was reported.
TEST(InputHardening, ARepeatCountIsReportedAsWritten) {
  const std::vector<Diagnostic> errors = Data1Errors(" $DATA1\n ATMC=99999999*1.,\n $\n");
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].message.find("99999999 values from ATMC(1)"), std::string::npos)
      << errors[0].Format();
  const std::vector<Diagnostic> huge =
      Data1Errors(" $DATA1\n ATMC=123456789012345678901234567890*1.,\n $\n");
  ASSERT_EQ(huge.size(), 1u);
  EXPECT_EQ(huge[0].position.line, 2);
  EXPECT_EQ(huge[0].position.column, 7);
  EXPECT_NE(huge[0].message.find("the repeat count 123456789012345678901234567890 is more than "
                                 "1,000,000,000"),
            std::string::npos)
      << huge[0].Format();
}

// I4: a NUL (or any control byte) in a name was printed raw.
TEST(InputHardening, ControlBytesOfTheInputAreEscapedInMessages) {
  std::string deck = " $DATA1\n AT";
  deck += '\0';
  deck += "MC=1.,\n $\n";
  const std::vector<Diagnostic> errors = Data1Errors(deck);
  ASSERT_FALSE(errors.empty());
  const std::string deck_message = errors[0].Format();
  EXPECT_EQ(deck_message.find('\0'), std::string::npos);
  EXPECT_NE(deck_message.find("'\\x00'"), std::string::npos) << deck_message;

  try {
    ReadJsonCases(R"({"trajectory": {"AT\u0000MC": 1, "B\u0007": 2}})", "case.json");
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\0'), std::string::npos);
    EXPECT_EQ(message.find('\a'), std::string::npos);
    EXPECT_NE(message.find("AT\\x00MC: not a parameter name"), std::string::npos) << message;
    EXPECT_NE(message.find("B\\x07"), std::string::npos) << message;
  }
  // Well-formed UTF-8 (the manual's §) is kept; a byte that is not UTF-8 is escaped.
  EXPECT_EQ(EscapeForMessage("§4 caf\xC3\xA9 caf\xE9 \x7F\n"),
            "§4 caf\xC3\xA9 caf\\xE9 \\x7F\\x0A");
}

// I2: a Latin-1 byte in a TITLES card read in `deck check` and aborted the
// commands that write JSON (invalid UTF-8).
TEST(InputHardening, ATitleOutsidePrintableAsciiIsRefusedWhereItStands) {
  const std::string deck =
      " 1 1 0 0 0 0\n CAF\xE9 TITLE\n $DATA3\n $\n T\n $DATA3\n $\n"
      " $DATA2\n IDVEL=1.,\n $\n $DATA1\n $\n";
  try {
    ReadDeck(deck, "t.deck");
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    const Diagnostic& d = e.errors()[0];
    EXPECT_EQ(d.position.line, 2);
    EXPECT_EQ(d.position.column, 5);
    EXPECT_EQ(d.parameter, "TITLES");
    EXPECT_NE(d.message.find("card column 5 holds the byte 0xE9"), std::string::npos) << d.Format();
  }
  // A tab inside the title is not printable either; trailing blanks and tabs are not read.
  EXPECT_THROW(
      ReadDeck(" 1 1 0 0 0 0\n A\tB\n $DATA3\n $\n T\n $DATA3\n $\n $DATA2\n IDVEL=1.,\n $\n"
               " $DATA1\n $\n",
               "t.deck"),
      InputError);
  EXPECT_EQ(ReadDeck(" 1 1 0 0 0 0\n T\n $DATA3\n $\n AB \t\n $DATA3\n $\n $DATA2\n IDVEL=1.,\n $\n"
                     " $DATA1\n $\n",
                     "t.deck")
                .cases[0]
                .title,
            "AB");
}

// I4: a key given twice was read silently, the later value kept.
TEST(InputHardening, AJsonKeyGivenTwiceIsAWarningWithBothPositions) {
  const std::string text =
      "{\"orbiter\": {\"C(103)\": 1,\n  \"C\\u0028103)\": 2},\n \"synthesis\": {\"IDVEL\": 1}}";
  const JsonCases cases = ReadJsonCases(text, "case.json");
  ASSERT_EQ(cases.cases.size(), 1u);
  EXPECT_EQ(cases.cases[0].orbiter.Get("C", {103}), 2.0);  // the later value, as a deck keeps
  ASSERT_EQ(cases.warnings.size(), 1u);
  const Diagnostic& w = cases.warnings[0];
  EXPECT_EQ(w.position.line, 2);
  EXPECT_EQ(w.position.column, 3);
  EXPECT_EQ(w.parameter, "C(103)");
  EXPECT_EQ(w.message,
            "the key is given twice in this object (first at line 1, column 14); the later "
            "value is kept (at /orbiter/C(103))");
  // In a multi-case file the path names the case.
  const JsonCases multi = ReadJsonCases(R"({"cases": [{"synthesis": {"IDVEL": 1}},
    {"title": "A", "title": "B", "synthesis": {"IDVEL": 1}}]})",
                                        "case.json");
  ASSERT_EQ(multi.warnings.size(), 1u);
  EXPECT_NE(multi.warnings[0].message.find("(at /cases/1/title)"), std::string::npos);
  EXPECT_EQ(multi.cases[1].title, "B");
  // A reader with no warnings to give (a study, expectations) refuses it.
  try {
    ParseJsonDocument(R"({"name": "a",
  "name": "b"})",
                      "study.json");
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.errors()[0].position.line, 2);
    EXPECT_NE(e.errors()[0].message.find("give each key once (at /name)"), std::string::npos);
  }
  // The same key in different objects is no repeat.
  EXPECT_TRUE(ReadJsonCases(R"({"cases": [{"title": "A", "synthesis": {"IDVEL": 1}},
    {"title": "B", "synthesis": {"IDVEL": 1}}]})",
                            "c.json")
                  .warnings.empty());
}

// I3: the errors of a case of a multi-case JSON file, now read one case at a
// time, are positioned in the file as a reading of the whole file placed them.
TEST(InputHardening, ErrorsOfALaterCaseArePositionedInTheFile) {
  const std::string text =
      "{\"cases\": [\n  {\"title\": \"A\", \"synthesis\": {\"IDVEL\": 1}},\n"
      "  {\"synthesis\": {\"IDVEL\": 1}},\n"
      "  {\"orbiter\": {\"XX\": 1}, \"synthesis\": {\"IDVEL\": 1}}, 7\n]}";
  try {
    ReadJsonCases(text, "m.json");
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    ASSERT_EQ(e.errors().size(), 2u) << e.what();
    EXPECT_EQ(e.errors()[0].position.line, 4);
    EXPECT_EQ(e.errors()[0].position.column, 16);
    EXPECT_EQ(e.errors()[0].parameter, "XX");
    EXPECT_NE(e.errors()[0].message.find("(at /cases/2/orbiter/XX)"), std::string::npos);
    EXPECT_EQ(e.errors()[1].position.line, 4);
    EXPECT_EQ(e.errors()[1].position.column, 54);
    EXPECT_EQ(e.errors()[1].message, "expected a case object (at /cases/3)");
  }
  // The shape of a multi-case file is checked as before.
  try {
    ReadJsonCases("{\"x\": 1,\n \"cases\": []}", "m.json");
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.errors()[0].Format(),
              "m.json:2:2: error: a multi-case file is {\"cases\": [case, ...]} with no other key "
              "(at /cases)");
  }
  // A file that is not JSON as a whole reads no case.
  EXPECT_THROW(ReadJsonCases(R"({"cases": [{}, {}, )", "m.json"), InputError);
}

std::string SourceDeck(const std::string& name) {
  return (testing::SourceDir() / "studies" / "decks" / name).string();
}

// I3: read a case at a time, every shipped deck gives the cases, the JSON and
// the punched deck that reading it whole gives, byte for byte.
TEST(InputHardening, ReadingACaseAtATimeGivesWhatReadingWholeGives) {
  for (const char* name : {"two-case-example.deck", "baseline-25klb.deck", "gtsm-single-stage.deck",
                           "option-flyback5.deck"}) {
    SCOPED_TRACE(name);
    const Deck whole = ReadDeckFile(SourceDeck(name));
    const CaseFile file(SourceDeck(name));
    ASSERT_EQ(file.case_count(), whole.cases.size());
    std::ostringstream json;
    CasesJsonWriter json_writer(json, file.case_count());
    DeckWriter deck_writer;
    std::string punched;
    file.ForEach([&](std::size_t index, const CaseRecord& record) {
      EXPECT_TRUE(record.input == whole.cases[index]) << "case " << index + 1;
      EXPECT_EQ(record.ios.JO, whole.ios[index].JO);
      EXPECT_EQ(record.ios.JB, whole.ios[index].JB);
      json_writer.Write(record.input);
      punched += deck_writer.Write(record.input, index + 1 == file.case_count());
      return true;
    });
    json_writer.Finish();
    EXPECT_EQ(json.str(), CasesToJson(whole.cases).dump(2) + "\n");
    EXPECT_EQ(punched, WriteDeck(whole.cases));
  }
  // The JSON of several cases, read back a case at a time, is the same JSON.
  const Deck two = ReadDeckFile(SourceDeck("two-case-example.deck"));
  const std::string json = CasesToJson(two.cases).dump(2) + "\n";
  const CaseFile from_json(json, "two.json");
  std::ostringstream again;
  CasesJsonWriter writer(again, from_json.case_count());
  from_json.ForEach([&](std::size_t, const CaseRecord& record) {
    writer.Write(record.input);
    return true;
  });
  writer.Finish();
  EXPECT_EQ(again.str(), json);
}

// I3: a study's base is read only as far as the case it uses.
TEST(InputHardening, ReadCaseOfFileStopsAfterTheCaseItReturns) {
  const auto dir = testing::ScratchDir();
  const auto path = dir / "three.deck";
  {
    std::ofstream out(path);
    out << TrajectoryCase(" MULT=1., LAT=1.,\n") << TrajectoryCase(" MULT=1., LAT=2.,\n")
        << TrajectoryCase(" LAT=3., XX=1.,\n");  // the third does not read
  }
  std::size_t count = 0;
  const std::optional<CaseInput> second = ReadCaseOfFile(path, 2, &count);
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(second->trajectory.Get("LAT"), 2.0);
  EXPECT_THROW(ReadCaseOfFile(path, 3, &count), InputError);
  const auto two = dir / "two.deck";
  std::ofstream(two) << TrajectoryCase(" MULT=1.,\n") << TrajectoryCase("");
  EXPECT_FALSE(ReadCaseOfFile(two, 3, &count).has_value());
  EXPECT_EQ(count, 2u);
}

}  // namespace
}  // namespace sssp::input
