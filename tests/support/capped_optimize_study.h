// The optimize study the shard, CLI and MPI tests run through the real
// engine: four COBYLA starts over liftoff T/W and the booster's mass ratio
// under a max-q cap of 820 psf, on the trial deck (a few hundred cases).
// Header-only and standard-library-only, so a test program that links no
// sweep library (mpi_study_test) can write it too.
#pragma once

#include <filesystem>
#include <fstream>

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

}  // namespace sssp::testing
