#include "engine/model/parameter_table_reader.h"

#include <algorithm>
#include <charconv>
#include <iterator>
#include <optional>
#include <stdexcept>

#include "engine/model/text_table.h"

namespace sssp::model {
namespace {

// A row as it is read, owning what it holds; the specs are views of these.
struct OwnedNote {
  int flat_index = 0;
  Use use = Use::kUser;
  std::string unit, description;
};
struct Row {
  Block block = Block::kData1;
  std::string name;
  std::vector<std::string> aliases;
  std::vector<int> extents;
  std::string subscripts;
  std::optional<int> code;
  std::string internal;
  std::vector<double> defaults;
  std::string unit;
  Use use = Use::kUser;
  std::string description;
  std::vector<OwnedNote> element_notes;
  int offset = 0;
  int element_count() const { return ElementCount(extents); }
};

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
void FillAtmosphereDefaults(std::vector<Row>& specs, std::string_view atmosphere_csv) {
  TextTable table = ParseCsv(atmosphere_csv, "patrick-1963-atmosphere.csv");
  const std::array<std::pair<const char*, const char*>, 3> columns = {
      {{"ALT", "altitude_ft"}, {"PRS", "pressure_psia"}, {"VLS", "speed_of_sound_fps"}}};
  for (const auto& entry : columns) {
    const std::string name = entry.first;
    const char* column = entry.second;
    auto it =
        std::find_if(specs.begin(), specs.end(), [&](const Row& s) { return s.name == name; });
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

std::vector<Row> LoadBlock(Block block, std::string_view csv, std::string_view file,
                           std::string_view atmosphere_csv) {
  TextTable table = ParseCsv(csv, file);
  const int c_name = table.Column("name"), c_alias = table.Column("aliases"),
            c_dims = table.Column("dims"), c_subs = table.Column("subscripts"),
            c_code = table.Column("code"), c_internal = table.Column("internal"),
            c_default = table.Column("default"), c_unit = table.Column("unit"),
            c_use = table.Column("use"), c_desc = table.Column("description");
  std::vector<Row> specs;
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
      auto back =
          std::find_if(specs.rbegin(), specs.rend(), [&](const Row& s) { return s.name == base; });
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
      auto flat = FlatIndexIn(it->extents, subs);
      if (!flat) throw std::runtime_error(context + ": element outside its array");
      OwnedNote note;
      note.flat_index = *flat;
      note.use = ParseUse(cell(c_use), context);
      note.unit = cell(c_unit).empty() ? it->unit : std::move(cell(c_unit));
      note.description = std::move(cell(c_desc));
      it->element_notes.push_back(std::move(note));
      continue;
    }
    Row spec;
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
  for (Row& spec : specs) {
    std::sort(spec.element_notes.begin(), spec.element_notes.end(),
              [](const OwnedNote& a, const OwnedNote& b) { return a.flat_index < b.flat_index; });
    spec.offset = offset;
    offset += spec.element_count();
  }
  return specs;
}

// The spec of a row, its texts and arrays kept in `out`.
ParameterSpec ViewOf(const Row& row, ParsedParameterTables& out) {
  const auto text = [&](const std::string& s) -> std::string_view {
    return out.texts.emplace_back(s);
  };
  ParameterSpec spec;
  spec.block = row.block;
  spec.name = text(row.name);
  auto& aliases = out.alias_lists.emplace_back();
  for (const std::string& alias : row.aliases) aliases.push_back(text(alias));
  spec.aliases = aliases;
  spec.extents = out.extent_lists.emplace_back(row.extents);
  spec.subscripts = text(row.subscripts);
  spec.code = row.code;
  spec.internal = text(row.internal);
  spec.defaults = out.default_lists.emplace_back(row.defaults);
  spec.unit = text(row.unit);
  spec.use = row.use;
  spec.description = text(row.description);
  auto& notes = out.note_lists.emplace_back();
  for (const OwnedNote& note : row.element_notes) {
    notes.push_back({note.flat_index, note.use, text(note.unit), text(note.description)});
  }
  spec.element_notes = notes;
  spec.offset = row.offset;
  return spec;
}

}  // namespace

ParsedParameterTables ReadParameterTables(const ParameterTableTexts& texts) {
  ParsedParameterTables out;
  const auto load = [&](Block block, std::string_view csv, std::string_view file) {
    auto& specs = out.blocks[static_cast<size_t>(block)];
    for (const Row& row : LoadBlock(block, csv, file, texts.atmosphere_csv))
      specs.push_back(ViewOf(row, out));
  };
  load(Block::kData3, texts.data3_csv, "parameters_data3.csv");
  load(Block::kData2, texts.data2_csv, "parameters_data2.csv");
  load(Block::kData1, texts.data1_csv, "parameters_data1.csv");
  return out;
}

}  // namespace sssp::model
