#include "sweep/study/shard.h"

#include <charconv>

namespace sssp::sweep {

std::string Shard::Name() const { return std::to_string(index) + "/" + std::to_string(count); }

std::optional<Shard> ParseShard(std::string_view text, std::string* error) {
  constexpr int kMostShards = 1'000'000;
  const size_t slash = text.find('/');
  Shard shard;
  auto number = [&](std::string_view part, int* out) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), *out);
    return ec == std::errc() && end == part.data() + part.size() && !part.empty();
  };
  if (slash == std::string_view::npos || !number(text.substr(0, slash), &shard.index) ||
      !number(text.substr(slash + 1), &shard.count)) {
    *error = "a shard is I/N, two whole numbers (e.g. 2/8), not '" + std::string(text) + "'";
    return std::nullopt;
  }
  if (shard.count < 1 || shard.count > kMostShards || shard.index < 1 ||
      shard.index > shard.count) {
    *error = "shard " + std::string(text) + ": I/N needs 1 <= I <= N <= " +
             std::to_string(kMostShards);
    return std::nullopt;
  }
  return shard;
}

}  // namespace sssp::sweep
