// The parameter tables as compiled data: engine/model/parameters_data{1,2,3}.csv
// and the stored atmosphere, parsed when the engine is built by the table
// generator (parameter_table_gen.cpp, through parameter_table_reader.h) and
// written out as constant arrays: the specs themselves, their compiled values
// and their name tables. The registry uses them where they lie, so a start of
// the program parses, copies and allocates nothing for them.
#pragma once

#include <span>

#include "engine/model/parameter_registry.h"

namespace sssp::model::compiled {

/// The parameters of one block, in table order; a spec's `defaults` are
/// Defaults(block) from its `offset` for its element count.
std::span<const ParameterSpec> Parameters(Block block);
/// The compiled value of every element of one block, in storage order.
std::span<const double> Defaults(Block block);
/// The name table of one block (name_index.h): every name and alias, as
/// BuildNameIndex makes it from Parameters(block).
std::span<const NameSlot> NameIndex(Block block);

}  // namespace sssp::model::compiled
