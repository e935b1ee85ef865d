// The one way a reader parses a JSON document (JSON case, study,
// expectations): whatever the text, the result is a document or an
// InputError positioned at the fault. Three faults the JSON library would
// otherwise turn into a crash are caught first, by one scan of the text:
// nesting deeper than kMaxJsonDepth (the library and our position index
// recurse per level), a number outside the range of a double (the library
// throws out_of_range), and everything else the library throws. The same
// scan finds keys given twice in one object.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "engine/input/diagnostics.h"

namespace sssp::input {

/// The deepest nesting of arrays and objects a document may have. The
/// deepest of our formats (a study's inline base case) needs 4.
inline constexpr int kMaxJsonDepth = 64;

/// Parses `text` (named `file` in messages). Throws InputError.
///
/// A key given twice in one object (the library keeps the later value
/// silently) is a warning in `duplicate_keys`, positioned at the later key and
/// naming its JSON path: the later value is kept, as a deck keeps the later
/// value of an element set twice in a block. A reader that has no warnings to
/// give (no list) refuses it instead: an InputError at the later key.
nlohmann::ordered_json ParseJsonDocument(std::string_view text, const std::string& file,
                                         WarningList* duplicate_keys = nullptr);

/// The checks of ParseJsonDocument, and the library's validation of the
/// whole text, without building the document: for a reader that then parses
/// it a part at a time (the cases of a multi-case file), whatever its size.
void CheckJsonDocument(std::string_view text, const std::string& file,
                       WarningList* duplicate_keys = nullptr);

}  // namespace sssp::input
