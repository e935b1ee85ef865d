// The JSON case format: its reader's errors (with line, column and JSON path),
// and the agreement between the committed schema and the reader.
#include "engine/input/json_case.h"

#include <gtest/gtest.h>

#include <fstream>

#include "engine/input/deck.h"
#include "tests/support/test_paths.h"

namespace sssp::input {
namespace {

Diagnostic FirstJsonError(const std::string& text) {
  try {
    ReadJsonCases(text, "case.json");
  } catch (const InputError& e) {
    return e.errors().front();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

TEST(JsonCase, ReadsNamesSubscriptsAndSerialArrays) {
  const std::string text = R"json({
  "title": "A CASE",
  "print": {"MPRNTO": 1},
  "orbiter": {"C(103)": 25000, "CFUEL(3)": [6, 6, 1.6]},
  "booster": {"MR(3)": 3.0},
  "synthesis": {"IDVEL": 30500},
  "trajectory": {"LONG": -80.55, "ATMC": [1, 1, 1], "XM2(1,2)": [0, 0.8, 1.1]}
})json";
  JsonCases cases = ReadJsonCases(text, "case.json");
  ASSERT_EQ(cases.cases.size(), 1u);
  const model::CaseInput& c = cases.cases[0];
  EXPECT_EQ(c.title, "A CASE");
  EXPECT_EQ(c.print.MPRNTO, 1);
  EXPECT_EQ(c.orbiter.Get("C", {103}), 25000.0);
  EXPECT_EQ(c.orbiter.Get("CFUEL", {5}), 1.6);
  EXPECT_EQ(c.booster.Get("MR", {3}), 3.0);
  EXPECT_EQ(c.trajectory.Get("LNG"), -80.55);
  EXPECT_EQ(c.trajectory.Get("ATMC", {3}), 1.0);
  EXPECT_EQ(c.trajectory.Get("XM2", {3, 2}), 1.1);
}

TEST(JsonCase, ErrorsNameTheLineColumnPathAndParameter) {
  Diagnostic d = FirstJsonError(
      "{\n  \"synthesis\": {\"IDVEL\": 30500},\n  \"trajectory\": {\n    \"XKPTT(1)\": 7\n  }\n}");
  EXPECT_EQ(d.position.file, "case.json");
  EXPECT_EQ(d.position.line, 4);
  EXPECT_EQ(d.position.column, 5);
  EXPECT_EQ(d.parameter, "XKPTT");
  EXPECT_NE(d.message.find("did you mean XKPT?"), std::string::npos);
  EXPECT_NE(d.message.find("/trajectory/XKPTT(1)"), std::string::npos);
}

TEST(JsonCase, RejectsWhatTheManualForbids) {
  const std::string head = "{\"synthesis\": {\"IDVEL\": 1}, ";
  EXPECT_NE(FirstJsonError(head + "\"trajectory\": {\"STEP(16)\": 1}}").message.find("outside"),
            std::string::npos);
  EXPECT_NE(FirstJsonError(head + "\"trajectory\": {\"STEP(14)\": [1, 2, 3]}}")
                .message.find("run past the end"),
            std::string::npos);
  EXPECT_NE(FirstJsonError(head + "\"trajectory\": {\"CVC3(1)\": 1}}")
                .message.find("not available to user"),
            std::string::npos);
  EXPECT_NE(FirstJsonError(head + "\"trajectory\": {\"LAT\": \"28.5\"}}").message.find("number"),
            std::string::npos);
  EXPECT_NE(FirstJsonError(head + "\"trajectory\": {\"LAT\": [1, 2]}}").message.find("not an array"),
            std::string::npos);
  EXPECT_NE(FirstJsonError(head + "\"trajectory\": {\"MULT\": 1}}").message.find("cases"),
            std::string::npos);
  EXPECT_NE(FirstJsonError(head + "\"trajectory\": {\"lat\": 1}}").message.find("not a parameter"),
            std::string::npos);
  EXPECT_NE(FirstJsonError(head + "\"orbiter\": {\"IDVEL\": 1}}").message.find("$DATA2"),
            std::string::npos);
  EXPECT_NE(FirstJsonError(head + "\"stage\": {}}").message.find("unknown key"), std::string::npos);
  EXPECT_NE(FirstJsonError(head + "\"title\": \"" + std::string(60, 'X') + "\"}")
                .message.find("59"),
            std::string::npos);
  EXPECT_NE(FirstJsonError(head + "\"print\": {\"MPRNTO\": 2}}").message.find("0 or 1"),
            std::string::npos);
  EXPECT_EQ(FirstJsonError("{}").parameter, "IDVEL");
  EXPECT_NE(FirstJsonError("{\"synthesis\": {\"IDVEL\": 1},}").message.find("malformed JSON"),
            std::string::npos);
}

TEST(JsonCase, SeveralCases) {
  JsonCases cases = ReadJsonCases(
      R"({"cases": [{"synthesis": {"IDVEL": 1}}, {"synthesis": {"IDVEL": 2}}]})", "c.json");
  ASSERT_EQ(cases.cases.size(), 2u);
  EXPECT_EQ(cases.cases[1].synthesis.Get("IDVEL"), 2.0);
  Diagnostic d = FirstJsonError(R"({"cases": [{"synthesis": {"IDVEL": 1}}, {"synthesis": {}}]})");
  EXPECT_NE(d.message.find("/cases/1/synthesis/IDVEL"), std::string::npos) << d.Format();
}

TEST(JsonCase, WritesOnlyNonDefaultValues) {
  model::CaseInput input;
  input.synthesis.Set("IDVEL", {}, 30500.0);
  input.trajectory.Set("ATMC", {1}, 1.0);
  input.trajectory.Set("ATMC", {2}, 1.0);
  input.orbiter.Set("C", {67}, 1.0);
  input.orbiter.Set("C", {68}, 2.0);
  auto j = CaseToJson(input);
  EXPECT_EQ(j["synthesis"].size(), 1u);
  EXPECT_EQ(j["trajectory"]["ATMC(1)"], nlohmann::ordered_json::array({1.0, 1.0}));
  EXPECT_EQ(j["orbiter"]["C(68)"], 2.0);  // coefficients keep their own names
  EXPECT_TRUE(j["booster"].empty());
}

TEST(CaseSchema, CommittedSchemaIsTheGeneratedOne) {
  std::ifstream in(testing::SourceDir() / "schemas" / "case.schema.json");
  ASSERT_TRUE(in) << "schemas/case.schema.json missing";
  std::stringstream committed;
  committed << in.rdbuf();
  EXPECT_EQ(committed.str(), CaseSchema().dump(2) + "\n")
      << "regenerate with: build/sssp schema case -o schemas/case.schema.json";
}

}  // namespace
}  // namespace sssp::input

namespace sssp::input {
namespace {

TEST(JsonCase, ErrorsInALaterCaseArePositionedInThatCase) {
  const std::string text =
      "{\"cases\": [\n"
      "  {\"synthesis\": {\"IDVEL\": 1}, \"trajectory\": {\"LAT\": 1}},\n"
      "  {\"synthesis\": {\"IDVEL\": 1}, \"trajectory\": {\"STEP(99)\": 1}}\n"
      "]}";
  Diagnostic d = FirstJsonError(text);
  EXPECT_EQ(d.position.line, 3);
  EXPECT_EQ(d.position.column, 46);
  EXPECT_NE(d.message.find("/cases/1/trajectory/STEP(99)"), std::string::npos) << d.Format();
}

}  // namespace
}  // namespace sssp::input
