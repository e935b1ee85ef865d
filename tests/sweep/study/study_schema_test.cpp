// schemas/study.schema.json and the study reader agree on which documents are
// studies. The reader checks, beyond the schema, what the schema description
// lists (names in the manual's table, values present unless one at a time,
// positive log10 values, equal zip lengths); those are the reader-only rejects.
#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "sweep/study/study.h"
#include "tests/support/schema_agreement.h"
#include "tests/support/test_paths.h"

namespace sssp::sweep {
namespace {

using testing::Document;
using testing::Expect;

std::vector<Document> Corpus() {
  const std::string deck =
      (testing::SourceDir() / "studies" / "decks" / "gtsm-single-stage.deck").string();
  const std::string head = R"j({"name": "s", "base": ")j" + deck + R"j(", "mode": "trajectory", )j";
  const std::string var = R"j({"parameter": "trajectory.PSIDT(2)", "values": [0.4, 0.5]})j";
  const std::string grid = R"j("design": {"type": "grid"}})j";
  auto doc = [&](const std::string& variables, const std::string& design) {
    return head + "\"variables\": [" + variables + "], " + design;
  };
  return {
      {"grid", doc(var, grid), Expect::kBothAccept},
      {"zip", doc(var, R"j("design": {"type": "zip"}})j"), Expect::kBothAccept},
      {"oat",
       doc(R"j({"parameter": "trajectory.PSIDT(2)", "step": {"relative": 0.1}})j",
           R"j("design": {"type": "one_at_a_time"}})j"),
       Expect::kBothAccept},
      {"lhs",
       doc(R"j({"parameter": "trajectory.PSIDT(2)", "range": {"from": 0.3, "to": 0.6, "count": 2}})j",
           R"j("design": {"type": "latin_hypercube", "samples": 5, "seed": 3}})j"),
       Expect::kBothAccept},
      {"sobol",
       doc(R"j({"alias": "staging_q_psf", "range": {"from": 10, "to": 100, "count": 2, "scale": "log"}})j",
           R"j("design": {"type": "sobol", "samples": 4}})j"),
       Expect::kBothAccept},
      {"full",
       head + R"j("description": "d", "fixed": {"trajectory.STGV(2)": 20},
          "budget": {"max_integration_steps": 100, "max_rhs_evaluations": 1000, "max_wall_s": 1},
          "variables": [{"name": "r", "parameter": ["trajectory.PSIDT(2)", "trajectory.PSIDT(3..4)"],
          "transform": "identity", "span": {"relative": 0.1, "count": 3}}], )j" +
           grid,
       Expect::kBothAccept},
      {"inline-base", R"j({"name": "s", "base": {"synthesis": {"IDVEL": 30500}},
          "variables": [{"parameter": "orbiter.C(103)", "values": [1]}], "design": {"type": "grid"}})j",
       Expect::kBothAccept},
      {"no-name", R"j({"base": ")j" + deck + R"j(", "variables": [)j" + var + "], " + grid,
       Expect::kBothReject},
      {"bad-name",
       R"j({"name": "a b", "base": ")j" + deck + R"j(", "variables": [)j" + var + "], " + grid,
       Expect::kBothReject},
      {"no-design", head + "\"variables\": [" + var + "]}", Expect::kBothReject},
      {"no-variables", head + "\"variables\": [], " + grid, Expect::kBothReject},
      {"unknown-key", head + "\"colour\": 1, \"variables\": [" + var + "], " + grid,
       Expect::kBothReject},
      {"bad-mode",
       R"j({"name": "s", "base": ")j" + deck + R"j(", "mode": "fast", "variables": [)j" + var +
           "], " + grid,
       Expect::kBothReject},
      {"bad-scope", doc(R"j({"parameter": "stage.PSIDT(2)", "values": [1]})j", grid),
       Expect::kBothReject},
      {"lower-case", doc(R"j({"parameter": "trajectory.psidt(2)", "values": [1]})j", grid),
       Expect::kBothReject},
      {"both-sources",
       doc(R"j({"parameter": "trajectory.PSIDT(2)", "values": [1], "range": {"from": 1, "to": 2, "count": 2}})j",
           grid),
       Expect::kBothReject},
      {"param-and-alias",
       doc(R"j({"parameter": "trajectory.PSIDT(2)", "alias": "payload_lb", "values": [1]})j", grid),
       Expect::kBothReject},
      {"unknown-alias", doc(R"j({"alias": "glow_lb", "values": [1]})j", grid), Expect::kBothReject},
      {"empty-values", doc(R"j({"parameter": "trajectory.PSIDT(2)", "values": []})j", grid),
       Expect::kBothReject},
      {"range-no-count",
       doc(R"j({"parameter": "trajectory.PSIDT(2)", "range": {"from": 1, "to": 2}})j", grid),
       Expect::kBothReject},
      {"bad-scale",
       doc(R"j({"parameter": "trajectory.PSIDT(2)", "range": {"from": 1, "to": 2, "count": 2, "scale": "exp"}})j",
           grid),
       Expect::kBothReject},
      {"span-negative",
       doc(R"j({"parameter": "trajectory.PSIDT(2)", "span": {"relative": -1, "count": 2}})j", grid),
       Expect::kBothReject},
      {"two-steps",
       doc(R"j({"parameter": "trajectory.PSIDT(2)", "step": {"relative": 1, "absolute": 1}})j",
           R"j("design": {"type": "one_at_a_time"}})j"),
       Expect::kBothReject},
      {"sampling-no-samples", doc(var, R"j("design": {"type": "sobol"}})j"), Expect::kBothReject},
      {"grid-with-samples", doc(var, R"j("design": {"type": "grid", "samples": 3}})j"),
       Expect::kBothReject},
      {"negative-seed", doc(var, R"j("design": {"type": "sobol", "samples": 3, "seed": -1}})j"),
       Expect::kBothReject},
      {"fixed-string",
       head + R"j("fixed": {"trajectory.STGV(2)": "20"}, "variables": [)j" + var + "], " + grid,
       Expect::kBothReject},
      {"unknown-parameter", doc(R"j({"parameter": "trajectory.PSIDTT(2)", "values": [1]})j", grid),
       Expect::kReaderRejects},
      {"subscript-high", doc(R"j({"parameter": "trajectory.PSIDT(16)", "values": [1]})j", grid),
       Expect::kReaderRejects},
      {"no-values", doc(R"j({"parameter": "trajectory.PSIDT(2)"})j", grid), Expect::kReaderRejects},
      {"log-zero", doc(R"j({"alias": "staging_q_psf", "values": [0]})j", grid),
       Expect::kReaderRejects},
      {"zip-lengths",
       doc(var + R"j(, {"parameter": "trajectory.STGV(2)", "values": [1]})j",
           R"j("design": {"type": "zip"}})j"),
       Expect::kReaderRejects},
  };
}

TEST(StudySchemaAgreement, SchemaAndReaderAgreeOnTheCorpus) {
  // The schema side needs python3-jsonschema (scripts/setup installs it): a
  // machine without it fails here, it does not skip.
  ASSERT_TRUE(testing::HaveJsonSchema()) << "python3-jsonschema is not installed";
  std::vector<Document> documents = Corpus();
  for (const char* example :
       {"payload-sweep.json", "tw-isp-grid.json", "staging-q-sweep.json", "baseline-lhs.json",
        "baseline-derivatives.json", "convair-1970-derivatives.json", "gtsm-pitch-sweep.json"}) {
    documents.push_back(
        {example, "", Expect::kBothAccept, testing::SourceDir() / "studies" / example});
  }
  testing::ExpectSchemaAndReaderAgree(
      testing::SourceDir() / "schemas" / "study.schema.json", documents,
      [](const std::filesystem::path& path) { ReadStudyFile(path); });
}

}  // namespace
}  // namespace sssp::sweep
