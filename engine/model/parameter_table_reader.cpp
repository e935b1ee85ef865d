#include "engine/model/parameter_table_reader.h"

#include <algorithm>
#include <charconv>
#include <iterator>
#include <stdexcept>

#include "engine/model/text_table.h"

namespace sssp::model {
namespace {

// One number of a table cell, the whole cell: `kind` names it in the error.
template <typename T>
T ParseField(std::string_view text, const char* kind, std::string_view context) {
  T value{};
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) {
    throw std::runtime_error("parameter table: bad " + std::string(kind) + " '" +
                             std::string(text) + "' in " + std::string(context));
  }
  return value;
}

double ParseNumber(std::string_view text, std::string_view context) {
  return ParseField<double>(text, "number", context);
}

int ParseInt(std::string_view text, std::string_view context) {
  return ParseField<int>(text, "integer", context);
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
void FillAtmosphereDefaults(std::vector<ParameterSpec>& specs, std::string_view atmosphere_csv) {
  TextTable table = ParseCsv(atmosphere_csv, "patrick-1963-atmosphere.csv");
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

std::vector<ParameterSpec> LoadBlock(Block block, std::string_view csv, std::string_view file,
                                     std::string_view atmosphere_csv) {
  TextTable table = ParseCsv(csv, file);
  const int c_name = table.Column("name"), c_alias = table.Column("aliases"),
            c_dims = table.Column("dims"), c_subs = table.Column("subscripts"),
            c_code = table.Column("code"), c_internal = table.Column("internal"),
            c_default = table.Column("default"), c_unit = table.Column("unit"),
            c_use = table.Column("use"), c_desc = table.Column("description");
  std::vector<ParameterSpec> specs;
  specs.reserve(table.rows.size());
  bool needs_atmosphere = false;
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
  if (needs_atmosphere) FillAtmosphereDefaults(specs, atmosphere_csv);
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

}  // namespace

std::array<std::vector<ParameterSpec>, 3> ReadParameterTables(const ParameterTableTexts& texts) {
  std::array<std::vector<ParameterSpec>, 3> blocks;
  blocks[static_cast<size_t>(Block::kData3)] =
      LoadBlock(Block::kData3, texts.data3_csv, "parameters_data3.csv", texts.atmosphere_csv);
  blocks[static_cast<size_t>(Block::kData2)] =
      LoadBlock(Block::kData2, texts.data2_csv, "parameters_data2.csv", texts.atmosphere_csv);
  blocks[static_cast<size_t>(Block::kData1)] =
      LoadBlock(Block::kData1, texts.data1_csv, "parameters_data1.csv", texts.atmosphere_csv);
  return blocks;
}

}  // namespace sssp::model
