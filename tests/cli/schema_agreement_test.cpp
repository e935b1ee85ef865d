// The committed JSON Schema and the C++ reader agree on which case documents
// are valid. The schema checks names, subscripts, types and the layout; the
// reader checks those and, in addition, values (option flags, table sizes,
// IDVEL present) and that serial arrays stay inside their dimension. So the
// corpus below holds (a) documents both accept, (b) documents both reject,
// (c) documents only the reader rejects, each for a reason the schema
// description states.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "engine/input/json_case.h"
#include "tests/support/test_paths.h"

namespace sssp::input {
namespace {

enum class Expect { kBothAccept, kBothReject, kReaderRejects };

struct Document {
  std::string name;
  std::string text;
  Expect expect;
};

std::vector<Document> Corpus() {
  const std::string ok = "\"synthesis\": {\"IDVEL\": 30500}";
  return {
      {"minimal", "{" + ok + "}", Expect::kBothAccept},
      {"full", "{\"title\": \"T\", \"print\": {\"MPRNTO\": 1, \"MPNCHB\": 0}, " + ok +
                   ", \"orbiter\": {\"C(103)\": 25000, \"C(300)\": 1, \"CFUEL(3)\": [6, 6]},"
                   " \"booster\": {\"MR(3)\": 3, \"K(30)\": 2}, \"trajectory\": {\"LAT\": 28.5,"
                   " \"LONG\": -80, \"C2(25,12,5)\": 1, \"XM2(1,1)\": [0, 1], \"ATMC\": [1, 1],"
                   " \"STEP(15)\": 2, \"EC1(4)\": 1, \"ALT(200)\": 1e10}}",
       Expect::kBothAccept},
      {"cases", "{\"cases\": [{" + ok + "}, {" + ok + "}]}", Expect::kBothAccept},
      {"unknown-name", "{" + ok + ", \"trajectory\": {\"XKPTT(1)\": 7}}", Expect::kBothReject},
      {"subscript-high", "{" + ok + ", \"orbiter\": {\"C(301)\": 1}}", Expect::kBothReject},
      {"subscript-zero", "{" + ok + ", \"trajectory\": {\"STEP(0)\": 1}}", Expect::kBothReject},
      {"subscript-count", "{" + ok + ", \"trajectory\": {\"C2(1,1)\": 1}}", Expect::kBothReject},
      {"scalar-subscript", "{" + ok + ", \"trajectory\": {\"LAT(1)\": 1}}", Expect::kBothReject},
      {"scalar-array", "{" + ok + ", \"trajectory\": {\"LAT\": [1, 2]}}", Expect::kBothReject},
      {"string-value", "{" + ok + ", \"trajectory\": {\"LAT\": \"1\"}}", Expect::kBothReject},
      {"empty-array", "{" + ok + ", \"trajectory\": {\"ATMC\": []}}", Expect::kBothReject},
      {"internal", "{" + ok + ", \"trajectory\": {\"CVC3(1)\": 1}}", Expect::kBothReject},
      {"mult", "{" + ok + ", \"trajectory\": {\"MULT\": 1}}", Expect::kBothReject},
      {"lower-case", "{" + ok + ", \"trajectory\": {\"lat\": 1}}", Expect::kBothReject},
      {"wrong-block", "{" + ok + ", \"orbiter\": {\"LAT\": 1}}", Expect::kBothReject},
      {"unknown-key", "{" + ok + ", \"stage\": {}}", Expect::kBothReject},
      {"print-flag", "{" + ok + ", \"print\": {\"MPRNTO\": 2}}", Expect::kBothReject},
      {"print-unknown", "{" + ok + ", \"print\": {\"JO\": 1}}", Expect::kBothReject},
      {"title-long", "{" + ok + ", \"title\": \"" + std::string(60, 'T') + "\"}",
       Expect::kBothReject},
      {"title-dollar", "{" + ok + ", \"title\": \"$DATA3\"}", Expect::kBothReject},
      {"cases-empty", "{\"cases\": []}", Expect::kBothReject},
      {"cases-extra", "{\"cases\": [{" + ok + "}], \"title\": \"T\"}", Expect::kBothReject},
      {"no-idvel", "{}", Expect::kReaderRejects},
      {"flag-value", "{" + ok + ", \"synthesis\": {\"IDVEL\": 1, \"FIRE\": 3}}",
       Expect::kReaderRejects},
      {"serial-overflow", "{" + ok + ", \"trajectory\": {\"STEP(14)\": [1, 2, 3]}}",
       Expect::kReaderRejects},
      {"alpc-not-available", "{" + ok + ", \"trajectory\": {\"ALPC(5)\": 16}}",
       Expect::kReaderRejects},
  };
}

TEST(SchemaAgreement, SchemaAndReaderAgreeOnTheCorpus) {
  if (testing::RunCommand("/usr/bin/python3 -c 'import jsonschema'").exit_code != 0) {
    GTEST_SKIP() << "python3-jsonschema is not installed (scripts/setup installs it)";
  }
  const auto dir = testing::ScratchDir();
  std::string command = "/usr/bin/python3 " +
                        (testing::SourceDir() / "tests" / "tools" / "validate_against_schema.py")
                            .string() +
                        " " + (testing::SourceDir() / "schemas" / "case.schema.json").string();
  std::map<std::string, Document> by_path;
  for (const Document& doc : Corpus()) {
    const auto path = (dir / (doc.name + ".json")).string();
    std::ofstream(path) << doc.text;
    command += " " + path;
    by_path[path] = doc;
  }
  const testing::CommandResult result = testing::RunCommand(command);
  ASSERT_EQ(result.exit_code, 0) << result.output;
  std::istringstream lines(result.output);
  int seen = 0;
  for (std::string path, verdict; lines >> path >> verdict; ++seen) {
    const Document& doc = by_path.at(path);
    bool reader_ok = true;
    std::string why;
    try {
      ReadJsonCases(doc.text, path);
    } catch (const InputError& e) {
      reader_ok = false;
      why = e.what();
    }
    const bool schema_ok = verdict == "valid";
    switch (doc.expect) {
      case Expect::kBothAccept:
        EXPECT_TRUE(schema_ok) << doc.name;
        EXPECT_TRUE(reader_ok) << doc.name << ": " << why;
        break;
      case Expect::kBothReject:
        EXPECT_FALSE(schema_ok) << doc.name;
        EXPECT_FALSE(reader_ok) << doc.name;
        break;
      case Expect::kReaderRejects:
        EXPECT_TRUE(schema_ok) << doc.name;
        EXPECT_FALSE(reader_ok) << doc.name;
        break;
    }
  }
  EXPECT_EQ(seen, static_cast<int>(Corpus().size())) << result.output;
}

// Everything the JSON writer produces is valid under the schema.
TEST(SchemaAgreement, WrittenCasesAreSchemaValid) {
  if (testing::RunCommand("/usr/bin/python3 -c 'import jsonschema'").exit_code != 0) {
    GTEST_SKIP() << "python3-jsonschema is not installed (scripts/setup installs it)";
  }
  const auto dir = testing::ScratchDir();
  const auto out = dir / "two-case.json";
  const auto deck = testing::SourceDir() / "studies" / "decks" / "two-case-example.deck";
  ASSERT_EQ(testing::RunCommand(testing::CliPath().string() + " deck to-json " + deck.string() +
                                " -o " + out.string())
                .exit_code,
            0);
  const auto result = testing::RunCommand(
      "/usr/bin/python3 " +
      (testing::SourceDir() / "tests" / "tools" / "validate_against_schema.py").string() + " " +
      (testing::SourceDir() / "schemas" / "case.schema.json").string() + " " + out.string());
  EXPECT_NE(result.output.find(" valid"), std::string::npos) << result.output;
  EXPECT_EQ(result.output.find("invalid"), std::string::npos) << result.output;
}

}  // namespace
}  // namespace sssp::input
