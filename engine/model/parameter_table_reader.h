// The parser of the parameter tables (engine/model/parameters_data{1,2,3}.csv
// and the stored atmosphere that fills ALT, PRS and VLS). It runs when the
// engine is built, in the table generator (parameter_table_gen.cpp), which
// writes the parsed rows out as compiled data; the program parses nothing at
// start-up. The registry's test parses the tables again and holds the
// compiled rows equal to the parse.
#pragma once

#include <array>
#include <string_view>
#include <vector>

#include "engine/model/parameter_registry.h"

namespace sssp::model {

/// The text of the four tables and the names their errors give.
struct ParameterTableTexts {
  std::string_view data1_csv, data2_csv, data3_csv, atmosphere_csv;
};

/// Every parameter of the three blocks, indexed by Block, each in table
/// order with its storage offset set. Throws std::runtime_error naming the
/// file and row of a malformed row.
std::array<std::vector<ParameterSpec>, 3> ReadParameterTables(const ParameterTableTexts& texts);

}  // namespace sssp::model
