// Each block's ParameterSpec views, made once from the generator's rows
// (compiled_rows.h). The views point into the rows' constant pools; only the
// specs themselves, the alias lists and the element notes (views too) are
// made, for all blocks about 60 KB, at the registry's first use.
#include <vector>

#include "engine/model/compiled_parameters.h"
#include "engine/model/compiled_rows.h"

namespace sssp::model::compiled {
namespace {

struct BlockSpecs {
  std::vector<std::string_view> aliases;
  std::vector<ElementNote> notes;
  std::vector<ParameterSpec> specs;
};

// Never destroyed: specs are referenced from everywhere, to the very end.
const BlockSpecs* MakeSpecs(Block block) {
  const BlockRows rows = Rows(block);
  auto* made = new BlockSpecs;
  auto text = [&](TextAt t) { return rows.text.substr(t.at, t.size); };
  made->aliases.reserve(rows.aliases.size());
  for (TextAt alias : rows.aliases) made->aliases.push_back(text(alias));
  made->notes.reserve(rows.notes.size());
  for (const NoteRow& note : rows.notes) {
    made->notes.push_back({note.flat_index, note.use, text(note.unit), text(note.description)});
  }
  const std::span<const double> defaults = Defaults(block);
  const std::span<const std::string_view> aliases = made->aliases;
  const std::span<const ElementNote> notes = made->notes;
  made->specs.reserve(rows.specs.size());
  for (const SpecRow& row : rows.specs) {
    ParameterSpec& spec = made->specs.emplace_back();
    spec.block = block;
    spec.name = text(row.name);
    spec.aliases = aliases.subspan(row.aliases.at, row.aliases.count);
    spec.extents = rows.extents.subspan(row.extents.at, row.extents.count);
    spec.subscripts = text(row.subscripts);
    if (row.has_code) spec.code = row.code;
    spec.internal = text(row.internal);
    spec.defaults = defaults.subspan(static_cast<std::size_t>(row.offset),
                                     static_cast<std::size_t>(row.element_count));
    spec.unit = text(row.unit);
    spec.use = row.use;
    spec.description = text(row.description);
    spec.element_notes = notes.subspan(row.element_notes.at, row.element_notes.count);
    spec.offset = row.offset;
  }
  return made;
}

}  // namespace

std::span<const ParameterSpec> Parameters(Block block) {
  switch (block) {
    case Block::kData3: {
      static const BlockSpecs* const made = MakeSpecs(Block::kData3);
      return made->specs;
    }
    case Block::kData2: {
      static const BlockSpecs* const made = MakeSpecs(Block::kData2);
      return made->specs;
    }
    case Block::kData1: {
      static const BlockSpecs* const made = MakeSpecs(Block::kData1);
      return made->specs;
    }
  }
  return {};
}

}  // namespace sssp::model::compiled
