// The four-variable verification of docs/optimize.md: the shipped Convair
// study (four starts of COBYLA over four variables, max q <= 800 psf) against
// a 10,000-point Latin hypercube of the same bounds, both run by `sssp study
// run` into results databases and compared there. The optimizer must be at
// least as good as the hypercube's best feasible row in fewer than 10 % of its
// evaluations. Labelled `slow` (tests/CMakeLists.txt): 10,000 exact syntheses.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/support/child_process.h"
#include "tests/support/test_paths.h"

namespace sssp::testing {
namespace {

std::string Quoted(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

constexpr int kHypercubeSamples = 10000;

// The shipped study's variables and base as a Latin hypercube of
// kHypercubeSamples points over the same ranges.
std::filesystem::path WriteHypercubeStudy(const nlohmann::json& optimize,
                                          const std::filesystem::path& dir) {
  nlohmann::json variables = optimize["variables"];
  for (nlohmann::json& v : variables) v["range"]["count"] = kHypercubeSamples;
  const nlohmann::json study = {
      {"name", "convair_lhs"},
      {"base", (SourceDir() / "studies" / optimize["base"].get<std::string>()).string()},
      {"mode", optimize["mode"]},
      {"variables", variables},
      {"design", {{"type", "latin_hypercube"}, {"samples", kHypercubeSamples}, {"seed", 1970}}}};
  const std::filesystem::path path = dir / "convair-lhs.json";
  std::ofstream(path) << study.dump(2);
  return path;
}

TEST(OptimizeFourVariables, ConvairOptimumBeatsTheBestFeasibleRowOfATenThousandPointHypercube) {
  const auto dir = ScratchDir();
  const std::filesystem::path shipped = SourceDir() / "studies/convair-1970-min-glow.json";
  const nlohmann::json optimize = nlohmann::json::parse(FileText(shipped));
  ASSERT_EQ(optimize["variables"].size(), 4u);
  ASSERT_EQ(optimize["design"]["constraints"].size(), 1u);
  const double cap = optimize["design"]["constraints"][0]["max"].get<double>();
  const int starts = optimize["design"]["starts"].get<int>();

  const auto optimize_db = dir / "optimize.sqlite";
  const CommandResult optimized = Sssp("study run " + Quoted(shipped) + " --db " +
                                       Quoted(optimize_db) + " --threads 2 --progress-seconds 0");
  ASSERT_EQ(optimized.exit_code, 0) << optimized.output;
  const double optimum =
      std::stod(QueryValue(optimize_db,
                           "SELECT printf('%.17g', json_extract(result, '$.objective_value'))"
                           " FROM optimizer_results"));
  // The starts' evaluations; the post-optimal ones (pseudo-starts past the
  // design's: derivatives and shadow prices) come after the answer.
  const int evaluations = std::stoi(QueryValue(optimize_db,
                                               "SELECT COUNT(*) FROM study_convair_1970_min_glow"
                                               " WHERE optimizer_start < " +
                                                   std::to_string(starts)));

  const auto lhs_db = dir / "lhs.sqlite";
  const CommandResult sampled =
      Sssp("study run " + Quoted(WriteHypercubeStudy(optimize, dir)) + " --db " + Quoted(lhs_db) +
           " --threads 2 --progress-seconds 0");
  // Some corners of the hypercube fly subterranean: exit 3, every case stored.
  ASSERT_TRUE(sampled.exit_code == 0 || sampled.exit_code == 3) << sampled.output;
  ASSERT_EQ(QueryValue(lhs_db, "SELECT COUNT(*) FROM study_convair_lhs WHERE status != 'pending'"),
            std::to_string(kHypercubeSamples));
  const std::string feasible_where =
      " FROM study_convair_lhs WHERE status = 'converged' AND max_q_psf <= " + std::to_string(cap);
  ASSERT_GT(std::stoi(QueryValue(lhs_db, "SELECT COUNT(*)" + feasible_where)), 0);
  const double best_row =
      std::stod(QueryValue(lhs_db, "SELECT printf('%.17g', MIN(glow_lb))" + feasible_where));

  EXPECT_LE(optimum, best_row) << "optimizer GLOW " << optimum << " lb against the hypercube's "
                               << best_row << " lb";
  EXPECT_LT(evaluations, kHypercubeSamples / 10) << "the optimizer used " << evaluations;
  EXPECT_GT(evaluations, 0);
}

}  // namespace
}  // namespace sssp::testing
