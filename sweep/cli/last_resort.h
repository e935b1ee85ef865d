// The handler of last resort around a program's whole command line: whatever
// a command lets escape (an exception no reader or store turned into a
// message, memory exhausted) becomes one line on standard error and a
// documented exit code, never an abort (exit 134).
#pragma once

#include <exception>
#include <iostream>
#include <new>

#include "sweep/cli/exit_codes.h"

namespace sssp::cli {

template <typename Command>
int RunGuarded(Command&& command) {
  try {
    return command();
  } catch (const std::bad_alloc&) {
    std::cerr << "error: out of memory\n";
  } catch (const std::exception& e) {
    std::cerr << "error: internal error: " << e.what() << '\n';
  } catch (...) {
    std::cerr << "error: internal error: an exception of unknown type\n";
  }
  return kExitInternalError;
}

}  // namespace sssp::cli
