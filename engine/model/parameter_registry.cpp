#include "engine/model/parameter_registry.h"

#include <algorithm>
#include <cstddef>

#include "engine/model/compiled_parameters.h"

namespace sssp::model {
namespace {

char AsciiUpper(char c) { return c >= 'a' && c <= 'z' ? static_cast<char>(c - 'a' + 'A') : c; }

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

size_t ParameterRegistry::CaseBlindHash::operator()(std::string_view name) const {
  size_t hash = 0;
  for (char c : name) hash = hash * 31 + static_cast<unsigned char>(AsciiUpper(c));
  return hash;
}

bool ParameterRegistry::CaseBlindEqual::operator()(std::string_view a, std::string_view b) const {
  return std::ranges::equal(a, b, [](char x, char y) { return AsciiUpper(x) == AsciiUpper(y); });
}

ParameterRegistry::ParameterRegistry() {
  for (Block block : {Block::kData3, Block::kData2, Block::kData1}) {
    const std::span<const ParameterSpec> specs = compiled::Parameters(block);
    blocks_[static_cast<size_t>(block)] = specs;
    NameTable& names = by_name_[static_cast<size_t>(block)];
    // emplace keeps the first of equal names: the canonical names go in first.
    for (const ParameterSpec& spec : specs) names.emplace(spec.name, &spec);
    for (const ParameterSpec& spec : specs) {
      for (std::string_view alias : spec.aliases) names.emplace(alias, &spec);
    }
  }
}

const ParameterRegistry& ParameterRegistry::Get() {
  static const ParameterRegistry registry;
  return registry;
}

const ParameterSpec* ParameterRegistry::Find(Block block, std::string_view name) const {
  const NameTable& names = by_name_[static_cast<size_t>(block)];
  const auto found = names.find(name);
  return found == names.end() ? nullptr : found->second;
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
      best = std::string(spec.name);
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
