// The parameter tables as compiled data: engine/model/parameters_data{1,2,3}.csv
// and the stored atmosphere, parsed when the engine is built by the table
// generator (parameter_table_gen.cpp, through parameter_table_reader.h) and
// written out as constant arrays. The registry builds its specs from these
// rows, so a start of the program parses no table.
#pragma once

#include <span>
#include <string_view>

#include "engine/model/parameter_registry.h"

namespace sssp::model::compiled {

/// One ElementNote.
struct Note {
  int flat_index;
  Use use;
  std::string_view unit;
  std::string_view description;
};

/// One ParameterSpec; its compiled values are Defaults(block) from `offset`
/// for its element count.
struct Parameter {
  std::string_view name;
  std::span<const std::string_view> aliases;
  std::span<const int> extents;
  std::string_view subscripts;
  bool has_code;
  int code;
  std::string_view internal;
  std::string_view unit;
  Use use;
  std::string_view description;
  std::span<const Note> notes;  ///< sorted by flat_index
  int offset;
};

/// The parameters of one block, in table order.
std::span<const Parameter> Parameters(Block block);
/// The compiled value of every element of one block, in storage order.
std::span<const double> Defaults(Block block);

}  // namespace sssp::model::compiled
