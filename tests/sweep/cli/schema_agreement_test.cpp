// The committed JSON Schema and the C++ reader agree on which case documents
// are valid. The schema checks names, subscripts, types and the layout; the
// reader checks those and, in addition, values (option flags, table sizes,
// IDVEL present) and that serial arrays stay inside their dimension. So the
// corpus below holds (a) documents both accept, (b) documents both reject,
// (c) documents only the reader rejects, each for a reason the schema
// description states.
#include "tests/support/schema_agreement.h"

#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "engine/input/deck.h"
#include "engine/input/json_case.h"
#include "tests/support/test_paths.h"

namespace sssp::input {
namespace {

using testing::Document;
using testing::Expect;

std::vector<Document> Corpus() {
  const std::string ok = "\"synthesis\": {\"IDVEL\": 30500}";
  return {
      {"minimal", "{" + ok + "}", Expect::kBothAccept},
      {"full",
       "{\"title\": \"T\", \"print\": {\"MPRNTO\": 1, \"MPNCHB\": 0}, " + ok +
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
  // The schema side needs python3-jsonschema (scripts/setup installs it): a
  // machine without it fails here, it does not skip.
  ASSERT_TRUE(testing::HaveJsonSchema()) << "python3-jsonschema is not installed";
  testing::ExpectSchemaAndReaderAgree(
      testing::SourceDir() / "schemas" / "case.schema.json", Corpus(),
      [](const std::filesystem::path& path) { ReadJsonCases(ReadTextFile(path), path.string()); });
}

// Everything the JSON writer produces is valid under the schema.
TEST(SchemaAgreement, WrittenCasesAreSchemaValid) {
  ASSERT_TRUE(testing::HaveJsonSchema())
      << "python3-jsonschema is not installed (scripts/setup installs it)";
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
