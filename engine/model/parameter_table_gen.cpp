// Build-time generator of the compiled parameter tables (compiled_parameters.h):
//   sssp_parameter_table_gen OUT.cpp DATA1.csv DATA2.csv DATA3.csv ATMOSPHERE.csv
// parses the tables with the engine's own reader (ReadParameterTables) and
// writes each block's specs as a constant array of ParameterSpec, whose
// texts are string literals and whose aliases, extents, element notes and
// compiled values are views into one constant array each of the block.
// Exit 1 with the reader's message on a malformed table, so the build stops.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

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

const char* BlockEnumerator(Block block) {
  switch (block) {
    case Block::kData3:
      return "Block::kData3";
    case Block::kData2:
      return "Block::kData2";
    case Block::kData1:
      return "Block::kData1";
  }
  throw std::runtime_error("unknown block");
}

// A string_view literal: its length is the literal's, whatever bytes it holds.
std::string View(std::string_view text) { return Literal(text) + "sv"; }

// "{kDATA1_pool + at, count}": a span of `count` entries of a block's pool.
std::string Run(const std::string& pool, size_t at, size_t count) {
  std::ostringstream run;
  run << '{' << pool << " + " << at << ", " << count << '}';
  return run.str();
}

// One block: its compiled values, aliases, extents and element notes, each in
// one array, and its specs, which view runs of them.
void WriteBlock(std::ostream& out, Block block, const std::vector<ParameterSpec>& specs) {
  const std::string tag = "k" + std::string(sssp::model::BlockName(block));
  std::ostringstream defaults, aliases, extents, notes, rows;
  size_t value_count = 0, alias_count = 0, extent_count = 0, note_count = 0;
  for (const ParameterSpec& spec : specs) {
    rows << "    {.block = " << BlockEnumerator(block) << ",\n"
         << "     .name = " << View(spec.name) << ",\n"
         << "     .aliases = " << Run(tag + "_aliases", alias_count, spec.aliases.size()) << ",\n"
         << "     .extents = " << Run(tag + "_extents", extent_count, spec.extents.size()) << ",\n"
         << "     .subscripts = " << View(spec.subscripts) << ",\n"
         << "     .code = " << (spec.code ? std::to_string(*spec.code) : "std::nullopt") << ",\n"
         << "     .internal = " << View(spec.internal) << ",\n"
         << "     .defaults = " << Run(tag + "_defaults", value_count, spec.defaults.size())
         << ",\n"
         << "     .unit = " << View(spec.unit) << ",\n"
         << "     .use = " << UseEnumerator(spec.use) << ",\n"
         << "     .description = " << View(spec.description) << ",\n"
         << "     .element_notes = " << Run(tag + "_notes", note_count, spec.element_notes.size())
         << ",\n"
         << "     .offset = " << spec.offset << "},\n";
    for (double value : spec.defaults) {
      defaults << Number(value) << ',' << (++value_count % 8 == 0 ? '\n' : ' ');
    }
    for (std::string_view alias : spec.aliases) {
      aliases << View(alias) << ", ";
      ++alias_count;
    }
    for (int extent : spec.extents) {
      extents << extent << ", ";
      ++extent_count;
    }
    for (const auto& note : spec.element_notes) {
      notes << "    {" << note.flat_index << ", " << UseEnumerator(note.use) << ", "
            << View(note.unit) << ", " << View(note.description) << "},\n";
      ++note_count;
    }
  }
  // A zero-length array is not C++: an empty pool holds one unused entry.
  out << "constexpr double " << tag << "_defaults[] = {\n"
      << defaults.str() << (value_count == 0 ? "0.0" : "") << "};\n";
  out << "constexpr std::string_view " << tag << "_aliases[] = {" << aliases.str()
      << (alias_count == 0 ? "{}" : "") << "};\n";
  out << "constexpr int " << tag << "_extents[] = {" << extents.str()
      << (extent_count == 0 ? "0" : "") << "};\n";
  out << "constexpr ElementNote " << tag << "_notes[] = {\n"
      << notes.str() << (note_count == 0 ? "{}" : "") << "};\n";
  out << "constexpr ParameterSpec " << tag << "_specs[] = {\n" << rows.str() << "};\n";
  out << "constexpr std::span<const double> " << tag << "_values(" << tag << "_defaults, "
      << value_count << ");\n\n";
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
           "#include <optional>\n"
           "#include <string_view>\n\n"
           "#include \"engine/model/compiled_parameters.h\"\n\n"
           "namespace sssp::model::compiled {\nnamespace {\n\n"
           "using namespace std::string_view_literals;\n\n";
    for (Block block : {Block::kData3, Block::kData2, Block::kData1}) {
      WriteBlock(out, block, blocks[static_cast<size_t>(block)]);
    }
    out << "}  // namespace\n\n"
           "std::span<const ParameterSpec> Parameters(Block block) {\n"
           "  switch (block) {\n"
           "    case Block::kData3: return kDATA3_specs;\n"
           "    case Block::kData2: return kDATA2_specs;\n"
           "    case Block::kData1: return kDATA1_specs;\n"
           "  }\n  return {};\n}\n\n"
           "std::span<const double> Defaults(Block block) {\n"
           "  switch (block) {\n"
           "    case Block::kData3: return kDATA3_values;\n"
           "    case Block::kData2: return kDATA2_values;\n"
           "    case Block::kData1: return kDATA1_values;\n"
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
