// What the optimizer's shard and MPI tests share: the optimize study they
// run through the real engine (four COBYLA starts over liftoff T/W and the
// booster's mass ratio under a max-q cap of 820 psf, on the trial deck: a
// few hundred cases) and the comparison of stored results. Header-only over
// the test support library, so a program that links no sweep library
// (mpi_study_test) can use it too.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/child_process.h"
#include "tests/support/test_paths.h"

namespace sssp::testing {

/// Writes the study as `dir`/capped.json (study name "capped"); returns its path.
inline std::filesystem::path WriteCappedOptimizeStudy(const std::filesystem::path& dir) {
  const auto path = dir / "capped.json";
  std::ofstream(path) << "{\"name\": \"capped\", \"base\": \""
                      << (SourceDir() / "studies/decks/baseline-25klb.deck").string() << "\", "
                      << R"v("variables": [
      {"name": "liftoff_tw", "parameter": "booster.CTHRST", "range": {"from": 1.15, "to": 1.45}},
      {"name": "booster_mr", "parameter": "booster.MR(3)", "range": {"from": 2.3, "to": 3.2}}],
    "design": {"type": "optimize", "minimize": "glow_lb", "starts": 4, "seed": 11,
               "constraints": [{"metric": "max_q_psf", "max": 820}]}})v";
  return path;
}

/// The stored optimizer result of `db` but its counts of the points the
/// storing run evaluated and replayed, which differ between a run that
/// finishes merged shards and one that evaluated everything.
inline std::string ResultWithoutCounts(const std::filesystem::path& db) {
  return QueryValue(db,
                    "SELECT json_remove(result, '$.evaluated', '$.replayed') FROM"
                    " optimizer_results");
}

}  // namespace sssp::testing
