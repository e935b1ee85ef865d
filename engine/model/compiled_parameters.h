// The parameter tables as compiled data: engine/model/parameters_data{1,2,3}.csv
// and the stored atmosphere, parsed when the engine is built by the table
// generator (parameter_table_gen.cpp, through parameter_table_reader.h) and
// written out as constant arrays: each block's ParameterSpecs, whose texts
// are string literals and whose arrays are views into the block's constant
// arrays of aliases, extents, element notes and compiled values. A start of
// the program parses and copies nothing of them.
#pragma once

#include <span>

#include "engine/model/parameter_registry.h"

namespace sssp::model::compiled {

/// The parameters of one block, in table order; a spec's `defaults` are
/// Defaults(block) from its `offset` for its element count.
std::span<const ParameterSpec> Parameters(Block block);
/// The compiled value of every element of one block, in storage order.
std::span<const double> Defaults(Block block);

}  // namespace sssp::model::compiled
