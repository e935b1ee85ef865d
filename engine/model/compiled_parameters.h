// The parameter tables as compiled data: engine/model/parameters_data{1,2,3}.csv
// and the stored atmosphere, parsed when the engine is built by the table
// generator (parameter_table_gen.cpp, through parameter_table_reader.h) and
// written out as constant arrays of numbers and texts (compiled_rows.h):
// the specs' rows, their compiled values and their name tables. A start of
// the program parses and copies nothing of them; the registry's first use
// makes each block's specs once, as views into those arrays
// (compiled_specs.cpp).
#pragma once

#include <span>

#include "engine/model/parameter_registry.h"

namespace sssp::model::compiled {

/// The parameters of one block, in table order (made at the first call); a
/// spec's `defaults` are Defaults(block) from its `offset` for its element
/// count.
std::span<const ParameterSpec> Parameters(Block block);
/// The compiled value of every element of one block, in storage order.
std::span<const double> Defaults(Block block);
/// The name table of one block (name_index.h): every name and alias, as
/// BuildNameIndex makes it from Parameters(block).
std::span<const NameSlot> NameIndex(Block block);

}  // namespace sssp::model::compiled
