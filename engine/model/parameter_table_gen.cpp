// Build-time generator of the compiled parameter tables (compiled_parameters.h):
//   sssp_parameter_table_gen OUT.cpp DATA1.csv DATA2.csv DATA3.csv ATMOSPHERE.csv
// parses the tables with the engine's own reader (ReadParameterTables) and
// writes every parameter, alias, note and compiled value, and each block's
// name table (name_index.h), as constant arrays: the registry uses them as
// they are.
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
  for (size_t i = 0; i < specs.size(); ++i) {
    const ParameterSpec& spec = specs[i];
    const std::string id = tag + "_" + std::to_string(i);
    if (!spec.aliases.empty()) {
      out << "constexpr std::string_view " << id << "_aliases[] = {";
      for (std::string_view alias : spec.aliases) out << Literal(alias) << ", ";
      out << "};\n";
    }
    if (!spec.extents.empty()) {
      out << "constexpr int " << id << "_extents[] = {";
      for (int extent : spec.extents) out << extent << ", ";
      out << "};\n";
    }
    if (!spec.element_notes.empty()) {
      out << "constexpr ElementNote " << id << "_notes[] = {\n";
      for (const auto& note : spec.element_notes) {
        out << "    {" << note.flat_index << ", " << UseEnumerator(note.use) << ", "
            << Literal(note.unit) << ", " << Literal(note.description) << "},\n";
      }
      out << "};\n";
    }
  }
  out << "constexpr ParameterSpec " << tag << "_parameters[] = {\n";
  for (size_t i = 0; i < specs.size(); ++i) {
    const ParameterSpec& spec = specs[i];
    const std::string id = tag + "_" + std::to_string(i);
    out << "    {" << BlockEnumerator(block) << ", " << Literal(spec.name) << ", "
        << (spec.aliases.empty() ? std::string("{}") : id + "_aliases") << ", "
        << (spec.extents.empty() ? std::string("{}") : id + "_extents") << ", "
        << Literal(spec.subscripts) << ", "
        << (spec.code ? std::to_string(*spec.code) : std::string("std::nullopt")) << ", "
        << Literal(spec.internal) << ",\n     std::span<const double>(" << tag << "_defaults + "
        << spec.offset << ", " << spec.defaults.size() << "), " << Literal(spec.unit) << ", "
        << UseEnumerator(spec.use) << ",\n     " << Literal(spec.description) << ",\n     "
        << (spec.element_notes.empty() ? std::string("{}") : id + "_notes") << ", " << spec.offset
        << "},\n";
  }
  out << "};\n";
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
           "#include \"engine/model/compiled_parameters.h\"\n\n"
           "#include <optional>\n#include <string_view>\n\n"
           "namespace sssp::model::compiled {\nnamespace {\n\n";
    for (Block block : {Block::kData3, Block::kData2, Block::kData1}) {
      WriteBlock(out, block, blocks[static_cast<size_t>(block)]);
    }
    out << "}  // namespace\n\n"
           "std::span<const ParameterSpec> Parameters(Block block) {\n"
           "  switch (block) {\n"
           "    case Block::kData3: return kDATA3_parameters;\n"
           "    case Block::kData2: return kDATA2_parameters;\n"
           "    case Block::kData1: return kDATA1_parameters;\n"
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
