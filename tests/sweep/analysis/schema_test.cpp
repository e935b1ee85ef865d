// schemas/expectations.schema.json and the expectations reader agree on which
// documents are expectation files; the reader alone checks band order and
// that of and per differ (the schema's description lists these).
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <sstream>

#include "sweep/analysis/expectations.h"
#include "tests/support/schema_agreement.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

using testing::Document;
using testing::Expect;

std::vector<Document> Corpus() {
  auto doc = [](const std::string& expectation) {
    return R"({"study": "s", "expectations": [)" + expectation + "]}";
  };
  return {
      {"metric", doc(R"({"kind": "metric", "metric": "glow_lb", "expected": 1, "rel": 0.1})"),
       Expect::kBothAccept},
      {"derivative-abs-rel",
       doc(R"({"kind": "derivative", "metric": "m", "variable": "v", "expected": -3, "abs": 1, "rel": 0.1, "note": "n"})"),
       Expect::kBothAccept},
      {"elasticity-band",
       doc(R"({"kind": "elasticity", "metric": "m", "variable": "v", "band": [0, 1], "expected": 0.5})"),
       Expect::kBothAccept},
      {"second",
       doc(R"({"kind": "second_derivative", "metric": "m", "variable": "v", "band": [1, 2]})"),
       Expect::kBothAccept},
      {"ratio",
       doc(R"({"kind": "exchange_ratio", "metric": "m", "of": "a", "per": "b", "expected": 3, "rel": 0})"),
       Expect::kBothAccept},
      {"tolerance", R"({"tolerance": 0.1, "description": "d", "expectations": [
         {"kind": "metric", "metric": "m", "band": [1, 1]}]})",
       Expect::kBothAccept},
      {"empty", R"({"expectations": []})", Expect::kBothReject},
      {"no-list", R"({"study": "s"})", Expect::kBothReject},
      {"top-unknown",
       R"({"colour": 1, "expectations": [{"kind": "metric", "metric": "m", "band": [1, 2]}]})",
       Expect::kBothReject},
      {"bad-kind", doc(R"({"kind": "gradient", "metric": "m", "band": [1, 2]})"),
       Expect::kBothReject},
      {"no-metric", doc(R"({"kind": "metric", "band": [1, 2]})"), Expect::kBothReject},
      {"no-tolerance", doc(R"({"kind": "metric", "metric": "m", "expected": 1})"),
       Expect::kBothReject},
      {"band-and-rel", doc(R"({"kind": "metric", "metric": "m", "band": [1, 2], "rel": 0.1})"),
       Expect::kBothReject},
      {"negative-rel", doc(R"({"kind": "metric", "metric": "m", "expected": 1, "rel": -1})"),
       Expect::kBothReject},
      {"band-three", doc(R"({"kind": "metric", "metric": "m", "band": [1, 2, 3]})"),
       Expect::kBothReject},
      {"derivative-no-variable", doc(R"({"kind": "derivative", "metric": "m", "band": [1, 2]})"),
       Expect::kBothReject},
      {"metric-with-variable",
       doc(R"({"kind": "metric", "metric": "m", "variable": "v", "band": [1, 2]})"),
       Expect::kBothReject},
      {"ratio-no-per",
       doc(R"({"kind": "exchange_ratio", "metric": "m", "of": "a", "band": [1, 2]})"),
       Expect::kBothReject},
      {"ratio-with-variable",
       doc(R"({"kind": "exchange_ratio", "metric": "m", "of": "a", "per": "b", "variable": "v", "band": [1, 2]})"),
       Expect::kBothReject},
      {"unknown-key", doc(R"({"kind": "metric", "metric": "m", "band": [1, 2], "weight": 1})"),
       Expect::kBothReject},
      {"empty-name", doc(R"({"kind": "metric", "metric": "", "band": [1, 2]})"),
       Expect::kBothReject},
      {"bad-study",
       R"({"study": "a b", "expectations": [{"kind": "metric", "metric": "m", "band": [1, 2]}]})",
       Expect::kBothReject},
      {"band-reversed", doc(R"({"kind": "metric", "metric": "m", "band": [2, 1]})"),
       Expect::kReaderRejects},
      {"ratio-same",
       doc(R"({"kind": "exchange_ratio", "metric": "m", "of": "a", "per": "a", "band": [1, 2]})"),
       Expect::kReaderRejects},
  };
}

TEST(ExpectationsSchemaAgreement, SchemaAndReaderAgreeOnTheCorpus) {
  // The schema side needs python3-jsonschema (scripts/setup installs it): a
  // machine without it fails here, it does not skip.
  ASSERT_TRUE(testing::HaveJsonSchema()) << "python3-jsonschema is not installed";
  std::vector<Document> documents = Corpus();
  documents.push_back({"ci-sensitivity.expect.json", "", Expect::kBothAccept,
                       testing::SourceDir() / "studies" / "ci-sensitivity.expect.json"});
  testing::ExpectSchemaAndReaderAgree(
      testing::SourceDir() / "schemas" / "expectations.schema.json", documents,
      [](const std::filesystem::path& path) { ReadExpectationsFile(path); });

  // The CI study is a study (schemas/study.schema.json).
  const auto tool =
      (testing::SourceDir() / "tests" / "tools" / "validate_against_schema.py").string();
  const auto study =
      testing::RunCommand("/usr/bin/python3 " + tool + " " +
                          (testing::SourceDir() / "schemas" / "study.schema.json").string() + " " +
                          (testing::SourceDir() / "studies" / "ci-sensitivity.json").string());
  EXPECT_NE(study.output.find("ci-sensitivity.json valid"), std::string::npos) << study.output;
}

TEST(ExpectationsReader, ErrorsNameLineColumnAndPath) {
  try {
    ReadExpectations(
        "{\"expectations\": [\n  {\"kind\": \"metric\", \"metric\": \"m\",\n"
        "   \"band\": [3, 1]}]}",
        "e.json");
    FAIL() << "a reversed band was accepted";
  } catch (const input::InputError& e) {
    ASSERT_EQ(e.errors().size(), 1u);
    EXPECT_EQ(e.errors()[0].Format(),
              "e.json:3:4: error: band is [min, max] with min <= max (at /expectations/0/band)");
  }
  const ExpectationSet set = ReadExpectations(
      R"({"expectations": [{"kind": "derivative", "metric": "m", "variable": "v",
          "expected": -10, "abs": 0.5, "rel": 0.1}]})",
      "e.json");
  ASSERT_EQ(set.expectations.size(), 1u);
  // w = max(0.5, 0.1 * 10)
  EXPECT_DOUBLE_EQ(set.expectations[0].low, -11.0);
  EXPECT_DOUBLE_EQ(set.expectations[0].high, -9.0);
}

}  // namespace
}  // namespace sssp::sweep
