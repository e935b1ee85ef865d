// `sssp db merge OUT SHARD...` (docs/sweep.md §Shards): joins the databases
// of one study's shards (`sssp study run --shard I/N`) into one. Every shard
// must hold the same study (digest) evaluated by the same engine version;
// each finished case is copied once (a case already finished in OUT is kept),
// so merging a shard again changes nothing; the cases no shard has finished
// are listed with the shard they belong to.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sweep/study/shard.h"

namespace sssp::sweep {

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
};

/// Joins `shards` into `out` (created when absent). Throws MergeRefused, or
/// StoreError for a file that cannot be read or written.
MergeResult MergeShards(const std::filesystem::path& out,
                        const std::vector<std::filesystem::path>& shards);

}  // namespace sssp::sweep
