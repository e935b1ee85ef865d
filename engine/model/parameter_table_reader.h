// The parser of the parameter tables (engine/model/parameters_data{1,2,3}.csv
// and the stored atmosphere that fills ALT, PRS and VLS). It runs when the
// engine is built, in the table generator (parameter_table_gen.cpp), which
// writes the parsed rows out as compiled data; the program parses nothing at
// start-up. The registry's test parses the tables again and holds the
// compiled rows equal to the parse.
#pragma once

#include <array>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "engine/model/parameter_registry.h"

namespace sssp::model {

/// The text of the four tables and the names their errors give.
struct ParameterTableTexts {
  std::string_view data1_csv, data2_csv, data3_csv, atmosphere_csv;
};

/// The parsed tables: every parameter of the three blocks, indexed by Block,
/// each in table order with its storage offset set, and the texts and arrays
/// the specs' views point into. It moves as a whole and is not copied, so
/// its specs stay valid while it lives.
struct ParsedParameterTables {
  std::array<std::vector<ParameterSpec>, 3> blocks;
  const std::vector<ParameterSpec>& operator[](size_t block) const { return blocks[block]; }

  ParsedParameterTables() = default;
  ParsedParameterTables(ParsedParameterTables&&) = default;
  ParsedParameterTables(const ParsedParameterTables&) = delete;
  ParsedParameterTables& operator=(const ParsedParameterTables&) = delete;

  // What the views point into (a deque never moves what it holds).
  std::deque<std::string> texts;
  std::deque<std::vector<std::string_view>> alias_lists;
  std::deque<std::vector<int>> extent_lists;
  std::deque<std::vector<double>> default_lists;
  std::deque<std::vector<ElementNote>> note_lists;
};

/// Parses the tables. Throws std::runtime_error naming the file and row of a
/// malformed row.
ParsedParameterTables ReadParameterTables(const ParameterTableTexts& texts);

}  // namespace sssp::model
