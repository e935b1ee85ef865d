// What opening a results database did that its user should hear of, printed
// by the command that opened it: the store itself prints nothing
// (docs/architecture.md, "Errors").
#pragma once

#include <iostream>

#include "sweep/store/results_store.h"

namespace sssp::cli {

/// Prints the store's open note (a schema 1 conversion) and its connection's
/// read-only note (a database opened immutable), each on its own line.
inline void PrintOpenNotes(sweep::ResultsStore& store) {
  if (!store.open_note().empty()) std::cerr << store.open_note() << '\n';
  const std::string& read_only = store.connection().read_only_note();
  if (!read_only.empty()) std::cerr << read_only << '\n';
}

}  // namespace sssp::cli
