// Build-time generator of the compiled parameter tables (compiled_parameters.h):
//   sssp_parameter_table_gen OUT.cpp DATA1.csv DATA2.csv DATA3.csv ATMOSPHERE.csv
// parses the tables with the engine's own reader (ReadParameterTables) and
// writes every parameter, alias, note and compiled value, and each block's
// name table (name_index.h), as constant arrays of numbers and texts
// (compiled_rows.h): no pointers, so nothing in them is relocated at start.
// Exit 1 with the reader's message on a malformed table, so the build stops.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include "engine/model/name_index.h"
#include "engine/model/parameter_table_reader.h"

namespace {

using sssp::model::Block;
using sssp::model::ParameterSpec;
using sssp::model::Use;

std::string ReadFile(const char* path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(std::string("cannot read ") + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// A C++ string literal of `text`: printable ASCII as is, every other byte
// (UTF-8 included) as a three-digit octal escape, which never runs on into the
// next character.
std::string Literal(std::string_view text) {
  std::string out = "\"";
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (byte >= 0x20 && byte < 0x7f) {
      out += c;
    } else {
      char escape[5];
      std::snprintf(escape, sizeof escape, "\\%03o", byte);
      out += escape;
    }
  }
  return out + '"';
}

// The shortest text that reads back as the same double (std::to_chars), as a
// floating literal ("-0" would be the integer 0 and lose its sign).
std::string Number(double value) {
  if (!std::isfinite(value)) throw std::runtime_error("a compiled value is not finite");
  char buffer[64];
  auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (ec != std::errc()) throw std::runtime_error("a compiled value does not print");
  std::string text(buffer, end);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

const char* UseEnumerator(Use use) {
  switch (use) {
    case Use::kUser:
      return "Use::kUser";
    case Use::kRequired:
      return "Use::kRequired";
    case Use::kInternal:
      return "Use::kInternal";
    case Use::kUnused:
      return "Use::kUnused";
    case Use::kOrbiterOnly:
      return "Use::kOrbiterOnly";
    case Use::kBoosterOnly:
      return "Use::kBoosterOnly";
    case Use::kSynthesis:
      return "Use::kSynthesis";
  }
  throw std::runtime_error("unknown use");
}

// "{first, second}": a TextAt or a RunAt.
std::string Pair(size_t first, size_t second) {
  std::ostringstream pair;
  pair << '{' << first << ", " << second << '}';
  return pair.str();
}

// A block's texts, each written once, one after another.
class TextPool {
 public:
  // The text's place in the pool, as a TextAt initializer.
  std::string Add(std::string_view text) {
    if (text.empty()) return "{0, 0}";
    auto [place, added] = at_.try_emplace(std::string(text), size_);
    if (added) {
      texts_.push_back(std::string(text));
      size_ += text.size();
    }
    return Pair(place->second, text.size());
  }
  // The pool as adjacent string literals, one text to a line.
  void Write(std::ostream& out, const std::string& name) const {
    out << "constexpr char " << name << "[] =\n";
    if (texts_.empty()) out << "    \"\"";
    for (const std::string& text : texts_) out << "    " << Literal(text) << "\n";
    out << ";\n";
  }

 private:
  std::map<std::string, size_t> at_;
  std::vector<std::string> texts_;
  size_t size_ = 0;
};

void WriteBlock(std::ostream& out, Block block, const std::vector<ParameterSpec>& specs) {
  const std::string tag = "k" + std::string(sssp::model::BlockName(block));
  out << "constexpr double " << tag << "_defaults[] = {\n";
  int column = 0;
  for (const ParameterSpec& spec : specs) {
    for (double value : spec.defaults) {
      out << Number(value) << ',' << (++column % 8 == 0 ? '\n' : ' ');
    }
  }
  out << "};\n";
  // Numbers only below: the texts and arrays are runs of the block's pools.
  TextPool text;
  std::ostringstream aliases, extents, notes, rows;
  size_t alias_count = 0, extent_count = 0, note_count = 0;
  for (const ParameterSpec& spec : specs) {
    const size_t first_alias = alias_count, first_extent = extent_count, first_note = note_count;
    for (std::string_view alias : spec.aliases) {
      aliases << text.Add(alias) << ", ";
      ++alias_count;
    }
    for (int extent : spec.extents) {
      extents << extent << ", ";
      ++extent_count;
    }
    for (const auto& note : spec.element_notes) {
      notes << "    {" << note.flat_index << ", " << UseEnumerator(note.use) << ", "
            << text.Add(note.unit) << ", " << text.Add(note.description) << "},\n";
      ++note_count;
    }
    rows << "    {" << text.Add(spec.name) << ", " << Pair(first_alias, spec.aliases.size()) << ", "
         << Pair(first_extent, spec.extents.size()) << ", " << text.Add(spec.subscripts) << ", "
         << (spec.code ? "true" : "false") << ", " << spec.code.value_or(0) << ", "
         << text.Add(spec.internal) << ", " << spec.defaults.size() << ", " << text.Add(spec.unit)
         << ", " << UseEnumerator(spec.use) << ",\n     " << text.Add(spec.description) << ", "
         << Pair(first_note, spec.element_notes.size()) << ", " << spec.offset << "},  // "
         << spec.name << "\n";
  }
  text.Write(out, tag + "_text");
  // A zero-length array is not C++: an empty pool holds one unused entry.
  out << "constexpr TextAt " << tag << "_aliases[] = {" << aliases.str()
      << (alias_count == 0 ? "{}" : "") << "};\n";
  out << "constexpr int " << tag << "_extents[] = {" << extents.str()
      << (extent_count == 0 ? "0" : "") << "};\n";
  out << "constexpr NoteRow " << tag << "_notes[] = {\n"
      << notes.str() << (note_count == 0 ? "{}" : "") << "};\n";
  out << "constexpr SpecRow " << tag << "_specs[] = {\n" << rows.str() << "};\n";
  out << "BlockRows " << tag << "_rows() {\n"
      << "  return {std::string_view(" << tag << "_text, sizeof " << tag << "_text - 1),\n"
      << "          std::span<const TextAt>(" << tag << "_aliases, " << alias_count << "),\n"
      << "          std::span<const int>(" << tag << "_extents, " << extent_count << "),\n"
      << "          std::span<const NoteRow>(" << tag << "_notes, " << note_count << "),\n"
      << "          " << tag << "_specs};\n}\n";
  // Free slots ({}) are most of the table: eight to a line.
  out << "constexpr NameSlot " << tag << "_names[] = {\n";
  column = 0;
  for (const sssp::model::NameSlot& slot : sssp::model::BuildNameIndex(specs)) {
    if (slot.key == 0) {
      out << "{}";
    } else {
      char key[32];
      std::snprintf(key, sizeof key, "0x%016llxull", static_cast<unsigned long long>(slot.key));
      out << '{' << key << ", " << slot.parameter << '}';
    }
    out << ',' << (++column % 8 == 0 ? '\n' : ' ');
  }
  out << "};\n\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 6) {
    std::cerr << "usage: " << argv[0] << " OUT.cpp DATA1.csv DATA2.csv DATA3.csv ATMOSPHERE.csv\n";
    return 1;
  }
  try {
    const std::string data1 = ReadFile(argv[2]), data2 = ReadFile(argv[3]),
                      data3 = ReadFile(argv[4]), atmosphere = ReadFile(argv[5]);
    const auto blocks = sssp::model::ReadParameterTables({data1, data2, data3, atmosphere});
    std::ostringstream out;
    out << "// Generated by engine/model/parameter_table_gen.cpp from the parameter tables.\n"
           "// Do not edit.\n"
           "#include \"engine/model/compiled_parameters.h\"\n"
           "#include \"engine/model/compiled_rows.h\"\n\n"
           "#include <string_view>\n\n"
           "namespace sssp::model::compiled {\nnamespace {\n\n";
    for (Block block : {Block::kData3, Block::kData2, Block::kData1}) {
      WriteBlock(out, block, blocks[static_cast<size_t>(block)]);
    }
    out << "}  // namespace\n\n"
           "BlockRows Rows(Block block) {\n"
           "  switch (block) {\n"
           "    case Block::kData3: return kDATA3_rows();\n"
           "    case Block::kData2: return kDATA2_rows();\n"
           "    case Block::kData1: return kDATA1_rows();\n"
           "  }\n  return {};\n}\n\n"
           "std::span<const double> Defaults(Block block) {\n"
           "  switch (block) {\n"
           "    case Block::kData3: return kDATA3_defaults;\n"
           "    case Block::kData2: return kDATA2_defaults;\n"
           "    case Block::kData1: return kDATA1_defaults;\n"
           "  }\n  return {};\n}\n\n"
           "std::span<const NameSlot> NameIndex(Block block) {\n"
           "  switch (block) {\n"
           "    case Block::kData3: return kDATA3_names;\n"
           "    case Block::kData2: return kDATA2_names;\n"
           "    case Block::kData1: return kDATA1_names;\n"
           "  }\n  return {};\n}\n\n"
           "}  // namespace sssp::model::compiled\n";
    std::ofstream file(argv[1], std::ios::binary);
    file << out.str();
    if (!file.flush()) throw std::runtime_error(std::string("cannot write ") + argv[1]);
  } catch (const std::exception& error) {
    std::cerr << argv[0] << ": " << error.what() << "\n";
    return 1;
  }
  return 0;
}
