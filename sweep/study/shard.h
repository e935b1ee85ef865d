// One shard of a study (`sssp study run --shard I/N`, docs/sweep.md §Shards):
// the cases whose zero-based case index i has i mod N = I − 1. The partition
// depends only on the index, which depends only on the study, so a shard is
// the same cases on every machine and every attempt, and N shards hold every
// case exactly once. Round robin rather than N consecutive blocks, so that
// the shards of a grid whose cost grows along one variable cost alike.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace sssp::sweep {

struct Shard {
  int index = 1;  ///< I, 1..count
  int count = 1;  ///< N; 1: the whole study
  bool Holds(std::int64_t case_index) const { return case_index % count == index - 1; }
  /// "I/N".
  std::string Name() const;
  bool operator==(const Shard&) const = default;
};

/// "I/N" with 1 <= I <= N <= 1,000,000; nullopt and *error otherwise.
std::optional<Shard> ParseShard(std::string_view text, std::string* error);

}  // namespace sssp::sweep
