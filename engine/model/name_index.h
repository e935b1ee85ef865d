// The look-up of parameter names: a name of at most eight characters,
// upper-cased and packed into an integer, in an open-addressed table of the
// block's names and aliases. The table is built when the engine is built, by
// the table generator (parameter_table_gen.cpp), and compiled in
// (compiled_parameters.h); the registry only probes it.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "engine/model/parameter_registry.h"

namespace sssp::model {

inline constexpr size_t kMaxNameLength = sizeof(NameKey);

/// The key of a name (ASCII letters upper-cased, other bytes as they are), or
/// nullopt when it is empty, longer than kMaxNameLength or holds a NUL.
inline std::optional<NameKey> KeyOf(std::string_view name) {
  if (name.empty() || name.size() > kMaxNameLength) return std::nullopt;
  // The name's bytes, first lowest, upper-cased eight at a time: a byte
  // gets 0x20 taken off where it lies in 'a'..'z'. Bytes past the name are 0;
  // a NUL inside it makes no key. The bytes come in two loads that overlap
  // (four from each end; of 1 to 3 bytes the first, middle and last), ORed
  // at their places: overlapping bytes are the same bytes.
  const auto* p = reinterpret_cast<const unsigned char*>(name.data());
  const size_t n = name.size();
  NameKey key = 0;
  if (n >= 4) {
    std::uint32_t head = 0, tail = 0;
    std::memcpy(&head, p, 4);
    std::memcpy(&tail, p + n - 4, 4);
    key = NameKey{head} | (NameKey{tail} << (8 * (n - 4)));
  } else {
    key =
        NameKey{p[0]} | (NameKey{p[n / 2]} << (8 * (n / 2))) | (NameKey{p[n - 1]} << (8 * (n - 1)));
  }
  constexpr NameKey kOnes = 0x0101010101010101ull, kHigh = 0x8080808080808080ull;
  const NameKey used = n == kMaxNameLength ? ~NameKey{0} : (NameKey{1} << (8 * n)) - 1;
  // A zero byte inside the name (the classic has-zero test, on the used bytes).
  if (((key | ~used) - kOnes) & ~(key | ~used) & kHigh) return std::nullopt;
  // Bytes >= 0x80 are left as they are (toupper of the "C" locale).
  const NameKey ascii = ~key & kHigh;  // high bit set where the byte is ASCII
  const NameKey low7 = key & ~kHigh;
  const NameKey at_least_a = (low7 + (0x80 - 'a') * kOnes) & kHigh;
  const NameKey above_z = (low7 + (0x80 - 'z' - 1) * kOnes) & kHigh;
  const NameKey lower = at_least_a & ~above_z & ascii;
  return key - (lower >> 2);  // 0x80 >> 2 = 0x20 in each lower-case byte
}

/// The home slot of a key in a table of `size` (a power of two) slots: the
/// high bits of the key times 2^64 / golden ratio (Fibonacci hashing).
inline size_t SlotOf(NameKey key, size_t size) {
  return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> (64 - std::countr_zero(size)));
}

/// The index of the parameter a name or alias names in a table, or -1.
inline int FindName(std::span<const NameSlot> table, std::string_view name) {
  const std::optional<NameKey> key = KeyOf(name);
  if (!key || table.empty()) return -1;
  const size_t mask = table.size() - 1;
  for (size_t slot = SlotOf(*key, table.size()); table[slot].key != 0; slot = (slot + 1) & mask) {
    if (table[slot].key == *key) return table[slot].parameter;
  }
  return -1;
}

/// The name table of one block's parameters: at most a quarter full, so that
/// a look-up is one multiply and, as a rule, one probe. Canonical names go in
/// before aliases, and of equal keys the first stays, so an alias never
/// shadows a name. Throws std::runtime_error on a name longer than
/// kMaxNameLength.
std::vector<NameSlot> BuildNameIndex(std::span<const ParameterSpec> parameters);

}  // namespace sssp::model
