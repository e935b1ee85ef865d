// ParameterSpec's own methods and the block and use names: shared by the
// engine and the table generator that compiles the parameter tables.
#include <algorithm>
#include <cctype>
#include <cstring>

#include "engine/model/parameter_registry.h"

namespace sssp::model {

std::string_view BlockName(Block block) {
  switch (block) {
    case Block::kData3:
      return "DATA3";
    case Block::kData2:
      return "DATA2";
    case Block::kData1:
      return "DATA1";
  }
  return "?";
}

std::string_view UseName(Use use) {
  switch (use) {
    case Use::kUser:
      return "user";
    case Use::kRequired:
      return "required";
    case Use::kInternal:
      return "internal";
    case Use::kUnused:
      return "unused";
    case Use::kOrbiterOnly:
      return "orbiter";
    case Use::kBoosterOnly:
      return "booster";
    case Use::kSynthesis:
      return "synthesis";
  }
  return "?";
}

std::optional<int> ParameterSpec::FlatIndex(std::span<const int> subs) const {
  return FlatIndexIn(extents, subs);
}

std::optional<int> FlatIndexIn(std::span<const int> extents, std::span<const int> subs) {
  if (subs.size() != extents.size()) return std::nullopt;
  int flat = 0;
  int stride = 1;
  for (size_t i = 0; i < subs.size(); ++i) {
    if (subs[i] < 1 || subs[i] > extents[i]) return std::nullopt;
    flat += (subs[i] - 1) * stride;
    stride *= extents[i];
  }
  return flat;
}

std::vector<int> ParameterSpec::Subscripts(int flat_index) const {
  std::vector<int> subs;
  for (int extent : extents) {
    subs.push_back(flat_index % extent + 1);
    flat_index /= extent;
  }
  return subs;
}

std::string ParameterSpec::ElementName(int flat_index) const {
  if (is_scalar()) return std::string(name);
  std::string out = std::string(name) + "(";
  std::vector<int> subs = Subscripts(flat_index);
  for (size_t i = 0; i < subs.size(); ++i) {
    if (i) out += ',';
    out += std::to_string(subs[i]);
  }
  return out + ")";
}

std::string ParameterSpec::DeclaredName() const {
  if (is_scalar()) return std::string(name);
  std::string out = std::string(name) + "(";
  for (size_t i = 0; i < extents.size(); ++i) {
    if (i) out += ',';
    out += std::to_string(extents[i]);
  }
  return out + ")";
}

const ElementNote* ParameterSpec::Note(int flat_index) const {
  auto it =
      std::lower_bound(element_notes.begin(), element_notes.end(), flat_index,
                       [](const ElementNote& note, int index) { return note.flat_index < index; });
  if (it == element_notes.end() || it->flat_index != flat_index) return nullptr;
  return &*it;
}

Use ParameterSpec::ElementUse(int flat_index) const {
  const ElementNote* note = Note(flat_index);
  return note ? note->use : use;
}

bool ParameterSpec::operator==(const ParameterSpec& other) const {
  const auto same_bits = [](std::span<const double> a, std::span<const double> b) {
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size_bytes()) == 0;
  };
  return block == other.block && name == other.name && std::ranges::equal(aliases, other.aliases) &&
         std::ranges::equal(extents, other.extents) && subscripts == other.subscripts &&
         code == other.code && internal == other.internal && same_bits(defaults, other.defaults) &&
         unit == other.unit && use == other.use && description == other.description &&
         std::ranges::equal(element_notes, other.element_notes) && offset == other.offset;
}

std::string UpperCase(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace sssp::model
