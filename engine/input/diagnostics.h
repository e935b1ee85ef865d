// Positions and messages for bad input. Every error a reader reports names
// the file, the line and column (one-based, card columns for decks), the
// parameter and what is wrong, in the form compilers use:
//   deck.dat:12:3: error: XKPTT: unknown $DATA1 parameter (did you mean XKPT?)
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace sssp::input {

struct SourcePosition {
  std::string file;
  int line = 0;    ///< one-based; 0 when unknown
  int column = 0;  ///< one-based card column; 0 when unknown
};

enum class Severity { kWarning, kError };

struct Diagnostic {
  Severity severity = Severity::kError;
  SourcePosition position;
  std::string parameter;  ///< e.g. "C2(3,6,3)"; empty when none applies
  std::string message;

  /// "file:line:column: error: PARAMETER: message".
  std::string Format() const;
};

/// Thrown by the readers for malformed input; carries every error found
/// (a reader stops at the first error that makes the rest unreadable).
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Diagnostic> errors);
  const std::vector<Diagnostic>& errors() const { return errors_; }

 private:
  std::vector<Diagnostic> errors_;
};

}  // namespace sssp::input
