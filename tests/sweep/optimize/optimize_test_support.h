// Shared by the optimizer's tests: a study written to a scratch directory
// and run in process into a results database, as `sssp study run` runs it.
#pragma once

#include <gtest/gtest.h>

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
