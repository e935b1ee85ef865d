// The parameter tables as the generator (parameter_table_gen.cpp) writes
// them: rows of numbers only, which index a block's pools (its texts, its
// aliases, its extents, its element notes). Nothing in them is a pointer, so
// a position-independent program needs no relocation for them: their pages
// stay the file's, read only where a row is read, instead of being written at
// every start (docs/performance.md). compiled_specs.cpp makes each block's
// ParameterSpec views from them once, at the registry's first use.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "engine/model/parameter_registry.h"

namespace sssp::model::compiled {

/// `size` characters of the block's text pool from `at`.
struct TextAt {
  std::uint32_t at = 0;
  std::uint32_t size = 0;
};

/// `count` entries of one of the block's pools from `at`.
struct RunAt {
  std::uint32_t at = 0;
  std::uint32_t count = 0;
};

/// An ElementNote whose texts are in the text pool.
struct NoteRow {
  int flat_index = 0;
  Use use = Use::kUser;
  TextAt unit;
  TextAt description;
};

/// A ParameterSpec whose texts and arrays are in the block's pools; its
/// compiled values are Defaults(block) from `offset`, `element_count` of them.
struct SpecRow {
  TextAt name;
  RunAt aliases;  ///< of BlockRows::aliases
  RunAt extents;  ///< of BlockRows::extents
  TextAt subscripts;
  bool has_code = false;
  int code = 0;
  TextAt internal;
  int element_count = 1;
  TextAt unit;
  Use use = Use::kUser;
  TextAt description;
  RunAt element_notes;  ///< of BlockRows::notes
  int offset = 0;
};

/// One block's rows and pools.
struct BlockRows {
  std::string_view text;
  std::span<const TextAt> aliases;
  std::span<const int> extents;
  std::span<const NoteRow> notes;
  std::span<const SpecRow> specs;
};

/// What the generator wrote for one block.
BlockRows Rows(Block block);

}  // namespace sssp::model::compiled
