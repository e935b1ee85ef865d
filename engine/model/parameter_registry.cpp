#include "engine/model/parameter_registry.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <stdexcept>
#include <tuple>

#include "engine/model/compiled_parameters.h"

namespace sssp::model {
namespace {

// The home slot of a name key in a table of `size` (a power of two) slots:
// the high bits of the key times 2^64 / golden ratio (Fibonacci hashing).
size_t Slot(std::uint64_t key, size_t size) {
  return static_cast<size_t>((key * 0x9E3779B97F4A7C15ull) >> (64 - std::countr_zero(size)));
}

size_t Levenshtein(std::string_view a, std::string_view b) {
  std::vector<size_t> row(b.size() + 1);
  for (size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (size_t i = 1; i <= a.size(); ++i) {
    size_t diagonal = row[0];
    row[0] = i;
    for (size_t j = 1; j <= b.size(); ++j) {
      size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

}  // namespace

ParameterRegistry::ParameterRegistry() {
  // The rows were parsed when the engine was built (compiled_parameters.h):
  // here they are only copied into the specs.
  for (Block block : {Block::kData3, Block::kData2, Block::kData1}) {
    const std::span<const double> defaults = compiled::Defaults(block);
    auto& specs = blocks_[static_cast<size_t>(block)];
    specs.reserve(compiled::Parameters(block).size());
    for (const compiled::Parameter& row : compiled::Parameters(block)) {
      ParameterSpec& spec = specs.emplace_back();
      spec.block = block;
      spec.name = row.name;
      spec.aliases.assign(row.aliases.begin(), row.aliases.end());
      spec.extents.assign(row.extents.begin(), row.extents.end());
      spec.subscripts = row.subscripts;
      if (row.has_code) spec.code = row.code;
      spec.internal = row.internal;
      const auto first = defaults.begin() + row.offset;
      spec.defaults.assign(first, first + spec.element_count());
      spec.unit = row.unit;
      spec.use = row.use;
      spec.description = row.description;
      spec.element_notes.reserve(row.notes.size());
      for (const compiled::Note& note : row.notes) {
        spec.element_notes.push_back(
            {note.flat_index, note.use, std::string(note.unit), std::string(note.description)});
      }
      spec.offset = row.offset;
    }
  }
  for (size_t b = 0; b < blocks_.size(); ++b) {
    // (key, order added, spec): canonical names first, so that (the first of
    // equal keys kept) an alias never shadows a name. Sorting on the order as
    // well gives what a stable sort would, without std::stable_sort's
    // temporary buffer, which GCC 12's libstdc++ frees in a way its
    // AddressSanitizer reports as an alloc-dealloc mismatch.
    std::vector<std::tuple<NameKey, size_t, const ParameterSpec*>> keyed;
    auto add = [&](const std::string& name, const ParameterSpec& spec) {
      const std::optional<NameKey> key = KeyOf(name);
      if (!key) throw std::runtime_error("parameter table: name longer than 8 characters: " + name);
      keyed.emplace_back(*key, keyed.size(), &spec);
    };
    for (const ParameterSpec& spec : blocks_[b]) add(spec.name, spec);
    for (const ParameterSpec& spec : blocks_[b]) {
      for (const std::string& alias : spec.aliases) add(alias, spec);
    }
    std::sort(keyed.begin(), keyed.end());
    // An open-addressed table of the keys (key 0, which no name has, marks a
    // free slot), at most a quarter full: a look-up is one multiply and, as a
    // rule, one probe. Equal keys follow each other and the first is kept.
    auto& index = by_name_[b];
    index.assign(std::bit_ceil(std::max<size_t>(16, 4 * keyed.size())), {NameKey{0}, nullptr});
    const size_t mask = index.size() - 1;
    for (size_t i = 0; i < keyed.size(); ++i) {
      const auto& [key, order, spec] = keyed[i];
      if (i > 0 && std::get<0>(keyed[i - 1]) == key) continue;
      size_t slot = Slot(key, index.size());
      while (index[slot].first != 0) slot = (slot + 1) & mask;
      index[slot] = {key, spec};
    }
  }
}

std::optional<ParameterRegistry::NameKey> ParameterRegistry::KeyOf(std::string_view name) {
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

const ParameterRegistry& ParameterRegistry::Get() {
  // Built on first use and never destroyed: a process does not spend the
  // last quarter of a million instructions of `sssp run` freeing specs it
  // is about to give back whole, and no static read at exit outlives it.
  static const ParameterRegistry* const registry = new ParameterRegistry();
  return *registry;
}

const ParameterSpec* ParameterRegistry::Find(Block block, std::string_view name) const {
  const std::optional<NameKey> key = KeyOf(name);
  if (!key) return nullptr;
  const auto& index = by_name_[static_cast<size_t>(block)];
  const size_t mask = index.size() - 1;
  for (size_t slot = Slot(*key, index.size()); index[slot].first != 0; slot = (slot + 1) & mask) {
    if (index[slot].first == *key) return index[slot].second;
  }
  return nullptr;
}

std::optional<Block> ParameterRegistry::BlockOf(std::string_view name) const {
  for (Block block : {Block::kData3, Block::kData2, Block::kData1}) {
    if (Find(block, name)) return block;
  }
  return std::nullopt;
}

std::string ParameterRegistry::Nearest(Block block, std::string_view name) const {
  const std::string key = UpperCase(name);
  std::string best;
  size_t best_distance = static_cast<size_t>(-1);
  for (const ParameterSpec& spec : blocks_[static_cast<size_t>(block)]) {
    if (spec.use == Use::kInternal) continue;
    size_t distance = Levenshtein(key, spec.name);
    if (distance < best_distance) {
      best_distance = distance;
      best = spec.name;
    }
  }
  return best;
}

std::span<const ParameterSpec> ParameterRegistry::Parameters(Block block) const {
  return blocks_[static_cast<size_t>(block)];
}

int ParameterRegistry::StorageSize(Block block) const {
  return static_cast<int>(compiled::Defaults(block).size());
}

const ParameterSpec* ParameterRegistry::FindByCode(int code, bool section_parameter) const {
  for (const ParameterSpec& spec : blocks_[static_cast<size_t>(Block::kData1)]) {
    if (!spec.code || *spec.code != code) continue;
    const bool is_section = spec.subscripts == "K";
    if (is_section == section_parameter) return &spec;
  }
  return nullptr;
}

}  // namespace sssp::model
