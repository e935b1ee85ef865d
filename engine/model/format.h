// Numbers in messages: up to ten significant digits, no trailing zeros
// ("3", "2.5", "1.407654e+16"), so an error quotes the value as given.
#pragma once

#include <sstream>
#include <string>

namespace sssp::model {

inline std::string FormatNumber(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

}  // namespace sssp::model
