// Checks for numeric options whose messages state the range a person may
// give, in readable form: CLI11's own PositiveNumber and NonNegativeNumber
// print the largest double, 309 digits, as their upper bound, and an integer
// too large for its option only "Could not convert".
#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <string>

#include "engine/input/diagnostics.h"

namespace sssp::cli {

/// A whole number in [minimum, maximum] (minimum >= 0), e.g.
/// "--commit-every: expected an integer from 1 to 10,000,000, not '0'".
inline CLI::Validator IntegerRange(long long minimum, long long maximum) {
  const std::string range = input::GroupThousands(static_cast<std::size_t>(minimum)) + " to " +
                            input::GroupThousands(static_cast<std::size_t>(maximum));
  return CLI::Validator(
      [minimum, maximum, range](const std::string& text) {
        long long value = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (ec == std::errc() && end == text.data() + text.size() && value >= minimum &&
            value <= maximum) {
          return std::string();
        }
        return "expected an integer from " + range + ", not '" + text + "'";
      },
      "INT " + range, "integer from " + range);
}

/// A finite number >= 0, e.g. "--tolerance: expected a number >= 0, not
/// '-1'"; `expected` is the phrase before ", not '...'".
inline CLI::Validator NonNegativeReal(const std::string& expected = "expected a number >= 0") {
  return CLI::Validator(
      [expected](const std::string& text) {
        char* end = nullptr;
        const double value = std::strtod(text.c_str(), &end);
        if (!text.empty() && end == text.c_str() + text.size() && std::isfinite(value) &&
            value >= 0.0) {
          return std::string();
        }
        return expected + ", not '" + text + "'";
      },
      "NUMBER >= 0", "non-negative number");
}

/// A finite number of seconds >= 0, e.g. "--max-wall-s: expected seconds >= 0
/// (0: no limit), not '-1'". `zero_means` says what 0 does ("" when nothing).
inline CLI::Validator NonNegativeSeconds(const std::string& zero_means) {
  return NonNegativeReal("expected seconds >= 0" +
                         (zero_means.empty() ? std::string() : " (0: " + zero_means + ")"));
}

}  // namespace sssp::cli
