// `sssp db merge OUT SHARD...` (docs/sweep.md §Shards): joins the databases
// of one study's shards (`sssp study run --shard I/N`) into one. Every shard
// must hold the same study (digest) evaluated by the same engine version;
// each finished case is copied once (a case already finished in OUT is kept),
// so merging a shard again changes nothing; the cases no shard has finished
// are listed with the shard they belong to. An optimize study's shards hold
// the evaluations of their starts, which are copied once per identity.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sweep/study/shard.h"

namespace sssp::sweep {

class ResultsStore;  // sweep/store/results_store.h

/// The shards cannot be merged (they hold different studies or engine
/// versions, or OUT holds another version of the study): nothing was written.
class MergeRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MergeResult {
  std::string study;
  std::int64_t total = 0;          ///< cases of the study
  std::int64_t copied = 0;         ///< finished cases this merge wrote into OUT
  /// Finished cases OUT held before this merge (an earlier merge gave them).
  std::int64_t already = 0;
  std::int64_t failed = 0;         ///< failed cases in OUT after the merge
  /// Case indexes no input has finished (the shard of each is i mod N + 1
  /// when the inputs are shards of N).
  std::vector<std::int64_t> missing;
  std::optional<int> shard_count;  ///< N, when the inputs are shards
  /// Shards of shard_count that no input is (a task whose database is absent).
  std::vector<int> absent_shards;
  /// An optimize study (docs/optimize.md): its evaluations were copied, each
  /// once under the lowest (start, iteration) any input holds it at; total
  /// counts them. A run of the merged study finishes it (stores the optimum).
  bool optimize = false;
};

/// Joins `shards` into `out` (created when absent). Throws MergeRefused, or
/// StoreError for a file that cannot be read or written.
MergeResult MergeShards(const std::filesystem::path& out,
                        const std::vector<std::filesystem::path>& shards);

/// The optimizer's evaluations of the optimize study `study` in each of
/// `sources` (databases that hold it, among others), copied into the study
/// as `out` holds it, as MergeShards copies a shard's: each once, under the
/// lowest case_index any of them (or `out`) holds it at. For copies of `out`
/// that ran some of its starts elsewhere (sssp-mpi's worker ranks); the
/// sources' study is not compared with out's. Returns the rows written.
/// Throws MergeRefused when a source or `out` lacks the study, StoreError.
std::int64_t MergeOptimizerEvaluations(ResultsStore& out, const std::string& study,
                                       const std::vector<std::filesystem::path>& sources);

}  // namespace sssp::sweep
