// Shared by the optimizer's tests: a study written to a scratch directory
// and run in process into a results database, as `sssp study run` runs it.
#pragma once

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "sweep/optimize/optimize_design.h"
#include "sweep/optimize/optimizer.h"
#include "sweep/store/results_store.h"
#include "sweep/study/expansion.h"
#include "sweep/study/study.h"
#include "tests/support/test_paths.h"

namespace sssp::testing {

/// A study document on `deck` (a path under studies/decks) with `variables`
/// and `design` (JSON text) written to `dir`/`name`.json; returns its path.
inline std::filesystem::path WriteOptimizeStudy(const std::filesystem::path& dir,
                                                const std::string& name, const std::string& deck,
                                                const std::string& variables,
                                                const std::string& design) {
  const std::filesystem::path path = dir / (name + ".json");
  std::ofstream(path) << "{\"name\": \"" << name << "\", \"base\": \""
                      << (SourceDir() / "studies/decks" / deck).string()
                      << "\", \"variables\": " << variables << ", \"design\": " << design << "}";
  return path;
}

/// The two variables most of the optimizer's tests search: liftoff T/W
/// (booster CTHRST, 1.15-1.45) and the booster's mass ratio MR(3) (2.3-3.2).
inline constexpr const char* kLiftoffTwAndBoosterMrVariables =
    R"v([{"name": "liftoff_tw", "parameter": "booster.CTHRST", "range": {"from": 1.15, "to": 1.45}},
        {"name": "booster_mr", "parameter": "booster.MR(3)", "range": {"from": 2.3, "to": 3.2}}])v";

/// A stand-in for the engine: GLOW a parabola in liftoff T/W (booster
/// CTHRST) about 1.31 and booster MR(3) about 2.7, max q rising with T/W; a
/// T/W above `fail_above` fails as the engine's subterranean flights do.
/// Counts its calls into `calls` when given.
inline sweep::CaseEvaluator Parabola(double fail_above, std::atomic<int>* calls = nullptr) {
  return
      [=](const model::CaseInput& input, const synthesis::CaseBudget&, synthesis::EvaluationMode) {
        if (calls) calls->fetch_add(1);
        const double tw = input.booster.Get("CTHRST");
        const double mr = input.booster.Get("MR", {3});
        synthesis::CaseResult r;
        if (tw > fail_above) {
          r.failure_code = "subterranean_flight";
          r.message = "the stand-in fails here";
          r.metrics = {{"glow_lb", std::nan("")}};
          return r;
        }
        r.metrics = {
            {"glow_lb", 2.5e6 + 4e6 * (tw - 1.31) * (tw - 1.31) + 1e5 * (mr - 2.7) * (mr - 2.7)},
            {"max_q_psf", 600 + 200 * tw}};
        return r;
      };
}

/// Registers and runs (or resumes) the optimize study at `study_file` into
/// `db`; as a shard of its starts when options.shard is one.
inline sweep::OptimizeResult RunOptimizeFile(const std::filesystem::path& study_file,
                                             const std::filesystem::path& db,
                                             const sweep::OptimizeOptions& options = {}) {
  const sweep::Study study = sweep::ReadStudyFile(study_file);
  const sweep::OptimizeDesign design = sweep::ReadOptimizeDesign(study);
  sweep::ResultsStore store(db);
  const sweep::Expansion expansion(study);
  sweep::RegisterOptions registration;
  registration.engine_version = "test";
  registration.shard = options.shard;
  const sweep::RegisterResult registered = store.RegisterStudy(study, expansion, registration);
  const std::int64_t writer =
      store.StartRun(registered.study_id, sweep::CurrentProvenance(options.threads, 1));
  std::string error;
  std::optional<sweep::OptimizeResult> ran =
      sweep::RunOptimization(study, design, store, registered.study_id, writer, options, &error);
  EXPECT_TRUE(ran) << error;
  sweep::OptimizeResult result = ran ? std::move(*ran) : sweep::OptimizeResult{};
  store.FinishRun(registered.study_id, writer, !result.interrupted);
  return result;
}

}  // namespace sssp::testing
