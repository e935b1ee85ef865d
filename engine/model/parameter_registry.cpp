#include "engine/model/parameter_registry.h"

#include <algorithm>
#include <iterator>
#include <cctype>
#include <charconv>
#include <stdexcept>
#include <tuple>

#include "engine/model/embedded_tables.h"
#include "engine/model/text_table.h"

namespace sssp::model {
namespace {

double ParseNumber(std::string_view text, std::string_view context) {
  double value = 0.0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) {
    throw std::runtime_error("parameter table: bad number '" + std::string(text) + "' in " +
                             std::string(context));
  }
  return value;
}

int ParseInt(std::string_view text, std::string_view context) {
  int value = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) {
    throw std::runtime_error("parameter table: bad integer '" + std::string(text) + "' in " +
                             std::string(context));
  }
  return value;
}

Use ParseUse(std::string_view text, std::string_view context) {
  if (text == "user" || text.empty()) return Use::kUser;
  if (text == "required") return Use::kRequired;
  if (text == "internal") return Use::kInternal;
  if (text == "unused") return Use::kUnused;
  if (text == "orbiter") return Use::kOrbiterOnly;
  if (text == "booster") return Use::kBoosterOnly;
  if (text == "synthesis") return Use::kSynthesis;
  throw std::runtime_error("parameter table: unknown use '" + std::string(text) + "' in " +
                           std::string(context));
}

// "2.0 14*5.0" -> 15 values; one value is broadcast to every element.
std::vector<double> ParseDefaults(std::string_view text, int count, std::string_view context) {
  std::vector<double> values;
  size_t pos = 0;
  while (pos < text.size()) {
    while (pos < text.size() && text[pos] == ' ') ++pos;
    if (pos >= text.size()) break;
    size_t end = text.find(' ', pos);
    if (end == std::string_view::npos) end = text.size();
    std::string_view item = text.substr(pos, end - pos);
    size_t star = item.find('*');
    if (star == std::string_view::npos) {
      values.push_back(ParseNumber(item, context));
    } else {
      int repeat = ParseInt(item.substr(0, star), context);
      double value = ParseNumber(item.substr(star + 1), context);
      values.insert(values.end(), static_cast<size_t>(repeat), value);
    }
    pos = end;
  }
  if (values.empty()) return std::vector<double>(static_cast<size_t>(count), 0.0);
  if (values.size() == 1) return std::vector<double>(static_cast<size_t>(count), values[0]);
  if (static_cast<int>(values.size()) != count) {
    throw std::runtime_error("parameter table: " + std::to_string(values.size()) +
                             " default values for " + std::to_string(count) + " elements in " +
                             std::string(context));
  }
  return values;
}

std::vector<int> ParseExtents(std::string_view text, std::string_view context) {
  std::vector<int> extents;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('x', pos);
    if (end == std::string_view::npos) end = text.size();
    extents.push_back(ParseInt(text.substr(pos, end - pos), context));
    pos = end + 1;
  }
  return extents;
}

// The stored reference atmosphere fills ALT, PRS and VLS (manual Appendix III).
void FillAtmosphereDefaults(std::vector<ParameterSpec>& specs) {
  TextTable table = ParseCsv(patrick_1963_atmosphere(), "patrick-1963-atmosphere.csv");
  const std::array<std::pair<const char*, const char*>, 3> columns = {
      {{"ALT", "altitude_ft"}, {"PRS", "pressure_psia"}, {"VLS", "speed_of_sound_fps"}}};
  for (const auto& entry : columns) {
    const std::string name = entry.first;
    const char* column = entry.second;
    auto it = std::find_if(specs.begin(), specs.end(),
                           [&](const ParameterSpec& s) { return s.name == name; });
    if (it == specs.end()) throw std::runtime_error("no " + name + " row");
    int col = table.Column(column);
    if (static_cast<int>(table.rows.size()) > it->element_count()) {
      throw std::runtime_error("stored atmosphere longer than its array");
    }
    for (size_t i = 0; i < table.rows.size(); ++i) {
      it->defaults[i] = ParseNumber(table.rows[i][static_cast<size_t>(col)], column);
    }
  }
}

std::vector<ParameterSpec> LoadBlock(Block block, std::string_view csv, std::string_view file) {
  TextTable table = ParseCsv(csv, file);
  const int c_name = table.Column("name"), c_alias = table.Column("aliases"),
            c_dims = table.Column("dims"), c_subs = table.Column("subscripts"),
            c_code = table.Column("code"), c_internal = table.Column("internal"),
            c_default = table.Column("default"), c_unit = table.Column("unit"),
            c_use = table.Column("use"), c_desc = table.Column("description");
  std::vector<ParameterSpec> specs;
  specs.reserve(table.rows.size());
  bool needs_atmosphere = false;
  // Read at every start of the program: the table's strings are moved, not
  // copied, into the specs.
  for (size_t r = 0; r < table.rows.size(); ++r) {
    auto& row = table.rows[r];
    auto cell = [&](int c) -> std::string& { return row[static_cast<size_t>(c)]; };
    const std::string context = std::string(file) + " row " + std::to_string(r + 2);
    const std::string& name = cell(c_name);
    size_t paren = name.find('(');
    if (paren != std::string::npos) {
      // Element row: "C(103)" refines one element of an array declared above.
      std::string base = name.substr(0, paren);
      // Its array is nearly always the row just above: search from the back.
      auto back = std::find_if(specs.rbegin(), specs.rend(),
                               [&](const ParameterSpec& s) { return s.name == base; });
      if (back == specs.rend()) throw std::runtime_error(context + ": element before its array");
      auto it = std::prev(back.base());
      std::vector<int> subs;
      std::string_view inner(name);
      inner = inner.substr(paren + 1, inner.size() - paren - 2);
      size_t pos = 0;
      while (pos <= inner.size()) {
        size_t end = inner.find(',', pos);
        if (end == std::string_view::npos) end = inner.size();
        subs.push_back(ParseInt(inner.substr(pos, end - pos), context));
        pos = end + 1;
      }
      auto flat = it->FlatIndex(subs);
      if (!flat) throw std::runtime_error(context + ": element outside its array");
      ElementNote note;
      note.flat_index = *flat;
      note.use = ParseUse(cell(c_use), context);
      note.unit = cell(c_unit).empty() ? it->unit : std::move(cell(c_unit));
      note.description = std::move(cell(c_desc));
      it->element_notes.push_back(std::move(note));
      continue;
    }
    ParameterSpec spec;
    spec.block = block;
    spec.name = name;
    for (size_t pos = 0; pos < cell(c_alias).size();) {
      size_t end = cell(c_alias).find('|', pos);
      if (end == std::string::npos) end = cell(c_alias).size();
      spec.aliases.push_back(cell(c_alias).substr(pos, end - pos));
      pos = end + 1;
    }
    spec.extents = ParseExtents(cell(c_dims), context);
    spec.subscripts = std::move(cell(c_subs));
    if (!cell(c_code).empty() && cell(c_code) != "none")
      spec.code = ParseInt(cell(c_code), context);
    spec.internal = std::move(cell(c_internal));
    spec.unit = std::move(cell(c_unit));
    spec.use = ParseUse(cell(c_use), context);
    spec.description = std::move(cell(c_desc));
    if (cell(c_default).rfind("see atmosphere", 0) == 0) {
      spec.defaults.assign(static_cast<size_t>(spec.element_count()), 0.0);
      needs_atmosphere = true;
    } else {
      spec.defaults = ParseDefaults(cell(c_default), spec.element_count(), context);
    }
    specs.push_back(std::move(spec));
  }
  if (needs_atmosphere) FillAtmosphereDefaults(specs);
  int offset = 0;
  for (ParameterSpec& spec : specs) {
    std::sort(
        spec.element_notes.begin(), spec.element_notes.end(),
        [](const ElementNote& a, const ElementNote& b) { return a.flat_index < b.flat_index; });
    spec.offset = offset;
    offset += spec.element_count();
  }
  return specs;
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

int ParameterSpec::element_count() const {
  int count = 1;
  for (int extent : extents) count *= extent;
  return count;
}

std::optional<int> ParameterSpec::FlatIndex(std::span<const int> subs) const {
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
  if (is_scalar()) return name;
  std::string out = name + "(";
  std::vector<int> subs = Subscripts(flat_index);
  for (size_t i = 0; i < subs.size(); ++i) {
    if (i) out += ',';
    out += std::to_string(subs[i]);
  }
  return out + ")";
}

std::string ParameterSpec::DeclaredName() const {
  if (is_scalar()) return name;
  std::string out = name + "(";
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

std::string UpperCase(std::string_view text) {
  std::string out(text);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

ParameterRegistry::ParameterRegistry() {
  blocks_[static_cast<size_t>(Block::kData3)] =
      LoadBlock(Block::kData3, parameters_data3(), "parameters_data3.csv");
  blocks_[static_cast<size_t>(Block::kData2)] =
      LoadBlock(Block::kData2, parameters_data2(), "parameters_data2.csv");
  blocks_[static_cast<size_t>(Block::kData1)] =
      LoadBlock(Block::kData1, parameters_data1(), "parameters_data1.csv");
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
    auto& index = by_name_[b];
    for (const auto& [key, order, spec] : keyed) {
      if (index.empty() || index.back().first != key) index.emplace_back(key, spec);
    }
  }
}

std::optional<ParameterRegistry::NameKey> ParameterRegistry::KeyOf(std::string_view name) {
  if (name.empty() || name.size() > kMaxNameLength) return std::nullopt;
  NameKey key = 0;
  for (size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<unsigned char>(name[i]);
    if (c == 0) return std::nullopt;
    key |= static_cast<NameKey>(c >= 'a' && c <= 'z' ? c - ('a' - 'A') : c) << (8 * i);
  }
  return key;
}

const ParameterRegistry& ParameterRegistry::Get() {
  static const ParameterRegistry registry;
  return registry;
}

const ParameterSpec* ParameterRegistry::Find(Block block, std::string_view name) const {
  const std::optional<NameKey> key = KeyOf(name);
  if (!key) return nullptr;
  const auto& index = by_name_[static_cast<size_t>(block)];
  auto it = std::lower_bound(index.begin(), index.end(), *key,
                             [](const auto& entry, NameKey k) { return entry.first < k; });
  return it == index.end() || it->first != *key ? nullptr : it->second;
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
  const auto& specs = blocks_[static_cast<size_t>(block)];
  if (specs.empty()) return 0;
  return specs.back().offset + specs.back().element_count();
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
